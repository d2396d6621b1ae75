#pragma once

// The ZSTAR3 session handshake (docs/protocols.md §3; manual §5.4) as a state machine fed with bytes
// and a clock, so tests and a stand-in stick need no port.

#include "io/zstar3_protocol.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <optional>
#include <span>

namespace accelnav::io {

/// Session start/stop with the stick, driven by bytes and a millisecond clock the caller
/// supplies. Start: optionally 'x' (a burst left running by an earlier run), then the mode
/// handshake ('r'→'z' or 'R'→'N'), then 'X'+mask until 'x'+connected mask (or the first
/// frame) arrives; each reply is awaited `replyTimeoutMs` and the command sent up to
/// `attempts` times. Stop: 'x' until 'X'; frames arriving meanwhile still go to the decoder.
class Zstar3Session final {
public:
    struct Settings {
        Zstar3SampleWidth width = Zstar3SampleWidth::Bits16;
        std::uint16_t sensorMask = 0x0001;    ///< boards to stream, bit i = board i
        zstar3::MaskByteOrder maskByteOrder = zstar3::MaskByteOrder::HighByteFirst;  ///< unverified
        bool stopBurstFirst = true;           ///< send 'x' before the handshake; a missing 'X' is not an error
        std::int64_t replyTimeoutMs = 300;    ///< wait for each reply, ms
        int attempts = 3;                     ///< sends of each command before giving up
        bool frameCountsAsBurstAck = true;    ///< a '[' while awaiting 'x'+mask means burst is on
    };

    enum class State : std::uint8_t {
        Idle,              ///< nothing sent yet
        StoppingPrevious,  ///< sent 'x', awaiting 'X' (or the timeout) before the handshake
        AwaitingMode,      ///< sent 'r'/'R', awaiting 'z'/'N'
        AwaitingBurstAck,  ///< sent 'X'+mask, awaiting 'x'+mask or a frame
        Streaming,         ///< every byte goes to the decoder
        Stopping,          ///< sent 'x', awaiting 'X'; bytes before it go to the decoder
        Stopped,           ///< burst off (confirmed or timed out)
        Failed,            ///< a reply never came; failureReason() says which
    };

    /// What the caller must do after a call: write `toDevice`, feed `toDecoder` to Zstar3Decoder.
    struct Output {
        QByteArray toDevice;
        QByteArray toDecoder;
    };

    struct Diagnostics {
        int commandsSent = 0;                    ///< commands written, retries included
        int retries = 0;                         ///< commands re-sent after a timeout
        std::uint64_t handshakeBytesIgnored = 0; ///< bytes neither a reply nor burst data
        std::optional<std::uint16_t> connectedMask;  ///< from the 'x' reply to 'X'
        bool previousBurstStopped = false;       ///< the initial 'x' was answered
        bool stopConfirmed = false;              ///< the final 'x' was answered with 'X'
    };

    Zstar3Session();
    explicit Zstar3Session(const Settings& settings);

    /// Begins (or restarts) the start sequence at time `nowMs`.
    [[nodiscard]] Output start(std::int64_t nowMs);
    /// Handles bytes read from the device at `nowMs`, then any timeout that has passed.
    [[nodiscard]] Output receive(std::span<const char> bytes, std::int64_t nowMs);
    /// Handles timeouts and retries; call at or after nextDeadlineMs().
    [[nodiscard]] Output poll(std::int64_t nowMs);
    /// Begins the stop sequence (sends 'x' unless nothing was ever sent).
    [[nodiscard]] Output stop(std::int64_t nowMs);

    [[nodiscard]] State state() const { return m_state; }
    /// Set when state() is Failed: which reply never came.
    [[nodiscard]] const QString& failureReason() const { return m_failureReason; }
    /// When poll() next has something to do, if anything is awaited.
    [[nodiscard]] std::optional<std::int64_t> nextDeadlineMs() const;
    /// The mask actually sent after 'X' (sensorMask widened by bootLoaderSafeMask).
    [[nodiscard]] std::uint16_t burstMask() const { return m_burstMask; }
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }

private:
    void send(Output& out, std::optional<QByteArray> command, std::int64_t nowMs);
    void enter(State state, Output& out, std::int64_t nowMs);
    /// The command a state waits on a reply to, sent on entry and on each retry.
    void sendCommandOf(State state, Output& out, std::int64_t nowMs);
    void resend(Output& out, std::int64_t nowMs);
    void fail(const QString& reason);

    Settings m_settings;
    std::uint16_t m_burstMask = 0;
    State m_state = State::Idle;
    int m_attemptsUsed = 0;
    std::int64_t m_deadlineMs = 0;
    int m_ackMaskBytesPending = 0;
    std::uint16_t m_ackMask = 0;
    QString m_failureReason;
    Diagnostics m_diagnostics;
};

} // namespace accelnav::io
