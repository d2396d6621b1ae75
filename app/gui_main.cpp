// accelnav: the console. Opens on the simulated pointer unless a port, a replay or a
// saved source says otherwise; --screenshot saves a PNG of the window and quits.

#include "acquisition/live_types.h"
#include "ui/app_icon.h"
#include "ui/app_settings.h"
#include "ui/live/main_window.h"
#include "ui/translations.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSettings>
#include <QStringList>
#include <QTimer>

#include <cstdio>
#include <optional>

namespace {

using accelnav::acquisition::SourceConfig;

/// Reads the options; false with a message when they make no sense.
bool sourceFromOptions(const QCommandLineParser& parser, SourceConfig& config, QString& error)
{
    if (parser.isSet(QStringLiteral("replay")) && parser.isSet(QStringLiteral("port"))) {
        error = QStringLiteral("--replay and --port exclude each other");
        return false;
    }
    if (parser.isSet(QStringLiteral("replay"))) {
        config.kind = SourceConfig::Kind::Replay;
        config.replayPath = parser.value(QStringLiteral("replay"));
        if (!QFileInfo::exists(config.replayPath)) {
            error = config.replayPath + QStringLiteral(": no such file");
            return false;
        }
    } else if (parser.isSet(QStringLiteral("port"))) {
        config.kind = SourceConfig::Kind::Serial;
        config.portName = parser.value(QStringLiteral("port"));
    } else if (parser.isSet(QStringLiteral("simulate"))) {
        config.kind = SourceConfig::Kind::Simulated;
    }
    if (parser.isSet(QStringLiteral("seed"))) {
        bool ok = false;
        const qulonglong seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
        if (!ok || seed < 1 || seed > 1000000) {
            error = QStringLiteral("--seed: a whole number from 1 to 1000000");
            return false;
        }
        config.simulatorSeed = seed;
    }
    if (parser.isSet(QStringLiteral("protocol"))) {
        const QString protocol = parser.value(QStringLiteral("protocol"));
        if (!accelnav::dsp::parseEnum(protocol.toStdString(), config.protocol)) {
            error = QStringLiteral("--protocol: zstar3 or line, not ") + protocol;
            return false;
        }
    }
    if (parser.isSet(QStringLiteral("baud"))) {
        bool ok = false;
        config.baud = parser.value(QStringLiteral("baud")).toInt(&ok);
        if (!ok || config.baud <= 0) {
            error = QStringLiteral("--baud: a positive number");
            return false;
        }
    }
    return true;
}

/// The console's options (docs/cli.md §9).
void describeOptions(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QStringLiteral("accelnav navigation console for an accelerometer-only surgical pointer"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOptions({
        {QStringLiteral("replay"), QStringLiteral("Replay a session file as the source."), QStringLiteral("FILE")},
        {QStringLiteral("port"), QStringLiteral("Read the pointer from a serial port."), QStringLiteral("DEV")},
        {QStringLiteral("protocol"), QStringLiteral("Serial protocol: zstar3 or line."), QStringLiteral("NAME")},
        {QStringLiteral("baud"), QStringLiteral("Serial baud rate."), QStringLiteral("N")},
        {QStringLiteral("simulate"), QStringLiteral("Use the simulated pointer (the default).")},
        {QStringLiteral("seed"), QStringLiteral("The simulated pointer's seed: its device and strokes."), QStringLiteral("S")},
        {QStringLiteral("calibration"), QStringLiteral("Make a calibration file the active one."), QStringLiteral("CAL.json")},
        {QStringLiteral("review"), QStringLiteral("Open a session in the review window."), QStringLiteral("FILE")},
        {QStringLiteral("language"), QStringLiteral("Language: en or es (default: the system's)."), QStringLiteral("CODE")},
        {QStringLiteral("screenshot"), QStringLiteral("Save a PNG of the main window (with --quit-after)."), QStringLiteral("PATH")},
        {QStringLiteral("quit-after"), QStringLiteral("Quit after this many seconds."), QStringLiteral("SECONDS")},
    });
}

/// --help and --version, answered before the QApplication so that they need no display;
/// the exit code when one was asked for. Anything else, malformed options included, is left
/// to the QApplication's parse, which knows the window system's own options (-platform …).
std::optional<int> answerWithoutDisplay(QCommandLineParser& parser, int& argc, char** argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    static_cast<void>(parser.parse(arguments));
    const bool help = parser.isSet(QStringLiteral("help"));
    if (!help && !parser.isSet(QStringLiteral("version")))
        return std::nullopt;
    // The usage line names the program as it was called, which needs an application object.
    const QCoreApplication core(argc, argv);
    if (help)
        std::fputs(qPrintable(parser.helpText()), stdout);
    else
        std::printf("%s %s\n", qPrintable(QCoreApplication::applicationName()), ACCELNAV_VERSION);
    return 0;
}

} // namespace

int main(int argc, char* argv[])
{
    QCoreApplication::setOrganizationName(QStringLiteral("accelnav"));
    QCoreApplication::setApplicationName(QStringLiteral("accelnav"));
    QCoreApplication::setApplicationVersion(QStringLiteral(ACCELNAV_VERSION));
    QCommandLineParser parser;
    describeOptions(parser);
    if (const std::optional<int> code = answerWithoutDisplay(parser, argc, argv))
        return *code;

    QApplication app(argc, argv);
    QApplication::setWindowIcon(accelnav::ui::appIcon());
    parser.process(app);

    QSettings store;
    accelnav::ui::AppSettings settings(store);
    const QString language = parser.isSet(QStringLiteral("language")) ? parser.value(QStringLiteral("language"))
                                                                       : settings.language();
    accelnav::ui::installTranslations(app, language);

    SourceConfig source = settings.sourceConfig();
    QString error;
    if (!sourceFromOptions(parser, source, error)) {
        std::fprintf(stderr, "accelnav: %s\n", qPrintable(error));
        return 2;
    }
    double quitAfterS = 0.0;
    if (parser.isSet(QStringLiteral("quit-after"))) {
        bool ok = false;
        quitAfterS = parser.value(QStringLiteral("quit-after")).toDouble(&ok);
        if (!ok || quitAfterS <= 0.0) {
            std::fprintf(stderr, "accelnav: --quit-after: a positive number of seconds\n");
            return 2;
        }
    }
    const QString screenshot = parser.value(QStringLiteral("screenshot"));
    if (!screenshot.isEmpty() && quitAfterS <= 0.0)
        quitAfterS = 8.0;

    accelnav::ui::MainWindow window(settings);
    if (parser.isSet(QStringLiteral("calibration"))) {
        if (!window.loadCalibration(parser.value(QStringLiteral("calibration")), error)) {
            std::fprintf(stderr, "accelnav: %s\n", qPrintable(error));
            return 2;
        }
    }
    window.show();
    window.connectSource(source);
    if (parser.isSet(QStringLiteral("review")))
        window.openSessionReview(parser.value(QStringLiteral("review")));

    int exitCode = 0;
    if (quitAfterS > 0.0) {
        QTimer::singleShot(static_cast<int>(quitAfterS * 1000.0), &window, [&] {
            if (!screenshot.isEmpty()) {
                if (window.saveScreenshot(screenshot)) {
                    std::printf("accelnav: screenshot written to %s\n", qPrintable(screenshot));
                } else {
                    std::fprintf(stderr, "accelnav: %s: the screenshot could not be written\n", qPrintable(screenshot));
                    exitCode = 1;
                }
            }
            window.close();
            QCoreApplication::exit(exitCode);
        });
    }
    const int code = QApplication::exec();
    return exitCode != 0 ? exitCode : code;
}
