#include "dsp/stroke_pipeline.h"

#include <algorithm>
#include <cmath>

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
    learnResolution(raw.accelG);
    if (m_hasLast && s.tS - m_last.tS > 1.5 / settings().sampleRateHz)
        ++m_diagnostics.timeGaps;
    m_last = s;
    m_hasLast = true;
    ++m_diagnostics.samples;
    const bool complete = m_segmenter.update(s);
    copySegmenterCounts();
    if (!complete)
        return std::nullopt;
    return takeResult();
}

std::optional<StrokeResult> StrokePipeline::finish()
{
    const bool complete = m_segmenter.finish();
    copySegmenterCounts();
    if (!complete)
        return std::nullopt;
    return takeResult();
}

void StrokePipeline::copySegmenterCounts()
{
    const StrokeSegmenter::Diagnostics& d = m_segmenter.diagnostics();
    if (d.pressesTooShort == m_diagnostics.pressesTooShort)
        return;
    m_diagnostics.pressesTooShort = d.pressesTooShort;
    m_diagnostics.pressTooShortS = d.pressTooShortS;
}

std::optional<StrokeResult> StrokePipeline::provisional()
{
    if (!m_segmenter.inStroke() && !m_segmenter.awaitingRestAfter())
        return std::nullopt;
    StrokeWindow window = m_segmenter.currentWindow();
    window.resolutionG = resolutionG();
    return m_estimator.estimate(window, static_cast<int>(m_diagnostics.strokes));
}

void StrokePipeline::learnResolution(const Vec3& rawG)
{
    // A quantised reading moves by whole steps, so the smallest change seen is one step.
    // Changes below a micro-g are the rounding of a text file, not the sensor's.
    constexpr double kSmallestStepG = 1e-6;
    if (m_hasLast) {
        for (int i = 0; i < 3; ++i) {
            const double step = std::abs(rawG[i] - m_lastRawG[i]);
            if (step > kSmallestStepG && (m_rawStepG[i] == 0.0 || step < m_rawStepG[i]))
                m_rawStepG[i] = step;
        }
    }
    m_lastRawG = rawG;
}

double StrokePipeline::resolutionG() const
{
    // Through the calibration's gain on each axis; the coarsest axis stands for all.
    const Mat3 gain = m_calibration.model == CalibrationModel::Full ? m_calibration.matrix
        : m_calibration.model == CalibrationModel::SixPosition ? Mat3(m_calibration.scale.cwiseInverse().asDiagonal())
                                                               : Mat3::Identity();
    double resolution = 0.0;
    for (int i = 0; i < 3; ++i)
        resolution = std::max(resolution, m_rawStepG[i] * std::abs(gain(i, i)));
    return resolution;
}

std::optional<StrokeResult> StrokePipeline::takeResult()
{
    StrokeWindow window = m_segmenter.takeWindow();
    window.resolutionG = resolutionG();
    StrokeResult r = m_estimator.estimate(window, static_cast<int>(m_diagnostics.strokes));
    ++m_diagnostics.strokes;
    return r;
}

} // namespace accelnav::dsp
