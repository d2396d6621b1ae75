// The console's experiment report window on the offscreen platform: a run over the demo
// session with its ground truth fills the comparison, both figures and the strokes; a
// stroke opens in the session review with its pipeline; the exports write their files; a
// wrong configuration is refused with its reason; and a picture of the window for people.

#include "ui/app_settings.h"
#include "ui/live/main_window.h"
#include "ui/report/experiment_report_window.h"
#include "ui/review/session_review.h"
#include "ui/translations.h"
#include "report/thesis_appendix.h"
#include "console_test_support.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QProgressDialog>
#include <QSet>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>

#include <qcustomplot.h>

using namespace accelnav;

namespace {

const QString kDemoDir = QStringLiteral(ACCELNAV_DATA_DIR "/demo");

report::TruthSettings demoTruth()
{
    report::TruthSettings truth;
    truth.kind = report::TruthKind::GroundTruthFiles;
    truth.groundTruthDirectory = kDemoDir.toStdString();
    return truth;
}

std::vector<report::Configuration> twoConfigurations()
{
    std::vector<report::Configuration> c;
    std::string error;
    for (const char* spec : {"improved", "thesis"})
        c.push_back({spec, *dsp::parsePipelineChoice(spec, error)});
    return c;
}

void prepare(ui::ExperimentReportWindow& window)
{
    window.setSessions({kDemoDir + QStringLiteral("/session.csv")});
    window.setTruth(demoTruth());
    window.setConfigurations(twoConfigurations());
}

} // namespace

class TestExperimentReportWindow final : public QObject {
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

    void runFillsTheComparisonAndTheFigures()
    {
        ui::ExperimentReportWindow window(*m_settings);
        window.show();
        prepare(window);
        QCOMPARE(window.configurations().size(), std::size_t(2));
        QSignalSpy ready(&window, &ui::ExperimentReportWindow::reportReady);
        QVERIFY(window.start());
        QVERIFY(window.isRunning());
        QVERIFY(window.progressDialog() != nullptr);
        QVERIFY(!window.start());   // one run at a time
        QVERIFY(ready.wait(60000));
        QVERIFY(!window.isRunning());

        const report::ExperimentReport* r = window.report();
        QVERIFY(r != nullptr);
        QVERIFY(r->skipped.empty());
        QCOMPARE(window.comparisonTable()->rowCount(), 3);   // the two and thesis-appendix-a
        QCOMPARE(window.comparisonTable()->item(2, 0)->text(), QStringLiteral("thesis-appendix-a"));
        // The best configuration is shown, its figures hold its numbers.
        const int best = r->bestConfiguration();
        QCOMPARE(window.selectedConfiguration(), best);
        const report::ConfigurationReport& c = r->configurations[static_cast<std::size_t>(best)];
        QVERIFY(c.strokes.size() >= 15);
        QCOMPARE(window.strokeTable()->rowCount(), static_cast<int>(c.strokes.size()));
        QCOMPARE(window.errorPlot()->graph(0)->dataCount(), static_cast<int>(c.strokes.size()));
        QCOMPARE(window.errorPlot()->graph(1)->data()->at(0)->value, c.statistics.rmsErrorCm);
        auto* bars = qobject_cast<QCPBars*>(window.histogramPlot()->plottable(0));
        QVERIFY(bars != nullptr);
        QCOMPARE(bars->dataCount(), static_cast<int>(c.histogram.size()));
        QCOMPARE(window.comparisonTable()->item(best, 1)->text(), QString::number(c.statistics.strokes));

        window.selectConfiguration(2);
        QCOMPARE(window.strokeTable()->rowCount(), 150);
    }

    void strokeOpensInTheReview()
    {
        ui::MainWindow main(*m_settings);
        ui::ExperimentReportWindow* window = main.openExperimentReport();
        prepare(*window);
        QSignalSpy ready(window, &ui::ExperimentReportWindow::reportReady);
        QVERIFY(window->start());
        QVERIFY(ready.wait(60000));
        window->selectConfiguration(1);   // thesis
        QSignalSpy opened(window, &ui::ExperimentReportWindow::strokeOpened);
        window->openStroke(4);
        QCOMPARE(opened.count(), 1);
        const int index = window->report()->configurations[1].strokes[4].match.resultIndex;
        QCOMPARE(opened.first().at(2).toInt(), index);

        ui::SessionReviewWindow* review = main.openSessionReview();
        QTRY_COMPARE_WITH_TIMEOUT(review->selectedStroke(), index, 30000);
        QCOMPARE(review->session()->path, kDemoDir + QStringLiteral("/session.csv"));
        QCOMPARE(review->choice().preset, dsp::Preset::Thesis);
        // The seed's appendix has no session to open.
        window->selectConfiguration(2);
        window->openStroke(0);
        QCOMPARE(opened.count(), 1);
        window->close();
        review->close();
    }

