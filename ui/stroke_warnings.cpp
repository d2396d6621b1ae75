#include "ui/stroke_warnings.h"

#include "dsp/stroke_estimator.h"

#include <array>

namespace accelnav::ui {

namespace {

namespace w = dsp::warning;

/// What a warning code reads as: a few words for the table and a sentence for the tooltip.
struct WarningText {
    const char* code;
    const char* shortText;
    const char* explanation;
};

constexpr std::array kTexts{
    WarningText{w::kMovedDuringRest, QT_TRANSLATE_NOOP("StrokeWarnings", "moved during rest"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The pointer moved while it should have been still before or after "
                                                    "the stroke; tilt and gravity are less certain.")},
    WarningText{w::kSaturated, QT_TRANSLATE_NOOP("StrokeWarnings", "saturated"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The acceleration reached the end of the sensor's range during the stroke.")},
    WarningText{w::kShortRest, QT_TRANSLATE_NOOP("StrokeWarnings", "short rest"),
                QT_TRANSLATE_NOOP("StrokeWarnings",
                                  "The still time before or after the stroke was too short to measure the tilt well.")},
    WarningText{w::kDroppedSamples, QT_TRANSLATE_NOOP("StrokeWarnings", "dropped samples"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "Samples were lost during the stroke; the distance may be wrong.")},
    WarningText{w::kBelowResolution, QT_TRANSLATE_NOOP("StrokeWarnings", "near resolution"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "Part of the motion may be below what the sensor can resolve.")},
    WarningText{w::kNotRefined, QT_TRANSLATE_NOOP("StrokeWarnings", "not refined"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The start and end of the motion could not be found in the data; the "
                                                    "button times were used.")},
    WarningText{w::kLargeTiltChange, QT_TRANSLATE_NOOP("StrokeWarnings", "large tilt change"),
                QT_TRANSLATE_NOOP("StrokeWarnings",
                                  "The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.")},
    WarningText{w::kTruncated, QT_TRANSLATE_NOOP("StrokeWarnings", "truncated"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The data ended before the rest after the stroke was complete.")},
};

const WarningText* find(const std::string& code)
{
    for (const WarningText& t : kTexts)
        if (code == t.code)
            return &t;
    return nullptr;
}

} // namespace

QString StrokeWarnings::shortText(const std::string& code)
{
    const WarningText* text = find(code);
    return text != nullptr ? tr(text->shortText) : QString::fromStdString(code);
}

QString StrokeWarnings::explanation(const std::string& code)
{
    const WarningText* text = find(code);
    return text != nullptr ? tr(text->explanation) : QString::fromStdString(code);
}

QString StrokeWarnings::joined(const std::vector<std::string>& codes)
{
    QStringList texts;
    for (const std::string& code : codes)
        texts.append(shortText(code));
    return texts.join(QStringLiteral(", "));
}

QString StrokeWarnings::explained(const std::vector<std::string>& codes)
{
    QStringList texts;
    for (const std::string& code : codes)
        texts.append(explanation(code));
    return texts.join(QLatin1Char('\n'));
}

} // namespace accelnav::ui
