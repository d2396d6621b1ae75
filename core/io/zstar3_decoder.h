#pragma once

// Streaming decoder of the ZSTAR3 burst-mode frames (docs/protocols.md §6): bytes in, time-stamped
// samples and typed warnings out, never a port. It resynchronises on every '[' and keeps
// at most one frame body (66 bytes), however much garbage arrives. Hex digits of either
// case are accepted; CR, LF, tab and space between frames are ignored, not counted as
// garbage (a setting); anything else outside a frame is garbage, one warning per run.
//
// Time: the 24-bit receive-time counter (4 µs steps) is unwrapped into a monotonic
// stream time. A frame's receive time stamps its LAST sample (the stick stamps a frame
// when it arrives, after the last sample was taken); the samples before it are spaced by
// the configured sample period. The stream's origin is its first sample: the first
// frame's first sample is at timeOriginS (0 after reset()).
//
// Dropped frames: per sensor board, a counter gap above dropThresholdFrames frame
// periods (a frame period = the frame's sample count / sampleRateHz: 1/30 s for the
// 4-sample frames at 120 Hz; sampleRateHz must match the stick's data rate) counts
// round(gap / period) − 1 dropped frames of that frame's sample count. A counter step
// back (a modular difference above 2^23 ticks, 33.5 s) cannot be a gap: the time line
// is re-anchored one frame period after the previous frame and a warning says so.
// Gaps longer than one counter period (67.1 s) are undetectable from the counter alone.

#include "io/decoder_warning.h"
#include "io/zstar3_protocol.h"

#include <QByteArrayView>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace accelnav::io {

/// ZSTAR3 burst-frame decoder: Settings / feed / Diagnostics.
class Zstar3Decoder final {
public:
    struct Settings {
        Zstar3Format format;                                        ///< the unverified facts, docs/protocols.md §5 defaults
        Zstar3WidthChoice widthChoice = Zstar3WidthChoice::FromLength;
        double dropThresholdFrames = 1.5;       ///< per-sensor gap, in frame periods, above which frames count as dropped
        std::uint16_t acceptedSensorMask = 0xFFFF;  ///< boards whose frames become samples (bit i = board i)
        bool ignoreWhitespaceBetweenFrames = true;  ///< CR, LF, tab, space outside frames are not garbage
    };

    /// Running totals since reset(); restartTime() keeps them.
    struct Diagnostics {
        std::uint64_t bytesReceived = 0;
        std::uint64_t framesOk = 0;           ///< frames that parsed (other boards' included)
        std::uint64_t badFrames = 0;          ///< one per bad-frame warning (isBadFrame)
        std::uint64_t bytesDiscarded = 0;     ///< garbage and the bytes of bad frames
        std::uint64_t bytesIgnored = 0;       ///< whitespace between frames
        std::uint64_t samplesDecoded = 0;
        std::uint64_t framesOtherSensor = 0;  ///< good frames of boards outside acceptedSensorMask
        std::uint64_t droppedFrames = 0;
        std::uint64_t droppedSamples = 0;
        std::uint64_t timeStepsBack = 0;      ///< counter steps back (re-anchored)
        std::uint64_t samplesTimeClamped = 0; ///< samples moved forward to keep a board's time non-decreasing
    };

    /// The most bytes the decoder ever holds between calls (one frame body).
    static constexpr std::size_t kMaxBufferedBytes = kZstar3MaxFrameHexDigits;

    Zstar3Decoder();
    explicit Zstar3Decoder(const Settings& settings);

    /// Forgets everything: partial frame, time line (origin back to 0), statistics, stream offset.
    void reset();
    /// After a reconnect: drops any partial frame (its bytes count as discarded) and starts a
    /// new time line whose first sample is at `timeOriginS`; statistics and offsets continue.
    void restartTime(double timeOriginS);

    /// Decodes `bytes`, appending samples and warnings to `out` (not cleared) and, if
    /// `framesOut` is given, each good frame of an accepted board.
    void feed(std::span<const char> bytes, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut = nullptr);
    /// Convenience: decodes `bytes` into a fresh batch.
    [[nodiscard]] DecodedBatch feed(QByteArrayView bytes, std::vector<Zstar3Frame>* framesOut = nullptr);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    /// Bytes of a partial frame held for the next call (never above kMaxBufferedBytes).
    [[nodiscard]] std::size_t bufferedBytes() const { return m_bodyLength; }
    /// Offset of the next byte to be fed, counted since reset().
    [[nodiscard]] std::uint64_t streamOffset() const { return m_offset; }

private:
    enum class Phase : std::uint8_t { SeekingStart, InFrame, SkippingBadFrame };

    struct BoardTrack {
        bool seen = false;
        std::int64_t lastTicks = 0;   ///< unwrapped receive time of the board's last frame
        double lastSampleS = 0.0;
    };

    void consume(char c, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut);
    void startFrame();
    void completeFrame(DecodedBatch& out, std::vector<Zstar3Frame>* framesOut);
    void badFrame(DecoderWarningKind kind, std::uint64_t byteCount, const QString& reason, DecodedBatch& out);
    void acceptFrame(Zstar3Frame& frame, DecodedBatch& out, std::vector<Zstar3Frame>* framesOut);
    /// Unwraps the frame's receive counter into m_ticks (a step back re-anchors, warned).
    void advanceTime(const Zstar3Frame& frame, double framePeriodTicks, DecodedBatch& out);
    /// Warns of the frames a board lost since its last one, from the gap in receive time.
    void checkForDroppedFrames(const BoardTrack& board, const Zstar3Frame& frame, double framePeriodTicks,
                               DecodedBatch& out);
    /// The frame's samples, stamped back from the frame's time and never before the board's last.
    void appendSamples(BoardTrack& board, const Zstar3Frame& frame, double frameTimeS, DecodedBatch& out);
    void flushGarbage(DecodedBatch& out);

    Settings m_settings;
    Diagnostics m_diagnostics;

    Phase m_phase = Phase::SeekingStart;
    std::array<char, kMaxBufferedBytes> m_body{};
    std::size_t m_bodyLength = 0;
    std::uint64_t m_offset = 0;
    std::uint64_t m_frameStart = 0;
    std::uint64_t m_garbageStart = 0;
    std::uint64_t m_garbageLength = 0;

    bool m_timeStarted = false;
    double m_timeOriginS = 0.0;
    double m_firstFrameLeadS = 0.0;   ///< (n₀ − 1)·period: puts the first frame's first sample at the origin
    std::uint32_t m_lastRawTicks = 0;
    std::int64_t m_ticks = 0;         ///< unwrapped counter of the last frame, relative to the first
    std::array<BoardTrack, 16> m_boards{};
};

} // namespace accelnav::io
