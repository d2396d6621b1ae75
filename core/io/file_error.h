#pragma once

// The one error type of accelnav's file formats: what went wrong, where, and whether
// it stops the read. Every reader and writer in core/io reports through it, so the
// command line and the console print the same "file:line: reason" text.

#include <cstdint>
#include <string>
#include <utility>

namespace accelnav::io {

/// What kind of problem a file has; tests and callers branch on this, people read the reason.
enum class FileErrorKind {
    OpenFailed,          ///< the file could not be opened (missing, permission, directory)
    ReadFailed,          ///< the operating system reported a read error
    WriteFailed,         ///< a write or flush failed (disk full, permission, device gone)
    SyncFailed,          ///< fsync failed: the data may not be on the disk
    NotOpen,             ///< a writer was used before open() or after a failure it cannot recover from
    EmptyFile,           ///< no content at all
    FileTooLarge,        ///< a document file larger than its format can sensibly be
    BinaryData,          ///< NUL bytes, control characters or invalid UTF-8: not a text file
    LineTooLong,         ///< a line longer than the reader's buffer
    BadMetadata,         ///< a known "# key: value" line whose value is unusable
    UnsupportedVersion,  ///< a format version this build does not read
    MissingHeader,       ///< data rows without a line of column names before them
    MissingColumn,       ///< a required column is not in the header
    DuplicateColumn,     ///< a column the reader uses is named twice
    WrongFieldCount,     ///< a row with more or fewer fields than the header has columns
    NonNumeric,          ///< a field that should be a number is not one
    NonFinite,           ///< NaN, infinity or a number out of double range
    DecreasingTime,      ///< t_s smaller than on the previous row
    BadButton,           ///< button is not 0 or 1
    BadSensor,           ///< sensor is not an integer 0–15
    TruncatedLastLine,   ///< the last line lacks its newline and is incomplete (a recording cut short)
    NoSamples,           ///< a session with a header but no data rows
    SampleRateEstimated, ///< sample_rate_hz was missing and was estimated from the time stamps
    RepeatedTimeStamps,  ///< rows repeating the previous time stamp, counted (an x-io file)
    InvalidJson,         ///< the text is not JSON
    WrongFormat,         ///< a JSON document of another format
    MissingField,        ///< a required JSON field is absent
    WrongType,           ///< a JSON field of the wrong type
    WrongArrayLength,    ///< a JSON array with the wrong number of elements
    InvalidValue,        ///< a value outside its allowed range (zero scale, negative count, …)
    SingularMatrix,      ///< a calibration matrix that cannot be inverted
};

/// Whether a problem ended the read/write or was only reported.
enum class FileSeverity {
    Error,
    Warning,
};

/// One problem in one file, at a line (1-based) or a byte offset when it has one.
struct FileError {
    FileErrorKind kind = FileErrorKind::OpenFailed;
    FileSeverity severity = FileSeverity::Error;
    std::string file;              ///< the path or name the caller gave
    std::int64_t line = 0;         ///< 1-based line number; 0 when the problem has no line
    std::int64_t byteOffset = -1;  ///< offset from the start of the file; −1 when unknown
    std::string reason;            ///< a short human sentence, no file name in it

    [[nodiscard]] bool isWarning() const { return severity == FileSeverity::Warning; }

    /// "file:line: reason", or "file: byte N: reason" without a line, or "file: reason".
    [[nodiscard]] std::string toString() const
    {
        std::string text = file;
        if (line > 0) {
            text += ':';
            text += std::to_string(line);
            text += ": ";
        } else if (byteOffset >= 0) {
            text += ": byte ";
            text += std::to_string(byteOffset);
            text += ": ";
        } else {
            text += ": ";
        }
        text += reason;
        return text;
    }
};

/// A problem that did not stop the read; the same type, told apart by severity.
using FileWarning = FileError;

/// Builds a FileError in one expression.
[[nodiscard]] inline FileError makeFileError(FileErrorKind kind, std::string file, std::int64_t line,
                                             std::string reason,
                                             FileSeverity severity = FileSeverity::Error)
{
    FileError error;
    error.kind = kind;
    error.severity = severity;
    error.file = std::move(file);
    error.line = line;
    error.reason = std::move(reason);
    return error;
}

/// Stable lowercase name of a kind, for logs and JSON ("decreasing-time").
[[nodiscard]] inline const char* toString(FileErrorKind kind)
{
    switch (kind) {
    case FileErrorKind::OpenFailed: return "open-failed";
    case FileErrorKind::ReadFailed: return "read-failed";
    case FileErrorKind::WriteFailed: return "write-failed";
    case FileErrorKind::SyncFailed: return "sync-failed";
    case FileErrorKind::NotOpen: return "not-open";
    case FileErrorKind::EmptyFile: return "empty-file";
    case FileErrorKind::FileTooLarge: return "file-too-large";
    case FileErrorKind::BinaryData: return "binary-data";
    case FileErrorKind::LineTooLong: return "line-too-long";
    case FileErrorKind::BadMetadata: return "bad-metadata";
    case FileErrorKind::UnsupportedVersion: return "unsupported-version";
    case FileErrorKind::MissingHeader: return "missing-header";
    case FileErrorKind::MissingColumn: return "missing-column";
    case FileErrorKind::DuplicateColumn: return "duplicate-column";
    case FileErrorKind::WrongFieldCount: return "wrong-field-count";
    case FileErrorKind::NonNumeric: return "non-numeric";
    case FileErrorKind::NonFinite: return "non-finite";
    case FileErrorKind::DecreasingTime: return "decreasing-time";
    case FileErrorKind::BadButton: return "bad-button";
    case FileErrorKind::BadSensor: return "bad-sensor";
    case FileErrorKind::TruncatedLastLine: return "truncated-last-line";
    case FileErrorKind::NoSamples: return "no-samples";
    case FileErrorKind::SampleRateEstimated: return "sample-rate-estimated";
    case FileErrorKind::RepeatedTimeStamps: return "repeated-time-stamps";
    case FileErrorKind::InvalidJson: return "invalid-json";
    case FileErrorKind::WrongFormat: return "wrong-format";
    case FileErrorKind::MissingField: return "missing-field";
    case FileErrorKind::WrongType: return "wrong-type";
    case FileErrorKind::WrongArrayLength: return "wrong-array-length";
    case FileErrorKind::InvalidValue: return "invalid-value";
    case FileErrorKind::SingularMatrix: return "singular-matrix";
    }
    return "unknown";
}

} // namespace accelnav::io
