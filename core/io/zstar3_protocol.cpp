#include "io/zstar3_protocol.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace accelnav::io {

namespace {

[[nodiscard]] int hexValue(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    return -1;
}

/// Unsigned value of `digits` hex digits starting at `pos` (all known to be hex).
[[nodiscard]] std::uint32_t hexField(std::string_view body, std::size_t pos, std::size_t digits)
{
    std::uint32_t value = 0;
    for (std::size_t i = 0; i < digits; ++i)
        value = (value << 4) | static_cast<std::uint32_t>(hexValue(body[pos + i]));
    return value;
}

/// Two's-complement reinterpretation of an 8- or 16-bit field.
[[nodiscard]] std::int16_t signedField(std::uint32_t value, Zstar3SampleWidth width)
{
    if (width == Zstar3SampleWidth::Bits8)
        return static_cast<std::int16_t>(static_cast<std::int8_t>(static_cast<std::uint8_t>(value)));
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(value));
}

void appendHex(QByteArray& out, std::uint32_t value, std::size_t digits)
{
    static constexpr char kDigits[] = "0123456789ABCDEF";
    for (std::size_t i = digits; i-- > 0;)
        out.append(kDigits[(value >> (4 * i)) & 0xFu]);
}

// The 8- and 16-bit length sets must stay disjoint for the length to decide the width.
constexpr bool lengthsAreDisjoint()
{
    for (std::size_t a = 1; a <= kZstar3MaxSamplesPerFrame; ++a)
        for (std::size_t b = 1; b <= kZstar3MaxSamplesPerFrame; ++b)
            if (zstar3FrameHexDigits(Zstar3SampleWidth::Bits8, a) == zstar3FrameHexDigits(Zstar3SampleWidth::Bits16, b))
                return false;
    return true;
}
static_assert(lengthsAreDisjoint(), "8-bit and 16-bit frame lengths must not coincide");

} // namespace

std::optional<Zstar3Layout> zstar3LayoutForLength(std::size_t hexDigits)
{
    for (Zstar3SampleWidth width : {Zstar3SampleWidth::Bits8, Zstar3SampleWidth::Bits16})
        for (std::size_t count = 1; count <= kZstar3MaxSamplesPerFrame; ++count)
            if (zstar3FrameHexDigits(width, count) == hexDigits)
                return Zstar3Layout{width, count};
    return std::nullopt;
}

bool Zstar3Frame::sameWireContent(const Zstar3Frame& other) const
{
    if (receiveTicks != other.receiveTicks || manage != other.manage || frameStatus != other.frameStatus
        || width != other.width || sampleCount != other.sampleCount)
        return false;
    const std::size_t used = std::min<std::size_t>(sampleCount, kZstar3MaxSamplesPerFrame);
    return std::equal(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(used), other.samples.begin());
}

double Zstar3Format::countsPerG(Zstar3SampleWidth width) const
{
    const double atTwoG = width == Zstar3SampleWidth::Bits8 ? countsPerG8BitAt2G : countsPerG16BitAt2G;
    // MMA7456L: doubling the range halves the sensitivity (SPEC §2).
    return gRangeG > 0 ? atTwoG * 2.0 / static_cast<double>(gRangeG) : atTwoG;
}

