// The Spanish translation: embedded in the console, chosen by the override or the locale,
// complete (no unfinished message in the .ts), and it reaches the windows, with Spanish
// number formatting.

#include "acquisition/live_types.h"
#include "ui/app_settings.h"
#include "ui/live/main_window.h"
#include "ui/live/source_messages.h"
#include "ui/translations.h"
#include "ui/widgets/stroke_table_model.h"
#include "console_test_support.h"

#include <QAbstractButton>
#include <QAction>
#include <QFile>
#include <QLabel>
#include <QTabWidget>
#include <QTranslator>
#include <QLocale>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>
#include <QXmlStreamReader>

#include <algorithm>

using namespace accelnav;

namespace {

/// The placeholders of a text, sorted, each once with its count of uses ignored
/// ("%1 … %2 … %1" → {%1, %2}); plural forms (numerusform) are joined, so %n counts too.
QStringList placeholders(const QString& text)
{
    static const QRegularExpression placeholder(QStringLiteral("%(?:\\d+|n|L\\d+)"));
    QStringList found;
    for (auto it = placeholder.globalMatch(text); it.hasNext();)
        found.append(it.next().captured(0));
    found.removeDuplicates();
    found.sort();
    return found;
}

/// Every text a user can read in a window, in the order the widgets were made: labels,
/// buttons, tabs, menu and toolbar actions, tooltips.
QStringList visibleTexts(const QWidget& window)
{
    QStringList texts;
    const auto add = [&texts](const QString& text) {
        QString plain = text;
        plain.remove(QRegularExpression(QStringLiteral("<[^>]*>")));   // rich-text tags
        plain.remove(QLatin1Char('&'));                                  // mnemonics
        // The status bar joins its parts with " · ": each part is a text of its own.
        for (const QString& part : plain.split(QStringLiteral(" · ")))
            texts.append(part.trimmed());
    };
    for (const QWidget* w : window.findChildren<QWidget*>()) {
        if (const auto* label = qobject_cast<const QLabel*>(w))
            add(label->text());
        if (const auto* button = qobject_cast<const QAbstractButton*>(w))
            add(button->text());
        if (const auto* tabs = qobject_cast<const QTabWidget*>(w))
            for (int i = 0; i < tabs->count(); ++i)
                add(tabs->tabText(i));
        add(w->toolTip());
        add(w->windowTitle());
    }
    for (const QAction* a : window.findChildren<QAction*>()) {
        add(a->text());
        add(a->toolTip());
    }
    return texts;
}

/// The main window on the simulated pointer, once the source has ended by itself.
QStringList mainWindowTexts(ui::AppSettings& settings)
{
    ui::MainWindow window(settings);
    window.show();
    // A source that ends by itself after two strokes: the window is then in the same
    // state however fast the machine ran it (a slow, sanitized build included).
    acquisition::SourceConfig simulated;
    simulated.simulatorRealTime = false;
    simulated.simulatorStrokes = 2;
    window.connectSource(simulated);
    if (!QTest::qWaitFor([&] { return !window.isConnected() && window.strokesFinished() >= 2; }, 60000))
        return {};   // the caller's comparison of the two windows fails
    // The numbers in the status bar differ between two runs; the words must not.
    QStringList texts = visibleTexts(window);
    for (QString& t : texts)
        t.replace(QRegularExpression(QStringLiteral("[-+]?\\d+([.,]\\d+)?")), QStringLiteral("#"));
    return texts;
}

} // namespace

