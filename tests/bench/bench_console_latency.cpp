// bench_console_latency: how long the console's GUI thread is ever kept from its event
// loop while it shows live data from 16 ZSTAR3 boards at 120 Hz (the pseudo-terminal
// stand-in of the acquisition tests, all boards streaming, board 0 through the pipeline
// and the plots). Not a timed test: it prints figures.
//
// A 10 ms precise timer runs on the GUI thread; each gap between its firings beyond 10 ms
// is time the loop was busy (replots, table updates, block handling). Target (issue 5):
// the loop latency stays under 50 ms. Also prints the GUI thread's CPU share, the blocks,
// strokes and replots.
//
// Usage: bench_console_latency [seconds, default 20]   (QT_QPA_PLATFORM=offscreen, or under xvfb-run)

#include "fake_zstar3_stick.h"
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
#include <vector>

using namespace accelnav;

namespace {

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

} // namespace

int main(int argc, char* argv[])
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    const double seconds = argc > 1 ? std::max(2.0, std::atof(argv[1])) : 20.0;

    QTemporaryDir dir;
    testing::FakeZstar3Stick::Settings stick;
    stick.simulator.strokes = 0;
    stick.boardMask = 0xFFFF;
    stick.speedFactor = 1.0;
    testing::FakeZstar3Stick fake(dir.filePath(QStringLiteral("zstar3")).toStdString(), stick);
    if (!fake.plug()) {
        std::fprintf(stderr, "bench_console_latency: %s\n", fake.error().c_str());
        return 1;
    }

    QSettings store(dir.filePath(QStringLiteral("accelnav.ini")), QSettings::IniFormat);
    ui::AppSettings settings(store);
    ui::MainWindow window(settings);
    window.resize(1360, 860);
    window.show();
    acquisition::SourceConfig config;
    config.kind = acquisition::SourceConfig::Kind::Serial;
    config.portName = QString::fromStdString(fake.linkPath());
    config.sensorMask = 0xFFFF;
    config.pipelineSensor = 0;

    // Let the link come up before measuring.
    QTimer::singleShot(0, &window, [&] { window.connectSource(config); });
    std::vector<double> gapsMs;
    QElapsedTimer clock;
    double cpuStartS = 0.0;
    double wallStartS = 0.0;
    qint64 lastNs = -1;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(10);
    QObject::connect(&probe, &QTimer::timeout, &app, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (lastNs >= 0)
            gapsMs.push_back(std::max(0.0, static_cast<double>(now - lastNs) * 1e-6 - 10.0));
        lastNs = now;
    });
    QTimer::singleShot(2000, &app, [&] {
        clock.start();
        cpuStartS = threadCpuS();
        wallStartS = 0.0;
        probe.start();
    });
    QTimer::singleShot(static_cast<int>((2.0 + seconds) * 1000.0), &app, [&] {
        probe.stop();
        const double wallS = static_cast<double>(clock.nsecsElapsed()) * 1e-9 - wallStartS;
        const double cpuS = threadCpuS() - cpuStartS;
        std::sort(gapsMs.begin(), gapsMs.end());
        std::printf("console event loop, 120 Hz x 16 ZSTAR3 boards (board 0 plotted), %.0f s, platform %s\n", wallS,
                    qPrintable(QGuiApplication::platformName()));
        std::printf("  link              %s, %.1f Hz on board 0, %llu samples in all\n",
                    qPrintable(window.linkHealth().sourceName), window.linkHealth().measuredRateHz,
                    static_cast<unsigned long long>(window.linkHealth().samples));
        std::printf("  strokes           %d finished, %d in the table\n", window.strokesFinished(),
                    window.strokeModel()->rowCount());
        std::printf("  replots           %llu (%.1f per s), plot history %d samples\n",
                    static_cast<unsigned long long>(window.refresher()->replots()),
                    static_cast<double>(window.refresher()->replots()) / wallS, window.livePlots()->heldSamples());
        std::printf("  GUI thread CPU    %.1f %% of one core\n", 100.0 * cpuS / wallS);
        std::printf("  loop delay p50    %.2f ms\n", percentile(gapsMs, 50.0));
        std::printf("  loop delay p99    %.2f ms\n", percentile(gapsMs, 99.0));
        std::printf("  loop delay max    %.2f ms   (target < 50 ms: %s)\n", gapsMs.empty() ? 0.0 : gapsMs.back(),
                    !gapsMs.empty() && gapsMs.back() < 50.0 ? "met" : "NOT met");
        window.disconnectSource();
        QTimer::singleShot(300, &app, &QCoreApplication::quit);
    });
    return QApplication::exec();
}
