// accelnav-cli as a user runs it: a separate process, its exit code and its output
// (docs/cli.md), on the bundled demo session and on the broken-file fixtures.

#include "io/calibration_file.h"
#include "io/ground_truth_file.h"
#include "io/session_writer.h"

#include "calibration_test_data.h"
#include "pivot_test_recording.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

class TestCli final : public QObject {
    Q_OBJECT

private:
    struct Result {
        int exitCode = -1;
        QByteArray out;
        QByteArray err;
    };

    static Result run(const QStringList& args)
    {
        QProcess p;
        p.start(QStringLiteral(ACCELNAV_CLI), args);
        Result r;
        if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit)
            return r;
        r.exitCode = p.exitCode();
        r.out = p.readAllStandardOutput();
        r.err = p.readAllStandardError();
        return r;
    }

    static QString data(const char* path) { return QStringLiteral(ACCELNAV_DATA_DIR "/") + QLatin1String(path); }
    static QString data(const QString& path) { return QStringLiteral(ACCELNAV_DATA_DIR "/") + path; }

    /// Writes samples as a session file, with the gyro columns when they have a gyro.
    static bool writeSession(const QString& path, const std::vector<accelnav::dsp::Sample>& samples, double rateHz)
    {
        accelnav::io::SessionWriter::Settings settings;
        settings.gyroColumns = accelnav::io::SessionWriter::GyroColumns::FromFirstSample;
        accelnav::io::SessionWriter writer(settings);
        accelnav::io::SessionMetadata metadata;
        metadata.sampleRateHz = rateHz;
        if (writer.open(path.toStdString(), metadata))
            return false;
        for (const accelnav::dsp::Sample& s : samples)
            if (writer.write(s))
                return false;
        return !writer.close();
    }
    /// A copy of the walk at `from` that says it was on sloped ground (docs/formats.md §2.1).
    static bool writeSloped(const QString& from, const QString& to)
    {
        QFile in(from);
        QFile out(to);
        if (!in.open(QIODevice::ReadOnly) || !out.open(QIODevice::WriteOnly))
            return false;
        return out.write("# ground: sloped\n" + in.readAll()) > 0;
    }
    static QString fixture(const char* name)
    {
        return QStringLiteral(ACCELNAV_TEST_FIXTURES "/sessions/") + QLatin1String(name);
    }

