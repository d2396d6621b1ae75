#pragma once

// Writer of session files (docs/formats.md §2): the metadata header, the column names, then one
// row per sample through a buffer. Every failure of the operating system comes back as
// a FileError; nothing is thrown.

#include "dsp/types.h"
#include "io/file_error.h"
#include "io/session_format.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelnav::io {

/// Writes a session sample by sample; call close() to learn whether all of it reached the disk.
class SessionWriter final {
public:
    /// Whether the session has the gyroscope columns gx_dps,gy_dps,gz_dps (docs/formats.md §2.2).
    enum class GyroColumns : std::uint8_t {
        Absent,           ///< t_s,ax_g,ay_g,az_g,button: an accelerometer-only session (as before)
        Present,          ///< the three gyro columns after az_g; every sample must have hasGyro
        FromFirstSample,  ///< decided by the first sample's hasGyro; the column line waits for it
    };

    struct Settings {
        bool sensorColumn = false;            ///< add the sensor column (several boards)
        GyroColumns gyroColumns = GyroColumns::Absent;
        int timeDecimals = 6;                 ///< digits after the point of t_s (6 = 1 µs)
        int accelDecimals = 6;                ///< digits after the point of the g columns (6 is exact at 64 counts/g)
        int gyroDecimals = 6;                 ///< digits after the point of the deg/s columns (6 = 1e-6 deg/s)
        std::size_t bufferBytes = 64 * 1024;  ///< bytes gathered before a write to the file
    };

    SessionWriter();
    explicit SessionWriter(const Settings& settings);
    /// Closes the file if still open; errors at that point are lost, so call close() first.
    ~SessionWriter();
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    /// Creates (or truncates) path and writes the header: format, rate, device, range,
    /// gyro range, the other metadata entries, then the column names (with
    /// GyroColumns::FromFirstSample the column names wait for the first sample).
    [[nodiscard]] std::optional<FileError> open(const std::string& path, const SessionMetadata& metadata);
    /// Appends one row. A sample the reader would refuse (non-finite, time going back,
    /// sensor above 15) or one whose hasGyro does not match the columns is not written and
    /// comes back as InvalidValue; the file stays usable.
    [[nodiscard]] std::optional<FileError> write(const dsp::Sample& sample);
    /// Appends "# gap: <from_s> <to_s>", a comment the reader skips, where samples were lost.
    [[nodiscard]] std::optional<FileError> writeGap(double fromS, double toS);
    /// Appends "# reference: <t_s>": the chained position's reference was set at that time.
    [[nodiscard]] std::optional<FileError> writeReference(double tS);
    /// Hands the buffered rows to the operating system.
    [[nodiscard]] std::optional<FileError> flush();
    /// flush() and fsync(): the rows so far survive a crash or a power cut.
    [[nodiscard]] std::optional<FileError> sync();
    /// flush(), fsync() and close; returns the first error of the whole writing, if any.
    [[nodiscard]] std::optional<FileError> close();

    [[nodiscard]] bool isOpen() const { return m_fd >= 0; }
    [[nodiscard]] std::int64_t samplesWritten() const { return m_samples; }
    /// True once the gyro columns are in the header (Present, or FromFirstSample and the first sample had a gyro).
    [[nodiscard]] bool hasGyroColumns() const { return m_gyroColumns; }
    [[nodiscard]] const std::string& path() const { return m_path; }
    /// The first write, flush or sync failure; after one the writer accepts nothing more.
    [[nodiscard]] const std::optional<FileError>& error() const { return m_error; }

private:
    [[nodiscard]] std::optional<FileError> append(std::string_view text);
    /// Writes the column names unless they are written already.
    [[nodiscard]] std::optional<FileError> writeColumnNames(bool gyroColumns);
    [[nodiscard]] std::optional<FileError> checkSample(const dsp::Sample& sample) const;
    [[nodiscard]] std::optional<FileError> writeAll(const char* data, std::size_t size);
    [[nodiscard]] std::optional<FileError> notWritable() const;
    FileError systemError(FileErrorKind kind, const char* what, int errorNumber);
    [[nodiscard]] FileError invalidSample(std::string reason) const;

    Settings m_settings;
    std::string m_path;
    int m_fd = -1;
    std::vector<char> m_buffer;
    std::size_t m_used = 0;
    std::int64_t m_samples = 0;
    double m_lastTimeS = 0.0;
    bool m_columnsWritten = false;
    bool m_gyroColumns = false;
    std::optional<FileError> m_error;
};

} // namespace accelnav::io
