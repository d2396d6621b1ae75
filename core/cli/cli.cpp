#include "cli/cli.h"

#include "cli/commands.h"
#include "cli/options.h"

#include <exception>
#include <iostream>
#include <ostream>

namespace accelnav::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err)
{
    const ParseResult parsed = parseArguments(args);
    if (!parsed.options) {
        err << "accelnav-cli: " << parsed.error << '\n';
        return kExitUsage;
    }
    const Options& o = *parsed.options;
    try {
        switch (o.command) {
        case Command::Help:
            out << usageText(o.helpTopic);
            return kExitOk;
        case Command::Version:
            out << "accelnav-cli " << ACCELNAV_VERSION << '\n';
            return kExitOk;
        case Command::Process: return runProcess(o, out, err);
        case Command::Simulate: return runSimulate(o, out, err);
        case Command::Calibrate: return runCalibrate(o, out, err);
        case Command::Record: return runRecord(o, out, err);
        case Command::Live: return runLive(o, out, err);
        case Command::Report: return runReport(o, out, err);
        case Command::Pivot: return runPivot(o, out, err);
        case Command::ClosedWalk: return runClosedWalk(o, out, err);
        }
    } catch (const std::exception& e) {
        // A last guard: commands report their own errors, nothing should reach here.
        err << "accelnav-cli: internal error: " << e.what() << '\n';
        return kExitFailed;
    }
    return kExitUsage;
}

int run(int argc, char** argv)
{
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i)
        args.emplace_back(argv[i]);
    return run(args, std::cout, std::cerr);
}

} // namespace accelnav::cli
