#include "io/line_decoder.h"

#include "io/text_fields.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace accelnav::io {

namespace {

enum class FieldNumber : std::uint8_t { Ok, NotNumber, NotFinite };

/// Locale-independent decimal parse of a whole field ('.' decimal separator, docs/formats.md §1).
[[nodiscard]] FieldNumber parseFieldNumber(std::string_view field, double& value)
{
    std::string_view text = trimBlanks(field);
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+')
        text.remove_prefix(1);
    if (text.empty())
        return FieldNumber::NotNumber;
    const char* end = text.data() + text.size();
    const std::from_chars_result result = std::from_chars(text.data(), end, value, std::chars_format::general);
    if (result.ptr != end)
        return FieldNumber::NotNumber;
    if (result.ec == std::errc::result_out_of_range)
        return FieldNumber::NotFinite;
    if (result.ec != std::errc{})
        return FieldNumber::NotNumber;
    return std::isfinite(value) ? FieldNumber::Ok : FieldNumber::NotFinite;
}

[[nodiscard]] QString quoted(std::string_view field)
{
    constexpr std::size_t kShown = 24;
    const std::string_view text = trimBlanks(field);
    const QString shown = QString::fromLatin1(text.data(), static_cast<qsizetype>(std::min(text.size(), kShown)));
    return QStringLiteral("\"%1%2\"").arg(shown, text.size() > kShown ? QStringLiteral("…") : QString());
}

constexpr std::array<const char*, 5> kAccelFieldNames = {"t_ms", "ax", "ay", "az", "button"};
constexpr std::array<const char*, 8> kGyroFieldNames = {"t_ms", "ax", "ay", "az", "gx", "gy", "gz", "button"};

/// 4 or 5 fields: t_ms,ax,ay,az[,button]; 7 or 8: the same with gx,gy,gz before the button.
[[nodiscard]] bool isGyroLine(std::size_t fieldCount)
{
    return fieldCount == 7 || fieldCount == 8;
}

} // namespace

LineDecoder::LineDecoder()
    : LineDecoder(Settings{})
{
}

LineDecoder::LineDecoder(const Settings& settings)
    : m_settings(settings)
{
    m_settings.maxLineBytes = std::max<std::size_t>(1, m_settings.maxLineBytes);
    m_line.reserve(m_settings.maxLineBytes);
    reset();
}

void LineDecoder::reset()
{
    m_diagnostics = {};
    m_line.clear();
    m_offset = 0;
    m_lineStart = 0;
    m_lineNumber = 1;
    m_timeStarted = false;
    m_timeOriginS = 0.0;
    m_phase = m_settings.startsMidLine ? Phase::DiscardingToNewline : Phase::InLine;
}

void LineDecoder::restartTime(double timeOriginS)
{
    m_diagnostics.bytesDiscarded += m_line.size();
    m_line.clear();
    m_lineStart = m_offset;
    m_timeStarted = false;
    m_timeOriginS = timeOriginS;
    m_phase = m_settings.startsMidLine ? Phase::DiscardingToNewline : Phase::InLine;
}

DecodedBatch LineDecoder::feed(QByteArrayView bytes)
{
    DecodedBatch out;
    feed(std::span<const char>(bytes.data(), static_cast<std::size_t>(bytes.size())), out);
    return out;
}

void LineDecoder::feed(std::span<const char> bytes, DecodedBatch& out)
{
    for (char c : bytes) {
        if (m_phase == Phase::DiscardingToNewline) {
            ++m_diagnostics.bytesDiscarded;
            if (c == '\n')
                m_phase = Phase::InLine;
        } else if (c == '\n') {
            endLine(out);
        } else if (m_line.size() >= m_settings.maxLineBytes) {
            badLine(DecoderWarningKind::LineTooLong, m_line.size() + 1,
                    QStringLiteral("no newline within %1 bytes; discarded up to the next newline")
                        .arg(m_settings.maxLineBytes), out);
            m_diagnostics.bytesDiscarded += m_line.size() + 1;
            m_line.clear();
            m_phase = Phase::DiscardingToNewline;
        } else {
            m_line.push_back(c);
        }
        ++m_offset;
        if (c == '\n') {
            ++m_lineNumber;
            m_lineStart = m_offset;
        }
    }
    m_diagnostics.bytesReceived += bytes.size();
}

void LineDecoder::endLine(DecodedBatch& out)
{
    if (!parseLine(std::string_view(m_line.data(), m_line.size()), out))
        m_diagnostics.bytesDiscarded += m_line.size() + 1;  // with its '\n'
    m_line.clear();
}

void LineDecoder::badLine(DecoderWarningKind kind, std::uint64_t byteCount, const QString& reason, DecodedBatch& out)
{
    ++m_diagnostics.badLines;
    DecoderWarning warning;
    warning.kind = kind;
    warning.byteOffset = m_lineStart;
    warning.byteCount = byteCount;
    warning.lineNumber = m_lineNumber;
    warning.reason = reason;
    out.warnings.push_back(std::move(warning));
}

