#pragma once

// Calibration files (docs/formats.md §3): dsp::Calibration as "accelnav-calibration" JSON, version 1.
// The reader checks every field and refuses a file the pipeline could not use safely
// (identity model, zero scale, singular matrix), naming the field that is wrong.

#include "dsp/calibration.h"
#include "io/file_error.h"

#include <QByteArray>

#include <optional>
#include <string>

namespace accelnav::io {

inline constexpr const char* kCalibrationFormat = "accelnav-calibration";
inline constexpr int kCalibrationVersion = 1;
/// A calibration is a few kilobytes; a larger file is not one.
inline constexpr qint64 kCalibrationMaxBytes = 4 * 1024 * 1024;

/// Checks a calibration before it is written or after it is read; name is used in the message.
[[nodiscard]] std::optional<FileError> validateCalibration(const dsp::Calibration& calibration,
                                                           const std::string& name);

/// The JSON text of a calibration; fails (and leaves json alone) if validateCalibration refuses it.
[[nodiscard]] std::optional<FileError> calibrationToJson(const dsp::Calibration& calibration, QByteArray& json,
                                                         const std::string& name = "calibration");
/// Writes a calibration file atomically.
[[nodiscard]] std::optional<FileError> writeCalibration(const std::string& path, const dsp::Calibration& calibration);

/// Parses calibration JSON held in memory; name stands for the file in messages.
[[nodiscard]] std::optional<FileError> parseCalibration(const QByteArray& json, const std::string& name,
                                                        dsp::Calibration& out);
/// Reads and checks a calibration file; out is changed only on success.
[[nodiscard]] std::optional<FileError> readCalibration(const std::string& path, dsp::Calibration& out);

} // namespace accelnav::io
