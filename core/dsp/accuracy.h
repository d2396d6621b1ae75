#pragma once

// Accuracy of estimated strokes against ground truth, as docs/simulator.md §2 and the seed's Table 4.3
// report it: RMS, mean, median, min and max distance error, its spread and sign, the
// shares under 0.5 and 1 cm, the mean estimate and how often the uncertainty covers it.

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
    double signedErrorCm = 0.0;    ///< estimated − true
    double uncertaintyCm = 0.0;
    bool hasUncertainty = true;    ///< false for results that state none (the seed's appendix)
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
    double shareUnder1Cm = 0.0;    ///< 0–1, error < 1 cm
    double meanEstimatedCm = 0.0;
    double coveredByUncertainty = 0.0;   ///< share with error ≤ 2·uncertainty
    double minErrorCm = 0.0;
    double stdErrorCm = 0.0;             ///< sample standard deviation of |error|
    double meanSignedErrorCm = 0.0;      ///< mean of estimated − true: < 0 underestimates
    double shareUnderHalfCm = 0.0;       ///< 0–1, error < 0.5 cm (the seed's first histogram bin)
    double coveredAt1Sigma = 0.0;        ///< share with error ≤ uncertainty
    std::size_t withUncertainty = 0;     ///< strokes the coverage shares are over; 0: unknown
    std::size_t over1Cm = 0;             ///< strokes off by more than 1 cm
};

/// Pairs each true stroke with the estimate whose button window overlaps its press–release.
[[nodiscard]] std::vector<StrokeMatch> matchStrokes(const std::vector<GroundTruthStroke>& truth,
                                                    const std::vector<StrokeResult>& results);

/// Pairs the k-th true stroke with the k-th estimate, for truth whose times do not line up
/// with the recording (lengths written down by hand); the longer list's tail stays unmatched.
[[nodiscard]] std::vector<StrokeMatch> matchStrokesByOrder(const std::vector<GroundTruthStroke>& truth,
                                                           const std::vector<StrokeResult>& results);

/// Every estimate measured a stroke of the same known length (the seed's 3 cm experiment).
[[nodiscard]] std::vector<StrokeMatch> matchStrokesToLength(const std::vector<StrokeResult>& results, double lengthCm);

/// Summary over the matches whose true motion lasted at most maxDurationS.
[[nodiscard]] AccuracySummary summarise(const std::vector<StrokeMatch>& matches, std::size_t truthCount,
                                        std::size_t resultCount, double maxDurationS = 1e9);

} // namespace accelnav::dsp
