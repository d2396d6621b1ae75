// The ZSTAR3 stick's ASCII commands (manual §5.4, Table 5-4), each built so that the
// boot-loader byte 'Z' can never be sent.

#include "io/zstar3_protocol.h"

#include <initializer_list>

namespace accelnav::io {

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

} // namespace accelnav::io