private slots:
    void thesisPresetKeepsItsDistances_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("thesis-hand") << QStringLiteral("thesis-hand");
        QTest::newRow("drift-turn") << QStringLiteral("drift-turn");
    }

    void thesisPresetKeepsItsDistances()
    {
        // The thesis preset is the seed's pipeline as printed: whatever the default
        // becomes, it reads the distances it read before (recorded in the fixture).
        QFETCH(QString, name);
        const QString dir = QStringLiteral(ACCELNAV_TEST_FIXTURES "/thesis_preset/");
        const Result r = run({QStringLiteral("process"), dir + name + QStringLiteral(".csv"), QStringLiteral("--calibration"),
                              dir + name + QStringLiteral(".calibration.json"), QStringLiteral("--preset"),
                              QStringLiteral("thesis"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QFile expectedFile(dir + name + QStringLiteral(".thesis_distances.json"));
        QVERIFY(expectedFile.open(QIODevice::ReadOnly));
        const QJsonArray expected = QJsonDocument::fromJson(expectedFile.readAll()).object()[QStringLiteral("distance_cm")].toArray();
        const QJsonArray strokes = QJsonDocument::fromJson(r.out).object()[QStringLiteral("strokes")].toArray();
        QCOMPARE(strokes.size(), expected.size());
        QVERIFY(!expected.isEmpty());
        for (qsizetype i = 0; i < strokes.size(); ++i) {
            const double now = strokes[i].toObject()[QStringLiteral("distance_cm")].toDouble();
            QVERIFY2(std::abs(now - expected[i].toDouble()) <= 1e-3,
                     qPrintable(QStringLiteral("stroke %1: %2 cm, recorded %3 cm").arg(i).arg(now).arg(expected[i].toDouble())));
        }
    }

    void helpAndVersionExitZero()
    {
        const Result help = run({QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        for (const char* command : {"process", "calibrate", "simulate", "record", "live"})
            QVERIFY2(help.out.contains(command), command);
        const Result version = run({QStringLiteral("--version")});
        QCOMPARE(version.exitCode, 0);
        QVERIFY(version.out.startsWith("accelnav-cli "));
        const Result processHelp = run({QStringLiteral("process"), QStringLiteral("--help")});
        QCOMPARE(processHelp.exitCode, 0);
        QVERIFY(processHelp.out.contains("--segmentation button|refined|auto"));
    }

    void badUsageExitsTwo_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        QTest::newRow("nothing") << QStringList{} << QStringLiteral("no command");
        QTest::newRow("unknown command") << QStringList{QStringLiteral("fly")} << QStringLiteral("unknown command 'fly'");
        QTest::newRow("unknown option") << QStringList{QStringLiteral("process"), QStringLiteral("a.csv"), QStringLiteral("--colour")}
                                        << QStringLiteral("unknown option '--colour'");
        QTest::newRow("bad preset") << QStringList{QStringLiteral("process"), QStringLiteral("a.csv"), QStringLiteral("--preset"), QStringLiteral("best")}
                                    << QStringLiteral("'best' is not one of improved|thesis");
        QTest::newRow("missing value") << QStringList{QStringLiteral("process"), QStringLiteral("a.csv"), QStringLiteral("--integrator")}
                                       << QStringLiteral("needs a value");
        QTest::newRow("no input") << QStringList{QStringLiteral("process")} << QStringLiteral("needs exactly one session file");
        QTest::newRow("simulate without -o") << QStringList{QStringLiteral("simulate")} << QStringLiteral("needs -o DIR");
        QTest::newRow("bad number") << QStringList{QStringLiteral("simulate"), QStringLiteral("--strokes"), QStringLiteral("many"), QStringLiteral("-o"), QStringLiteral("x")}
                                    << QStringLiteral("'many' is not a whole number");
        QTest::newRow("two live sources") << QStringList{QStringLiteral("live"), QStringLiteral("--simulate"), QStringLiteral("--replay"), QStringLiteral("a.csv")}
                                          << QStringLiteral("only one of");
        QTest::newRow("igtl port out of range") << QStringList{QStringLiteral("live"), QStringLiteral("--simulate"), QStringLiteral("--igtl"), QStringLiteral("99999")}
                                                << QStringLiteral("option --igtl: '99999' is not [ADDR:]PORT with a port from 1 to 65535");
        QTest::newRow("igtl empty address") << QStringList{QStringLiteral("live"), QStringLiteral("--simulate"), QStringLiteral("--igtl"), QStringLiteral(":18944")}
                                            << QStringLiteral("has an empty address");
        QTest::newRow("igtl address not an IP") << QStringList{QStringLiteral("live"), QStringLiteral("--simulate"), QStringLiteral("--igtl"), QStringLiteral("nowhere:18944")}
                                                << QStringLiteral("cannot listen on nowhere:18944: 'nowhere' is not an IP address");
        QTest::newRow("igtl is for live") << QStringList{QStringLiteral("process"), QStringLiteral("a.csv"), QStringLiteral("--igtl"), QStringLiteral("18944")}
                                          << QStringLiteral("unknown option '--igtl'");
    }

    void badUsageExitsTwo()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = run(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    }

    void processMeasuresTheDemoSessionAgainstItsGroundTruth()
    {
        const Result r = run({QStringLiteral("process"), data("demo/session.csv"), QStringLiteral("--calibration"),
                              data("demo/calibration.json"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QJsonParseError error;
        const QJsonObject doc = QJsonDocument::fromJson(r.out, &error).object();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(doc.value(QStringLiteral("format")).toString(), QStringLiteral("accelnav-result"));
        QCOMPARE(doc.value(QStringLiteral("version")).toInt(), 1);
        QCOMPARE(doc.value(QStringLiteral("preset")).toString(), QStringLiteral("improved"));
        QCOMPARE(doc.value(QStringLiteral("sample_rate_hz")).toDouble(), 120.0);

        accelnav::io::GroundTruth truth;
        QVERIFY(!accelnav::io::readGroundTruth(data("demo/ground_truth.json").toStdString(), truth));
        const QJsonArray strokes = doc.value(QStringLiteral("strokes")).toArray();
        QCOMPARE(strokes.size(), qsizetype(truth.strokes.size()));
        double sum2 = 0.0;
        for (qsizetype i = 0; i < strokes.size(); ++i) {
            const QJsonObject s = strokes[i].toObject();
            const double d = s.value(QStringLiteral("distance_cm")).toDouble();
            const QJsonArray disp = s.value(QStringLiteral("displacement_cm")).toArray();
            QCOMPARE(disp.size(), qsizetype(3));
            // distance_cm is the length of displacement_cm (rounded to 1e-4 cm in the file).
            QVERIFY(std::abs(std::hypot(disp[0].toDouble(), disp[1].toDouble(), disp[2].toDouble()) - d) < 2e-4);
            const double errorCm = d - truth.strokes[static_cast<std::size_t>(i)].lengthCm;
            sum2 += errorCm * errorCm;
            QVERIFY2(std::abs(errorCm) < 0.5, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(i).arg(d)));
            // the stroke runs along +y, as simulated (seed §3.10)
            QVERIFY(disp[1].toDouble() > 2.0);
            QVERIFY(s.value(QStringLiteral("uncertainty_cm")).toDouble() > 0.0);
        }
        QVERIFY(std::sqrt(sum2 / static_cast<double>(strokes.size())) < 0.25);
    }

    void processChainsStrokesFromTheSessionsReferences()
    {
        // The demo session with a "# reference:" line between its second and third strokes.
        const QStringList calibration = {QStringLiteral("--calibration"), data("demo/calibration.json"), QStringLiteral("--json")};
        const Result plain = run(QStringList{QStringLiteral("process"), data("demo/session.csv")} + calibration);
        QCOMPARE(plain.exitCode, 0);
        const QJsonArray before = QJsonDocument::fromJson(plain.out).object().value(QStringLiteral("strokes")).toArray();
        QVERIFY(before.size() >= 4);
        const double referenceS = (before[1].toObject().value(QStringLiteral("end_s")).toDouble()
                                   + before[2].toObject().value(QStringLiteral("start_s")).toDouble()) / 2.0;
        QFile source(data("demo/session.csv"));
        QVERIFY(source.open(QIODevice::ReadOnly));
        QByteArray withReference;
        bool inserted = false;
        for (const QByteArray& line : source.readAll().split('\n')) {
            bool isNumber = false;
            const double tS = line.split(',').front().toDouble(&isNumber);
            if (!inserted && isNumber && tS >= referenceS) {
                withReference += "# reference: " + QByteArray::number(referenceS, 'f', 6) + "\n";
                inserted = true;
            }
            if (!line.isEmpty())
                withReference += line + "\n";
        }
        QVERIFY(inserted);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("referenced.csv"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(withReference);
        out.close();

        auto positionOf = [](const QJsonObject& stroke, int axis) {
            return stroke.value(QStringLiteral("position_cm")).toArray()[axis].toDouble();
        };
        auto displacementOf = [](const QJsonObject& stroke, int axis) {
            return stroke.value(QStringLiteral("displacement_cm")).toArray()[axis].toDouble();
        };
        const Result chained = run(QStringList{QStringLiteral("process"), path} + calibration);
        QCOMPARE(chained.exitCode, 0);
        const QJsonArray strokes = QJsonDocument::fromJson(chained.out).object().value(QStringLiteral("strokes")).toArray();
        QCOMPARE(strokes.size(), before.size());
        // From the start up to the reference, then again from the reference (the strokes' own
        // displacements summed; each printed to 1e-4 cm).
        for (int axis = 0; axis < 3; ++axis) {
            double sum = 0.0;
            for (qsizetype i = 0; i < strokes.size(); ++i) {
                const QJsonObject s = strokes[i].toObject();
                if (i == 2)
                    sum = 0.0;
                sum += displacementOf(s, axis);
                QVERIFY2(std::abs(positionOf(s, axis) - sum) < 1e-4 * static_cast<double>(i + 2),
                         qPrintable(QStringLiteral("stroke %1 axis %2").arg(i).arg(axis)));
            }
        }
        QCOMPARE(strokes[2].toObject().value(QStringLiteral("stroke_number")).toInt(), 1);
        QCOMPARE(strokes[3].toObject().value(QStringLiteral("stroke_number")).toInt(), 2);
        // The uncertainty grows in quadrature from the reference: stroke 3's is that of strokes 2 and 3.
        const double u2 = strokes[2].toObject().value(QStringLiteral("uncertainty_cm")).toDouble();
        const double u3 = strokes[3].toObject().value(QStringLiteral("uncertainty_cm")).toDouble();
        const double sigma3 = strokes[3].toObject().value(QStringLiteral("position_uncertainty_cm")).toArray()[0].toDouble();
        QVERIFY2(std::abs(sigma3 - std::hypot(u2, u3)) < 2e-4, qPrintable(QString::number(sigma3)));

        // --reference-at-start ignores the line: the same as the session without it.
        const Result fromStart = run(QStringList{QStringLiteral("process"), path, QStringLiteral("--reference-at-start")} + calibration);
        QCOMPARE(fromStart.exitCode, 0);
        QCOMPARE(QJsonDocument::fromJson(fromStart.out).object().value(QStringLiteral("strokes")).toArray(), before);

        // A reference that is not a time is bad input, named by file and line.
        QFile bad(path);
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(QByteArray(withReference).replace("# reference: " + QByteArray::number(referenceS, 'f', 6), "# reference: later"));
        bad.close();
        const Result refused = run({QStringLiteral("process"), path});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(QRegularExpression(QStringLiteral("referenced\\.csv:\\d+: reference must be a time in seconds, found 'later'"))
                     .match(QString::fromUtf8(refused.err)).hasMatch(), refused.err.constData());
    }

    void csvAndTrajectoryOutputs()
    {
        const Result csv = run({QStringLiteral("process"), data("demo/session.csv"), QStringLiteral("--calibration"),
                                data("demo/calibration.json"), QStringLiteral("--csv")});
        QCOMPARE(csv.exitCode, 0);
        const QList<QByteArray> lines = csv.out.trimmed().split('\n');
        QCOMPARE(lines.size(), qsizetype(21));   // header + 20 strokes
        QVERIFY(lines.front().startsWith("index,"));

        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("result.json"));
        const Result traj = run({QStringLiteral("process"), data("demo/session.csv"), QStringLiteral("--calibration"),
                                 data("demo/calibration.json"), QStringLiteral("--json"), QStringLiteral("--trajectory"),
                                 QStringLiteral("-o"), out});
        QCOMPARE(traj.exitCode, 0);
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject first = QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("strokes")].toArray()[0].toObject();
        const QJsonObject t = first[QStringLiteral("trajectory")].toObject();
        const qsizetype n = t[QStringLiteral("t_s")].toArray().size();
        QVERIFY(n > 30);
        QCOMPARE(t[QStringLiteral("y_cm")].toArray().size(), n);
        // The trajectory ends where the displacement says.
        QVERIFY(std::abs(t[QStringLiteral("y_cm")].toArray()[n - 1].toDouble()
                         - first[QStringLiteral("displacement_cm")].toArray()[1].toDouble()) < 1e-3);
    }

    void thesisPresetUnderestimatesLikeTheSeed()
    {
        const Result r = run({QStringLiteral("process"), data("demo/session.csv"), QStringLiteral("--calibration"),
                              data("demo/calibration.json"), QStringLiteral("--json"), QStringLiteral("--preset"),
                              QStringLiteral("thesis")});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray strokes = QJsonDocument::fromJson(r.out).object()[QStringLiteral("strokes")].toArray();
        QVERIFY(!strokes.isEmpty());
        double sum = 0.0;
        for (const QJsonValue& s : strokes)
            sum += s.toObject()[QStringLiteral("distance_cm")].toDouble();
        QVERIFY(sum / static_cast<double>(strokes.size()) < 2.85);
    }

    void brokenSessionsExitTwoNamingFileAndLine_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<int>("line");
        QTest::newRow("missing header") << QStringLiteral("missing_header.csv") << 3;
        QTest::newRow("non-numeric") << QStringLiteral("non_numeric.csv") << 8;
        QTest::newRow("decreasing time") << QStringLiteral("decreasing_time.csv") << 0;
        QTest::newRow("nan") << QStringLiteral("nan_value.csv") << 0;
        QTest::newRow("empty") << QStringLiteral("empty.csv") << -1;
        QTest::newRow("binary garbage") << QStringLiteral("binary_garbage.csv") << 0;
        QTest::newRow("missing file") << QStringLiteral("does_not_exist.csv") << -1;
    }

    void brokenSessionsExitTwoNamingFileAndLine()
    {
        QFETCH(QString, file);
        QFETCH(int, line);
        const QString path = fixture(file.toLatin1().constData());
        const Result r = run({QStringLiteral("process"), path});
        QCOMPARE(r.exitCode, 2);
        const QString err = QString::fromUtf8(r.err);
        QVERIFY2(err.contains(path), r.err.constData());
        // "file:line: reason" where the problem has a line (0 here: any line).
        if (line >= 0) {
            const QRegularExpression re(QRegularExpression::escape(path) + QStringLiteral(":(\\d+): \\S"));
            const QRegularExpressionMatch m = re.match(err);
            QVERIFY2(m.hasMatch(), r.err.constData());
            if (line > 0)
                QCOMPARE(m.captured(1).toInt(), line);
        }
        QVERIFY(r.out.isEmpty());
    }

    void aButtonNeverPressedIsReported_data()
    {
        QTest::addColumn<QString>("source");
        QTest::addColumn<QStringList>("extra");
        QTest::addColumn<bool>("warned");
        // The demo session (accelerometer only) and x-io's short walk (6-axis, preset imu),
        // each with its button column held up throughout.
        QTest::newRow("improved") << QStringLiteral("demo/session.csv") << QStringList{} << true;
        QTest::newRow("imu") << QStringLiteral("xio-gait/short_walk.csv") << QStringList{} << true;
        QTest::newRow("auto segmentation needs no button")
            << QStringLiteral("demo/session.csv") << QStringList{QStringLiteral("--segmentation"), QStringLiteral("auto")}
            << false;
    }

    void aButtonNeverPressedIsReported()
    {
        QFETCH(QString, source);
        QFETCH(QStringList, extra);
        QFETCH(bool, warned);
        QFile in(data(qPrintable(source)));
        QVERIFY(in.open(QIODevice::ReadOnly | QIODevice::Text));
        QTemporaryDir dir;
        QFile out(dir.filePath(QStringLiteral("never_pressed.csv")));
        QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Text));
        bool header = true;
        while (!in.atEnd()) {
            QByteArray line = in.readLine().trimmed();
            if (line.startsWith('#')) {
                out.write(line + '\n');
                continue;
            }
            if (header) {   // x-io's columns, in their order, under accelnav's names and a button
                header = false;
                out.write(line.endsWith(",button") ? line + '\n' : QByteArray("t_s,gx_dps,gy_dps,gz_dps,ax_g,ay_g,az_g,button\n"));
                continue;
            }
            if (source.startsWith(QLatin1String("demo/")))
                line.chop(1);   // its button column's last digit
            else
                line.append(',');
            out.write(line + "0\n");
        }
        out.close();
        const Result r = run(QStringList{QStringLiteral("process"), out.fileName(), QStringLiteral("--json")} + extra);
        QCOMPARE(r.exitCode, 0);
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        bool found = false;
        for (const QJsonValue& w : doc[QStringLiteral("warnings")].toArray())
            found = found || w.toString().contains(QLatin1String("the button is never pressed"));
        QCOMPARE(found, warned);
        if (warned)
            QCOMPARE(doc[QStringLiteral("strokes")].toArray().size(), 0);
        else
            QVERIFY(!doc[QStringLiteral("strokes")].toArray().isEmpty());
        // As recorded, the demo session's presses cut strokes and raise no such warning.
        if (source.startsWith(QLatin1String("demo/"))) {
            const Result recorded = run({QStringLiteral("process"), data(qPrintable(source)), QStringLiteral("--json")});
            QVERIFY(!recorded.out.contains("the button is never pressed"));
        }
    }

    void truncatedLastLineIsAWarningAndTheRestIsProcessed()
    {
        const QString path = fixture("truncated_last_line.csv");
        const Result r = run({QStringLiteral("process"), path, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("warning: ") + path + QLatin1Char(':')),
                 r.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(doc[QStringLiteral("format")].toString(), QStringLiteral("accelnav-result"));
        QVERIFY(!doc[QStringLiteral("warnings")].toArray().isEmpty());
    }

    void simulateWritesSessionTruthAndCalibration()
    {
        QTemporaryDir dir;
        const Result r = run({QStringLiteral("simulate"), QStringLiteral("--strokes"), QStringLiteral("3"),
                              QStringLiteral("--seed"), QStringLiteral("9"), QStringLiteral("-o"), dir.path()});
        QCOMPARE(r.exitCode, 0);
        for (const char* name : {"session.csv", "ground_truth.json", "calibration_session.csv", "calibration.json"})
            QVERIFY2(QFile::exists(dir.filePath(QLatin1String(name))), name);
        accelnav::io::GroundTruth truth;
        QVERIFY(!accelnav::io::readGroundTruth(dir.filePath(QStringLiteral("ground_truth.json")).toStdString(), truth));
        QCOMPARE(truth.strokes.size(), std::size_t(3));
        QCOMPARE(truth.seed, quint64(9));
    }

    void calibrateFitsTheDemoRecordingAndRefusesAMissingPose()
    {
        QTemporaryDir dir;
        const QString cal = dir.filePath(QStringLiteral("cal.json"));
        for (const char* model : {"six-position", "full"}) {
            const Result r = run({QStringLiteral("calibrate"), data("demo/calibration_session.csv"), QStringLiteral("--model"),
                                  QLatin1String(model), QStringLiteral("-o"), cal});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QVERIFY(r.out.contains("verdict: accepted"));
            QVERIFY(QFile::exists(cal));
            QFile::remove(cal);
        }
        // Keep only the first third of the recording: the last axis poses are missing.
        QFile in(data("demo/calibration_session.csv"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray all = in.readAll();
        QFile cut(dir.filePath(QStringLiteral("cut.csv")));
        QVERIFY(cut.open(QIODevice::WriteOnly));
        cut.write(all.left(all.lastIndexOf('\n', all.size() / 3) + 1));
        cut.close();
        const Result refused = run({QStringLiteral("calibrate"), cut.fileName(), QStringLiteral("-o"), cal});
        QCOMPARE(refused.exitCode, 1);
        QVERIFY(refused.err.contains("calibration refused"));
        QVERIFY(!QFile::exists(cal));
    }
    void calibrateAcceptsARealRecordingInRawCounts()
    {
        // The imucal recording (data/imucal, MIT licence): a real IMU in raw counts at
        // 204.8 Hz, written as an accelnav session without converting the counts to g.
        QFile in(data("imucal/annotated_session.csv"));
        QVERIFY(in.open(QIODevice::ReadOnly | QIODevice::Text));
        QTemporaryDir dir;
        QFile session(dir.filePath(QStringLiteral("imucal.csv")));
        QVERIFY(session.open(QIODevice::WriteOnly | QIODevice::Text));
        session.write("# accelnav-session: 1\n# sample_rate_hz: 204.8\nt_s,ax_g,ay_g,az_g\n");
        const QList<QByteArray> header = in.readLine().trimmed().split(',');
        const qsizetype ax = header.indexOf("acc_x");
        QVERIFY(ax >= 0);
        int n = 0;
        while (!in.atEnd()) {
            const QList<QByteArray> f = in.readLine().trimmed().split(',');
            session.write(QByteArray::number(n++ / 204.8, 'f', 6) + ',' + f[ax] + ',' + f[ax + 1] + ',' + f[ax + 2] + '\n');
        }
        session.close();

        const QString cal = dir.filePath(QStringLiteral("cal.json"));
        const Result r = run({QStringLiteral("calibrate"), session.fileName(), QStringLiteral("--json"), QStringLiteral("-o"), cal});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.err.contains("units per g"));
        const QJsonObject c = QJsonDocument::fromJson(r.out).object()[QStringLiteral("calibration")].toObject();
        const QJsonArray bias = c[QStringLiteral("bias_g")].toArray();
        const QJsonArray scale = c[QStringLiteral("scale")].toArray();
        // imucal's published answer (example_cal.json): b_a in counts; its scale in counts
        // per g is K_a·9.81 (imucal's g), the diagonal below.
        const double publishedBias[3] = {-6.018868019671572, -48.287874016760156, -28.96636637224333};
        const double publishedScale[3] = {208.54567263762615 * 9.81, 208.0011341167055 * 9.81, 214.78455364603022 * 9.81};
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(std::abs(scale[i].toDouble() / publishedScale[i] - 1.0) < 0.005, qPrintable(QString::number(scale[i].toDouble())));
            // within 0.5 % of one g of that axis
            QVERIFY2(std::abs(bias[i].toDouble() - publishedBias[i]) < 0.005 * publishedScale[i],
                     qPrintable(QString::number(bias[i].toDouble())));
        }
    }

    void pivotFindsTheTipOfASimulatedPointer()
    {
        // A 6-axis pointer at 200 Hz with a 12 cm tip, turned ±25°/±20° about its tip;
        // written raw through the demo calibration, which pivot then applies.
        accelnav::test::PivotRecordingSpec spec;
        std::vector<accelnav::dsp::Sample> samples = accelnav::test::pivotRecording(spec);
        accelnav::dsp::Calibration demo;
        QVERIFY(!accelnav::io::readCalibration(data("demo/calibration.json").toStdString(), demo));
        const accelnav::dsp::Vec3 offset = demo.apply(accelnav::dsp::Vec3::Zero());
        accelnav::dsp::Mat3 gain;
        for (int i = 0; i < 3; ++i)
            gain.col(i) = demo.apply(accelnav::dsp::Vec3::Unit(i)) - offset;
        for (accelnav::dsp::Sample& s : samples)
            s.accelG = gain.inverse() * (s.accelG - offset);
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("pivot.csv"));
        QVERIFY(writeSession(session, samples, spec.rateHz));
        const QString out = dir.filePath(QStringLiteral("tip.json"));
        const Result r = run({QStringLiteral("pivot"), session, QStringLiteral("--calibration"), data("demo/calibration.json"),
                              QStringLiteral("--json"), QStringLiteral("-o"), out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        accelnav::dsp::Calibration written;
        const auto failure = accelnav::io::readCalibration(out.toStdString(), written);
        QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
        QVERIFY(written.tipOffsetCm.has_value() && written.pivotResidualMm.has_value());
        const double errorMm = (*written.tipOffsetCm * 10.0 - spec.tipOffsetM * 1000.0).norm();
        QVERIFY2(errorMm < 2.0, qPrintable(QStringLiteral("tip off by %1 mm").arg(errorMm)));
        // Everything the demo calibration had is kept.
        QCOMPARE(written.model, demo.model);
        QVERIFY(written.biasG == demo.biasG && written.matrix == demo.matrix);
        QCOMPARE(written.poses.size(), demo.poses.size());
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        QVERIFY(doc[QStringLiteral("verdict")].toObject()[QStringLiteral("accepted")].toBool());
        QVERIFY(doc[QStringLiteral("pivot")].toObject()[QStringLiteral("swept_deg")].toDouble() > 25.0);

        // Without --calibration: the identity model with the tip, from calibrated data.
        const QString calibrated = dir.filePath(QStringLiteral("calibrated.csv"));
        QVERIFY(writeSession(calibrated, accelnav::test::pivotRecording(spec), spec.rateHz));
        const QString tipOnly = dir.filePath(QStringLiteral("tip_only.json"));
        const Result bare = run({QStringLiteral("pivot"), calibrated, QStringLiteral("-o"), tipOnly});
        QVERIFY2(bare.exitCode == 0, bare.err.constData());
        QVERIFY(bare.out.contains("verdict: accepted"));
        QVERIFY(bare.err.contains("no calibration given"));
        accelnav::dsp::Calibration identity;
        QVERIFY(!accelnav::io::readCalibration(tipOnly.toStdString(), identity));
        QCOMPARE(identity.model, accelnav::dsp::CalibrationModel::Identity);
        QVERIFY(identity.tipOffsetCm && (*identity.tipOffsetCm * 10.0 - spec.tipOffsetM * 1000.0).norm() < 2.0);
    }

    void pivotRefusesWhatCannotGiveTheTip_data()
    {
        QTest::addColumn<double>("amplitudeYDeg");
        QTest::addColumn<double>("amplitudeXDeg");
        QTest::addColumn<bool>("gyro");
        QTest::addColumn<QString>("code");
        QTest::newRow("one axis") << 0.0 << 25.0 << true << QStringLiteral("pivot-single-axis");
        QTest::newRow("10 degrees") << 7.0 << 9.0 << true << QStringLiteral("pivot-sweep-too-small");
        QTest::newRow("no gyro") << 20.0 << 25.0 << false << QStringLiteral("pivot-no-gyro");
    }

    void pivotRefusesWhatCannotGiveTheTip()
    {
        QFETCH(double, amplitudeYDeg);
        QFETCH(double, amplitudeXDeg);
        QFETCH(bool, gyro);
        QFETCH(QString, code);
        accelnav::test::PivotRecordingSpec spec;
        spec.amplitudeXDeg = amplitudeXDeg;
        spec.amplitudeYDeg = amplitudeYDeg;
        std::vector<accelnav::dsp::Sample> samples = accelnav::test::pivotRecording(spec);
        for (accelnav::dsp::Sample& s : samples)
            s.hasGyro = gyro;
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("pivot.csv"));
        QVERIFY(writeSession(session, samples, spec.rateHz));
        const QString out = dir.filePath(QStringLiteral("tip.json"));
        const Result r = run({QStringLiteral("pivot"), session, QStringLiteral("--json"), QStringLiteral("-o"), out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("pivot calibration refused"));
        QVERIFY(!QFile::exists(out));
        const QJsonArray reasons =
            QJsonDocument::fromJson(r.out).object()[QStringLiteral("verdict")].toObject()[QStringLiteral("reasons")].toArray();
        QVERIFY(!reasons.isEmpty());
        QCOMPARE(reasons[0].toObject()[QStringLiteral("issue")].toString(), code);
    }

    void pivotNeedsAnOutputAndAReadableRecording()
    {
        const Result noOutput = run({QStringLiteral("pivot"), data("demo/session.csv")});
        QCOMPARE(noOutput.exitCode, 2);
        QVERIFY(noOutput.err.contains("pivot needs -o FILE"));
        QTemporaryDir dir;
        const Result missing = run({QStringLiteral("pivot"), dir.filePath(QStringLiteral("none.csv")), QStringLiteral("-o"),
                                    dir.filePath(QStringLiteral("tip.json"))});
        QCOMPARE(missing.exitCode, 2);
        QVERIFY(missing.err.contains("none.csv"));
    }

    void closedWalkCalibratesOneWalkForTheOther_data()
    {
        // x-io's two walks (data/xio-gait), one NGIMU on one foot: the accelerometer rotation
        // fitted on one walk's closure, the other walk processed with it as if on sloped ground
        // (on level ground the floor of docs/pipeline.md §14.4 holds the height anyway). The
        // issue's lines: within 40 / 200 mm horizontally, under 82 / 421 mm in 3D (§14.7).
        QTest::addColumn<QString>("fittedOn");
        QTest::addColumn<QString>("appliedTo");
        QTest::addColumn<double>("maxHorizontalMm");
        QTest::addColumn<double>("max3dMm");
        QTest::newRow("long for short") << QStringLiteral("long_walk.csv") << QStringLiteral("short_walk.csv") << 40.0 << 82.0;
        QTest::newRow("short for long") << QStringLiteral("short_walk.csv") << QStringLiteral("long_walk.csv") << 200.0 << 421.0;
    }

    void closedWalkCalibratesOneWalkForTheOther()
    {
        QFETCH(QString, fittedOn);
        QFETCH(QString, appliedTo);
        QFETCH(double, maxHorizontalMm);
        QFETCH(double, max3dMm);
        QTemporaryDir dir;
        const QString calibration = dir.filePath(QStringLiteral("foot.json"));
        const Result fit = run({QStringLiteral("closed-walk"), data("xio-gait/" + fittedOn), QStringLiteral("--json"),
                                QStringLiteral("-o"), calibration});
        QVERIFY2(fit.exitCode == 0, fit.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(fit.out).object();
        QVERIFY(doc[QStringLiteral("verdict")].toObject()[QStringLiteral("accepted")].toBool());
        const QJsonObject walk = doc[QStringLiteral("closed_walk")].toObject();
        // The fit closes its own walk in height, and turns by a fraction of a degree.
        QVERIFY(std::abs(walk[QStringLiteral("end_after_mm")].toArray()[2].toDouble()) < 10.0);
        QVERIFY(std::abs(walk[QStringLiteral("end_before_mm")].toArray()[2].toDouble()) > 150.0);
        const double rotationDeg = walk[QStringLiteral("rotation_deg")].toDouble();
        QVERIFY2(std::abs(rotationDeg) > 0.2 && std::abs(rotationDeg) < 1.0, qPrintable(QString::number(rotationDeg)));
        accelnav::dsp::Calibration written;
        QVERIFY(!accelnav::io::readCalibration(calibration.toStdString(), written));
        QCOMPARE(written.model, accelnav::dsp::CalibrationModel::Identity);
        QVERIFY(written.accelRotationDeg.has_value());

        const QString sloped = dir.filePath(QStringLiteral("sloped.csv"));
        QVERIFY(writeSloped(data("xio-gait/" + appliedTo), sloped));
        const Result other = run({QStringLiteral("process"), sloped, QStringLiteral("--calibration"), calibration,
                                  QStringLiteral("--json")});
        QVERIFY2(other.exitCode == 0, other.err.constData());
        const QJsonArray strokes = QJsonDocument::fromJson(other.out).object()[QStringLiteral("strokes")].toArray();
        const QJsonArray end = strokes.last().toObject()[QStringLiteral("position_cm")].toArray();
        const double horizontalMm = 10.0 * std::hypot(end[0].toDouble(), end[1].toDouble());
        const double endMm = 10.0 * std::sqrt(std::pow(end[0].toDouble(), 2) + std::pow(end[1].toDouble(), 2)
                                              + std::pow(end[2].toDouble(), 2));
        qInfo("%s calibrated on %s: end %.1f mm horizontally, %.1f mm in 3D", qPrintable(appliedTo), qPrintable(fittedOn),
              horizontalMm, endMm);
        QVERIFY2(horizontalMm < maxHorizontalMm, qPrintable(QString::number(horizontalMm)));
        QVERIFY2(endMm < max3dMm, qPrintable(QString::number(endMm)));
    }

    void aWalkOnSlopedGroundKeepsItsHeight()
    {
        // docs/formats.md §2.1: "# ground: sloped" says a foot did not walk on level floors, so
        // no stride is taken to land on the floor it left (docs/pipeline.md §14.4). x-io's short
        // walk, on a level floor, then shows the climb the floor takes out.
        const auto endHeightMm = [this](const QString& path) {
            const Result r = run({QStringLiteral("process"), path, QStringLiteral("--json")});
            const QJsonArray strokes = QJsonDocument::fromJson(r.out).object()[QStringLiteral("strokes")].toArray();
            return r.exitCode == 0 && !strokes.isEmpty()
                ? 10.0 * strokes.last().toObject()[QStringLiteral("position_cm")].toArray()[2].toDouble()
                : std::nan("");
        };
        QTemporaryDir dir;
        const QString sloped = dir.filePath(QStringLiteral("sloped.csv"));
        QVERIFY(writeSloped(data("xio-gait/short_walk.csv"), sloped));
        const double levelMm = endHeightMm(data("xio-gait/short_walk.csv"));
        const double slopedMm = endHeightMm(sloped);
        qInfo("short walk's end height: %.1f mm on level ground, %.1f mm on sloped", levelMm, slopedMm);
        QVERIFY2(std::abs(levelMm) < 10.0, qPrintable(QString::number(levelMm)));
        QVERIFY2(slopedMm > 150.0, qPrintable(QString::number(slopedMm)));
    }

    void closedWalkRefusesWhatIsNotAFootsClosedWalk_data()
    {
        QTest::addColumn<QString>("session");
        QTest::addColumn<int>("rows");   // the first rows only (0: all)
        QTest::addColumn<QString>("code");
        QTest::newRow("accelerometer only") << QStringLiteral("demo/session.csv") << 0 << QStringLiteral("closed-walk-not-a-foot");
        QTest::newRow("four strides") << QStringLiteral("xio-gait/short_walk.csv") << 8000 << QStringLiteral("closed-walk-too-short");
    }

    void closedWalkRefusesWhatIsNotAFootsClosedWalk()
    {
        QFETCH(QString, session);
        QFETCH(int, rows);
        QFETCH(QString, code);
        QTemporaryDir dir;
        QString input = data(session);
        if (rows > 0) {
            QFile whole(input);
            QVERIFY(whole.open(QIODevice::ReadOnly));
            input = dir.filePath(QStringLiteral("part.csv"));
            QFile part(input);
            QVERIFY(part.open(QIODevice::WriteOnly));
            for (int k = 0; k <= rows && !whole.atEnd(); ++k)
                part.write(whole.readLine());
        }
        const QString out = dir.filePath(QStringLiteral("foot.json"));
        const Result r = run({QStringLiteral("closed-walk"), input, QStringLiteral("--json"), QStringLiteral("-o"), out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("closed-walk calibration refused"));
        QVERIFY(!QFile::exists(out));
        const QJsonArray reasons =
            QJsonDocument::fromJson(r.out).object()[QStringLiteral("verdict")].toObject()[QStringLiteral("reasons")].toArray();
        QVERIFY(!reasons.isEmpty());
        QCOMPARE(reasons[0].toObject()[QStringLiteral("issue")].toString(), code);
    }

    void calibrateAddsTheGyroBiasOfASixAxisRecording()
    {
        // A six-position recording of a 6-axis pointer: the gyro reads its bias and noise
        // in the holds and turns between them.
        std::mt19937_64 rng(5);
        accelnav::test::SyntheticSettings settings;
        settings.seed = 55;
        accelnav::test::SyntheticRecording rec = accelnav::test::synthesiseRecording(
            accelnav::test::randomSyntheticDevice(rng), accelnav::test::sixAxisPoses(), settings);
        const accelnav::dsp::Vec3 biasDps(-0.7, 0.45, 1.2);
        std::normal_distribution<double> noise(0.0, 0.1);
        for (std::size_t k = 0; k < rec.samples.size(); ++k) {
            const bool held = std::any_of(rec.holds.begin(), rec.holds.end(),
                                          [k](const accelnav::dsp::IndexRange& h) { return k >= h.begin && k < h.end; });
            rec.samples[k].hasGyro = true;
            rec.samples[k].gyroDps = biasDps + accelnav::dsp::Vec3(noise(rng), noise(rng), noise(rng))
                + (held ? accelnav::dsp::Vec3::Zero() : accelnav::dsp::Vec3(45.0, 30.0, -50.0));
        }
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("six_axis.csv"));
        QVERIFY(writeSession(session, rec.samples, settings.rateHz));
        const QString cal = dir.filePath(QStringLiteral("cal.json"));
        const Result r = run({QStringLiteral("calibrate"), session, QStringLiteral("--json"), QStringLiteral("-o"), cal});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        const QJsonArray bias = doc[QStringLiteral("calibration")].toObject()[QStringLiteral("gyro_bias_dps")].toArray();
        const QJsonArray standardError = doc[QStringLiteral("gyro_bias_standard_error_dps")].toArray();
        QCOMPARE(bias.size(), 3);
        QCOMPARE(standardError.size(), 3);
        for (int axis = 0; axis < 3; ++axis) {
            const double error = bias[axis].toDouble() - biasDps[axis];
            QVERIFY2(std::abs(error) < 4.0 * standardError[axis].toDouble() + 1e-6,
                     qPrintable(QStringLiteral("axis %1: %2 deg/s off, σ %3").arg(axis).arg(error).arg(standardError[axis].toDouble())));
        }
        accelnav::dsp::Calibration written;
        QVERIFY(!accelnav::io::readCalibration(cal.toStdString(), written));
        QVERIFY(written.gyroBiasDps.has_value());
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
