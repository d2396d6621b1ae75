// bench_console_latency: how long the console's GUI thread is ever kept from its event
// loop while it shows live data from a pseudo-terminal stand-in of a pointer. Not a timed
// test: it prints figures. Two stand-ins:
//
//   (default)        16 ZSTAR3 boards at 120 Hz (the acquisition tests' fake stick, all boards
//                    streaming, board 0 through the pipeline and the plots). Target (issue 5):
//                    the loop latency stays under 50 ms.
//   --six-axis-line  a 6-axis pointer on the line protocol (docs/protocols.md §7, 8 fields) at
//                    400 Hz, fed by the 6-axis simulator, through the imu preset. Target
//                    (issue 17): no sample lost, loop p99 under 30 ms; it prints the samples
//                    written, received and lost.
//
// A 10 ms precise timer runs on the GUI thread; each gap between its firings beyond 10 ms
// is time the loop was busy (replots, table updates, block handling). Also prints the GUI
// thread's CPU share, the strokes and replots.
//
// Usage: bench_console_latency [--six-axis-line] [seconds, default 20]
//        (QT_QPA_PLATFORM=offscreen, or under xvfb-run)

#include "fake_zstar3_stick.h"
#include "line_pointer_pty.h"
#include "ui/app_settings.h"
#include "ui/live/live_plots.h"
#include "ui/live/main_window.h"
#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/stroke_table_model.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <vector>

using namespace accelnav;