Zstar3ParsedFrame parseZstar3FrameBody(std::string_view body, Zstar3WidthChoice widthChoice)
{
    Zstar3ParsedFrame parsed;
    for (std::size_t i = 0; i < body.size(); ++i) {
        if (hexValue(body[i]) < 0) {
            parsed.error = Zstar3FrameError::NonHexCharacter;
            parsed.errorIndex = i;
            return parsed;
        }
    }
    const std::optional<Zstar3Layout> layout = zstar3LayoutForLength(body.size());
    if (!layout) {
        parsed.error = Zstar3FrameError::BadLength;
        return parsed;
    }
    Zstar3Frame& frame = parsed.frame;
    frame.width = layout->width;
    frame.sampleCount = static_cast<std::uint8_t>(layout->sampleCount);
    if ((widthChoice == Zstar3WidthChoice::Only8Bit && layout->width != Zstar3SampleWidth::Bits8)
        || (widthChoice == Zstar3WidthChoice::Only16Bit && layout->width != Zstar3SampleWidth::Bits16)) {
        parsed.error = Zstar3FrameError::UnexpectedWidth;
        return parsed;
    }
    frame.receiveTicks = hexField(body, 0, 6);
    frame.manage = static_cast<std::uint8_t>(hexField(body, 6, 2));
    const std::size_t axisDigits = layout->width == Zstar3SampleWidth::Bits8 ? 2 : 4;
    std::size_t pos = kZstar3HeaderHexDigits;
    for (std::size_t s = 0; s < layout->sampleCount; ++s) {
        Zstar3RawSample& raw = frame.samples[s];
        raw.x = signedField(hexField(body, pos, axisDigits), layout->width);
        raw.y = signedField(hexField(body, pos + axisDigits, axisDigits), layout->width);
        raw.z = signedField(hexField(body, pos + 2 * axisDigits, axisDigits), layout->width);
        raw.dataStatus = static_cast<std::uint8_t>(hexField(body, pos + 3 * axisDigits, 2));
        pos += 3 * axisDigits + 2;
    }
    frame.frameStatus = static_cast<std::uint8_t>(hexField(body, pos, 2));
    return parsed;
}

QByteArray encodeZstar3Frame(const Zstar3Frame& frame)
{
    const std::size_t count = std::min<std::size_t>(frame.sampleCount, kZstar3MaxSamplesPerFrame);
    const std::size_t axisDigits = frame.width == Zstar3SampleWidth::Bits8 ? 2 : 4;
    const std::uint32_t axisMask = frame.width == Zstar3SampleWidth::Bits8 ? 0xFFu : 0xFFFFu;
    QByteArray out;
    out.reserve(static_cast<qsizetype>(zstar3FrameHexDigits(frame.width, count) + 2));
    out.append('[');
    appendHex(out, frame.receiveTicks & (kZstar3TickModulus - 1), 6);
    appendHex(out, frame.manage, 2);
    for (std::size_t s = 0; s < count; ++s) {
        const Zstar3RawSample& raw = frame.samples[s];
        // Two's complement: the field is the low bits of the signed count.
        appendHex(out, static_cast<std::uint32_t>(static_cast<std::uint16_t>(raw.x)) & axisMask, axisDigits);
        appendHex(out, static_cast<std::uint32_t>(static_cast<std::uint16_t>(raw.y)) & axisMask, axisDigits);
        appendHex(out, static_cast<std::uint32_t>(static_cast<std::uint16_t>(raw.z)) & axisMask, axisDigits);
        appendHex(out, raw.dataStatus, 2);
    }
    appendHex(out, frame.frameStatus, 2);
    out.append(']');
    return out;
}

std::int16_t zstar3CountsFromG(double accelG, Zstar3SampleWidth width, const Zstar3Format& format)
{
    const double limit = width == Zstar3SampleWidth::Bits8 ? 127.0 : 32767.0;
    const double lowest = width == Zstar3SampleWidth::Bits8 ? -128.0 : -32768.0;
    const double counts = std::round(accelG * format.countsPerG(width));
    if (std::isnan(counts))
        return 0;
    return static_cast<std::int16_t>(std::clamp(counts, lowest, limit));
}

