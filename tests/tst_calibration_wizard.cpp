// The calibration wizard driven through its pages with simulated poses: it completes and
// saves a calibration the core accepts, the live check reads 1 g, a moving pose is
// refused with its reason, and on the same recording it fits the same calibration as
// `accelnav-cli calibrate` (bias, scale, matrix within stated tolerances).

#include "dsp/calibration_fit.h"
#include "dsp/simulator.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"
#include "ui/calibration/calibration_check_page.h"
#include "ui/calibration/calibration_intro_page.h"
#include "ui/calibration/calibration_poses_page.h"
#include "ui/calibration/calibration_result_page.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/raw_sample_feed.h"
#include "console_test_support.h"

#include <QAbstractButton>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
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
};

QTEST_MAIN(TestCalibrationWizard)
#include "tst_calibration_wizard.moc"
