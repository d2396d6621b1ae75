#pragma once

// A pointer on a serial port (docs/protocols.md §8): the ZSTAR3 USB stick in burst mode or a home-built
// pointer speaking the line protocol. The QSerialPort is created by start(), on the thread
// that runs the source (the worker's); the decoders do the parsing, this class only opens
// the port, drives the ZSTAR3 handshake, forwards bytes and survives disconnects.
//
// Disconnects: a pseudo-terminal whose other end went away makes QSerialPort report
// ReadError again and again, a pulled USB stick ResourceError (docs/protocols.md §8). Either closes the
// port, reports Disconnected and retries the SAME path every reconnectIntervalMs (a symbolic
// link stays the link, so another device on another port is never picked up). When the
// path opens again the ZSTAR3 handshake runs again and the decoder starts a new time line
// where the old one stopped plus the wall time missed, and gapDetected marks the hole.

#include "acquisition/drop_counter.h"
#include "acquisition/sample_source.h"
#include "io/line_decoder.h"
#include "io/zstar3_decoder.h"
#include "io/zstar3_session.h"

#include <QSerialPort>

#include <cstdint>

class QTimer;

namespace accelnav::acquisition {

/// Serial-port source: ZSTAR3 burst frames or the line protocol, with reconnect.
class SerialSource final : public SampleSource {
    Q_OBJECT
public:
    static constexpr int kZstar3DefaultBaud = 38400;   ///< unverified for the ZSTAR3 (the older ZSTAR used it)
    static constexpr int kLineDefaultBaud = 115200;    ///< docs/protocols.md §7

    struct Settings {
        QString portPath;                              ///< opened as given, never resolved
        SourceConfig::Protocol protocol = SourceConfig::Protocol::Zstar3;
        int baud = 0;                                  ///< 0: the protocol's default
        io::Zstar3Session::Settings session;           ///< handshake: mode, sensor mask, timeouts
        io::Zstar3Decoder::Settings zstar3;            ///< frame format, accepted boards
        io::LineDecoder::Settings line;
        int reconnectIntervalMs = 1000;                ///< retry period after a disconnect, ms
        int stopTimeoutMs = 300;                       ///< wait for the 'X' that confirms burst off, ms
    };

    explicit SerialSource(const Settings& settings, QObject* parent = nullptr);
    ~SerialSource() override;

    /// The settings a SourceConfig stands for (mask, mode, rate, baud).
    [[nodiscard]] static Settings settingsFrom(const SourceConfig& config);

    void start() override;
    void stop() override;

    [[nodiscard]] QString name() const override { return m_settings.portPath; }
    [[nodiscard]] double nominalRateHz() const override;
    [[nodiscard]] io::SessionMetadata sessionMetadata() const override;
    [[nodiscard]] bool hasRawBytes() const override { return true; }
    [[nodiscard]] bool hasSeveralSensors() const override;

    /// The baud rate used (the protocol's default when the settings say 0).
    [[nodiscard]] int baud() const;
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    [[nodiscard]] const io::Zstar3Decoder::Diagnostics& zstar3Diagnostics() const { return m_zstar3.diagnostics(); }
    [[nodiscard]] const io::Zstar3Session::Diagnostics& sessionDiagnostics() const { return m_session.diagnostics(); }
    [[nodiscard]] const io::LineDecoder::Diagnostics& lineDiagnostics() const { return m_line.diagnostics(); }

private:
    [[nodiscard]] bool isZstar3() const { return m_settings.protocol == SourceConfig::Protocol::Zstar3; }
    void tryOpen();
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);
    void onSessionDeadline();
    void handleSessionOutput(const io::Zstar3Session::Output& out, SteadyTime capturedAt);
    void beginStreaming();
    void decode(const QByteArray& bytes, SteadyTime capturedAt);
    void disconnectPort(const QString& reason);
    void armSessionTimer();
    void writeToDevice(const QByteArray& bytes);

    Settings m_settings;
    QSerialPort* m_port = nullptr;
    QTimer* m_reconnectTimer = nullptr;
    QTimer* m_sessionTimer = nullptr;
    io::Zstar3Session m_session;
    io::Zstar3Decoder m_zstar3;
    io::LineDecoder m_line;
    io::DecodedBatch m_batch;
    DropCounter m_lineDrops;
    bool m_running = false;
    bool m_streaming = false;
    bool m_everStreamed = false;
    bool m_disconnectPending = false;
    bool m_haveLastSample = false;
    bool m_gapPending = false;
    double m_lastSampleS = 0.0;
    SteadyTime m_lastCapture;
    QString m_lastOpenError;
};

} // namespace accelnav::acquisition
