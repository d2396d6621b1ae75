// The calibration wizard driven through its pages with simulated poses: it completes and
// saves a calibration the core accepts, the live check reads 1 g, a moving pose is
// refused with its reason, and on the same recording it fits the same calibration as
// `accelnav-cli calibrate` (bias, scale, matrix within stated tolerances). With a 6-axis
// pointer the still poses give the gyro bias and the pivot step fits the tip offset, or
// refuses a pivot about one axis with its reason.

#include "dsp/calibration_fit.h"
#include "dsp/inertial/pivot_calibration.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "dsp/simulator_scenarios.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"
#include "ui/calibration/calibration_check_page.h"
#include "ui/calibration/calibration_intro_page.h"
#include "ui/calibration/calibration_pivot_page.h"
#include "ui/calibration/calibration_poses_page.h"
#include "ui/calibration/calibration_result_page.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/pivot_coverage.h"
#include "ui/calibration/raw_sample_feed.h"
#include "ui/live/calibration_status.h"
#include "console_test_support.h"
#include "pivot_test_recording.h"

#include <QAbstractButton>
#include <QFile>
#include <QLocale>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>

using namespace accelnav;
using accelnav::ui::CalibrationWizard;

namespace {

/// Hands samples over in blocks of five, as the console's 24 Hz blocks would.
void publish(ui::RawSampleFeed& feed, const std::vector<dsp::Sample>& samples)
{
    for (std::size_t k = 0; k < samples.size(); k += 5) {
        const auto end = samples.begin() + static_cast<std::ptrdiff_t>(std::min(samples.size(), k + 5));
        feed.publish(std::vector<dsp::Sample>(samples.begin() + static_cast<std::ptrdiff_t>(k), end));
    }
}

/// Writes samples as an accelnav session (docs/formats.md §2) for the command line.
bool writeSession(const QString& path, const std::vector<dsp::Sample>& samples)
{
    std::FILE* f = std::fopen(path.toLocal8Bit().constData(), "w");
    if (f == nullptr)
        return false;
    std::fprintf(f, "# accelnav-session: 1\n# sample_rate_hz: 120\n# device: test device\n# range_g: 2\nt_s,ax_g,ay_g,az_g\n");
    for (const dsp::Sample& s : samples)
        std::fprintf(f, "%.6f,%.6f,%.6f,%.6f\n", s.tS, s.accelG.x(), s.accelG.y(), s.accelG.z());
    return std::fclose(f) == 0;
}

/// One simulated 6-axis pointer: its calibration and pivot recordings (docs/simulator.md §5).
struct SixAxisPointer {
    dsp::ImuPointerSettings settings;
    dsp::ImuPointerSimulator simulator;
    dsp::CalibrationRecording calibration;
    std::vector<dsp::Sample> pivot;

