#pragma once

// Streaming reader of session files (docs/formats.md §2). It pulls one sample at a time through a
// fixed buffer, so an eight-hour session takes no more memory than a short one, and it
// parses numbers with std::from_chars without allocating per line.

#include "dsp/types.h"
#include "io/file_error.h"
#include "io/session_format.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace accelnav::io {

/// What the reader does with a bad data row.
enum class BadLinePolicy {
    Stop,   ///< the first bad row ends the read with an error (accelnav-cli process)
    Skip,   ///< bad rows are skipped and reported as warnings
};

/// Reads a session file sample by sample: open(), then next() until it returns false,
/// then error() tells whether the end was the end of the data or a problem.
class SessionReader final {
public:
    struct Settings {
        BadLinePolicy badLines = BadLinePolicy::Stop;
        std::size_t bufferBytes = 256 * 1024;     ///< read buffer; also the longest line accepted, bytes
        std::size_t maxKeptWarnings = 100;        ///< warnings kept for display; all are counted
        std::size_t rateProbeSamples = 256;       ///< samples read ahead to estimate a missing sample rate
    };

    struct Diagnostics {
        std::int64_t lines = 0;           ///< physical lines read so far
        std::int64_t samples = 0;         ///< samples delivered or waiting to be delivered
        std::int64_t skippedLines = 0;    ///< bad rows skipped under BadLinePolicy::Skip
        std::int64_t commentLines = 0;    ///< '#' lines after the header
        std::int64_t gapMarkers = 0;      ///< "# gap:" comments among them
        std::int64_t referenceMarkers = 0;///< "# reference:" lines, in the metadata or among the comments
        std::int64_t warnings = 0;        ///< all warnings, kept or not
        /// Rows whose time equals the previous row's, delivered as they are (x-io files
        /// repeat about one row in 80; docs/formats.md §2.6).
        std::int64_t repeatedTimeStamps = 0;
    };

    SessionReader();
    explicit SessionReader(const Settings& settings);
    ~SessionReader();
    SessionReader(const SessionReader&) = delete;
    SessionReader& operator=(const SessionReader&) = delete;

    /// Opens a file and reads its metadata and header; false with error() set if that fails.
    [[nodiscard]] bool open(const std::string& path);
    /// Reads from bytes in memory (tests, fuzzers, a session pasted into the console);
    /// name stands for the file name in messages.
    [[nodiscard]] bool openBytes(std::string bytes, const std::string& name);
    void close();

    /// The next sample; false at the end of the data or on an error (see error()).
    [[nodiscard]] bool next(dsp::Sample& out);

    /// The problem that ended the read, if any.
    [[nodiscard]] const std::optional<FileError>& error() const { return m_error; }
    /// The first Settings::maxKeptWarnings warnings; diagnostics().warnings counts all.
    [[nodiscard]] const std::vector<FileWarning>& warnings() const { return m_warnings; }

    [[nodiscard]] const SessionMetadata& metadata() const { return m_metadata; }
    /// The metadata's sample_rate_hz, else the estimate from the first samples, else 0.
    [[nodiscard]] double sampleRateHz() const { return m_sampleRateHz; }
    [[nodiscard]] bool sampleRateEstimated() const { return m_sampleRateEstimated; }
    [[nodiscard]] bool hasButtonColumn() const { return m_buttonColumn >= 0; }
    [[nodiscard]] bool hasSensorColumn() const { return m_sensorColumn >= 0; }
    /// The file has gx_dps, gy_dps, gz_dps (or x-io's gyroscope columns): every sample has hasGyro set.
    [[nodiscard]] bool hasGyroColumns() const { return m_hasGyro; }
    /// Which layout the header showed (accelnav's own or one of x-io's, docs/formats.md §2.6).
    [[nodiscard]] SessionLayout layout() const { return m_layout; }
    /// Column names of the header in file order.
    [[nodiscard]] const std::vector<std::string>& columns() const { return m_columnNames; }
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const std::string& fileName() const { return m_fileName; }
    /// The "# reference: T" times read so far, in file order (complete once next() returned false).
    [[nodiscard]] const std::vector<double>& referenceTimesS() const { return m_referenceTimesS; }

private:
    enum class LineStatus { Line, End, Failed };
    enum class RowStatus { Sample, Skip, Stop, Truncated };

