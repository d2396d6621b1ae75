#include "igtl/igtl_messages.h"

#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>
#include <igtl_header.h>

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

void stamp(::igtl::MessageBase* message, std::int64_t wallNs)
{
    ::igtl::TimeStamp::Pointer ts = ::igtl::TimeStamp::New();
    const auto ns = static_cast<std::uint64_t>(wallNs > 0 ? wallNs : 0);
    ts->SetTime(static_cast<igtlUint32>(ns / 1'000'000'000ULL), static_cast<igtlUint32>(ns % 1'000'000'000ULL));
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

std::int64_t wallNsFromSteadyNs(std::int64_t steadyNs)
{
    using namespace std::chrono;
    const auto steadyNow = duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count();
    const auto wallNow = duration_cast<nanoseconds>(system_clock::now().time_since_epoch()).count();
    return wallNow - (steadyNow - steadyNs);
}

std::int64_t timestampToWallNs(std::uint64_t timestamp)
{
    const std::uint64_t seconds = timestamp >> 32;
    const std::uint64_t fraction = timestamp & 0xFFFFFFFFULL;
    return static_cast<std::int64_t>(seconds * 1'000'000'000ULL + ((fraction * 1'000'000'000ULL) >> 32));
}

QByteArray transformMessage(const char* deviceName, const dsp::Mat3& rotation, const dsp::Vec3& translationMm,
                            std::int64_t wallNs)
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
    stamp(message.GetPointer(), wallNs);
    return packed(message.GetPointer());
}

QByteArray stringMessage(const char* deviceName, const std::string& utf8, std::int64_t wallNs)
{
    ::igtl::StringMessage::Pointer message = ::igtl::StringMessage::New();
    message->SetDeviceName(deviceName);
    message->SetEncoding(kUtf8Encoding);
    message->SetString(utf8.c_str());
    stamp(message.GetPointer(), wallNs);
    return packed(message.GetPointer());
}

QByteArray statusMessage(const char* deviceName, const std::string& statusText, std::int64_t wallNs)
{
    ::igtl::StatusMessage::Pointer message = ::igtl::StatusMessage::New();
    message->SetDeviceName(deviceName);
    message->SetCode(::igtl::StatusMessage::STATUS_OK);
    message->SetSubCode(0);
    message->SetErrorName("");
    message->SetStatusString(statusText.c_str());
    stamp(message.GetPointer(), wallNs);
    return packed(message.GetPointer());
}

} // namespace accelnav::openigtlink