    explicit SixAxisPointer(std::uint64_t seed)
        : settings(withSeed(seed))
        , simulator(settings)
        , calibration(dsp::simulateImuCalibrationSession(
              simulator.device(), simulator.gyro(), settings.gyro,
              dsp::imuCalibrationRecordingSettings(settings, dsp::CalibrationModel::Full)))
        , pivot(dsp::simulatePivotRecording(simulator.device(), simulator.gyro(), settings.gyro, simulator.tipOffsetCm(),
                                            dsp::imuPivotRecordingSettings(settings)))
    {
    }
    static dsp::ImuPointerSettings withSeed(std::uint64_t seed)
    {
        dsp::ImuPointerSettings s;
        s.base.seed = seed;
        return s;
    }
};

/// Takes the wizard through the poses of a 6-axis calibration recording to the pivot page.
bool reachPivotPage(CalibrationWizard& wizard, ui::RawSampleFeed& feed, const std::vector<dsp::Sample>& poses)
{
    wizard.show();
    wizard.next();
    publish(feed, poses);
    if (!wizard.posesComplete())
        return false;
    wizard.next();
    if (wizard.currentId() != CalibrationWizard::ResultPageId || !wizard.fit().verdict.accepted || !wizard.hasGyro())
        return false;
    wizard.next();   // saves the calibration
    return wizard.currentId() == CalibrationWizard::PivotPageId;
}

/// The wizard's options for a 6-axis pointer: the full model, as the console chooses it (the
/// six-position model leaves the accelerometer's cross-axis coupling, which biases the tip).
ui::CalibrationWizardOptions sixAxisOptions(const QTemporaryDir& dir)
{
    ui::CalibrationWizardOptions options;
    options.savePath = dir.filePath(QStringLiteral("calibration.json"));
    options.model = dsp::CalibrationModel::Full;
    return options;
}

/// The wizard's tip after its poses and pivot step on one simulated 6-axis device, mm from the device's.
double wizardTipErrorMm(const SixAxisPointer& pointer)
{
    QTemporaryDir dir;
    ui::RawSampleFeed feed;
    CalibrationWizard wizard(feed, sixAxisOptions(dir));
    if (!reachPivotPage(wizard, feed, pointer.calibration.samples))
        return std::numeric_limits<double>::infinity();
    publish(feed, pointer.pivot);
    const auto& result = wizard.pivotPage()->result();
    if (!result || !result->accepted)
        return std::numeric_limits<double>::infinity();
    return 10.0 * (result->tipOffsetCm - pointer.simulator.tipOffsetCm()).norm();
}

} // namespace

