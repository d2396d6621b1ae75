#pragma once

// The raw byte stream of a serial device, recorded beside its session (SESSION.raw next to
// SESSION.csv) exactly as the decoder was fed, so it replays through the same decoder byte
// for byte. Buffered in memory and handed to the operating system on flush(); fsynced on
// close(). Every failure is an io::FileError naming the file.

#include "io/file_error.h"

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace accelnav::acquisition {

/// Appends bytes to a file through a buffer; close() tells whether all of it reached the disk.
class RawByteRecorder final {
public:
    RawByteRecorder();
    ~RawByteRecorder();
    RawByteRecorder(const RawByteRecorder&) = delete;
    RawByteRecorder& operator=(const RawByteRecorder&) = delete;

    /// The .raw path beside a session path: "x.csv" → "x.raw", otherwise "x" → "x.raw".
    [[nodiscard]] static std::string rawPathFor(const std::string& sessionPath);

    /// Creates (or truncates) path.
    [[nodiscard]] std::optional<io::FileError> open(const std::string& path);
    /// Buffers bytes; writes the buffer out when it is full.
    [[nodiscard]] std::optional<io::FileError> append(std::span<const char> bytes);
    /// Hands the buffered bytes to the operating system.
    [[nodiscard]] std::optional<io::FileError> flush();
    /// flush(), fsync() and close; the first error of the whole recording, if any.
    [[nodiscard]] std::optional<io::FileError> close();

    [[nodiscard]] bool isOpen() const { return m_fd >= 0; }
    [[nodiscard]] std::size_t bytesWritten() const { return m_bytes; }
    [[nodiscard]] const std::string& path() const { return m_path; }

private:
    [[nodiscard]] io::FileError systemError(io::FileErrorKind kind, const char* what, int errorNumber) const;
    [[nodiscard]] std::optional<io::FileError> fail(io::FileError error);

    static constexpr std::size_t kBufferBytes = 64 * 1024;

    std::string m_path;
    int m_fd = -1;
    std::vector<char> m_buffer;
    std::size_t m_bytes = 0;
    std::optional<io::FileError> m_error;
};

} // namespace accelnav::acquisition
