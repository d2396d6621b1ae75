#include "io/session_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>

namespace accelnav::io {

namespace {

constexpr std::size_t kMinBufferBytes = 4096;
constexpr int kMaxDecimals = 17;
// A row is formatted into this scratch first; a value so large that it does not fit
// is refused rather than cut.
constexpr std::size_t kRowScratchBytes = 1024;

/// Appends value with a fixed number of decimals; false if it does not fit.
[[nodiscard]] bool appendFixed(char*& cursor, char* end, double value, int decimals)
{
    const std::to_chars_result result = std::to_chars(cursor, end, value, std::chars_format::fixed, decimals);
    if (result.ec != std::errc())
        return false;
    cursor = result.ptr;
    return true;
}

[[nodiscard]] std::string fixedText(double value, int decimals)
{
    std::array<char, kRowScratchBytes> buffer{};
    char* cursor = buffer.data();
    if (!appendFixed(cursor, buffer.data() + buffer.size(), value, decimals))
        return "nan";
    return std::string(buffer.data(), cursor);
}

[[nodiscard]] std::string shortestText(double value)
{
    std::array<char, 32> buffer{};
    const std::to_chars_result result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

[[nodiscard]] bool hasLineBreak(std::string_view text)
{
    return text.find_first_of("\r\n") != std::string_view::npos;
}

} // namespace

SessionWriter::SessionWriter()
    : SessionWriter(Settings{})
{
}

SessionWriter::SessionWriter(const Settings& settings)
    : m_settings(settings)
{
    m_settings.timeDecimals = std::clamp(m_settings.timeDecimals, 0, kMaxDecimals);
    m_settings.accelDecimals = std::clamp(m_settings.accelDecimals, 0, kMaxDecimals);
    m_settings.gyroDecimals = std::clamp(m_settings.gyroDecimals, 0, kMaxDecimals);
}

SessionWriter::~SessionWriter()
{
    if (isOpen())
        static_cast<void>(close());
}

FileError SessionWriter::systemError(FileErrorKind kind, const char* what, int errorNumber)
{
    return makeFileError(kind, m_path, 0, std::string(what) + ": " + std::generic_category().message(errorNumber));
}

FileError SessionWriter::invalidSample(std::string reason) const
{
    return makeFileError(FileErrorKind::InvalidValue, m_path, 0,
                         "sample " + std::to_string(m_samples + 1) + " not written: " + std::move(reason));
}

std::optional<FileError> SessionWriter::notWritable() const
{
    if (m_error)
        return m_error;
    if (!isOpen())
        return makeFileError(FileErrorKind::NotOpen, m_path, 0, "the session file is not open");
    return std::nullopt;
}

std::optional<FileError> SessionWriter::open(const std::string& path, const SessionMetadata& metadata)
{
    if (isOpen())
        static_cast<void>(close());
    m_path = path;
    m_error.reset();
    m_samples = 0;
    m_lastTimeS = -std::numeric_limits<double>::infinity();
    m_columnsWritten = false;
    m_gyroColumns = false;
    m_used = 0;
    m_buffer.assign(std::max(m_settings.bufferBytes, kMinBufferBytes), '\0');

    for (const auto& [key, value] : metadata.entries) {
        if (key.empty() || key.find(':') != std::string::npos || hasLineBreak(key) || key.front() == ' ')
            return makeFileError(FileErrorKind::InvalidValue, m_path, 0,
                                 "metadata key '" + key + "' is empty or holds ':' or a line break");
        if (hasLineBreak(value))
            return makeFileError(FileErrorKind::InvalidValue, m_path, 0,
                                 "metadata value of '" + key + "' holds a line break");
    }
    if (hasLineBreak(metadata.device))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "device name holds a line break");
    if (metadata.sampleRateHz && !(std::isfinite(*metadata.sampleRateHz) && *metadata.sampleRateHz > 0.0))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "sample_rate_hz must be a positive number");
    if (metadata.rangeG && !(std::isfinite(*metadata.rangeG) && *metadata.rangeG > 0.0))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "range_g must be a positive number");
    if (metadata.gyroRangeDps && !(std::isfinite(*metadata.gyroRangeDps) && *metadata.gyroRangeDps > 0.0))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "gyro_range_dps must be a positive number");

    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        return systemError(FileErrorKind::OpenFailed, "cannot create", errno);
    m_fd = fd;

    std::string header = "# " + std::string(session_key::kFormat) + ": " + std::to_string(kSessionFormatVersion) + "\n";
    if (metadata.sampleRateHz)
        header += "# " + std::string(session_key::kSampleRateHz) + ": " + shortestText(*metadata.sampleRateHz) + "\n";
    if (!metadata.device.empty())
        header += "# " + std::string(session_key::kDevice) + ": " + metadata.device + "\n";
    if (metadata.rangeG)
        header += "# " + std::string(session_key::kRangeG) + ": " + shortestText(*metadata.rangeG) + "\n";
    if (metadata.gyroRangeDps)
        header += "# " + std::string(session_key::kGyroRangeDps) + ": " + shortestText(*metadata.gyroRangeDps) + "\n";
    for (const auto& [key, value] : metadata.entries) {
        if (!SessionMetadata::isTypedKey(key))
            header += "# " + key + ": " + value + "\n";
    }
    if (std::optional<FileError> problem = append(header))
        return problem;
    if (m_settings.gyroColumns == GyroColumns::FromFirstSample)
        return std::nullopt;
    return writeColumnNames(m_settings.gyroColumns == GyroColumns::Present);
}

