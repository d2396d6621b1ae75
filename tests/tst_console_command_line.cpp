// The console's own command line as a user on a machine without a display meets it: the
// real `accelnav` binary, its environment emptied (no DISPLAY, WAYLAND_DISPLAY,
// QT_QPA_PLATFORM or XDG_RUNTIME_DIR), prints --help and --version and exits 0, and its
// manual page is made from them there by help2man, as the build makes it.

#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

/// A child process with nothing in its environment but `environment`.
Run runHeadless(const QString& program, const QStringList& args, const QProcessEnvironment& environment = {})
{
    QProcess p;
    p.setProcessEnvironment(environment);
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit)
        return r;
    r.exitCode = p.exitCode();
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

const QString kConsole = QStringLiteral(ACCELNAV_CONSOLE);

} // namespace

class TestConsoleCommandLine final : public QObject {
    Q_OBJECT

private slots:
    void helpPrintsTheUsageWithoutADisplay_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::newRow("--help") << QStringList{QStringLiteral("--help")};
        QTest::newRow("-h") << QStringList{QStringLiteral("-h")};
        // The window system's own options do not keep the help from being answered.
        QTest::newRow("-platform xcb --help") << QStringList{QStringLiteral("-platform"), QStringLiteral("xcb"),
                                                             QStringLiteral("--help")};
    }

    void helpPrintsTheUsageWithoutADisplay()
    {
        QFETCH(QStringList, arguments);
        const Run r = runHeadless(kConsole, arguments);
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        const QList<QByteArray> lines = r.out.split('\n');
        QCOMPARE(lines.front(), (QStringLiteral("Usage: ") + kConsole + QStringLiteral(" [options]")).toUtf8());
        QCOMPARE(lines.at(1), QByteArray("accelnav navigation console for an accelerometer-only surgical pointer"));
        for (const char* expected : {"  -h, --help", "  -v, --version", "  --replay <FILE>", "  --port <DEV>",
                                     "  --simulate", "  --seed <S>", "  --calibration <CAL.json>", "  --language <CODE>",
                                     "  --screenshot <PATH>", "  --quit-after <SECONDS>"})
            QVERIFY2(r.out.contains(QByteArray("\n") + expected), expected);
    }

    void versionPrintsTheVersionWithoutADisplay_data()
    {
        QTest::addColumn<QString>("option");
        QTest::newRow("--version") << QStringLiteral("--version");
        QTest::newRow("-v") << QStringLiteral("-v");
    }

    void versionPrintsTheVersionWithoutADisplay()
    {
        QFETCH(QString, option);
        const Run r = runHeadless(kConsole, {option});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY2(r.err.isEmpty(), r.err.constData());
        QCOMPARE(r.out, QByteArray("accelnav " ACCELNAV_VERSION "\n"));
    }

    void theManualPageIsMadeWithoutADisplay()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString page = dir.filePath(QStringLiteral("accelnav.1"));
        // help2man is a Perl script: the page is made with a PATH and nothing else.
        QProcessEnvironment pathOnly;
        pathOnly.insert(QStringLiteral("PATH"), QStringLiteral("/usr/bin:/bin"));
        const Run r = runHeadless(QStringLiteral(ACCELNAV_CMAKE),
                                  {QStringLiteral("-DHELP2MAN=" ACCELNAV_HELP2MAN), QStringLiteral("-DGZIP=" ACCELNAV_GZIP),
                                   QStringLiteral("-DPROGRAM=") + kConsole, QStringLiteral("-DINCLUDE=" ACCELNAV_MAN_INCLUDE),
                                   QStringLiteral("-DOUTPUT=") + page, QStringLiteral("-P"),
                                   QStringLiteral(ACCELNAV_MAN_PAGE_SCRIPT)},
                                  pathOnly);
        QVERIFY2(r.exitCode == 0, (r.out + r.err).constData());
        QFile file(page);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray troff = file.readAll();
        // The title line carries --version; the options come from --help.
        QVERIFY2(troff.contains("\n.TH ACCELNAV \"1\""), troff.left(400).constData());
        QVERIFY2(troff.contains("\"accelnav " ACCELNAV_VERSION "\""), troff.left(400).constData());
        QVERIFY(troff.contains("\\fB\\-\\-replay\\fR <FILE>"));
        QVERIFY(troff.contains("\\fB\\-\\-seed\\fR <S>"));
    }
};

QTEST_APPLESS_MAIN(TestConsoleCommandLine)
#include "tst_console_command_line.moc"
