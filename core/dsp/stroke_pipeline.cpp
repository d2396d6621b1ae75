#include "dsp/stroke_pipeline.h"

#include <algorithm>

namespace accelnav::dsp {

StrokeSegmenter::Settings segmenterSettingsFor(const PipelineSettings& settings)
{
    StrokeSegmenter::Settings seg;
    seg.mode = settings.segmentation;
    seg.sampleRateHz = settings.sampleRateHz;
    // The window must reach back past the earliest motion start the refinement searches.
    seg.restBeforeS = std::max(seg.restBeforeS, settings.refine.searchBeforeS + settings.refine.restUseS);
    seg.restAfterS = std::max(seg.restAfterS, settings.refine.searchAfterS + settings.refine.restUseS);
    seg.autoMinThresholdG = settings.refine.minThresholdG;
    return seg;
}

Calibration reduceToSixPosition(const Calibration& calibration)
{
    if (calibration.model != CalibrationModel::Full)
        return calibration;
    Calibration c = calibration;
    c.model = CalibrationModel::SixPosition;
    for (int i = 0; i < 3; ++i)
        c.scale[i] = 1.0 / calibration.matrix(i, i);
    return c;
}

StrokePipeline::StrokePipeline(const PipelineSettings& settings, const Calibration& calibration)
    : m_calibration(settings.preset == Preset::Thesis ? reduceToSixPosition(calibration) : calibration)
    , m_segmenter(segmenterSettingsFor(settings))
    , m_estimator(settings)
{
}

std::optional<StrokeResult> StrokePipeline::push(const Sample& raw)
{
    Sample s = raw;
    s.accelG = m_calibration.apply(raw.accelG);
    if (m_hasLast && s.tS - m_last.tS > 1.5 / settings().sampleRateHz)
        ++m_diagnostics.timeGaps;
    m_last = s;
    m_hasLast = true;
    ++m_diagnostics.samples;
    if (!m_segmenter.update(s))
        return std::nullopt;
    return takeResult();
}

std::optional<StrokeResult> StrokePipeline::finish()
{
    if (!m_segmenter.finish())
        return std::nullopt;
    return takeResult();
}

std::optional<StrokeResult> StrokePipeline::provisional()
{
    if (!m_segmenter.inStroke() && !m_segmenter.awaitingRestAfter())
        return std::nullopt;
    return m_estimator.estimate(m_segmenter.currentWindow(), static_cast<int>(m_diagnostics.strokes));
}

std::optional<StrokeResult> StrokePipeline::takeResult()
{
    const StrokeWindow window = m_segmenter.takeWindow();
    StrokeResult r = m_estimator.estimate(window, static_cast<int>(m_diagnostics.strokes));
    ++m_diagnostics.strokes;
    return r;
}

} // namespace accelnav::dsp
