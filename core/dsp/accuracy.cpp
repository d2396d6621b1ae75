#include "dsp/accuracy.h"

#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

namespace {

StrokeMatch makeMatch(int truthIndex, double trueLengthCm, double trueDurationS, const StrokeResult& r)
{
    StrokeMatch m;
    m.truthIndex = truthIndex;
    m.resultIndex = r.index;
    m.trueLengthCm = trueLengthCm;
    m.trueDurationS = trueDurationS;
    m.estimatedCm = r.distanceCm();
    m.signedErrorCm = m.estimatedCm - trueLengthCm;
    m.errorCm = std::abs(m.signedErrorCm);
    m.uncertaintyCm = r.uncertaintyCm;
    m.belowResolution = hasFinding(r.warnings, FindingCode::BelowResolution);
    return m;
}

StrokeMatch makeMatch(const GroundTruthStroke& t, const StrokeResult& r)
{
    return makeMatch(t.index, t.lengthCm, t.motionEndS - t.motionStartS, r);
}

double shareOf(std::size_t count, std::size_t total)
{
    return total == 0 ? 0.0 : static_cast<double>(count) / static_cast<double>(total);
}

} // namespace

std::vector<StrokeMatch> matchStrokes(const std::vector<GroundTruthStroke>& truth,
                                      const std::vector<StrokeResult>& results)
{
    std::vector<StrokeMatch> matches;
    std::size_t next = 0;   // both lists are in time order
    for (const GroundTruthStroke& t : truth) {
        while (next < results.size() && results[next].buttonEndS < t.pressS)
            ++next;
        if (next >= results.size() || results[next].buttonStartS > t.releaseS)
            continue;
        matches.push_back(makeMatch(t, results[next]));
        ++next;
    }
    return matches;
}

std::vector<StrokeMatch> matchStrokesByOrder(const std::vector<GroundTruthStroke>& truth,
                                             const std::vector<StrokeResult>& results)
{
    std::vector<StrokeMatch> matches;
    const std::size_t n = std::min(truth.size(), results.size());
    for (std::size_t k = 0; k < n; ++k)
        matches.push_back(makeMatch(truth[k], results[k]));
    return matches;
}

std::vector<StrokeMatch> matchStrokesToLength(const std::vector<StrokeResult>& results, double lengthCm)
{
    std::vector<StrokeMatch> matches;
    matches.reserve(results.size());
    // The true duration is unknown; the estimate's own stands in so no duration filter drops it.
    for (const StrokeResult& r : results)
        matches.push_back(makeMatch(r.index, lengthCm, r.durationS(), r));
    return matches;
}

AccuracySummary summarise(const std::vector<StrokeMatch>& matches, std::size_t truthCount, std::size_t resultCount,
                          double maxDurationS)
{
    AccuracySummary s;
    s.missed = truthCount - std::min(truthCount, matches.size());
    s.spurious = resultCount - std::min(resultCount, matches.size());
    std::vector<double> errors;
    std::vector<double> signedErrors;
    std::vector<double> estimates;
    std::size_t under1 = 0;
    std::size_t underHalf = 0;
    std::size_t covered1 = 0;
    std::size_t covered2 = 0;
    for (const StrokeMatch& m : matches) {
        if (m.trueDurationS > maxDurationS)
            continue;
        errors.push_back(m.errorCm);
        signedErrors.push_back(m.signedErrorCm);
        estimates.push_back(m.estimatedCm);
        under1 += m.errorCm < 1.0 ? 1 : 0;
        underHalf += m.errorCm < 0.5 ? 1 : 0;
        if (m.hasUncertainty) {
            ++s.withUncertainty;
            covered1 += m.errorCm <= m.uncertaintyCm ? 1 : 0;
            covered2 += m.errorCm <= 2.0 * m.uncertaintyCm ? 1 : 0;
        }
        s.over1Cm += m.errorCm > 1.0 ? 1 : 0;
    }
    s.strokes = errors.size();
    if (errors.empty())
        return s;
    const MeanStd error = meanAndStd(errors);
    s.rmsErrorCm = rootMeanSquare(errors);
    s.meanErrorCm = error.mean;
    s.stdErrorCm = error.std;
    s.medianErrorCm = median(errors);
    s.minErrorCm = *std::min_element(errors.begin(), errors.end());
    s.maxErrorCm = *std::max_element(errors.begin(), errors.end());
    s.meanSignedErrorCm = meanAndStd(signedErrors).mean;
    s.meanEstimatedCm = meanAndStd(estimates).mean;
    s.shareUnder1Cm = shareOf(under1, s.strokes);
    s.shareUnderHalfCm = shareOf(underHalf, s.strokes);
    s.coveredAt1Sigma = shareOf(covered1, s.withUncertainty);
    s.coveredByUncertainty = shareOf(covered2, s.withUncertainty);
    return s;
}

} // namespace accelnav::dsp
