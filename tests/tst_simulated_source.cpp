// The simulated pointer as a live source: the simulator's samples with its own time and
// button, paced in real time or as fast as possible, strokes of the simulated length through
// the worker, its factory calibration only when none was chosen, and the default source
// when no port is configured; the 6-axis pointer with its gyro, its factory calibration (gyro
// bias and tip offset), its calibration poses and its pivot recordings.

#include "acquisition/acquisition_controller.h"
#include "acquisition/acquisition_worker.h"
#include "acquisition/serial_source.h"
#include "acquisition/simulated_source.h"
#include "acquisition_test_support.h"
#include "dsp/inertial/pivot_calibration.h"

#include <QElapsedTimer>
#include <QTest>

#include <algorithm>
#include <memory>
#include <optional>

using namespace accelnav;
using accelnav::acquisition::AcquisitionController;
using accelnav::acquisition::LinkHealth;
using accelnav::acquisition::SimulatedSource;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::ControllerLog;

namespace {

[[nodiscard]] SourceConfig simulated(int strokes, bool realTime, std::uint64_t seed)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Simulated;
    config.simulatorStrokes = strokes;
    config.simulatorRealTime = realTime;
    config.simulatorSeed = seed;
    return config;
}

[[nodiscard]] SourceConfig sixAxis(int strokes, std::uint64_t seed)
{
    SourceConfig config = simulated(strokes, false, seed);
    config.simulatorSixAxis = true;
    return config;
}

/// The first `count` samples a source gives (as fast as possible), or all of them if it ends first.
[[nodiscard]] std::vector<dsp::Sample> firstSamples(SimulatedSource& source, std::size_t count)
{
    std::vector<dsp::Sample> got;
    bool finished = false;
    QObject::connect(&source, &acquisition::SampleSource::samplesCaptured, &source,
                     [&](const std::vector<dsp::Sample>& s, acquisition::SteadyTime) { got.insert(got.end(), s.begin(), s.end()); });
    QObject::connect(&source, &acquisition::SampleSource::stateChanged, &source,
                     [&](LinkHealth::State state, const QString&) { finished = finished || state == LinkHealth::State::Finished; });
    source.start();
    static_cast<void>(QTest::qWaitFor([&] { return finished || got.size() >= count; }, 20000));
    source.stop();
    got.resize(std::min(got.size(), count));
    return got;
}

/// Per-axis median of the gyro readings.
[[nodiscard]] dsp::Vec3 medianGyroDps(const std::vector<dsp::Sample>& samples)
{
    dsp::Vec3 m = dsp::Vec3::Zero();
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> v;
        for (const dsp::Sample& s : samples)
            v.push_back(s.gyroDps[axis]);
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        m[axis] = v[v.size() / 2];
    }
    return m;
}

} // namespace

