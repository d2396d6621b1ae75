#include "ui/stroke_warnings.h"

namespace accelnav::ui {

using C = dsp::FindingCode;

QString StrokeWarnings::shortText(dsp::FindingCode code)
{
    switch (code) {
    case C::MovedDuringRest: return tr("moved during rest");
    case C::Saturated: return tr("saturated");
    case C::ShortRest: return tr("short rest");
    case C::DroppedSamples: return tr("dropped samples");
    case C::BelowResolution: return tr("near resolution");
    case C::NotRefined: return tr("not refined");
    case C::LargeTiltChange: return tr("large tilt change");
    case C::Truncated: return tr("truncated");
    default: break;   // a code without a text of its own (button-window, …): the stable code
    }
    return QString::fromLatin1(dsp::toString(code));
}

QString StrokeWarnings::explanation(dsp::FindingCode code)
{
    switch (code) {
    case C::MovedDuringRest:
        return tr("The pointer moved while it should have been still before or after the stroke; tilt and "
                  "gravity are less certain.");
    case C::Saturated:
        return tr("The acceleration reached the end of the sensor's range during the stroke.");
    case C::ShortRest:
        return tr("The still time before or after the stroke was too short to measure the tilt well.");
    case C::DroppedSamples:
        return tr("Samples were lost during the stroke; the distance may be wrong.");
    case C::BelowResolution:
        return tr("Part of the motion may be below what the sensor can resolve.");
    case C::NotRefined:
        return tr("The start and end of the motion could not be found in the data; the button times were used.");
    case C::LargeTiltChange:
        return tr("The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.");
    case C::Truncated: return tr("The data ended before the rest after the stroke was complete.");
    default: break;   // a code without a text of its own (button-window, …): the stable code
    }
    return QString::fromLatin1(dsp::toString(code));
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
