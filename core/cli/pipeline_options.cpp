#include "cli/pipeline_options.h"

#include "io/calibration_file.h"

namespace accelnav::cli {

dsp::PipelineSettings pipelineSettingsFrom(const Options& options, double sampleRateHz, double rangeG)
{
    dsp::Preset preset = dsp::Preset::Improved;
    (void)dsp::parsePreset(options.preset, preset);   // the parser admitted only valid names
    dsp::PipelineSettings s = dsp::presetSettings(preset, sampleRateHz);
    if (options.integrator)
        (void)dsp::parseIntegratorKind(*options.integrator, s.integrator);
    if (options.segmentation)
        (void)dsp::parseSegmentationMode(*options.segmentation, s.segmentation);
    if (options.zvc)
        (void)dsp::parseZvcMode(*options.zvc, s.zvc);
    if (rangeG > 0.0)
        s.rangeG = rangeG;
    return s;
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
