// The console as a new user first meets it: no settings, no calibration, the simulated
// pointer. Its strokes read their simulated length (the pointer comes with its device's
// factory calibration, and says so), with no calibration warning; a real port gets no
// such calibration; and the calibration wizard completes on the simulated pointer, which
// holds the poses for it, with a result that is accepted and matches the device.

#include "acquisition/simulated_source.h"
#include "dsp/simulator.h"
#include "ui/app_settings.h"
#include "ui/calibration/calibration_pivot_page.h"
#include "ui/calibration/pivot_capture.h"
#include "ui/calibration/calibration_result_page.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/live/calibration_status.h"
#include "ui/live/main_window.h"
#include "ui/widgets/stroke_table_model.h"
#include "console_test_support.h"

#include <QStandardPaths>
#include <QTest>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

using namespace accelnav;
using accelnav::acquisition::SimulatedSource;
using accelnav::acquisition::SourceConfig;
using accelnav::ui::CalibrationWizard;
using accelnav::ui::MainWindow;
using accelnav::ui::StrokeTableModel;

namespace {

constexpr double kStrokeToleranceCm = 0.15;   // the acceptance bound of a first run
constexpr int kStrokes = 5;

/// The strokes the simulated pointer of `config` draws, up to stroke `lastIndex`.
std::vector<dsp::GroundTruthStroke> simulatedTruth(const SourceConfig& config, int lastIndex)
{
    dsp::PointerSimulator simulator(SimulatedSource::settingsFrom(config).simulator);
    dsp::Sample s;
    while (static_cast<int>(simulator.strokes().size()) <= lastIndex + 1 && simulator.next(s)) {
    }
    return simulator.strokes();
}

/// The first start: the source the settings give, as fast as it can run (the same
/// samples as in real time, sooner).
SourceConfig firstStartSource(const ui::AppSettings& settings)
{
    SourceConfig config = settings.sourceConfig();
    config.simulatorRealTime = false;
    return config;
}

} // namespace

