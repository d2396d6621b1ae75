#include "io/zstar3_protocol.h"

#include <algorithm>
#include <cmath>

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
    // MMA7456L: doubling the range halves the sensitivity (docs/protocols.md §1).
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

} // namespace accelnav::io
