#pragma once

// Whole files in and out, for every document accelnav reads or writes whole
// (calibration, ground truth, reports, the review window's exports): reads within a size
// limit and atomic writes, with errors that name the file and the reason.

#include "io/file_error.h"

#include <QByteArray>

#include <optional>
#include <string>

namespace accelnav::io {

/// Reads a whole file, refusing one larger than maxBytes.
[[nodiscard]] std::optional<FileError> readFileBytes(const std::string& path, qint64 maxBytes, QByteArray& out);
/// Writes a whole file atomically (a crash leaves the old file or the new one, never half);
/// a device or a pipe (`-o /dev/null`, a FIFO) is written into, never replaced.
[[nodiscard]] std::optional<FileError> writeFileBytes(const std::string& path, const QByteArray& bytes);

} // namespace accelnav::io
