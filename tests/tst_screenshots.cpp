// Pictures of the console as a user sees it, written into the build tree
// (ACCELNAV_SCREENSHOT_DIR): the main window on live simulated data, the calibration
// wizard's poses and result pages, and the review of the demo session. Each must be a
// real picture of the widget, not a blank.

#include "dsp/simulator.h"
#include "ui/app_settings.h"
#include "ui/translations.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/raw_sample_feed.h"
#include "ui/live/main_window.h"
#include "ui/review/session_review.h"
#include "ui/widgets/chained_path_view.h"
#include "ui/widgets/stroke_table_model.h"
#include "console_test_support.h"

#include <QDir>
#include <QImage>
#include <QPixmap>
#include <QSet>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTest>

using namespace accelnav;

namespace {

/// Distinct colours on a grid of the picture: a blank or one-colour grab has a handful.
int distinctColours(const QImage& image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 3)
        for (int x = 0; x < image.width(); x += 3)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

void checkPicture(const QString& path, const QSize& size)
{
    const QImage image(path);
    QVERIFY2(!image.isNull(), qPrintable(path));
    QCOMPARE(image.size(), size);
    const int colours = distinctColours(image);
    QVERIFY2(colours > 60, qPrintable(QStringLiteral("%1: %2 colours").arg(path).arg(colours)));
}

QString shotPath(const QString& name)
{
    return QDir(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)).filePath(name);
}

void publish(ui::RawSampleFeed& feed, const std::vector<dsp::Sample>& samples, std::size_t from, std::size_t to)
{
    for (std::size_t k = from; k < to; k += 5)
        feed.publish(std::vector<dsp::Sample>(samples.begin() + static_cast<std::ptrdiff_t>(k),
                                              samples.begin() + static_cast<std::ptrdiff_t>(std::min(to, k + 5))));
}

} // namespace

