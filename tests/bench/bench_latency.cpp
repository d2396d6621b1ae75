// bench_latency: live acquisition figures on a pseudo-terminal ZSTAR3 stand-in (not a timed
// test; it prints numbers).
//
//  1. Latency at 120 Hz, one board: from a burst frame fully written on the pseudo-terminal
//     to the block holding its samples arriving on the receiving (main) thread, through
//     SerialSource, the worker thread and the controller's queued signal. p50, p99, max.
//     Target (issue 4): p99 ≤ 10 ms.
//  2. CPU at 120 Hz × 16 boards with the session recorded: the worker thread's CPU time over
//     wall time, and the whole process's (the stand-in stick's thread included).
//  3. OpenIGTLink latency at 120 Hz, one board and 16 boards: from a board-0 frame fully
//     written on the pseudo-terminal to the first TRANSFORM StylusTipToReference holding it
//     received by a libOpenIGTLink client on loopback (30 Hz server). A frame's samples span
//     the frame period (33.3 ms) before it is written; this counts what comes after, and
//     prints the target (p99 ≤ 5 ms beyond the frame period) both ways it can be read.
//
// Usage: bench_latency [seconds per part, default 10]

#include "acquisition/acquisition_controller.h"
#include "acquisition/acquisition_worker.h"
#include "acquisition/live_navigation.h"
#include "fake_zstar3_stick.h"
#include "igtl/igtl_server.h"
#include "igtl_test_client.h"

#include <QCoreApplication>
#include <QTemporaryDir>
#include <QThread>
#include <QTimer>

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <unordered_map>
#include <vector>

using namespace accelnav;
using accelnav::acquisition::AcquisitionController;
using accelnav::acquisition::AcquisitionWorker;
using accelnav::acquisition::LiveBlock;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::FakeZstar3Stick;

