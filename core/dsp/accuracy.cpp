#include "dsp/accuracy.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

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
        const StrokeResult& r = results[next];
        StrokeMatch m;
        m.truthIndex = t.index;
        m.resultIndex = r.index;
        m.trueLengthCm = t.lengthCm;
        m.trueDurationS = t.motionEndS - t.motionStartS;
        m.estimatedCm = r.distanceCm();
        m.errorCm = std::abs(m.estimatedCm - t.lengthCm);
        m.uncertaintyCm = r.uncertaintyCm;
        m.belowResolution = std::find(r.warnings.begin(), r.warnings.end(), warning::kBelowResolution) != r.warnings.end();
        matches.push_back(m);
        ++next;
    }
    return matches;
}

AccuracySummary summarise(const std::vector<StrokeMatch>& matches, std::size_t truthCount, std::size_t resultCount,
                          double maxDurationS)
{
    AccuracySummary s;
    std::vector<double> errors;
    double sum2 = 0.0;
    double sumEst = 0.0;
    std::size_t covered = 0;
    std::size_t covered1 = 0;
    for (const StrokeMatch& m : matches) {
        if (m.trueDurationS > maxDurationS)
            continue;
        errors.push_back(m.errorCm);
        sum2 += m.errorCm * m.errorCm;
        sumEst += m.estimatedCm;
        s.maxErrorCm = std::max(s.maxErrorCm, m.errorCm);
        if (m.errorCm <= 2.0 * m.uncertaintyCm)
            ++covered;
        if (m.errorCm <= m.uncertaintyCm)
            ++covered1;
        if (m.errorCm > 1.0)
            ++s.over1Cm;
    }
    s.strokes = errors.size();
    s.missed = truthCount - std::min(truthCount, matches.size());
    s.spurious = resultCount - std::min(resultCount, matches.size());
    if (errors.empty())
        return s;
    const double n = static_cast<double>(errors.size());
    s.rmsErrorCm = std::sqrt(sum2 / n);
    double sum = 0.0;
    std::size_t under = 0;
    for (double e : errors) {
        sum += e;
        under += e < 1.0 ? 1 : 0;
    }
    s.meanErrorCm = sum / n;
    s.shareUnder1Cm = static_cast<double>(under) / n;
    s.meanEstimatedCm = sumEst / n;
    s.coveredByUncertainty = static_cast<double>(covered) / n;
    s.coveredBy1Sigma = static_cast<double>(covered1) / n;
    std::sort(errors.begin(), errors.end());
    const std::size_t mid = errors.size() / 2;
    s.medianErrorCm = errors.size() % 2 ? errors[mid] : (errors[mid - 1] + errors[mid]) / 2.0;
    return s;
}

} // namespace accelnav::dsp
