// accelnav-cli live and record, run in-process: one JSON line per stroke and a summary line,
// the same distances as `process` on the recorded file, exit codes, and Ctrl-C.

#include "acquisition/simulated_source.h"
#include "acquisition_test_support.h"
#include "cli/cli.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "fake_zstar3_stick.h"
#include "igtl_test_client.h"
#include "io/calibration_file.h"
#include "io/result_file.h"
#include "io/session_reader.h"
#include "io/session_writer.h"

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTcpServer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>
#include <QElapsedTimer>
#include <QTimer>

#include <Eigen/Geometry>

#include <signal.h>

#include <sstream>

using namespace accelnav;
using accelnav::testing::FakeZstar3Stick;

namespace {

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
    [[nodiscard]] QList<QByteArray> lines() const { return QByteArray::fromStdString(out).trimmed().split('\n'); }
    [[nodiscard]] QJsonObject summary() const { return QJsonDocument::fromJson(lines().back()).object(); }
    /// The stroke lines (all but the summary), as process's "strokes" array would hold them.
    [[nodiscard]] QJsonArray strokes() const
    {
        QJsonArray objects;
        const QList<QByteArray> all = lines();
        for (qsizetype i = 0; i + 1 < all.size(); ++i)
            objects.append(QJsonDocument::fromJson(all[i]).object());
        return objects;
    }
};

[[nodiscard]] CliRun runCli(const std::vector<std::string>& args)
{
    std::ostringstream out;
    std::ostringstream err;
    CliRun run;
    run.exitCode = cli::run(args, out, err);
    run.out = out.str();
    run.err = err.str();
    return run;
}

/// A simulated session and its device's true calibration, as files; with shortPress, a
/// 33 ms press of the button alone half way between the first two strokes' presses.
void writeSimulation(const QTemporaryDir& dir, int strokes, std::string& session, std::string& calibrationPath,
                     bool shortPress = false)
{
    session = dir.filePath(QStringLiteral("session.csv")).toStdString();
    calibrationPath = dir.filePath(QStringLiteral("calibration.json")).toStdString();
    dsp::PointerSimulator simulator(testing::shortSimulation(strokes, 31));
    std::vector<dsp::Sample> samples;
    dsp::Sample s;
    while (simulator.next(s))
        samples.push_back(s);
    if (shortPress) {
        QVERIFY(simulator.strokes().size() >= 2);
        const double pressS = 0.5 * (simulator.strokes()[0].releaseS + simulator.strokes()[1].pressS);
        for (dsp::Sample& sample : samples)
            sample.button = sample.button || (sample.tS >= pressS && sample.tS < pressS + 0.033);
    }
    io::SessionWriter writer;
    io::SessionMetadata metadata;
    metadata.sampleRateHz = 120.0;
    metadata.rangeG = 2.0;
    QVERIFY(!writer.open(session, metadata));
    for (const dsp::Sample& sample : samples)
        QVERIFY(!writer.write(sample));
    QVERIFY(!writer.close());
    dsp::Calibration calibration = simulator.device().trueCalibration();
    QVERIFY(!io::writeCalibration(calibrationPath, calibration));
}

/// The stroke objects of `process --json`.
[[nodiscard]] QJsonArray processedStrokes(const std::string& session, const std::string& calibration)
{
    const std::string result = session + ".result.json";
    const CliRun run = runCli({"process", session, "--calibration", calibration, "--json", "-o", result});
    QFile file(QString::fromStdString(result));
    if (run.exitCode != 0 || !file.open(QIODevice::ReadOnly))
        return {};
    return QJsonDocument::fromJson(file.readAll()).object().value(QStringLiteral("strokes")).toArray();
}

/// A loopback port nothing listens on right now.
[[nodiscard]] quint16 freePort()
{
    QTcpServer probe;
    if (!probe.listen(QHostAddress::LocalHost, 0))
        return 0;
    return probe.serverPort();
}

