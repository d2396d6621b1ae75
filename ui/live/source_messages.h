#pragma once

// The acquisition layer's notes as the user reads them. core/acquisition speaks English
// (its notes also go to logs and the command line); the console translates them here,
// at the boundary, by recognising each note's English template and filling the
// translated one with the same values (numbers in the user's locale).

#include <QCoreApplication>
#include <QString>

namespace accelnav::ui {

/// Translates source names, link notes and recorder errors of core/acquisition.
class SourceMessages final {
    Q_DECLARE_TR_FUNCTIONS(accelnav::ui::SourceMessages)
public:
    /// The note in the user's language; a note of no known shape comes back as it is.
    [[nodiscard]] static QString translate(const QString& note);
};

} // namespace accelnav::ui