Zstar3Frame makeZstar3Frame(std::uint32_t receiveTicks, std::uint8_t sensorIndex,
                            std::span<const dsp::Vec3> accelG, bool buttonHeld,
                            Zstar3SampleWidth width, const Zstar3Format& format,
                            std::uint8_t rateModeCode)
{
    Zstar3Frame frame;
    frame.receiveTicks = receiveTicks & (kZstar3TickModulus - 1);
    frame.manage = static_cast<std::uint8_t>(((rateModeCode & 0x0Fu) << 4) | (sensorIndex & 0x0Fu));
    frame.frameStatus = buttonHeld ? format.buttonMask : std::uint8_t{0};
    frame.width = width;
    frame.sampleCount = static_cast<std::uint8_t>(std::min(accelG.size(), kZstar3MaxSamplesPerFrame));
    for (std::size_t s = 0; s < frame.sampleCount; ++s) {
        frame.samples[s].x = zstar3CountsFromG(accelG[s].x(), width, format);
        frame.samples[s].y = zstar3CountsFromG(accelG[s].y(), width, format);
        frame.samples[s].z = zstar3CountsFromG(accelG[s].z(), width, format);
    }
    return frame;
}

namespace zstar3 {

namespace {

/// Every command goes through here: an argument byte equal to 'Z' makes no command.
[[nodiscard]] std::optional<QByteArray> command(char letter, std::initializer_list<std::uint8_t> arguments)
{
    QByteArray bytes(1, letter);
    for (std::uint8_t argument : arguments) {
        if (argument == static_cast<std::uint8_t>(kBootLoaderByte))
            return std::nullopt;
        bytes.append(static_cast<char>(argument));
    }
    return bytes;
}

[[nodiscard]] QByteArray plain(char letter)
{
    return QByteArray(1, letter);
}

} // namespace

QByteArray selectMode(Zstar3SampleWidth width)
{
    return plain(width == Zstar3SampleWidth::Bits8 ? 'R' : 'r');
}

char selectModeReply(Zstar3SampleWidth width)
{
    return width == Zstar3SampleWidth::Bits8 ? kReplyMode8Bit : kReplyMode16Bit;
}

QByteArray readSample() { return plain('V'); }
QByteArray readExtendedSample() { return plain('v'); }
QByteArray readGRange() { return plain('G'); }
std::optional<QByteArray> writeGRange(std::uint8_t code) { return command('g', {code}); }
QByteArray readDataRate() { return plain('m'); }
std::optional<QByteArray> writeDataRate(std::uint8_t code) { return command('M', {code}); }

std::optional<QByteArray> focusSensor(std::uint8_t sensorIndex)
{
    if (sensorIndex > 15)
        return std::nullopt;
    return command('N', {sensorIndex});
}

QByteArray readFocusAndMask() { return plain('n'); }
QByteArray readSignalStrength() { return plain('S'); }
QByteArray readBoardInfo() { return plain('W'); }

std::optional<QByteArray> startBurst(std::uint16_t burstMask, MaskByteOrder order)
{
    const auto high = static_cast<std::uint8_t>(burstMask >> 8);
    const auto low = static_cast<std::uint8_t>(burstMask & 0xFFu);
    return order == MaskByteOrder::HighByteFirst ? command('X', {high, low}) : command('X', {low, high});
}

QByteArray stopBurst() { return plain('x'); }

std::uint16_t bootLoaderSafeMask(std::uint16_t sensorMask)
{
    constexpr auto kZ = static_cast<unsigned>(kBootLoaderByte);
    unsigned high = sensorMask >> 8;
    unsigned low = sensorMask & 0xFFu;
    // 0x5A has bit 0 clear, so setting it is the smallest change that leaves 'Z'.
    if (high == kZ)
        high |= 0x01u;
    if (low == kZ)
        low |= 0x01u;
    return static_cast<std::uint16_t>((high << 8) | low);
}

bool containsBootLoaderByte(QByteArrayView bytes)
{
    return bytes.contains(kBootLoaderByte);
}

} // namespace zstar3

// --- Zstar3Session ---

Zstar3Session::Zstar3Session()
    : Zstar3Session(Settings{})
{
}

