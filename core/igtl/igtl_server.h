#pragma once

// The OpenIGTLink server (docs/protocols.md §9): the tip's pose as TRANSFORM "StylusTipToReference" (mm;
// the rotation a 6-axis pointer's full orientation, heading included, else roll and pitch with yaw 0) at a fixed rate while acquiring, STRING "StrokeResult"
// (the stroke's JSON object of docs/formats.md §5, with its chained position) at each stroke end, and a
// STATUS to each client as it connects. Header version 1.
//
// Robustness, because a navigation display must never cost a sample:
// - Everything a client sends is read by its header's body size and skipped (3D Slicer's
//   version-2 STATUS, PLUS's requests of unknown types), so the stream never loses framing;
//   GET_STATUS and GET_TRANSFORM are answered.
// - Sends never block: each client has a bounded queue (bytes written but not yet taken by its
//   socket); a client that lets it fill is dropped with a log line. Sockets write with
//   MSG_NOSIGNAL (Qt's socket engine), so a vanished client is an error, never a SIGPIPE.
// - Binds 127.0.0.1 unless told otherwise, and logs where it listens; a restart can take the
//   port at once (SO_REUSEADDR, which QTcpServer sets on Unix).

#include "acquisition/live_navigation.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"
#include "igtl/igtl_messages.h"
#include "igtl/transform_pacer.h"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

class QTcpServer;
class QTcpSocket;
class QTimer;

namespace accelnav::openigtlink {

/// Serves the live tip pose to OpenIGTLink clients.
class IgtlServer final : public QObject {
    Q_OBJECT
public:
    struct Settings {
        QString address = QStringLiteral("127.0.0.1");   ///< loopback unless asked; "0.0.0.0" for every interface
        quint16 port = kDefaultPort;                      ///< 0: any free port (tests)
        double rateHz = 30.0;                             ///< TRANSFORM messages per second while acquiring
        qint64 maxQueuedBytes = 256 * 1024;               ///< per client, unsent; beyond it the client is dropped
        int maxClients = 16;                              ///< more are refused with a log line
    };

    struct Diagnostics {
        quint64 transformsSent = 0;    ///< TRANSFORM messages, counted once per message (not per client)
        quint64 stringsSent = 0;
        quint64 messagesSkipped = 0;   ///< received from clients and skipped by body size
        quint64 clientsDropped = 0;    ///< for a full queue
        quint64 clientsConnected = 0;  ///< since start()
    };

    explicit IgtlServer(const Settings& settings, QObject* parent = nullptr);
    ~IgtlServer() override;

    /// Listens on the configured address and port; false with errorString() naming them and the reason.
    [[nodiscard]] bool start();
    /// Closes every client and the listening socket.
    void stop();

    [[nodiscard]] bool isListening() const;
    /// The port actually bound (the configured one, or the one chosen for port 0).
    [[nodiscard]] quint16 serverPort() const;
    [[nodiscard]] int clientCount() const { return static_cast<int>(m_clients.size()); }
    [[nodiscard]] const QString& errorString() const { return m_error; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    /// "ADDR:PORT" of the listening socket.
    [[nodiscard]] QString endpoint() const;

public slots:
    /// TRANSFORMs flow at the rate only while acquiring.
    void setAcquiring(bool acquiring);
    /// The tip moved (or its tilt changed): sent now, or as soon as the rate allows.
    void setPose(const accelnav::acquisition::TipPose& pose);
    /// A stroke ended: its compensated end pose at once, then its STRING.
    void publishStroke(const accelnav::dsp::StrokeResult& stroke, const accelnav::dsp::ChainedStroke& chained,
                       const accelnav::acquisition::TipPose& pose);

signals:
    void clientCountChanged(int clients);
    /// A line for the log: where it listens, clients coming and going, clients dropped.
    void logMessage(const QString& line);

private:
    struct Client;

    void onNewConnection();
    void onReadyRead(Client* client);
    void onWake();
    void armWake();
    void answer(Client& client, const MessageHeader& header);
    void sendTransform();
    void broadcast(const QByteArray& message);
    /// False when the client was dropped for a full queue.
    bool sendTo(Client& client, const QByteArray& message);
    void drop(Client* client, const QString& reason);
    void removeClosed();
    [[nodiscard]] QByteArray currentTransform() const;

    Settings m_settings;
    QTcpServer* m_server = nullptr;
    QTimer* m_wakeTimer = nullptr;
    std::vector<std::unique_ptr<Client>> m_clients;
    TransformPacer m_pacer;
    acquisition::TipPose m_pose;
    bool m_acquiring = false;
    QString m_error;
    Diagnostics m_diagnostics;
};

} // namespace accelnav::openigtlink
