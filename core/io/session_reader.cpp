#include "io/session_reader.h"

#include "dsp/statistics.h"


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
constexpr std::size_t kMaxQuotedChars = 32;

[[nodiscard]] bool isBlank(char c)
{
    return c == ' ' || c == '\t' || c == '\r';
}

[[nodiscard]] std::string_view trim(std::string_view text)
{
    while (!text.empty() && isBlank(text.front()))
        text.remove_prefix(1);
    while (!text.empty() && isBlank(text.back()))
        text.remove_suffix(1);
    return text;
}

/// A field as it appears in a message: quoted, and cut if it is long.
[[nodiscard]] std::string inQuotes(std::string_view field)
{
    std::string text = "'";
    if (field.size() > kMaxQuotedChars) {
        text.append(field.substr(0, kMaxQuotedChars));
        text += "...";
    } else {
        text.append(field);
    }
    text += '\'';
    return text;
}

/// Shortest text that reads back as the same double.
[[nodiscard]] std::string shortest(double value)
{
    std::array<char, 32> buffer{};
    const std::to_chars_result result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

enum class NumberStatus { Ok, NotNumber, NotFinite, OutOfRange };

/// std::from_chars over a trimmed field; a leading '+' is accepted as spreadsheets write it.
/// Plain decimals ("-0.031250") of at most 19 digits whose digits form an integer below
/// 2^53 with at most 22 after the point: m / 10^k of two exact doubles, which IEEE
/// division rounds correctly, so the result is the same double std::from_chars gives
/// (Clinger's fast path). Anything else (exponents, long mantissas) returns false.
[[nodiscard]] bool parsePlainDecimal(std::string_view text, double& out)
{
    static constexpr std::array<double, 23> kPowersOfTen = {
        1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
        1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    constexpr std::uint64_t kMaxExactInteger = std::uint64_t{1} << 53;
    std::size_t i = 0;
    const bool negative = !text.empty() && text[0] == '-';
    if (negative)
        ++i;
    std::uint64_t mantissa = 0;
    int digits = 0;
    int fractionDigits = 0;
    bool point = false;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (c >= '0' && c <= '9') {
            if (++digits > 19)
                return false;
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
            if (point)
                ++fractionDigits;
        } else if (c == '.' && !point) {
            point = true;
        } else {
            return false;
        }
    }
    if (digits == 0 || mantissa > kMaxExactInteger || fractionDigits >= static_cast<int>(kPowersOfTen.size()))
        return false;
    const double value = static_cast<double>(mantissa) / kPowersOfTen[static_cast<std::size_t>(fractionDigits)];
    out = negative ? -value : value;
    return true;
}

[[nodiscard]] NumberStatus parseNumber(std::string_view text, double& out)
{
    if (parsePlainDecimal(text, out))
        return NumberStatus::Ok;
    text = trim(text);
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+')
        text.remove_prefix(1);
    if (text.empty())
        return NumberStatus::NotNumber;
    const char* first = text.data();
    const char* last = first + text.size();
    const std::from_chars_result result = std::from_chars(first, last, out);
    if (result.ec == std::errc::result_out_of_range)
        return NumberStatus::OutOfRange;
    if (result.ec != std::errc() || result.ptr != last)
        return NumberStatus::NotNumber;
    if (!std::isfinite(out))
        return NumberStatus::NotFinite;
    return NumberStatus::Ok;
}

[[nodiscard]] bool parseInteger(std::string_view text, int& out)
{
    text = trim(text);
    const char* first = text.data();
    const char* last = first + text.size();
    const std::from_chars_result result = std::from_chars(first, last, out);
    return !text.empty() && result.ec == std::errc() && result.ptr == last;
}

[[nodiscard]] std::string systemMessage(int errorNumber)
{
    return std::generic_category().message(errorNumber);
}

/// Length of the valid UTF-8 sequence starting at text[i], or 0 if it is not one.
[[nodiscard]] std::size_t utf8SequenceLength(std::string_view text, std::size_t i)
{
    const auto byteAt = [&text](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byteAt(i);
    std::size_t length = 0;
    unsigned char secondMin = 0x80;
    unsigned char secondMax = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0)
            secondMin = 0xA0;   // no overlong forms
        if (lead == 0xED)
            secondMax = 0x9F;   // no UTF-16 surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0)
            secondMin = 0x90;
        if (lead == 0xF4)
            secondMax = 0x8F;   // nothing above U+10FFFF
    } else {
        return 0;
    }
    if (i + length > text.size())
        return 0;
    if (byteAt(i + 1) < secondMin || byteAt(i + 1) > secondMax)
        return 0;
    for (std::size_t k = i + 2; k < i + length; ++k) {
        if (byteAt(k) < 0x80 || byteAt(k) > 0xBF)
            return 0;
    }
    return length;
}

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