class TestFirstRun final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void firstStartReadsTrueLengthsWithoutACalibrationWarning()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        QVERIFY(settings.calibrationPath().isEmpty());
        MainWindow window(settings);
        window.show();
        const SourceConfig config = firstStartSource(settings);
        QCOMPARE(int(config.kind), int(SourceConfig::Kind::Simulated));
        window.connectSource(config);

        // The calibration bar says where the calibration comes from, and warns of nothing.
        const ui::CalibrationStatus& status = *window.calibrationStatus();
        QCOMPARE(int(status.origin()), int(ui::CalibrationOrigin::SimulatedFactory));
        QVERIFY2(status.warningText().isEmpty(), qPrintable(status.warningText()));
        QVERIFY2(status.summaryText().contains(QStringLiteral("factory calibration of the simulated pointer")),
                 qPrintable(status.summaryText()));
        QCOMPARE(int(window.activeCalibration().model), int(dsp::CalibrationModel::Full));
        QVERIFY(settings.calibrationPath().isEmpty());   // nothing the user chose is remembered

        QTRY_VERIFY_WITH_TIMEOUT(window.strokesFinished() >= kStrokes, 30000);
        window.disconnectSource();
        // The first strokes, each measured whole (stopping ends the stroke in progress early).
        const StrokeTableModel& model = *window.strokeModel();
        QVERIFY(model.rowCount() >= kStrokes);
        const std::vector<dsp::GroundTruthStroke> truth = simulatedTruth(config, model.row(kStrokes - 1).index);
        for (int r = 0; r < kStrokes; ++r) {
            const int index = model.row(r).index;
            QVERIFY(index >= 0 && index < static_cast<int>(truth.size()));
            const double distanceCm = model.data(model.index(r, StrokeTableModel::Distance), StrokeTableModel::kValueRole).toDouble();
            const double trueCm = truth[static_cast<std::size_t>(index)].lengthCm;
            QVERIFY2(std::abs(distanceCm - trueCm) <= kStrokeToleranceCm,
                     qPrintable(QStringLiteral("stroke %1: %2 cm, simulated %3 cm").arg(index).arg(distanceCm).arg(trueCm)));
        }
        QVERIFY2(status.warningText().isEmpty(), qPrintable(status.warningText()));
    }

    void aRealPortStillNeedsARealCalibration()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.connectSource(firstStartSource(settings));
        QCOMPARE(int(window.calibrationStatus()->origin()), int(ui::CalibrationOrigin::SimulatedFactory));
        SourceConfig serial;
        serial.kind = SourceConfig::Kind::Serial;
        serial.portName = QStringLiteral("/dev/accelnav-no-such-port");
        window.connectSource(serial);
        QCOMPARE(int(window.activeCalibration().model), int(dsp::CalibrationModel::Identity));
        QVERIFY2(window.calibrationStatus()->warningText().contains(QStringLiteral("No calibration")),
                 qPrintable(window.calibrationStatus()->warningText()));
        window.disconnectSource();
    }

    void wizardCompletesOnTheSimulatedPointer_data()
    {
        QTest::addColumn<int>("model");
        QTest::addColumn<double>("biasToleranceG");
        QTest::addColumn<double>("gainTolerance");
        // Six-position: the cross-axis coupling (≤ 0.03) is not in the model, so the bias
        // and scale are the device's within a few mg (seed eq. 2.5, as tst_calibration_wizard).
        QTest::newRow("six-position") << int(dsp::CalibrationModel::SixPosition) << 2e-3 << 2e-3;
        // Full: the whole sensor matrix, from 14 poses with 1° of tremor and 64 counts/g;
        // |a| within 3 mg of 1 g in any orientation.
        QTest::newRow("full") << int(dsp::CalibrationModel::Full) << 2e-3 << 3e-3;
    }

    void wizardCompletesOnTheSimulatedPointer()
    {
        QFETCH(int, model);
        QFETCH(double, biasToleranceG);
        QFETCH(double, gainTolerance);
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        settings.setWizardModel(static_cast<dsp::CalibrationModel>(model));
        MainWindow window(settings);
        window.show();
        const SourceConfig config = firstStartSource(settings);
        window.connectSource(config);
        CalibrationWizard* wizard = window.openCalibrationWizard();
        QVERIFY(wizard != nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(window.linkHealth().message.contains(QStringLiteral("holding calibration poses")), 5000);
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::PosesPageId));
        QTRY_VERIFY_WITH_TIMEOUT(wizard->posesComplete(), 60000);
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::ResultPageId));
        QVERIFY2(wizard->fit().verdict.accepted, qPrintable(wizard->resultPage()->verdictText()));

        // The fit is the simulated device's own calibration, within the model's reach.
        const dsp::DeviceErrors device = dsp::PointerSimulator(SimulatedSource::settingsFrom(config).simulator).device();
        const dsp::Calibration& fitted = wizard->fit().calibration;
        const double biasError = (fitted.biasG - device.biasG).cwiseAbs().maxCoeff();
        QVERIFY2(biasError < biasToleranceG, qPrintable(QStringLiteral("bias off by %1 g").arg(biasError)));
        if (model == int(dsp::CalibrationModel::SixPosition)) {
            for (int a = 0; a < 3; ++a)
                QVERIFY2(std::abs(fitted.scale[a] - device.sensorMatrix(a, a)) < gainTolerance,
                         qPrintable(QStringLiteral("axis %1: scale %2, device %3").arg(a).arg(fitted.scale[a]).arg(device.sensorMatrix(a, a))));
        } else {
            // Gravity fixes the matrix only up to a rotation, so the check is what it
            // promises: any orientation of the device reads 1 g.
            double worstG = 0.0;
            for (const dsp::Vec3& f : {dsp::Vec3(1, 0, 0), dsp::Vec3(0, -1, 0), dsp::Vec3(0, 0, 1), dsp::Vec3(1, 1, 1).normalized(),
                                       dsp::Vec3(-1, 2, 0.5).normalized(), dsp::Vec3(0.3, -0.2, -1).normalized()})
                worstG = std::max(worstG, std::abs(fitted.apply(device.sensorMatrix * f + device.biasG).norm() - 1.0));
            QVERIFY2(worstG < gainTolerance, qPrintable(QStringLiteral("|a| off 1 g by %1 g").arg(worstG)));
        }

        // Saved and made active: the user's calibration replaces the factory one.
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::CheckPageId));
        QCOMPARE(int(window.calibrationStatus()->origin()), int(ui::CalibrationOrigin::File));
        QVERIFY(!settings.calibrationPath().isEmpty());
        wizard->accept();
        // With the wizard closed the simulated pointer makes strokes again.
        QTRY_VERIFY_WITH_TIMEOUT(window.linkHealth().message == QStringLiteral("simulated pointer (seed 1)"), 5000);
        window.disconnectSource();
    }

    void wizardCompletesOnTheSimulatedSixAxisPointerPivotIncluded()
    {
        // The console's own simulated 6-axis pointer: the wizard takes the full model (the pivot
        // needs it), the poses give the gyro bias, the pointer pivots while the pivot page is
        // shown, and the tip offset is the simulated device's within 2 mm.
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.show();
        SourceConfig config;
        config.simulatorSixAxis = true;
        config.simulatorRealTime = false;
        window.connectSource(config);
        CalibrationWizard* wizard = window.openCalibrationWizard();
        QVERIFY(wizard != nullptr);
        QCOMPARE(int(wizard->model()), int(dsp::CalibrationModel::Full));
        wizard->next();
        QTRY_VERIFY_WITH_TIMEOUT(wizard->posesComplete(), 60000);
        wizard->next();
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::ResultPageId));
        QVERIFY2(wizard->fit().verdict.accepted, qPrintable(wizard->resultPage()->verdictText()));
        QVERIFY(wizard->fit().calibration.gyroBiasDps.has_value());
        wizard->next();   // saved; the pivot step
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::PivotPageId));
        QTRY_VERIFY_WITH_TIMEOUT(window.linkHealth().message.contains(QStringLiteral("pivoting about its tip")), 5000);
        // Fast, the pose rounds still in flight reach the page before the pivoting pointer's first
        // sample (its time starts at 0 again, and the page starts over): its own recording is awaited.
        const auto pivotState = [&] {
            const ui::PivotCapture& capture = wizard->pivotCapture();
            double largestStepS = 0.0;
            for (std::size_t k = 1; k < capture.recording().size(); ++k)
                largestStepS = std::max(largestStepS, capture.recording()[k].tS - capture.recording()[k - 1].tS);
            const dsp::Vec3 bias = capture.calibration().gyroBiasDps.value_or(dsp::Vec3::Zero());
            return QStringLiteral("largest step %1 s, gyro bias %2 %3 %4; ").arg(largestStepS).arg(bias.x()).arg(bias.y()).arg(bias.z())
                + QStringLiteral("recording %1 samples from %2 s to %3 s%4, turning %5 s, result %6, source: %7")
                .arg(capture.recording().size())
                .arg(capture.recording().empty() ? -1.0 : capture.recording().front().tS)
                .arg(capture.recording().empty() ? -1.0 : capture.recording().back().tS)
                .arg(capture.full() ? QStringLiteral(" (full)") : QString())
                .arg(QStringLiteral("%1 (last turning %2 s, ended %3, fitted %4)").arg(capture.turningS()).arg(capture.lastTurningS())
                         .arg(capture.sweepEnded()).arg(wizard->pivotPage()->fittedSamples()))
                .arg(wizard->pivotPage()->result().has_value() ? QStringLiteral("yes") : QStringLiteral("no"), window.linkHealth().message);
        };
        QTRY_VERIFY2_WITH_TIMEOUT(wizard->pivotPage()->result().has_value() && !wizard->pivotCapture().recording().empty()
                                      && wizard->pivotCapture().recording().front().tS < 0.1,
                                  qPrintable(pivotState()), 60000);
        const auto& result = *wizard->pivotPage()->result();
        QVERIFY2(result.accepted, qPrintable(wizard->pivotPage()->findingsText()));
        const dsp::Calibration factory = SimulatedSource::factoryCalibration(SimulatedSource::settingsFrom(config));
        QVERIFY(factory.tipOffsetCm.has_value());
        const double errorMm = 10.0 * (result.tipOffsetCm - *factory.tipOffsetCm).norm();
        qInfo("tip offset %.3f %.3f %.3f cm, the device's %.3f %.3f %.3f cm: %.2f mm off", result.tipOffsetCm.x(),
              result.tipOffsetCm.y(), result.tipOffsetCm.z(), factory.tipOffsetCm->x(), factory.tipOffsetCm->y(),
              factory.tipOffsetCm->z(), errorMm);
        QVERIFY2(errorMm < 2.0, qPrintable(QStringLiteral("tip off by %1 mm (residual %2 mm, %3 samples fitted; %4)")
                                               .arg(errorMm).arg(result.residualMm).arg(result.samplesUsed).arg(pivotState())));
        const double biasErrorDps = (*wizard->fit().calibration.gyroBiasDps - *factory.gyroBiasDps).cwiseAbs().maxCoeff();
        QVERIFY2(biasErrorDps < 0.15, qPrintable(QString::number(biasErrorDps)));

        wizard->next();   // the tip saved with the calibration, which is active
        QCOMPARE(wizard->currentId(), int(CalibrationWizard::CheckPageId));
        QVERIFY(window.activeCalibration().tipOffsetCm.has_value());
        QVERIFY(((*window.activeCalibration().tipOffsetCm - result.tipOffsetCm).cwiseAbs().maxCoeff()) < 1e-9);
        QVERIFY(window.calibrationStatus()->summaryText().contains(QStringLiteral("tip ")));
        wizard->accept();
        window.disconnectSource();
    }
};

QTEST_MAIN(TestFirstRun)
#include "tst_first_run.moc"