bool LineDecoder::parseLine(std::string_view line, DecodedBatch& out)
{
    if (trimBlanks(line).empty()) {
        ++m_diagnostics.emptyLines;
        return true;
    }
    LineFields fields = splitFields(line);
    fields.bytes = static_cast<std::uint64_t>(line.size() + 1);
    if (!parseNumbers(fields, out))
        return false;
    const std::optional<double> tS = streamTime(fields, out);
    if (!tS)
        return false;
    out.samples.push_back(sampleOf(fields, *tS));
    ++m_diagnostics.linesOk;
    return true;
}

LineDecoder::LineFields LineDecoder::splitFields(std::string_view line)
{
    LineFields f;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        const std::string_view field = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
        if (f.count < kMaxLineFields)
            f.text[f.count] = field;
        ++f.count;
        if (comma == std::string_view::npos)
            return f;
        start = comma + 1;
    }
}

bool LineDecoder::parseNumbers(LineFields& f, DecodedBatch& out)
{
    if (f.count != 4 && f.count != 5 && !isGyroLine(f.count)) {
        badLine(DecoderWarningKind::WrongFieldCount, f.bytes,
                QStringLiteral("%1 fields; expected t_ms,ax,ay,az[,button] or t_ms,ax,ay,az,gx,gy,gz[,button]")
                    .arg(f.count),
                out);
        return false;
    }
    const bool hasGyro = isGyroLine(f.count);
    const auto fieldName = [hasGyro](std::size_t i) {
        return QLatin1String(hasGyro ? kGyroFieldNames[i] : kAccelFieldNames[i]);
    };
    for (std::size_t i = 0; i < f.count; ++i) {
        switch (parseFieldNumber(f.text[i], f.values[i])) {
        case FieldNumber::Ok:
            break;
        case FieldNumber::NotNumber:
            badLine(DecoderWarningKind::NonNumericField, f.bytes,
                    QStringLiteral("%1 %2 is not a number").arg(fieldName(i), quoted(f.text[i])), out);
            return false;
        case FieldNumber::NotFinite:
            badLine(DecoderWarningKind::NonFiniteValue, f.bytes,
                    QStringLiteral("%1 %2 is not finite").arg(fieldName(i), quoted(f.text[i])), out);
            return false;
        }
    }
    const double button = f.values[f.count - 1];
    if (f.hasButton() && button != 0.0 && button != 1.0) {
        badLine(DecoderWarningKind::BadButtonField, f.bytes,
                QStringLiteral("button %1 is neither 0 nor 1").arg(quoted(f.text[f.count - 1])), out);
        return false;
    }
    return true;
}

std::optional<double> LineDecoder::streamTime(const LineFields& f, DecodedBatch& out)
{
    const double timeMs = f.values[0];
    if (m_timeStarted && timeMs < m_lastTimeMs) {
        badLine(DecoderWarningKind::DecreasingTime, f.bytes,
                QStringLiteral("t_ms %1 is before the previous line's %2").arg(timeMs).arg(m_lastTimeMs), out);
        return std::nullopt;
    }
    // Two finite stamps can still be too far apart for their difference to be a number.
    const double tS = m_timeStarted ? m_timeOriginS + (timeMs - m_firstTimeMs) / 1000.0 : m_timeOriginS;
    if (!std::isfinite(tS)) {
        badLine(DecoderWarningKind::NonFiniteValue, f.bytes,
                QStringLiteral("t_ms %1 is too far from the first line's %2").arg(timeMs).arg(m_firstTimeMs), out);
        return std::nullopt;
    }
    if (!m_timeStarted) {
        m_timeStarted = true;
        m_firstTimeMs = timeMs;
    }
    m_lastTimeMs = timeMs;
    return tS;
}

dsp::Sample LineDecoder::sampleOf(const LineFields& f, double tS)
{
    dsp::Sample sample;
    sample.tS = tS;
    sample.accelG = dsp::Vec3(f.values[1], f.values[2], f.values[3]);
    if (m_settings.units == Units::Counts)
        sample.accelG = (sample.accelG - dsp::Vec3::Constant(m_settings.zeroGCounts)) / m_settings.countsPerG;
    if (isGyroLine(f.count)) {
        sample.hasGyro = true;
        sample.gyroDps = dsp::Vec3(f.values[4], f.values[5], f.values[6]);
        if (m_settings.units == Units::Counts)
            sample.gyroDps /= m_settings.gyroCountsPerDps;
        ++m_diagnostics.gyroLines;
    }
    sample.button = f.hasButton() && f.values[f.count - 1] == 1.0;
    sample.sensor = m_settings.sensor;
    return sample;
}

} // namespace accelnav::io
