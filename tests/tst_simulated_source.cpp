// The simulated pointer as a live source: the simulator's samples with its own time and
// button, paced in real time or as fast as possible, strokes of the simulated length through
// the worker, its factory calibration only when none was chosen, and the default source
// when no port is configured.

#include "acquisition/acquisition_controller.h"
#include "acquisition/acquisition_worker.h"
#include "acquisition/serial_source.h"
#include "acquisition/simulated_source.h"
#include "acquisition_test_support.h"

#include <QElapsedTimer>
#include <QTest>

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
