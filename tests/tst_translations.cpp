// The Spanish translation: embedded in the console, chosen by the override or the locale,
// complete (no unfinished message in the .ts), and it reaches the windows, with Spanish
// number formatting.

#include "ui/app_settings.h"
#include "ui/main_window.h"
#include "ui/stroke_table_model.h"
#include "ui/translations.h"
#include "console_test_support.h"

#include <QFile>
#include <QLocale>
#include <QStandardPaths>
#include <QTest>
#include <QXmlStreamReader>

using namespace accelnav;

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
        QStringList strayContexts;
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
            if (xml.name() == QLatin1String("translation")) {
                if (xml.attributes().value(QStringLiteral("type")) == QLatin1String("unfinished"))
                    ++unfinished;
                const QString text = xml.readElementText(QXmlStreamReader::IncludeChildElements);
                if (text.trimmed().isEmpty())
                    ++empty;
            }
        }
        QVERIFY(!xml.hasError());
        QVERIFY2(strayContexts.isEmpty(), qPrintable(strayContexts.join(QStringLiteral(", "))));
        QVERIFY2(messages > 300, qPrintable(QString::number(messages)));
        QCOMPARE(unfinished, 0);
        QCOMPARE(empty, 0);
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
};

QTEST_MAIN(TestTranslations)
#include "tst_translations.moc"