class TestSimulatedSource final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { acquisition::registerLiveTypes(); }

    void samplesAreTheSimulatorsWithItsTimeAndButton()
    {
        const SourceConfig config = simulated(2, false, 3);
        SimulatedSource source(SimulatedSource::settingsFrom(config));
        std::vector<dsp::Sample> got;
        bool finished = false;
        connect(&source, &acquisition::SampleSource::samplesCaptured, this,
                [&](const std::vector<dsp::Sample>& s, acquisition::SteadyTime) { got.insert(got.end(), s.begin(), s.end()); });
        connect(&source, &acquisition::SampleSource::stateChanged, this,
                [&](LinkHealth::State state, const QString&) { finished = finished || state == LinkHealth::State::Finished; });
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(finished, 10000);

        dsp::PointerSimulator reference(SimulatedSource::settingsFrom(config).simulator);
        std::vector<dsp::Sample> expected;
        dsp::Sample s;
        while (reference.next(s))
            expected.push_back(s);
        QCOMPARE(got.size(), expected.size());
        std::size_t pressed = 0;
        for (std::size_t i = 0; i < got.size(); ++i) {
            QCOMPARE(got[i].tS, static_cast<double>(i) / 120.0);   // simulated time, not the wall clock
            QCOMPARE(got[i].accelG, expected[i].accelG);
            QCOMPARE(got[i].button, expected[i].button);
            pressed += got[i].button ? 1 : 0;
        }
        // The button is held for each of the two strokes: about their 0.57 s each (seed Table 4.2).
        QVERIFY2(pressed > 60 && pressed < 360, qPrintable(QString::number(pressed)));
        QCOMPARE(source.sessionMetadata().sampleRateHz.value_or(0.0), 120.0);
        QCOMPARE(source.counters().samples, quint64{got.size()});
    }

    void realTimePacingNeverRunsAheadOfTheClock()
    {
        SimulatedSource source(SimulatedSource::settingsFrom(simulated(0, true, 3)));
        std::size_t count = 0;
        double lastS = 0.0;
        QElapsedTimer clock;
        connect(&source, &acquisition::SampleSource::samplesCaptured, this, [&](const std::vector<dsp::Sample>& s, acquisition::SteadyTime) {
            count += s.size();
            lastS = s.back().tS;
            // Sample k is out no earlier than k/120 s after the start.
            QVERIFY(lastS <= static_cast<double>(clock.nsecsElapsed()) * 1e-9 + 1e-3);
        });
        clock.start();
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(count >= 36, 10000);   // 0.3 s
        source.stop();
        const double elapsedS = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
        QVERIFY2(static_cast<double>(count) <= elapsedS * 120.0 + 2.0,
                 qPrintable(QStringLiteral("%1 samples in %2 s").arg(count).arg(elapsedS)));
    }

    void strokesThroughTheWorkerHaveTheSimulatedLength()
    {
        const SourceConfig config = simulated(4, false, 17);
        dsp::PointerSimulator reference(SimulatedSource::settingsFrom(config).simulator);
        AcquisitionController controller;
        ControllerLog log;
        log.attach(controller, this);
        controller.setCalibration(reference.device().trueCalibration());
        controller.start(config);
        QTRY_VERIFY_WITH_TIMEOUT(log.stopped, 20000);

        dsp::Sample s;
        while (reference.next(s)) {
        }
        const std::vector<dsp::GroundTruthStroke>& truth = reference.strokes();
        QCOMPARE(log.strokes.size(), truth.size());
        for (std::size_t i = 0; i < truth.size(); ++i) {
            const double errorCm = log.strokes[i].distanceCm() - truth[i].lengthCm;
            // The improved preset with the true calibration: within 0.5 cm of 3 cm (docs/simulator.md §2).
            QVERIFY2(std::abs(errorCm) < 0.5, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(i).arg(errorCm)));
            // Along nav y as simulated (direction 90°): the y component dominates.
            QVERIFY(std::abs(log.strokes[i].displacementM.y()) > 3.0 * std::abs(log.strokes[i].displacementM.x()));
        }
        ACCELNAV_COMPARE_STATE(log.state(), LinkHealth::State::Finished);
        QCOMPARE(log.health.front().sourceName, QStringLiteral("simulated pointer"));
    }

    void itsFactoryCalibrationAppliesOnlyWhenNoneWasChosen()
    {
        // The console and accelnav-cli live both ask factoryCalibrationFor (docs/architecture.md §4.1).
        const SourceConfig config = simulated(0, true, 7);
        const std::optional<dsp::Calibration> factory = SimulatedSource::factoryCalibrationFor(config, dsp::Calibration{});
        QVERIFY(factory.has_value());
        // The exact inverse of the device errors the simulator draws for this seed.
        const dsp::Calibration truth = dsp::PointerSimulator(SimulatedSource::settingsFrom(config).simulator).device().trueCalibration();
        QCOMPARE(int(factory->model), int(truth.model));
        QVERIFY(factory->model != dsp::CalibrationModel::Identity);
        QVERIFY((factory->biasG - truth.biasG).norm() == 0.0);
        QVERIFY((factory->scale - truth.scale).norm() == 0.0);
        QVERIFY((factory->matrix - truth.matrix).norm() == 0.0);
        QCOMPARE(factory->device, std::string(SimulatedSource::deviceName()));
        // Another seed is another device.
        const auto other = SimulatedSource::factoryCalibrationFor(simulated(0, true, 8), dsp::Calibration{});
        QVERIFY(other && (other->biasG - factory->biasG).norm() > 1e-6);

        // A calibration the user chose wins; a real pointer or a replay never gets it.
        QVERIFY(!SimulatedSource::factoryCalibrationFor(config, dsp::Calibration::fromSeedTable41()));
        SourceConfig serial;
        serial.kind = SourceConfig::Kind::Serial;
        serial.portName = QStringLiteral("/dev/ttyUSB0");
        QVERIFY(!SimulatedSource::factoryCalibrationFor(serial, dsp::Calibration{}));
        SourceConfig replay;
        replay.kind = SourceConfig::Kind::Replay;
        QVERIFY(!SimulatedSource::factoryCalibrationFor(replay, dsp::Calibration{}));
    }

    void theSixAxisPointerGivesTheImuSimulatorsSamplesAtFileResolution()
    {
        const SourceConfig config = sixAxis(2, 5);
        const SimulatedSource::Settings settings = SimulatedSource::settingsFrom(config);
        SimulatedSource source(settings);
        const std::vector<dsp::Sample> got = firstSamples(source, 1u << 20);

        dsp::ImuPointerSimulator reference(settings.imu);
        std::vector<dsp::Sample> expected;
        dsp::Sample s;
        while (reference.next(s))
            expected.push_back(s);
        QCOMPARE(got.size(), expected.size());
        QCOMPARE(reference.strokes().size(), std::size_t{2});
        double largestG = 0.0;
        double largestDps = 0.0;
        std::size_t pressed = 0;
        for (std::size_t i = 0; i < got.size(); ++i) {
            // 200 Hz (its own rate, not SourceConfig's 120 Hz), the time exact at 6 decimals.
            QCOMPARE(got[i].tS, static_cast<double>(i) / 200.0);
            QVERIFY(got[i].hasGyro);
            QCOMPARE(got[i].button, expected[i].button);
            largestG = std::max(largestG, (got[i].accelG - expected[i].accelG).cwiseAbs().maxCoeff());
            largestDps = std::max(largestDps, (got[i].gyroDps - expected[i].gyroDps).cwiseAbs().maxCoeff());
            pressed += got[i].button ? 1 : 0;
        }
        // Rounded to the session file's 6 decimals: within half of 1e-6, and not left exact.
        QVERIFY2(largestG <= 0.5e-6 + 1e-12, qPrintable(QString::number(largestG)));
        QVERIFY2(largestDps <= 0.5e-6 + 1e-12, qPrintable(QString::number(largestDps)));
        QVERIFY(largestG > 0.0 && largestDps > 0.0);
        QVERIFY(pressed > 0);
        // Its gyro turns it: the largest rate is that of a turn (up to 180° in 1–2 s), not noise.
        double largestRateDps = 0.0;
        for (const dsp::Sample& g : got)
            largestRateDps = std::max(largestRateDps, g.gyroDps.norm());
        QVERIFY2(largestRateDps > 20.0, qPrintable(QString::number(largestRateDps)));

        const io::SessionMetadata m = source.sessionMetadata();
        QCOMPARE(m.sampleRateHz.value_or(0.0), 200.0);
        QCOMPARE(m.gyroRangeDps.value_or(0.0), 2000.0);
        QCOMPARE(m.rangeG.value_or(0.0), 4.0);
        QCOMPARE(m.device, std::string(SimulatedSource::sixAxisDeviceName()));
        const std::string* seed = m.find("simulator_seed");
        QVERIFY(seed != nullptr);
        QCOMPARE(*seed, std::string("5"));
        QCOMPARE(source.nominalRateHz(), 200.0);
        // A rate set on purpose is kept.
        SourceConfig fast = config;
        fast.sampleRateHz = 400.0;
        QCOMPARE(SimulatedSource::settingsFrom(fast).imu.base.sampleRateHz, 400.0);
    }

    void theSixAxisFactoryCalibrationHasItsGyroBiasAndTipOffset()
    {
        const SourceConfig config = sixAxis(0, 9);
        const std::optional<dsp::Calibration> factory = SimulatedSource::factoryCalibrationFor(config, dsp::Calibration{});
        QVERIFY(factory.has_value());
        const dsp::ImuPointerSimulator truth(SimulatedSource::settingsFrom(config).imu);
        const dsp::Calibration accel = truth.device().trueCalibration();
        QVERIFY((factory->biasG - accel.biasG).norm() == 0.0);
        QVERIFY((factory->matrix - accel.matrix).norm() == 0.0);
        QVERIFY(factory->gyroBiasDps && (*factory->gyroBiasDps - truth.gyro().biasDps).norm() == 0.0);
        QVERIFY(factory->tipOffsetCm && (*factory->tipOffsetCm - truth.tipOffsetCm()).norm() == 0.0);
        // 8–15 cm from the sensor (docs/simulator.md §5).
        QVERIFY(factory->tipOffsetCm->norm() >= 8.0 && factory->tipOffsetCm->norm() <= 15.0);
        QCOMPARE(factory->device, std::string(SimulatedSource::sixAxisDeviceName()));
        QCOMPARE(factory->rangeG, 4.0);
        QCOMPARE(factory->resolutionMode, std::string("16-bit"));
        // The accelerometer-only pointer of the same seed has neither.
        const auto accelOnly = SimulatedSource::factoryCalibrationFor(simulated(0, true, 9), dsp::Calibration{});
        QVERIFY(accelOnly && !accelOnly->gyroBiasDps && !accelOnly->tipOffsetCm);
    }

    void theSixAxisPosesAlsoGiveTheGyroBias()
    {
        SourceConfig config = sixAxis(0, 4);
        config.simulatorPoseHoldS = 6.0;
        const SimulatedSource::Settings settings = SimulatedSource::settingsFrom(config);
        SimulatedSource source(settings);
        // Two rounds of 14 poses (6 s still, 1.5 s turning each) and the start of a third.
        const std::vector<dsp::Sample> got = firstSamples(source, 2 * 15 * 8 * 200);
        QCOMPARE(got.size(), std::size_t{2 * 15 * 8 * 200});
        for (std::size_t i = 1; i < got.size(); ++i) {
            QVERIFY(got[i].hasGyro);
            // Time runs on across the rounds: one period (1e-6 s of file resolution) per sample.
            QVERIFY2(std::abs(got[i].tS - got[i - 1].tS - 0.005) <= 1.01e-6, qPrintable(QString::number(got[i].tS)));
        }
        // Still 80 % of the time: the median reading is the gyro's turn-on bias (noise 0.07 deg/s,
        // one count 0.061 deg/s, walk 0.003 deg/s/√s).
        const dsp::Vec3 biasDps = dsp::ImuPointerSimulator(settings.imu).gyro().biasDps;
        const double errorDps = (medianGyroDps(got) - biasDps).cwiseAbs().maxCoeff();
        QVERIFY2(errorDps < 0.1, qPrintable(QString::number(errorDps)));
        QVERIFY(biasDps.cwiseAbs().maxCoeff() > 0.2);   // a bias large enough that the check means something
    }

    void theSixAxisPivotRecordingsGiveItsTipOffset_data()
    {
        QTest::addColumn<bool>("scaleErrors");
        QTest::addColumn<double>("toleranceMm");
        // Measured over five rounds of seed 6: 1.4–6.3 mm with the gyro's ±1 % scale and ±0.2 %
        // cross-axis errors (the factory calibration knows only its bias: a 1 % scale error on a
        // 30° sweep tilts the gravity the fit subtracts by 0.3°), 0.4–1.0 mm without them.
        QTest::newRow("gyro with scale errors") << true << 8.0;
        QTest::newRow("gyro without scale errors") << false << 2.0;
    }

    void theSixAxisPivotRecordingsGiveItsTipOffset()
    {
        QFETCH(bool, scaleErrors);
        QFETCH(double, toleranceMm);
        SourceConfig config = sixAxis(0, 6);
        config.simulatorPivoting = true;
        SimulatedSource::Settings settings = SimulatedSource::settingsFrom(config);
        if (!scaleErrors) {
            settings.imu.gyro.scaleErrorMax = 0.0;
            settings.imu.gyro.crossAxisMax = 0.0;
        }
        SimulatedSource source(settings);
        // Each round: 2 s still, 15 s of sweeps, 2 s still, at 200 Hz; five of them.
        constexpr std::size_t kRound = 3800;
        const std::vector<dsp::Sample> got = firstSamples(source, 5 * kRound);
        QCOMPARE(got.size(), 5 * kRound);
        QCOMPARE(got[kRound].tS, 19.0);   // the second round goes on one period after the first ended
        const dsp::Calibration factory = SimulatedSource::factoryCalibration(settings);
        for (std::size_t r = 0; r < 5; ++r) {
            const std::vector<dsp::Sample> round(got.begin() + static_cast<std::ptrdiff_t>(r * kRound),
                                                 got.begin() + static_cast<std::ptrdiff_t>((r + 1) * kRound));
            QVERIFY(std::all_of(round.begin(), round.end(), [](const dsp::Sample& s) { return s.hasGyro && !s.button; }));
            const dsp::PivotCalibrationResult fit = dsp::fitPivotCalibration(round, factory);
            QVERIFY2(fit.accepted, fit.reasons.empty() ? "" : fit.reasons.front().message.c_str());
            const double errorMm = 10.0 * (fit.tipOffsetCm - *factory.tipOffsetCm).norm();
            QVERIFY2(errorMm < toleranceMm, qPrintable(QStringLiteral("round %1: %2 mm").arg(r).arg(errorMm)));
        }
    }

    void theAccelerometerOnlyPointerPivotsWithoutAGyro()
    {
        // The same motion with no gyro to read it: the pivot step can show why it refuses it.
        SourceConfig config = simulated(0, false, 6);
        config.simulatorPivoting = true;
        SimulatedSource source(SimulatedSource::settingsFrom(config));
        const std::vector<dsp::Sample> got = firstSamples(source, 120 * 19);
        QCOMPARE(got.size(), std::size_t{120 * 19});
        QVERIFY(std::none_of(got.begin(), got.end(), [](const dsp::Sample& s) { return s.hasGyro; }));
        const dsp::PivotCalibrationResult fit = dsp::fitPivotCalibration(got, dsp::Calibration{});
        QVERIFY(!fit.accepted);
        QVERIFY(fit.refusedFor(dsp::FindingCode::PivotNoGyro));
    }

    void theSimulatedPointerIsTheDefaultWithoutAPort()
    {
        SourceConfig config;
        config.kind = SourceConfig::Kind::Serial;   // but no port configured
        std::unique_ptr<acquisition::SampleSource> source(acquisition::AcquisitionWorker::createSource(config, nullptr));
        QVERIFY(qobject_cast<SimulatedSource*>(source.get()) != nullptr);
        QVERIFY(qobject_cast<acquisition::SerialSource*>(source.get()) == nullptr);
        QCOMPARE(SourceConfig{}.kind, SourceConfig::Kind::Simulated);

        config.portName = QStringLiteral("/dev/ttyUSB0");
        std::unique_ptr<acquisition::SampleSource> serial(acquisition::AcquisitionWorker::createSource(config, nullptr));
        QVERIFY(qobject_cast<acquisition::SerialSource*>(serial.get()) != nullptr);
        QCOMPARE(serial->name(), QStringLiteral("/dev/ttyUSB0"));
    }
};

QTEST_GUILESS_MAIN(TestSimulatedSource)
#include "tst_simulated_source.moc"
