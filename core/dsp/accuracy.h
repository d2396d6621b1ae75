#pragma once

// Accuracy of estimated strokes against simulated ground truth, as SPEC §8 reports
// it: RMS, mean, median and max distance error, share under 1 cm, mean estimate.

#include "dsp/simulator.h"
#include "dsp/stroke_estimator.h"

#include <vector>

namespace accelnav::dsp {

/// One estimated stroke paired with the true stroke it measured.
struct StrokeMatch {
    int truthIndex = -1;
    int resultIndex = -1;
    double trueLengthCm = 0.0;
    double trueDurationS = 0.0;
    double estimatedCm = 0.0;
    double errorCm = 0.0;          ///< |estimated − true|
    double uncertaintyCm = 0.0;
    bool belowResolution = false;
};

struct AccuracySummary {
    std::size_t strokes = 0;       ///< matched strokes
    std::size_t missed = 0;        ///< true strokes no estimate overlapped
    std::size_t spurious = 0;      ///< estimates that overlapped no true stroke
    double rmsErrorCm = 0.0;
    double meanErrorCm = 0.0;
    double medianErrorCm = 0.0;
    double maxErrorCm = 0.0;
    double shareUnder1Cm = 0.0;    ///< 0–1
    double meanEstimatedCm = 0.0;
    double coveredByUncertainty = 0.0;   ///< share with error ≤ 2·uncertainty
    double coveredBy1Sigma = 0.0;        ///< share with error ≤ uncertainty (1σ: about 68 % if it is honest)
    std::size_t over1Cm = 0;             ///< strokes off by more than 1 cm
};

/// Pairs each true stroke with the estimate whose button window overlaps its press–release.
[[nodiscard]] std::vector<StrokeMatch> matchStrokes(const std::vector<GroundTruthStroke>& truth,
                                                    const std::vector<StrokeResult>& results);

/// Summary over the matches whose true motion lasted at most maxDurationS.
[[nodiscard]] AccuracySummary summarise(const std::vector<StrokeMatch>& matches, std::size_t truthCount,
                                        std::size_t resultCount, double maxDurationS = 1e9);

} // namespace accelnav::dsp