class TestScreenshots final : public QObject {
    Q_OBJECT

private:
    test::TestSettings m_store;
    std::unique_ptr<ui::AppSettings> m_settings;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(QDir().mkpath(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)));
        m_settings = std::make_unique<ui::AppSettings>(*m_store.store);
        // ACCELNAV_SCREENSHOT_LANGUAGE=es: the same pictures in Spanish, to look at them as a
        // Spanish-speaking user would (the README's are in English).
        const QString language = qEnvironmentVariable("ACCELNAV_SCREENSHOT_LANGUAGE");
        if (!language.isEmpty())
            ui::installTranslations(*QCoreApplication::instance(), language);
    }

    void mainWindowOnLiveData()
    {
        ui::MainWindow window(*m_settings);
        window.resize(1360, 860);
        window.show();
        QString error;
        QVERIFY2(window.loadCalibration(QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json"), error), qPrintable(error));
        window.connectSource(acquisition::SourceConfig{});
        QTRY_VERIFY_WITH_TIMEOUT(window.strokesFinished() >= 2, 15000);
        QTest::qWait(700);   // into the next stroke's rest, so the plots show some of it
        const QString path = shotPath(QStringLiteral("main_window.png"));
        QVERIFY(window.saveScreenshot(path));
        checkPicture(path, window.size());
        window.disconnectSource();
    }

    void mainWindowOnASixAxisPointer()
    {
        // The simulated 6-axis pointer with its factory calibration: rates, heading, the path views.
        ui::MainWindow window(*m_settings);
        window.resize(1360, 860);
        window.show();
        acquisition::SourceConfig sixAxis;
        sixAxis.simulatorSixAxis = true;
        sixAxis.simulatorSeed = 3;
        window.connectSource(sixAxis);
        window.findChild<QTabWidget*>(QStringLiteral("trajectoryTabs"))->setCurrentWidget(window.chainedPathView());
        QTRY_VERIFY_WITH_TIMEOUT(window.strokesFinished() >= 3, 30000);
        QTest::qWait(700);
        const QString path = shotPath(QStringLiteral("main_window_six_axis.png"));
        QVERIFY(window.saveScreenshot(path));
        checkPicture(path, window.size());
        window.disconnectSource();
    }

    void calibrationWizardPages()
    {
        ui::RawSampleFeed feed;
        feed.setDescription(QStringLiteral("simulated calibration recording"));
        ui::CalibrationWizardOptions options;
        options.deviceName = QStringLiteral("accelnav simulated pointer");
        options.savePath = QDir(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)).filePath(QStringLiteral("calibration.json"));
        ui::CalibrationWizard wizard(feed, options);
        wizard.resize(1000, 700);
        wizard.show();
        QCoreApplication::processEvents();
        const QString intro = shotPath(QStringLiteral("calibration_wizard_intro.png"));
        QVERIFY(wizard.grab().save(intro));
        checkPicture(intro, wizard.size());
        wizard.next();
        const dsp::DeviceErrors device = test::randomTestDevice(41);
        dsp::CalibrationRecordingSettings rs;
        rs.seed = 41;
        const dsp::CalibrationRecording rec = dsp::simulateCalibrationSession(device, rs);
        // Three poses taken and the fourth being held.
        const auto holdingS = rec.poses[3].stillStartS + 1.2;
        const auto split = static_cast<std::size_t>(holdingS * 120.0);
        publish(feed, rec.samples, 0, split);
        QTest::qWait(150);   // the live panel redraws at about 12 Hz
        const QString poses = shotPath(QStringLiteral("calibration_wizard_poses.png"));
        QVERIFY(wizard.grab().save(poses));
        checkPicture(poses, wizard.size());

        publish(feed, rec.samples, split, rec.samples.size());
        QVERIFY(wizard.posesComplete());
        wizard.next();
        QCoreApplication::processEvents();
        const QString result = shotPath(QStringLiteral("calibration_wizard_result.png"));
        QVERIFY(wizard.grab().save(result));
        checkPicture(result, wizard.size());

        // The live check on a second recording of the same device, half way through.
        wizard.next();
        QCOMPARE(wizard.currentId(), int(ui::CalibrationWizard::CheckPageId));
        dsp::CalibrationRecordingSettings again;
        again.seed = 42;
        const std::vector<dsp::Sample> check = dsp::simulateCalibrationRecording(device, again);
        publish(feed, check, 0, check.size() / 2);
        QCoreApplication::processEvents();
        const QString checkShot = shotPath(QStringLiteral("calibration_wizard_check.png"));
        QVERIFY(wizard.grab().save(checkShot));
        checkPicture(checkShot, wizard.size());
    }

    void sessionReviewOfTheDemo()
    {
        ui::SessionReviewWindow review(*m_settings);
        review.resize(1500, 900);
        review.show();
        QSignalSpy finished(&review, &ui::SessionReviewWindow::runFinished);
        review.openSession(QStringLiteral(ACCELNAV_DATA_DIR "/demo/session.csv"));
        QVERIFY(finished.wait(20000));
        ui::ReviewChoice thesis;
        thesis.preset = dsp::Preset::Thesis;
        review.setChoice(thesis);
        QVERIFY(finished.wait(20000));
        review.selectStroke(4);
        QCoreApplication::processEvents();
        const QString path = shotPath(QStringLiteral("session_review.png"));
        QVERIFY(review.grab().save(path));
        checkPicture(path, review.size());
    }

    void sessionReviewOfAWalk()
    {
        // x-io's short walk (data/xio-gait, MIT): a 6-axis session, preset imu, the last stride.
        ui::SessionReviewWindow review(*m_settings);
        review.resize(1500, 900);
        review.show();
        QSignalSpy finished(&review, &ui::SessionReviewWindow::runFinished);
        review.openSession(QStringLiteral(ACCELNAV_DATA_DIR "/xio-gait/short_walk.csv"));
        QVERIFY(finished.wait(60000));
        QCOMPARE(review.choice().preset, dsp::Preset::Imu);
        review.selectStroke(review.strokeModel()->rowCount() - 1);
        QCoreApplication::processEvents();
        const QString path = shotPath(QStringLiteral("session_review_walk.png"));
        QVERIFY(review.grab().save(path));
        checkPicture(path, review.size());
    }
};

QTEST_MAIN(TestScreenshots)
#include "tst_screenshots.moc"
