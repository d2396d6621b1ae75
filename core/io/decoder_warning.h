#pragma once

// What the serial-input decoders (ZSTAR3 burst frames, line protocol; docs/protocols.md §6, §7) hand
// back besides samples: typed warnings that name the byte offset in the stream, so a
// link-health display can count them and a log can say exactly where the stream broke.

#include "dsp/types.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace accelnav::io {

/// Why a decoder discarded bytes or doubts its timing.
enum class DecoderWarningKind : std::uint8_t {
    // ZSTAR3 framing; every kind from UnmatchedFrameEnd to UnexpectedSampleWidth is one bad frame
    GarbageBytes,           ///< bytes outside any frame were discarded (one warning per run)
    UnmatchedFrameEnd,      ///< ']' with no '[' before it
    TruncatedFrame,         ///< '[' arrived before the previous frame's ']'
    NonHexCharacter,        ///< a byte inside a frame was not a hex digit
    BadFrameLength,         ///< the hex digit count matches no header + 1–4 samples + status layout
    FrameTooLong,           ///< more hex digits than the longest frame, and still no ']'
    UnexpectedSampleWidth,  ///< a valid 8-bit frame while 16-bit is forced, or the reverse
    // ZSTAR3 timing
    DroppedFrames,          ///< the receive-time counter jumped by more than the drop threshold
    TimeSteppedBack,        ///< the receive-time counter went backwards; the time line was re-anchored
    // line protocol; every kind here is one bad line
    LineTooLong,            ///< no newline within the line length limit; discarded up to the next newline
    WrongFieldCount,        ///< not 4 (t_ms,ax,ay,az), 5 (…,button), 7 (…,gx,gy,gz) or 8 (…,gz,button) comma-separated fields
    NonNumericField,        ///< a field is not a decimal number
    NonFiniteValue,         ///< a field is NaN or infinite
    BadButtonField,         ///< the button field is not 0 or 1
    DecreasingTime,         ///< t_ms smaller than the previous accepted line's
};

/// Stable lowercase name of a warning kind, for logs and JSON.
[[nodiscard]] constexpr const char* decoderWarningName(DecoderWarningKind kind)
{
    switch (kind) {
    case DecoderWarningKind::GarbageBytes: return "garbage-bytes";
    case DecoderWarningKind::UnmatchedFrameEnd: return "unmatched-frame-end";
    case DecoderWarningKind::TruncatedFrame: return "truncated-frame";
    case DecoderWarningKind::NonHexCharacter: return "non-hex-character";
    case DecoderWarningKind::BadFrameLength: return "bad-frame-length";
    case DecoderWarningKind::FrameTooLong: return "frame-too-long";
    case DecoderWarningKind::UnexpectedSampleWidth: return "unexpected-sample-width";
    case DecoderWarningKind::DroppedFrames: return "dropped-frames";
    case DecoderWarningKind::TimeSteppedBack: return "time-stepped-back";
    case DecoderWarningKind::LineTooLong: return "line-too-long";
    case DecoderWarningKind::WrongFieldCount: return "wrong-field-count";
    case DecoderWarningKind::NonNumericField: return "non-numeric-field";
    case DecoderWarningKind::NonFiniteValue: return "non-finite-value";
    case DecoderWarningKind::BadButtonField: return "bad-button-field";
    case DecoderWarningKind::DecreasingTime: return "decreasing-time";
    }
    return "unknown";
}

/// True for the kinds that each stand for one discarded ZSTAR3 frame.
[[nodiscard]] constexpr bool isBadFrame(DecoderWarningKind kind)
{
    return kind >= DecoderWarningKind::UnmatchedFrameEnd
        && kind <= DecoderWarningKind::UnexpectedSampleWidth;
}

/// True for the kinds that each stand for one discarded protocol line.
[[nodiscard]] constexpr bool isBadLine(DecoderWarningKind kind)
{
    return kind >= DecoderWarningKind::LineTooLong;
}

/// One typed warning, located by its byte offset in the stream fed since the last reset.
struct DecoderWarning {
    DecoderWarningKind kind = DecoderWarningKind::GarbageBytes;
    std::uint64_t byteOffset = 0;   ///< offset of the first byte concerned (0 = first byte fed)
    std::uint64_t byteCount = 0;    ///< bytes concerned (the run, the bad frame, the bad line)
    std::uint64_t count = 1;        ///< events this warning stands for (e.g. the number of dropped frames)
    std::uint64_t lineNumber = 0;   ///< 1-based line number (line protocol only; 0 otherwise)
    QString reason;                 ///< human-readable detail, without the location

    /// "byte 1234: reason" or, for the line protocol, "byte 1234 (line 12): reason".
    [[nodiscard]] QString toString() const
    {
        const QString where = lineNumber > 0
            ? QStringLiteral("byte %1 (line %2)").arg(byteOffset).arg(lineNumber)
            : QStringLiteral("byte %1").arg(byteOffset);
        return QStringLiteral("%1: %2").arg(where, reason);
    }
};

/// Samples and warnings one feed of bytes produced, in stream order.
struct DecodedBatch {
    std::vector<dsp::Sample> samples;
    std::vector<DecoderWarning> warnings;

    /// Empties both lists but keeps their capacity, so a worker can reuse one batch.
    void clear()
    {
        samples.clear();
        warnings.clear();
    }
};

} // namespace accelnav::io
