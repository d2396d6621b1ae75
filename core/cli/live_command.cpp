// accelnav-cli record and live: serial and replayed acquisition through the worker.

#include "cli/cli.h"
#include "cli/commands.h"

#include <ostream>

namespace accelnav::cli {

int runRecord(const Options& options, std::ostream& out, std::ostream& err)
{
    (void)options;
    (void)out;
    err << "accelnav-cli: record: live acquisition is not part of this build yet\n";
    return kExitFailed;
}

int runLive(const Options& options, std::ostream& out, std::ostream& err)
{
    (void)options;
    (void)out;
    err << "accelnav-cli: live: live acquisition is not part of this build yet\n";
    return kExitFailed;
}

} // namespace accelnav::cli
