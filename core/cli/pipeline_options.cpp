#include "cli/pipeline_options.h"

#include "dsp/pipeline_choice.h"
#include "io/calibration_file.h"

namespace accelnav::cli {

dsp::PipelineChoice pipelineChoiceFrom(const Options& options)
{
    std::string spec = options.preset;
    if (options.integrator)
        spec += ",integrator=" + *options.integrator;
    if (options.segmentation)
        spec += ",segmentation=" + *options.segmentation;
    if (options.zvc)
        spec += ",zvc=" + *options.zvc;
    std::string error;
    // The parser admitted only valid names, so the spec always reads.
    return dsp::parsePipelineChoice(spec, error).value_or(dsp::PipelineChoice{});
}

dsp::PipelineSettings pipelineSettingsFrom(const Options& options, double sampleRateHz, double rangeG)
{
    return pipelineChoiceFrom(options).settingsFor(sampleRateHz, rangeG);
}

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
