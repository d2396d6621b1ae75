#include "io/zstar3_decoder.h"

#include <cmath>
#include <string_view>

namespace accelnav::io {

namespace {

[[nodiscard]] bool isHexDigit(char c)
{
    return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f');
}

[[nodiscard]] bool isWhitespace(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

[[nodiscard]] QString byteName(char c)
{
    const auto value = static_cast<unsigned char>(c);
    if (value >= 0x20 && value < 0x7F)
        return QStringLiteral("'%1' (0x%2)").arg(QChar::fromLatin1(c)).arg(value, 2, 16, QLatin1Char('0'));
    return QStringLiteral("0x%1").arg(value, 2, 16, QLatin1Char('0'));
}

constexpr std::uint32_t kHalfTickModulus = kZstar3TickModulus / 2;

} // namespace

Zstar3Decoder::Zstar3Decoder()
    : Zstar3Decoder(Settings{})
{
}

Zstar3Decoder::Zstar3Decoder(const Settings& settings)
    : m_settings(settings)
{
}

void Zstar3Decoder::reset()
{
    m_diagnostics = {};
    m_phase = Phase::SeekingStart;
    m_bodyLength = 0;
    m_offset = 0;
    m_frameStart = 0;
    m_garbageStart = 0;
    m_garbageLength = 0;
    m_timeStarted = false;
    m_timeOriginS = 0.0;
    m_boards = {};
}

void Zstar3Decoder::restartTime(double timeOriginS)
{
    if (m_phase == Phase::InFrame)
        m_diagnostics.bytesDiscarded += m_bodyLength + 1;
    m_phase = Phase::SeekingStart;
    m_bodyLength = 0;
    m_timeStarted = false;
    m_timeOriginS = timeOriginS;
    m_boards = {};
}

DecodedBatch Zstar3Decoder::feed(QByteArrayView bytes, std::vector<Zstar3Frame>* framesOut)
{
    DecodedBatch out;
    feed(std::span<const char>(bytes.data(), static_cast<std::size_t>(bytes.size())), out, framesOut);
    return out;
}

void Zstar3Decoder::feed(std::span<const char> bytes, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut)
{
    for (char c : bytes) {
        consume(c, out, framesOut);
        ++m_offset;
    }
    m_diagnostics.bytesReceived += bytes.size();
    // A garbage run is reported when it ends or, at the latest, at the end of the call.
    flushGarbage(out);
}

void Zstar3Decoder::consume(char c, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut)
{
    switch (m_phase) {
    case Phase::SeekingStart:
        if (c == '[') {
            flushGarbage(out);
            startFrame();
        } else if (c == ']') {
            flushGarbage(out);
            m_frameStart = m_offset;
            badFrame(DecoderWarningKind::UnmatchedFrameEnd, 1, QStringLiteral("']' without a '[' before it"), out);
        } else if (m_settings.ignoreWhitespaceBetweenFrames && isWhitespace(c)) {
            ++m_diagnostics.bytesIgnored;
        } else {
            if (m_garbageLength == 0)
                m_garbageStart = m_offset;
            ++m_garbageLength;
            ++m_diagnostics.bytesDiscarded;
        }
        break;

    case Phase::InFrame:
        if (isHexDigit(c)) {
            if (m_bodyLength == kMaxBufferedBytes) {
                badFrame(DecoderWarningKind::FrameTooLong, m_bodyLength + 2,
                         QStringLiteral("frame exceeds %1 hex digits without ']'").arg(kMaxBufferedBytes), out);
                m_phase = Phase::SkippingBadFrame;
            } else {
                m_body[m_bodyLength++] = c;
            }
        } else if (c == ']') {
            completeFrame(out, framesOut);
        } else if (c == '[') {
            // Resynchronise on the new '[': the unfinished frame is lost, the new one is not.
            badFrame(DecoderWarningKind::TruncatedFrame, m_bodyLength + 1,
                     QStringLiteral("frame cut off after %1 hex digits by a new '['").arg(m_bodyLength), out);
            startFrame();
        } else {
            badFrame(DecoderWarningKind::NonHexCharacter, m_bodyLength + 2,
                     QStringLiteral("%1 at hex digit %2 of a frame").arg(byteName(c)).arg(m_bodyLength), out);
            m_phase = Phase::SkippingBadFrame;
        }
        break;

    case Phase::SkippingBadFrame:
        // The rest of a bad frame, up to its ']' (swallowed) or the next '['.
        if (c == '[') {
            startFrame();
        } else {
            ++m_diagnostics.bytesDiscarded;
            if (c == ']')
                m_phase = Phase::SeekingStart;
        }
        break;
    }
}

void Zstar3Decoder::startFrame()
{
    m_phase = Phase::InFrame;
    m_frameStart = m_offset;
    m_bodyLength = 0;
}

void Zstar3Decoder::badFrame(DecoderWarningKind kind, std::uint64_t byteCount, const QString& reason,
                             DecodedBatch& out)
{
    ++m_diagnostics.badFrames;
    m_diagnostics.bytesDiscarded += byteCount;
    m_bodyLength = 0;
    m_phase = Phase::SeekingStart;
    DecoderWarning warning;
    warning.kind = kind;
    warning.byteOffset = m_frameStart;
    warning.byteCount = byteCount;
    warning.reason = reason;
    out.warnings.push_back(std::move(warning));
}

void Zstar3Decoder::flushGarbage(DecodedBatch& out)
{
    if (m_garbageLength == 0)
        return;
    DecoderWarning warning;
    warning.kind = DecoderWarningKind::GarbageBytes;
    warning.byteOffset = m_garbageStart;
    warning.byteCount = m_garbageLength;
    warning.count = m_garbageLength;
    warning.reason = QStringLiteral("discarded %1 bytes outside frames").arg(m_garbageLength);
    out.warnings.push_back(std::move(warning));
    m_garbageLength = 0;
}

void Zstar3Decoder::completeFrame(DecodedBatch& out, std::vector<Zstar3Frame>* framesOut)
{
    const std::size_t length = m_bodyLength;
    Zstar3ParsedFrame parsed = parseZstar3FrameBody(std::string_view(m_body.data(), length), m_settings.widthChoice);
    switch (parsed.error) {
    case Zstar3FrameError::None:
        break;
    case Zstar3FrameError::BadLength:
        badFrame(DecoderWarningKind::BadFrameLength, length + 2,
                 QStringLiteral("frame of %1 hex digits; 8-bit frames have 18, 26, 34 or 42, "
                                "16-bit frames 24, 38, 52 or 66").arg(length), out);
        return;
    case Zstar3FrameError::UnexpectedWidth:
        badFrame(DecoderWarningKind::UnexpectedSampleWidth, length + 2,
                 QStringLiteral("%1-bit frame while the session expects %2-bit frames")
                     .arg(parsed.frame.width == Zstar3SampleWidth::Bits8 ? 8 : 16)
                     .arg(m_settings.widthChoice == Zstar3WidthChoice::Only8Bit ? 8 : 16), out);
        return;
    case Zstar3FrameError::NonHexCharacter:
        // Cannot happen: consume() only buffers hex digits. Reported rather than trusted.
        badFrame(DecoderWarningKind::NonHexCharacter, length + 2, QStringLiteral("non-hex digit in a frame"), out);
        return;
    }
    m_phase = Phase::SeekingStart;
    m_bodyLength = 0;
    ++m_diagnostics.framesOk;
    parsed.frame.byteOffset = m_frameStart;
    acceptFrame(parsed.frame, out, framesOut);
}

void Zstar3Decoder::acceptFrame(Zstar3Frame& frame, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut)
{
    const Zstar3Format& format = m_settings.format;
    const double framePeriodTicks = static_cast<double>(frame.sampleCount) * format.samplePeriodS() / format.tickS;
    advanceTime(frame, framePeriodTicks, out);

    const std::uint8_t sensor = frame.sensorIndex();
    if ((m_settings.acceptedSensorMask & (1u << sensor)) == 0) {
        ++m_diagnostics.framesOtherSensor;
        return;
    }
    BoardTrack& board = m_boards[sensor];
    if (board.seen)
        checkForDroppedFrames(board, frame, framePeriodTicks, out);

    const double frameTimeS = m_timeOriginS + static_cast<double>(m_ticks) * format.tickS + m_firstFrameLeadS;
    appendSamples(board, frame, frameTimeS, out);
    if (framesOut) {
        frame.receiveTimeS = frameTimeS;
        framesOut->push_back(frame);
    }
}

void Zstar3Decoder::advanceTime(const Zstar3Frame& frame, double framePeriodTicks, DecodedBatch& out)
{
    // Unwrap the 24-bit counter over all boards' frames (they share the stick's clock).
    const std::size_t count = frame.sampleCount;
    if (!m_timeStarted) {
        m_timeStarted = true;
        m_ticks = 0;
        m_firstFrameLeadS = static_cast<double>(count - 1) * m_settings.format.samplePeriodS();
    } else {
        const std::uint32_t step = (frame.receiveTicks - m_lastRawTicks) & (kZstar3TickModulus - 1);
        if (step >= kHalfTickModulus) {
            m_ticks += std::llround(framePeriodTicks);
            ++m_diagnostics.timeStepsBack;
            DecoderWarning warning;
            warning.kind = DecoderWarningKind::TimeSteppedBack;
            warning.byteOffset = frame.byteOffset;
            warning.byteCount = zstar3FrameHexDigits(frame.width, count) + 2;
            warning.reason = QStringLiteral("receive time went back from 0x%1 to 0x%2; time re-anchored")
                                 .arg(m_lastRawTicks, 6, 16, QLatin1Char('0'))
                                 .arg(frame.receiveTicks, 6, 16, QLatin1Char('0'));
            out.warnings.push_back(std::move(warning));
        } else {
            m_ticks += step;
        }
    }
    m_lastRawTicks = frame.receiveTicks;
}

void Zstar3Decoder::checkForDroppedFrames(const BoardTrack& board, const Zstar3Frame& frame, double framePeriodTicks,
                                          DecodedBatch& out)
{
    const std::size_t count = frame.sampleCount;
    const auto gapTicks = static_cast<double>(m_ticks - board.lastTicks);
    if (gapTicks <= m_settings.dropThresholdFrames * framePeriodTicks)
        return;
    const long long missing = std::llround(gapTicks / framePeriodTicks) - 1;
    const auto dropped = static_cast<std::uint64_t>(missing < 1 ? 1 : missing);
    m_diagnostics.droppedFrames += dropped;
    m_diagnostics.droppedSamples += dropped * count;
    DecoderWarning warning;
    warning.kind = DecoderWarningKind::DroppedFrames;
    warning.byteOffset = frame.byteOffset;
    warning.byteCount = 0;
    warning.count = dropped;
    warning.reason = QStringLiteral("board %1: %2 frame(s) (%3 samples) missing in a %4 ms gap")
                         .arg(frame.sensorIndex())
                         .arg(dropped)
                         .arg(dropped * count)
                         .arg(gapTicks * m_settings.format.tickS * 1e3, 0, 'f', 1);
    out.warnings.push_back(std::move(warning));
}

void Zstar3Decoder::appendSamples(BoardTrack& board, const Zstar3Frame& frame, double frameTimeS, DecodedBatch& out)
{
    const Zstar3Format& format = m_settings.format;
    const double periodS = format.samplePeriodS();
    const std::size_t count = frame.sampleCount;
    const double countsPerG = format.countsPerG(frame.width);
    const bool button = (frame.frameStatus & format.buttonMask) != 0;
    const std::uint8_t sensor = frame.sensorIndex();
    for (std::size_t k = 0; k < count; ++k) {
        double tS = frameTimeS - static_cast<double>(count - 1 - k) * periodS;
        if (board.seen && tS < board.lastSampleS) {
            tS = board.lastSampleS;
            ++m_diagnostics.samplesTimeClamped;
        }
        board.lastSampleS = tS;
        board.seen = true;
        const Zstar3RawSample& raw = frame.samples[k];
        dsp::Sample sample;
        sample.tS = tS;
        sample.accelG = dsp::Vec3(raw.x, raw.y, raw.z) / countsPerG;
        sample.button = button;
        sample.sensor = sensor;
        out.samples.push_back(sample);
    }
    board.lastTicks = m_ticks;
    m_diagnostics.samplesDecoded += count;
}

} // namespace accelnav::io
