// The acquisition worker on its thread, through AcquisitionController: strokes from the
// stand-in ZSTAR3 stick against the simulator's ground truth, blocks, the stale watchdog,
// unplug/replug with the recording going on, unwritable recording targets, and stopping
// in the middle of a stroke.

#include "acquisition/acquisition_controller.h"
#include "acquisition/acquisition_worker.h"
#include "acquisition/live_navigation.h"
#include "acquisition/live_pipeline.h"
#include "acquisition/serial_source.h"
#include "acquisition/simulated_source.h"
#include "acquisition_test_support.h"
#include "fake_zstar3_stick.h"
#include "dsp/inertial/imu_pipeline.h"
#include "dsp/simulator_imu.h"
#include "io/session_reader.h"
#include "io/session_writer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <memory>

using namespace accelnav;
using accelnav::acquisition::AcquisitionController;
using accelnav::acquisition::AcquisitionWorker;
using accelnav::acquisition::LinkHealth;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::ControllerLog;
using accelnav::testing::FakeZstar3Stick;

namespace {

[[nodiscard]] SourceConfig serialConfig(const std::string& path)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Serial;
    config.portName = QString::fromStdString(path);
    config.reconnectIntervalMs = 200;
    return config;
}

[[nodiscard]] SourceConfig simulatedConfig(int strokes, bool realTime, std::uint64_t seed = 5)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Simulated;
    config.simulatorStrokes = strokes;
    config.simulatorRealTime = realTime;
    config.simulatorSeed = seed;
    return config;
}

/// The simulator SimulatedSource runs for a config, for its device and ground truth.
[[nodiscard]] dsp::PointerSimulator simulatorFor(const SourceConfig& config)
{
    return dsp::PointerSimulator(acquisition::SimulatedSource::settingsFrom(config).simulator);
}

/// How many samples the simulated source makes for a config, from its own simulator.
[[nodiscard]] std::size_t samplesOf(const SourceConfig& config)
{
    dsp::PointerSimulator simulator = simulatorFor(config);
    std::size_t count = 0;
    dsp::Sample s;
    while (simulator.next(s))
        ++count;
    return count;
}

/// A simulated 6-axis pointer session (docs/simulator.md §5) as a file; its tip offset.
[[nodiscard]] dsp::Vec3 writeSixAxisSession(const std::string& path, int strokes)
{
    dsp::ImuPointerSettings settings;
    settings.base.seed = 23;
    settings.base.strokes = strokes;
    dsp::ImuPointerSimulator simulator(settings);
    io::SessionWriter::Settings w;
    w.gyroColumns = io::SessionWriter::GyroColumns::Present;
    io::SessionWriter writer(w);
    io::SessionMetadata metadata;
    metadata.sampleRateHz = settings.base.sampleRateHz;
    if (writer.open(path, metadata))
        return dsp::Vec3::Zero();
    dsp::Sample sample;
    while (simulator.next(sample))
        static_cast<void>(writer.write(sample));
    static_cast<void>(writer.close());
    return simulator.tipOffsetCm();
}

/// What ImuPipeline gives offline for samples, with references set before the first; the
/// filter's tip at the end in finalTipM.
[[nodiscard]] std::vector<dsp::inertial::ImuStroke> imuStrokesOf(const std::vector<dsp::Sample>& samples,
                                                                 const dsp::Calibration& calibration,
                                                                 const std::vector<double>& referencesS,
                                                                 dsp::Vec3* finalTipM = nullptr)
{
    dsp::inertial::ImuPipeline pipeline(acquisition::LivePipeline::imuSettings({}), calibration, true);
    for (const double tS : referencesS)
        pipeline.setReference(tS);
    std::vector<dsp::inertial::ImuStroke> out;
    for (const dsp::Sample& s : samples)
        for (dsp::inertial::ImuStroke& done : pipeline.push(s))
            out.push_back(std::move(done));
    for (dsp::inertial::ImuStroke& done : pipeline.finish())
        out.push_back(std::move(done));
    if (finalTipM)
        *finalTipM = pipeline.filter().tipPositionM(pipeline.tipOffsetBodyM());
    return out;
}

} // namespace