namespace {

constexpr double kRateHz = 120.0;

[[nodiscard]] std::int64_t steadyNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

[[nodiscard]] std::int64_t cpuNs(clockid_t clock)
{
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

[[nodiscard]] double percentile(const std::vector<double>& sorted, double p)
{
    if (sorted.empty())
        return 0.0;
    const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
    return sorted[std::min(sorted.size() - 1, rank == 0 ? 0 : rank - 1)];
}

[[nodiscard]] SourceConfig serialConfig(const std::string& path, quint16 mask)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Serial;
    config.portName = QString::fromStdString(path);
    config.sensorMask = mask;
    return config;
}

void runLatency(QCoreApplication& app, const QTemporaryDir& dir, double seconds)
{
    FakeZstar3Stick::Settings stick;
    stick.simulator.strokes = 0;
    stick.speedFactor = 1.0;
    // Frame k's last sample is sample 4k+3; its write time is what the latency counts from.
    // Declared before the stick, whose thread calls the hook until the stick is destroyed.
    std::mutex mutex;
    std::unordered_map<long long, std::int64_t> writtenNs;
    FakeZstar3Stick fake(dir.filePath(QStringLiteral("latency")).toStdString(), stick);
    fake.setFrameWrittenHook([&](const FakeZstar3Stick::SentFrame& frame) {
        const std::lock_guard lock(mutex);
        writtenNs[std::llround(frame.lastSampleS * kRateHz)] = frame.writtenNs;
    });
    if (!fake.plug()) {
        std::fprintf(stderr, "bench_latency: %s\n", fake.error().c_str());
        std::exit(1);
    }

    AcquisitionController controller;
    std::vector<double> latencyMs;
    std::size_t blocks = 0;
    std::size_t samples = 0;
    QObject::connect(&controller, &AcquisitionController::blockReady, &app, [&](const LiveBlock& block) {
        const std::int64_t arrivedNs = steadyNs();
        ++blocks;
        samples += block.tS.size();
        const std::lock_guard lock(mutex);
        for (double tS : block.tS) {
            const long long index = std::llround(tS * kRateHz);
            if (index % 4 != 3)
                continue;
            const auto it = writtenNs.find(index);
            if (it == writtenNs.end())
                continue;
            latencyMs.push_back(static_cast<double>(arrivedNs - it->second) * 1e-6);
            writtenNs.erase(it);
        }
    });
    QObject::connect(&controller, &AcquisitionController::stopped, &app, &QCoreApplication::quit);
    controller.start(serialConfig(fake.linkPath(), 0x0001));
    QTimer::singleShot(static_cast<int>(seconds * 1000.0), &app, [&] { controller.stop(); });
    app.exec();

    std::sort(latencyMs.begin(), latencyMs.end());
    std::printf("latency, 120 Hz, 1 board (frame written on the pty -> its block on the main thread)\n");
    std::printf("  frames measured   %zu (of %zu sent)\n", latencyMs.size(), fake.sentFrames().size());
    std::printf("  blocks            %zu in %.1f s = %.1f Hz, %zu samples\n", blocks, seconds,
                static_cast<double>(blocks) / seconds, samples);
    std::printf("  p50               %.3f ms\n", percentile(latencyMs, 50.0));
    std::printf("  p99               %.3f ms   (target <= 10 ms: %s)\n", percentile(latencyMs, 99.0),
                percentile(latencyMs, 99.0) <= 10.0 ? "met" : "NOT met");
    std::printf("  max               %.3f ms\n", latencyMs.empty() ? 0.0 : latencyMs.back());
}

void runIgtlLatency(QCoreApplication& app, const QTemporaryDir& dir, double seconds, quint16 boardMask)
{
    FakeZstar3Stick::Settings stick;
    stick.simulator.strokes = 0;
    stick.speedFactor = 1.0;
    stick.boardMask = boardMask;
    // Board 0's frames by write time: a TRANSFORM stamped with a capture time holds every frame
    // written before it. Declared before the stick, whose thread calls the hook until it is destroyed.
    std::mutex mutex;
    std::set<std::int64_t> board0WrittenNs;   // write times of frames not yet seen by the client
    FakeZstar3Stick fake(dir.filePath(QStringLiteral("igtl-%1").arg(boardMask)).toStdString(), stick);
    fake.setFrameWrittenHook([&](const FakeZstar3Stick::SentFrame& frame) {
        if (frame.board != 0)
            return;
        const std::lock_guard lock(mutex);
        board0WrittenNs.insert(frame.writtenNs);
    });
    if (!fake.plug()) {
        std::fprintf(stderr, "bench_latency: %s\n", fake.error().c_str());
        std::exit(1);
    }

    AcquisitionController controller;
    acquisition::LiveNavigation navigation;
    openigtlink::IgtlServer::Settings serverSettings;
    serverSettings.port = 0;
    openigtlink::IgtlServer server(serverSettings);
    if (!server.start()) {
        std::fprintf(stderr, "bench_latency: %s\n", qPrintable(server.errorString()));
        std::exit(1);
    }
    QObject::connect(&controller, &AcquisitionController::blockReady, &navigation, &acquisition::LiveNavigation::addBlock);
    QObject::connect(&controller, &AcquisitionController::strokeFinished, &navigation, &acquisition::LiveNavigation::addStroke);
    QObject::connect(&navigation, &acquisition::LiveNavigation::poseChanged, &server, &openigtlink::IgtlServer::setPose);
    QObject::connect(&navigation, &acquisition::LiveNavigation::strokeChained, &server, &openigtlink::IgtlServer::publishStroke);
    server.setAcquiring(true);
    testing::IgtlTestClient client;
    client.connectTo(server.serverPort());

    std::vector<double> latencyMs;
    std::size_t seen = 0;
    bool measuring = false;   // the first second connects and settles; the stop is not measured either
    // Steady minus wall: the server stamps wall time; this process's clocks agree to microseconds.
    const std::int64_t steadyMinusWallNs = steadyNs()
        - std::chrono::duration_cast<std::chrono::nanoseconds>(
              openigtlink::wallTimeOf(acquisition::SteadyClock::now()).time_since_epoch())
              .count();
    QTimer drain;
    QObject::connect(&drain, &QTimer::timeout, &app, [&] {
        const std::lock_guard lock(mutex);
        for (; seen < client.transforms.size(); ++seen) {
            const testing::ReceivedTransform& t = client.transforms[seen];
            const std::int64_t captureSteadyNs = t.timestampNs + steadyMinusWallNs;
            // Every board-0 frame written before the capture and not yet counted reached the client now.
            for (auto it = board0WrittenNs.begin(); it != board0WrittenNs.end() && *it <= captureSteadyNs;) {
                if (measuring)
                    latencyMs.push_back(static_cast<double>(t.receivedSteadyNs - *it) * 1e-6);
                it = board0WrittenNs.erase(it);
            }
        }
    });
    drain.start(5);
    QObject::connect(&controller, &AcquisitionController::stopped, &app, &QCoreApplication::quit);
    const SourceConfig config = serialConfig(fake.linkPath(), boardMask);
    controller.start(config);
    QTimer::singleShot(1000, &app, [&] { measuring = true; });
    QTimer::singleShot(1000 + static_cast<int>(seconds * 1000.0), &app, [&] {
        measuring = false;
        controller.stop();
    });
    app.exec();
    drain.stop();

    std::sort(latencyMs.begin(), latencyMs.end());
    const double framePeriodMs = 4.0 / kRateHz * 1e3;
    const int boards = std::popcount(static_cast<unsigned>(boardMask));
    std::printf("OpenIGTLink latency, 120 Hz, %d board%s (board-0 frame written on the pty -> TRANSFORM at a loopback client)\n",
                boards, boards == 1 ? "" : "s");
    std::printf("  frames measured   %zu; %llu TRANSFORMs sent in all, %zu received, %zu CRC failures\n",
                latencyMs.size(), static_cast<unsigned long long>(server.diagnostics().transformsSent),
                client.transforms.size(), client.crcFailures);
    std::printf("  p50               %.3f ms\n", percentile(latencyMs, 50.0));
    const double p99 = percentile(latencyMs, 99.0);
    std::printf("  p99               %.3f ms   (issue 10: <= frame period %.1f ms + 5 ms: %s; <= 5 ms after the write: %s)\n",
                p99, framePeriodMs, p99 <= framePeriodMs + 5.0 ? "met" : "NOT met", p99 <= 5.0 ? "met" : "NOT met");
    std::printf("  max               %.3f ms\n", latencyMs.empty() ? 0.0 : latencyMs.back());
}

void runCpu(QCoreApplication& app, const QTemporaryDir& dir, double seconds)
{
    FakeZstar3Stick::Settings stick;
    stick.simulator.strokes = 0;
    stick.speedFactor = 1.0;
    stick.boardMask = 0xFFFF;
    FakeZstar3Stick fake(dir.filePath(QStringLiteral("cpu")).toStdString(), stick);
    if (!fake.plug()) {
        std::fprintf(stderr, "bench_latency: %s\n", fake.error().c_str());
        std::exit(1);
    }

    // The worker on a thread of our own, so that its CPU clock can be read on it.
    QThread thread;
    auto* worker = new AcquisitionWorker;
    worker->moveToThread(&thread);
    QObject::connect(&thread, &QThread::finished, worker, &QObject::deleteLater);
    std::size_t blocks = 0;
    acquisition::LinkHealth health;
    // Blocks still queued when this returns die with the receiver, not in a later run's stack.
    QObject receiver;
    QObject::connect(worker, &AcquisitionWorker::blockReady, &receiver, [&](const LiveBlock& block) {
        ++blocks;
        health = block.health;
    });
    thread.start();
    const QString session = dir.filePath(QStringLiteral("sixteen.csv"));
    QMetaObject::invokeMethod(worker, [worker, session] { worker->startRecording(session); }, Qt::QueuedConnection);
    const SourceConfig config = serialConfig(fake.linkPath(), 0xFFFF);
    QMetaObject::invokeMethod(worker, [worker, config] { worker->start(config); }, Qt::QueuedConnection);

    auto workerCpuNs = [worker] {
        std::int64_t ns = 0;
        QMetaObject::invokeMethod(worker, [] { return cpuNs(CLOCK_THREAD_CPUTIME_ID); }, Qt::BlockingQueuedConnection, &ns);
        return ns;
    };
    std::int64_t wall0 = 0;
    std::int64_t thread0 = 0;
    std::int64_t process0 = 0;
    std::size_t samples0 = 0;
    double wallS = 0.0;
    double threadS = 0.0;
    double processS = 0.0;
    std::size_t samples = 0;
    // One second to connect and settle, then the measured window.
    QTimer::singleShot(1000, &app, [&] {
        wall0 = steadyNs();
        thread0 = workerCpuNs();
        process0 = cpuNs(CLOCK_PROCESS_CPUTIME_ID);
        samples0 = health.samples;
    });
    QTimer::singleShot(1000 + static_cast<int>(seconds * 1000.0), &app, [&] {
        wallS = static_cast<double>(steadyNs() - wall0) * 1e-9;
        threadS = static_cast<double>(workerCpuNs() - thread0) * 1e-9;
        processS = static_cast<double>(cpuNs(CLOCK_PROCESS_CPUTIME_ID) - process0) * 1e-9;
        samples = health.samples - samples0;
        QMetaObject::invokeMethod(worker, [worker] { worker->stop(); }, Qt::BlockingQueuedConnection);
        app.quit();
    });
    app.exec();
    thread.quit();
    thread.wait();

    std::printf("CPU, 120 Hz x 16 boards, all samples recorded to a session file\n");
    std::printf("  samples           %zu in %.1f s = %.0f per s (expected %.0f)\n", samples, wallS,
                static_cast<double>(samples) / wallS, 16 * kRateHz);
    std::printf("  bad frames        %llu, dropped samples %llu\n", static_cast<unsigned long long>(health.badFrames),
                static_cast<unsigned long long>(health.droppedSamples));
    std::printf("  worker thread     %.2f %% of one core (CPU time / wall time)\n", 100.0 * threadS / wallS);
    std::printf("  whole process     %.2f %% of one core (stand-in stick thread included)\n", 100.0 * processS / wallS);
}

} // namespace

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    acquisition::registerLiveTypes();
    const double seconds = argc > 1 ? std::max(1.0, std::atof(argv[1])) : 10.0;
    QTemporaryDir dir;
    if (!dir.isValid()) {
        std::fprintf(stderr, "bench_latency: no temporary directory\n");
        return 1;
    }
    runLatency(app, dir, seconds);
    runCpu(app, dir, seconds);
    runIgtlLatency(app, dir, seconds, 0x0001);
    runIgtlLatency(app, dir, seconds, 0xFFFF);
    return 0;
}