    void resetState();
    bool start();
    LineStatus nextLine(std::string_view& line);
    bool refill();
    bool readHeader();
    bool parseMetadataLine(std::string_view body);
    /// Keeps the time of a "# reference:" line; false (an error) or a warning when it is not a number.
    bool noteReference(std::string_view value);
    bool parseHeaderLine(std::string_view line);
    /// Gives each column its role by name for the layout the names show; false on a duplicate.
    bool assignRoles();
    /// Refuses a header without the time and the three accelerations, or with only some gyro axes.
    bool checkRequiredColumns(std::string_view line);
    /// Why the time column may be missing, for its refusal (empty when nothing more is known).
    [[nodiscard]] std::string missingTimeHint(std::size_t missing) const;
    RowStatus parseRow(std::string_view line, dsp::Sample& out);
    /// A row with too many or too few fields: a truncated last line ends the data.
    RowStatus wrongFieldCount(std::size_t fieldCount);
    /// One field of a data row into `sample`; Sample when it was good.
    /// timeField gets the time as written (µs for x-IMU3), sample.tS the time in seconds.
    RowStatus parseField(std::size_t column, std::string_view field, dsp::Sample& sample, double& timeField);
    /// Reports a bad row: Skip when the settings allow it, Stop otherwise.
    RowStatus skipOrStop(FileErrorKind kind, std::string reason);
    bool readRow(dsp::Sample& out);
    void probeSampleRate();
    void finishData();
    bool checkText(std::string_view line);
    /// Reports a bad line: true when the policy says to go on (it became a warning).
    bool reportBadLine(FileErrorKind kind, std::string reason);
    void addWarning(FileErrorKind kind, std::int64_t line, std::string reason);
    void fail(FileErrorKind kind, std::int64_t line, std::string reason);

    Settings m_settings;
    std::string m_fileName;
    std::FILE* m_file = nullptr;
    std::string m_memory;             // openBytes() source
    std::size_t m_memoryPos = 0;
    bool m_fromMemory = false;

    std::vector<char> m_buffer;
    std::size_t m_begin = 0;          // first unread byte in m_buffer
    std::size_t m_end = 0;            // one past the last valid byte
    std::int64_t m_bufferOffset = 0;  // file offset of m_buffer[0]
    bool m_eof = false;
    bool m_atStart = true;            // a BOM may still come
    bool m_lineUnterminated = false;  // the line just returned had no '\n'
    std::int64_t m_lineOffset = 0;    // file offset of the line just returned

    SessionMetadata m_metadata;
    std::vector<std::string> m_columnNames;
    enum class Role : std::uint8_t { Ignored, Time, Ax, Ay, Az, Gx, Gy, Gz, Button, Sensor };
    struct NamedRole {
        std::string_view name;   // empty: no such column in this layout
        Role role = Role::Ignored;
    };
    using KnownColumns = std::array<NamedRole, 9>;
    std::vector<Role> m_roles;
    KnownColumns m_known{};               // the layout's column names, see assignRoles()
    std::array<bool, 9> m_found{};        // which of them the header has
    SessionLayout m_layout = SessionLayout::Accelnav;
    double m_secondsPerTimeUnit = 1.0;    // x-IMU3 stamps are in microseconds
    bool m_hasGyro = false;
    double m_lastTimeField = 0.0;         // the previous row's time as written, for messages
    int m_buttonColumn = -1;
    int m_sensorColumn = -1;
    std::size_t m_columnCount = 0;

    std::vector<dsp::Sample> m_pending;   // read ahead by probeSampleRate()
    std::size_t m_pendingPos = 0;
    bool m_dataEnded = false;             // no more rows will be read from the source
    bool m_inHeader = true;               // still before the first data row
    double m_lastTimeS = 0.0;
    bool m_haveLastTime = false;
    double m_sampleRateHz = 0.0;
    bool m_sampleRateEstimated = false;

    std::optional<FileError> m_error;
    std::vector<FileWarning> m_warnings;
    std::vector<double> m_referenceTimesS;
    Diagnostics m_diagnostics;
};

/// A whole session in memory, for short recordings (calibration, review, tests).
struct SessionData {
    SessionMetadata metadata;
    double sampleRateHz = 0.0;
    bool sampleRateEstimated = false;
    bool hasButtonColumn = false;
    bool hasSensorColumn = false;
    bool hasGyro = false;                 ///< the samples carry gyroDps (SessionReader::hasGyroColumns)
    SessionLayout layout = SessionLayout::Accelnav;
    std::int64_t repeatedTimeStamps = 0;  ///< rows repeating the previous time stamp
    std::vector<dsp::Sample> samples;
    std::vector<FileWarning> warnings;
    std::vector<double> referenceTimesS;   ///< "# reference: T" lines, in file order
    std::optional<FileError> error;   ///< set when the read stopped on a problem
};

/// Reads every sample of a session; on an error the samples before it are kept.
[[nodiscard]] SessionData readSession(const std::string& path, const SessionReader::Settings& settings = {});

} // namespace accelnav::io
