// `cmake --install` of this build into a temporary prefix: every file the Debian package
// ships is where GNUInstallDirs puts it, and the installed accelnav-cli works from the
// installed files alone (cmake/AccelnavInstallDirs.cmake has the layout).

#include <QDir>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

class TestInstall final : public QObject {
    Q_OBJECT

private:
    struct Result {
        int exitCode = -1;
        QByteArray out;
        QByteArray err;
    };

    QTemporaryDir m_prefix;

    static Result run(const QString& program, const QStringList& args)
    {
        QProcess p;
        p.start(program, args);
        Result r;
        if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit)
            return r;
        r.exitCode = p.exitCode();
        r.out = p.readAllStandardOutput();
        r.err = p.readAllStandardError();
        return r;
    }

    [[nodiscard]] QString installed(const QString& path) const { return m_prefix.filePath(path); }
    [[nodiscard]] QString installedCli() const { return installed(QStringLiteral("bin/accelnav-cli")); }
    [[nodiscard]] QString demo(const char* name) const
    {
        return installed(QStringLiteral("share/accelnav/demo/") + QLatin1String(name));
    }

    static QList<int> iconSizes() { return {16, 22, 24, 32, 48, 64, 128, 256}; }

private slots:
    void initTestCase()
    {
        QVERIFY(m_prefix.isValid());
        const Result r = run(QStringLiteral(CMAKE_COMMAND),
                             {QStringLiteral("--install"), QStringLiteral(ACCELNAV_BUILD_DIR), QStringLiteral("--prefix"),
                              m_prefix.path()});
        QVERIFY2(r.exitCode == 0, r.err.constData());
    }

    void installsFile_data()
    {
        QTest::addColumn<QString>("path");
        QStringList paths = {QStringLiteral("bin/accelnav-cli"), QStringLiteral("share/man/man1/accelnav-cli.1.gz"),
                             QStringLiteral("share/accelnav/demo/session.csv"),
                             QStringLiteral("share/accelnav/demo/calibration.json"),
                             QStringLiteral("share/accelnav/demo/calibration_session.csv"),
                             QStringLiteral("share/accelnav/demo/ground_truth.json")};
        if (ACCELNAV_BUILD_GUI) {
            paths << QStringLiteral("bin/accelnav") << QStringLiteral("share/man/man1/accelnav.1.gz")
                  << QStringLiteral("share/applications/accelnav.desktop")
                  << QStringLiteral("share/accelnav/translations/accelnav_es.qm");
        }
        for (const QString& path : paths)
            QTest::newRow(qPrintable(path)) << path;
    }

    void installsFile()
    {
        QFETCH(QString, path);
        const QFileInfo info(installed(path));
        QVERIFY2(info.isFile(), qPrintable(path + QStringLiteral(" is not installed")));
        QVERIFY2(info.size() > 0, qPrintable(path + QStringLiteral(" is empty")));
        if (path.startsWith(QLatin1String("bin/")))
            QVERIFY(info.isExecutable());
    }

    void iconIsDrawnAtEachThemeSize_data()
    {
        QTest::addColumn<int>("sizePx");
        for (int size : iconSizes())
            QTest::newRow(qPrintable(QString::number(size))) << size;
    }

    void iconIsDrawnAtEachThemeSize()
    {
        if (!ACCELNAV_BUILD_GUI)
            QSKIP("the icon is installed with the console (ACCELNAV_BUILD_GUI)");
        QFETCH(int, sizePx);
        const QString path = QStringLiteral("share/icons/hicolor/%1x%1/apps/accelnav.png").arg(sizePx);
        const QImage icon(installed(path));
        QVERIFY2(!icon.isNull(), qPrintable(path + QStringLiteral(" is not a PNG")));
        QCOMPARE(icon.size(), QSize(sizePx, sizePx));
        // Drawn, not blank: the corner is transparent and the centre is the opaque tile.
        QCOMPARE(qAlpha(icon.pixel(0, 0)), 0);
        QCOMPARE(qAlpha(icon.pixel(sizePx / 2, sizePx / 2)), 255);
    }

    void desktopEntryStartsTheInstalledConsole()
    {
        if (!ACCELNAV_BUILD_GUI)
            QSKIP("the desktop entry is installed with the console (ACCELNAV_BUILD_GUI)");
        QFile entry(installed(QStringLiteral("share/applications/accelnav.desktop")));
        QVERIFY(entry.open(QIODevice::ReadOnly | QIODevice::Text));
        const QByteArrayList lines = entry.readAll().split('\n');
        QVERIFY(lines.contains("Exec=accelnav"));
        QVERIFY(lines.contains("Icon=accelnav"));
        QVERIFY(QFileInfo(installed(QStringLiteral("bin/accelnav"))).isExecutable());
    }

    void consoleFindsItsInstalledTranslation()
    {
        if (!ACCELNAV_BUILD_GUI)
            QSKIP("the translations are installed with the console (ACCELNAV_BUILD_GUI)");
        // The directory ui/translations.cpp looks in, relative to the installed binary.
        const QString dir = QDir(installed(QStringLiteral("bin"))).filePath(QStringLiteral(ACCELNAV_TRANSLATIONS_FROM_BINDIR));
        QTranslator translator;
        QVERIFY(translator.load(QLocale(QStringLiteral("es")), QStringLiteral("accelnav"), QStringLiteral("_"), dir));
        QVERIFY(!translator.isEmpty());
        QCOMPARE(translator.language().left(2), QStringLiteral("es"));
    }

    void manualPageIsTheCliHelp()
    {
        const Result page = run(QStringLiteral("gzip"), {QStringLiteral("-dc"), installed(QStringLiteral("share/man/man1/accelnav-cli.1.gz"))});
        QCOMPARE(page.exitCode, 0);
        QVERIFY(page.out.startsWith(".\\\" DO NOT MODIFY THIS FILE!  It was generated by help2man"));
        QVERIFY(page.out.contains(".TH ACCELNAV-CLI \"1\""));
        QVERIFY(page.out.contains("\"accelnav-cli " ACCELNAV_VERSION "\""));
        // Every command of --help is in the page, its usage line joined to its continuation.
        for (const char* command : {"process", "calibrate", "simulate", "record", "live", "report"})
            QVERIFY2(page.out.contains(QByteArray("accelnav\\-cli ") + command), command);
        QVERIFY(page.out.contains("[\\-\\-preset improved|\\:thesis|\\:imu]\n[\\-\\-integrator"));
    }

    void installedCliPrintsItsVersion()
    {
        const Result r = run(installedCli(), {QStringLiteral("--version")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, QByteArray("accelnav-cli " ACCELNAV_VERSION "\n"));
    }

    void installedCliProcessesTheInstalledDemo()
    {
        // The installed program on the installed demo finds every stroke of its ground
        // truth and reads exactly what the build tree's program reads on data/demo.
        QFile truthFile(demo("ground_truth.json"));
        QVERIFY(truthFile.open(QIODevice::ReadOnly));
        const qsizetype strokes = QJsonDocument::fromJson(truthFile.readAll()).object().value(QStringLiteral("strokes")).toArray().size();
        QCOMPARE(strokes, 20);
        const Result fromInstall = run(installedCli(), {QStringLiteral("process"), demo("session.csv"),
                                                        QStringLiteral("--calibration"), demo("calibration.json"),
                                                        QStringLiteral("--json")});
        QCOMPARE(fromInstall.exitCode, 0);
        QCOMPARE(fromInstall.out.count("\"distance_cm\""), strokes);
        const Result fromBuild = run(QStringLiteral(ACCELNAV_CLI),
                                     {QStringLiteral("process"), QStringLiteral(ACCELNAV_DATA_DIR "/demo/session.csv"),
                                      QStringLiteral("--calibration"), QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json"),
                                      QStringLiteral("--json")});
        QCOMPARE(fromBuild.exitCode, 0);
        QCOMPARE(fromInstall.out, fromBuild.out);
    }
};

QTEST_GUILESS_MAIN(TestInstall)
#include "tst_install.moc"
