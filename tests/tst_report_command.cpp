// accelnav-cli report as a user runs it (a child process): the "accelnav-report" JSON
// shape, its numbers against `process --json` of each session computed here, the seed's
// appendix row, the CSV tables and the PDF (on a headless machine, with nothing but
// accelnav's own messages), usage errors and the exit codes.

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

struct Result {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

Result runCli(const QStringList& args, const QProcessEnvironment& environment = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(environment);
    p.start(QStringLiteral(ACCELNAV_CLI), args);
    Result r;
    if (!p.waitForFinished(300000) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

QJsonObject parse(const QByteArray& json)
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    return error.error == QJsonParseError::NoError ? doc.object() : QJsonObject();
}

QJsonObject configurationNamed(const QJsonObject& report, const QString& name)
{
    for (const QJsonValue& c : report.value(QStringLiteral("configurations")).toArray())
        if (c.toObject().value(QStringLiteral("name")).toString() == name)
            return c.toObject();
    return {};
}

} // namespace

class TestReportCommand final : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QStringList m_sessions;
    QString m_calibration;

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (int seed : {3, 4, 5}) {
            const QString dir = m_dir.filePath(QStringLiteral("run%1").arg(seed));
            const Result r = runCli({QStringLiteral("simulate"), QStringLiteral("--strokes"), QStringLiteral("15"),
                                     QStringLiteral("--seed"), QString::number(seed), QStringLiteral("-o"), dir});
            QCOMPARE(r.exitCode, 0);
            m_sessions.append(QDir(dir).filePath(QStringLiteral("session.csv")));
        }
        m_calibration = m_dir.filePath(QStringLiteral("run3/calibration.json"));
    }

    void jsonAgreesWithProcessOnEachSession()
    {
        const Result r = runCli(QStringList{QStringLiteral("report")} + m_sessions
                                + QStringList{QStringLiteral("--calibration"), m_calibration,
                                              QStringLiteral("--expected-length-cm"), QStringLiteral("3"),
                                              QStringLiteral("--config"), QStringLiteral("improved"),
                                              QStringLiteral("--config"), QStringLiteral("thesis,integrator=trapezoid"),
                                              QStringLiteral("--jobs"), QStringLiteral("2"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject report = parse(r.out);
        QCOMPARE(report.value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-report"));
        QCOMPARE(report.value(QStringLiteral("version")).toInt(), 1);
        QVERIFY(report.value(QStringLiteral("unmatched")).isArray());
        QVERIFY(report.value(QStringLiteral("skipped")).toArray().isEmpty());
        QCOMPARE(report.value(QStringLiteral("configurations")).toArray().size(), 3);

        const QList<QPair<QString, QStringList>> runs = {
            {QStringLiteral("improved"), {QStringLiteral("--preset"), QStringLiteral("improved")}},
            {QStringLiteral("thesis,integrator=trapezoid"),
             {QStringLiteral("--preset"), QStringLiteral("thesis"), QStringLiteral("--integrator"), QStringLiteral("trapezoid")}},
        };
        for (const auto& [name, flags] : runs) {
            // The same statistics from process --json of each file, computed here.
            double squares = 0.0, sum = 0.0, maxError = 0.0;
            int n = 0;
            for (const QString& session : m_sessions) {
                const Result p = runCli(QStringList{QStringLiteral("process"), session, QStringLiteral("--calibration"),
                                                    m_calibration, QStringLiteral("--json")} + flags);
                QCOMPARE(p.exitCode, 0);
                for (const QJsonValue& s : parse(p.out).value(QStringLiteral("strokes")).toArray()) {
                    const double e = std::abs(s.toObject().value(QStringLiteral("distance_cm")).toDouble() - 3.0);
                    squares += e * e;
                    sum += e;
                    maxError = std::max(maxError, e);
                    ++n;
                }
            }
            const QJsonObject c = configurationNamed(report, name);
            const QJsonObject stats = c.value(QStringLiteral("statistics")).toObject();
            QCOMPARE(stats.value(QStringLiteral("n")).toInt(), n);
            QVERIFY(std::abs(stats.value(QStringLiteral("rms_cm")).toDouble() - std::sqrt(squares / n)) < 0.001);
            QVERIFY(std::abs(stats.value(QStringLiteral("mean_cm")).toDouble() - sum / n) < 0.001);
            QVERIFY(std::abs(stats.value(QStringLiteral("max_cm")).toDouble() - maxError) < 0.001);
            for (const char* key : {"median_cm", "min_cm", "std_cm", "mean_signed_cm", "under_0_5cm", "under_1cm",
                                    "covered_1sigma", "covered_2sigma"})
                QVERIFY2(stats.value(QLatin1String(key)).isDouble(), key);
            const QJsonArray strokes = c.value(QStringLiteral("strokes")).toArray();
            QCOMPARE(strokes.size(), n);
            for (const char* key : {"session", "index", "distance_cm", "error_cm"})
                QVERIFY2(strokes.first().toObject().contains(QLatin1String(key)), key);
        }
        const QJsonObject appendix = configurationNamed(report, QStringLiteral("thesis-appendix-a"));
        const QJsonObject stats = appendix.value(QStringLiteral("statistics")).toObject();
        QCOMPARE(stats.value(QStringLiteral("n")).toInt(), 150);
        QVERIFY(stats.value(QStringLiteral("covered_2sigma")).isNull());
        QVERIFY(report.value(QStringLiteral("thesis_printed")).toObject().value(QStringLiteral("note")).isString());
    }

    void defaultsAreTheThesisComparison()
    {
        const Result r = runCli({QStringLiteral("report"), m_sessions.first(), QStringLiteral("--expected-length-cm"),
                                 QStringLiteral("3"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QStringList names;
        for (const QJsonValue& c : parse(r.out).value(QStringLiteral("configurations")).toArray())
            names.append(c.toObject().value(QStringLiteral("name")).toString());
        QCOMPARE(names, (QStringList{QStringLiteral("improved"), QStringLiteral("thesis"),
                                     QStringLiteral("thesis,integrator=running-sum"), QStringLiteral("thesis,integrator=trapezoid"),
                                     QStringLiteral("thesis,integrator=simpson13"), QStringLiteral("thesis,integrator=simpson38"),
                                     QStringLiteral("thesis,integrator=simpson38-printed"), QStringLiteral("thesis-appendix-a")}));
        QVERIFY(r.err.contains("no calibration given"));
    }

    void gyroSessionsCompareImuWithImproved()
    {
        // A simulated 6-axis square (docs/simulator.md §5) in its own folder, so the other
        // tests' folder keeps its three accelerometer sessions.
        QTemporaryDir dir;
        const Result sim = runCli({QStringLiteral("simulate"), QStringLiteral("--scenario"), QStringLiteral("imu-square"),
                                   QStringLiteral("--strokes"), QStringLiteral("4"), QStringLiteral("--seed"),
                                   QStringLiteral("21"), QStringLiteral("-o"), dir.path()});
        QCOMPARE(sim.exitCode, 0);
        const QString session = dir.filePath(QStringLiteral("session.csv"));
        // The tip offset from the simulated pivot recording, as a user finds it (docs/cli.md pivot).
        const QString calibration = dir.filePath(QStringLiteral("calibration_tip.json"));
        const Result pivot = runCli({QStringLiteral("pivot"), dir.filePath(QStringLiteral("pivot_session.csv")),
                                     QStringLiteral("--calibration"), dir.filePath(QStringLiteral("calibration.json")),
                                     QStringLiteral("-o"), calibration});
        QCOMPARE(pivot.exitCode, 0);
        const Result r = runCli({QStringLiteral("report"), session, QStringLiteral("--ground-truth"), dir.path(),
                                 QStringLiteral("--calibration"), calibration, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject report = parse(r.out);
        QStringList names;
        for (const QJsonValue& c : report.value(QStringLiteral("configurations")).toArray())
            names.append(c.toObject().value(QStringLiteral("name")).toString());
        // The defaults with imu beside improved (docs/formats.md §8).
        QCOMPARE(names.mid(0, 3), (QStringList{QStringLiteral("improved"), QStringLiteral("imu"), QStringLiteral("thesis")}));
        QCOMPARE(names.size(), 9);
        QVERIFY(report.value(QStringLiteral("skipped")).toArray().isEmpty());

        // The imu rows are process --json's strokes (4 decimals in both documents).
        const Result p = runCli({QStringLiteral("process"), session, QStringLiteral("--calibration"), calibration,
                                 QStringLiteral("--json")});
        QCOMPARE(p.exitCode, 0);
        const QJsonArray processed = parse(p.out).value(QStringLiteral("strokes")).toArray();
        const QJsonObject imu = configurationNamed(report, QStringLiteral("imu"));
        const QJsonArray rows = imu.value(QStringLiteral("strokes")).toArray();
        QCOMPARE(processed.size(), 4);
        QCOMPARE(rows.size(), 4);
        for (int k = 0; k < 4; ++k)
            QVERIFY(std::abs(rows.at(k).toObject().value(QStringLiteral("distance_cm")).toDouble()
                             - processed.at(k).toObject().value(QStringLiteral("distance_cm")).toDouble()) <= 1e-4);
        // The square's sides turn by up to 30° while drawn: the accelerometer-only preset,
        // blind to the turn, is the worse of the two on the same strokes (seed 21: imu 0.81 cm
        // RMS, improved several cm).
        const QJsonObject improved = configurationNamed(report, QStringLiteral("improved"));
        QCOMPARE(improved.value(QStringLiteral("statistics")).toObject().value(QStringLiteral("n")).toInt(), 4);
        const double rmsImu = imu.value(QStringLiteral("statistics")).toObject().value(QStringLiteral("rms_cm")).toDouble();
        const double rmsImproved = improved.value(QStringLiteral("statistics")).toObject().value(QStringLiteral("rms_cm")).toDouble();
        QVERIFY2(rmsImu < rmsImproved, qPrintable(QStringLiteral("%1 %2").arg(rmsImu).arg(rmsImproved)));
    }

    void imuOnAnAccelerometerSessionIsSkippedWithItsReason()
    {
        const Result r = runCli({QStringLiteral("report"), m_sessions.first(), QStringLiteral("--expected-length-cm"),
                                 QStringLiteral("3"), QStringLiteral("--calibration"), m_calibration, QStringLiteral("--config"),
                                 QStringLiteral("imu"), QStringLiteral("--config"), QStringLiteral("improved"),
                                 QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject report = parse(r.out);
        const QJsonArray skipped = report.value(QStringLiteral("skipped")).toArray();
        QCOMPARE(skipped.size(), 1);
        const QString reason = skipped.first().toObject().value(QStringLiteral("reason")).toString();
        QVERIFY2(reason.contains(QStringLiteral("configuration imu needs a gyroscope")), qPrintable(reason));
        QVERIFY(reason.startsWith(m_sessions.first()));
        const QJsonObject imu = configurationNamed(report, QStringLiteral("imu"));
        QCOMPARE(imu.value(QStringLiteral("statistics")).toObject().value(QStringLiteral("n")).toInt(), 0);
        // The session is still scored by improved, and imu lists no missed stroke for it.
        QCOMPARE(configurationNamed(report, QStringLiteral("improved")).value(QStringLiteral("statistics")).toObject()
                     .value(QStringLiteral("n")).toInt(), 15);
        for (const QJsonValue& u : report.value(QStringLiteral("unmatched")).toArray())
            QVERIFY(u.toObject().value(QStringLiteral("configuration")).toString() != QStringLiteral("imu"));
    }

    void groundTruthFolderAndFiles()
    {
        const QString csv = m_dir.filePath(QStringLiteral("csv"));
        const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
        const Result r = runCli({QStringLiteral("report"), m_dir.path(), QStringLiteral("--ground-truth"), m_dir.path(),
                                 QStringLiteral("--calibration"), m_calibration, QStringLiteral("--config"),
                                 QStringLiteral("improved"), QStringLiteral("--csv"), csv, QStringLiteral("-o"), pdf});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("improved") && r.out.contains("3 sessions, 0 skipped"), r.out.constData());
        for (const char* name : {"summary.csv", "strokes.csv", "histogram.csv", "unmatched.csv", "skipped.csv"})
            QVERIFY2(QFile::exists(QDir(csv).filePath(QLatin1String(name))), name);
        QFile strokes(QDir(csv).filePath(QStringLiteral("strokes.csv")));
        QVERIFY(strokes.open(QIODevice::ReadOnly));
        QCOMPARE(strokes.readAll().count('\n'), 1 + 45 + 150);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.readAll().startsWith("%PDF-"));
    }

    void brokenSessionExitsOneAndNamesItsLine()
    {
        const QString broken = m_dir.filePath(QStringLiteral("broken.csv"));
        QFile f(broken);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# accelnav-session: 1\n# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g,button\n0,0,0,1,0\n0.01,0,x,1,0\n");
        f.close();
        const Result r = runCli({QStringLiteral("report"), m_sessions.first(), broken, QStringLiteral("--expected-length-cm"),
                                 QStringLiteral("3"), QStringLiteral("--config"), QStringLiteral("improved"),
                                 QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains((broken + QStringLiteral(":5: ")).toUtf8()), r.err.constData());
        const QJsonObject report = parse(r.out);
        const QJsonArray skipped = report.value(QStringLiteral("skipped")).toArray();
        QCOMPARE(skipped.size(), 1);
        QCOMPARE(skipped.first().toObject().value(QStringLiteral("session")).toString(), broken);
        QCOMPARE(configurationNamed(report, QStringLiteral("improved")).value(QStringLiteral("strokes")).toArray().size(), 15);
    }

    void usageErrorsExitTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("no truth") << QStringList{QStringLiteral("report"), QStringLiteral("a.csv")}
                                  << QStringLiteral("one of --expected-length-cm");
        QTest::newRow("both truths") << QStringList{QStringLiteral("report"), QStringLiteral("a.csv"),
                                                    QStringLiteral("--expected-length-cm"), QStringLiteral("3"),
                                                    QStringLiteral("--ground-truth"), QStringLiteral(".")}
                                     << QStringLiteral("one of --expected-length-cm");
        QTest::newRow("no session") << QStringList{QStringLiteral("report"), QStringLiteral("--expected-length-cm"),
                                                   QStringLiteral("3")}
                                    << QStringLiteral("at least one session");
        QTest::newRow("bad config") << QStringList{QStringLiteral("report"), QStringLiteral("a.csv"),
                                                   QStringLiteral("--expected-length-cm"), QStringLiteral("3"),
                                                   QStringLiteral("--config"), QStringLiteral("thesis,integrator=euler")}
                                    << QStringLiteral("'euler' is not a integrator");
        QTest::newRow("bad preset") << QStringList{QStringLiteral("report"), QStringLiteral("a.csv"),
                                                   QStringLiteral("--expected-length-cm"), QStringLiteral("3"),
                                                   QStringLiteral("--config"), QStringLiteral("fast")}
                                    << QStringLiteral("'fast' is not a preset");
        QTest::newRow("bad jobs") << QStringList{QStringLiteral("report"), QStringLiteral("a.csv"),
                                                 QStringLiteral("--expected-length-cm"), QStringLiteral("3"),
                                                 QStringLiteral("--jobs"), QStringLiteral("-1")}
                                  << QStringLiteral("--jobs");
    }

    void usageErrorsExitTwo()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = runCli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message.toUtf8()), r.err.constData());
    }

    void aPdfOnAHeadlessMachineShowsOnlyAccelnavsMessages()
    {
        // A fresh headless machine: no runtime directory, no display, no platform chosen.
        QProcessEnvironment headless = QProcessEnvironment::systemEnvironment();
        for (const char* name : {"XDG_RUNTIME_DIR", "QT_QPA_PLATFORM", "DISPLAY", "WAYLAND_DISPLAY"})
            headless.remove(QString::fromLatin1(name));
        const QString pdf = m_dir.filePath(QStringLiteral("headless.pdf"));
        // No calibration: accelnav's own warning must still get through.
        const Result r = runCli({QStringLiteral("report"), m_sessions.first(), QStringLiteral("--expected-length-cm"),
                                 QStringLiteral("3"), QStringLiteral("-o"), pdf},
                                headless);
        QCOMPARE(r.exitCode, 0);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QVERIFY(file.read(5) == "%PDF-");
        QVERIFY2(r.err.contains("accelnav-cli: warning: no calibration given"), r.err.constData());
        for (const QByteArray& line : r.err.split('\n')) {
            QVERIFY2(!line.startsWith("QStandardPaths"), r.err.constData());
            QVERIFY2(line.isEmpty() || line.startsWith("accelnav-cli: "), r.err.constData());
        }
    }

    void unreadableCalibrationExitsTwo()
    {
        const Result r = runCli({QStringLiteral("report"), m_sessions.first(), QStringLiteral("--expected-length-cm"),
                                 QStringLiteral("3"), QStringLiteral("--calibration"), m_dir.filePath(QStringLiteral("none.json"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("none.json"));
    }
};

QTEST_APPLESS_MAIN(TestReportCommand)
#include "tst_report_command.moc"
