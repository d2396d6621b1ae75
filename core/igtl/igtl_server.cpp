#include "igtl/igtl_server.h"

#include "dsp/rotation.h"
#include "io/result_file.h"

#include <QHostAddress>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

namespace accelnav::openigtlink {

namespace {

using acquisition::SteadyClock;

[[nodiscard]] WallTime wallNow()
{
    return std::chrono::system_clock::now();
}

[[nodiscard]] WallTime poseWallTime(const acquisition::TipPose& pose)
{
    return pose.capturedAt ? wallTimeOf(*pose.capturedAt) : wallNow();
}

[[nodiscard]] bool isLoopback(const QHostAddress& address)
{
    return address.isLoopback();
}

} // namespace

/// One connected client and where its incoming stream stands.
struct IgtlServer::Client {
    QTcpSocket* socket = nullptr;
    QString name;                     ///< "ADDR:PORT" for the log
    QByteArray header;                ///< bytes of an incoming header not yet complete
    std::uint64_t bodyToSkip = 0;     ///< bytes of the current incoming body still to skip
    MessageHeader current;            ///< the header whose body is being skipped
    std::set<std::string> typesSeen;  ///< logged once per type
    bool closed = false;
};

IgtlServer::IgtlServer(const Settings& settings, QObject* parent)
    : QObject(parent)
    , m_settings(settings)
    , m_pacer(std::clamp(settings.rateHz, 1.0, 1000.0))
{
    m_settings.rateHz = std::clamp(m_settings.rateHz, 1.0, 1000.0);
    m_settings.maxQueuedBytes = std::max<qint64>(4096, m_settings.maxQueuedBytes);
    m_settings.maxClients = std::max(1, m_settings.maxClients);
    m_server = new QTcpServer(this);
    connect(m_server, &QTcpServer::newConnection, this, &IgtlServer::onNewConnection);
    m_wakeTimer = new QTimer(this);
    m_wakeTimer->setTimerType(Qt::PreciseTimer);
    m_wakeTimer->setSingleShot(true);
    connect(m_wakeTimer, &QTimer::timeout, this, &IgtlServer::onWake);
}

IgtlServer::~IgtlServer()
{
    // Whoever listened to the log may be gone already; a destructor reports nothing.
    blockSignals(true);
    stop();
}

bool IgtlServer::start()
{
    m_error.clear();
    QHostAddress address;
    if (m_settings.address == QStringLiteral("localhost"))
        address = QHostAddress(QHostAddress::LocalHost);
    else if (!address.setAddress(m_settings.address)) {
        m_error = QStringLiteral("OpenIGTLink: cannot listen on %1:%2: '%1' is not an IP address")
                      .arg(m_settings.address)
                      .arg(m_settings.port);
        return false;
    }
    if (!m_server->listen(address, m_settings.port)) {
        m_error = QStringLiteral("OpenIGTLink: cannot listen on %1:%2: %3")
                      .arg(m_settings.address)
                      .arg(m_settings.port)
                      .arg(m_server->errorString());
        return false;
    }
    m_diagnostics = {};
    m_pacer.reset(SteadyClock::now());
    if (isLoopback(address))
        emit logMessage(QStringLiteral("OpenIGTLink: listening on %1 (this machine only)").arg(endpoint()));
    else
        emit logMessage(QStringLiteral("OpenIGTLink: listening on %1, reachable from other machines as asked")
                            .arg(endpoint()));
    if (m_acquiring)
        armWake();
    return true;
}

void IgtlServer::stop()
{
    m_wakeTimer->stop();
    const bool hadClients = !m_clients.empty();
    for (const std::unique_ptr<Client>& client : m_clients) {
        client->closed = true;
        disconnect(client->socket, nullptr, this, nullptr);
        // A last stroke's STRING may still be queued: hand it over, then close in order.
        client->socket->flush();
        client->socket->disconnectFromHost();
        client->socket->deleteLater();
    }
    m_clients.clear();
    if (m_server->isListening()) {
        emit logMessage(QStringLiteral("OpenIGTLink: stopped listening on %1").arg(endpoint()));
        m_server->close();
    }
    if (hadClients)
        emit clientCountChanged(0);
}

bool IgtlServer::isListening() const
{
    return m_server->isListening();
}

quint16 IgtlServer::serverPort() const
{
    return m_server->isListening() ? m_server->serverPort() : m_settings.port;
}

QString IgtlServer::endpoint() const
{
    const QHostAddress address = m_server->isListening() ? m_server->serverAddress() : QHostAddress(m_settings.address);
    return QStringLiteral("%1:%2").arg(address.toString()).arg(serverPort());
}

void IgtlServer::setAcquiring(bool acquiring)
{
    m_acquiring = acquiring;
    m_pacer.reset(SteadyClock::now());
    if (acquiring && m_server->isListening())
        armWake();
    else
        m_wakeTimer->stop();
}

void IgtlServer::setPose(const acquisition::TipPose& pose)
{
    m_pose = pose;
    if (!m_acquiring)
        return;
    if (m_pacer.poseUpdated(SteadyClock::now()))
        sendTransform();
    armWake();
}

void IgtlServer::armWake()
{
    using std::chrono::milliseconds;
    // Rounded up to whole milliseconds (the timer's unit): early would find no credit yet.
    const milliseconds wait = std::chrono::ceil<milliseconds>(m_pacer.nextWake() - SteadyClock::now());
    m_wakeTimer->start(std::clamp(wait, milliseconds{0}, milliseconds{60'000}));
}

void IgtlServer::onWake()
{
    if (!m_acquiring)
        return;
    if (m_pacer.wake(SteadyClock::now()))
        sendTransform();
    armWake();
}

void IgtlServer::publishStroke(const dsp::StrokeResult& stroke, const dsp::ChainedStroke& chained,
                               const acquisition::TipPose& pose)
{
    m_pose = pose;
    // The compensated end replaces the provisional one at once, whatever the schedule.
    m_pacer.sentOutOfBand(SteadyClock::now());
    sendTransform();
    if (m_acquiring)
        armWake();
    broadcast(stringMessage(kStrokeResultName, io::strokeToJson(stroke, false, &chained), wallNow()));
    ++m_diagnostics.stringsSent;
}

QByteArray IgtlServer::currentTransform() const
{
    // docs/protocols.md §9: a 6-axis pointer's full orientation, heading included; an accelerometer's
    // roll and pitch with yaw 0.
    const dsp::Mat3 rotation = m_pose.orientation ? dsp::Mat3(m_pose.orientation->toRotationMatrix())
                                                  : dsp::bodyToNav(m_pose.tilt);
    return transformMessage(kTransformName, rotation, dsp::Vec3(m_pose.positionM * 1000.0), poseWallTime(m_pose));
}

void IgtlServer::sendTransform()
{
    if (m_clients.empty())
        return;
    broadcast(currentTransform());
    ++m_diagnostics.transformsSent;
}

void IgtlServer::broadcast(const QByteArray& message)
{
    for (const std::unique_ptr<Client>& client : m_clients)
        if (!client->closed)
            sendTo(*client, message);
    removeClosed();
}

bool IgtlServer::sendTo(Client& client, const QByteArray& message)
{
    const qint64 queued = client.socket->bytesToWrite();
    if (queued + message.size() > m_settings.maxQueuedBytes) {
        drop(&client, QStringLiteral("%1 bytes not taken (a slow or stalled client)").arg(queued));
        return false;
    }
    client.socket->write(message);
    client.socket->flush();   // non-blocking: as much as the socket takes now, for the latency
    return true;
}

void IgtlServer::drop(Client* client, const QString& reason)
{
    if (client->closed)
        return;
    client->closed = true;
    ++m_diagnostics.clientsDropped;
    emit logMessage(QStringLiteral("OpenIGTLink: client %1 dropped: %2").arg(client->name, reason));
    disconnect(client->socket, nullptr, this, nullptr);
    client->socket->abort();
    client->socket->deleteLater();
}

void IgtlServer::removeClosed()
{
    const std::size_t before = m_clients.size();
    std::erase_if(m_clients, [](const std::unique_ptr<Client>& c) { return c->closed; });
    if (m_clients.size() != before)
        emit clientCountChanged(clientCount());
}

void IgtlServer::onNewConnection()
{
    while (QTcpSocket* socket = m_server->nextPendingConnection()) {
        const QString name = QStringLiteral("%1:%2").arg(socket->peerAddress().toString()).arg(socket->peerPort());
        if (clientCount() >= m_settings.maxClients) {
            emit logMessage(QStringLiteral("OpenIGTLink: client %1 refused: already %2 clients").arg(name).arg(clientCount()));
            socket->abort();
            socket->deleteLater();
            continue;
        }
        socket->setParent(this);
        socket->setSocketOption(QAbstractSocket::LowDelayOption, 1);   // no Nagle delay on 106-byte messages
        auto client = std::make_unique<Client>();
        client->socket = socket;
        client->name = name;
        Client* raw = client.get();
        connect(socket, &QTcpSocket::readyRead, this, [this, raw] { onReadyRead(raw); });
        auto gone = [this, raw] {
            if (raw->closed)
                return;
            raw->closed = true;
            emit logMessage(QStringLiteral("OpenIGTLink: client %1 disconnected").arg(raw->name));
            disconnect(raw->socket, nullptr, this, nullptr);
            raw->socket->deleteLater();
            // Not from inside the socket's own signal: the vector is edited once control is back.
            QTimer::singleShot(0, this, &IgtlServer::removeClosed);
        };
        connect(socket, &QTcpSocket::disconnected, this, gone);
        connect(socket, &QTcpSocket::errorOccurred, this, gone);
        m_clients.push_back(std::move(client));
        ++m_diagnostics.clientsConnected;
        emit logMessage(QStringLiteral("OpenIGTLink: client %1 connected (%2 now)").arg(name).arg(clientCount()));
        emit clientCountChanged(clientCount());
        sendTo(*raw, statusMessage(kStatusName, "accelnav ready: TRANSFORM StylusTipToReference, STRING StrokeResult",
                                   wallNow()));
        if (m_acquiring)
            sendTo(*raw, currentTransform());
    }
    removeClosed();
}

void IgtlServer::onReadyRead(Client* client)
{
    // Bounded per call: whatever arrived, header by header, body by body, never buffered whole.
    const QByteArray bytes = client->socket->readAll();
    qsizetype at = 0;
    while (at < bytes.size() && !client->closed) {
        if (client->bodyToSkip > 0) {
            const auto take = static_cast<qsizetype>(
                std::min<std::uint64_t>(client->bodyToSkip, static_cast<std::uint64_t>(bytes.size() - at)));
            at += take;
            client->bodyToSkip -= static_cast<std::uint64_t>(take);
            if (client->bodyToSkip == 0)
                answer(*client, client->current);
            continue;
        }
        const auto need = static_cast<qsizetype>(kHeaderSize) - client->header.size();
        const qsizetype take = std::min(need, bytes.size() - at);
        client->header.append(bytes.constData() + at, take);
        at += take;
        if (client->header.size() < static_cast<qsizetype>(kHeaderSize))
            break;
        client->current = parseHeader(client->header.constData());
        client->header.clear();
        client->bodyToSkip = client->current.bodySize;
        ++m_diagnostics.messagesSkipped;
        if (client->typesSeen.insert(client->current.type).second)
            emit logMessage(QStringLiteral("OpenIGTLink: client %1 sent %2 (header version %3, %4 body bytes); read and skipped")
                                .arg(client->name, QString::fromStdString(client->current.type))
                                .arg(client->current.version)
                                .arg(client->current.bodySize));
        if (client->bodyToSkip == 0)
            answer(*client, client->current);
    }
    removeClosed();
}

void IgtlServer::answer(Client& client, const MessageHeader& header)
{
    if (header.type == "GET_STATUS")
        sendTo(client, statusMessage(kStatusName, m_acquiring ? "acquiring" : "idle", wallNow()));
    else if (header.type == "GET_TRANSFORM" || header.type == "GET_TRANS")
        sendTo(client, currentTransform());
}

} // namespace accelnav::openigtlink
