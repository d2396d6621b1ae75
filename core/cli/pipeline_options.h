#pragma once

// The --calibration option read into a calibration, shared by process, live and report.

#include "cli/options.h"
#include "dsp/calibration.h"

#include <string>

namespace accelnav::cli {

/// Reads --calibration into out (identity when none was given); false with a
/// "file: reason" message in error when the file is unusable.
[[nodiscard]] bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error);

} // namespace accelnav::cli
