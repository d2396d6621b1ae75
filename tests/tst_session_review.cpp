// The session review on the demo session (data/demo: 20 strokes, its calibration beside
// it): it lists the same strokes and distances as `accelnav-cli process`, switching the
// preset changes the shown result and keeps the previous one beside it, the figures of a
// stroke are its own traces, exports are complete, bad files and cancels are handled.

#include "dsp/stroke_pipeline.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"
#include "ui/app_settings.h"
#include "ui/review/imu_review_panel.h"
#include "ui/review/review_figures.h"
#include "ui/review/review_job.h"
#include "ui/review/session_review.h"
#include "ui/widgets/chained_path_view.h"
#include "ui/widgets/stroke_table_model.h"
#include "ui/widgets/trajectory_view.h"
#include "console_test_support.h"

#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <qcustomplot.h>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QStatusBar>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace accelnav;
using accelnav::ui::ReviewChoice;
using accelnav::ui::SessionReviewWindow;
using accelnav::ui::StrokeTableModel;

namespace {

const QString kDemoSession = QStringLiteral(ACCELNAV_DATA_DIR "/demo/session.csv");
const QString kDemoCalibration = QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json");
/// x-io's NGIMU on a foot, 400 Hz, no button (data/xio-gait/README.md, MIT).
const QString kShortWalk = QStringLiteral(ACCELNAV_DATA_DIR "/xio-gait/short_walk.csv");

/// The whole `accelnav-cli process FILE --json` document.
QJsonObject cliDocument(const QString& session)
{
    QProcess cli;
    cli.start(QStringLiteral(ACCELNAV_CLI), {QStringLiteral("process"), session, QStringLiteral("--json")});
    if (!cli.waitForFinished(60000) || cli.exitCode() != 0)
        return {};
    return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
}

/// The strokes `accelnav-cli process --json` reports: distance and start of each.
QJsonArray cliStrokes(const QStringList& extra)
{
    QProcess cli;
    cli.start(QStringLiteral(ACCELNAV_CLI), QStringList{QStringLiteral("process"), kDemoSession, QStringLiteral("--calibration"),
                                                        kDemoCalibration, QStringLiteral("--json")}
                                                + extra);
    if (!cli.waitForFinished(30000) || cli.exitCode() != 0)
        return {};
    return QJsonDocument::fromJson(cli.readAllStandardOutput()).object().value(QStringLiteral("strokes")).toArray();
}

double column(const StrokeTableModel& model, int row, int col)
{
    return model.data(model.index(row, col), StrokeTableModel::kValueRole).toDouble();
}

/// Writes a small file whole; false when it could not.
[[nodiscard]] bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size();
}

} // namespace

