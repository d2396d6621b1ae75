// Crash-safe recording: SessionRecorder's flush, gap and reorder rules, the raw byte stream
// replaying through the decoder byte for byte, and `accelnav-cli record` killed with SIGKILL
// (the file parses up to the last flush) or ended by SIGINT/SIGTERM (closed, nothing lost).

#include "acquisition/acquisition_controller.h"
#include "acquisition/raw_byte_recorder.h"
#include "acquisition/serial_source.h"
#include "acquisition/session_recorder.h"
#include "acquisition_test_support.h"
#include "fake_zstar3_stick.h"
#include "io/line_decoder.h"
#include "io/session_reader.h"
#include "io/zstar3_decoder.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <pty.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <random>

using namespace accelnav;
using accelnav::acquisition::AcquisitionController;
using accelnav::acquisition::SessionRecorder;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::ControllerLog;
using accelnav::testing::FakeZstar3Stick;

namespace {

[[nodiscard]] io::SessionMetadata metadata120()
{
    io::SessionMetadata m;
    m.sampleRateHz = 120.0;
    m.device = "test";
    m.rangeG = 2.0;
    return m;
}

[[nodiscard]] dsp::Sample sampleAt(double tS, double x, std::uint8_t sensor = 0)
{
    dsp::Sample s;
    s.tS = tS;
    s.accelG = dsp::Vec3(x, -x, 1.0);
    s.button = (static_cast<int>(tS * 120.0) % 7) == 0;
    s.sensor = sensor;
    return s;
}

/// A 6-axis pointer's line stream (docs/protocols.md §7): 200 Hz, t_ms,ax,ay,az,gx,gy,gz[,button]
/// with 6 decimals, the button field on every other line (8 fields) and absent on the others (7).
[[nodiscard]] std::string sixAxisLines(int count, std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> accel(-2.0, 2.0);
    std::uniform_real_distribution<double> rate(-500.0, 500.0);
    std::string text;
    for (int i = 0; i < count; ++i) {
        char line[160];
        std::snprintf(line, sizeof line, "%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f%s\n", 5000 + 5 * i, accel(rng), accel(rng),
                      accel(rng), rate(rng), rate(rng), rate(rng), i % 2 == 0 ? (i % 4 == 0 ? ",1" : ",0") : "");
        text += line;
    }
    return text;
}

/// |a − b| within half a unit of the 6th decimal (and the binary rounding of both).
[[nodiscard]] bool equalToSixDecimals(double a, double b)
{
    return std::abs(a - b) <= 0.5e-6 * (1.0 + 1e-9) + 1e-15 * std::abs(a);
}

/// A pseudo-terminal whose slave a symlink names: a line-protocol pointer stand-in.
struct LinePty {
    int master = -1;
    int slave = -1;
    bool open(const std::string& link)
    {
        char name[128] = {};
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
            return false;
        termios raw{};
        ::tcgetattr(slave, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(slave, TCSANOW, &raw);
        ::unlink(link.c_str());
        return ::symlink(name, link.c_str()) == 0;
    }
    [[nodiscard]] bool write(const std::string& text) const
    {
        return ::write(master, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    }
    ~LinePty()
    {
        if (master >= 0)
            ::close(master);
        if (slave >= 0)
            ::close(slave);
    }
    LinePty() = default;
    LinePty(const LinePty&) = delete;
    LinePty& operator=(const LinePty&) = delete;
};

[[nodiscard]] std::int64_t steadyNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Samples of the stick's board 0 written in full before `beforeNs`.
[[nodiscard]] std::size_t samplesWrittenBefore(const FakeZstar3Stick& fake, std::int64_t beforeNs)
{
    std::size_t count = 0;
    for (const FakeZstar3Stick::SentFrame& f : fake.sentFrames())
        if (f.board == 0 && f.writtenNs <= beforeNs)
            count += io::kZstar3MaxSamplesPerFrame;
    return count;
}

extern "C" const char* __tsan_default_options();

/// Starts `accelnav-cli record`; under ThreadSanitizer the child gets this test's options.
void startRecord(QProcess& process, const QStringList& args)
{
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    const QString options = environment.value(QStringLiteral("TSAN_OPTIONS"));
    environment.insert(QStringLiteral("TSAN_OPTIONS"), QString::fromLatin1(__tsan_default_options())
                                                           + (options.isEmpty() ? QString() : QLatin1Char(':') + options));
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(ACCELNAV_CLI_PATH), args);
}

[[nodiscard]] FakeZstar3Stick::Settings realTimeStick()
{
    FakeZstar3Stick::Settings s;
    s.simulator = testing::shortSimulation(0);
    s.speedFactor = 1.0;
    return s;
}

} // namespace

class TestRecorder final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { acquisition::registerLiveTypes(); }

