#include "acquisition/raw_byte_recorder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace accelnav::acquisition {

RawByteRecorder::RawByteRecorder()
{
    m_buffer.reserve(kBufferBytes);
}

RawByteRecorder::~RawByteRecorder()
{
    if (isOpen())
        static_cast<void>(close());
}

std::string RawByteRecorder::rawPathFor(const std::string& sessionPath)
{
    constexpr std::string_view kCsv = ".csv";
    if (sessionPath.size() > kCsv.size() && sessionPath.compare(sessionPath.size() - kCsv.size(), kCsv.size(), kCsv) == 0)
        return sessionPath.substr(0, sessionPath.size() - kCsv.size()) + ".raw";
    return sessionPath + ".raw";
}

io::FileError RawByteRecorder::systemError(io::FileErrorKind kind, const char* what, int errorNumber) const
{
    return io::makeFileError(kind, m_path, 0, std::string(what) + ": " + std::generic_category().message(errorNumber));
}

std::optional<io::FileError> RawByteRecorder::fail(io::FileError error)
{
    if (!m_error)
        m_error = error;
    return error;
}

std::optional<io::FileError> RawByteRecorder::open(const std::string& path)
{
    if (isOpen())
        static_cast<void>(close());
    m_path = path;
    m_error.reset();
    m_buffer.clear();
    m_bytes = 0;
    m_fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (m_fd < 0)
        return fail(systemError(io::FileErrorKind::OpenFailed, "cannot create the raw byte file", errno));
    return std::nullopt;
}

std::optional<io::FileError> RawByteRecorder::append(std::span<const char> bytes)
{
    if (!isOpen() || m_error)
        return m_error ? m_error : io::makeFileError(io::FileErrorKind::NotOpen, m_path, 0, "raw byte file not open");
    if (m_buffer.size() + bytes.size() > kBufferBytes) {
        if (std::optional<io::FileError> problem = flush())
            return problem;
    }
    m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
    return std::nullopt;
}

std::optional<io::FileError> RawByteRecorder::flush()
{
    if (!isOpen() || m_error)
        return m_error;
    std::size_t done = 0;
    while (done < m_buffer.size()) {
        const ssize_t n = ::write(m_fd, m_buffer.data() + done, m_buffer.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return fail(systemError(io::FileErrorKind::WriteFailed, "write failed", errno));
        }
        done += static_cast<std::size_t>(n);
    }
    m_bytes += done;
    m_buffer.clear();
    return std::nullopt;
}

std::optional<io::FileError> RawByteRecorder::close()
{
    if (!isOpen())
        return m_error;
    static_cast<void>(flush());
    if (!m_error && ::fsync(m_fd) != 0 && errno != EINVAL)
        static_cast<void>(fail(systemError(io::FileErrorKind::SyncFailed, "fsync failed", errno)));
    if (::close(m_fd) != 0 && !m_error && errno != EINTR)
        static_cast<void>(fail(systemError(io::FileErrorKind::WriteFailed, "close failed", errno)));
    m_fd = -1;
    return m_error;
}

} // namespace accelnav::acquisition
