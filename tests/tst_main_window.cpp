// The main window on the simulated pointer (the default source): finished strokes appear
// in the table, the trajectory view and the readout within seconds; a fast replay of the
// demo session lists its 20 strokes as the pipeline computes them; stale data and a
// calibration made for another device are shown; the plot history stays bounded; the
// source and calibration are remembered; the console and accelnav-cli live measure the
// same simulated strokes alike.

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_navigation.h"
#include "cli/cli.h"
#include "dsp/position_tracker.h"
#include "igtl/igtl_server.h"
#include "ui/widgets/chained_path_view.h"
#include "dsp/stroke_pipeline.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"
#include "ui/app_settings.h"
#include "ui/live/calibration_status.h"
#include "ui/live/live_plots.h"
#include "ui/live/main_window.h"
#include "ui/live/source_panel.h"
#include "ui/live/stroke_readout.h"
#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/stroke_table_model.h"
#include "ui/widgets/trajectory_view.h"
#include "console_test_support.h"
#include "fake_zstar3_stick.h"
#include "igtl_test_client.h"

#include <QAction>
#include <qcustomplot.h>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLabel>
#include <QJsonObject>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QStandardPaths>
#include <QTcpServer>
#include <QTest>

#include <cmath>
#include <sstream>

using namespace accelnav;
using accelnav::acquisition::LinkHealth;
using accelnav::acquisition::SourceConfig;
using accelnav::ui::MainWindow;
using accelnav::ui::StrokeTableModel;

namespace {

const QString kDemoSession = QStringLiteral(ACCELNAV_DATA_DIR "/demo/session.csv");
const QString kDemoCalibration = QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json");

/// The demo session replayed as fast as it can be.
[[nodiscard]] SourceConfig fastDemoReplay()
{
    SourceConfig replay;
    replay.kind = SourceConfig::Kind::Replay;
    replay.replayPath = kDemoSession;
    replay.replayRealTime = false;
    return replay;
}

/// Every stroke of a session through the improved pipeline, as accelnav-cli process runs it.
[[nodiscard]] std::vector<dsp::StrokeResult> pipelineStrokes(const io::SessionData& session, const dsp::Calibration& calibration)
{
    dsp::StrokePipeline pipeline(dsp::presetSettings(dsp::Preset::Improved, session.sampleRateHz), calibration);
    std::vector<dsp::StrokeResult> strokes;
    for (const dsp::Sample& s : session.samples)
        if (auto r = pipeline.push(s))
            strokes.push_back(std::move(*r));
    if (auto r = pipeline.finish())
        strokes.push_back(std::move(*r));
    return strokes;
}

/// Settings that record into `dir` and serve OpenIGTLink on a free loopback port.
[[nodiscard]] bool recordAndServe(ui::AppSettings& settings, const QTemporaryDir& dir, quint16& port)
{
    settings.setRecordDirectory(dir.path());
    {
        QTcpServer probe;
        if (!probe.listen(QHostAddress::LocalHost, 0))
            return false;
        port = probe.serverPort();
    }
    settings.setIgtlEnabled(true);
    settings.setIgtlPort(port);
    return true;
}

} // namespace

