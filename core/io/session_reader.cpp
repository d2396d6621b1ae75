#include "io/session_reader.h"

#include "dsp/statistics.h"
#include "io/text_fields.h"


#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace accelnav::io {

namespace {

constexpr std::size_t kMinBufferBytes = 64;
/// No accelerometer session runs at a megahertz; above it the pipeline's windows
/// (seconds × rate samples) stop being countable, so a larger rate is refused.
constexpr double kMaxSampleRateHz = 1.0e6;
/// Nor below a millihertz, where the same windows round to nothing and the filter's
/// cut-off underflows.
constexpr double kMinSampleRateHz = 1.0e-3;

} // namespace

SessionReader::SessionReader()
    : SessionReader(Settings{})
{
}

SessionReader::SessionReader(const Settings& settings)
    : m_settings(settings)
{
}

SessionReader::~SessionReader()
{
    close();
}

void SessionReader::resetState()
{
    m_buffer.assign(std::max(m_settings.bufferBytes, kMinBufferBytes), '\0');
    m_begin = 0;
    m_end = 0;
    m_bufferOffset = 0;
    m_eof = false;
    m_atStart = true;
    m_lineUnterminated = false;
    m_lineOffset = 0;
    m_metadata = SessionMetadata{};
    m_columnNames.clear();
    m_roles.clear();
    m_buttonColumn = -1;
    m_sensorColumn = -1;
    m_columnCount = 0;
    m_known = {};
    m_found = {};
    m_layout = SessionLayout::Accelnav;
    m_secondsPerTimeUnit = 1.0;
    m_hasGyro = false;
    m_lastTimeField = 0.0;
    m_pending.clear();
    m_pendingPos = 0;
    m_dataEnded = false;
    m_lastTimeS = 0.0;
    m_haveLastTime = false;
    m_sampleRateHz = 0.0;
    m_sampleRateEstimated = false;
    m_error.reset();
    m_warnings.clear();
    m_referenceTimesS.clear();
    m_diagnostics = Diagnostics{};
    m_inHeader = true;
}

bool SessionReader::start()
{
    if (!readHeader()) {
        m_dataEnded = true;
        return false;
    }
    m_inHeader = false;
    if (m_metadata.sampleRateHz) {
        m_sampleRateHz = *m_metadata.sampleRateHz;
    } else {
        probeSampleRate();
    }
    return true;
}

bool SessionReader::readHeader()
{
    bool sawContent = false;
    for (;;) {
        std::string_view line;
        const LineStatus status = nextLine(line);
        if (status == LineStatus::Failed)
            return false;
        if (status == LineStatus::End) {
            if (!sawContent)
                fail(FileErrorKind::EmptyFile, 0, "empty file");
            else
                fail(FileErrorKind::MissingHeader, 0, "missing header line: the file ends before the column names");
            return false;
        }
        if (!checkText(line))
            return false;
        const std::string_view text = trimBlanks(line);
        if (text.empty())
            continue;
        sawContent = true;
        if (text.front() == '#') {
            if (!parseMetadataLine(text.substr(1)))
                return false;
            continue;
        }
        return parseHeaderLine(line);
    }
}

