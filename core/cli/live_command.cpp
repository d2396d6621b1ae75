// accelnav-cli record and live (docs/cli.md §5, §6): serial, replayed or simulated acquisition through
// the same worker thread as the console, in a QCoreApplication event loop. SIGINT/SIGTERM
// end the run cleanly (the session file closed and fsynced): the handler only writes a byte
// to a pipe, the event loop reads it through a QSocketNotifier and asks the worker to stop.

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_navigation.h"
#include "acquisition/simulated_source.h"
#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "igtl/igtl_server.h"
#include "io/json_fields.h"
#include "io/result_file.h"
#include "io/session_reader.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSocketNotifier>
#include <QTimer>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

namespace accelnav::cli {

namespace {

using acquisition::LinkHealth;
using acquisition::SourceConfig;

/// Write end of the self-pipe; the only state the signal handler touches.
volatile sig_atomic_t g_stopPipeWrite = -1;

extern "C" void onStopSignal(int)
{
    const int savedErrno = errno;
    const int fd = g_stopPipeWrite;
    if (fd >= 0) {
        const char byte = 1;
        static_cast<void>(::write(fd, &byte, 1));
    }
    errno = savedErrno;
}

/// SIGINT and SIGTERM as a readable pipe for the event loop, for the lifetime of the object.
class StopSignals final {
public:
    StopSignals()
    {
        if (::pipe2(m_fds, O_CLOEXEC | O_NONBLOCK) != 0) {
            m_fds[0] = m_fds[1] = -1;
            return;
        }
        g_stopPipeWrite = m_fds[1];
        struct sigaction action {};
        action.sa_handler = onStopSignal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;
        ::sigaction(SIGINT, &action, &m_oldInt);
        ::sigaction(SIGTERM, &action, &m_oldTerm);
    }
    ~StopSignals()
    {
        if (m_fds[0] < 0)
            return;
        ::sigaction(SIGINT, &m_oldInt, nullptr);
        ::sigaction(SIGTERM, &m_oldTerm, nullptr);
        g_stopPipeWrite = -1;
        ::close(m_fds[0]);
        ::close(m_fds[1]);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    [[nodiscard]] int readFd() const { return m_fds[0]; }
    /// Empties the pipe; the number of signals that arrived.
    int drain() const
    {
        char buffer[16];
        int count = 0;
        ssize_t n = 0;
        while ((n = ::read(m_fds[0], buffer, sizeof buffer)) > 0)
            count += static_cast<int>(n);
        return count;
    }

private:
    int m_fds[2] = {-1, -1};
    struct sigaction m_oldInt {};
    struct sigaction m_oldTerm {};
};

enum class Mode { Record, Live };

/// How long record/live wait for a serial port to connect before they give up, ms.
constexpr int kConnectTimeoutMs = 5000;

/// The source a command line stands for.
[[nodiscard]] SourceConfig sourceConfigFrom(const Options& options)
{
    SourceConfig config;
    config.protocol = options.protocol;
    config.baud = options.baud;
    if (options.command == Command::Record || options.source == LiveSource::Port) {
        config.kind = SourceConfig::Kind::Serial;
        config.portName = QString::fromStdString(options.port);
    } else if (options.source == LiveSource::Replay) {
        config.kind = SourceConfig::Kind::Replay;
        config.replayPath = QString::fromStdString(options.replay);
        config.replayRealTime = options.realTime;
    } else {
        config.kind = SourceConfig::Kind::Simulated;
        config.simulatorSeed = options.seed;
        config.simulatorRealTime = options.realTime;
        config.simulatorSixAxis = options.sixAxis;
        config.simulatorStrokes = options.strokesGiven ? options.strokes : 0;
    }
    return config;
}

/// What the run saw, for the summary line.
struct RunTotals {
    int strokes = 0;
    LinkHealth health;
    bool everConnected = false;
    bool haveStreamTime = false;
    double firstSampleS = 0.0;
    double lastSampleS = 0.0;
    quint64 samplesRecorded = 0;
    QString recorderError;
    std::optional<openigtlink::IgtlServer::Diagnostics> igtl;
};

[[nodiscard]] std::string summaryJson(const RunTotals& totals, double wallS, Mode mode)
{
    io::json::TextWriter json(io::json::TextWriter::Layout::Compact);
    json.beginObject();
    json.key("format");
    json.value("accelnav-live-summary");
    json.key("version");
    json.value(1);
    json.key("source");
    json.value(totals.health.sourceName.toStdString());
    json.key("strokes");
    json.value(totals.strokes);
    json.key("samples");
    json.value(static_cast<std::int64_t>(totals.health.samples));
    if (mode == Mode::Record) {
        json.key("samples_recorded");
        json.value(static_cast<std::int64_t>(totals.samplesRecorded));
    }
    json.key("bad_frames");
    json.value(static_cast<std::int64_t>(totals.health.badFrames));
    json.key("dropped_samples");
    json.value(static_cast<std::int64_t>(totals.health.droppedSamples));
    json.key("reconnects");
    json.value(totals.health.reconnects);
    json.key("press_too_short");
    json.value(static_cast<std::int64_t>(totals.health.pressesTooShort));
    json.key("duration_s");
    json.value(wallS, 3);
    json.key("stream_duration_s");
    json.value(totals.haveStreamTime ? totals.lastSampleS - totals.firstSampleS : 0.0, 6);
    if (totals.igtl) {
        json.key("igtl_clients");
        json.value(static_cast<std::int64_t>(totals.igtl->clientsConnected));
        json.key("igtl_transforms_sent");
        json.value(static_cast<std::int64_t>(totals.igtl->transformsSent));
        json.key("igtl_clients_dropped");
        json.value(static_cast<std::int64_t>(totals.igtl->clientsDropped));
    }
    json.endObject();
    return json.text();
}

/// What a run needs before anything starts; none after printing why the input is unusable.
struct RunInputs {
    dsp::Calibration calibration;
    dsp::PipelineSettings settings;
};

[[nodiscard]] std::optional<RunInputs> readRunInputs(const Options& options, const SourceConfig& config, std::ostream& err)
{
    double sampleRateHz = config.sampleRateHz;
    double rangeG = 0.0;
    if (config.kind == SourceConfig::Kind::Replay) {
        // Unreadable input is a usage error (exit 2), found before anything starts.
        io::SessionReader probe;
        if (!probe.open(options.replay)) {
            err << "accelnav-cli: " << (probe.error() ? probe.error()->toString() : options.replay + ": cannot open")
                << '\n';
            return std::nullopt;
        }
        sampleRateHz = probe.sampleRateHz();
        rangeG = probe.metadata().rangeG.value_or(0.0);
    }
    RunInputs inputs;
    std::string error;
    if (!loadCalibration(options, inputs.calibration, error)) {
        err << "accelnav-cli: " << error << '\n';
        return std::nullopt;
    }
    // docs/architecture.md §4.1: the simulated pointer's factory calibration, as the console applies it.
    if (const auto factory = acquisition::SimulatedSource::factoryCalibrationFor(config, inputs.calibration)) {
        inputs.calibration = *factory;
        err << "accelnav-cli: live: no --calibration given: the simulated pointer's factory calibration\n";
    }
    inputs.settings = options.pipeline.settingsFor(sampleRateHz, rangeG);
    return inputs;
}

/// accelnav-cli's main() has no application object; tests running commands in-process do.
[[nodiscard]] std::unique_ptr<QCoreApplication> applicationIfNone()
{
    static int argc = 1;
    static char programName[] = "accelnav-cli";
    static char* argv[] = {programName, nullptr};
    if (QCoreApplication::instance())
        return nullptr;
    return std::make_unique<QCoreApplication>(argc, argv);
}

/// One record or live run: the controller, the chained navigation and the OpenIGTLink
/// server wired to an event loop that ends when the controller has stopped.
class AcquisitionRun final {
public:
    AcquisitionRun(const Options& options, Mode mode, std::ostream& out, std::ostream& err)
        : m_options(options)
        , m_mode(mode)
        , m_name(mode == Mode::Record ? "record" : "live")
        , m_out(out)
        , m_err(err)
    {
        m_wall.start();
    }

