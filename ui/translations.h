#pragma once

// Choosing the console's language: the system locale, unless the settings override it.

#include <QString>

class QCoreApplication;

namespace accelnav::ui {

/// Installs the accelnav translation (embedded under :/i18n) and Qt's own for the
/// language: `languageOverride` "en" or "es", empty for the system locale. Returns the
/// language in use ("en" when no translation applies). Call once, before any window.
QString installTranslations(QCoreApplication& app, const QString& languageOverride);

} // namespace accelnav::ui