bool SessionReader::parseMetadataLine(std::string_view body)
{
    const std::string_view text = trimBlanks(body);
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos)
        return true;   // a plain comment
    const std::string_view key = trimBlanks(text.substr(0, colon));
    const std::string_view value = trimBlanks(text.substr(colon + 1));
    if (key.empty())
        return true;
    m_metadata.entries.emplace_back(std::string(key), std::string(value));

    if (key == session_key::kFormat) {
        int version = 0;
        if (!parseInteger(value, version))
            return reportBadLine(FileErrorKind::BadMetadata,
                                 "accelnav-session must be an integer, found " + quotedForMessage(value));
        if (version != kSessionFormatVersion) {
            fail(FileErrorKind::UnsupportedVersion, m_diagnostics.lines,
                 "unsupported session format version " + std::to_string(version) + " (this build reads "
                     + std::to_string(kSessionFormatVersion) + ")");
            return false;
        }
        m_metadata.formatVersion = version;
    } else if (key == session_key::kSampleRateHz || key == session_key::kRangeG || key == session_key::kGyroRangeDps) {
        double number = 0.0;
        if (parseNumber(value, number) != NumberStatus::Ok || number <= 0.0)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be a positive number, found " + quotedForMessage(value));
        if (key == session_key::kSampleRateHz && number > kMaxSampleRateHz)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be at most "
                                     + std::to_string(static_cast<long long>(kMaxSampleRateHz)) + " Hz, found "
                                     + quotedForMessage(value));
        if (key == session_key::kSampleRateHz && number < kMinSampleRateHz)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be at least 0.001 Hz, found " + quotedForMessage(value));
        if (key == session_key::kSampleRateHz)
            m_metadata.sampleRateHz = number;
        else if (key == session_key::kRangeG)
            m_metadata.rangeG = number;
        else
            m_metadata.gyroRangeDps = number;
    } else if (key == session_key::kDevice) {
        m_metadata.device = std::string(value);
    } else if (key == session_key::kReference) {
        return noteReference(value);
    } else if (key == session_key::kGround && value != session_key::kGroundLevel && value != session_key::kGroundSloped) {
        return reportBadLine(FileErrorKind::BadMetadata,
                             std::string(key) + " must be level or sloped, found " + quotedForMessage(value));
    }
    return true;
}

bool SessionReader::noteReference(std::string_view value)
{
    ++m_diagnostics.referenceMarkers;
    double tS = 0.0;
    if (parseNumber(value, tS) != NumberStatus::Ok)
        return reportBadLine(FileErrorKind::BadMetadata,
                             std::string(session_key::kReference) + " must be a time in seconds, found " + quotedForMessage(value));
    m_referenceTimesS.push_back(tS);
    return true;
}