    /// Serves the chained pose when --igtl asks for it; the exit code when it cannot listen.
    [[nodiscard]] std::optional<int> startIgtlServer();
    void connectController();
    /// Ctrl-C, --duration and the connect timeout of a serial port each end the run.
    void connectStopTriggers(const SourceConfig& config);
    /// Runs until the controller stops; the exit code.
    [[nodiscard]] int exec(const SourceConfig& config, const RunInputs& inputs);

private:
    void requestStop();
    void countBlock(const acquisition::LiveBlock& block);
    void reportLinkHealth(const LinkHealth& health);
    void reportRecorderStatus(const acquisition::RecorderStatus& status);
    void stopOnSignal();
    [[nodiscard]] int finish(const SourceConfig& config);

    const Options& m_options;
    const Mode m_mode;
    const char* const m_name;
    std::ostream& m_out;
    std::ostream& m_err;
    StopSignals m_stopSignals;
    QEventLoop m_loop;
    RunTotals m_totals;
    int m_exitCode = kExitOk;
    bool m_stopRequested = false;
    QElapsedTimer m_wall;
    // docs/pipeline.md §11: the chain starts at the first sample (--reference-at-start is the only
    // reference a command line can set).
    acquisition::LiveNavigation m_navigation;
    std::optional<openigtlink::IgtlServer> m_server;
    acquisition::AcquisitionController m_controller;
    std::optional<QSocketNotifier> m_signalNotifier;
};

std::optional<int> AcquisitionRun::startIgtlServer()
{
    if (m_mode != Mode::Live || !m_options.igtl)
        return std::nullopt;
    openigtlink::IgtlServer::Settings s;
    s.address = QString::fromStdString(m_options.igtlAddress);
    s.port = static_cast<quint16>(m_options.igtlPort);
    s.rateHz = m_options.igtlRateHz;
    m_server.emplace(s);
    QObject::connect(&*m_server, &openigtlink::IgtlServer::logMessage, &m_loop,
                     [this](const QString& line) { m_err << "accelnav-cli: live: " << line.toStdString() << '\n'; });
    if (!m_server->start()) {
        m_err << "accelnav-cli: live: " << m_server->errorString().toStdString() << '\n';
        return m_server->errorString().contains(QStringLiteral("not an IP address")) ? kExitUsage : kExitFailed;
    }
    QObject::connect(&m_navigation, &acquisition::LiveNavigation::poseChanged, &*m_server,
                     &openigtlink::IgtlServer::setPose);
    QObject::connect(&m_navigation, &acquisition::LiveNavigation::strokeChained, &*m_server,
                     &openigtlink::IgtlServer::publishStroke);
    m_server->setAcquiring(true);
    return std::nullopt;
}

void AcquisitionRun::connectController()
{
    using acquisition::AcquisitionController;
    QObject::connect(&m_controller, &AcquisitionController::strokeFinished, &m_loop, [this](const acquisition::LiveStroke& stroke) {
        ++m_totals.strokes;
        m_navigation.addStroke(stroke);
    });
    QObject::connect(&m_navigation, &acquisition::LiveNavigation::strokeChained, &m_loop,
                     [this](const dsp::StrokeResult& stroke, const dsp::ChainedStroke& chained) {
                         if (m_mode == Mode::Live)
                             m_out << io::strokeToJson(stroke, false, &chained) << '\n' << std::flush;
                     });
    QObject::connect(&m_controller, &AcquisitionController::blockReady, &m_loop,
                     [this](const acquisition::LiveBlock& block) { countBlock(block); });
    QObject::connect(&m_controller, &AcquisitionController::linkHealthChanged, &m_loop,
                     [this](const LinkHealth& health) { reportLinkHealth(health); });
    QObject::connect(&m_controller, &AcquisitionController::recorderStatusChanged, &m_loop,
                     [this](const acquisition::RecorderStatus& status) { reportRecorderStatus(status); });
    QObject::connect(&m_controller, &AcquisitionController::stopped, &m_loop, &QEventLoop::quit);
}

void AcquisitionRun::countBlock(const acquisition::LiveBlock& block)
{
    m_navigation.addBlock(block);
    if (block.tS.empty())
        return;
    if (!m_totals.haveStreamTime) {
        m_totals.haveStreamTime = true;
        m_totals.firstSampleS = block.tS.front();
    }
    m_totals.lastSampleS = block.tS.back();
}

void AcquisitionRun::reportLinkHealth(const LinkHealth& health)
{
    const bool changed = health.state != m_totals.health.state || health.message != m_totals.health.message;
    m_totals.health = health;
    if (changed && health.state != LinkHealth::State::Stopped && !health.message.isEmpty())
        m_err << "accelnav-cli: " << m_name << ": " << acquisition::toString(health.state).toStdString() << ": "
              << health.message.toStdString() << '\n';
    if (health.state == LinkHealth::State::Connected)
        m_totals.everConnected = true;
    if (health.state == LinkHealth::State::Finished && health.sourceFailed)
        m_exitCode = kExitUsage;
}

void AcquisitionRun::reportRecorderStatus(const acquisition::RecorderStatus& status)
{
    m_totals.samplesRecorded = status.samplesWritten;
    if (status.error.isEmpty() || !m_totals.recorderError.isEmpty())
        return;
    m_totals.recorderError = status.error;
    m_err << "accelnav-cli: " << m_name << ": " << status.error.toStdString() << '\n';
    // Recording is the whole point of record; live goes on without it.
    if (m_mode == Mode::Record) {
        m_exitCode = kExitFailed;
        requestStop();
    }
}

void AcquisitionRun::requestStop()
{
    if (!m_stopRequested) {
        m_stopRequested = true;
        m_controller.stop();
    }
}

void AcquisitionRun::stopOnSignal()
{
    static_cast<void>(m_stopSignals.drain());
    if (m_stopRequested) {
        m_loop.quit();   // a second Ctrl-C: leave now; the controller still closes the file
        return;
    }
    m_err << "accelnav-cli: " << m_name << ": interrupted, stopping\n";
    requestStop();
}

void AcquisitionRun::connectStopTriggers(const SourceConfig& config)
{
    if (m_stopSignals.readFd() >= 0) {
        m_signalNotifier.emplace(m_stopSignals.readFd(), QSocketNotifier::Read);
        QObject::connect(&*m_signalNotifier, &QSocketNotifier::activated, &m_loop, [this] { stopOnSignal(); });
    }
    if (m_options.durationS > 0.0)
        QTimer::singleShot(static_cast<int>(m_options.durationS * 1000.0 + 0.5), &m_loop, [this] { requestStop(); });
    // A stick plugged in a moment after the command started is found by the retries; one
    // that is not there within kConnectTimeoutMs ends the run.
    if (config.kind == SourceConfig::Kind::Serial)
        QTimer::singleShot(kConnectTimeoutMs, &m_loop, [this] {
            if (!m_totals.everConnected && !m_stopRequested)
                requestStop();
        });
}

int AcquisitionRun::exec(const SourceConfig& config, const RunInputs& inputs)
{
    m_controller.setCalibration(inputs.calibration);
    m_controller.setPipelineSettings(inputs.settings);
    if (!m_options.output.empty())
        m_controller.startRecording(QString::fromStdString(m_options.output));
    m_controller.start(config);
    m_loop.exec();
    if (m_server) {
        m_server->setAcquiring(false);
        m_totals.igtl = m_server->diagnostics();
    }
    return finish(config);
}

/// The summary line and the verdicts that need the whole run.
int AcquisitionRun::finish(const SourceConfig& config)
{
    if (config.kind == SourceConfig::Kind::Serial && !m_totals.everConnected) {
        m_err << "accelnav-cli: " << m_name << ": could not connect to " << m_options.port << '\n';
        m_exitCode = kExitFailed;
    }
    const double wallS = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9;
    m_out << summaryJson(m_totals, wallS, m_mode) << '\n' << std::flush;
    if (!m_options.output.empty() && m_totals.recorderError.isEmpty() && m_exitCode == kExitOk
        && m_totals.samplesRecorded == 0 && m_mode == Mode::Record)
        m_err << "accelnav-cli: record: no samples were recorded to " << m_options.output << '\n';
    return m_exitCode;
}

int runAcquisition(const Options& options, Mode mode, std::ostream& out, std::ostream& err)
{
    const SourceConfig config = sourceConfigFrom(options);
    const std::optional<RunInputs> inputs = readRunInputs(options, config, err);
    if (!inputs)
        return kExitUsage;
    const std::unique_ptr<QCoreApplication> application = applicationIfNone();
    AcquisitionRun run(options, mode, out, err);
    if (const std::optional<int> failure = run.startIgtlServer())
        return *failure;
    run.connectController();
    run.connectStopTriggers(config);
    return run.exec(config, *inputs);
}

} // namespace

int runRecord(const Options& options, std::ostream& out, std::ostream& err)
{
    return runAcquisition(options, Mode::Record, out, err);
}

int runLive(const Options& options, std::ostream& out, std::ostream& err)
{
    return runAcquisition(options, Mode::Live, out, err);
}

} // namespace accelnav::cli
