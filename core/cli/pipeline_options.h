#pragma once

// The input session and the --calibration option, read as every command reads them.

#include "cli/options.h"
#include "dsp/calibration.h"
#include "dsp/finding.h"
#include "io/session_reader.h"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace accelnav::cli {

/// Reads --calibration into out (identity when none was given); false with a
/// "file: reason" message in error when the file is unusable.
[[nodiscard]] bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error);

/// The whole input session, its reader warnings said on err; nothing (the error said) when
/// it cannot be read.
[[nodiscard]] std::optional<io::SessionData> readInputSession(const Options& options, std::ostream& err);

/// The end of calibrate and pivot: a refused fit named with its reasons (`what` refused), or
/// the calibration written to -o; the exit code.
[[nodiscard]] int writeFittedCalibration(const Options& options, const char* what, bool accepted,
                                         const std::vector<dsp::Finding>& reasons, const dsp::Calibration& calibration,
                                         std::ostream& err);

} // namespace accelnav::cli
