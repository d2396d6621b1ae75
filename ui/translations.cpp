#include "ui/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace accelnav::ui {

namespace {

/// Loads the accelnav translation for `locale`: the installed .qm beside the binary
/// (share/accelnav/translations, so an updated file wins without a rebuild), else the
/// copy embedded under :/i18n (the build tree, the tests).
bool loadOwnTranslation(QTranslator& translator, const QLocale& locale)
{
    const QString installed =
        QCoreApplication::applicationDirPath() + QStringLiteral("/" ACCELNAV_TRANSLATIONS_FROM_BINDIR);
    for (const QString& dir : {installed, QStringLiteral(":/i18n")}) {
        if (translator.load(locale, QStringLiteral("accelnav"), QStringLiteral("_"), dir))
            return true;
    }
    return false;
}

} // namespace

QString installTranslations(QCoreApplication& app, const QString& languageOverride)
{
    const QLocale locale = languageOverride.isEmpty() ? QLocale::system() : QLocale(languageOverride);
    if (!languageOverride.isEmpty())
        QLocale::setDefault(locale);
    if (locale.language() == QLocale::English || locale.language() == QLocale::C)
        return QStringLiteral("en");

    auto* own = new QTranslator(&app);
    if (!loadOwnTranslation(*own, locale)) {
        delete own;
        return QStringLiteral("en");
    }
    QCoreApplication::installTranslator(own);
    // Qt's own strings (dialog buttons, the wizard's Back/Next) where the system has them.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    return QLocale::languageToCode(locale.language());
}

} // namespace accelnav::ui