Zstar3Session::Zstar3Session(const Settings& settings)
    : m_settings(settings)
    , m_burstMask(zstar3::bootLoaderSafeMask(settings.sensorMask))
{
    m_settings.attempts = std::max(1, m_settings.attempts);
    m_settings.replyTimeoutMs = std::max<std::int64_t>(1, m_settings.replyTimeoutMs);
}

void Zstar3Session::send(Output& out, std::optional<QByteArray> command, std::int64_t nowMs)
{
    // Last line of defence: nothing that contains 'Z' leaves the session.
    if (!command || zstar3::containsBootLoaderByte(*command)) {
        fail(QStringLiteral("refused to send a command containing the boot-loader byte 'Z'"));
        return;
    }
    out.toDevice.append(*command);
    ++m_diagnostics.commandsSent;
    m_deadlineMs = nowMs + m_settings.replyTimeoutMs;
}

void Zstar3Session::enter(State state, Output& out, std::int64_t nowMs)
{
    m_state = state;
    m_attemptsUsed = 1;
    switch (state) {
    case State::StoppingPrevious:
    case State::Stopping:
        send(out, zstar3::stopBurst(), nowMs);
        break;
    case State::AwaitingMode:
        send(out, zstar3::selectMode(m_settings.width), nowMs);
        break;
    case State::AwaitingBurstAck:
        m_ackMaskBytesPending = 0;
        m_ackMask = 0;
        send(out, zstar3::startBurst(m_burstMask, m_settings.maskByteOrder), nowMs);
        break;
    case State::Idle:
    case State::Streaming:
    case State::Stopped:
    case State::Failed:
        break;
    }
}

void Zstar3Session::resend(Output& out, std::int64_t nowMs)
{
    ++m_attemptsUsed;
    ++m_diagnostics.retries;
    switch (m_state) {
    case State::Stopping:
        send(out, zstar3::stopBurst(), nowMs);
        break;
    case State::AwaitingMode:
        send(out, zstar3::selectMode(m_settings.width), nowMs);
        break;
    case State::AwaitingBurstAck:
        m_ackMaskBytesPending = 0;
        send(out, zstar3::startBurst(m_burstMask, m_settings.maskByteOrder), nowMs);
        break;
    default:
        break;
    }
}

void Zstar3Session::fail(const QString& reason)
{
    m_state = State::Failed;
    m_failureReason = reason;
}

Zstar3Session::Output Zstar3Session::start(std::int64_t nowMs)
{
    Output out;
    m_diagnostics = {};
    m_failureReason.clear();
    enter(m_settings.stopBurstFirst ? State::StoppingPrevious : State::AwaitingMode, out, nowMs);
    return out;
}