class TestAcquisitionWorker final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { acquisition::registerLiveTypes(); }

    void strokesFromTheStickMatchGroundTruthAndTheDirectPipeline()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(3);
        stick.speedFactor = 8.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const dsp::Calibration calibration = fake.device().trueCalibration();

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.setCalibration(calibration);
        controller.start(serialConfig(fake.linkPath()));
        QTRY_VERIFY_WITH_TIMEOUT(fake.streamEnded(), 20000);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        QTRY_COMPARE_WITH_TIMEOUT(log.lastBlockHealth.samples, quint64{sent.size()}, 10000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);

        // The last stroke's rest is cut by the end of the stream: stop() closes it.
        const std::vector<dsp::GroundTruthStroke> truth = fake.groundTruth();
        QCOMPARE(truth.size(), std::size_t{3});
        QCOMPARE(log.strokes.size(), truth.size());
        for (std::size_t i = 0; i < truth.size(); ++i) {
            // The improved preset on the seed's simulated experiment with the device's true
            // calibration: within 0.5 cm of the 3 cm strokes (docs/simulator.md §2 counts < 1 cm as good).
            const double errorCm = log.strokes[i].distanceCm() - truth[i].lengthCm;
            QVERIFY2(std::abs(errorCm) < 0.5, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(i).arg(errorCm)));
            QVERIFY(log.strokes[i].startS < truth[i].motionEndS && log.strokes[i].endS > truth[i].motionStartS);
        }
        // The same samples through StrokePipeline directly: the worker adds nothing and loses
        // nothing (the decoded times differ from the simulator's by the 4 µs counter step).
        const std::vector<dsp::StrokeResult> direct =
            testing::strokesOf(sent, dsp::presetSettings(dsp::Preset::Improved), calibration);
        QCOMPARE(direct.size(), log.strokes.size());
        for (std::size_t i = 0; i < direct.size(); ++i)
            QVERIFY2(std::abs(direct[i].distanceCm() - log.strokes[i].distanceCm()) < 1e-3,
                     qPrintable(QStringLiteral("%1 vs %2").arg(direct[i].distanceCm()).arg(log.strokes[i].distanceCm())));
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Stopped);
        QCOMPARE(log.health.back().badFrames, quint64{0});
        QCOMPARE(log.health.back().droppedSamples, quint64{0});
        QCOMPARE(fake.burstStops(), 1);
    }

    void aStrokeReleasedJustBeforeTheDataStopsIsFinishedWithoutAStop_data()
    {
        QTest::addColumn<bool>("unplug");
        QTest::addColumn<double>("restAfterS");
        QTest::addColumn<bool>("shortRest");
        // The stream ends 0.5 s after the last motion: the worker's 1 s window never fills.
        QTest::newRow("stream stops (stale)") << false << 0.5 << false;
        QTest::newRow("link drops") << true << 0.5 << false;
        // 50 ms after the motion: too short to measure the tilt after, and said so.
        QTest::newRow("stream stops, short rest") << false << 0.05 << true;
    }

    void aStrokeReleasedJustBeforeTheDataStopsIsFinishedWithoutAStop()
    {
        QFETCH(bool, unplug);
        QFETCH(double, restAfterS);
        QFETCH(bool, shortRest);
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(2, 23);
        stick.simulator.restAfterS = restAfterS;
        stick.simulator.restJitterS = 0.0;
        stick.simulator.lagMaxS = 0.02;           // the button is released within 20 ms of the motion's end
        stick.simulator.releaseLagMeanS = 0.01;
        stick.simulator.releaseLagSdS = 0.0;
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const dsp::Calibration calibration = fake.device().trueCalibration();

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.setCalibration(calibration);
        SourceConfig config = serialConfig(fake.linkPath());
        if (unplug)
            config.staleAfterS = 0.0;   // only the drop may finish it
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(fake.streamEnded(), 20000);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        QTRY_COMPARE_WITH_TIMEOUT(log.lastBlockHealth.samples, quint64{sent.size()}, 10000);
        if (unplug)
            fake.unplug();

        // No stop(): the last stroke comes because the data stopped.
        QTRY_COMPARE_WITH_TIMEOUT(log.strokes.size(), std::size_t{2}, 10000);
        QVERIFY(!log.stopped);
        // What `process` on the recording would say: the same samples, finished at their end.
        const std::vector<dsp::StrokeResult> direct =
            testing::strokesOf(sent, dsp::presetSettings(dsp::Preset::Improved), calibration);
        QCOMPARE(direct.size(), std::size_t{2});
        for (std::size_t i = 0; i < direct.size(); ++i) {
            QVERIFY2(std::abs(direct[i].distanceCm() - log.strokes[i].distanceCm()) < 1e-3,
                     qPrintable(QStringLiteral("%1 vs %2").arg(direct[i].distanceCm()).arg(log.strokes[i].distanceCm())));
            QCOMPARE(dsp::joinedCodes(log.strokes[i].warnings, ","), dsp::joinedCodes(direct[i].warnings, ","));
        }
        const bool truncated = dsp::hasFinding(log.strokes.back().warnings, dsp::FindingCode::Truncated);
        QCOMPARE(truncated, shortRest);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        QCOMPARE(log.strokes.size(), std::size_t{2});   // and not again at the stop
    }

    void blocksCarryEverySampleAndTheProvisionalStroke()
    {
        AcquisitionWorker::Settings settings;
        settings.maxBlockSamples = 1'000'000;
        ControllerLog log;
        // In real time, so that blocks go out while the stroke is in progress.
        const SourceConfig config = simulatedConfig(1, true);
        runToTheEnd(settings, config, log);
        QCOMPARE(log.blockSamples, samplesOf(config));
        QCOMPARE(log.strokes.size(), std::size_t{1});
        QVERIFY(log.blocksInStroke > 0);
        QVERIFY(log.blocksWithTrajectory > 0);
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Finished);
        QVERIFY(!log.health.back().sourceFailed);
    }

    void aFastSourceOverrunningABlockLosesNoSample()
    {
        // As fast as possible with blocks of at most 64 samples: a full block goes out at once,
        // so every sample reaches the blocks (the wizard's poses and pivot sweep read them).
        AcquisitionWorker::Settings settings;
        settings.maxBlockSamples = 64;
        ControllerLog log;
        const SourceConfig config = simulatedConfig(2, false);
        runToTheEnd(settings, config, log);
        const std::size_t expected = samplesOf(config);
        QCOMPARE(log.blockSamples, expected);
        QVERIFY(log.blocks >= expected / 64);
        QCOMPARE(log.strokes.size(), std::size_t{2});
    }

    void pipelineSettingsWithoutAFilterDesignAreRefusedAndReported_data()
    {
        QTest::addColumn<int>("order");
        QTest::addColumn<double>("cutoffHz");
        QTest::addColumn<QString>("reason");
        QTest::newRow("odd order") << 21 << 10.0 << QStringLiteral("FIR order must be even");
        QTest::newRow("negative cut-off") << 20 << -1.0 << QStringLiteral("FIR cut-off must lie between 0");
    }

    void pipelineSettingsWithoutAFilterDesignAreRefusedAndReported()
    {
        // Before the start and while running: said through the link health, never thrown out
        // of the worker's slot, and the strokes go on with the settings in use.
        QFETCH(int, order);
        QFETCH(double, cutoffHz);
        QFETCH(QString, reason);
        dsp::PipelineSettings refused = dsp::presetSettings(dsp::Preset::Improved);
        refused.lowPass.order = order;
        refused.lowPass.cutoffHz = cutoffHz;
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        const SourceConfig config = simulatedConfig(2, false);
        controller.setCalibration(simulatorFor(config).device().trueCalibration());
        controller.setPipelineSettings(refused);
        controller.start(config);
        controller.setPipelineSettings(refused);
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 20000);

        // The message stays in the health until something else is said, so the periodic health
        // may repeat it: count the times it is newly said (the start clears it in between).
        std::size_t reports = 0;
        QString previous;
        for (const LinkHealth& h : log.health) {
            reports += h.message != previous && h.message.startsWith(QStringLiteral("pipeline settings refused"))
                       && h.message.contains(reason);
            previous = h.message;
        }
        QCOMPARE(reports, std::size_t{2});
        dsp::PointerSimulator run = simulatorFor(config);
        dsp::Sample sample;
        while (run.next(sample)) {
        }
        const std::vector<dsp::GroundTruthStroke>& truth = run.strokes();
        QCOMPARE(log.strokes.size(), std::size_t{2});
        QCOMPARE(truth.size(), log.strokes.size());
        for (std::size_t i = 0; i < truth.size(); ++i) {
            // As strokesFromTheStick…: the improved preset, within 0.5 cm of the simulated length.
            const double errorCm = log.strokes[i].distanceCm() - truth[i].lengthCm;
            QVERIFY2(std::abs(errorCm) < 0.5, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(i).arg(errorCm)));
        }
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Finished);
    }

    void aSixAxisReplayRunsTheImuPipelineAndItsReference()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("six_axis.csv")).toStdString();
        dsp::Calibration calibration;
        calibration.tipOffsetCm = writeSixAxisSession(path, 4);
        QVERIFY(calibration.tipOffsetCm->norm() > 7.9);
        const std::vector<dsp::Sample> samples = io::readSession(path).samples;
        const std::vector<dsp::inertial::ImuStroke> unreferenced = imuStrokesOf(samples, calibration, {});
        QCOMPARE(unreferenced.size(), std::size_t{4});
        // "Set reference" in the rest after the second stroke: the filter's frame starts again there.
        const double referenceS = unreferenced[1].stroke.endS + 0.2;
        dsp::Vec3 finalTipM = dsp::Vec3::Zero();
        const std::vector<dsp::inertial::ImuStroke> expected = imuStrokesOf(samples, calibration, {referenceS}, &finalTipM);
        QCOMPARE(expected[2].chained.number, 1);

        AcquisitionController controller;
        acquisition::LiveNavigation navigation;
        ControllerLog log;
        log.attach(controller, this);
        std::vector<acquisition::LiveStroke> strokes;
        std::vector<acquisition::TipPose> strokeEndPoses;
        std::size_t blocksWithFilterPose = 0;
        connect(&controller, &AcquisitionController::strokeFinished, this,
                [&](const acquisition::LiveStroke& s) { strokes.push_back(s); });
        connect(&controller, &AcquisitionController::strokeFinished, &navigation, &acquisition::LiveNavigation::addStroke);
        connect(&controller, &AcquisitionController::blockReady, &navigation, &acquisition::LiveNavigation::addBlock);
        connect(&controller, &AcquisitionController::blockReady, this,
                [&](const acquisition::LiveBlock& b) { blocksWithFilterPose += b.filterPose ? 1 : 0; });
        connect(&navigation, &acquisition::LiveNavigation::strokeChained, this,
                [&](const dsp::StrokeResult&, const dsp::ChainedStroke&, const acquisition::TipPose& pose) {
                    strokeEndPoses.push_back(pose);
                });
        SourceConfig config;
        config.kind = SourceConfig::Kind::Replay;
        config.replayPath = QString::fromStdString(path);
        config.replayRealTime = false;
        controller.setCalibration(calibration);
        controller.start(config);
        controller.markReference(referenceS);   // queued after start, so before the first sample
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 30000);

        // The same pipeline on the same samples: the same strokes and places, to the last bit.
        QCOMPARE(strokes.size(), expected.size());
        for (std::size_t i = 0; i < strokes.size(); ++i) {
            const dsp::inertial::ImuStroke& e = expected[i];
            QVERIFY(strokes[i].chained);
            QVERIFY(strokes[i].orientationEnd);
            QCOMPARE(strokes[i].displacementM, e.stroke.displacementM);
            QCOMPARE(strokes[i].chained->positionM, e.chained.positionM);
            QCOMPARE(strokes[i].chained->positionSigmaM, e.chained.positionSigmaM);
            QCOMPARE(strokes[i].chained->number, e.chained.number);
            QVERIFY(strokes[i].orientationEnd->isApprox(*e.stroke.orientationEnd, 1e-15));
            // The live pose at the stroke's end is the filter's place and orientation, not a chain of displacements.
            QCOMPARE(strokeEndPoses[i].positionM, e.chained.positionM);
            QCOMPARE(strokeEndPoses[i].strokesSinceReference, e.chained.number);
            QVERIFY(strokeEndPoses[i].orientation && strokeEndPoses[i].orientation->isApprox(*e.stroke.orientationEnd, 1e-15));
        }
        QVERIFY2(blocksWithFilterPose >= 1, qPrintable(QString::number(blocksWithFilterPose)));
        // At the end the pose is the filter's tip after the last rest's updates, not the last stroke's end.
        QVERIFY(navigation.pose().orientation);
        QCOMPARE(navigation.pose().positionM, finalTipM);
    }

    void theLivePipelineChoosesByTheFirstSampleAndShowsTheFilterBetweenStrokes()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("six_axis.csv")).toStdString();
        dsp::Calibration calibration;
        calibration.tipOffsetCm = writeSixAxisSession(path, 3);
        const std::vector<dsp::Sample> samples = io::readSession(path).samples;

        acquisition::LivePipeline pipeline(dsp::presetSettings(dsp::Preset::Improved, 200.0), calibration, {});
        QVERIFY(pipeline.kind() == acquisition::LivePipeline::Kind::Undecided);
        QVERIFY(!pipeline.filterPose());
        std::size_t samplesInStroke = 0;
        std::vector<acquisition::LiveStroke> strokes;
        for (const dsp::Sample& s : samples) {
            for (acquisition::LiveStroke& done : pipeline.push(s)) {
                // At the rest that ended it, the filter's tip is the stroke's place.
                const std::optional<acquisition::FilterPose> pose = pipeline.filterPose();
                QVERIFY(pose && done.chained);
                QVERIFY((pose->tipPositionM - done.chained->positionM).norm() < 1e-12);
                QVERIFY((pose->tipPositionSigmaM - done.chained->positionSigmaM).norm() < 1e-12);
                QVERIFY(std::abs(pose->distanceSigmaM - done.chained->distanceSigmaM) < 1e-12);
                QVERIFY(pose->qBodyToNav.isApprox(*done.orientationEnd, 1e-15));
                QVERIFY(!pose->inStroke);
                strokes.push_back(std::move(done));
            }
            samplesInStroke += pipeline.filterPose() && pipeline.filterPose()->inStroke ? 1 : 0;
            QCOMPARE(pipeline.inStroke(), pipeline.filterPose() && pipeline.filterPose()->inStroke);
            QVERIFY(!pipeline.provisional());   // the filter pose stands for the stroke in progress
        }
        QVERIFY(pipeline.kind() == acquisition::LivePipeline::Kind::Imu);
        QCOMPARE(strokes.size(), std::size_t{3});
        // The strokes' motions at 200 Hz: the filter was inside one for each motion's samples.
        double motionS = 0.0;
        for (const acquisition::LiveStroke& s : strokes)
            motionS += s.endS - s.startS;
        QVERIFY2(std::abs(static_cast<double>(samplesInStroke) / 200.0 - motionS) < 0.1,
                 qPrintable(QStringLiteral("%1 samples in stroke, %2 s of motion").arg(samplesInStroke).arg(motionS)));

        // Without a gyro the same pipeline is the accelerometer's, exactly as before.
        acquisition::LivePipeline accelerometer(dsp::presetSettings(dsp::Preset::Improved, 200.0), calibration, {});
        dsp::Sample withoutGyro = samples.front();
        withoutGyro.hasGyro = false;
        static_cast<void>(accelerometer.push(withoutGyro));
        QVERIFY(accelerometer.kind() == acquisition::LivePipeline::Kind::Accelerometer);
        QVERIFY(!accelerometer.filterPose());
    }

    void aSixAxisReplayRunsTheThesisPresetOnItsAccelerationsWhenAsked()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath(QStringLiteral("six_axis.csv")).toStdString();
        static_cast<void>(writeSixAxisSession(path, 2));
        const dsp::PipelineSettings thesis = dsp::presetSettings(dsp::Preset::Thesis, 200.0);
        const std::vector<dsp::StrokeResult> expected = testing::strokesOf(io::readSession(path).samples, thesis, {});
        QVERIFY(!expected.empty());

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        std::vector<acquisition::LiveStroke> strokes;
        std::size_t blocksWithFilterPose = 0;
        connect(&controller, &AcquisitionController::strokeFinished, this,
                [&](const acquisition::LiveStroke& s) { strokes.push_back(s); });
        connect(&controller, &AcquisitionController::blockReady, this,
                [&](const acquisition::LiveBlock& b) { blocksWithFilterPose += b.filterPose ? 1 : 0; });
        SourceConfig config;
        config.kind = SourceConfig::Kind::Replay;
        config.replayPath = QString::fromStdString(path);
        config.replayRealTime = false;
        controller.setPipelineSettings(thesis);
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 30000);
        QCOMPARE(strokes.size(), expected.size());
        for (std::size_t i = 0; i < strokes.size(); ++i) {
            QVERIFY(!strokes[i].chained);
            QVERIFY(!strokes[i].orientationEnd);
            QCOMPARE(strokes[i].displacementM, expected[i].displacementM);
        }
        QCOMPARE(blocksWithFilterPose, std::size_t{0});
    }

    void blocksNeverComeFasterThanFiftyHertz()
    {
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        QElapsedTimer clock;
        clock.start();
        controller.start(simulatedConfig(0, true));
        QTRY_VERIFY_WITH_TIMEOUT(log.blockSamples >= 60, 10000);
        QTest::qWait(300);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        // Blocks are at least minBlockInterval (20 ms) apart by construction, at 120 Hz
        // samples arriving every 10 ms tick: never a signal per sample.
        const auto bound = static_cast<std::size_t>(clock.elapsed() / 20 + 2);
        QVERIFY2(log.blocks <= bound, qPrintable(QStringLiteral("%1 blocks in %2 ms").arg(log.blocks).arg(clock.elapsed())));
        QVERIFY(log.blocks < log.blockSamples);
    }

    void aStalledStickTurnsStaleAndStopsWithoutHanging()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 2.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        SourceConfig config = serialConfig(fake.linkPath());
        config.staleAfterS = 0.3;
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.lastBlockHealth.samples >= 40, 10000);
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Connected);

        fake.setStalled(true);
        QTRY_VERIFY_WITH_TIMEOUT(log.state() == LinkHealth::State::Stale, 5000);
        QVERIFY(log.health.back().lastSampleAgeS > 0.3);
        QVERIFY(log.health.back().message.contains(QStringLiteral("no data")));
        // Empty blocks keep coming with the growing age of the last sample.
        const std::size_t emptyBefore = log.emptyBlocks;
        QTRY_VERIFY_WITH_TIMEOUT(log.emptyBlocks >= emptyBefore + 3, 5000);

        fake.setStalled(false);
        QTRY_VERIFY_WITH_TIMEOUT(log.state() == LinkHealth::State::Connected, 5000);

        // A stick that stops answering altogether: stop() waits only for its bounded timeout.
        fake.setStalled(true);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Stopped);
    }

    void unplugAndReplugRecordIntoTheSameSessionWithAGapMarker()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 2.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const QString session = dir.filePath(QStringLiteral("session.csv"));

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.startRecording(session);
        controller.start(serialConfig(fake.linkPath()));
        QTRY_VERIFY_WITH_TIMEOUT(log.lastBlockHealth.samples >= 60, 10000);

        fake.unplug();
        QTRY_VERIFY_WITH_TIMEOUT(log.state() == LinkHealth::State::Disconnected, 5000);
        const quint64 before = log.health.back().samples;
        QTest::qWait(300);   // the link stays down over a few retries
        QVERIFY(fake.plug());
        const long disconnectedAt = log.indexOf(LinkHealth::State::Disconnected);
        QTRY_VERIFY_WITH_TIMEOUT(log.indexOf(LinkHealth::State::Connected, static_cast<std::size_t>(disconnectedAt)) > 0, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(log.lastBlockHealth.samples >= before + 60, 10000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);

        QCOMPARE(log.health.back().reconnects, 1);
        QVERIFY(!log.recorder.empty());
        QCOMPARE(log.recorder.back().gapsMarked, quint64{1});
        QVERIFY(log.recorder.back().error.isEmpty());

        io::SessionReader reader;
        QVERIFY(reader.open(session.toStdString()));
        std::vector<dsp::Sample> samples;
        dsp::Sample s;
        while (reader.next(s))
            samples.push_back(s);
        QVERIFY2(!reader.error(), reader.error() ? reader.error()->toString().c_str() : "");
        QCOMPARE(reader.diagnostics().gapMarkers, std::int64_t{1});
        QCOMPARE(quint64{samples.size()}, log.health.back().samples);
        QCOMPARE(quint64{samples.size()}, log.recorder.back().samplesWritten);
        QCOMPARE(samples.size(), fake.sentSampleCount());
        // One time line through the gap: later than the wall time the link was down.
        double largestStepS = 0.0;
        for (std::size_t i = 1; i < samples.size(); ++i) {
            QVERIFY(samples[i].tS > samples[i - 1].tS);
            largestStepS = std::max(largestStepS, samples[i].tS - samples[i - 1].tS);
        }
        QVERIFY2(largestStepS >= 0.3, qPrintable(QString::number(largestStepS)));
        QCOMPARE(reader.metadata().device, std::string("ZSTAR3 MMA7456L"));
        QCOMPARE(reader.sampleRateHz(), 120.0);
    }

    void anUnwritableRecordingTargetIsReportedAndAcquisitionGoesOn_data()
    {
        QTest::addColumn<QString>("target");
        QTest::addColumn<QString>("reason");
        QTest::newRow("disk full (/dev/full)") << QStringLiteral("/dev/full") << QStringLiteral("No space left");
        QTest::newRow("missing directory") << QStringLiteral("@/missing/dir/session.csv") << QStringLiteral("No such file");
        QTest::newRow("a directory") << QStringLiteral("@") << QStringLiteral("Is a directory");
        if (::geteuid() != 0)   // root writes anywhere
            QTest::newRow("read-only directory") << QStringLiteral("@/readonly/session.csv") << QStringLiteral("Permission denied");
    }

    void anUnwritableRecordingTargetIsReportedAndAcquisitionGoesOn()
    {
        QFETCH(QString, target);
        QFETCH(QString, reason);
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("readonly")));
        QVERIFY(::chmod(qPrintable(dir.filePath(QStringLiteral("readonly"))), 0500) == 0);
        target.replace(QLatin1Char('@'), dir.path());

        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        const SourceConfig config = simulatedConfig(0, false);
        controller.startRecording(target);
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(!log.recorder.empty() && !log.recorder.back().error.isEmpty(), 10000);
        const QString error = log.recorder.back().error;
        QVERIFY2(error.contains(target), qPrintable(error));
        QVERIFY2(error.contains(reason), qPrintable(error));
        // Acquisition goes on: samples keep coming and strokes are still found.
        const std::size_t samplesAtError = log.blockSamples;
        QTRY_VERIFY_WITH_TIMEOUT(log.blockSamples > samplesAtError + 1000 && log.strokes.size() >= 2, 20000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);
        QVERIFY(!log.recorder.back().recording);
        QVERIFY(!log.recorder.back().error.isEmpty());
        ::chmod(qPrintable(dir.filePath(QStringLiteral("readonly"))), 0700);
    }

    void stoppingDuringAStrokeClosesItAndTheRecording()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("cut.csv"));
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        const SourceConfig config = simulatedConfig(0, true, 9);
        controller.setCalibration(simulatorFor(config).device().trueCalibration());
        controller.startRecording(session);
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.blocksInStroke > 0, 10000);
        controller.stop();
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 5000);

        // The stroke in progress is closed as a truncated stroke, as `process` would at the end of the file.
        QCOMPARE(log.strokes.size(), std::size_t{1});
        QVERIFY(dsp::hasFinding(log.strokes.front().warnings, dsp::FindingCode::Truncated));
        QVERIFY(!log.recorder.back().recording);
        const io::SessionData data = io::readSession(session.toStdString());
        QVERIFY(!data.error);
        QCOMPARE(quint64{data.samples.size()}, log.recorder.back().samplesWritten);
        QCOMPARE(data.samples.size(), log.blockSamples);
        // The recorded file gives the same truncated stroke.
        const std::vector<dsp::StrokeResult> replayed =
            testing::strokesOf(data.samples, dsp::presetSettings(dsp::Preset::Improved), simulatorFor(config).device().trueCalibration());
        QCOMPARE(replayed.size(), std::size_t{1});
        QVERIFY(std::abs(replayed.front().distanceCm() - log.strokes.front().distanceCm()) < 1e-3);
    }

    void destroyingARunningControllerStopsItsThread()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("destroyed.csv"));
        auto controller = std::make_unique<AcquisitionController>();
        ControllerLog log;
        log.attach(*controller, this);
        controller->startRecording(session);
        controller->start(simulatedConfig(0, true));
        QTRY_VERIFY_WITH_TIMEOUT(log.blockSamples > 20, 10000);
        controller.reset();   // stop, quit, bounded wait, delete: the file is closed
        const io::SessionData data = io::readSession(session.toStdString());
        QVERIFY(!data.error);
        QVERIFY(data.samples.size() >= log.blockSamples);
    }

private:
    /// Runs a simulated source to its end through a controller with these worker settings.
    void runToTheEnd(const AcquisitionWorker::Settings& settings, const SourceConfig& config, ControllerLog& log)
    {
        AcquisitionController controller(settings);
        log.attach(controller, this);
        controller.setCalibration(simulatorFor(config).device().trueCalibration());
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 20000);
    }
};

QTEST_GUILESS_MAIN(TestAcquisitionWorker)
#include "tst_acquisition_worker.moc"
