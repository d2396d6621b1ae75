#pragma once

// The stroke warning codes of dsp/stroke_estimator.h as the user reads them.

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <string>
#include <vector>

namespace accelnav::ui {

/// Translated short and long texts of the pipeline's warning codes.
class StrokeWarnings final {
    Q_DECLARE_TR_FUNCTIONS(StrokeWarnings)
public:
    /// A few words for the table ("moved during rest").
    [[nodiscard]] static QString shortText(const std::string& code);
    /// A sentence saying what the warning means and what to do about it.
    [[nodiscard]] static QString explanation(const std::string& code);
    /// All codes of a stroke, short texts joined by ", ".
    [[nodiscard]] static QString joined(const std::vector<std::string>& codes);
    /// All codes of a stroke, one explanation per line.
    [[nodiscard]] static QString explained(const std::vector<std::string>& codes);
};

} // namespace accelnav::ui
