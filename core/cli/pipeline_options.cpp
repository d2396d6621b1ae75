#include "cli/pipeline_options.h"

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

} // namespace accelnav::cli
