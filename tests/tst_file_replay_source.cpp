// File replay through the worker: as fast as possible it gives exactly the strokes of
// StrokePipeline run on the file; at recorded speed it follows the time stamps; a bad row
// or a missing file ends the replay with the file's name and line.

#include "acquisition/acquisition_controller.h"
#include "acquisition/file_replay_source.h"
#include "acquisition_test_support.h"
#include "dsp/simulator.h"
#include "io/session_reader.h"
#include "io/session_writer.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

using namespace accelnav;
using accelnav::acquisition::AcquisitionController;
using accelnav::acquisition::FileReplaySource;
using accelnav::acquisition::LinkHealth;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::ControllerLog;

namespace {

/// Writes a simulated session of `strokes` strokes; returns the simulator's device calibration.
[[nodiscard]] dsp::Calibration writeSimulatedSession(const std::string& path, int strokes, std::uint64_t seed)
{
    dsp::PointerSimulator simulator(testing::shortSimulation(strokes, seed));
    io::SessionWriter writer;
    io::SessionMetadata metadata;
    metadata.sampleRateHz = 120.0;
    metadata.device = "accelnav simulated pointer";
    metadata.rangeG = 2.0;
    if (writer.open(path, metadata))
        return {};
    dsp::Sample s;
    while (simulator.next(s))
        static_cast<void>(writer.write(s));
    static_cast<void>(writer.close());
    return simulator.device().trueCalibration();
}

[[nodiscard]] SourceConfig replayConfig(const QString& path, bool realTime)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Replay;
    config.replayPath = path;
    config.replayRealTime = realTime;
    return config;
}

} // namespace

class TestFileReplaySource final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { acquisition::registerLiveTypes(); }

    void fastReplayGivesExactlyTheStrokesOfThePipelineOnTheFile_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::newRow("improved") << QStringLiteral("improved");
        QTest::newRow("thesis") << QStringLiteral("thesis");
    }

    void fastReplayGivesExactlyTheStrokesOfThePipelineOnTheFile()
    {
        QFETCH(QString, preset);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("session.csv"));
        const dsp::Calibration calibration = writeSimulatedSession(path.toStdString(), 5, 21);
        dsp::Preset kind = dsp::Preset::Improved;
        QVERIFY(dsp::parsePreset(preset.toStdString(), kind));
        const dsp::PipelineSettings settings = dsp::presetSettings(kind);

        const io::SessionData data = io::readSession(path.toStdString());
        QVERIFY(!data.error);
        const std::vector<dsp::StrokeResult> direct = testing::strokesOf(data.samples, settings, calibration);
        QCOMPARE(direct.size(), std::size_t{5});

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.setCalibration(calibration);
        controller.setPipelineSettings(settings);
        controller.start(replayConfig(path, false));
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 20000);

        QCOMPARE(log.strokes.size(), direct.size());
        for (std::size_t i = 0; i < direct.size(); ++i) {
            // Bit for bit: the same samples through the same pipeline in the same order.
            QCOMPARE(log.strokes[i].index, direct[i].index);
            QCOMPARE(log.strokes[i].startS, direct[i].startS);
            QCOMPARE(log.strokes[i].endS, direct[i].endS);
            QCOMPARE(log.strokes[i].displacementM, direct[i].displacementM);
            QCOMPARE(log.strokes[i].uncertaintyCm, direct[i].uncertaintyCm);
            QCOMPARE(dsp::joinedCodes(log.strokes[i].warnings, ","), dsp::joinedCodes(direct[i].warnings, ","));
        }
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Finished);
        QVERIFY(!log.health.back().sourceFailed);
        QCOMPARE(log.health.back().samples, quint64{data.samples.size()});
        QCOMPARE(log.health.back().droppedSamples, quint64{0});
    }

    void realTimeReplayFollowsTheTimeStamps()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("short.csv"));
        {
            io::SessionWriter writer;
            io::SessionMetadata metadata;
            metadata.sampleRateHz = 120.0;
            QVERIFY(!writer.open(path.toStdString(), metadata));
            for (int i = 0; i < 60; ++i) {
                dsp::Sample s;
                s.tS = 3.0 + i / 120.0;   // the pacing origin is the first sample, not t = 0
                s.accelG = dsp::Vec3(0.0, 0.0, 1.0);
                QVERIFY(!writer.write(s));
            }
            QVERIFY(!writer.close());
        }
        Stopwatch clock;
        FileReplaySource::Settings settings;
        settings.path = path;
        settings.pacing.realTime = true;
        FileReplaySource source(settings);
        std::vector<std::pair<double, qint64>> arrivals;
        bool finished = false;
        connect(&source, &acquisition::SampleSource::samplesCaptured, this,
                [&](const std::vector<dsp::Sample>& samples, acquisition::SteadyTime) {
                    for (const dsp::Sample& s : samples)
                        arrivals.emplace_back(s.tS, clock.elapsedNs());
                });
        connect(&source, &acquisition::SampleSource::stateChanged, this,
                [&](LinkHealth::State state, const QString&) { finished = finished || state == LinkHealth::State::Finished; });
        clock.start();
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(finished, 10000);
        QCOMPARE(arrivals.size(), std::size_t{60});
        QCOMPARE(source.nominalRateHz(), 120.0);
        // Never ahead of the recording's clock: sample k leaves no earlier than k/120 s after the first.
        for (const auto& [tS, atNs] : arrivals)
            QVERIFY2(static_cast<double>(atNs) * 1e-9 >= tS - 3.0 - 1e-3,
                     qPrintable(QStringLiteral("%1 s sample at %2 s").arg(tS - 3.0).arg(static_cast<double>(atNs) * 1e-9)));
    }

    void aBadRowEndsTheReplayNamingFileAndLine()
    {
        const QString path = QStringLiteral(ACCELNAV_TEST_FIXTURES "/sessions/decreasing_time.csv");
        io::SessionReader probe;
        QVERIFY(probe.open(path.toStdString()));
        dsp::Sample s;
        std::size_t good = 0;
        while (probe.next(s))
            ++good;
        QVERIFY(probe.error());

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.start(replayConfig(path, false));
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 10000);
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Finished);
        QVERIFY(log.health.back().sourceFailed);
        QCOMPARE(log.health.back().message, QString::fromStdString(probe.error()->toString()));
        QCOMPARE(log.blockSamples, good);
    }

    void aMissingFileIsReported()
    {
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.start(replayConfig(QStringLiteral("/nonexistent/accelnav/session.csv"), true));
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 10000);
        QVERIFY(log.health.back().sourceFailed);
        QVERIFY(log.health.back().message.contains(QStringLiteral("/nonexistent/accelnav/session.csv")));
        QCOMPARE(log.blockSamples, std::size_t{0});
    }

private:
    /// Steady elapsed time for the pacing check.
    struct Stopwatch {
        QElapsedTimer timer;
        void start() { timer.start(); }
        [[nodiscard]] qint64 elapsedNs() const { return timer.nsecsElapsed(); }
    };
};

QTEST_GUILESS_MAIN(TestFileReplaySource)
#include "tst_file_replay_source.moc"
