#include "acquisition/serial_source.h"

#include <QElapsedTimer>
#include <QTimer>

#include <algorithm>
#include <bit>
#include <span>

namespace accelnav::acquisition {

namespace {

/// Zstar3Session's clock: whole milliseconds of the steady clock.
[[nodiscard]] std::int64_t sessionNowMs()
{
    return std::chrono::duration_cast<std::chrono::milliseconds>(SteadyClock::now().time_since_epoch()).count();
}

[[nodiscard]] std::span<const char> bytesOf(const QByteArray& bytes)
{
    return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

} // namespace

SerialSource::SerialSource(const Settings& settings, QObject* parent)
    : SampleSource(parent)
    , m_settings(settings)
    , m_session(settings.session)
    , m_zstar3(settings.zstar3)
    , m_line(settings.line)
    , m_lineDrops(settings.zstar3.format.sampleRateHz)
{
    m_settings.reconnectIntervalMs = std::max(10, m_settings.reconnectIntervalMs);
    m_settings.stopTimeoutMs = std::max(1, m_settings.stopTimeoutMs);
}

SerialSource::~SerialSource()
{
    if (m_running)
        stop();
}

SerialSource::Settings SerialSource::settingsFrom(const SourceConfig& config)
{
    Settings s;
    s.portPath = config.portName;
    s.protocol = config.protocol;
    s.baud = config.baud;
    s.reconnectIntervalMs = config.reconnectIntervalMs;
    s.session.width = config.zstar3SixteenBit ? io::Zstar3SampleWidth::Bits16 : io::Zstar3SampleWidth::Bits8;
    s.session.sensorMask = config.sensorMask;
    s.zstar3.format.sampleRateHz = config.sampleRateHz;
    // The session may widen the mask to keep the boot-loader byte off the wire; the
    // decoder drops the extra board's frames.
    s.zstar3.acceptedSensorMask = config.sensorMask;
    // A pointer that was already streaming when the port opened starts mid-line.
    s.line.startsMidLine = true;
    return s;
}

int SerialSource::baud() const
{
    if (m_settings.baud > 0)
        return m_settings.baud;
    return isZstar3() ? kZstar3DefaultBaud : kLineDefaultBaud;
}

bool SerialSource::hasSeveralSensors() const
{
    return isZstar3() && std::popcount(m_settings.session.sensorMask) > 1;
}

double SerialSource::nominalRateHz() const
{
    return m_settings.zstar3.format.sampleRateHz;
}

io::SessionMetadata SerialSource::sessionMetadata() const
{
    io::SessionMetadata m;
    m.formatVersion = io::kSessionFormatVersion;
    m.sampleRateHz = nominalRateHz();
    if (isZstar3()) {
        m.device = "ZSTAR3 MMA7456L";
        m.rangeG = m_settings.zstar3.format.gRangeG;
        m.set("protocol", "zstar3");
        m.set("sensor_mask", QStringLiteral("0x%1").arg(m_settings.session.sensorMask, 4, 16, QLatin1Char('0')).toStdString());
    } else {
        m.device = "line-protocol pointer";
        m.set("protocol", "line");
    }
    m.set("port", m_settings.portPath.toStdString());
    m.set("baud", std::to_string(baud()));
    return m;
}

void SerialSource::start()
{
    if (m_running)
        return;
    m_running = true;
    m_counters = {};
    m_zstar3.reset();
    m_line.reset();
    m_lineDrops.reset();
    m_everStreamed = false;
    m_haveLastSample = false;
    m_gapPending = false;
    m_lastOpenError.clear();

    if (!m_port) {
        // Created here, on the thread that runs the source, never in the constructor's caller.
        m_port = new QSerialPort(this);
        connect(m_port, &QSerialPort::readyRead, this, &SerialSource::onReadyRead);
        connect(m_port, &QSerialPort::errorOccurred, this, &SerialSource::onError);
        m_reconnectTimer = new QTimer(this);
        m_reconnectTimer->setSingleShot(true);
        connect(m_reconnectTimer, &QTimer::timeout, this, &SerialSource::tryOpen);
        m_sessionTimer = new QTimer(this);
        m_sessionTimer->setSingleShot(true);
        m_sessionTimer->setTimerType(Qt::PreciseTimer);
        connect(m_sessionTimer, &QTimer::timeout, this, &SerialSource::onSessionDeadline);
    }
    tryOpen();
}

void SerialSource::tryOpen()
{
    if (!m_running || m_port->isOpen())
        return;
    m_port->setPortName(m_settings.portPath);
    m_port->setBaudRate(baud());
    m_port->setDataBits(QSerialPort::Data8);
    m_port->setParity(QSerialPort::NoParity);
    m_port->setStopBits(QSerialPort::OneStop);
    m_port->setFlowControl(QSerialPort::NoFlowControl);
    if (!m_port->open(QIODevice::ReadWrite)) {
        const QString reason = QStringLiteral("%1: cannot open: %2").arg(m_settings.portPath, m_port->errorString());
        // Report once per distinct reason, not once a second.
        if (reason != m_lastOpenError) {
            m_lastOpenError = reason;
            emit stateChanged(LinkHealth::State::Disconnected,
                              reason + QStringLiteral("; retrying every %1 s").arg(m_settings.reconnectIntervalMs / 1000.0));
        }
        m_port->clearError();
        m_reconnectTimer->start(m_settings.reconnectIntervalMs);
        return;
    }
    m_lastOpenError.clear();
    m_disconnectPending = false;
    m_port->clear();   // nothing older than this open belongs to the new session
    if (!isZstar3()) {
        beginStreaming();
        return;
    }
    emit stateChanged(LinkHealth::State::Connecting,
                      QStringLiteral("%1: open at %2 baud, starting the ZSTAR3 session").arg(m_settings.portPath).arg(baud()));
    m_session = io::Zstar3Session(m_settings.session);
    handleSessionOutput(m_session.start(sessionNowMs()), SteadyClock::now());
}

void SerialSource::beginStreaming()
{
    m_streaming = true;
    if (m_everStreamed) {
        // A new time line where the old one stopped, plus the wall time the link was down:
        // the session file's time keeps growing and the gap marker says what is missing.
        double originS = 0.0;
        if (m_haveLastSample) {
            const double missedS = secondsOf(SteadyClock::now() - m_lastCapture);
            originS = m_lastSampleS + std::max(missedS, 1.0 / nominalRateHz());
            m_gapPending = true;
        }
        m_zstar3.restartTime(originS);
        m_line.restartTime(originS);
        m_lineDrops.reset();
    }
    if (m_everStreamed)
        ++m_counters.reconnects;
    m_everStreamed = true;
    emit stateChanged(LinkHealth::State::Connected,
                      isZstar3() ? QStringLiteral("%1: ZSTAR3 burst mode on").arg(m_settings.portPath)
                                 : QStringLiteral("%1: line protocol at %2 baud").arg(m_settings.portPath).arg(baud()));
}

void SerialSource::writeToDevice(const QByteArray& bytes)
{
    // Last guard of the rule "never send Z" (the boot loader): Zstar3Session refuses it too.
    if (bytes.isEmpty() || !m_port->isOpen() || io::zstar3::containsBootLoaderByte(bytes))
        return;
    m_port->write(bytes);
}

void SerialSource::handleSessionOutput(const io::Zstar3Session::Output& out, SteadyTime capturedAt)
{
    writeToDevice(out.toDevice);
    if (m_running && !m_streaming && m_session.state() == io::Zstar3Session::State::Streaming)
        beginStreaming();
    if (!out.toDecoder.isEmpty())
        decode(out.toDecoder, capturedAt);
    if (m_running && m_session.state() == io::Zstar3Session::State::Failed) {
        disconnectPort(m_session.failureReason());
        return;
    }
    armSessionTimer();
}

void SerialSource::armSessionTimer()
{
    const std::optional<std::int64_t> deadline = m_session.nextDeadlineMs();
    if (!deadline) {
        m_sessionTimer->stop();
        return;
    }
    const std::int64_t waitMs = std::max<std::int64_t>(0, *deadline - sessionNowMs());
    m_sessionTimer->start(static_cast<int>(std::min<std::int64_t>(waitMs, 60'000)));
}

void SerialSource::onSessionDeadline()
{
    if (!m_running || !m_port->isOpen())
        return;
    handleSessionOutput(m_session.poll(sessionNowMs()), SteadyClock::now());
}

void SerialSource::onReadyRead()
{
    // While stopping, stop() reads the port itself.
    if (!m_running || !m_port->isOpen())
        return;
    const QByteArray bytes = m_port->readAll();
    const SteadyTime capturedAt = SteadyClock::now();
    if (bytes.isEmpty())
        return;
    m_counters.bytesReceived += static_cast<quint64>(bytes.size());
    if (!isZstar3() || m_session.state() == io::Zstar3Session::State::Streaming) {
        decode(bytes, capturedAt);
        return;
    }
    handleSessionOutput(m_session.receive(bytesOf(bytes), sessionNowMs()), capturedAt);
}

void SerialSource::decode(const QByteArray& bytes, SteadyTime capturedAt)
{
    emit rawBytesReceived(bytes);
    m_batch.clear();
    if (isZstar3()) {
        m_zstar3.feed(bytesOf(bytes), m_batch);
        m_counters.badFrames = m_zstar3.diagnostics().badFrames;
        m_counters.droppedSamples = m_zstar3.diagnostics().droppedSamples;
    } else {
        m_line.feed(bytesOf(bytes), m_batch);
        m_counters.badFrames = m_line.diagnostics().badLines;
        for (const dsp::Sample& s : m_batch.samples)
            m_counters.droppedSamples += m_lineDrops.update(s);
    }
    if (m_batch.samples.empty())
        return;
    m_counters.samples += m_batch.samples.size();
    if (m_gapPending) {
        m_gapPending = false;
        emit gapDetected(m_lastSampleS, m_batch.samples.front().tS);
    }
    for (const dsp::Sample& s : m_batch.samples)
        m_lastSampleS = std::max(m_lastSampleS, s.tS);
    m_haveLastSample = true;
    m_lastCapture = capturedAt;
    emit samplesCaptured(m_batch.samples, capturedAt);
}

void SerialSource::onError(QSerialPort::SerialPortError error)
{
    if (!m_running || !m_port->isOpen())
        return;
    switch (error) {
    case QSerialPort::ReadError:
    case QSerialPort::ResourceError:
    case QSerialPort::WriteError:
    case QSerialPort::UnknownError:
        break;
    default:
        return;   // timeouts of waitFor*, settings refused by a pseudo-terminal: not a lost link
    }
    if (m_disconnectPending)
        return;
    // The ReadError of a vanished pseudo-terminal repeats in a tight loop: close once,
    // after QSerialPort has returned from its notifier.
    m_disconnectPending = true;
    const QString reason = m_port->errorString();
    QTimer::singleShot(0, this, [this, reason] {
        if (m_running && m_port->isOpen())
            disconnectPort(reason);
        m_disconnectPending = false;
    });
}

void SerialSource::disconnectPort(const QString& reason)
{
    m_sessionTimer->stop();
    if (m_port->isOpen())
        m_port->close();
    m_port->clearError();
    m_streaming = false;
    if (!m_running)
        return;
    emit stateChanged(LinkHealth::State::Disconnected,
                      QStringLiteral("%1: link lost (%2); retrying every %3 s")
                          .arg(m_settings.portPath, reason)
                          .arg(m_settings.reconnectIntervalMs / 1000.0));
    m_reconnectTimer->start(m_settings.reconnectIntervalMs);
}

void SerialSource::stop()
{
    if (!m_running)
        return;
    m_running = false;
    m_reconnectTimer->stop();
    m_sessionTimer->stop();
    if (m_port->isOpen() && isZstar3()) {
        // Burst off ('x', answered by 'X'); frames still arriving go to the decoder.
        QElapsedTimer clock;
        clock.start();
        writeToDevice(m_session.stop(sessionNowMs()).toDevice);
        m_port->waitForBytesWritten(m_settings.stopTimeoutMs);
        while (m_port->isOpen() && m_session.state() == io::Zstar3Session::State::Stopping
               && clock.elapsed() < m_settings.stopTimeoutMs) {
            if (m_port->bytesAvailable() == 0
                && !m_port->waitForReadyRead(static_cast<int>(m_settings.stopTimeoutMs - clock.elapsed())))
                break;
            const QByteArray bytes = m_port->readAll();
            const SteadyTime capturedAt = SteadyClock::now();
            m_counters.bytesReceived += static_cast<quint64>(bytes.size());
            const io::Zstar3Session::Output out = m_session.receive(bytesOf(bytes), sessionNowMs());
            if (!out.toDecoder.isEmpty())
                decode(out.toDecoder, capturedAt);
        }
    }
    if (m_port->isOpen())
        m_port->close();
    m_streaming = false;
}

} // namespace accelnav::acquisition