class TestSessionReview final : public QObject {
    Q_OBJECT

private:
    test::TestSettings m_store;
    std::unique_ptr<ui::AppSettings> m_settings;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        m_settings = std::make_unique<ui::AppSettings>(*m_store.store);
    }

    void listsTheSameStrokesAsTheCommandLine()
    {
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kDemoSession);   // finds calibration.json beside it
        QVERIFY(finished.wait(20000));
        QVERIFY(review.summaryText().contains(QStringLiteral("calibration.json")));
        const StrokeTableModel& model = *review.strokeModel();
        QCOMPARE(model.rowCount(), 20);
        const QJsonArray cli = cliStrokes({});
        QCOMPARE(cli.size(), 20);
        for (int r = 0; r < 20; ++r) {
            const QJsonObject s = cli.at(r).toObject();
            // The JSON has 4 decimals (io/result_file.h): equal to its rounding.
            QVERIFY(std::abs(column(model, r, StrokeTableModel::Distance) - s.value(QStringLiteral("distance_cm")).toDouble()) <= 0.5e-4);
            QVERIFY(std::abs(column(model, r, StrokeTableModel::Start) - s.value(QStringLiteral("start_s")).toDouble()) <= 0.5e-6);
            QVERIFY(std::abs(column(model, r, StrokeTableModel::Uncertainty) - s.value(QStringLiteral("uncertainty_cm")).toDouble())
                    <= 0.5e-4);
        }
        // The simulated strokes are 3 cm (docs/simulator.md §2): the review's numbers are distances.
        double sum = 0.0;
        for (int r = 0; r < 20; ++r)
            sum += column(model, r, StrokeTableModel::Distance);
        QVERIFY2(std::abs(sum / 20.0 - 3.0) < 0.5, qPrintable(QString::number(sum / 20.0)));
        QVERIFY(!model.hasComparison());
    }

    void switchingThePresetChangesTheShownResult()
    {
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kDemoSession);
        QVERIFY(finished.wait(20000));
        const std::vector<dsp::StrokeResult> improved = review.currentRun()->strokes;

        ReviewChoice thesis;
        thesis.preset = dsp::Preset::Thesis;
        review.setChoice(thesis);
        QVERIFY(finished.wait(20000));
        QCOMPARE(int(review.currentRun()->choice.preset), int(dsp::Preset::Thesis));
        const StrokeTableModel& model = *review.strokeModel();
        QCOMPARE(model.rowCount(), 20);
        QVERIFY(model.hasComparison());
        QCOMPARE(model.headerData(StrokeTableModel::Previous, Qt::Horizontal).toString(), QStringLiteral("improved (cm)"));
        QVERIFY(!review.strokeView()->isColumnHidden(StrokeTableModel::Previous));

        // The shown distances are the thesis pipeline's, as the command line gives them,
        // and the improved ones sit beside them.
        const QJsonArray cli = cliStrokes({QStringLiteral("--preset"), QStringLiteral("thesis")});
        QCOMPARE(cli.size(), 20);
        double changed = 0.0;
        for (int r = 0; r < 20; ++r) {
            const double shown = column(model, r, StrokeTableModel::Distance);
            QVERIFY(std::abs(shown - cli.at(r).toObject().value(QStringLiteral("distance_cm")).toDouble()) <= 0.5e-4);
            QCOMPARE(column(model, r, StrokeTableModel::Previous), improved[static_cast<std::size_t>(r)].distanceCm());
            changed += std::abs(shown - improved[static_cast<std::size_t>(r)].distanceCm());
        }
        // The thesis preset (button window, printed Simpson 1/3, nominal gravity) differs
        // from the improved one by tenths of a centimetre per stroke on this session.
        QVERIFY2(changed / 20.0 > 0.05, qPrintable(QString::number(changed / 20.0)));

        // An integrator override re-runs again; the thesis run becomes the comparison.
        ReviewChoice trapezoid = thesis;
        trapezoid.integrator = dsp::IntegratorKind::Trapezoid;
        review.setChoice(trapezoid);
        QVERIFY(finished.wait(20000));
        QCOMPARE(model.headerData(StrokeTableModel::Previous, Qt::Horizontal).toString(), QStringLiteral("thesis (cm)"));
        const QJsonArray cliTrapezoid = cliStrokes(
            {QStringLiteral("--preset"), QStringLiteral("thesis"), QStringLiteral("--integrator"), QStringLiteral("trapezoid")});
        for (int r = 0; r < 20; ++r)
            QVERIFY(std::abs(column(model, r, StrokeTableModel::Distance)
                             - cliTrapezoid.at(r).toObject().value(QStringLiteral("distance_cm")).toDouble())
                    <= 0.5e-4);
    }

    void figuresShowTheSelectedStrokesOwnTraces()
    {
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kDemoSession);
        QVERIFY(finished.wait(20000));
        review.selectStroke(7);
        QCOMPARE(review.selectedStroke(), 7);
        const dsp::StrokeResult& listed = review.currentRun()->strokes[7];
        const std::optional<dsp::StrokeResult> traced = review.currentRun()->strokeWithTraces(*review.session(), 7);
        QVERIFY(traced);
        // Recomputed from the same window, the estimate is the listed one, bit for bit.
        QCOMPARE(traced->distanceCm(), listed.distanceCm());
        QCOMPARE(traced->startS, listed.startS);
        const std::size_t window = traced->traces.tS.size();
        const std::size_t motion = traced->trajectoryTS.size();
        QVERIFY(window > motion && motion > 30);
        ui::ReviewFigures& figures = *review.figures();
        for (int k : {0, 1, 3})
            QCOMPARE(figures.pointCount(k), static_cast<int>(3 * window));
        QCOMPARE(figures.pointCount(2), static_cast<int>(4 * window));   // roll, pitch and their estimates
        for (int k : {4, 5, 6, 7})
            QCOMPARE(figures.pointCount(k), static_cast<int>(3 * motion));
        QCOMPARE(figures.pointCount(8), static_cast<int>(listed.positionNavM.size()));
        QCOMPARE(figures.trajectory()->endPointCm().y(), listed.positionNavM.back().y() * 100.0);
    }

    void exportsResultsAndFigures()
    {
        QTemporaryDir dir;
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kDemoSession);
        QVERIFY(finished.wait(20000));
        review.selectStroke(0);
        QString error;
        const QString json = dir.filePath(QStringLiteral("result.json"));
        const QString csv = dir.filePath(QStringLiteral("result.csv"));
        const QString png = dir.filePath(QStringLiteral("figures.png"));
        const QString pdf = dir.filePath(QStringLiteral("figures.pdf"));
        QVERIFY2(review.exportResults(json, error), qPrintable(error));
        QVERIFY2(review.exportResults(csv, error), qPrintable(error));
        QVERIFY2(review.exportFigures(png, error), qPrintable(error));
        QVERIFY2(review.exportFigures(pdf, error), qPrintable(error));

        QFile jsonFile(json);
        QVERIFY(jsonFile.open(QIODevice::ReadOnly));
        const QJsonObject doc = QJsonDocument::fromJson(jsonFile.readAll()).object();
        QCOMPARE(doc.value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-result"));
        QCOMPARE(doc.value(QStringLiteral("preset")).toString(), QStringLiteral("improved"));
        QCOMPARE(doc.value(QStringLiteral("strokes")).toArray().size(), 20);
        QFile csvFile(csv);
        QVERIFY(csvFile.open(QIODevice::ReadOnly));
        QCOMPARE(csvFile.readAll().count('\n'), qsizetype(21));   // header + 20 strokes
        const QImage picture(png);
        QVERIFY(picture.width() > 800 && picture.height() > 600);
        QFile pdfFile(pdf);
        QVERIFY(pdfFile.open(QIODevice::ReadOnly));
        const QByteArray pdfBytes = pdfFile.readAll();
        QVERIFY(pdfBytes.startsWith("%PDF"));
        QCOMPARE(pdfBytes.count("/Type /Page\n") + pdfBytes.count("/Type /Page\r") + pdfBytes.count("/Type /Page "), qsizetype(9));
    }

    void xioWalkOpensWithPresetImuAndExportsWhatProcessWrites()
    {
        QTemporaryDir dir;
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kShortWalk);
        QVERIFY(finished.wait(60000));
        // A session with a gyro runs preset imu, as process does, and the combo offers it.
        QCOMPARE(review.choice().preset, dsp::Preset::Imu);
        QVERIFY(review.findChild<QComboBox*>(QStringLiteral("reviewPreset"))->findData(static_cast<int>(dsp::Preset::Imu)) >= 0);
        const int strokes = review.strokeModel()->rowCount();
        QVERIFY2(strokes >= 16, qPrintable(QString::number(strokes)));

        // The path view: the tip since the start, through every stroke up to the last.
        review.selectStroke(strokes - 1);
        const ui::TrajectoryView& path = *review.figures()->trajectory();
        QVERIFY(path.hasStroke());
        QVERIFY2(path.pathPointCount() > 50 * strokes, qPrintable(QString::number(path.pathPointCount())));

        const QString json = dir.filePath(QStringLiteral("walk.json"));
        QString error;
        QVERIFY2(review.exportResults(json, error), qPrintable(error));
        QFile file(json);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject exported = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(exported.value(QStringLiteral("preset")).toString(), QStringLiteral("imu"));
        const QJsonArray mine = exported.value(QStringLiteral("strokes")).toArray();
        const QJsonArray cli = cliDocument(kShortWalk).value(QStringLiteral("strokes")).toArray();
        QCOMPARE(mine.size(), strokes);
        QCOMPARE(cli.size(), strokes);
        for (int k = 0; k < strokes; ++k) {
            const QJsonObject a = mine.at(k).toObject();
            const QJsonObject b = cli.at(k).toObject();
            QVERIFY2(a.value(QStringLiteral("heading_deg")).isDouble(), qPrintable(QString::number(k)));
            QCOMPARE(a.value(QStringLiteral("orientation_end")).toArray().size(), 4);
            const QJsonArray pa = a.value(QStringLiteral("position_cm")).toArray();
            const QJsonArray pb = b.value(QStringLiteral("position_cm")).toArray();
            QCOMPARE(pa.size(), 3);
            QCOMPARE(pb.size(), 3);
            for (int axis = 0; axis < 3; ++axis)
                QVERIFY2(std::abs(pa.at(axis).toDouble() - pb.at(axis).toDouble()) <= 1e-4,
                         qPrintable(QStringLiteral("stroke %1 axis %2").arg(k).arg(axis)));
            QVERIFY(std::abs(a.value(QStringLiteral("heading_deg")).toDouble()
                             - b.value(QStringLiteral("heading_deg")).toDouble()) <= 1e-4);
        }
        // The path's end is the last stroke's chained position (top view, cm).
        const QJsonArray last = mine.at(strokes - 1).toObject().value(QStringLiteral("position_cm")).toArray();
        QVERIFY(std::abs(path.endPointCm().x() - last.at(0).toDouble()) < 1e-3);
        QVERIFY(std::abs(path.endPointCm().y() - last.at(1).toDouble()) < 1e-3);

        // The 6-axis panel: the stroke's readings, the rates among them, and the top and side
        // views numbering every stroke, the tip at the last one's position with its heading.
        const ui::ImuReviewPanel& panel = *review.imuPanel();
        QVERIFY(panel.isVisible());
        const QJsonObject lastStroke = mine.at(strokes - 1).toObject();
        const double durationS = lastStroke.value(QStringLiteral("end_s")).toDouble() - lastStroke.value(QStringLiteral("start_s")).toDouble();
        // x-io's walk is 400 Hz: the readings of the motion and 0.5 s either side.
        QVERIFY2(std::abs(panel.ratePlot()->graph(2)->dataCount() - (durationS + 1.0) * 400.0) < 10.0,
                 qPrintable(QString::number(panel.ratePlot()->graph(2)->dataCount())));
        bool rangeFound = false;
        const QCPRange rates = panel.ratePlot()->graph(2)->getValueRange(rangeFound);
        QVERIFY(rangeFound && rates.size() > 50.0);   // a foot swings at hundreds of °/s
        const ui::ChainedPathView& views = *panel.pathView();
        QCOMPARE(views.strokeCount(), strokes);
        QCOMPARE(views.numberLabels(ui::ChainedPathView::Projection::Side).size(), strokes);
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::abs(views.tipCm()[axis] - last.at(axis).toDouble()) < 1e-3);
        QVERIFY2(views.readoutText().contains(QLocale().toString(lastStroke.value(QStringLiteral("heading_deg")).toDouble(), 'f', 1)),
                 qPrintable(views.readoutText()));
        const QString png = dir.filePath(QStringLiteral("walk.png"));
        QVERIFY2(review.exportFigures(png, error), qPrintable(error));
        QCOMPARE(QImage(png).size(), panel.size());
    }

    void aButtonNeverPressedIsReportedAsTheCommandLineReportsIt()
    {
        // The demo session with its button held up throughout: no stroke, and the run says
        // why, in accelnav-cli's words; as recorded, its presses cut its strokes and say nothing.
        ui::ReviewSession session;
        session.hasButton = true;
        session.sampleRateHz = 120.0;
        io::SessionReader reader;
        QVERIFY(reader.open(std::string(ACCELNAV_DATA_DIR) + "/demo/session.csv"));
        dsp::Sample s;
        while (reader.next(s))
            session.samples.push_back(s);
        const auto neverPressed = [](const ui::ReviewRun& run) {
            return std::any_of(run.warnings.begin(), run.warnings.end(), [](const std::string& w) {
                return w.find("the button is never pressed") != std::string::npos;
            });
        };
        const ReviewChoice improved;
        const ui::ReviewRun recorded = ui::ReviewJob::runNow(session, improved, dsp::Calibration{});
        QVERIFY(!recorded.strokes.empty());
        QVERIFY(!neverPressed(recorded));
        for (dsp::Sample& sample : session.samples)
            sample.button = false;
        const ui::ReviewRun held = ui::ReviewJob::runNow(session, improved, dsp::Calibration{});
        QVERIFY(held.strokes.empty());
        QVERIFY(neverPressed(held));
    }

    void accelerometerSessionDoesNotOfferImu()
    {
        SessionReviewWindow review(*m_settings);
        review.show();
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(kShortWalk);
        QVERIFY(finished.wait(60000));
        QCOMPARE(review.choice().preset, dsp::Preset::Imu);
        review.openSession(kDemoSession);
        QVERIFY(finished.wait(20000));
        QCOMPARE(review.choice().preset, dsp::Preset::Improved);
        const auto* presets = review.findChild<QComboBox*>(QStringLiteral("reviewPreset"));
        QCOMPARE(presets->findData(static_cast<int>(dsp::Preset::Imu)), -1);
        QCOMPARE(presets->count(), 2);
        QCOMPARE(review.strokeModel()->rowCount(), 20);
    }

    void unreadableSessionIsReportedWithItsLine()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bad.csv"));
        QVERIFY(writeFile(path, "# accelnav-session: 1\n# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g\n0.0,0,0,1\n0.0083,zero,0,1\n"));
        SessionReviewWindow review(*m_settings);
        QSignalSpy failed(&review, &SessionReviewWindow::loadFailed);
        review.openSession(path);
        QVERIFY(failed.wait(10000));
        const QString message = failed.at(0).at(0).toString();
        QVERIFY2(message.contains(QStringLiteral("bad.csv:5")), qPrintable(message));
        QCOMPARE(review.strokeModel()->rowCount(), 0);
    }

    void unreadableCalibrationBesideTheSessionIsNamed()
    {
        // The session is run without it, and the summary and the status line say which file and why.
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("session.csv"));
        QVERIFY(QFile::copy(kDemoSession, session));
        const QFileInfo calibration(dir.filePath(QStringLiteral("calibration.json")));
        QVERIFY(writeFile(calibration.filePath(), "{\"format\": \"accelnav-calibration\",\n"));
        SessionReviewWindow review(*m_settings);
        QSignalSpy finished(&review, &SessionReviewWindow::runFinished);
        review.openSession(session);
        QVERIFY(finished.wait(20000));
        QCOMPARE(review.strokeModel()->rowCount(), 20);
        const QString summary = review.summaryText();
        QVERIFY2(summary.contains(QStringLiteral("not used")) && summary.contains(calibration.filePath().toHtmlEscaped()),
                 qPrintable(summary));
        const QString status = review.statusBar()->currentMessage();
        QVERIFY2(status.startsWith(QStringLiteral("Calibration: not used")) && status.contains(calibration.filePath()),
                 qPrintable(status));
        // The reader's own words: the file, and why.
        dsp::Calibration unused;
        const auto failure = io::readCalibration(calibration.filePath().toStdString(), unused);
        QVERIFY(failure);
        QVERIFY2(status.contains(QString::fromStdString(failure->toString())), qPrintable(status));
    }

    void longSessionCanBeCancelled()
    {
        // 300 000 samples (42 min at 120 Hz): reading them takes far longer than the cancel
        // right after the start, so it lands mid-read. (Waiting for the first progress report
        // first let a fast machine finish the whole job within that wait: no cancel then.)
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("long.csv"));
        std::FILE* out = std::fopen(path.toLocal8Bit().constData(), "w");
        QVERIFY(out != nullptr);
        std::fprintf(out, "# accelnav-session: 1\n# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g,button\n");
        for (int k = 0; k < 300000; ++k)
            std::fprintf(out, "%.6f,0.015625,0.000000,0.984375,%d\n", k / 120.0, (k / 240) % 3 == 1 ? 1 : 0);
        std::fclose(out);
        ui::ReviewJob job;
        QSignalSpy cancelled(&job, &ui::ReviewJob::cancelled);
        QSignalSpy finished(&job, &ui::ReviewJob::finished);
        job.load(path, {}, {});
        QVERIFY(job.busy());
        job.cancel();
        QTRY_COMPARE_WITH_TIMEOUT(cancelled.count(), 1, 10000);
        QCOMPARE(finished.count(), 0);
        QVERIFY(!job.busy());
    }
};

QTEST_MAIN(TestSessionReview)
#include "tst_session_review.moc"