std::optional<FileError> SessionWriter::writeColumnNames(bool gyroColumns)
{
    if (m_columnsWritten)
        return std::nullopt;
    m_columnsWritten = true;
    m_gyroColumns = gyroColumns;
    std::string names = "t_s,ax_g,ay_g,az_g";
    if (gyroColumns)
        names += ",gx_dps,gy_dps,gz_dps";
    names += ",button";
    if (m_settings.sensorColumn)
        names += ",sensor";
    names += '\n';
    return append(names);
}

std::optional<FileError> SessionWriter::checkSample(const dsp::Sample& sample) const
{
    if (!std::isfinite(sample.tS) || !sample.accelG.allFinite() || (m_gyroColumns && !sample.gyroDps.allFinite()))
        return invalidSample("not finite");
    if (sample.tS < m_lastTimeS)
        return invalidSample("time goes backwards (" + shortestText(sample.tS) + " s after "
                             + shortestText(m_lastTimeS) + " s)");
    if (sample.sensor > 15)
        return invalidSample("sensor " + std::to_string(sample.sensor) + " is above 15");
    // A session is 6-axis or not from its header on; mixing the two would lose readings silently.
    if (sample.hasGyro != m_gyroColumns)
        return invalidSample(m_gyroColumns ? "no gyroscope reading in a session with gyro columns"
                                           : "a gyroscope reading in a session without gyro columns");
    return std::nullopt;
}

std::optional<FileError> SessionWriter::write(const dsp::Sample& sample)
{
    if (std::optional<FileError> problem = notWritable())
        return problem;
    if (!m_columnsWritten) {
        if (std::optional<FileError> problem = writeColumnNames(sample.hasGyro))
            return problem;
    }
    if (std::optional<FileError> problem = checkSample(sample))
        return problem;

    std::array<char, kRowScratchBytes> row{};
    char* cursor = row.data();
    char* const end = row.data() + row.size() - 8;   // room for ",b,15\n"
    bool fits = appendFixed(cursor, end, sample.tS, m_settings.timeDecimals);
    for (Eigen::Index axis = 0; axis < 3 && fits; ++axis) {
        *cursor++ = ',';
        fits = appendFixed(cursor, end, sample.accelG[axis], m_settings.accelDecimals);
    }
    for (Eigen::Index axis = 0; axis < 3 && fits && m_gyroColumns; ++axis) {
        *cursor++ = ',';
        fits = appendFixed(cursor, end, sample.gyroDps[axis], m_settings.gyroDecimals);
    }
    if (!fits)
        return invalidSample("a value is too large to print");
    *cursor++ = ',';
    *cursor++ = sample.button ? '1' : '0';
    if (m_settings.sensorColumn) {
        *cursor++ = ',';
        if (sample.sensor >= 10)
            *cursor++ = '1';
        *cursor++ = static_cast<char>('0' + sample.sensor % 10);
    }
    *cursor++ = '\n';
    if (std::optional<FileError> problem = append(std::string_view(row.data(), static_cast<std::size_t>(cursor - row.data()))))
        return problem;
    m_lastTimeS = sample.tS;
    ++m_samples;
    return std::nullopt;
}

