#pragma once

// The whole streaming pipeline: raw samples in, stroke results out. Shared by the
// command line, file replay and the live worker, so every path computes the same.

#include "dsp/calibration.h"
#include "dsp/pipeline_settings.h"
#include "dsp/segmentation.h"
#include "dsp/stroke_estimator.h"

#include <optional>

namespace accelnav::dsp {

/// Calibrates each raw sample, cuts strokes out of the stream and estimates them.
class StrokePipeline {
public:
    struct Diagnostics {
        std::size_t samples = 0;
        std::size_t strokes = 0;
        std::size_t timeGaps = 0;   ///< steps longer than 1.5 sample periods
        std::size_t pressesTooShort = 0;    ///< finding press-too-short: presses no stroke could be measured from
        std::vector<double> pressTooShortS; ///< their press times, s (the first StrokeSegmenter::kMaxPressTimes)
    };

    StrokePipeline(const PipelineSettings& settings, const Calibration& calibration);

    /// Feeds one raw sample; returns a result when it completed a stroke.
    [[nodiscard]] std::optional<StrokeResult> push(const Sample& raw);
    /// End of data: the result of a stroke still open, if any.
    [[nodiscard]] std::optional<StrokeResult> finish();
    /// A provisional estimate of the stroke in progress or awaiting its rest (for the live view), if any.
    [[nodiscard]] std::optional<StrokeResult> provisional();

    [[nodiscard]] bool inStroke() const { return m_segmenter.inStroke(); }
    /// A stroke has ended (button released) and waits for the rest after it.
    [[nodiscard]] bool awaitingRestAfter() const { return m_segmenter.awaitingRestAfter(); }
    [[nodiscard]] const Sample& lastCalibrated() const { return m_last; }
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const PipelineSettings& settings() const { return m_estimator.settings(); }
    [[nodiscard]] const Calibration& calibration() const { return m_calibration; }

    /// Smallest step of the calibrated readings seen so far (the sensor's resolution;
    /// 0 until two different readings have been seen).
    [[nodiscard]] double resolutionG() const;

private:
    [[nodiscard]] std::optional<StrokeResult> takeResult();
    void copySegmenterCounts();
    void learnResolution(const Vec3& rawG);

    Calibration m_calibration;
    StrokeSegmenter m_segmenter;
    StrokeEstimator m_estimator;
    Diagnostics m_diagnostics;
    Sample m_last;
    bool m_hasLast = false;
    Vec3 m_lastRawG = Vec3::Zero();
    Vec3 m_rawStepG = Vec3::Zero();   ///< per axis, 0 = not seen yet
};

/// Segmenter settings that go with the pipeline settings.
[[nodiscard]] StrokeSegmenter::Settings segmenterSettingsFor(const PipelineSettings& settings);

/// The calibration as the thesis preset applies it: bias and per-axis scale only.
[[nodiscard]] Calibration reduceToSixPosition(const Calibration& calibration);

} // namespace accelnav::dsp
