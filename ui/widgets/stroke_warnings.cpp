#include "ui/widgets/stroke_warnings.h"

#include "dsp/finding.h"

#include <array>

namespace accelnav::ui {

namespace {

using C = dsp::FindingCode;

/// What a warning code reads as: a few words for the table and a sentence for the tooltip.
struct WarningText {
    dsp::FindingCode code;
    const char* shortText;
    const char* explanation;
};

constexpr std::array kTexts{
    WarningText{C::MovedDuringRest, QT_TRANSLATE_NOOP("StrokeWarnings", "moved during rest"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The pointer moved while it should have been still before or after "
                                                    "the stroke; tilt and gravity are less certain.")},
    WarningText{C::Saturated, QT_TRANSLATE_NOOP("StrokeWarnings", "saturated"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The acceleration reached the end of the sensor's range during the stroke.")},
    WarningText{C::ShortRest, QT_TRANSLATE_NOOP("StrokeWarnings", "short rest"),
                QT_TRANSLATE_NOOP("StrokeWarnings",
                                  "The still time before or after the stroke was too short to measure the tilt well.")},
    WarningText{C::DroppedSamples, QT_TRANSLATE_NOOP("StrokeWarnings", "dropped samples"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "Samples were lost during the stroke; the distance may be wrong.")},
    WarningText{C::BelowResolution, QT_TRANSLATE_NOOP("StrokeWarnings", "near resolution"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "Part of the motion may be below what the sensor can resolve.")},
    WarningText{C::NotRefined, QT_TRANSLATE_NOOP("StrokeWarnings", "not refined"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The start and end of the motion could not be found in the data; the "
                                                    "button times were used.")},
    WarningText{C::LargeTiltChange, QT_TRANSLATE_NOOP("StrokeWarnings", "large tilt change"),
                QT_TRANSLATE_NOOP("StrokeWarnings",
                                  "The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.")},
    WarningText{C::Truncated, QT_TRANSLATE_NOOP("StrokeWarnings", "truncated"),
                QT_TRANSLATE_NOOP("StrokeWarnings", "The data ended before the rest after the stroke was complete.")},
};

const WarningText* find(dsp::FindingCode code)
{
    for (const WarningText& t : kTexts)
        if (code == t.code)
            return &t;
    return nullptr;
}

} // namespace

// A code without a text of its own (button-window, …) reads as its stable code.
QString StrokeWarnings::shortText(dsp::FindingCode code)
{
    const WarningText* text = find(code);
    return text != nullptr ? tr(text->shortText) : QString::fromLatin1(dsp::toString(code));
}

QString StrokeWarnings::explanation(dsp::FindingCode code)
{
    const WarningText* text = find(code);
    return text != nullptr ? tr(text->explanation) : QString::fromLatin1(dsp::toString(code));
}

QString StrokeWarnings::joined(const std::vector<dsp::Finding>& warnings)
{
    QStringList texts;
    for (const dsp::Finding& w : warnings)
        texts.append(shortText(w.code));
    return texts.join(QStringLiteral(", "));
}

QString StrokeWarnings::explained(const std::vector<dsp::Finding>& warnings)
{
    QStringList texts;
    for (const dsp::Finding& w : warnings)
        texts.append(explanation(w.code));
    return texts.join(QLatin1Char('\n'));
}

} // namespace accelnav::ui