std::optional<FileError> SessionWriter::writeGap(double fromS, double toS)
{
    if (std::optional<FileError> problem = notWritable())
        return problem;
    if (!std::isfinite(fromS) || !std::isfinite(toS))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "gap times must be finite");
    return append("# " + std::string(session_key::kGap) + ": " + fixedText(fromS, m_settings.timeDecimals) + " "
                  + fixedText(toS, m_settings.timeDecimals) + "\n");
}

std::optional<FileError> SessionWriter::writeReference(double tS)
{
    if (std::optional<FileError> problem = notWritable())
        return problem;
    if (!std::isfinite(tS))
        return makeFileError(FileErrorKind::InvalidValue, m_path, 0, "reference time must be finite");
    return append("# " + std::string(session_key::kReference) + ": " + fixedText(tS, m_settings.timeDecimals) + "\n");
}

std::optional<FileError> SessionWriter::append(std::string_view text)
{
    if (m_used + text.size() > m_buffer.size()) {
        if (std::optional<FileError> problem = flush())
            return problem;
    }
    if (text.size() > m_buffer.size())
        return writeAll(text.data(), text.size());
    std::memcpy(m_buffer.data() + m_used, text.data(), text.size());
    m_used += text.size();
    return std::nullopt;
}

std::optional<FileError> SessionWriter::writeAll(const char* data, std::size_t size)
{
    while (size > 0) {
        const ssize_t written = ::write(m_fd, data, size);
        if (written < 0) {
            if (errno == EINTR)
                continue;
            m_error = systemError(FileErrorKind::WriteFailed, "cannot write", errno);
            return m_error;
        }
        if (written == 0) {
            m_error = makeFileError(FileErrorKind::WriteFailed, m_path, 0, "cannot write: the device accepts no data");
            return m_error;
        }
        data += written;
        size -= static_cast<std::size_t>(written);
    }
    return std::nullopt;
}

std::optional<FileError> SessionWriter::flush()
{
    if (std::optional<FileError> problem = notWritable())
        return problem;
    if (m_used == 0)
        return std::nullopt;
    const std::size_t used = m_used;
    m_used = 0;   // on failure the rows are lost either way; the error says so
    return writeAll(m_buffer.data(), used);
}

std::optional<FileError> SessionWriter::sync()
{
    if (std::optional<FileError> problem = flush())
        return problem;
    if (::fsync(m_fd) != 0) {
        // Pipes and character devices cannot be synchronised; there is nothing to wait for.
        if (errno == EINVAL || errno == EROFS || errno == ENOTSUP)
            return std::nullopt;
        m_error = systemError(FileErrorKind::SyncFailed, "cannot sync to disk", errno);
        return m_error;
    }
    return std::nullopt;
}

std::optional<FileError> SessionWriter::close()
{
    if (!isOpen())
        return m_error;
    // No sample came to decide: the file still gets its column names, so it reads as a session.
    std::optional<FileError> problem = notWritable() ? std::nullopt : writeColumnNames(false);
    if (!problem)
        problem = sync();
    if (::close(m_fd) != 0 && !problem && errno != EINTR) {
        m_error = systemError(FileErrorKind::WriteFailed, "cannot close", errno);
        problem = m_error;
    }
    m_fd = -1;
    m_buffer.clear();
    m_buffer.shrink_to_fit();
    return problem ? problem : m_error;
}

} // namespace accelnav::io