/// The translations (mm) of the matrices Debian's ReceiveClient printed with igtl::PrintMatrix.
[[nodiscard]] std::vector<dsp::Vec3> printedTranslations(const QByteArray& stdoutText)
{
    std::vector<dsp::Vec3> out;
    const QList<QByteArray> lines = stdoutText.split('\n');
    for (qsizetype i = 0; i + 5 < lines.size(); ++i) {
        if (!lines[i].startsWith("=====") || !lines[i + 5].startsWith("====="))
            continue;
        dsp::Vec3 t;
        bool ok = true;
        for (int r = 0; r < 3 && ok; ++r) {
            const QList<QByteArray> cells = lines[i + 1 + r].split(',');
            ok = cells.size() == 4;
            if (ok)
                t[r] = cells[3].trimmed().toDouble(&ok);
        }
        if (ok)
            out.push_back(t);
        i += 5;
    }
    return out;
}

/// A simulated 6-axis session (docs/simulator.md §5) with the device's calibration and its
/// pivot-fitted tip offset, as files; empty strings when a command failed.
void writeSixAxisSimulation(const QTemporaryDir& dir, std::string& session, std::string& calibrationPath)
{
    const std::string out = dir.path().toStdString();
    const CliRun simulate = runCli({"simulate", "--scenario", "imu-square", "--strokes", "4", "--seed", "3", "-o", out});
    QVERIFY2(simulate.exitCode == 0, simulate.err.c_str());
    calibrationPath = out + "/tip_calibration.json";
    const CliRun pivot = runCli({"pivot", out + "/pivot_session.csv", "--calibration", out + "/calibration.json", "-o",
                                 calibrationPath});
    QVERIFY2(pivot.exitCode == 0, pivot.err.c_str());
    session = out + "/session.csv";
}

/// The rotation matrix of a [w, x, y, z] JSON quaternion.
[[nodiscard]] dsp::Mat3 rotationOf(const QJsonArray& wxyz)
{
    return Eigen::Quaterniond(wxyz[0].toDouble(), wxyz[1].toDouble(), wxyz[2].toDouble(), wxyz[3].toDouble())
        .normalized()
        .toRotationMatrix();
}

} // namespace

