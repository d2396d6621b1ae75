#pragma once

// The stroke findings of dsp/stroke_estimator.h as the user reads them.

#include "dsp/finding.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <vector>

namespace accelnav::ui {

/// Translated short and long texts of the pipeline's stroke finding codes.
class StrokeWarnings final {
    Q_DECLARE_TR_FUNCTIONS(StrokeWarnings)
public:
    /// A few words for the table ("moved during rest"); the stable code for one without a text.
    [[nodiscard]] static QString shortText(dsp::FindingCode code);
    /// A sentence saying what the warning means and what to do about it.
    [[nodiscard]] static QString explanation(dsp::FindingCode code);
    /// All warnings of a stroke, short texts joined by ", ".
    [[nodiscard]] static QString joined(const std::vector<dsp::Finding>& warnings);
    /// All warnings of a stroke, one explanation per line.
    [[nodiscard]] static QString explained(const std::vector<dsp::Finding>& warnings);
};

} // namespace accelnav::ui