class TestTranslations final : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void tsFileIsComplete()
    {
        QFile ts(QStringLiteral(ACCELNAV_TS_FILE));
        QVERIFY(ts.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&ts);
        int messages = 0;
        int unfinished = 0;
        int empty = 0;
        int located = 0;
        QStringList strayContexts;
        QStringList placeholderMismatches;
        QString source;
        while (!xml.atEnd()) {
            xml.readNext();
            if (!xml.isStartElement())
                continue;
            // A context is the class tr() runs in: "accelnav::ui::MainWindow", the report's
            // PDF texts ("accelnav::report::ReportPdf"), or a Q_DECLARE_TR_FUNCTIONS name. Anything else is lupdate guessing wrong, and
            // those texts would never be found at run time.
            if (xml.name() == QLatin1String("name")) {
                const QString context = xml.readElementText();
                if (!context.startsWith(QStringLiteral("accelnav::ui::")) && !context.startsWith(QStringLiteral("accelnav::report::"))
                    && context != QLatin1String("StrokeWarnings"))
                    strayContexts.append(context);
                continue;
            }
            if (xml.name() == QLatin1String("message"))
                ++messages;
            // lupdate keeps where each message is used, so a translator sees it in context.
            if (xml.name() == QLatin1String("location"))
                ++located;
            if (xml.name() == QLatin1String("source"))
                source = xml.readElementText();
            if (xml.name() == QLatin1String("translation")) {
                if (xml.attributes().value(QStringLiteral("type")) == QLatin1String("unfinished"))
                    ++unfinished;
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                if (text.trimmed().isEmpty())
                    ++empty;
                if (placeholders(text) != placeholders(source))
                    placeholderMismatches.append(source);
            }
        }
        QVERIFY(!xml.hasError());
        QVERIFY2(strayContexts.isEmpty(), qPrintable(strayContexts.join(QStringLiteral(", "))));
        QVERIFY2(messages > 300, qPrintable(QString::number(messages)));
        QCOMPARE(unfinished, 0);
        QCOMPARE(empty, 0);
        QVERIFY2(located >= messages, qPrintable(QStringLiteral("%1 locations for %2 messages").arg(located).arg(messages)));
        QVERIFY2(placeholderMismatches.isEmpty(), qPrintable(placeholderMismatches.join(QStringLiteral("\n"))));
    }

    void placeholdersAreCompared()
    {
        // The check above must see a dropped or renumbered placeholder.
        QCOMPARE(placeholders(QStringLiteral("%1 of %2 poses")), placeholders(QStringLiteral("%2 de %1 posiciones")));
        QVERIFY(placeholders(QStringLiteral("%1 of %2 poses")) != placeholders(QStringLiteral("%1 posiciones")));
        QVERIFY(placeholders(QStringLiteral("%n strokes")) != placeholders(QStringLiteral("trazos")));
    }

    void englishNeedsNoTranslation()
    {
        QCOMPARE(ui::installTranslations(*qApp, QStringLiteral("en")), QStringLiteral("en"));
    }

    void spanishReachesTheWindows()
    {
        QCOMPARE(ui::installTranslations(*qApp, QStringLiteral("es")), QStringLiteral("es"));
        test::TestSettings store;
        ui::AppSettings settings(*store.store);
        ui::MainWindow window(settings);
        QCOMPARE(window.windowTitle(), QStringLiteral("accelnav — consola de navegación"));
        QCOMPARE(window.strokeModel()->headerData(ui::StrokeTableModel::Distance, Qt::Horizontal).toString(),
                 QStringLiteral("Distancia (cm)"));
        // Numbers as a Spanish reader writes them.
        QCOMPARE(QLocale().toString(2.98, 'f', 2), QStringLiteral("2,98"));
    }

    void spanishMainWindowShowsNoEnglish()
    {
        // The same window in English and in Spanish; widget by widget, no text may stay
        // English, except words that are the same in both languages.
        // (Numbers are masked as "#": "# ± # cm" and "# Hz" read the same in both.)
        const QStringList same{QStringLiteral("OpenIGTLink"), QStringLiteral("OpenIGTLink…"), QStringLiteral("English"),
                               QStringLiteral("Español"), QStringLiteral("# ± # cm"), QStringLiteral("# Hz")};
        for (QTranslator* t : qApp->findChildren<QTranslator*>())
            QCoreApplication::removeTranslator(t);
        QLocale::setDefault(QLocale(QLocale::English));
        test::TestSettings englishStore;
        ui::AppSettings englishSettings(*englishStore.store);
        const QStringList english = mainWindowTexts(englishSettings);
        QCOMPARE(ui::installTranslations(*qApp, QStringLiteral("es")), QStringLiteral("es"));
        test::TestSettings spanishStore;
        ui::AppSettings spanishSettings(*spanishStore.store);
        const QStringList spanish = mainWindowTexts(spanishSettings);
        QVERIFY2(spanish.size() == english.size(),
                 qPrintable(QStringLiteral("%1 texts in English, %2 in Spanish\nEnglish: %3\nSpanish: %4")
                                .arg(english.size())
                                .arg(spanish.size())
                                .arg(english.join(QStringLiteral(" | ")), spanish.join(QStringLiteral(" | ")))));
        QStringList untranslated;
        static const QRegularExpression word(QStringLiteral("[A-Za-z]{2,}"));
        for (qsizetype i = 0; i < english.size(); ++i) {
            const QString& text = english[i];
            if (text == spanish[i] && text.contains(word) && !same.contains(text))
                untranslated.append(text);
        }
        QVERIFY2(untranslated.isEmpty(), qPrintable(untranslated.join(QStringLiteral(" | "))));
        // The status bar's note from core/acquisition is among the texts compared.
        QVERIFY2(std::any_of(spanish.begin(), spanish.end(),
                             [](const QString& t) { return t == QStringLiteral("apuntador simulado: # trazos hechos"); }),
                 qPrintable(spanish.join(QStringLiteral(" | "))));
        QVERIFY(english.size() > 50);
    }

    void sourceNotesAreTranslatedAtTheBoundary_data()
    {
        QTest::addColumn<QString>("note");
        QTest::addColumn<QString>("spanish");
        QTest::newRow("seed") << QStringLiteral("simulated pointer (seed 7)") << QStringLiteral("apuntador simulado (semilla 7)");
        // A value that is itself a note is translated too; numbers in the Spanish way.
        QTest::newRow("stale") << QStringLiteral("simulated pointer: no data for 1.5 s")
                               << QStringLiteral("apuntador simulado: sin datos durante 1,5 s");
        QTest::newRow("link lost") << QStringLiteral("/dev/ttyACM0: link lost (Resource busy); retrying every 1 s")
                                   << QStringLiteral("/dev/ttyACM0: enlace perdido (Resource busy); se reintenta cada 1 s");
        QTest::newRow("baud, no group separator") << QStringLiteral("/dev/ttyUSB0: line protocol at 115200 baud")
                                                   << QStringLiteral("/dev/ttyUSB0: protocolo de líneas a 115200 baudios");
        QTest::newRow("unknown shape") << QStringLiteral("something else") << QStringLiteral("something else");
    }

    void sourceNotesAreTranslatedAtTheBoundary()
    {
        QFETCH(QString, note);
        QFETCH(QString, spanish);
        QCOMPARE(ui::installTranslations(*qApp, QStringLiteral("es")), QStringLiteral("es"));
        QCOMPARE(ui::SourceMessages::translate(note), spanish);
    }
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
