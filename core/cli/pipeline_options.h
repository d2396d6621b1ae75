#pragma once

// The input session and the --calibration option, read as every command reads them.

#include "cli/options.h"
#include "dsp/calibration.h"
#include "dsp/finding.h"
#include "io/session_reader.h"

#include <QJsonObject>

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

/// What pivot and closed-walk fit on: the input session and --calibration (identity when none
/// was given); nothing, the problem said on err, when either cannot be read.
struct FitInputs {
    io::SessionData session;
    dsp::Calibration calibration;
};
[[nodiscard]] std::optional<FitInputs> readFitInputs(const Options& options, std::ostream& err);

/// The --json of pivot and closed-walk: {"calibration": OUT (when accepted), key: fit,
/// "verdict": verdict}.
void printFitJson(std::ostream& out, bool accepted, const dsp::Calibration& result, const char* key, const QJsonObject& fit,
                  const QJsonObject& verdict);

/// The last lines of a fit's text summary: `verdict: accepted`, or `verdict: refused` and a
/// `reason:` line each.
void printVerdictLines(std::ostream& out, bool accepted, const std::vector<dsp::Finding>& reasons);

/// A fit's verdict as the --json of calibrate, pivot and closed-walk gives it: {accepted,
/// reasons, warnings}, each finding {issue, message[, pose]}.
[[nodiscard]] QJsonObject verdictToJson(bool accepted, const std::vector<dsp::Finding>& reasons,
                                        const std::vector<dsp::Finding>& warnings);

/// The end of calibrate, pivot and closed-walk: a refused fit named with its reasons (`what` refused), or
/// the calibration written to -o; the exit code.
[[nodiscard]] int writeFittedCalibration(const Options& options, const char* what, bool accepted,
                                         const std::vector<dsp::Finding>& reasons, const dsp::Calibration& calibration,
                                         std::ostream& err);

} // namespace accelnav::cli