class TestCalibrationWizard final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void completesOnSimulatedPosesAndTheCoreAcceptsIt()
    {
        QTemporaryDir dir;
        ui::RawSampleFeed feed;
        ui::CalibrationWizardOptions options;
        options.deviceName = QStringLiteral("accelnav simulated pointer");
        options.savePath = dir.filePath(QStringLiteral("calibration.json"));
        CalibrationWizard wizard(feed, options);
        wizard.show();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::IntroPageId));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::PosesPageId));
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());

        const dsp::DeviceErrors device = test::randomTestDevice(21);
        dsp::CalibrationRecordingSettings rs;
        rs.seed = 21;
        publish(feed, dsp::simulateCalibrationRecording(device, rs));
        QVERIFY(wizard.posesComplete());
        QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());

        QSignalSpy saved(&wizard, &CalibrationWizard::calibrationSaved);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::ResultPageId));
        QVERIFY(wizard.fit().verdict.accepted);
        QVERIFY(wizard.resultPage()->verdictText().contains(QStringLiteral("Accepted")));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        QCOMPARE(saved.count(), 1);
        QCOMPARE(saved.at(0).at(2).toBool(), true);   // made active

        // The file is one the core reads and would apply.
        dsp::Calibration read;
        const auto failure = io::readCalibration(options.savePath.toStdString(), read);
        QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
        QCOMPARE(int(read.model), int(dsp::CalibrationModel::SixPosition));
        QCOMPARE(read.device, std::string("accelnav simulated pointer"));
        QCOMPARE(read.poses.size(), std::size_t(6));
        QVERIFY((read.biasG - wizard.fit().calibration.biasG).cwiseAbs().maxCoeff() < 1e-9);
        // Seed eq. 2.5: the bias is the device's within its cross-axis coupling (≤ 0.03 g
        // of the other axes' 1 g cancels between the + and − poses) and the quantiser.
        QVERIFY2((read.biasG - device.biasG).cwiseAbs().maxCoeff() < 2e-3,
                 qPrintable(QString::number((read.biasG - device.biasG).cwiseAbs().maxCoeff())));
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::abs(read.scale[a] - device.sensorMatrix(a, a)) < 2e-3);

        // The live check: a new recording of the same device reads 1 g in every pose.
        dsp::CalibrationRecordingSettings again;
        again.seed = 22;
        publish(feed, dsp::simulateCalibrationRecording(device, again));
        const auto& checks = wizard.checkPage()->checks();
        QCOMPARE(checks.size(), std::size_t(6));
        for (const auto& c : checks)
            QVERIFY2(std::abs(c.magnitudeG - 1.0) * 1000.0 < ui::CalibrationCheckPage::kToleranceMg,
                     qPrintable(QStringLiteral("%1: %2 g").arg(QString::fromStdString(c.orientation)).arg(c.magnitudeG, 0, 'f', 5)));
        wizard.accept();
    }

    void refusesAMovingPose()
    {
        ui::RawSampleFeed feed;
        CalibrationWizard wizard(feed, {});
        wizard.show();
        wizard.next();
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        // z+ held by a shaking hand for 4 s: ±4° at 3 Hz.
        signal.add(samples, 4.0, [](double t) {
            return test::tilted(dsp::Vec3::UnitZ(), dsp::Vec3::UnitX(), 4.0 * std::sin(2.0 * 3.14159265358979 * 3.0 * t));
        });
        publish(feed, samples);
        QVERIFY(!wizard.capture().hasPose("z+"));
        const QStringList messages = wizard.posesPage()->messages();
        QCOMPARE(messages.size(), 1);
        QVERIFY2(messages.front().contains(QStringLiteral("z+ refused")) && messages.front().contains(QStringLiteral("moving")),
                 qPrintable(messages.front()));
        QVERIFY(!wizard.posesComplete());
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        // A duplicate is refused too, once the pose was taken.
        samples.clear();
        signal.hold(samples, dsp::Vec3::UnitZ(), 3.0);
        signal.turn(samples, dsp::Vec3::UnitZ(), dsp::Vec3::UnitY(), 1.2);
        signal.turn(samples, dsp::Vec3::UnitY(), dsp::Vec3::UnitZ(), 1.2);
        signal.hold(samples, dsp::Vec3::UnitZ(), 3.0);
        publish(feed, samples);
        QVERIFY(wizard.capture().hasPose("z+"));
        QVERIFY(wizard.posesPage()->messages().last().contains(QStringLiteral("captured already")));
    }

    void fitsTheSameCalibrationAsTheCommandLine_data()
    {
        QTest::addColumn<QString>("recording");
        QTest::addColumn<bool>("full");
        const QString demo = QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration_session.csv");
        QTest::newRow("demo recording, six-position") << demo << false;
        QTest::newRow("demo recording, full model") << demo << true;
        QTest::newRow("simulated device 31, six-position") << QStringLiteral("simulate:31") << false;
        QTest::newRow("simulated device 32, six-position") << QStringLiteral("simulate:32") << false;
    }

    void fitsTheSameCalibrationAsTheCommandLine()
    {
        QFETCH(QString, recording);
        QFETCH(bool, full);
        QTemporaryDir dir;
        QString path = recording;
        if (recording.startsWith(QStringLiteral("simulate:"))) {
            const quint64 seed = recording.mid(9).toULongLong();
            dsp::CalibrationRecordingSettings rs;
            rs.seed = seed;
            path = dir.filePath(QStringLiteral("recording.csv"));
            QVERIFY(writeSession(path, dsp::simulateCalibrationRecording(test::randomTestDevice(seed), rs)));
        }
        const io::SessionData session = io::readSession(path.toStdString());
        QVERIFY(!session.error);

        // The command line, as a user runs it.
        const QString cliOut = dir.filePath(QStringLiteral("cli.json"));
        QProcess cli;
        cli.start(QStringLiteral(ACCELNAV_CLI), {QStringLiteral("calibrate"), path, QStringLiteral("--model"),
                                                 full ? QStringLiteral("full") : QStringLiteral("six-position"),
                                                 QStringLiteral("-o"), cliOut});
        QVERIFY(cli.waitForFinished(30000));
        QCOMPARE(cli.exitCode(), 0);
        dsp::Calibration expected;
        QVERIFY(!io::readCalibration(cliOut.toStdString(), expected));

        // The wizard, fed the same samples as if they came live.
        ui::RawSampleFeed feed;
        ui::CalibrationWizardOptions options;
        options.savePath = dir.filePath(QStringLiteral("wizard.json"));
        CalibrationWizard wizard(feed, options);
        wizard.show();
        auto* intro = qobject_cast<ui::CalibrationIntroPage*>(wizard.currentPage());
        QVERIFY(intro != nullptr);
        intro->setFullModel(full);
        intro->setHoldS(wizard.fitSettings().detector.holdS);
        wizard.next();
        publish(feed, session.samples);
        QVERIFY2(wizard.posesComplete(), qPrintable(wizard.posesMissingText()));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::ResultPageId));
        QVERIFY(wizard.fit().verdict.accepted);
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        dsp::Calibration got;
        QVERIFY(!io::readCalibration(options.savePath.toStdString(), got));

        QCOMPARE(int(got.model), int(expected.model));
        QCOMPARE(got.poses.size(), full ? expected.poses.size() : std::size_t(6));
        // Both take the same still stretches, but each trims them its own way (the wizard
        // at 0.25 s stillness windows, the detector at its own thresholds): the pose means
        // differ by the noise of a few hundred ms of samples, 4 mg·√(0.3 s·120 Hz)/360 ≈ 0.07 mg,
        // and the quantiser's bias over slightly different windows, well under 0.5 mg.
        const double biasDiffMg = (got.biasG - expected.biasG).cwiseAbs().maxCoeff() * 1000.0;
        const double scaleDiff = (got.scale - expected.scale).cwiseAbs().maxCoeff();
        const double matrixDiff = (got.matrix - expected.matrix).cwiseAbs().maxCoeff();
        qInfo("bias %.4f mg, scale %.2e, matrix %.2e, residual %.3f / %.3f mg", biasDiffMg, scaleDiff, matrixDiff,
              got.residualMg, expected.residualMg);
        QVERIFY2(biasDiffMg < 0.5, qPrintable(QString::number(biasDiffMg)));
        QVERIFY2(scaleDiff < 5e-4, qPrintable(QString::number(scaleDiff)));
        QVERIFY2(matrixDiff < 5e-4, qPrintable(QString::number(matrixDiff)));
        wizard.reject();
    }

    void sixAxisPointerGivesGyroBiasAndTipOffset()
    {
        QTemporaryDir dir;
        // Device 19: one of the thirty of pivotStepOnThirtyDevices, checked here in every detail.
        const SixAxisPointer pointer(19);
        ui::RawSampleFeed feed;
        const ui::CalibrationWizardOptions options = sixAxisOptions(dir);
        CalibrationWizard wizard(feed, options);
        QSignalSpy saved(&wizard, &CalibrationWizard::calibrationSaved);
        QSignalSpy pivoting(&wizard, &CalibrationWizard::pivotStepActive);
        QVERIFY(reachPivotPage(wizard, feed, pointer.calibration.samples));
        // The turns between the poses gave the gyro's scale (the simulated 1 ± 1 %, with
        // ±0.2 % of cross-axis coupling the fit does not model) and its 1σ.
        const dsp::Calibration& poses = wizard.fit().calibration;
        QVERIFY(poses.gyroScaleError && poses.gyroScaleErrorSigma && poses.accelRotationDeg && poses.accelRotationSigmaDeg);
        const dsp::Vec3 trueScaleError = pointer.simulator.gyro().scaleMatrix.diagonal() - dsp::Vec3::Ones();
        QVERIFY2((*poses.gyroScaleError - trueScaleError).cwiseAbs().maxCoeff() < 0.003,
                 qPrintable(QStringLiteral("%1 %2 %3 (true %4 %5 %6)").arg(poses.gyroScaleError->x()).arg(poses.gyroScaleError->y())
                                .arg(poses.gyroScaleError->z()).arg(trueScaleError.x()).arg(trueScaleError.y()).arg(trueScaleError.z())));
        QVERIFY(poses.gyroScaleErrorSigma->maxCoeff() < 0.003 && poses.accelRotationSigmaDeg->maxCoeff() < 0.2);
        QCOMPARE(pivoting.count(), 1);
        QCOMPARE(pivoting.at(0).at(0).toBool(), true);
        QCOMPARE(wizard.button(QWizard::NextButton)->text(), QStringLiteral("Skip >"));

        publish(feed, pointer.pivot);   // ends still: the tip is fitted then
        const auto& result = wizard.pivotPage()->result();
        QVERIFY(result.has_value());
        QVERIFY2(result->accepted, qPrintable(wizard.pivotPage()->findingsText()));
        QVERIFY(wizard.pivotPage()->verdictText().contains(QStringLiteral("Tip fitted")));
        // The live picture (redrawn at 12 Hz): the sweep about two axes covers most directions.
        QTRY_VERIFY(wizard.pivotPage()->coverage()->coveredSectors() >= 10);
        const double tipErrorMm = 10.0 * (result->tipOffsetCm - pointer.simulator.tipOffsetCm()).norm();
        qInfo("tip offset %.3f %.3f %.3f cm (true %.3f %.3f %.3f), error %.2f mm, residual %.2f mm",
              result->tipOffsetCm.x(), result->tipOffsetCm.y(), result->tipOffsetCm.z(),
              pointer.simulator.tipOffsetCm().x(), pointer.simulator.tipOffsetCm().y(),
              pointer.simulator.tipOffsetCm().z(), tipErrorMm, result->residualMm);
        // The acceptance line of the 6-axis console: within 2 mm of the simulated device's.
        QVERIFY2(tipErrorMm < 2.0, qPrintable(QString::number(tipErrorMm)));

        // The fit is the core's on the pivot recorded, with the calibration just fitted.
        const ui::PivotCapture& capture = wizard.pivotCapture();
        QVERIFY(capture.calibration().gyroBiasDps.has_value());
        QVERIFY((*capture.calibration().gyroBiasDps - *wizard.fit().calibration.gyroBiasDps).norm() < 1e-12);
        QVERIFY((capture.calibration().biasG - wizard.fit().calibration.biasG).norm() < 1e-12);
        QVERIFY((capture.calibration().scale - wizard.fit().calibration.scale).norm() < 1e-12);
        QCOMPARE(capture.recording().size(), pointer.pivot.size());
        // Fitted once still for a second after the sweep, on the samples up to then.
        const std::size_t fitted = wizard.pivotPage()->fittedSamples();
        QVERIFY(fitted > pointer.pivot.size() - 400 && fitted < pointer.pivot.size());
        const dsp::PivotCalibrationResult core = dsp::fitPivotCalibration(
            std::span<const dsp::Sample>(pointer.pivot.data(), fitted), capture.calibration());
        QVERIFY((core.tipOffsetCm - result->tipOffsetCm).norm() < 1e-12);
        QVERIFY(std::abs(core.residualMm - result->residualMm) < 1e-12);

        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        QCOMPARE(pivoting.count(), 2);
        QCOMPARE(pivoting.at(1).at(0).toBool(), false);
        QCOMPARE(saved.count(), 2);   // the calibration, then with the tip
        dsp::Calibration read;
        QVERIFY(!io::readCalibration(options.savePath.toStdString(), read));
        QVERIFY(read.tipOffsetCm.has_value() && read.pivotResidualMm.has_value());
        QVERIFY(((*read.tipOffsetCm - result->tipOffsetCm).cwiseAbs().maxCoeff()) < 1e-9);
        QVERIFY(std::abs(*read.pivotResidualMm - result->residualMm) < 1e-9);
        wizard.accept();
    }

    void pivotStepOnThirtyDevices()
    {
        // Thirty simulated 6-axis devices, none left out, each through the poses (full model)
        // and the pivot step, which takes the gyro's scale and the accelerometer's rotation
        // found from the turns between the poses as its priors (docs/pipeline.md §3.1, §15.2).
        // Measured: median 0.57 mm, all 30 within 2 mm, 28 within 1 mm, the largest 1.96 mm
        // (device 6); from the sweep alone, as before those priors: median 0.8 mm, 29 of 30
        // within 2 mm, device 13 at 2.15 mm.
        std::vector<double> errorsMm;
        for (std::uint64_t device = 1; device <= 30; ++device)
            errorsMm.push_back(wizardTipErrorMm(SixAxisPointer(device)));
        std::vector<double> sorted = errorsMm;
        std::sort(sorted.begin(), sorted.end());
        QString all;
        for (std::size_t k = 0; k < errorsMm.size(); ++k)
            all += QStringLiteral("%1:%2 ").arg(k + 1).arg(errorsMm[k], 0, 'f', 2);
        const auto within = std::count_if(errorsMm.begin(), errorsMm.end(), [](double e) { return e < 2.0; });
        qInfo("tip errors, mm: %s", qPrintable(all));
        QVERIFY2(within >= 29, qPrintable(all));
        QVERIFY2(0.5 * (sorted[14] + sorted[15]) < 0.8, qPrintable(all));
        QVERIFY2(sorted.back() < 2.5, qPrintable(all));
    }

    void savedGyroBiasIsTheSimulatedBias_data()
    {
        QTest::addColumn<quint64>("seed");
        QTest::newRow("device 52") << quint64(52);
        QTest::newRow("device 53") << quint64(53);
    }

    void savedGyroBiasIsTheSimulatedBias()
    {
        QFETCH(quint64, seed);
        QTemporaryDir dir;
        const SixAxisPointer pointer(seed);
        ui::RawSampleFeed feed;
        const ui::CalibrationWizardOptions options = sixAxisOptions(dir);
        CalibrationWizard wizard(feed, options);
        QVERIFY(reachPivotPage(wizard, feed, pointer.calibration.samples));
        // The result page showed it, to 4 decimals.
        const QString shown = wizard.resultPage()->parametersText();
        const QString biasX = QLocale().toString(wizard.fit().calibration.gyroBiasDps->x(), 'f', 4);
        QVERIFY2(shown.contains(QStringLiteral("gyro bias")) && shown.contains(biasX), qPrintable(shown));
        wizard.next();   // the pivot step skipped
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        dsp::Calibration read;
        QVERIFY(!io::readCalibration(options.savePath.toStdString(), read));
        QVERIFY(read.gyroBiasDps.has_value());
        QVERIFY(!read.tipOffsetCm.has_value());
        // The still poses' mean gyro reading is the bias plus the hand's wobble while held
        // (docs/simulator.md §5, simulator.cpp): a sinusoid of amplitude A = 0.2 · 1°/√2 = 0.14° about each
        // axis across the pose, whose mean rate over a window of T ≥ 2.5 s is at most
        // 2A/T = 0.11 °/s; the bias walk (0.003 °/s/√s over the 40 s recording) adds under
        // 0.03 °/s at 3σ, the noise (0.07 °/s over ~3000 samples) 0.004 °/s.
        const double errorDps = (*read.gyroBiasDps - pointer.simulator.gyro().biasDps).cwiseAbs().maxCoeff();
        qInfo("gyro bias error %.4f deg/s (bias %.3f %.3f %.3f, σ/√n %.4f %.4f %.4f)", errorDps,
              pointer.simulator.gyro().biasDps.x(), pointer.simulator.gyro().biasDps.y(),
              pointer.simulator.gyro().biasDps.z(), wizard.fit().fit.gyroBiasStandardErrorDps.x(),
              wizard.fit().fit.gyroBiasStandardErrorDps.y(), wizard.fit().fit.gyroBiasStandardErrorDps.z());
        QVERIFY2(errorDps < 0.15, qPrintable(QString::number(errorDps)));
        // Over the poses only: a turn between poses (90° in 1.5 s, 60 °/s) in the mean would be far off.
        QVERIFY(wizard.fit().fit.gyroSamples > 0);
        wizard.reject();
    }

    void refusesAPivotAboutOneAxis()
    {
        QTemporaryDir dir;
        const SixAxisPointer pointer(54);
        ui::RawSampleFeed feed;
        const ui::CalibrationWizardOptions options = sixAxisOptions(dir);
        CalibrationWizard wizard(feed, options);
        QVERIFY(reachPivotPage(wizard, feed, pointer.calibration.samples));
        // Swung back and forth about the body x axis only, by the same gyro.
        test::PivotRecordingSpec spec;
        spec.amplitudeYDeg = 0.0;
        spec.gyroBiasDps = pointer.simulator.gyro().biasDps;
        publish(feed, test::pivotRecording(spec));
        const auto& result = wizard.pivotPage()->result();
        QVERIFY(result.has_value());
        QVERIFY(!result->accepted);
        QVERIFY(result->refusedFor(dsp::FindingCode::PivotSingleAxis));
        const QString shown = wizard.pivotPage()->findingsText();
        QVERIFY2(shown.contains(CalibrationWizard::issueTitle(dsp::FindingCode::PivotSingleAxis))
                     && shown.contains(QStringLiteral("one axis only"))
                     && shown.contains(ui::CalibrationPivotPage::advice(dsp::FindingCode::PivotSingleAxis)),
                 qPrintable(shown));
        QVERIFY(wizard.pivotPage()->verdictText().contains(QStringLiteral("Refused")));
        QCOMPARE(wizard.button(QWizard::NextButton)->text(), QStringLiteral("Skip >"));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        dsp::Calibration read;
        QVERIFY(!io::readCalibration(options.savePath.toStdString(), read));
        QVERIFY(!read.tipOffsetCm.has_value());
        wizard.reject();
    }

    void calibrationBarShowsTheTipOffset()
    {
        ui::CalibrationStatus bar;
        dsp::Calibration c = test::randomTestDevice(24).trueCalibration();
        c.device = "pointer";
        bar.setCalibration(c, {});
        QVERIFY(!bar.summaryText().contains(QStringLiteral("tip")));
        QVERIFY(!bar.summaryText().contains(QStringLiteral("gyro")));
        c.gyroBiasDps = dsp::Vec3(0.5, -0.2, 1.0);
        bar.setCalibration(c, {});
        QVERIFY2(bar.summaryText().endsWith(QStringLiteral(" · gyro bias, no tip offset")), qPrintable(bar.summaryText()));
        // |r| of (3, 4, 12) cm is 13 cm.
        c.tipOffsetCm = dsp::Vec3(3.0, 4.0, 12.0);
        bar.setCalibration(c, {});
        QVERIFY2(bar.summaryText().endsWith(QStringLiteral(" · tip 13.00 cm · gyro bias")), qPrintable(bar.summaryText()));
        c.gyroBiasDps.reset();
        bar.setCalibration(c, {}, ui::CalibrationOrigin::SimulatedFactory);
        QVERIFY2(bar.summaryText().endsWith(QStringLiteral(" · tip 13.00 cm · no gyro bias")), qPrintable(bar.summaryText()));
    }

    void accelerometerOnlyPointerHasNoPivotStep()
    {
        ui::RawSampleFeed feed;
        QTemporaryDir dir;
        ui::CalibrationWizardOptions options;
        options.savePath = dir.filePath(QStringLiteral("calibration.json"));
        CalibrationWizard wizard(feed, options);
        QSignalSpy pivoting(&wizard, &CalibrationWizard::pivotStepActive);
        wizard.show();
        wizard.next();
        dsp::CalibrationRecordingSettings rs;
        rs.seed = 23;
        publish(feed, dsp::simulateCalibrationRecording(test::randomTestDevice(23), rs));
        wizard.next();
        QVERIFY(!wizard.hasGyro());
        QVERIFY(wizard.resultPage()->verdictText().contains(QStringLiteral("Accepted")));
        wizard.next();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::CheckPageId));
        QCOMPARE(pivoting.count(), 0);
        dsp::Calibration read;
        QVERIFY(!io::readCalibration(options.savePath.toStdString(), read));
        QVERIFY(!read.gyroBiasDps.has_value() && !read.tipOffsetCm.has_value());
        wizard.reject();
    }
};

QTEST_MAIN(TestCalibrationWizard)
#include "tst_calibration_wizard.moc"
