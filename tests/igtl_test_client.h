#pragma once

// An OpenIGTLink client for the tests and the latency benchmark: a QTcpSocket for the
// transport, libOpenIGTLink (not accelnav's code) to unpack every message with its CRC-64
// checked. Test support only.

#include <igtlMessageHeader.h>
#include <igtl_header.h>
#include <igtlStatusMessage.h>
#include <igtlStringMessage.h>
#include <igtlTimeStamp.h>
#include <igtlTransformMessage.h>

#include <QByteArray>
#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTcpSocket>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace accelnav::testing {

/// One TRANSFORM as the library unpacked it.
struct ReceivedTransform {
    std::array<std::array<float, 4>, 4> matrix{};   ///< [row][column]; translation in column 3, mm
    std::string deviceName;
    std::int64_t timestampNs = 0;    ///< the header's time stamp, ns since the epoch
    std::int64_t receivedSteadyNs = 0;
    std::size_t messageIndex = 0;    ///< position among all messages received
};

struct ReceivedString {
    std::string deviceName;
    std::string text;
    int encoding = 0;
    std::size_t messageIndex = 0;
};

struct ReceivedStatus {
    int code = 0;
    std::string text;
    std::size_t messageIndex = 0;
};

[[nodiscard]] inline std::int64_t steadyNowNsForTests()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Connects, collects and CRC-checks what an OpenIGTLink server sends.
class IgtlTestClient final : public QObject {
public:
    explicit IgtlTestClient(QObject* parent = nullptr)
        : QObject(parent)
    {
        QObject::connect(&m_socket, &QTcpSocket::readyRead, this, [this] { onReadyRead(); });
    }

    void connectTo(quint16 port, const QHostAddress& address = QHostAddress(QHostAddress::LocalHost))
    {
        m_socket.connectToHost(address, port);
    }
    [[nodiscard]] bool waitConnected(int ms = 10000) { return m_socket.waitForConnected(ms); }
    [[nodiscard]] bool isConnected() const { return m_socket.state() == QAbstractSocket::ConnectedState; }
    void send(const QByteArray& bytes)
    {
        m_socket.write(bytes);
        m_socket.flush();
    }
    void abort() { m_socket.abort(); }
    QTcpSocket& socket() { return m_socket; }

    std::vector<ReceivedTransform> transforms;
    std::vector<ReceivedString> strings;
    std::vector<ReceivedStatus> statuses;
    std::vector<std::string> otherTypes;
    std::size_t messages = 0;
    std::size_t crcFailures = 0;

private:
    void onReadyRead()
    {
        m_buffer.append(m_socket.readAll());
        for (;;) {
            if (m_buffer.size() < IGTL_HEADER_SIZE)
                return;
            ::igtl::MessageHeader::Pointer header = ::igtl::MessageHeader::New();
            header->InitPack();
            std::memcpy(header->GetPackPointer(), m_buffer.constData(), IGTL_HEADER_SIZE);
            header->Unpack();
            const auto bodySize = static_cast<qsizetype>(header->GetBodySizeToRead());
            if (m_buffer.size() < IGTL_HEADER_SIZE + bodySize)
                return;
            decode(header, m_buffer.constData() + IGTL_HEADER_SIZE);
            m_buffer.remove(0, IGTL_HEADER_SIZE + bodySize);
        }
    }

    template <typename Message>
    [[nodiscard]] typename Message::Pointer unpack(::igtl::MessageHeader::Pointer& header, const char* body)
    {
        typename Message::Pointer message = Message::New();
        message->SetMessageHeader(header);
        message->AllocatePack();
        std::memcpy(message->GetPackBodyPointer(), body, static_cast<std::size_t>(message->GetPackBodySize()));
        if ((message->Unpack(1) & ::igtl::MessageHeader::UNPACK_BODY) == 0) {
            ++crcFailures;
            return nullptr;
        }
        return message;
    }

    void decode(::igtl::MessageHeader::Pointer& header, const char* body)
    {
        const std::size_t index = messages++;
        const std::string type = header->GetDeviceType();
        if (type == "TRANSFORM") {
            ::igtl::TransformMessage::Pointer m = unpack<::igtl::TransformMessage>(header, body);
            if (!m)
                return;
            ::igtl::Matrix4x4 matrix;
            m->GetMatrix(matrix);
            ReceivedTransform t;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < 4; ++c)
                    t.matrix[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = matrix[r][c];
            t.deviceName = m->GetDeviceName();
            ::igtl::TimeStamp::Pointer ts = ::igtl::TimeStamp::New();
            m->GetTimeStamp(ts);
            igtlUint32 sec = 0;
            igtlUint32 nsec = 0;
            ts->GetTimeStamp(&sec, &nsec);
            t.timestampNs = static_cast<std::int64_t>(sec) * 1'000'000'000LL + nsec;
            t.receivedSteadyNs = steadyNowNsForTests();
            t.messageIndex = index;
            transforms.push_back(t);
        } else if (type == "STRING") {
            ::igtl::StringMessage::Pointer m = unpack<::igtl::StringMessage>(header, body);
            if (!m)
                return;
            strings.push_back({m->GetDeviceName(), m->GetString(), m->GetEncoding(), index});
        } else if (type == "STATUS") {
            ::igtl::StatusMessage::Pointer m = unpack<::igtl::StatusMessage>(header, body);
            if (!m)
                return;
            statuses.push_back({m->GetCode(), m->GetStatusString(), index});
        } else {
            otherTypes.push_back(type);
        }
    }

    QTcpSocket m_socket;
    QByteArray m_buffer;
};

/// A message with a hand-made header of any version, type and body (what the server must skip).
[[nodiscard]] inline QByteArray rawIgtlMessage(std::uint16_t version, const std::string& type, const std::string& name,
                                               const QByteArray& body)
{
    QByteArray bytes(IGTL_HEADER_SIZE, '\0');
    auto putBigEndian = [&bytes](int at, std::uint64_t value, int size) {
        for (int i = size - 1; i >= 0; --i) {
            bytes[at + i] = static_cast<char>(value & 0xFF);
            value >>= 8;
        }
    };
    putBigEndian(0, version, 2);
    std::memcpy(bytes.data() + 2, type.data(), std::min<std::size_t>(type.size(), 12));
    std::memcpy(bytes.data() + 14, name.data(), std::min<std::size_t>(name.size(), 20));
    putBigEndian(42, static_cast<std::uint64_t>(body.size()), 8);
    putBigEndian(50, 0x0123456789ABCDEFULL, 8);   // a CRC nobody checks: the body is skipped
    return bytes + body;
}

/// The version-2 STATUS 3D Slicer's OpenIGTLinkIF sends on connect: an extended header, the
/// STATUS body, metadata; its bytes include '[' and "TRANSFORM" to trip a parser that scans.
[[nodiscard]] inline QByteArray slicerLikeV2Status()
{
    QByteArray body;
    body.append(QByteArray::fromHex("000C" "0000" "00000000" "00000001"));   // extended header
    body.append(QByteArray::fromHex("0001" "0000000000000000"));              // code 1, subcode 0
    body.append(QByteArray(20, '\0'));                                          // error name
    body.append("OpenIGTLinkIF [TRANSFORM] ready");
    body.append('\0');
    body.append(QByteArray::fromHex("0000"));                                  // no metadata
    return rawIgtlMessage(2, "STATUS", "Slicer", body);
}

} // namespace accelnav::testing
