#pragma once

// The ZSTAR3 USB stick's serial protocol (docs/protocols.md §1–§5; ZSTAR3 Reference Design Manual
// Rev. 0.1, §5.4, Tables 5-4, 5-7, 5-8): the burst-mode frame layout with a parser and
// an encoder, and the ASCII command bytes; the session start/stop handshake is
// zstar3_session.h.
//
// Verified by the manual: the command letters and their replies, the frame layout
// `[ttttttmm(xxyyzz|xxxxyyyyzzzz)dd…ss]` with 1–4 samples, 24-bit receive time in 4 µs
// steps. NOT verified, hence settings with the defaults docs/protocols.md §5 fixes: the baud rate,
// the data-rate and g-range codes, the 16-bit scaling, the bit maps of the manage and
// status bytes (sensor index = low nibble, button = status bit 0), and the byte order
// of the burst sensor mask.
//
// The boot-loader command `Z` cannot be produced through this header: no function takes
// a free command letter, and an argument byte that would equal 'Z' is refused (or, for
// the burst mask, widened to a mask without that byte).

#include "dsp/types.h"

#include <QByteArray>
#include <QByteArrayView>
#include <QString>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace accelnav::io {

/// Width of the x, y, z fields of a burst frame.
enum class Zstar3SampleWidth : std::uint8_t {
    Bits8,   ///< 2 hex digits per axis (the stick answered 'N' to 'R')
    Bits16,  ///< 4 hex digits per axis, big-endian (the stick answered 'z' to 'r')
};

/// Frame layout in hex digits (manual p. 5-43): header = 6 time + 2 manage, trailer = 2 status.
inline constexpr std::size_t kZstar3HeaderHexDigits = 8;
inline constexpr std::size_t kZstar3TrailerHexDigits = 2;
inline constexpr std::size_t kZstar3SampleHexDigits8Bit = 8;    ///< xx yy zz dd
inline constexpr std::size_t kZstar3SampleHexDigits16Bit = 14;  ///< xxxx yyyy zzzz dd
inline constexpr std::size_t kZstar3MaxSamplesPerFrame = 4;
/// The longest frame body (16-bit, 4 samples): 66 hex digits between '[' and ']'.
inline constexpr std::size_t kZstar3MaxFrameHexDigits =
    kZstar3HeaderHexDigits + kZstar3MaxSamplesPerFrame * kZstar3SampleHexDigits16Bit + kZstar3TrailerHexDigits;
/// The receive-time counter wraps at 2^24 ticks.
inline constexpr std::uint32_t kZstar3TickModulus = 1U << 24;

/// Hex digits between the brackets of a frame of this width and sample count.
[[nodiscard]] constexpr std::size_t zstar3FrameHexDigits(Zstar3SampleWidth width, std::size_t sampleCount)
{
    return kZstar3HeaderHexDigits + kZstar3TrailerHexDigits
        + sampleCount * (width == Zstar3SampleWidth::Bits8 ? kZstar3SampleHexDigits8Bit : kZstar3SampleHexDigits16Bit);
}

/// Width and sample count a frame body length stands for.
struct Zstar3Layout {
    Zstar3SampleWidth width = Zstar3SampleWidth::Bits16;
    std::size_t sampleCount = 0;
};

/// Layout of a body of `hexDigits` digits, or none. The 8-bit lengths (18, 26, 34, 42) and
/// the 16-bit ones (24, 38, 52, 66) never coincide for 1–4 samples, so the length alone
/// decides the width: no tie-break setting is needed (Zstar3WidthChoice can still force one).
[[nodiscard]] std::optional<Zstar3Layout> zstar3LayoutForLength(std::size_t hexDigits);

/// How a decoder accepts the two widths.
enum class Zstar3WidthChoice : std::uint8_t {
    FromLength,  ///< either, as the length says (default)
    Only8Bit,    ///< 16-bit frames are bad (the session selected 8-bit mode)
    Only16Bit,   ///< 8-bit frames are bad (the session selected 16-bit mode)
};

/// One x, y, z sample of a frame in raw two's-complement counts, with its data-status byte.
struct Zstar3RawSample {
    std::int16_t x = 0;
    std::int16_t y = 0;
    std::int16_t z = 0;
    std::uint8_t dataStatus = 0;