void SessionReader::close()
{
    if (m_file != nullptr) {
        std::fclose(m_file);
        m_file = nullptr;
    }
    m_memory.clear();
    m_memoryPos = 0;
    m_fromMemory = false;
}

bool SessionReader::open(const std::string& path)
{
    close();
    resetState();
    m_fileName = path;
    errno = 0;
    m_file = std::fopen(path.c_str(), "rb");
    if (m_file == nullptr) {
        const int errorNumber = errno;
        m_dataEnded = true;
        fail(FileErrorKind::OpenFailed, 0,
             "cannot open: " + (errorNumber != 0 ? systemMessage(errorNumber) : std::string("unknown error")));
        return false;
    }
    return start();
}

bool SessionReader::openBytes(std::string bytes, const std::string& name)
{
    close();
    resetState();
    m_fileName = name;
    m_memory = std::move(bytes);
    m_memoryPos = 0;
    m_fromMemory = true;
    return start();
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

bool SessionReader::refill()
{
    if (m_begin > 0) {
        const std::size_t remaining = m_end - m_begin;
        if (remaining > 0)
            std::memmove(m_buffer.data(), m_buffer.data() + m_begin, remaining);
        m_bufferOffset += static_cast<std::int64_t>(m_begin);
        m_end = remaining;
        m_begin = 0;
    }
    const std::size_t room = m_buffer.size() - m_end;
    if (room == 0)
        return true;
    std::size_t got = 0;
    if (m_fromMemory) {
        got = std::min(room, m_memory.size() - m_memoryPos);
        std::memcpy(m_buffer.data() + m_end, m_memory.data() + m_memoryPos, got);
        m_memoryPos += got;
    } else {
        errno = 0;
        got = std::fread(m_buffer.data() + m_end, 1, room, m_file);
        if (got < room && std::ferror(m_file) != 0) {
            const int errorNumber = errno;
            fail(FileErrorKind::ReadFailed, 0,
                 "read error: " + (errorNumber != 0 ? systemMessage(errorNumber) : std::string("unknown error")));
            m_error->byteOffset = m_bufferOffset + static_cast<std::int64_t>(m_end + got);
            return false;
        }
    }
    m_end += got;
    if (got == 0)
        m_eof = true;
    return true;
}

SessionReader::LineStatus SessionReader::nextLine(std::string_view& line)
{
    for (;;) {
        if (m_atStart) {
            // A UTF-8 byte order mark (written by some Windows editors) is not content.
            while (m_end - m_begin < 3 && !m_eof) {
                if (!refill())
                    return LineStatus::Failed;
            }
            m_atStart = false;
            if (m_end - m_begin >= 3 && std::memcmp(m_buffer.data() + m_begin, "\xEF\xBB\xBF", 3) == 0)
                m_begin += 3;
        }
        const char* start = m_buffer.data() + m_begin;
        const std::size_t available = m_end - m_begin;
        const void* newline = available > 0 ? std::memchr(start, '\n', available) : nullptr;
        if (newline != nullptr) {
            const std::size_t length = static_cast<std::size_t>(static_cast<const char*>(newline) - start);
            line = std::string_view(start, length);
            m_lineOffset = m_bufferOffset + static_cast<std::int64_t>(m_begin);
            m_begin += length + 1;
            m_lineUnterminated = false;
            ++m_diagnostics.lines;
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            return LineStatus::Line;
        }
        if (m_eof) {
            if (available == 0)
                return LineStatus::End;
            line = std::string_view(start, available);
            m_lineOffset = m_bufferOffset + static_cast<std::int64_t>(m_begin);
            m_begin = m_end;
            m_lineUnterminated = true;
            ++m_diagnostics.lines;
            if (!line.empty() && line.back() == '\r')
                line.remove_suffix(1);
            return LineStatus::Line;
        }
        if (m_begin == 0 && m_end == m_buffer.size()) {
            // The line does not fit the buffer: report it, then drop it up to its newline,
            // so memory stays bounded whatever the file holds.
            ++m_diagnostics.lines;
            m_lineOffset = m_bufferOffset;
            if (!reportBadLine(FileErrorKind::LineTooLong,
                               "line longer than " + std::to_string(m_buffer.size()) + " bytes")) {
                return LineStatus::Failed;
            }
            for (;;) {
                m_begin = m_end;
                if (m_eof)
                    break;
                if (!refill())
                    return LineStatus::Failed;
                const void* end = m_end > 0 ? std::memchr(m_buffer.data(), '\n', m_end) : nullptr;
                if (end != nullptr) {
                    m_begin = static_cast<std::size_t>(static_cast<const char*>(end) - m_buffer.data()) + 1;
                    break;
                }
            }
            continue;
        }
        if (!refill())
            return LineStatus::Failed;
    }
}

bool SessionReader::checkText(std::string_view line)
{
    // Eight bytes at a time while all are printable ASCII (the whole of a normal
    // session); the first word holding anything else is looked at byte by byte.
    constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
    constexpr std::uint64_t kHighBits = 0x8080808080808080ULL;
    std::size_t start = 0;
    for (; start + 8 <= line.size(); start += 8) {
        std::uint64_t word = 0;
        std::memcpy(&word, line.data() + start, sizeof word);
        const std::uint64_t belowSpace = (word - 0x20 * kOnes) & ~word & kHighBits;
        const std::uint64_t delOrHigh = ((word + kOnes) | word) & kHighBits;
        if ((belowSpace | delOrHigh) != 0)
            break;
    }
    for (std::size_t i = start; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if (c >= 0x20 && c < 0x7F)
            continue;
        if (c == '\t')
            continue;
        if (c == '\r')   // a final CR is already gone: this one is inside the line
            return reportBadLine(FileErrorKind::BinaryData, "carriage return inside a line at column "
                                                                + std::to_string(i + 1)
                                                                + " (lines must end with LF or CRLF)");
        if (c >= 0x80) {
            const std::size_t length = utf8SequenceLength(line, i);
            if (length > 0) {
                i += length - 1;
                continue;
            }
            return reportBadLine(FileErrorKind::BinaryData,
                                 "not text: invalid UTF-8 at column " + std::to_string(i + 1));
        }
        std::array<char, 8> hex{};
        std::snprintf(hex.data(), hex.size(), "0x%02X", static_cast<unsigned>(c));
        return reportBadLine(FileErrorKind::BinaryData,
                             std::string("binary data: byte ") + hex.data() + " at column " + std::to_string(i + 1));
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
        const std::string_view text = trim(line);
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
    const std::string_view text = trim(body);
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos)
        return true;   // a plain comment
    const std::string_view key = trim(text.substr(0, colon));
    const std::string_view value = trim(text.substr(colon + 1));
    if (key.empty())
        return true;
    m_metadata.entries.emplace_back(std::string(key), std::string(value));

    if (key == session_key::kFormat) {
        int version = 0;
        if (!parseInteger(value, version))
            return reportBadLine(FileErrorKind::BadMetadata,
                                 "accelnav-session must be an integer, found " + inQuotes(value));
        if (version != kSessionFormatVersion) {
            fail(FileErrorKind::UnsupportedVersion, m_diagnostics.lines,
                 "unsupported session format version " + std::to_string(version) + " (this build reads "
                     + std::to_string(kSessionFormatVersion) + ")");
            return false;
        }
        m_metadata.formatVersion = version;
    } else if (key == session_key::kSampleRateHz || key == session_key::kRangeG) {
        double number = 0.0;
        if (parseNumber(value, number) != NumberStatus::Ok || number <= 0.0)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be a positive number, found " + inQuotes(value));
        if (key == session_key::kSampleRateHz && number > kMaxSampleRateHz)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be at most "
                                     + std::to_string(static_cast<long long>(kMaxSampleRateHz)) + " Hz, found "
                                     + inQuotes(value));
        if (key == session_key::kSampleRateHz && number < kMinSampleRateHz)
            return reportBadLine(FileErrorKind::BadMetadata,
                                 std::string(key) + " must be at least 0.001 Hz, found " + inQuotes(value));
        if (key == session_key::kSampleRateHz)
            m_metadata.sampleRateHz = number;
        else
            m_metadata.rangeG = number;
    } else if (key == session_key::kDevice) {
        m_metadata.device = std::string(value);
    } else if (key == session_key::kReference) {
        return noteReference(value);
    }
    return true;
}