namespace {

constexpr int kWarmUpMs = 2000;           ///< the link comes up before measuring
constexpr int kLineStreamStartMs = 1000;  ///< the line pointer starts once the port is open
constexpr int kDrainMs = 1500;            ///< after the writer stops, the last lines reach the console

double percentile(const std::vector<double>& sorted, double p)
{
    if (sorted.empty())
        return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
    return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

double threadCpuS()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

/// The GUI thread's event-loop gaps and CPU time between start() and stop().
class LoopProbe final {
public:
    explicit LoopProbe(QObject* context)
    {
        m_timer.setTimerType(Qt::PreciseTimer);
        m_timer.setInterval(10);
        QObject::connect(&m_timer, &QTimer::timeout, context, [this] {
            const qint64 now = m_clock.nsecsElapsed();
            if (m_lastNs >= 0)
                m_gapsMs.push_back(std::max(0.0, static_cast<double>(now - m_lastNs) * 1e-6 - 10.0));
            m_lastNs = now;
        });
    }
    void start()
    {
        m_clock.start();
        m_cpuStartS = threadCpuS();
        m_timer.start();
    }
    void stop()
    {
        m_timer.stop();
        m_wallS = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
        m_cpuS = threadCpuS() - m_cpuStartS;
        std::sort(m_gapsMs.begin(), m_gapsMs.end());
    }
    [[nodiscard]] double wallS() const { return m_wallS; }
    [[nodiscard]] double cpuShare() const { return m_wallS > 0.0 ? m_cpuS / m_wallS : 0.0; }
    [[nodiscard]] double gapMs(double p) const { return percentile(m_gapsMs, p); }
    [[nodiscard]] double maxGapMs() const { return m_gapsMs.empty() ? 0.0 : m_gapsMs.back(); }

private:
    QTimer m_timer;
    QElapsedTimer m_clock;
    std::vector<double> m_gapsMs;
    qint64 m_lastNs = -1;
    double m_cpuStartS = 0.0;
    double m_cpuS = 0.0;
    double m_wallS = 0.0;
};

/// What the console showed, and the loop's figures against a target for its worst or p99 gap.
void printConsoleFigures(const ui::MainWindow& window, const LoopProbe& probe)
{
    std::printf("  strokes           %d finished, %d in the table\n", window.strokesFinished(),
                window.strokeModel()->rowCount());
    std::printf("  replots           %llu (%.1f per s), plot history %d samples\n",
                static_cast<unsigned long long>(window.refresher()->replots()),
                static_cast<double>(window.refresher()->replots()) / probe.wallS(), window.livePlots()->heldSamples());
    std::printf("  GUI thread CPU    %.1f %% of one core\n", 100.0 * probe.cpuShare());
    std::printf("  loop delay p50    %.2f ms\n", probe.gapMs(50.0));
}

/// The stand-in a run measures: it is plugged in, and says what the console should connect to.
struct StandIn {
    std::unique_ptr<testing::FakeZstar3Stick> stick;
    std::unique_ptr<testing::LinePointerPty> line;
    acquisition::SourceConfig config;
};

[[nodiscard]] bool plugStandIn(StandIn& s, bool sixAxisLine, const QTemporaryDir& dir)
{
    s.config.kind = acquisition::SourceConfig::Kind::Serial;
    if (sixAxisLine) {
        testing::LinePointerPty::Settings pointer;
        pointer.pointer.base.strokes = 0;
        pointer.pointer.base.sampleRateHz = 400.0;
        s.line = std::make_unique<testing::LinePointerPty>(dir.filePath(QStringLiteral("line6")).toStdString(), pointer);
        if (!s.line->open()) {
            std::fprintf(stderr, "bench_console_latency: %s\n", s.line->error().c_str());
            return false;
        }
        s.config.portName = QString::fromStdString(s.line->linkPath());
        s.config.protocol = acquisition::SourceConfig::Protocol::Line;
        s.config.baud = 460800;   // what a real 400 Hz line pointer needs (~55 bytes a line); a pty ignores it
        s.config.sampleRateHz = 400.0;
        return true;
    }
    testing::FakeZstar3Stick::Settings stick;
    stick.simulator.strokes = 0;
    stick.boardMask = 0xFFFF;
    stick.speedFactor = 1.0;
    s.stick = std::make_unique<testing::FakeZstar3Stick>(dir.filePath(QStringLiteral("zstar3")).toStdString(), stick);
    if (!s.stick->plug()) {
        std::fprintf(stderr, "bench_console_latency: %s\n", s.stick->error().c_str());
        return false;
    }
    s.config.portName = QString::fromStdString(s.stick->linkPath());
    s.config.sensorMask = 0xFFFF;
    s.config.pipelineSensor = 0;
    return true;
}

void printZstar3Figures(const ui::MainWindow& window, const LoopProbe& probe)
{
    std::printf("console event loop, 120 Hz x 16 ZSTAR3 boards (board 0 plotted), %.0f s, platform %s\n", probe.wallS(),
                qPrintable(QGuiApplication::platformName()));
    std::printf("  link              %s, %.1f Hz on board 0, %llu samples in all\n",
                qPrintable(window.linkHealth().sourceName), window.linkHealth().measuredRateHz,
                static_cast<unsigned long long>(window.linkHealth().samples));
    printConsoleFigures(window, probe);
    std::printf("  loop delay p99    %.2f ms\n", probe.gapMs(99.0));
    std::printf("  loop delay max    %.2f ms   (target < 50 ms: %s)\n", probe.maxGapMs(),
                probe.maxGapMs() < 50.0 ? "met" : "NOT met");
}

void printLineFigures(const ui::MainWindow& window, const LoopProbe& probe, const testing::LinePointerPty& line,
                      double measuredRateHz)
{
    const acquisition::LinkHealth& h = window.linkHealth();
    const auto written = static_cast<long long>(line.samplesWritten());
    const auto received = static_cast<long long>(h.samples);
    std::printf("console event loop, 6-axis pointer on the line protocol at 400 Hz (imu preset), %.0f s, platform %s\n",
                probe.wallS(), qPrintable(QGuiApplication::platformName()));
    std::printf("  link              %s, %.1f Hz measured while streaming\n", qPrintable(h.sourceName), measuredRateHz);
    std::printf("  samples written   %lld (writer late by %.1f ms at worst)\n", written, line.worstLatenessS() * 1e3);
    std::printf("  samples received  %lld\n", received);
    std::printf("  lost              %lld written but not received; %llu dropped by the time stamps; %llu bad lines\n",
                written - received, static_cast<unsigned long long>(h.droppedSamples),
                static_cast<unsigned long long>(h.badFrames));
    printConsoleFigures(window, probe);
    const bool met = written == received && h.droppedSamples == 0 && probe.gapMs(99.0) < 30.0;
    std::printf("  loop delay p99    %.2f ms   (target: no sample lost and p99 < 30 ms: %s)\n", probe.gapMs(99.0),
                met ? "met" : "NOT met");
    std::printf("  loop delay max    %.2f ms\n", probe.maxGapMs());
}

} // namespace

int main(int argc, char* argv[])
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    bool sixAxisLine = false;
    double seconds = 20.0;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--six-axis-line") == 0)
            sixAxisLine = true;
        else
            seconds = std::max(2.0, std::atof(argv[i]));
    }

    QTemporaryDir dir;
    StandIn standIn;
    if (!plugStandIn(standIn, sixAxisLine, dir))
        return 1;

    QSettings store(dir.filePath(QStringLiteral("accelnav.ini")), QSettings::IniFormat);
    ui::AppSettings settings(store);
    ui::MainWindow window(settings);
    window.resize(1360, 860);
    window.show();

    QTimer::singleShot(0, &window, [&] { window.connectSource(standIn.config); });
    if (standIn.line)
        QTimer::singleShot(kLineStreamStartMs, &app, [&] { standIn.line->startStreaming(); });
    LoopProbe probe(&app);
    QTimer::singleShot(kWarmUpMs, &app, [&] { probe.start(); });
    double measuredRateHz = 0.0;
    QTimer::singleShot(static_cast<int>(kWarmUpMs + seconds * 1000.0), &app, [&] {
        probe.stop();
        if (!standIn.line) {
            printZstar3Figures(window, probe);
            window.disconnectSource();
            QTimer::singleShot(300, &app, &QCoreApplication::quit);
            return;
        }
        measuredRateHz = window.linkHealth().measuredRateHz;
        standIn.line->stopStreaming();
        QTimer::singleShot(kDrainMs, &app, [&] {
            printLineFigures(window, probe, *standIn.line, measuredRateHz);
            window.disconnectSource();
            QTimer::singleShot(300, &app, &QCoreApplication::quit);
        });
    });
    return QApplication::exec();
}