    friend bool operator==(const Zstar3RawSample&, const Zstar3RawSample&) = default;
};

/// One burst frame: what the stick sent, plus where and when the decoder placed it.
struct Zstar3Frame {
    std::uint32_t receiveTicks = 0;   ///< 24-bit receive-time counter, 4 µs per tick (unverified step: Zstar3Format::tickS)
    std::uint8_t manage = 0;          ///< low nibble = sensor index, high nibble = rate/mode code (bit map unverified)
    std::uint8_t frameStatus = 0;     ///< g-range, buttons, events of the last sample (bit map unverified)
    Zstar3SampleWidth width = Zstar3SampleWidth::Bits16;
    std::uint8_t sampleCount = 0;     ///< 1–4 samples in `samples`
    std::array<Zstar3RawSample, kZstar3MaxSamplesPerFrame> samples{};
    // Set by Zstar3Decoder; ignored by the encoder and by operator==.
    double receiveTimeS = 0.0;        ///< unwrapped stream time given to the frame (= its last sample's), s
    std::uint64_t byteOffset = 0;     ///< stream offset of the frame's '['

    [[nodiscard]] std::uint8_t sensorIndex() const { return static_cast<std::uint8_t>(manage & 0x0Fu); }
    [[nodiscard]] std::uint8_t rateModeCode() const { return static_cast<std::uint8_t>(manage >> 4); }
    /// Same wire content (time, manage, status, width, the used samples).
    [[nodiscard]] bool sameWireContent(const Zstar3Frame& other) const;
};

/// The unverified facts of the frame format, with docs/protocols.md §5's defaults, shared by the decoder and the encoder.
struct Zstar3Format {
    double countsPerG16BitAt2G = 16384.0;  ///< counts per g of a 16-bit field at ±2 g (0x4000 = 1 g)
    double countsPerG8BitAt2G = 64.0;      ///< counts per g of an 8-bit field at ±2 g (MMA7456L)
    int gRangeG = 2;                       ///< ±2, ±4 or ±8 g; counts per g scale by 2 / gRangeG
    std::uint8_t buttonMask = 0x01;        ///< frame-status bits meaning "stroke button held"
    double sampleRateHz = 120.0;           ///< configured data rate: spacing of the samples inside a frame, Hz
    double tickS = 4.0e-6;                 ///< receive-time counter step, s

    /// Counts per g of a field of this width at the configured g-range.
    [[nodiscard]] double countsPerG(Zstar3SampleWidth width) const;
    /// Sample period 1 / sampleRateHz, s.
    [[nodiscard]] double samplePeriodS() const { return 1.0 / sampleRateHz; }
};

/// Why a frame body failed to parse.
enum class Zstar3FrameError : std::uint8_t {
    None,
    NonHexCharacter,   ///< `errorIndex` is the offending character's index in the body
    BadLength,         ///< no layout has this many digits
    UnexpectedWidth,   ///< a valid layout of the width Zstar3WidthChoice excludes (frame.width, sampleCount set)
};

/// A parsed frame body, or the reason it is not one.
struct Zstar3ParsedFrame {
    Zstar3Frame frame;
    Zstar3FrameError error = Zstar3FrameError::None;
    std::size_t errorIndex = 0;
    [[nodiscard]] bool ok() const { return error == Zstar3FrameError::None; }
};

/// Parses the hex digits between '[' and ']' (the brackets excluded).
[[nodiscard]] Zstar3ParsedFrame parseZstar3FrameBody(std::string_view body,
                                                     Zstar3WidthChoice widthChoice = Zstar3WidthChoice::FromLength);

/// Frame text `[…]` in upper-case hex as the stick sends it. 8-bit fields are the low byte
/// of each count (keep them in −128…127: makeZstar3Frame saturates); sampleCount is
/// clamped to 0–4, and 0 gives a frame every decoder rejects.
[[nodiscard]] QByteArray encodeZstar3Frame(const Zstar3Frame& frame);

/// Counts a field of this width reads for `accelG`: rounded to nearest and saturated to the field's range.
[[nodiscard]] std::int16_t zstar3CountsFromG(double accelG, Zstar3SampleWidth width, const Zstar3Format& format);