    void everySampleIsWrittenFlushedAndGapsAreMarked()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("unit.csv"));
        SessionRecorder recorder;
        QVERIFY(recorder.open(path, metadata120(), {}));
        for (int i = 0; i < 100; ++i)
            recorder.write(sampleAt(i / 120.0, i / 64.0));
        recorder.flush();
        // After a flush the rows are in the file for any reader, before close.
        QCOMPARE(io::readSession(path.toStdString()).samples.size(), std::size_t{100});

        recorder.markGap(99 / 120.0, 2.0);
        for (int i = 0; i < 50; ++i)
            recorder.write(sampleAt(2.0 + i / 120.0, -i / 64.0));
        recorder.close();
        QCOMPARE(recorder.status().samplesWritten, quint64{150});
        QCOMPARE(recorder.status().gapsMarked, quint64{1});
        QVERIFY(!recorder.status().recording);
        QVERIFY(recorder.status().error.isEmpty());

        io::SessionReader reader;
        QVERIFY(reader.open(path.toStdString()));
        std::vector<dsp::Sample> samples;
        dsp::Sample s;
        while (reader.next(s))
            samples.push_back(s);
        QVERIFY(!reader.error());
        QCOMPARE(samples.size(), std::size_t{150});
        QCOMPARE(reader.diagnostics().gapMarkers, std::int64_t{1});
        QCOMPARE(samples[100].tS, 2.0);
        QCOMPARE(samples[37].accelG, dsp::Vec3(37 / 64.0, -37 / 64.0, 1.0));
        QCOMPARE(samples[37].button, sampleAt(37 / 120.0, 0.0).button);
    }

    void interleavedBoardsAreWrittenInTimeOrder_data()
    {
        QTest::addColumn<double>("windowS");
        QTest::addColumn<bool>("allWritten");
        QTest::newRow("reorder window of 5 periods") << 5.0 / 120.0 << true;
        QTest::newRow("no window: late samples refused") << 0.0 << false;
    }

    void interleavedBoardsAreWrittenInTimeOrder()
    {
        QFETCH(double, windowS);
        QFETCH(bool, allWritten);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("boards.csv"));
        SessionRecorder recorder;
        SessionRecorder::Settings settings;
        settings.sensorColumn = true;
        settings.reorderWindowS = windowS;
        QVERIFY(recorder.open(path, metadata120(), settings));
        // As the ZSTAR3 decoder delivers two boards: a frame stamps its last sample and the
        // three before it reach back three periods, so board 1's frame (1 ms later) starts
        // before board 0's last sample.
        const double periodS = 1.0 / 120.0;
        int written = 0;
        for (int frame = 0; frame < 30; ++frame) {
            for (std::uint8_t board = 0; board < 2; ++board) {
                const double stampS = (4 * frame + 3) * periodS + board * 0.001;
                for (int k = 0; k < 4; ++k) {
                    recorder.write(sampleAt(stampS - (3 - k) * periodS, 0.25 * board, board));
                    ++written;
                }
            }
        }
        recorder.close();
        const io::SessionData data = io::readSession(path.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.hasSensorColumn);
        for (std::size_t i = 1; i < data.samples.size(); ++i)
            QVERIFY(data.samples[i].tS >= data.samples[i - 1].tS);
        if (allWritten) {
            QCOMPARE(data.samples.size(), std::size_t(written));
            QCOMPARE(recorder.samplesRefused(), quint64{0});
        } else {
            QVERIFY(recorder.samplesRefused() > 0);
            QCOMPARE(data.samples.size() + recorder.samplesRefused(), std::size_t(written));
        }
    }

    void rawBytesReplayThroughTheDecoderByteForByte()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(1);
        stick.speedFactor = 0.0;
        stick.garbageFraction = 0.05;   // the raw file keeps the garbage too
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const QString session = dir.filePath(QStringLiteral("raw.csv"));

        SourceConfig config;
        config.kind = SourceConfig::Kind::Serial;
        config.portName = QString::fromStdString(fake.linkPath());
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.startRecording(session, true);
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(fake.streamEnded(), 20000);
        QTRY_COMPARE_WITH_TIMEOUT(log.lastBlockHealth.samples, quint64{fake.sentSampleCount()}, 10000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        QCOMPARE(log.recorder.back().rawPath, dir.filePath(QStringLiteral("raw.raw")));

        QFile rawFile(log.recorder.back().rawPath);
        QVERIFY(rawFile.open(QIODevice::ReadOnly));
        const QByteArray raw = rawFile.readAll();
        io::Zstar3Decoder decoder(acquisition::SerialSource::settingsFrom(config).zstar3);
        const io::DecodedBatch decoded = decoder.feed(raw);
        QCOMPARE(decoder.diagnostics().bytesDiscarded, quint64{fake.garbageBytesSent()});

        const io::SessionData recorded = io::readSession(session.toStdString());
        QVERIFY(!recorded.error);
        QCOMPARE(decoded.samples.size(), recorded.samples.size());
        QCOMPARE(decoded.samples.size(), fake.sentSampleCount());
        for (std::size_t i = 0; i < decoded.samples.size(); ++i) {
            QVERIFY(std::abs(decoded.samples[i].tS - recorded.samples[i].tS) <= 5e-7);   // 6 decimals in the CSV
            QCOMPARE(decoded.samples[i].accelG, recorded.samples[i].accelG);
            QCOMPARE(decoded.samples[i].button, recorded.samples[i].button);
        }
    }

    void aRecordKilledWithSigkillLeavesAFileThatParsesUpToTheLastFlush()
    {
        QTemporaryDir dir;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), realTimeStick());
        QVERIFY(fake.plug());
        const QString session = dir.filePath(QStringLiteral("killed.csv"));

        QProcess record;
        startRecord(record,
                    {QStringLiteral("record"), QStringLiteral("--port"), QString::fromStdString(fake.linkPath()),
                      QStringLiteral("-o"), session});
        QVERIFY(record.waitForStarted(5000));
        QTRY_VERIFY_WITH_TIMEOUT(fake.sentSampleCount() >= 240, 15000);   // 2 s at 120 Hz
        const std::int64_t killNs = steadyNs();
        QCOMPARE(::kill(static_cast<pid_t>(record.processId()), SIGKILL), 0);
        QVERIFY(record.waitForFinished(5000));
        QCOMPARE(record.exitStatus(), QProcess::CrashExit);

        const io::SessionData data = io::readSession(session.toStdString());
        // At most the last line is cut; everything before it parses.
        if (data.error)
            QCOMPARE(data.error->kind, io::FileErrorKind::TruncatedLastLine);
        for (const io::FileWarning& w : data.warnings)
            QVERIFY2(w.kind == io::FileErrorKind::TruncatedLastLine || w.kind == io::FileErrorKind::SampleRateEstimated,
                     w.toString().c_str());
        // Every sample written to the port up to 0.5 s before the kill is in the file.
        const std::size_t mustHave = samplesWrittenBefore(fake, killNs - 500'000'000);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        QVERIFY2(data.samples.size() >= mustHave,
                 qPrintable(QStringLiteral("%1 recorded, %2 sent by kill − 0.5 s").arg(data.samples.size()).arg(mustHave)));
        QVERIFY(mustHave >= 120);
        QVERIFY(data.samples.size() <= sent.size());
        for (std::size_t i = 0; i < data.samples.size(); ++i) {
            QVERIFY(std::abs(data.samples[i].tS - sent[i].tS) <= 5e-6);
            QCOMPARE(data.samples[i].accelG, sent[i].accelG);
        }
    }

    void recordEndsCleanlyOnASignalWithNothingLost_data()
    {
        QTest::addColumn<int>("signalNumber");
        QTest::newRow("SIGINT") << int(SIGINT);
        QTest::newRow("SIGTERM") << int(SIGTERM);
    }

    void recordEndsCleanlyOnASignalWithNothingLost()
    {
        QFETCH(int, signalNumber);
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick = realTimeStick();
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const QString session = dir.filePath(QStringLiteral("interrupted.csv"));

        QProcess record;
        startRecord(record,
                    {QStringLiteral("record"), QStringLiteral("--port"), QString::fromStdString(fake.linkPath()),
                      QStringLiteral("-o"), session});
        QVERIFY(record.waitForStarted(5000));
        QTRY_VERIFY_WITH_TIMEOUT(fake.sentSampleCount() >= 200, 15000);
        QCOMPARE(::kill(static_cast<pid_t>(record.processId()), signalNumber), 0);
        QVERIFY(record.waitForFinished(10000));
        QCOMPARE(record.exitStatus(), QProcess::NormalExit);
        const QByteArray errors = record.readAllStandardError();
        QVERIFY2(record.exitCode() == 0, errors.constData());
        QVERIFY(errors.contains("interrupted"));

        // Burst off was sent and answered; every frame written before it was recorded, once.
        QCOMPARE(fake.burstStops(), 1);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        const io::SessionData data = io::readSession(session.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.warnings.empty());
        QCOMPARE(data.samples.size(), sent.size());
        for (std::size_t i = 0; i < sent.size(); ++i) {
            QVERIFY(std::abs(data.samples[i].tS - sent[i].tS) <= 5e-6);
            QCOMPARE(data.samples[i].accelG, sent[i].accelG);
            QCOMPARE(data.samples[i].button, sent[i].button);
        }

        const QList<QByteArray> lines = record.readAllStandardOutput().trimmed().split('\n');
        const QJsonObject summary = QJsonDocument::fromJson(lines.back()).object();
        QCOMPARE(summary.value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-live-summary"));
        QCOMPARE(summary.value(QStringLiteral("samples")).toInteger(), qint64(sent.size()));
        QCOMPARE(summary.value(QStringLiteral("samples_recorded")).toInteger(), qint64(sent.size()));
        QCOMPARE(summary.value(QStringLiteral("bad_frames")).toInteger(), 0);
        QCOMPARE(summary.value(QStringLiteral("dropped_samples")).toInteger(), 0);
        QCOMPARE(summary.value(QStringLiteral("reconnects")).toInteger(), 0);
    }

    void recordForADurationStopsByItself()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick = realTimeStick();
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const QString session = dir.filePath(QStringLiteral("timed.csv"));
        QProcess record;
        startRecord(record,
                    {QStringLiteral("record"), QStringLiteral("--port"), QString::fromStdString(fake.linkPath()),
                      QStringLiteral("--duration"), QStringLiteral("1"), QStringLiteral("-o"), session});
        QVERIFY(record.waitForFinished(15000));
        QCOMPARE(record.exitCode(), 0);
        const io::SessionData data = io::readSession(session.toStdString());
        QVERIFY(!data.error);
        QCOMPARE(data.samples.size(), fake.sentSampleCount());
        QVERIFY(data.samples.size() > 100);
        const std::string* port = data.metadata.find("port");
        QVERIFY(port != nullptr);
        QCOMPARE(QString::fromStdString(*port), QString::fromStdString(fake.linkPath()));
    }

    void rawPathSitsBesideTheSession()
    {
        QCOMPARE(acquisition::RawByteRecorder::rawPathFor("/data/run 1.csv"), std::string("/data/run 1.raw"));
        QCOMPARE(acquisition::RawByteRecorder::rawPathFor("/data/run"), std::string("/data/run.raw"));
        QCOMPARE(acquisition::RawByteRecorder::rawPathFor(".csv"), std::string(".csv.raw"));
    }

    void aSixAxisLineStreamIsRecordedAndReadBackEqual()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("six_axis.csv"));
        io::LineDecoder decoder;
        const io::DecodedBatch decoded = decoder.feed(QByteArray::fromStdString(sixAxisLines(400, 5)));
        QVERIFY(decoded.warnings.empty());
        QCOMPARE(decoded.samples.size(), std::size_t{400});

        io::SessionMetadata metadata = metadata120();
        metadata.sampleRateHz = 200.0;
        metadata.gyroRangeDps = 500.0;
        SessionRecorder recorder;
        QVERIFY(recorder.open(path, metadata, {}));
        for (const dsp::Sample& sample : decoded.samples)
            recorder.write(sample);
        QVERIFY(recorder.hasGyroColumns());
        recorder.close();
        QCOMPARE(recorder.status().samplesWritten, quint64{400});
        QCOMPARE(recorder.status().samplesRefused, quint64{0});
        QVERIFY(recorder.status().error.isEmpty());

        const io::SessionData data = io::readSession(path.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.hasGyro);
        QCOMPARE(data.metadata.gyroRangeDps.value_or(0.0), 500.0);
        QCOMPARE(data.samples.size(), decoded.samples.size());
        for (std::size_t i = 0; i < data.samples.size(); ++i) {
            const dsp::Sample& sent = decoded.samples[i];
            const dsp::Sample& read = data.samples[i];
            QVERIFY(read.hasGyro);
            QVERIFY(equalToSixDecimals(sent.tS, read.tS));
            for (Eigen::Index axis = 0; axis < 3; ++axis) {
                // The stream already has 6 decimals, so the file gives the stream's numbers back.
                QCOMPARE(read.accelG[axis], sent.accelG[axis]);
                QCOMPARE(read.gyroDps[axis], sent.gyroDps[axis]);
            }
            QCOMPARE(read.button, sent.button);
        }
    }

    void aSampleUnlikeTheFirstIsRefusedAndReportedNotMixed()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("mixed.csv"));
        io::LineDecoder decoder;
        // Two 6-axis lines, then a device that falls back to 4 fields, then 6-axis again.
        const io::DecodedBatch decoded =
            decoder.feed(QByteArray("0,0,0,1,1,2,3\n5,0,0,1,1,2,3,1\n10,0,0,1\n15,0,0,1,0\n20,0,0,1,4,5,6\n"));
        QCOMPARE(decoded.samples.size(), std::size_t{5});
        SessionRecorder recorder;
        QVERIFY(recorder.open(path, metadata120(), {}));
        for (const dsp::Sample& sample : decoded.samples)
            recorder.write(sample);
        recorder.close();
        QCOMPARE(recorder.status().samplesWritten, quint64{3});
        QCOMPARE(recorder.status().samplesRefused, quint64{2});
        QCOMPARE(recorder.samplesRefused(), quint64{2});
        QCOMPARE(recorder.status().firstRefusal,
                 path + QStringLiteral(": sample 3 not written: no gyroscope reading in a session with gyro columns"));
        QVERIFY(recorder.status().error.isEmpty());   // the recording itself went on

        const io::SessionData data = io::readSession(path.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.hasGyro);
        QCOMPARE(data.samples.size(), std::size_t{3});
        QCOMPARE(data.samples[2].gyroDps, dsp::Vec3(4.0, 5.0, 6.0));

        // An accelerometer-only first sample makes an accelerometer-only file, as before.
        const QString accelPath = dir.filePath(QStringLiteral("accel_first.csv"));
        SessionRecorder accelFirst;
        QVERIFY(accelFirst.open(accelPath, metadata120(), {}));
        for (std::size_t i = 2; i < decoded.samples.size(); ++i)
            accelFirst.write(decoded.samples[i]);
        accelFirst.close();
        QCOMPARE(accelFirst.status().samplesWritten, quint64{2});
        QCOMPARE(accelFirst.status().samplesRefused, quint64{1});
        const io::SessionData accel = io::readSession(accelPath.toStdString());
        QVERIFY(!accel.hasGyro);
        QCOMPARE(accel.samples.size(), std::size_t{2});
    }

    void aSixAxisPointerOnTheLineProtocolIsRecordedThroughTheWorker()
    {
        QTemporaryDir dir;
        const std::string link = testing::linkPathIn(dir, "line6");
        LinePty pty;
        QVERIFY(pty.open(link));
        const QString session = dir.filePath(QStringLiteral("line6.csv"));

        SourceConfig config;
        config.kind = SourceConfig::Kind::Serial;
        config.protocol = SourceConfig::Protocol::Line;
        config.portName = QString::fromStdString(link);
        config.sampleRateHz = 200.0;
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.startRecording(session, false);
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.saw(acquisition::LinkHealth::State::Connected), 10000);

        // The port opened mid-stream: the first line is dropped as a possible fragment.
        const std::string lines = sixAxisLines(300, 9);
        QVERIFY(pty.write("1,0,0,1,0,0,0\n" + lines));
        QTRY_COMPARE_WITH_TIMEOUT(log.lastBlockHealth.samples, quint64{300}, 10000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        QVERIFY(log.recorder.back().error.isEmpty());
        QCOMPARE(log.recorder.back().samplesWritten, quint64{300});

        io::LineDecoder decoder;
        const io::DecodedBatch expected = decoder.feed(QByteArray::fromStdString(lines));
        const io::SessionData data = io::readSession(session.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.hasGyro);
        QCOMPARE(data.samples.size(), expected.samples.size());
        for (std::size_t i = 0; i < data.samples.size(); ++i) {
            // Times relative to the first recorded line; values as the device sent them.
            QVERIFY(equalToSixDecimals(data.samples[i].tS - data.samples[0].tS, expected.samples[i].tS));
            QCOMPARE(data.samples[i].accelG, expected.samples[i].accelG);
            QCOMPARE(data.samples[i].gyroDps, expected.samples[i].gyroDps);
            QCOMPARE(data.samples[i].button, expected.samples[i].button);
        }
    }
};

QTEST_GUILESS_MAIN(TestRecorder)
#include "tst_recorder.moc"
