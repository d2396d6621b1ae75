#include "io/zstar3_session.h"

#include <algorithm>

namespace accelnav::io {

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

void Zstar3Session::sendCommandOf(State state, Output& out, std::int64_t nowMs)
{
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
        send(out, zstar3::startBurst(m_burstMask, m_settings.maskByteOrder), nowMs);
        break;
    case State::Idle:
    case State::Streaming:
    case State::Stopped:
    case State::Failed:
        break;
    }
}

void Zstar3Session::enter(State state, Output& out, std::int64_t nowMs)
{
    m_state = state;
    m_attemptsUsed = 1;
    if (state == State::AwaitingBurstAck)
        m_ackMask = 0;
    sendCommandOf(state, out, nowMs);
}

void Zstar3Session::resend(Output& out, std::int64_t nowMs)
{
    ++m_attemptsUsed;
    ++m_diagnostics.retries;
    sendCommandOf(m_state, out, nowMs);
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