Zstar3Session::Output Zstar3Session::receive(std::span<const char> bytes, std::int64_t nowMs)
{
    Output out;
    const char modeReply = zstar3::selectModeReply(m_settings.width);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const char c = bytes[i];
        switch (m_state) {
        case State::StoppingPrevious:
            if (c == zstar3::kReplyBurstOff) {
                m_diagnostics.previousBurstStopped = true;
                enter(State::AwaitingMode, out, nowMs);
            } else {
                ++m_diagnostics.handshakeBytesIgnored;
            }
            break;
        case State::AwaitingMode:
            if (c == modeReply)
                enter(State::AwaitingBurstAck, out, nowMs);
            else
                ++m_diagnostics.handshakeBytesIgnored;
            break;
        case State::AwaitingBurstAck:
            if (m_ackMaskBytesPending > 0 && c == '[' && m_settings.frameCountsAsBurstAck) {
                // A stick that acknowledges with a bare 'x' (no mask, or a shorter one) is
                // already streaming: taking the frame's '[' as a mask byte would cost the first
                // frame at every connect. The price of the other reading, a mask byte that
                // really is 0x5B, is one bad frame before the decoder resynchronises.
                m_ackMaskBytesPending = 0;
                m_state = State::Streaming;
                out.toDecoder.append(bytes.data() + i, static_cast<qsizetype>(bytes.size() - i));
                return out;
            }
            if (m_ackMaskBytesPending > 0) {
                const auto byte = static_cast<std::uint16_t>(static_cast<unsigned char>(c));
                const bool highFirst = m_settings.maskByteOrder == zstar3::MaskByteOrder::HighByteFirst;
                const bool isHigh = (m_ackMaskBytesPending == 2) == highFirst;
                m_ackMask = static_cast<std::uint16_t>(m_ackMask | (isHigh ? byte << 8 : byte));
                if (--m_ackMaskBytesPending == 0) {
                    m_diagnostics.connectedMask = m_ackMask;
                    m_state = State::Streaming;
                }
            } else if (c == zstar3::kReplyBurstOn) {
                m_ackMaskBytesPending = 2;
            } else if (c == '[' && m_settings.frameCountsAsBurstAck) {
                m_state = State::Streaming;
                out.toDecoder.append(bytes.data() + i, static_cast<qsizetype>(bytes.size() - i));
                return out;
            } else {
                ++m_diagnostics.handshakeBytesIgnored;
            }
            break;
        case State::Streaming:
            out.toDecoder.append(bytes.data() + i, static_cast<qsizetype>(bytes.size() - i));
            return out;
        case State::Stopping:
            if (c == zstar3::kReplyBurstOff) {
                m_diagnostics.stopConfirmed = true;
                m_state = State::Stopped;
            } else {
                out.toDecoder.append(c);
            }
            break;
        case State::Idle:
        case State::Stopped:
        case State::Failed:
            ++m_diagnostics.handshakeBytesIgnored;
            break;
        }
    }
    Output late = poll(nowMs);
    out.toDevice.append(late.toDevice);
    return out;
}

Zstar3Session::Output Zstar3Session::poll(std::int64_t nowMs)
{
    Output out;
    const std::optional<std::int64_t> deadline = nextDeadlineMs();
    if (!deadline || nowMs < *deadline)
        return out;
    const bool attemptsLeft = m_attemptsUsed < m_settings.attempts;
    switch (m_state) {
    case State::StoppingPrevious:
        // A stick that was not bursting need not answer; carry on with the handshake.
        enter(State::AwaitingMode, out, nowMs);
        break;
    case State::AwaitingMode:
        if (attemptsLeft)
            resend(out, nowMs);
        else
            fail(QStringLiteral("no '%1' reply to '%2' after %3 attempts of %4 ms")
                     .arg(QChar::fromLatin1(zstar3::selectModeReply(m_settings.width)))
                     .arg(QString::fromLatin1(zstar3::selectMode(m_settings.width)))
                     .arg(m_settings.attempts)
                     .arg(m_settings.replyTimeoutMs));
        break;
    case State::AwaitingBurstAck:
        if (attemptsLeft)
            resend(out, nowMs);
        else
            fail(QStringLiteral("no 'x' reply or frame after 'X' (burst on) after %1 attempts of %2 ms")
                     .arg(m_settings.attempts)
                     .arg(m_settings.replyTimeoutMs));
        break;
    case State::Stopping:
        if (attemptsLeft)
            resend(out, nowMs);
        else
            m_state = State::Stopped;  // closing anyway; stopConfirmed stays false
        break;
    default:
        break;
    }
    return out;
}

Zstar3Session::Output Zstar3Session::stop(std::int64_t nowMs)
{
    Output out;
    if (m_state == State::Idle || m_state == State::Stopped)
        return out;
    // Even after a failure the stick may be bursting, and 'x' is harmless.
    enter(State::Stopping, out, nowMs);
    return out;
}

std::optional<std::int64_t> Zstar3Session::nextDeadlineMs() const
{
    switch (m_state) {
    case State::StoppingPrevious:
    case State::AwaitingMode:
    case State::AwaitingBurstAck:
    case State::Stopping:
        return m_deadlineMs;
    default:
        return std::nullopt;
    }
}

} // namespace accelnav::io
