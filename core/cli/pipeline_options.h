#pragma once

// Turning command-line choices into pipeline settings, shared by process and live.

#include "cli/options.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_choice.h"
#include "dsp/pipeline_settings.h"

#include <string>

namespace accelnav::cli {

/// The --preset/--integrator/--segmentation/--zvc options as a pipeline choice.
[[nodiscard]] dsp::PipelineChoice pipelineChoiceFrom(const Options& options);

/// The preset with the --integrator/--segmentation/--zvc overrides applied.
[[nodiscard]] dsp::PipelineSettings pipelineSettingsFrom(const Options& options, double sampleRateHz, double rangeG);

/// Reads --calibration into out (identity when none was given); false with a
/// "file: reason" message in error when the file is unusable.
[[nodiscard]] bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error);

} // namespace accelnav::cli
