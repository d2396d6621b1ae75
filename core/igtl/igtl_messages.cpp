#include "igtl/igtl_messages.h"

#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>

#include <algorithm>
#include <chrono>
#include <cstring>

namespace accelnav::openigtlink {

namespace {

/// Big-endian unsigned integer of `size` bytes.
[[nodiscard]] std::uint64_t readBigEndian(const char* bytes, std::size_t size)
{
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < size; ++i)
        value = (value << 8) | static_cast<unsigned char>(bytes[i]);
    return value;
}

/// A fixed-size, NUL-padded name field.
[[nodiscard]] std::string nameField(const char* bytes, std::size_t size)
{
    std::size_t length = 0;
    while (length < size && bytes[length] != '\0')
        ++length;
    return std::string(bytes, length);
}

void stamp(::igtl::MessageBase* message, WallTime wall)
{
    using namespace std::chrono;
    ::igtl::TimeStamp::Pointer ts = ::igtl::TimeStamp::New();
    const nanoseconds sinceEpoch = std::max(nanoseconds{0}, duration_cast<nanoseconds>(wall.time_since_epoch()));
    const seconds whole = floor<seconds>(sinceEpoch);
    ts->SetTime(static_cast<igtlUint32>(whole.count()), static_cast<igtlUint32>((sinceEpoch - whole).count()));
    message->SetTimeStamp(ts);
}

[[nodiscard]] QByteArray packed(::igtl::MessageBase* message)
{
    message->Pack();   // the header, the body and the body's CRC-64
    return QByteArray(static_cast<const char*>(message->GetPackPointer()), static_cast<qsizetype>(message->GetPackSize()));
}

} // namespace

MessageHeader parseHeader(const char* bytes)
{
    // Field offsets of the 58-byte header (the same in versions 1 and 2).
    MessageHeader h;
    h.version = static_cast<std::uint16_t>(readBigEndian(bytes, 2));
    h.type = nameField(bytes + 2, IGTL_HEADER_TYPE_SIZE);
    h.deviceName = nameField(bytes + 14, IGTL_HEADER_NAME_SIZE);
    h.timestamp = readBigEndian(bytes + 34, 8);
    h.bodySize = readBigEndian(bytes + 42, 8);
    h.crc = readBigEndian(bytes + 50, 8);
    return h;
}

WallTime wallTimeOf(acquisition::SteadyTime steady)
{
    using namespace std::chrono;
    const acquisition::SteadyTime steadyNow = steady_clock::now();
    const WallTime wallNow = system_clock::now();
    return wallNow - duration_cast<system_clock::duration>(steadyNow - steady);
}

WallTime timestampToWallTime(std::uint64_t timestamp)
{
    using namespace std::chrono;
    // 32.32 fixed point: whole seconds above, 2^-32 s below.
    const seconds whole(static_cast<seconds::rep>(timestamp >> 32));
    const nanoseconds fraction(static_cast<nanoseconds::rep>(((timestamp & 0xFFFFFFFFULL) * 1'000'000'000ULL) >> 32));
    return WallTime(duration_cast<system_clock::duration>(whole + fraction));
}

QByteArray transformMessage(const char* deviceName, const dsp::Mat3& rotation, const dsp::Vec3& translationMm,
                            WallTime wall)
{
    ::igtl::TransformMessage::Pointer message = ::igtl::TransformMessage::New();
    message->SetDeviceName(deviceName);
    ::igtl::Matrix4x4 matrix;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            matrix[r][c] = static_cast<float>(rotation(r, c));
        matrix[r][3] = static_cast<float>(translationMm[r]);
    }
    matrix[3][0] = matrix[3][1] = matrix[3][2] = 0.0F;
    matrix[3][3] = 1.0F;
    message->SetMatrix(matrix);
    stamp(message.GetPointer(), wall);
    return packed(message.GetPointer());
}

QByteArray stringMessage(const char* deviceName, const std::string& utf8, WallTime wall)
{
    ::igtl::StringMessage::Pointer message = ::igtl::StringMessage::New();
    message->SetDeviceName(deviceName);
    message->SetEncoding(kUtf8Encoding);
    message->SetString(utf8.c_str());
    stamp(message.GetPointer(), wall);
    return packed(message.GetPointer());
}

QByteArray statusMessage(const char* deviceName, const std::string& statusText, WallTime wall)
{
    ::igtl::StatusMessage::Pointer message = ::igtl::StatusMessage::New();
    message->SetDeviceName(deviceName);
    message->SetCode(::igtl::StatusMessage::STATUS_OK);
    message->SetSubCode(0);
    message->SetErrorName("");
    message->SetStatusString(statusText.c_str());
    stamp(message.GetPointer(), wall);
    return packed(message.GetPointer());
}

} // namespace accelnav::openigtlink