/// A frame carrying up to 4 accelerations in g, as the stick would send them (for tests and
/// a stand-in stick). Data-status bytes are 0; the frame status holds the button bits if held.
[[nodiscard]] Zstar3Frame makeZstar3Frame(std::uint32_t receiveTicks, std::uint8_t sensorIndex,
                                          std::span<const dsp::Vec3> accelG, bool buttonHeld,
                                          Zstar3SampleWidth width, const Zstar3Format& format = {},
                                          std::uint8_t rateModeCode = 0x0A);

/// Command bytes of the stick (manual Tables 5-4, 5-7, 5-8). Each function returns the whole
/// command; arguments are single binary bytes whose codes the manual does not list (unverified).
namespace zstar3 {

inline constexpr char kReplyMode8Bit = 'N';     ///< answer to 'R'
inline constexpr char kReplyMode16Bit = 'z';    ///< answer to 'r'
inline constexpr char kReplyBurstOn = 'x';      ///< answer to 'X'+mask, followed by the 2-byte connected-sensor mask
inline constexpr char kReplyBurstOff = 'X';     ///< answer to 'x'
/// The boot-loader command: no function here can emit this byte.
inline constexpr char kBootLoaderByte = 'Z';

/// Byte order of the 16-bit sensor masks after 'X' and in its reply (unverified).
enum class MaskByteOrder : std::uint8_t { HighByteFirst, LowByteFirst };

/// 'R' (8-bit mode, reply 'N') or 'r' (16-bit mode, reply 'z').
[[nodiscard]] QByteArray selectMode(Zstar3SampleWidth width);
/// The reply that confirms selectMode(width).
[[nodiscard]] char selectModeReply(Zstar3SampleWidth width);
/// 'V': read one sample (6 bytes back in 8-bit mode, 9 in 16-bit mode).
[[nodiscard]] QByteArray readSample();
/// 'v': read one extended 16-bit sample with status, temperature and band gap (17 bytes back).
[[nodiscard]] QByteArray readExtendedSample();
/// 'G': read the g-select code (1 byte back).
[[nodiscard]] QByteArray readGRange();
/// 'g'+code: write the g-select code (reply 'G', result); none if the code byte would be 'Z'.
[[nodiscard]] std::optional<QByteArray> writeGRange(std::uint8_t code);
/// 'm': read the data-rate code (1 byte back).
[[nodiscard]] QByteArray readDataRate();
/// 'M'+code: set the data-rate code (reply 'm', result); none if the code byte would be 'Z'.
[[nodiscard]] std::optional<QByteArray> writeDataRate(std::uint8_t code);
/// 'N'+index: focus the sensor-board commands on board 0–15 (reply 'n', result); none for other indices.
[[nodiscard]] std::optional<QByteArray> focusSensor(std::uint8_t sensorIndex);
/// 'n': read the focused index and the connected-sensor mask (3 bytes back).
[[nodiscard]] QByteArray readFocusAndMask();
/// 'S': read the sensor and USB signal strengths (2 bytes back).
[[nodiscard]] QByteArray readSignalStrength();
/// 'W': read sensor type, board type, sensor subtype and ZSTAR version (5 bytes back).
[[nodiscard]] QByteArray readBoardInfo();
/// 'X'+mask: start burst mode for the boards of `burstMask` (bit i = board i); none if a
/// mask byte would be 'Z' (pass the mask through bootLoaderSafeMask first).
[[nodiscard]] std::optional<QByteArray> startBurst(std::uint16_t burstMask, MaskByteOrder order);
/// 'x': stop burst mode (reply 'X').
[[nodiscard]] QByteArray stopBurst();

/// The smallest superset of `sensorMask` whose two bytes both differ from 'Z' (0x5A): a
/// 0x5A byte gains its lowest bit (board 0 or 8). The decoder drops the extra board's
/// frames when given the original mask as Zstar3Decoder::Settings::acceptedSensorMask.
[[nodiscard]] std::uint16_t bootLoaderSafeMask(std::uint16_t sensorMask);
/// True if `bytes` holds the boot-loader byte 'Z' anywhere.
[[nodiscard]] bool containsBootLoaderByte(QByteArrayView bytes);

} // namespace zstar3

} // namespace accelnav::io
