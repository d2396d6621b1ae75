// accelnav-cli record and live (SPEC §7): serial, replayed or simulated acquisition through
// the same worker thread as the console, in a QCoreApplication event loop. SIGINT/SIGTERM
// end the run cleanly (the session file closed and fsynced): the handler only writes a byte
// to a pipe, the event loop reads it through a QSocketNotifier and asks the worker to stop.

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_navigation.h"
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
    config.protocol = options.protocol == "line" ? SourceConfig::Protocol::Line : SourceConfig::Protocol::Zstar3;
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
        config.simulatorRealTime = options.realTime;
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

int runAcquisition(const Options& options, Mode mode, std::ostream& out, std::ostream& err)
{
    const char* const name = mode == Mode::Record ? "record" : "live";
    const SourceConfig config = sourceConfigFrom(options);

    double sampleRateHz = config.sampleRateHz;
    double rangeG = 0.0;
    if (config.kind == SourceConfig::Kind::Replay) {
        // Unreadable input is a usage error (exit 2), found before anything starts.
        io::SessionReader probe;
        if (!probe.open(options.replay)) {
            err << "accelnav-cli: " << (probe.error() ? probe.error()->toString() : options.replay + ": cannot open")
                << '\n';
            return kExitUsage;
        }
        sampleRateHz = probe.sampleRateHz();
        rangeG = probe.metadata().rangeG.value_or(0.0);
    }
    dsp::Calibration calibration;
    std::string error;
    if (!loadCalibration(options, calibration, error)) {
        err << "accelnav-cli: " << error << '\n';
        return kExitUsage;
    }
    const dsp::PipelineSettings settings = pipelineSettingsFrom(options, sampleRateHz, rangeG);

    // accelnav-cli's main() has no application object; tests running commands in-process do.
    static int argc = 1;
    static char programName[] = "accelnav-cli";
    static char* argv[] = {programName, nullptr};
    std::unique_ptr<QCoreApplication> application;
    if (!QCoreApplication::instance())
        application = std::make_unique<QCoreApplication>(argc, argv);

    StopSignals stopSignals;
    QEventLoop loop;
    RunTotals totals;
    int exitCode = kExitOk;
    bool stopRequested = false;
    QElapsedTimer wall;
    wall.start();

    // SPEC §4.9: the chain starts at the first sample (--reference-at-start is the only reference
    // a command line can set).
    acquisition::LiveNavigation navigation;
    std::optional<openigtlink::IgtlServer> server;
    if (mode == Mode::Live && options.igtl) {
        openigtlink::IgtlServer::Settings s;
        s.address = QString::fromStdString(options.igtlAddress);
        s.port = static_cast<quint16>(options.igtlPort);
        s.rateHz = options.igtlRateHz;
        server.emplace(s);
        QObject::connect(&*server, &openigtlink::IgtlServer::logMessage, &loop,
                         [&err](const QString& line) { err << "accelnav-cli: live: " << line.toStdString() << '\n'; });
        if (!server->start()) {
            err << "accelnav-cli: live: " << server->errorString().toStdString() << '\n';
            return server->errorString().contains(QStringLiteral("not an IP address")) ? kExitUsage : kExitFailed;
        }
        QObject::connect(&navigation, &acquisition::LiveNavigation::poseChanged, &*server, &openigtlink::IgtlServer::setPose);
        QObject::connect(&navigation, &acquisition::LiveNavigation::strokeChained, &*server,
                         &openigtlink::IgtlServer::publishStroke);
        server->setAcquiring(true);
    }

    acquisition::AcquisitionController controller;
    auto requestStop = [&] {
        if (!stopRequested) {
            stopRequested = true;
            controller.stop();
        }
    };

    QObject::connect(&controller, &acquisition::AcquisitionController::strokeFinished, &loop,
                     [&](const dsp::StrokeResult& stroke) {
                         ++totals.strokes;
                         navigation.addStroke(stroke);
                     });
    QObject::connect(&navigation, &acquisition::LiveNavigation::strokeChained, &loop,
                     [&](const dsp::StrokeResult& stroke, const dsp::ChainedStroke& chained) {
                         if (mode == Mode::Live)
                             out << io::strokeToJson(stroke, false, &chained) << '\n' << std::flush;
                     });
    QObject::connect(&controller, &acquisition::AcquisitionController::blockReady, &loop,
                     [&](const acquisition::LiveBlock& block) {
                         navigation.addBlock(block);
                         if (block.tS.empty())
                             return;
                         if (!totals.haveStreamTime) {
                             totals.haveStreamTime = true;
                             totals.firstSampleS = block.tS.front();
                         }
                         totals.lastSampleS = block.tS.back();
                     });
    QObject::connect(&controller, &acquisition::AcquisitionController::linkHealthChanged, &loop,
                     [&](const LinkHealth& health) {
                         const bool changed = health.state != totals.health.state || health.message != totals.health.message;
                         totals.health = health;
                         if (changed && health.state != LinkHealth::State::Stopped && !health.message.isEmpty())
                             err << "accelnav-cli: " << name << ": " << acquisition::toString(health.state).toStdString()
                                 << ": " << health.message.toStdString() << '\n';
                         if (health.state == LinkHealth::State::Connected)
                             totals.everConnected = true;
                         if (health.state == LinkHealth::State::Finished && health.sourceFailed)
                             exitCode = kExitUsage;
                     });
    QObject::connect(&controller, &acquisition::AcquisitionController::recorderStatusChanged, &loop,
                     [&](const acquisition::RecorderStatus& status) {
                         totals.samplesRecorded = status.samplesWritten;
                         if (!status.error.isEmpty() && totals.recorderError.isEmpty()) {
                             totals.recorderError = status.error;
                             err << "accelnav-cli: " << name << ": " << status.error.toStdString() << '\n';
                             // Recording is the whole point of record; live goes on without it.
                             if (mode == Mode::Record) {
                                 exitCode = kExitFailed;
                                 requestStop();
                             }
                         }
                     });
    QObject::connect(&controller, &acquisition::AcquisitionController::stopped, &loop, &QEventLoop::quit);

    std::optional<QSocketNotifier> signalNotifier;
    if (stopSignals.readFd() >= 0) {
        signalNotifier.emplace(stopSignals.readFd(), QSocketNotifier::Read);
        QObject::connect(&*signalNotifier, &QSocketNotifier::activated, &loop, [&] {
            static_cast<void>(stopSignals.drain());
            if (stopRequested) {
                loop.quit();   // a second Ctrl-C: leave now; the controller still closes the file
                return;
            }
            err << "accelnav-cli: " << name << ": interrupted, stopping\n";
            requestStop();
        });
    }
    if (options.durationS > 0.0)
        QTimer::singleShot(static_cast<int>(options.durationS * 1000.0 + 0.5), &loop, requestStop);
    // A stick plugged in a moment after the command started is found by the retries; one
    // that is not there within kConnectTimeoutMs ends the run.
    if (config.kind == SourceConfig::Kind::Serial)
        QTimer::singleShot(kConnectTimeoutMs, &loop, [&] {
            if (!totals.everConnected && !stopRequested)
                requestStop();
        });

    controller.setCalibration(calibration);
    controller.setPipelineSettings(settings);
    if (!options.output.empty())
        controller.startRecording(QString::fromStdString(options.output));
    controller.start(config);
    loop.exec();
    if (server) {
        server->setAcquiring(false);
        totals.igtl = server->diagnostics();
    }

    if (config.kind == SourceConfig::Kind::Serial && !totals.everConnected) {
        err << "accelnav-cli: " << name << ": could not connect to " << options.port << '\n';
        exitCode = kExitFailed;
    }
    const double wallS = static_cast<double>(wall.nsecsElapsed()) * 1e-9;
    out << summaryJson(totals, wallS, mode) << '\n' << std::flush;
    if (!options.output.empty() && totals.recorderError.isEmpty() && exitCode == kExitOk && totals.samplesRecorded == 0
        && mode == Mode::Record)
        err << "accelnav-cli: record: no samples were recorded to " << options.output << '\n';
    return exitCode;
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