class TestMainWindow final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void simulatedPointerShowsAFinishedStrokeWithinFifteenSeconds()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        QCOMPARE(int(settings.sourceConfig().kind), int(SourceConfig::Kind::Simulated));   // the default
        MainWindow window(settings);
        window.show();
        window.connectSource(settings.sourceConfig());
        QVERIFY(window.isConnected());
        QTRY_VERIFY_WITH_TIMEOUT(window.strokeModel()->rowCount() >= 1, 15000);

        // The stroke in the table is the one in the trajectory view and the readout.
        const StrokeTableModel& model = *window.strokeModel();
        const double distanceCm = model.data(model.index(0, StrokeTableModel::Distance), StrokeTableModel::kValueRole).toDouble();
        const double uncertaintyCm =
            model.data(model.index(0, StrokeTableModel::Uncertainty), StrokeTableModel::kValueRole).toDouble();
        QVERIFY(window.trajectoryView()->hasStroke());
        QVERIFY(window.trajectoryView()->pathPointCount() > 20);
        const QPointF end = window.trajectoryView()->endPointCm();
        // The view draws P_nx/P_ny; the distance is |P_n(t2)| with z, which is small.
        QVERIFY(std::hypot(end.x(), end.y()) <= distanceCm + 1e-9);
        QVERIFY(std::hypot(end.x(), end.y()) > 0.9 * distanceCm);
        QCOMPARE(window.trajectoryView()->uncertaintyRadiusCm(), uncertaintyCm);
        QVERIFY2(window.readout()->valueText().contains(QLocale().toString(distanceCm, 'f', 2)),
                 qPrintable(window.readout()->valueText()));
        // The simulated pointer draws 3 cm strokes (docs/simulator.md §2).
        QVERIFY2(distanceCm > 1.5 && distanceCm < 4.5, qPrintable(QString::number(distanceCm)));

        // Live plots and link health: samples at 120 Hz, nothing stale.
        QVERIFY(window.livePlots()->heldSamples() > 120);
        QCOMPARE(int(window.linkHealth().state), int(LinkHealth::State::Connected));
        QVERIFY2(std::abs(window.linkHealth().measuredRateHz - 120.0) < 12.0,
                 qPrintable(QString::number(window.linkHealth().measuredRateHz)));
        QVERIFY(window.staleWarningText().isEmpty());
        QVERIFY(window.refresher()->replots() > 10);
        window.disconnectSource();
        QTRY_VERIFY(!window.isConnected());
    }

    void consoleAndCliLiveMeasureTheSameSimulatedStrokes()
    {
        // docs/architecture.md §4.1: with no calibration chosen both apply the simulated
        // device's factory calibration, so the same seed gives the same strokes, alike.
        constexpr int kStrokes = 6;
        constexpr quint64 kSeed = 7;
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.show();
        SourceConfig simulated;
        simulated.simulatorSeed = kSeed;
        simulated.simulatorStrokes = kStrokes;
        simulated.simulatorRealTime = false;
        window.connectSource(simulated);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isConnected(), 30000);
        QCOMPARE(int(window.calibrationStatus()->origin()), int(ui::CalibrationOrigin::SimulatedFactory));
        const StrokeTableModel& model = *window.strokeModel();
        QCOMPARE(model.rowCount(), kStrokes);

        std::ostringstream out;
        std::ostringstream err;
        const int code = cli::run({"live", "--simulate", "--seed", std::to_string(kSeed), "--fast", "--duration", "0.5"}, out, err);
        QVERIFY2(code == 0, err.str().c_str());
        QVERIFY2(err.str().find("factory calibration") != std::string::npos, err.str().c_str());
        QList<QByteArray> lines = QByteArray::fromStdString(out.str()).trimmed().split('\n');
        lines.removeLast();   // the summary line
        QVERIFY2(lines.size() >= kStrokes, qPrintable(QString::number(lines.size())));
        for (int i = 0; i < kStrokes; ++i) {
            const QJsonObject cliStroke = QJsonDocument::fromJson(lines[i]).object();
            const double consoleCm = model.data(model.index(i, StrokeTableModel::Distance), StrokeTableModel::kValueRole).toDouble();
            const double cliCm = cliStroke.value(QStringLiteral("distance_cm")).toDouble();
            // The same stroke (start to the JSON's 1 µs), the same length (its 1e-4 cm rounding).
            QVERIFY(std::abs(cliStroke.value(QStringLiteral("start_s")).toDouble() - model.row(i).startS) < 1e-5);
            QVERIFY2(std::abs(consoleCm - cliCm) < 0.001,
                     qPrintable(QStringLiteral("stroke %1: console %2 cm, cli %3 cm").arg(i + 1).arg(consoleCm).arg(cliCm)));
            // The simulated pointer draws 3 cm strokes (docs/simulator.md §2).
            QVERIFY2(std::abs(cliCm - 3.0) < 0.5, qPrintable(QString::number(cliCm)));
        }
    }

    void fastReplayListsTheSessionsStrokes()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        QString error;
        QVERIFY2(window.loadCalibration(kDemoCalibration, error), qPrintable(error));
        window.show();
        window.connectSource(fastDemoReplay());
        QTRY_COMPARE_WITH_TIMEOUT(window.strokesFinished(), 20, 20000);

        // The same strokes as the pipeline on the file (what accelnav-cli process runs).
        const io::SessionData session = io::readSession(kDemoSession.toStdString());
        dsp::Calibration calibration;
        QVERIFY(!io::readCalibration(kDemoCalibration.toStdString(), calibration));
        std::vector<double> expected;
        for (const dsp::StrokeResult& r : pipelineStrokes(session, calibration))
            expected.push_back(r.distanceCm());
        QCOMPARE(expected.size(), std::size_t(20));
        const StrokeTableModel& model = *window.strokeModel();
        QCOMPARE(model.rowCount(), 20);
        for (int r = 0; r < 20; ++r)
            QVERIFY(std::abs(model.data(model.index(r, StrokeTableModel::Distance), StrokeTableModel::kValueRole).toDouble()
                             - expected[static_cast<std::size_t>(r)])
                    < 1e-9);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isConnected(), 10000);   // the replay finished
        QCOMPARE(int(window.linkHealth().state), int(LinkHealth::State::Finished));
    }

    void calibrationForAnotherDeviceIsFlagged()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.show();
        QVERIFY(window.calibrationStatus()->warningText().contains(QStringLiteral("No calibration")));
        dsp::Calibration demo;
        QVERIFY(!io::readCalibration(kDemoCalibration.toStdString(), demo));
        window.connectSource(SourceConfig{});
        window.setActiveCalibration(demo, kDemoCalibration);
        // "accelnav simulated pointer (64 counts/g)" is the simulated pointer: no warning.
        QVERIFY2(window.calibrationStatus()->warningText().isEmpty(), qPrintable(window.calibrationStatus()->warningText()));
        QVERIFY(window.calibrationStatus()->summaryText().contains(QStringLiteral("accelnav simulated pointer")));
        QVERIFY(window.calibrationStatus()->summaryText().contains(QStringLiteral("full model")));
        dsp::Calibration other = demo;
        other.device = "ZSTAR3 MMA7456L";
        other.rangeG = 4.0;
        window.setActiveCalibration(other, kDemoCalibration);
        const QString warning = window.calibrationStatus()->warningText();
        QVERIFY2(warning.contains(QStringLiteral("ZSTAR3 MMA7456L")) && warning.contains(QStringLiteral("±4 g"))
                     && warning.contains(QStringLiteral("±2 g")),
                 qPrintable(warning));
        QCOMPARE(settings.calibrationPath(), kDemoCalibration);
        window.disconnectSource();
    }

    void staleDataIsShown()
    {
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.show();
        window.connectSource(SourceConfig{});
        LinkHealth health;
        health.state = LinkHealth::State::Stale;
        health.lastSampleAgeS = 3.2;
        window.takeHealth(health);
        QVERIFY2(window.staleWarningText().contains(QStringLiteral("NO DATA")) &&
                     window.staleWarningText().contains(QLocale().toString(3.2, 'f', 1)),
                 qPrintable(window.staleWarningText()));
        health.state = LinkHealth::State::Connected;
        window.takeHealth(health);
        QVERIFY(window.staleWarningText().isEmpty());
        window.disconnectSource();
    }

    void plotHistoryStaysBounded()
    {
        // A minute of 120 Hz blocks of 4 samples: the plots keep the window and a second.
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        settings.setPlotHistoryS(10.0);
        MainWindow window(settings);
        acquisition::LiveBlock block;
        for (int b = 0; b < 60 * 30; ++b) {
            block.tS.clear();
            block.rawG.assign(4, dsp::Vec3(0.0, 0.0, 1.0));
            block.filteredG.assign(4, dsp::Vec3(0.0, 0.0, 1.0));
            block.tilt.assign(4, dsp::Tilt{});
            block.button.assign(4, false);
            for (int k = 0; k < 4; ++k)
                block.tS.push_back((b * 4 + k) / 120.0);
            window.takeBlock(block);
        }
        QVERIFY2(window.livePlots()->heldSamples() <= static_cast<int>(11.0 * 120.0) + 4,
                 qPrintable(QString::number(window.livePlots()->heldSamples())));
        QVERIFY(window.livePlots()->heldSamples() >= static_cast<int>(10.0 * 120.0));
        QCOMPARE(window.livePlots()->latestTimeS(), (60 * 30 * 4 - 1) / 120.0);
    }

    void zstar3StickWithSixteenBoardsShowsStrokesAndLinkTrouble()
    {
        // The pseudo-terminal ZSTAR3 stand-in of the acquisition tests, all 16 boards at 120 Hz.
        QTemporaryDir dir;
        testing::FakeZstar3Stick::Settings stick;
        stick.simulator.strokes = 0;
        stick.boardMask = 0xFFFF;
        testing::FakeZstar3Stick fake(dir.filePath(QStringLiteral("zstar3")).toStdString(), stick);
        QVERIFY2(fake.plug(), fake.error().c_str());
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        MainWindow window(settings);
        window.show();
        SourceConfig serial;
        serial.kind = SourceConfig::Kind::Serial;
        serial.portName = QString::fromStdString(fake.linkPath());
        serial.sensorMask = 0xFFFF;
        window.connectSource(serial);
        QCOMPARE(window.connectedDevice().name, QStringLiteral("ZSTAR3"));
        QTRY_VERIFY_WITH_TIMEOUT(window.strokesFinished() >= 1, 15000);
        QVERIFY(window.trajectoryView()->hasStroke());
        // Board 0 at 120 Hz is plotted; all 16 boards are counted.
        QVERIFY2(std::abs(window.linkHealth().measuredRateHz - 120.0) < 12.0,
                 qPrintable(QString::number(window.linkHealth().measuredRateHz)));
        const double boards = static_cast<double>(window.linkHealth().samples) / window.livePlots()->heldSamples();
        QVERIFY2(boards > 13.0 && boards < 17.5, qPrintable(QString::number(boards)));
        QVERIFY(window.staleWarningText().isEmpty());

        // A stick that goes quiet: the warning shows, and goes when data flows again.
        fake.setStalled(true);
        QTRY_VERIFY_WITH_TIMEOUT(window.staleWarningText().contains(QStringLiteral("NO DATA")), 5000);
        fake.setStalled(false);
        QTRY_VERIFY_WITH_TIMEOUT(window.staleWarningText().isEmpty(), 5000);
        // Pulled out and plugged back: disconnected, then reconnected on the same path.
        fake.unplug();
        QTRY_VERIFY_WITH_TIMEOUT(!window.staleWarningText().isEmpty(), 5000);
        QVERIFY(fake.plug());
        QTRY_VERIFY_WITH_TIMEOUT(window.linkHealth().reconnects >= 1 && window.staleWarningText().isEmpty(), 10000);
        window.disconnectSource();
        QTRY_VERIFY(!window.isConnected());
    }

    void recordingWritesTheSessionAndShowsItsFile()
    {
        QTemporaryDir dir;
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        settings.setRecordDirectory(dir.path());
        MainWindow window(settings);
        window.show();
        window.connectSource(SourceConfig{});
        auto* record = window.findChild<QAction*>(QStringLiteral("recordAction"));
        QVERIFY(record != nullptr);
        record->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window.recordingText().contains(QStringLiteral("samples")), 5000);
        QVERIFY(window.recordingText().contains(QDir::toNativeSeparators(dir.path())));
        QTest::qWait(1500);
        record->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window.recordingText().startsWith(QStringLiteral("saved")), 5000);
        const QStringList files = QDir(dir.path()).entryList({QStringLiteral("accelnav-*.csv")});
        QCOMPARE(files.size(), 1);
        const io::SessionData session = io::readSession(QDir(dir.path()).filePath(files.front()).toStdString());
        QVERIFY(!session.error);
        // About 1.5 s at 120 Hz, with the time it took to start and stop.
        QVERIFY2(session.samples.size() > 120 && session.samples.size() < 1200, qPrintable(QString::number(session.samples.size())));
        QCOMPARE(session.sampleRateHz, 120.0);
        QVERIFY(QString::fromStdString(session.metadata.device).startsWith(QStringLiteral("accelnav simulated pointer")));
        window.disconnectSource();
    }

    void aReferenceIsRecordedChainedDrawnAndServedOverOpenIgtlink()
    {
        constexpr int kStrokes = 4;
        QTemporaryDir dir;
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        quint16 port = 0;
        QVERIFY(recordAndServe(settings, dir, port));
        MainWindow window(settings);
        window.show();
        QVERIFY(window.igtlServer() != nullptr);
        const QString endpoint = QStringLiteral("127.0.0.1:%1").arg(port);
        QVERIFY2(window.igtlStatusText().contains(endpoint + QStringLiteral(" · clients: 0")), qPrintable(window.igtlStatusText()));
        testing::IgtlTestClient client;
        client.connectTo(port);
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(window.igtlStatusText().contains(QStringLiteral("clients: 1")), 10000);

        // Four strokes of the simulated pointer in real time, recorded (as a surgeon would: the
        // recording is open when the reference is set); the reference once two strokes are in.
        window.findChild<QAction*>(QStringLiteral("recordAction"))->setChecked(true);
        double referenceS = -1.0;
        connect(window.navigation(), &acquisition::LiveNavigation::strokeChained, this, [&] {
            if (referenceS < 0.0 && window.strokesFinished() == 2) {
                window.findChild<QAction*>(QStringLiteral("setReferenceAction"))->trigger();
                referenceS = window.navigation()->tracker().referenceS();
            }
        });
        SourceConfig simulated;
        simulated.simulatorStrokes = kStrokes;
        window.connectSource(simulated);
        QTRY_COMPARE_WITH_TIMEOUT(window.strokesFinished(), kStrokes, 40000);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isConnected(), 10000);
        QVERIFY(referenceS > 0.0);

        // The file says where the reference was, and replaying it gives the console's chain.
        const QStringList files = QDir(dir.path()).entryList({QStringLiteral("accelnav-*.csv")});
        QCOMPARE(files.size(), 1);
        QTRY_VERIFY_WITH_TIMEOUT(window.recordingText().startsWith(QStringLiteral("saved")), 5000);
        const io::SessionData recorded = io::readSession(QDir(dir.path()).filePath(files.front()).toStdString());
        QVERIFY(!recorded.error);
        QCOMPARE(recorded.referenceTimesS.size(), std::size_t{1});
        QVERIFY(std::abs(recorded.referenceTimesS.front() - referenceS) <= 1e-6);
        // No calibration was chosen: the simulated pointer's factory calibration, as the console used it.
        QCOMPARE(int(window.calibrationStatus()->origin()), int(ui::CalibrationOrigin::SimulatedFactory));
        const std::vector<dsp::StrokeResult> strokes = pipelineStrokes(recorded, window.activeCalibration());
        QCOMPARE(strokes.size(), std::size_t{kStrokes});
        const std::vector<dsp::ChainedStroke> replayed = dsp::chainStrokes(strokes, recorded.referenceTimesS);
        const dsp::PositionTracker& live = window.navigation()->tracker();
        QVERIFY2((replayed.back().positionM - live.positionM()).norm() < 1e-6,
                 qPrintable(QStringLiteral("%1 vs %2 cm").arg(replayed.back().positionM.norm() * 100).arg(live.positionM().norm() * 100)));
        const int since = live.strokesSinceReference();
        QCOMPARE(replayed.back().number, since);
        const auto after = std::count_if(strokes.begin(), strokes.end(), [&](const dsp::StrokeResult& r) { return r.startS >= referenceS; });
        QCOMPARE(since, static_cast<int>(after));
        // Set when the second stroke's result came: the third and fourth are chained from it.
        QCOMPARE(since, kStrokes - 2);

        // The view: the strokes since the reference, numbered 1…n, and the tip's readout.
        ui::ChainedPathView* view = window.chainedPathView();
        QCOMPARE(view->strokeCount(), since);
        QStringList numbers;
        for (int i = 1; i <= since; ++i)
            numbers << QString::number(i);
        QCOMPARE(view->numberLabels(), numbers);
        QCOMPARE(view->numberLabels(ui::ChainedPathView::Projection::Side), numbers);
        QVERIFY((view->tipCm() - 100.0 * live.positionM()).norm() < 1e-9);
        QVERIFY((view->tipSigmaCm() - 100.0 * live.positionSigmaM()).norm() < 1e-9);
        QVERIFY2(view->readoutText().contains(QStringLiteral("heading not observed")), qPrintable(view->readoutText()));
        QVERIFY2(view->readoutText().contains(QLocale().toString(live.distanceFromReferenceM() * 100.0, 'f', 2)),
                 qPrintable(view->readoutText()));

        // The OpenIGTLink client got every stroke, the last end at the console's tip (mm).
        QTRY_COMPARE_WITH_TIMEOUT(client.strings.size(), std::size_t{kStrokes}, 10000);
        QCOMPARE(client.crcFailures, std::size_t{0});
        const auto end = std::find_if(client.transforms.begin(), client.transforms.end(), [&](const auto& t) {
            return t.messageIndex + 1 == client.strings.back().messageIndex;
        });
        QVERIFY(end != client.transforms.end());
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::abs(static_cast<double>(end->matrix[axis][3]) - live.positionM()[axis] * 1000.0) < 0.01);
        client.abort();
        QTRY_VERIFY_WITH_TIMEOUT(window.igtlStatusText().contains(QStringLiteral("clients: 0")), 10000);
    }

    void sixAxisPointerShowsRatesHeadingPathViewsAndServesProcessPose()
    {
        // The simulated 6-axis pointer (docs/simulator.md §5) with its factory calibration, tip
        // offset included: rates and heading in the plots, the path views, the gyro bias, and
        // at each stroke's end an OpenIGTLink pose that is process --json's on the recording.
        constexpr int kStrokes = 3;
        QTemporaryDir dir;
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        quint16 port = 0;
        QVERIFY(recordAndServe(settings, dir, port));
        MainWindow window(settings);
        window.show();
        testing::IgtlTestClient client;
        client.connectTo(port);
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(window.igtlStatusText().contains(QStringLiteral("clients: 1")), 10000);
        window.findChild<QAction*>(QStringLiteral("recordAction"))->setChecked(true);
        SourceConfig simulated;
        simulated.simulatorSixAxis = true;
        simulated.simulatorSeed = 11;
        simulated.simulatorStrokes = kStrokes;
        simulated.simulatorRealTime = false;
        window.connectSource(simulated);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isConnected(), 60000);
        QCOMPARE(window.strokesFinished(), kStrokes);
        QTRY_VERIFY_WITH_TIMEOUT(window.recordingText().startsWith(QStringLiteral("saved")), 5000);
        const dsp::Calibration factory = window.activeCalibration();
        QVERIFY(factory.tipOffsetCm && factory.gyroBiasDps);

        // The plots, the status bar and the path views.
        QVERIFY(window.livePlots()->showsRates());
        QVERIFY(window.livePlots()->ratePlot()->isVisible());
        QVERIFY(window.livePlots()->ratePlot()->graph(0)->dataCount() > 100);
        QVERIFY(window.livePlots()->headingPoints() >= 1);
        const auto* gyro = window.findChild<QLabel*>(QStringLiteral("gyroBiasStatus"));
        QVERIFY(gyro != nullptr && gyro->isVisible());
        QVERIFY2(gyro->text().startsWith(QStringLiteral("gyro bias x ")), qPrintable(gyro->text()));
        ui::ChainedPathView* view = window.chainedPathView();
        QCOMPARE(view->strokeCount(), kStrokes);
        const QStringList numbers{QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("3")};
        QCOMPARE(view->numberLabels(ui::ChainedPathView::Projection::Top), numbers);
        QCOMPARE(view->numberLabels(ui::ChainedPathView::Projection::Side), numbers);
        QVERIFY2(view->readoutText().contains(QStringLiteral("heading ")) && !view->readoutText().contains(QStringLiteral("not observed")),
                 qPrintable(view->readoutText()));
        // One scale across and within both views, once shown and laid out.
        window.findChild<QTabWidget*>(QStringLiteral("trajectoryTabs"))->setCurrentWidget(view);
        QTest::qWait(300);
        const QPointF top = view->centimetresPerPixel(ui::ChainedPathView::Projection::Top);
        const QPointF side = view->centimetresPerPixel(ui::ChainedPathView::Projection::Side);
        QVERIFY2(std::abs(top.x() - top.y()) < 1e-3 * top.x() && std::abs(top.x() - side.x()) < 1e-3 * top.x()
                     && std::abs(side.x() - side.y()) < 1e-3 * top.x(),
                 qPrintable(QStringLiteral("%1 %2 %3 %4").arg(top.x()).arg(top.y()).arg(side.x()).arg(side.y())));

        // process --json on the recording, with the calibration the console applied.
        const QStringList files = QDir(dir.path()).entryList({QStringLiteral("accelnav-*.csv")});
        QCOMPARE(files.size(), 1);
        const std::string calibrationPath = dir.filePath(QStringLiteral("factory.json")).toStdString();
        QVERIFY(!io::writeCalibration(calibrationPath, factory));
        std::ostringstream out;
        std::ostringstream err;
        const QString resultPath = dir.filePath(QStringLiteral("result.json"));
        const int code = cli::run({"process", QDir(dir.path()).filePath(files.front()).toStdString(), "--calibration",
                                   calibrationPath, "--json", "-o", resultPath.toStdString()}, out, err);
        QVERIFY2(code == 0, err.str().c_str());
        QFile result(resultPath);
        QVERIFY(result.open(QIODevice::ReadOnly));
        const QJsonArray strokes = QJsonDocument::fromJson(result.readAll()).object().value(QStringLiteral("strokes")).toArray();
        QCOMPARE(strokes.size(), kStrokes);
        // The heading plot ends where the pointer rests after its last stroke: that stroke's heading.
        const QCPGraph* heading = window.livePlots()->tiltPlot()->graph(window.livePlots()->tiltPlot()->graphCount() - 1);
        QVERIFY(heading->valueAxis() == window.livePlots()->tiltPlot()->yAxis2);
        const double lastHeadingDeg = (heading->data()->constEnd() - 1)->value;
        const double strokeHeadingDeg = strokes.at(kStrokes - 1).toObject().value(QStringLiteral("heading_deg")).toDouble();
        QVERIFY2(std::abs(std::remainder(lastHeadingDeg - strokeHeadingDeg, 360.0)) < 0.5,
                 qPrintable(QStringLiteral("plot %1°, stroke %2°").arg(lastHeadingDeg).arg(strokeHeadingDeg)));

        // Each stroke's result string is preceded by the tip's pose at its end.
        QTRY_COMPARE_WITH_TIMEOUT(client.strings.size(), std::size_t{kStrokes}, 10000);
        for (int k = 0; k < kStrokes; ++k) {
            const std::size_t stringIndex = client.strings[static_cast<std::size_t>(k)].messageIndex;
            const auto end = std::find_if(client.transforms.begin(), client.transforms.end(),
                                          [&](const auto& t) { return t.messageIndex + 1 == stringIndex; });
            QVERIFY(end != client.transforms.end());
            const QJsonObject stroke = strokes.at(k).toObject();
            const QJsonArray position = stroke.value(QStringLiteral("position_cm")).toArray();
            const QJsonArray q = stroke.value(QStringLiteral("orientation_end")).toArray();
            QCOMPARE(q.size(), 4);
            const dsp::Mat3 rotation =
                Eigen::Quaterniond(q.at(0).toDouble(), q.at(1).toDouble(), q.at(2).toDouble(), q.at(3).toDouble()).toRotationMatrix();
            for (int row = 0; row < 3; ++row) {
                QVERIFY2(std::abs(static_cast<double>(end->matrix[static_cast<std::size_t>(row)][3]) - position.at(row).toDouble() * 10.0) < 0.01,
                         qPrintable(QStringLiteral("stroke %1 axis %2: %3 mm vs %4 cm").arg(k).arg(row)
                                        .arg(static_cast<double>(end->matrix[static_cast<std::size_t>(row)][3])).arg(position.at(row).toDouble())));
                for (int column = 0; column < 3; ++column)
                    QVERIFY2(std::abs(static_cast<double>(end->matrix[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)]) - rotation(row, column)) < 1e-6,
                             qPrintable(QStringLiteral("stroke %1 R(%2,%3)").arg(k).arg(row).arg(column)));
            }
        }
        client.abort();

        // An accelerometer-only pointer after it: no rate plot, no heading, no gyro bias.
        SourceConfig accelerometerOnly;
        accelerometerOnly.simulatorStrokes = 1;
        accelerometerOnly.simulatorRealTime = false;
        window.connectSource(accelerometerOnly);
        QTRY_VERIFY_WITH_TIMEOUT(!window.isConnected(), 30000);
        QVERIFY(!window.livePlots()->showsRates());
        QVERIFY(!window.livePlots()->ratePlot()->isVisible());
        QCOMPARE(window.livePlots()->headingPoints(), 0);
        QVERIFY(!gyro->isVisible());
        QVERIFY2(view->readoutText().contains(QStringLiteral("heading not observed")), qPrintable(view->readoutText()));
    }

    void sourceAndSettingsAreRemembered()
    {
        test::TestSettings store;
        {
            ui::AppSettings settings(*store.store);
            MainWindow window(settings);
            SourceConfig c;
            c.kind = SourceConfig::Kind::Serial;
            c.portName = QStringLiteral("/dev/ttyACM7");
            c.protocol = SourceConfig::Protocol::Line;
            c.baud = 57600;
            window.sourcePanel()->setConfig(c);
            window.close();
        }
        store.store->sync();
        QSettings reread(store.dir.filePath(QStringLiteral("accelnav.ini")), QSettings::IniFormat);
        ui::AppSettings settings(reread);
        const SourceConfig c = settings.sourceConfig();
        QCOMPARE(int(c.kind), int(SourceConfig::Kind::Serial));
        QCOMPARE(c.portName, QStringLiteral("/dev/ttyACM7"));
        QCOMPARE(int(c.protocol), int(SourceConfig::Protocol::Line));
        QCOMPARE(c.baud, 57600);
        MainWindow again(settings);
        QCOMPARE(again.sourcePanel()->config().portName, QStringLiteral("/dev/ttyACM7"));
        QCOMPARE(again.sourcePanel()->config().baud, 57600);
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_main_window.moc"
