#pragma once

// The input session and the --calibration option, read as every command reads them.

#include "cli/options.h"
#include "dsp/calibration.h"
#include "io/session_reader.h"

#include <optional>
#include <ostream>
#include <string>

namespace accelnav::cli {

/// Reads --calibration into out (identity when none was given); false with a
/// "file: reason" message in error when the file is unusable.
[[nodiscard]] bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error);

/// The whole input session, its reader warnings said on err; nothing (the error said) when
/// it cannot be read.
[[nodiscard]] std::optional<io::SessionData> readInputSession(const Options& options, std::ostream& err);

} // namespace accelnav::cli