    void exportsWriteTheirFiles()
    {
        ui::ExperimentReportWindow window(*m_settings);
        prepare(window);
        QSignalSpy ready(&window, &ui::ExperimentReportWindow::reportReady);
        QVERIFY(window.start());
        QVERIFY(ready.wait(60000));
        QTemporaryDir dir;
        QString error;
        QVERIFY2(window.exportPdf(dir.filePath(QStringLiteral("r.pdf")), error), qPrintable(error));
        QVERIFY2(window.exportCsv(dir.filePath(QStringLiteral("csv")), error), qPrintable(error));
        QVERIFY2(window.exportJson(dir.filePath(QStringLiteral("r.json")), error), qPrintable(error));
        QFile pdf(dir.filePath(QStringLiteral("r.pdf")));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        QVERIFY(pdf.readAll().startsWith("%PDF-"));
        QVERIFY(QFile::exists(dir.filePath(QStringLiteral("csv/summary.csv"))));
        QFile json(dir.filePath(QStringLiteral("r.json")));
        QVERIFY(json.open(QIODevice::ReadOnly));
        QVERIFY(json.readAll().contains("\"format\": \"accelnav-report\""));
        QVERIFY(!window.exportPdf(QStringLiteral("/nonexistent/dir/r.pdf"), error));
        QVERIFY(!error.isEmpty());
    }

    void wrongConfigurationIsRefused()
    {
        ui::ExperimentReportWindow window(*m_settings);
        QVERIFY(!window.addConfiguration(QStringLiteral("thesis,integrator=euler")));
        const QList<QLabel*> labels = window.findChildren<QLabel*>();
        const bool shown = std::any_of(labels.begin(), labels.end(),
                                       [](QLabel* l) { return l->text().contains(QStringLiteral("euler")); });
        QVERIFY(shown);
        QVERIFY(window.addConfiguration(QStringLiteral("improved,segmentation=button")));
        const std::vector<report::Configuration> c = window.configurations();
        QCOMPARE(c.back().name, std::string("improved,segmentation=button"));
        QVERIFY(!window.start());   // no sessions yet
    }

    void screenshotOfTheWindow()
    {
        ui::ExperimentReportWindow window(*m_settings);
        window.resize(1500, 950);
        window.show();
        prepare(window);
        window.setSessions({kDemoDir + QStringLiteral("/session.csv")});
        QSignalSpy ready(&window, &ui::ExperimentReportWindow::reportReady);
        QVERIFY(window.start());
        QVERIFY(ready.wait(60000));
        QCoreApplication::processEvents();
        QVERIFY(QDir().mkpath(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)));
        const QString path = QDir(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)).filePath(QStringLiteral("experiment_report.png"));
        QVERIFY(window.grab().save(path));
        const QImage image(path);
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 3)
            for (int x = 0; x < image.width(); x += 3)
                colours.insert(image.pixel(x, y));
        QVERIFY2(colours.size() > 60, qPrintable(QString::number(colours.size())));
    }

    void reportTextsFollowTheInterfaceLanguage()
    {
        // The PDF's texts live in core/report; the console's Spanish reaches them. Last,
        // because a translator once installed stays for the other slots.
        QCOMPARE(ui::installTranslations(*qApp, QStringLiteral("es")), QStringLiteral("es"));
        QCOMPARE(QCoreApplication::translate("accelnav::report::PdfReport", "accelnav experiment report"),
                 QStringLiteral("informe de experimento de accelnav"));
        QVERIFY(report::printedTableNote(report::thesisAppendix()).startsWith(QStringLiteral("La tabla 4.3")));
        ui::ExperimentReportWindow window(*m_settings);
        QCOMPARE(window.windowTitle(), QStringLiteral("Informe de experimento — accelnav"));
        // A Spanish PDF beside the screenshots, for people to look at.
        prepare(window);
        QSignalSpy ready(&window, &ui::ExperimentReportWindow::reportReady);
        QVERIFY(window.start());
        QVERIFY(ready.wait(60000));
        QString error;
        QVERIFY2(window.exportPdf(QDir(QStringLiteral(ACCELNAV_SCREENSHOT_DIR)).filePath(QStringLiteral("experiment_report_es.pdf")),
                                  error),
                 qPrintable(error));
    }
};

QTEST_MAIN(TestExperimentReportWindow)
#include "tst_experiment_report_window.moc"
