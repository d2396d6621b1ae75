#include "ui/stroke_warnings.h"

#include "dsp/stroke_estimator.h"

namespace accelnav::ui {

namespace w = dsp::warning;

QString StrokeWarnings::shortText(const std::string& code)
{
    if (code == w::kMovedDuringRest)
        return tr("moved during rest");
    if (code == w::kSaturated)
        return tr("saturated");
    if (code == w::kShortRest)
        return tr("short rest");
    if (code == w::kDroppedSamples)
        return tr("dropped samples");
    if (code == w::kBelowResolution)
        return tr("near resolution");
    if (code == w::kNotRefined)
        return tr("not refined");
    if (code == w::kLargeTiltChange)
        return tr("large tilt change");
    if (code == w::kTruncated)
        return tr("truncated");
    return QString::fromStdString(code);
}

QString StrokeWarnings::explanation(const std::string& code)
{
    if (code == w::kMovedDuringRest)
        return tr("The pointer moved while it should have been still before or after the stroke; tilt and "
                  "gravity are less certain.");
    if (code == w::kSaturated)
        return tr("The acceleration reached the end of the sensor's range during the stroke.");
    if (code == w::kShortRest)
        return tr("The still time before or after the stroke was too short to measure the tilt well.");
    if (code == w::kDroppedSamples)
        return tr("Samples were lost during the stroke; the distance may be wrong.");
    if (code == w::kBelowResolution)
        return tr("Part of the motion may be below what the sensor can resolve.");
    if (code == w::kNotRefined)
        return tr("The start and end of the motion could not be found in the data; the button times were used.");
    if (code == w::kLargeTiltChange)
        return tr("The pointer tilted by more than 5° during the stroke; gravity leaks into the distance.");
    if (code == w::kTruncated)
        return tr("The data ended before the rest after the stroke was complete.");
    return QString::fromStdString(code);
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
