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

} // namespace accelnav::cli