bool SessionReader::parseHeaderLine(std::string_view line)
{
    std::size_t pos = 0;
    for (;;) {
        const std::size_t comma = line.find(',', pos);
        std::string_view name = trimBlanks(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
            name = name.substr(1, name.size() - 2);
        m_columnNames.emplace_back(name);
        if (comma == std::string_view::npos)
            break;
        pos = comma + 1;
    }
    m_columnCount = m_columnNames.size();
    m_roles.assign(m_columnCount, Role::Ignored);
    return assignRoles() && checkRequiredColumns(line);
}

bool SessionReader::assignRoles()
{
    const auto hasColumn = [this](std::string_view name) {
        return std::find(m_columnNames.begin(), m_columnNames.end(), name) != m_columnNames.end();
    };
    // accelnav's own t_s wins; otherwise x-io's time column tells which of its exports this is.
    m_layout = SessionLayout::Accelnav;
    if (!hasColumn(session_column::kTimeS)) {
        if (hasColumn(xio_column::kNgimuTimeS))
            m_layout = SessionLayout::XioNgimu;
        else if (hasColumn(xio_column::kXimu3TimeUs))
            m_layout = SessionLayout::Ximu3;
    }
    m_secondsPerTimeUnit = m_layout == SessionLayout::Ximu3 ? 1.0e-6 : 1.0;

    // In the order checkRequiredColumns() relies on: time, ax, ay, az, gx, gy, gz, the optional ones.
    const KnownColumns accelnav = {{
        {session_column::kTimeS, Role::Time},   {session_column::kAxG, Role::Ax},
        {session_column::kAyG, Role::Ay},       {session_column::kAzG, Role::Az},
        {session_column::kGxDps, Role::Gx},     {session_column::kGyDps, Role::Gy},
        {session_column::kGzDps, Role::Gz},     {session_column::kButton, Role::Button},
        {session_column::kSensor, Role::Sensor},
    }};
    const KnownColumns xio = {{
        {m_layout == SessionLayout::Ximu3 ? xio_column::kXimu3TimeUs : xio_column::kNgimuTimeS, Role::Time},
        {xio_column::kAccelX, Role::Ax},
        {xio_column::kAccelY, Role::Ay},
        {xio_column::kAccelZ, Role::Az},
        {xio_column::kGyroX, Role::Gx},
        {xio_column::kGyroY, Role::Gy},
        {xio_column::kGyroZ, Role::Gz},
        {{}, Role::Ignored},   // x-io's files have no button and no sensor column
        {{}, Role::Ignored},
    }};
    m_known = m_layout == SessionLayout::Accelnav ? accelnav : xio;
    m_found = {};
    for (std::size_t column = 0; column < m_columnCount; ++column) {
        for (std::size_t k = 0; k < m_known.size(); ++k) {
            if (m_known[k].name.empty() || m_columnNames[column] != m_known[k].name)
                continue;
            if (m_found[k]) {
                fail(FileErrorKind::DuplicateColumn, m_diagnostics.lines,
                     "duplicate column " + quotedForMessage(m_known[k].name));
                return false;
            }
            m_found[k] = true;
            const Role role = m_known[k].role;
            m_roles[column] = role;
            if (role == Role::Button)
                m_buttonColumn = static_cast<int>(column);
            if (role == Role::Sensor)
                m_sensorColumn = static_cast<int>(column);
        }
    }
    return true;
}

std::string SessionReader::missingTimeHint(std::size_t missing) const
{
    // x-io's sensor columns under neither of its time columns: an older x-IMU export, whose
    // first column counts packets (several kinds share the counter), or a file cut down.
    const bool xioSensors = std::any_of(m_columnNames.begin(), m_columnNames.end(), [](const std::string& name) {
        return name == xio_column::kAccelX || name == xio_column::kGyroX;
    });
    if (missing != 0 || m_layout != SessionLayout::Accelnav || !xioSensors)
        return {};
    return std::string(": x-io's sensor columns without its time, ") + quotedForMessage(xio_column::kNgimuTimeS) + " or "
        + quotedForMessage(xio_column::kXimu3TimeUs) + " (an x-IMU's 'Packet number' counts packets, not time)";
}

bool SessionReader::checkRequiredColumns(std::string_view line)
{
    // m_known holds time, ax, ay, az, gx, gy, gz, then the optional columns.
    for (std::size_t k = 0; k < 4; ++k) {
        if (m_found[k])
            continue;
        double number = 0.0;
        const std::string_view first = line.substr(0, line.find(','));
        if (parseNumber(first, number) != NumberStatus::NotNumber) {
            fail(FileErrorKind::MissingHeader, m_diagnostics.lines,
                 "missing header line: found a data row where the column names should be");
        } else {
            fail(FileErrorKind::MissingColumn, m_diagnostics.lines,
                 "missing required column " + quotedForMessage(m_known[k].name) + missingTimeHint(k));
        }
        return false;
    }
    const int gyroAxes = static_cast<int>(m_found[4]) + static_cast<int>(m_found[5]) + static_cast<int>(m_found[6]);
    if (gyroAxes != 0 && gyroAxes != 3) {
        std::string missing;
        for (std::size_t k = 4; k < 7; ++k) {
            if (!m_found[k])
                missing += (missing.empty() ? "" : ", ") + quotedForMessage(m_known[k].name);
        }
        fail(FileErrorKind::MissingColumn, m_diagnostics.lines,
             "incomplete gyroscope columns: " + missing + " missing (a gyroscope needs all three axes or none)");
        return false;
    }
    m_hasGyro = gyroAxes == 3;
    return true;
}

void SessionReader::probeSampleRate()
{
    // seed §3.8 integrates with the sample period, so a missing rate is estimated from the
    // first samples' steps: their median, robust to a gap or a duplicated stamp, refined as the
    // mean of the steps near it (stamps printed to 6 decimals alternate between 8333 and 8334 µs
    // at 120 Hz; 1 ms stamps at 400 Hz between 2 and 3 ms).
    const std::size_t wanted = std::max<std::size_t>(m_settings.rateProbeSamples, 2);
    m_pending.reserve(wanted);
    dsp::Sample sample;
    while (m_pending.size() < wanted && readRow(sample))
        m_pending.push_back(sample);

    const std::vector<double> stepsS = dsp::forwardStepsS(m_pending);
    if (stepsS.empty()) {
        addWarning(FileErrorKind::SampleRateEstimated, 0,
                   "sample_rate_hz missing and too few time steps to estimate it");
        return;
    }
    const double periodS = dsp::periodOfStepsS(stepsS);
    const double estimateHz = periodS > 0.0 ? 1.0 / periodS : 0.0;
    if (!(estimateHz >= kMinSampleRateHz && estimateHz <= kMaxSampleRateHz)) {
        // Steps too small (or stamps too far apart) to stand for a sampling rate.
        addWarning(FileErrorKind::SampleRateEstimated, 0,
                   "sample_rate_hz missing and the time steps (median " + shortestNumber(dsp::median(stepsS))
                       + " s) give no usable rate");
        return;
    }
    m_sampleRateHz = estimateHz;
    m_sampleRateEstimated = true;
    std::array<char, 32> rate{};
    const std::to_chars_result printed = std::to_chars(rate.data(), rate.data() + rate.size(), m_sampleRateHz,
                                                       std::chars_format::general, 7);
    addWarning(FileErrorKind::SampleRateEstimated, 0,
               "sample_rate_hz missing: estimated " + std::string(rate.data(), printed.ptr) + " Hz from "
                   + std::to_string(m_pending.size()) + " samples");
}

bool SessionReader::next(dsp::Sample& out)
{
    if (m_pendingPos < m_pending.size()) {
        out = m_pending[m_pendingPos++];
        if (m_pendingPos == m_pending.size()) {
            m_pending.clear();
            m_pendingPos = 0;
        }
        return true;
    }
    return readRow(out);
}

bool SessionReader::readRow(dsp::Sample& out)
{
    if (m_dataEnded)
        return false;
    for (;;) {
        std::string_view line;
        const LineStatus status = nextLine(line);
        if (status == LineStatus::Failed) {
            m_dataEnded = true;
            return false;
        }
        if (status == LineStatus::End) {
            finishData();
            return false;
        }
        if (!checkText(line)) {
            m_dataEnded = true;
            return false;
        }
        const std::string_view text = trimBlanks(line);
        if (text.empty())
            continue;
        if (text.front() == '#') {
            // Comments after the header are allowed; gap and reference markers are among them.
            ++m_diagnostics.commentLines;
            const std::string_view body = trimBlanks(text.substr(1));
            if (body.substr(0, session_key::kGap.size()) == session_key::kGap
                && body.substr(session_key::kGap.size(), 1) == ":")
                ++m_diagnostics.gapMarkers;
            if (body.substr(0, session_key::kReference.size()) == session_key::kReference
                && body.substr(session_key::kReference.size(), 1) == ":"
                && !noteReference(trimBlanks(body.substr(session_key::kReference.size() + 1)))) {
                m_dataEnded = true;
                return false;
            }
            continue;
        }
        switch (parseRow(line, out)) {
        case RowStatus::Sample:
            ++m_diagnostics.samples;
            return true;
        case RowStatus::Skip:
            continue;
        case RowStatus::Stop:
            m_dataEnded = true;
            return false;
        case RowStatus::Truncated:
            finishData();
            return false;
        }
    }
}

SessionReader::RowStatus SessionReader::parseRow(std::string_view line, dsp::Sample& out)
{
    const std::size_t fieldCount = 1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (fieldCount != m_columnCount)
        return wrongFieldCount(fieldCount);
    dsp::Sample sample;
    sample.hasGyro = m_hasGyro;
    double timeField = 0.0;
    std::size_t pos = 0;
    for (std::size_t column = 0; column < m_columnCount; ++column) {
        const std::size_t comma = line.find(',', pos);
        const std::string_view field =
            line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
        pos = comma == std::string_view::npos ? line.size() : comma + 1;
        if (m_roles[column] == Role::Ignored)
            continue;
        const RowStatus status = parseField(column, field, sample, timeField);
        if (status != RowStatus::Sample)
            return status;
    }
    if (m_haveLastTime && sample.tS < m_lastTimeS) {
        const std::string_view timeName =
            m_layout == SessionLayout::Accelnav ? session_column::kTimeS : m_known[0].name;
        return skipOrStop(FileErrorKind::DecreasingTime, "time goes backwards: " + std::string(timeName) + " "
                                                             + shortestNumber(timeField) + " after "
                                                             + shortestNumber(m_lastTimeField));
    }
    // Equal stamps are allowed (docs/formats.md §2.2) and delivered as they are; x-io's
    // files have many, so they are counted and summed up in one warning at the end.
    if (m_haveLastTime && sample.tS == m_lastTimeS)
        ++m_diagnostics.repeatedTimeStamps;
    m_lastTimeS = sample.tS;
    m_lastTimeField = timeField;
    m_haveLastTime = true;
    out = sample;
    return RowStatus::Sample;
}

SessionReader::RowStatus SessionReader::skipOrStop(FileErrorKind kind, std::string reason)
{
    return reportBadLine(kind, std::move(reason)) ? RowStatus::Skip : RowStatus::Stop;
}

SessionReader::RowStatus SessionReader::wrongFieldCount(std::size_t fieldCount)
{
    if (m_lineUnterminated && fieldCount < m_columnCount) {
        // What a crash during recording leaves: keep what came before, invent nothing.
        addWarning(FileErrorKind::TruncatedLastLine, m_diagnostics.lines,
                   "truncated last line: " + std::to_string(fieldCount) + " of " + std::to_string(m_columnCount)
                       + " fields and no final newline; the line is ignored");
        return RowStatus::Truncated;
    }
    return skipOrStop(FileErrorKind::WrongFieldCount,
                      "expected " + std::to_string(m_columnCount) + " fields, found " + std::to_string(fieldCount));
}

SessionReader::RowStatus SessionReader::parseField(std::size_t column, std::string_view field, dsp::Sample& sample,
                                                  double& timeField)
{
    double value = 0.0;
    const NumberStatus status = parseNumber(field, value);
    const bool lastField = column + 1 == m_columnCount;
    if (status == NumberStatus::NotNumber && lastField && m_lineUnterminated) {
        addWarning(FileErrorKind::TruncatedLastLine, m_diagnostics.lines,
                   "truncated last line: field " + std::to_string(column + 1) + " (" + m_columnNames[column]
                       + ") is incomplete (" + quotedForMessage(trimBlanks(field))
                       + ") and there is no final newline; the line is ignored");
        return RowStatus::Truncated;
    }
    const Role role = m_roles[column];
    const auto shown = [field] { return quotedForMessage(trimBlanks(field)); };   // only for messages
    switch (role) {
    case Role::Time:
    case Role::Ax:
    case Role::Ay:
    case Role::Az:
    case Role::Gx:
    case Role::Gy:
    case Role::Gz: {
        const auto where = [this, column] {
            return "field " + std::to_string(column + 1) + " (" + m_columnNames[column] + ")";
        };
        if (status == NumberStatus::NotNumber)
            return skipOrStop(FileErrorKind::NonNumeric, where() + " is not a number: " + shown());
        if (status == NumberStatus::NotFinite)
            return skipOrStop(FileErrorKind::NonFinite, where() + " is not finite: " + shown());
        if (status == NumberStatus::OutOfRange)
            return skipOrStop(FileErrorKind::NonFinite, where() + " is out of range: " + shown());
        if (role == Role::Time) {
            timeField = value;
            sample.tS = value * m_secondsPerTimeUnit;
        } else if (role == Role::Ax || role == Role::Ay || role == Role::Az) {
            sample.accelG[role == Role::Ax ? 0 : role == Role::Ay ? 1 : 2] = value;
        } else {
            sample.gyroDps[role == Role::Gx ? 0 : role == Role::Gy ? 1 : 2] = value;
        }
        break;
    }
    case Role::Button:
        if (status != NumberStatus::Ok || (value != 0.0 && value != 1.0))
            return skipOrStop(FileErrorKind::BadButton, "button must be 0 or 1, found " + shown());
        sample.button = value == 1.0;
        break;
    case Role::Sensor:
        if (status != NumberStatus::Ok || value < 0.0 || value > 15.0 || value != std::floor(value))
            return skipOrStop(FileErrorKind::BadSensor, "sensor must be an integer from 0 to 15, found " + shown());
        sample.sensor = static_cast<std::uint8_t>(value);
        break;
    case Role::Ignored:
        break;
    }
    return RowStatus::Sample;
}

void SessionReader::finishData()
{
    m_dataEnded = true;
    if (m_diagnostics.samples == 0 && !m_error)
        addWarning(FileErrorKind::NoSamples, 0, "no data rows after the header");
    // accelnav's own files are read exactly as before; for x-io's the repeats are worth a word.
    if (m_layout != SessionLayout::Accelnav && m_diagnostics.repeatedTimeStamps > 0 && !m_error)
        addWarning(FileErrorKind::RepeatedTimeStamps, 0,
                   std::to_string(m_diagnostics.repeatedTimeStamps)
                       + (m_diagnostics.repeatedTimeStamps == 1 ? " row repeats" : " rows repeat")
                       + " the previous time stamp (kept as they are)");
}

bool SessionReader::reportBadLine(FileErrorKind kind, std::string reason)
{
    // Before the data a problem means the file is not a session at all, whatever the
    // policy; only an unusable metadata value may be passed over there.
    const bool fatal = m_settings.badLines == BadLinePolicy::Stop
                    || (m_inHeader && kind != FileErrorKind::BadMetadata);
    if (fatal) {
        fail(kind, m_diagnostics.lines, std::move(reason));
        m_error->byteOffset = m_lineOffset;
        return false;
    }
    ++m_diagnostics.skippedLines;
    addWarning(kind, m_diagnostics.lines, std::move(reason));
    return true;
}

void SessionReader::addWarning(FileErrorKind kind, std::int64_t line, std::string reason)
{
    ++m_diagnostics.warnings;
    if (m_warnings.size() >= m_settings.maxKeptWarnings)
        return;
    m_warnings.push_back(makeFileError(kind, m_fileName, line, std::move(reason), FileSeverity::Warning));
    m_warnings.back().byteOffset = line > 0 ? m_lineOffset : -1;
}

void SessionReader::fail(FileErrorKind kind, std::int64_t line, std::string reason)
{
    if (m_error)
        return;   // the first problem is the one to report
    m_error = makeFileError(kind, m_fileName, line, std::move(reason));
}

SessionData readSession(const std::string& path, const SessionReader::Settings& settings)
{
    SessionData data;
    SessionReader reader(settings);
    const bool opened = reader.open(path);
    data.metadata = reader.metadata();
    if (opened) {
        dsp::Sample sample;
        while (reader.next(sample))
            data.samples.push_back(sample);
    }
    data.sampleRateHz = reader.sampleRateHz();
    data.sampleRateEstimated = reader.sampleRateEstimated();
    data.hasButtonColumn = reader.hasButtonColumn();
    data.hasSensorColumn = reader.hasSensorColumn();
    data.hasGyro = reader.hasGyroColumns();
    data.layout = reader.layout();
    data.repeatedTimeStamps = reader.diagnostics().repeatedTimeStamps;
    data.warnings = reader.warnings();
    data.referenceTimesS = reader.referenceTimesS();
    data.error = reader.error();
    return data;
}

} // namespace accelnav::io