bool SessionReader::noteReference(std::string_view value)
{
    ++m_diagnostics.referenceMarkers;
    double tS = 0.0;
    if (parseNumber(value, tS) != NumberStatus::Ok)
        return reportBadLine(FileErrorKind::BadMetadata,
                             std::string(session_key::kReference) + " must be a time in seconds, found " + inQuotes(value));
    m_referenceTimesS.push_back(tS);
    return true;
}

bool SessionReader::parseHeaderLine(std::string_view line)
{
    std::size_t pos = 0;
    for (;;) {
        const std::size_t comma = line.find(',', pos);
        std::string_view name = trim(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
            name = name.substr(1, name.size() - 2);
        m_columnNames.emplace_back(name);
        if (comma == std::string_view::npos)
            break;
        pos = comma + 1;
    }
    m_columnCount = m_columnNames.size();
    m_roles.assign(m_columnCount, Role::Ignored);

    const std::array<std::pair<std::string_view, Role>, 6> known = {{
        {session_column::kTimeS, Role::Time},
        {session_column::kAxG, Role::Ax},
        {session_column::kAyG, Role::Ay},
        {session_column::kAzG, Role::Az},
        {session_column::kButton, Role::Button},
        {session_column::kSensor, Role::Sensor},
    }};
    std::array<bool, 6> found{};
    for (std::size_t column = 0; column < m_columnCount; ++column) {
        for (std::size_t k = 0; k < known.size(); ++k) {
            if (m_columnNames[column] != known[k].first)
                continue;
            if (found[k]) {
                fail(FileErrorKind::DuplicateColumn, m_diagnostics.lines,
                     "duplicate column " + inQuotes(known[k].first));
                return false;
            }
            found[k] = true;
            m_roles[column] = known[k].second;
            if (known[k].second == Role::Button)
                m_buttonColumn = static_cast<int>(column);
            if (known[k].second == Role::Sensor)
                m_sensorColumn = static_cast<int>(column);
        }
    }
    for (std::size_t k = 0; k < 4; ++k) {
        if (found[k])
            continue;
        double number = 0.0;
        const std::string_view first = line.substr(0, line.find(','));
        if (parseNumber(first, number) != NumberStatus::NotNumber) {
            fail(FileErrorKind::MissingHeader, m_diagnostics.lines,
                 "missing header line: found a data row where the column names should be");
        } else {
            fail(FileErrorKind::MissingColumn, m_diagnostics.lines,
                 "missing required column " + inQuotes(known[k].first));
        }
        return false;
    }
    return true;
}

void SessionReader::probeSampleRate()
{
    // seed §3.8 integrates with the sample period, so a missing rate is estimated from
    // the median step of the first samples (robust to a gap or a duplicated stamp)...
    const std::size_t wanted = std::max<std::size_t>(m_settings.rateProbeSamples, 2);
    m_pending.reserve(wanted);
    dsp::Sample sample;
    while (m_pending.size() < wanted && readRow(sample))
        m_pending.push_back(sample);

    std::vector<double> stepsS;
    stepsS.reserve(m_pending.size());
    for (std::size_t i = 1; i < m_pending.size(); ++i) {
        const double stepS = m_pending[i].tS - m_pending[i - 1].tS;
        if (stepS > 0.0)
            stepsS.push_back(stepS);
    }
    if (stepsS.empty()) {
        addWarning(FileErrorKind::SampleRateEstimated, 0,
                   "sample_rate_hz missing and too few time steps to estimate it");
        return;
    }
    const double medianS = dsp::median(stepsS);
    // ...then refined as the mean of the steps near the median, because stamps printed
    // to 6 decimals make single steps at 120 Hz alternate between 8333 and 8334 µs.
    double sumS = 0.0;
    std::size_t count = 0;
    for (const double stepS : stepsS) {
        if (std::abs(stepS - medianS) <= 0.1 * medianS) {
            sumS += stepS;
            ++count;
        }
    }
    const double estimateHz = static_cast<double>(count) / sumS;
    if (!(estimateHz >= kMinSampleRateHz && estimateHz <= kMaxSampleRateHz)) {
        // Steps too small (or stamps too far apart) to stand for a sampling rate.
        addWarning(FileErrorKind::SampleRateEstimated, 0,
                   "sample_rate_hz missing and the time steps (median " + shortest(medianS)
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
        const std::string_view text = trim(line);
        if (text.empty())
            continue;
        if (text.front() == '#') {
            // Comments after the header are allowed; gap and reference markers are among them.
            ++m_diagnostics.commentLines;
            const std::string_view body = trim(text.substr(1));
            if (body.substr(0, session_key::kGap.size()) == session_key::kGap
                && body.substr(session_key::kGap.size(), 1) == ":")
                ++m_diagnostics.gapMarkers;
            if (body.substr(0, session_key::kReference.size()) == session_key::kReference
                && body.substr(session_key::kReference.size(), 1) == ":"
                && !noteReference(trim(body.substr(session_key::kReference.size() + 1)))) {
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
    const auto skipOrStop = [this](FileErrorKind kind, std::string reason) {
        return reportBadLine(kind, std::move(reason)) ? RowStatus::Skip : RowStatus::Stop;
    };
    const std::size_t fieldCount = 1 + static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
    if (fieldCount != m_columnCount) {
        if (m_lineUnterminated && fieldCount < m_columnCount) {
            // What a crash during recording leaves: keep what came before, invent nothing.
            addWarning(FileErrorKind::TruncatedLastLine, m_diagnostics.lines,
                       "truncated last line: " + std::to_string(fieldCount) + " of " + std::to_string(m_columnCount)
                           + " fields and no final newline; the line is ignored");
            return RowStatus::Truncated;
        }
        return skipOrStop(FileErrorKind::WrongFieldCount, "expected " + std::to_string(m_columnCount)
                                                              + " fields, found " + std::to_string(fieldCount));
    }

    dsp::Sample sample;
    std::size_t pos = 0;
    for (std::size_t column = 0; column < m_columnCount; ++column) {
        const std::size_t comma = line.find(',', pos);
        const std::string_view field =
            line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos);
        pos = comma == std::string_view::npos ? line.size() : comma + 1;
        const Role role = m_roles[column];
        if (role == Role::Ignored)
            continue;

        double value = 0.0;
        const NumberStatus status = parseNumber(field, value);
        const bool lastField = column + 1 == m_columnCount;
        if (status == NumberStatus::NotNumber && lastField && m_lineUnterminated) {
            addWarning(FileErrorKind::TruncatedLastLine, m_diagnostics.lines,
                       "truncated last line: field " + std::to_string(column + 1) + " (" + m_columnNames[column]
                           + ") is incomplete (" + inQuotes(trim(field))
                           + ") and there is no final newline; the line is ignored");
            return RowStatus::Truncated;
        }
        const auto where = [this, column] {
            return "field " + std::to_string(column + 1) + " (" + m_columnNames[column] + ")";
        };
        switch (role) {
        case Role::Time:
        case Role::Ax:
        case Role::Ay:
        case Role::Az:
            if (status == NumberStatus::NotNumber)
                return skipOrStop(FileErrorKind::NonNumeric, where() + " is not a number: " + inQuotes(trim(field)));
            if (status == NumberStatus::NotFinite)
                return skipOrStop(FileErrorKind::NonFinite, where() + " is not finite: " + inQuotes(trim(field)));
            if (status == NumberStatus::OutOfRange)
                return skipOrStop(FileErrorKind::NonFinite, where() + " is out of range: " + inQuotes(trim(field)));
            if (role == Role::Time)
                sample.tS = value;
            else
                sample.accelG[role == Role::Ax ? 0 : role == Role::Ay ? 1 : 2] = value;
            break;
        case Role::Button:
            if (status != NumberStatus::Ok || (value != 0.0 && value != 1.0))
                return skipOrStop(FileErrorKind::BadButton, "button must be 0 or 1, found " + inQuotes(trim(field)));
            sample.button = value == 1.0;
            break;
        case Role::Sensor:
            if (status != NumberStatus::Ok || value < 0.0 || value > 15.0 || value != std::floor(value))
                return skipOrStop(FileErrorKind::BadSensor,
                                  "sensor must be an integer from 0 to 15, found " + inQuotes(trim(field)));
            sample.sensor = static_cast<std::uint8_t>(value);
            break;
        case Role::Ignored:
            break;
        }
    }
    if (m_haveLastTime && sample.tS < m_lastTimeS)
        return skipOrStop(FileErrorKind::DecreasingTime,
                          "time goes backwards: t_s " + shortest(sample.tS) + " after " + shortest(m_lastTimeS));
    m_lastTimeS = sample.tS;
    m_haveLastTime = true;
    out = sample;
    return RowStatus::Sample;
}

void SessionReader::finishData()
{
    m_dataEnded = true;
    if (m_diagnostics.samples == 0 && !m_error)
        addWarning(FileErrorKind::NoSamples, 0, "no data rows after the header");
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
    data.warnings = reader.warnings();
    data.referenceTimesS = reader.referenceTimesS();
    data.error = reader.error();
    return data;
}

} // namespace accelnav::io