class TestCliLive final : public QObject {
    Q_OBJECT

private slots:
    void liveReplayPrintsOneJsonLinePerStrokeLikeProcess()
    {
        QTemporaryDir dir;
        std::string session;
        std::string calibration;
        writeSimulation(dir, 3, session, calibration);
        const QJsonArray processed = processedStrokes(session, calibration);
        QCOMPARE(processed.size(), 3);

        const CliRun run = runCli({"live", "--replay", session, "--fast", "--calibration", calibration});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QCOMPARE(run.lines().size(), 4);   // three strokes and the summary
        QCOMPARE(run.strokes(), processed);   // the stroke objects of docs/formats.md §5, as `process` prints them
        const QJsonObject summary = run.summary();
        QCOMPARE(summary.value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-live-summary"));
        QCOMPARE(summary.value(QStringLiteral("strokes")).toInt(), 3);
        QCOMPARE(summary.value(QStringLiteral("samples")).toInteger(), qint64(io::readSession(session).samples.size()));
        QCOMPARE(summary.value(QStringLiteral("bad_frames")).toInt(), 0);
        QCOMPARE(summary.value(QStringLiteral("reconnects")).toInt(), 0);
        const double streamS = summary.value(QStringLiteral("stream_duration_s")).toDouble();
        const std::vector<dsp::Sample> samples = io::readSession(session).samples;
        QVERIFY(std::abs(streamS - (samples.back().tS - samples.front().tS)) < 1e-6);
    }

    void aPressTooShortToMeasureIsCountedInTheSummaryAsProcessWarns()
    {
        // Issue: a 33 ms press gave no stroke and no word. live's summary counts it, process warns.
        QTemporaryDir dir;
        std::string session;
        std::string calibration;
        writeSimulation(dir, 3, session, calibration, true);
        const CliRun run = runCli({"live", "--replay", session, "--fast", "--calibration", calibration});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QCOMPARE(run.summary().value(QStringLiteral("strokes")).toInt(), 3);
        QCOMPARE(run.summary().value(QStringLiteral("press_too_short")).toInt(), 1);
        const std::string result = dir.filePath(QStringLiteral("result.json")).toStdString();
        const CliRun processed = runCli({"process", session, "--calibration", calibration, "--json", "-o", result});
        QVERIFY2(processed.exitCode == 0, processed.err.c_str());
        QFile file(QString::fromStdString(result));
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject document = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(document.value(QStringLiteral("strokes")).toArray().size(), 3);
        const QJsonArray warnings = document.value(QStringLiteral("warnings")).toArray();
        QVERIFY2(std::any_of(warnings.begin(), warnings.end(),
                             [](const QJsonValue& w) { return w.toString().startsWith(QStringLiteral("press-too-short: 1 button press ")); }),
                 qPrintable(QJsonDocument(warnings).toJson()));

        // Without the short press the count is 0, not absent.
        QTemporaryDir clean;
        writeSimulation(clean, 3, session, calibration);
        const CliRun cleanRun = runCli({"live", "--replay", session, "--fast", "--calibration", calibration});
        QCOMPARE(cleanRun.summary().value(QStringLiteral("press_too_short")).toInt(-1), 0);
    }

    void liveIgtlServesTheChainedPositionsOfProcessToIndependentClients()
    {
        QTemporaryDir dir;
        std::string session;
        std::string calibration;
        writeSimulation(dir, 3, session, calibration);
        const QJsonArray processed = processedStrokes(session, calibration);
        QCOMPARE(processed.size(), 3);
        const quint16 port = freePort();
        QVERIFY(port != 0);

        // Three clients: one that talks like 3D Slicer (a v2 STATUS and an unknown request first,
        // unpacking with libOpenIGTLink), and two of Debian's ReceiveClient, one killed mid-stream.
        testing::IgtlTestClient slicer;
        connect(&slicer.socket(), &QTcpSocket::connected, this, [&slicer] {
            slicer.send(testing::slicerLikeV2Status()
                        + testing::rawIgtlMessage(1, "PLUS_REQUEST", "Plus", QByteArray(300, '[')));
        });
        QProcess keeper;
        QProcess victim;
        const QStringList where = {QStringLiteral("127.0.0.1"), QString::number(port)};
        QTimer::singleShot(500, this, [&] {
            slicer.connectTo(port);
            keeper.start(QStringLiteral(ACCELNAV_IGTL_RECEIVE_CLIENT), where);
            victim.start(QStringLiteral(ACCELNAV_IGTL_RECEIVE_CLIENT), where);
        });
        std::int64_t killedAtNs = 0;
        QTimer::singleShot(3000, this, [&] {
            ::kill(static_cast<pid_t>(victim.processId()), SIGKILL);
            killedAtNs = testing::steadyNowNsForTests();
        });
        const CliRun run = runCli({"live", "--replay", session, "--calibration", calibration, "--igtl",
                                   std::to_string(port)});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(keeper.waitForFinished(10000) || (keeper.kill(), keeper.waitForFinished(5000)));
        victim.waitForFinished(5000);
        QVERIFY(killedAtNs > 0);

        // The acquisition did not notice: every stroke, as `process` has it, chained position included.
        const QList<QByteArray> lines = run.lines();
        QCOMPARE(lines.size(), 4);
        for (int i = 0; i < 3; ++i)
            QCOMPARE(QJsonDocument::fromJson(lines[i]).object(), processed[i].toObject());
        const QJsonObject summary = run.summary();
        QCOMPARE(summary.value(QStringLiteral("igtl_clients")).toInt(), 3);
        QCOMPARE(summary.value(QStringLiteral("igtl_clients_dropped")).toInt(), 0);
        QVERIFY2(run.err.find("listening on 127.0.0.1:" + std::to_string(port) + " (this machine only)") != std::string::npos,
                 run.err.c_str());
        QVERIFY(run.err.find("sent STATUS (header version 2") != std::string::npos);
        QVERIFY(run.err.find("sent PLUS_REQUEST") != std::string::npos);

        // The Slicer-like client: CRCs check, one StrokeResult per stroke equal to process's object,
        // and just before each, the compensated end: position_cm × 10 within 0.01 mm.
        // (What the server sent last may still be on its way into this process.)
        QTRY_COMPARE_WITH_TIMEOUT(slicer.strings.size(), std::size_t{3}, 10000);
        QCOMPARE(slicer.crcFailures, std::size_t{0});
        QVERIFY(slicer.statuses.size() >= 1);
        for (std::size_t i = 0; i < 3; ++i) {
            const QJsonObject expected = processed[static_cast<qsizetype>(i)].toObject();
            const QJsonObject got = QJsonDocument::fromJson(QByteArray::fromStdString(slicer.strings[i].text)).object();
            QCOMPARE(got, expected);
            const auto end = std::find_if(slicer.transforms.begin(), slicer.transforms.end(), [&](const auto& t) {
                return t.messageIndex + 1 == slicer.strings[i].messageIndex;
            });
            QVERIFY(end != slicer.transforms.end());
            QCOMPARE(end->deviceName, std::string("StylusTipToReference"));
            const QJsonArray positionCm = expected.value(QStringLiteral("position_cm")).toArray();
            for (int axis = 0; axis < 3; ++axis) {
                const double errorMm = std::abs(static_cast<double>(end->matrix[axis][3]) - positionCm[axis].toDouble() * 10.0);
                QVERIFY2(errorMm <= 0.01, qPrintable(QStringLiteral("stroke %1 axis %2: %3 mm").arg(i).arg(axis).arg(errorMm)));
            }
        }
        // At the configured rate (30 Hz) over the run, a few stroke-end extras aside.
        const double spanS = static_cast<double>(slicer.transforms.back().receivedSteadyNs - slicer.transforms.front().receivedSteadyNs) * 1e-9;
        const double rateHz = static_cast<double>(slicer.transforms.size() - 1) / spanS;
        qInfo("StylusTipToReference: %zu transforms in %.2f s, %.1f Hz", slicer.transforms.size(), spanS, rateHz);
        QVERIFY2(rateHz > 24.0 && rateHz < 33.0, qPrintable(QString::number(rateHz)));
        // It kept receiving after the other client was killed.
        QVERIFY(slicer.transforms.back().receivedSteadyNs > killedAtNs + 2'000'000'000LL);

        // Debian's ReceiveClient: every TRANSFORM it received passed its CRC check (it prints the
        // matrix only then), and it saw each stroke's end position and StrokeResult.
        const QByteArray keeperOut = keeper.readAllStandardOutput();
        const QByteArray keeperErr = keeper.readAllStandardError();
        const std::vector<dsp::Vec3> printed = printedTranslations(keeperOut);
        const qsizetype received = keeperErr.count("Receiving TRANSFORM data type.");
        QVERIFY2(received > 100, qPrintable(QString::number(received)));
        QCOMPARE(static_cast<qsizetype>(printed.size()), received);
        QList<QByteArray> stringLines;
        for (const QByteArray& line : keeperErr.split('\n'))
            if (line.contains("String: {"))
                stringLines.append(line);
        QCOMPARE(stringLines.size(), 3);
        for (int i = 0; i < 3; ++i) {
            const QByteArray json = stringLines[i].mid(stringLines[i].indexOf('{'));
            const QJsonObject o = QJsonDocument::fromJson(json).object();
            QCOMPARE(o.value(QStringLiteral("distance_cm")).toDouble(), processed[i].toObject().value(QStringLiteral("distance_cm")).toDouble());
            const QJsonArray positionCm = o.value(QStringLiteral("position_cm")).toArray();
            const dsp::Vec3 expectedMm(positionCm[0].toDouble() * 10.0, positionCm[1].toDouble() * 10.0, positionCm[2].toDouble() * 10.0);
            // PrintMatrix shows 6 significant digits: well within 0.01 mm for these.
            const bool seen = std::any_of(printed.begin(), printed.end(), [&](const dsp::Vec3& t) { return (t - expectedMm).cwiseAbs().maxCoeff() <= 0.01; });
            QVERIFY2(seen, qPrintable(QStringLiteral("stroke %1 end not among the printed transforms").arg(i)));
        }
    }

    void liveReplayOfASixAxisSessionPrintsTheStrokesOfProcess()
    {
        QTemporaryDir dir;
        std::string session;
        std::string calibration;
        writeSixAxisSimulation(dir, session, calibration);
        const QJsonArray processed = processedStrokes(session, calibration);
        QCOMPARE(processed.size(), 4);

        const CliRun run = runCli({"live", "--replay", session, "--fast", "--calibration", calibration});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        const QList<QByteArray> lines = run.lines();
        QCOMPARE(lines.size(), 5);   // four strokes and the summary
        // The same pipeline on the same samples: the printed objects are equal, field for field.
        QCOMPARE(run.strokes(), processed);
        for (int i = 0; i < 4; ++i) {
            const QJsonObject expected = processed[i].toObject();
            QVERIFY(expected.contains(QStringLiteral("heading_deg")));
            QCOMPARE(expected.value(QStringLiteral("orientation_end")).toArray().size(), 4);
            QVERIFY(expected.contains(QStringLiteral("position_cm")));
        }
        // The square turns the pointer by up to 180° about its tip between sides: the live headings
        // are the filter's, not an accelerometer's 0.
        double largestHeadingDeg = 0.0;
        for (int i = 0; i < 4; ++i)
            largestHeadingDeg = std::max(largestHeadingDeg, std::abs(QJsonDocument::fromJson(lines[i]).object().value(QStringLiteral("heading_deg")).toDouble()));
        QVERIFY2(largestHeadingDeg > 90.0, qPrintable(QString::number(largestHeadingDeg)));
    }

    void liveIgtlSendsTheFullPoseOfASixAxisPointerAtEachStrokeEnd()
    {
        QTemporaryDir dir;
        std::string session;
        std::string calibration;
        writeSixAxisSimulation(dir, session, calibration);
        const QJsonArray processed = processedStrokes(session, calibration);
        QCOMPARE(processed.size(), 4);
        const quint16 port = freePort();
        QVERIFY(port != 0);

        testing::IgtlTestClient client;
        QTimer::singleShot(300, this, [&] { client.connectTo(port); });
        const CliRun run = runCli({"live", "--replay", session, "--calibration", calibration, "--igtl",
                                   std::to_string(port)});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QTRY_COMPARE_WITH_TIMEOUT(client.strings.size(), std::size_t{4}, 10000);
        QCOMPARE(client.crcFailures, std::size_t{0});
        double largestRotationError = 0.0;
        for (std::size_t i = 0; i < 4; ++i) {
            const QJsonObject expected = processed[static_cast<qsizetype>(i)].toObject();
            const QJsonObject got = QJsonDocument::fromJson(QByteArray::fromStdString(client.strings[i].text)).object();
            QCOMPARE(got, expected);   // the StrokeResult STRING, heading_deg and orientation_end included
            const auto end = std::find_if(client.transforms.begin(), client.transforms.end(), [&](const auto& t) {
                return t.messageIndex + 1 == client.strings[i].messageIndex;
            });
            QVERIFY(end != client.transforms.end());
            QCOMPARE(end->deviceName, std::string("StylusTipToReference"));
            const QJsonArray positionCm = expected.value(QStringLiteral("position_cm")).toArray();
            for (int axis = 0; axis < 3; ++axis) {
                const double errorMm = std::abs(static_cast<double>(end->matrix[axis][3]) - positionCm[axis].toDouble() * 10.0);
                QVERIFY2(errorMm <= 0.01, qPrintable(QStringLiteral("stroke %1 axis %2: %3 mm").arg(i).arg(axis).arg(errorMm)));
            }
            // The full orientation, heading included: the rotation of orientation_end (printed to
            // 1e-9 per component), sent as float32 (1e-7 of a unit entry).
            const dsp::Mat3 rotation = rotationOf(expected.value(QStringLiteral("orientation_end")).toArray());
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 3; ++c)
                    largestRotationError = std::max(
                        largestRotationError,
                        std::abs(static_cast<double>(end->matrix[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) - rotation(r, c)));
        }
        QVERIFY2(largestRotationError <= 1e-6, qPrintable(QString::number(largestRotationError)));
    }

    void livePortReportsTheDistancesOfProcessOnTheRecordedFile()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(2, 41);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const std::string calibration = dir.filePath(QStringLiteral("cal.json")).toStdString();
        QVERIFY(!io::writeCalibration(calibration, fake.device().trueCalibration()));
        const std::string recorded = dir.filePath(QStringLiteral("live.csv")).toStdString();

        // Two strokes of ~2.6 s at 4× take ~1.3 s; the live run lasts longer than that.
        const CliRun run = runCli({"live", "--port", fake.linkPath(), "--duration", "3", "--calibration", calibration,
                                   "-o", recorded});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(fake.streamEnded());
        const QList<QByteArray> lines = run.lines();
        QCOMPARE(lines.size(), 3);
        const QJsonArray processed = processedStrokes(recorded, calibration);
        QCOMPARE(processed.size(), 2);
        for (int i = 0; i < 2; ++i) {
            const QJsonObject live = QJsonDocument::fromJson(lines[i]).object();
            QCOMPARE(live.value(QStringLiteral("distance_cm")).toDouble(),
                     processed[i].toObject().value(QStringLiteral("distance_cm")).toDouble());
            QCOMPARE(live.value(QStringLiteral("displacement_cm")), processed[i].toObject().value(QStringLiteral("displacement_cm")));
            // The file holds the times to 1 µs (docs/formats.md §2.5: 6 decimals), the live run had them exactly.
            for (const char* key : {"start_s", "end_s", "duration_s"})
                QVERIFY(std::abs(live.value(QLatin1String(key)).toDouble() - processed[i].toObject().value(QLatin1String(key)).toDouble()) <= 2e-6);
        }
        QCOMPARE(run.summary().value(QStringLiteral("samples")).toInteger(), qint64(fake.sentSampleCount()));
        QCOMPARE(qint64(io::readSession(recorded).samples.size()), qint64(fake.sentSampleCount()));
    }

    void aPortThatNeverOpensExitsWithOne_data()
    {
        QTest::addColumn<QString>("command");
        QTest::newRow("live") << QStringLiteral("live");
        QTest::newRow("record") << QStringLiteral("record");
    }

    void aPortThatNeverOpensExitsWithOne()
    {
        QFETCH(QString, command);
        QTemporaryDir dir;
        const std::string out = dir.filePath(QStringLiteral("never.csv")).toStdString();
        // Within --duration (or 5 s) the path never appears.
        std::vector<std::string> args = {command.toStdString(), "--port", "/nonexistent/ttyACCELNAV", "--duration", "0.5"};
        if (command == QStringLiteral("record"))
            args.insert(args.end(), {"-o", out});
        const CliRun run = runCli(args);
        QCOMPARE(run.exitCode, cli::kExitFailed);
        QVERIFY2(run.err.find("/nonexistent/ttyACCELNAV") != std::string::npos, run.err.c_str());
        QVERIFY(run.err.find("could not connect") != std::string::npos);
        QVERIFY(run.err.find("cannot open") != std::string::npos);   // the port's own reason
    }

    void aPortThatAppearsLateIsFoundByTheRetries()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "late"), stick);
        const std::string recorded = dir.filePath(QStringLiteral("late.csv")).toStdString();
        QTimer::singleShot(500, [&fake] { QVERIFY(fake.plug()); });   // plugged in after the command started
        const CliRun run = runCli({"record", "--port", fake.linkPath(), "--duration", "2.5", "-o", recorded});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(run.err.find("cannot open") != std::string::npos);   // the first attempt was reported
        const io::SessionData data = io::readSession(recorded);
        QVERIFY(!data.error);
        QCOMPARE(data.samples.size(), fake.sentSampleCount());
        QVERIFY(data.samples.size() > 100);
    }

    void recordToAnUnwritableFileExitsWithOneNamingIt()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());
        const std::string target = dir.filePath(QStringLiteral("missing/dir/rec.csv")).toStdString();
        const CliRun run = runCli({"record", "--port", fake.linkPath(), "--duration", "5", "-o", target});
        QCOMPARE(run.exitCode, cli::kExitFailed);
        QVERIFY2(run.err.find(target) != std::string::npos, run.err.c_str());
        QVERIFY(run.err.find("No such file or directory") != std::string::npos);
    }

    void unreadableInputIsAUsageError_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        QTest::newRow("missing replay file") << QStringList{QStringLiteral("live"), QStringLiteral("--replay"), QStringLiteral("/nonexistent/s.csv")}
                                             << QStringLiteral("/nonexistent/s.csv");
        QTest::newRow("bad replay file") << QStringList{QStringLiteral("live"), QStringLiteral("--replay"),
                                                        QStringLiteral(ACCELNAV_TEST_FIXTURES "/sessions/missing_header.csv")}
                                         << QStringLiteral("missing_header.csv");
        QTest::newRow("missing calibration") << QStringList{QStringLiteral("live"), QStringLiteral("--simulate"),
                                                            QStringLiteral("--calibration"), QStringLiteral("/nonexistent/c.json")}
                                             << QStringLiteral("/nonexistent/c.json");
    }

    void unreadableInputIsAUsageError()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        std::vector<std::string> argv;
        for (const QString& a : args)
            argv.push_back(a.toStdString());
        const CliRun run = runCli(argv);
        QCOMPARE(run.exitCode, cli::kExitUsage);
        QVERIFY2(run.err.find(named.toStdString()) != std::string::npos, run.err.c_str());
    }

    void aReplayThatStopsParsingExitsWithTwoAfterItsStrokes()
    {
        const std::string path = ACCELNAV_TEST_FIXTURES "/sessions/decreasing_time.csv";
        const CliRun run = runCli({"live", "--replay", path, "--fast"});
        QCOMPARE(run.exitCode, cli::kExitUsage);
        QVERIFY2(run.err.find("decreasing_time.csv:") != std::string::npos, run.err.c_str());
        QCOMPARE(run.summary().value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-live-summary"));
    }

    void sigintEndsALiveRunCleanly()
    {
        QTemporaryDir dir;
        const std::string recorded = dir.filePath(QStringLiteral("sim.csv")).toStdString();
        struct sigaction before {};
        QCOMPARE(::sigaction(SIGINT, nullptr, &before), 0);
        // The handler only writes to a pipe; the event loop turns it into a stop.
        QTimer::singleShot(600, [] { ::raise(SIGINT); });
        const CliRun run = runCli({"live", "--simulate", "-o", recorded});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(run.err.find("interrupted") != std::string::npos);
        const qint64 samples = run.summary().value(QStringLiteral("samples")).toInteger();
        QVERIFY(samples > 0);
        const io::SessionData data = io::readSession(recorded);
        QVERIFY(!data.error);
        QCOMPARE(qint64(data.samples.size()), samples);
        // The handler is gone afterwards: the one from before is back.
        struct sigaction after {};
        QCOMPARE(::sigaction(SIGINT, nullptr, &after), 0);
        QVERIFY(after.sa_handler == before.sa_handler);
    }

    void liveSimulateSixAxisGivesTheStrokesOfProcessOnItsRecording()
    {
        QTemporaryDir dir;
        const std::string recorded = dir.filePath(QStringLiteral("sim6.csv")).toStdString();
        const CliRun run = runCli({"live", "--simulate", "--six-axis", "--seed", "5", "--strokes", "4", "--fast", "-o", recorded});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(run.err.find("factory calibration") != std::string::npos);
        const QList<QByteArray> lines = run.lines();
        QCOMPARE(lines.size(), 5);   // four strokes and the summary

        // The factory calibration the run applied is the one place that decides it; as a file
        // (JSON keeps every double), for process.
        acquisition::SourceConfig config;
        config.simulatorSeed = 5;
        config.simulatorStrokes = 4;
        config.simulatorSixAxis = true;
        const std::optional<dsp::Calibration> factory = acquisition::SimulatedSource::factoryCalibrationFor(config, dsp::Calibration{});
        QVERIFY(factory && factory->tipOffsetCm && factory->gyroBiasDps);
        const dsp::ImuPointerSimulator truth(acquisition::SimulatedSource::settingsFrom(config).imu);
        QVERIFY((*factory->tipOffsetCm - truth.tipOffsetCm()).norm() == 0.0);   // the simulator's own tip offset
        const std::string calibration = dir.filePath(QStringLiteral("factory.json")).toStdString();
        QVERIFY(!io::writeCalibration(calibration, *factory));

        const io::SessionData session = io::readSession(recorded);
        QVERIFY(!session.error);
        QCOMPARE(session.metadata.sampleRateHz.value_or(0.0), 200.0);
        QCOMPARE(session.metadata.gyroRangeDps.value_or(0.0), 2000.0);
        QVERIFY(!session.samples.empty() && session.samples.front().hasGyro);
        QCOMPARE(run.summary().value(QStringLiteral("samples")).toInteger(), qint64(session.samples.size()));

        const QJsonArray processed = processedStrokes(recorded, calibration);
        QCOMPARE(processed.size(), 4);
        dsp::ImuPointerSimulator lengths(acquisition::SimulatedSource::settingsFrom(config).imu);
        dsp::Sample s;
        while (lengths.next(s)) {
        }
        QCOMPARE(lengths.strokes().size(), std::size_t{4});
        for (int i = 0; i < 4; ++i) {
            const QJsonObject stroke = QJsonDocument::fromJson(lines[i]).object();
            // The same pipeline on the same samples (the source gives them at the file's resolution):
            // equal field for field, the filter's heading and orientation included.
            QCOMPARE(stroke, processed[i].toObject());
            QVERIFY(stroke.contains(QStringLiteral("heading_deg")));
            QCOMPARE(stroke.value(QStringLiteral("orientation_end")).toArray().size(), 4);
            // 2–5 cm strokes measured through the tip's lever arm (issue acceptance: none off by 0.5 cm).
            const double errorCm = stroke.value(QStringLiteral("distance_cm")).toDouble() - lengths.strokes()[static_cast<std::size_t>(i)].lengthCm;
            QVERIFY2(std::abs(errorCm) < 0.5, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(i).arg(errorCm)));
        }
    }

    void liveSimulateSixAxisNeedsTheSimulator()
    {
        const CliRun run = runCli({"live", "--replay", "x.csv", "--six-axis"});
        QCOMPARE(run.exitCode, cli::kExitUsage);
        QVERIFY2(run.err.find("--six-axis is an option of --simulate") != std::string::npos, run.err.c_str());
    }

    void liveSimulateRunsForTheGivenDuration()
    {
        QElapsedTimer clock;
        clock.start();
        const CliRun run = runCli({"live", "--simulate", "--duration", "0.5"});
        QVERIFY2(run.exitCode == 0, run.err.c_str());
        QVERIFY(clock.elapsed() >= 500);
        const QJsonObject summary = run.summary();
        QCOMPARE(summary.value(QStringLiteral("source")).toString(), QStringLiteral("simulated pointer"));
        QVERIFY(summary.value(QStringLiteral("samples")).toInteger() > 0);
    }
};

QTEST_GUILESS_MAIN(TestCliLive)
#include "tst_cli_live.moc"
