#include "cli/pipeline_options.h"

#include "cli/cli.h"
#include "io/calibration_file.h"

namespace accelnav::cli {

bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error)
{
    out = dsp::Calibration{};
    if (options.calibration.empty())
        return true;
    if (const auto failure = io::readCalibration(options.calibration, out)) {
        error = failure->toString();
        return false;
    }
    return true;
}

std::optional<io::SessionData> readInputSession(const Options& options, std::ostream& err)
{
    io::SessionData session = io::readSession(options.input);
    if (session.error) {
        err << "accelnav-cli: " << session.error->toString() << '\n';
        return std::nullopt;
    }
    for (const io::FileWarning& w : session.warnings)
        err << "accelnav-cli: warning: " << w.toString() << '\n';
    return session;
}

int writeFittedCalibration(const Options& options, const char* what, bool accepted,
                           const std::vector<dsp::Finding>& reasons, const dsp::Calibration& calibration,
                           std::ostream& err)
{
    if (!accepted) {
        err << "accelnav-cli: " << options.input << ": " << what << " refused";
        for (const dsp::Finding& f : reasons)
            err << "; " << f.message;
        err << '\n';
        return kExitFailed;
    }
    if (auto e = io::writeCalibration(options.output, calibration)) {
        err << "accelnav-cli: " << e->toString() << '\n';
        return kExitFailed;
    }
    return kExitOk;
}

} // namespace accelnav::cli
