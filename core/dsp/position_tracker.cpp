#include "dsp/position_tracker.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

void PositionTracker::reset()
{
    m_chain = Chain{};
    m_ended = Chain{};
    m_hasEnded = false;
}

void PositionTracker::setReference(double tS)
{
    m_ended = m_chain;
    m_hasEnded = true;
    m_chain = Chain{};
    m_chain.referenceS = tS;
}

ChainedStroke PositionTracker::add(const StrokeResult& stroke)
{
    if (m_hasEnded && stroke.startS < m_chain.referenceS) {
        ChainedStroke late = append(m_ended, stroke);
        late.chainedBeforeReference = true;
        return late;
    }
    return append(m_chain, stroke);
}

ChainedStroke PositionTracker::append(Chain& chain, const StrokeResult& stroke)
{
    ChainedStroke c;
    c.index = stroke.index;
    c.startPositionM = chain.positionM;
    c.tiltStart = stroke.tiltStart;
    chain.positionM += stroke.displacementM;
    const double sigmaM = std::max(0.0, stroke.uncertaintyCm) / 100.0;
    chain.covarianceM2 += sigmaM * sigmaM * Mat3::Identity();
    ++chain.strokes;
    c.number = chain.strokes;
    c.positionM = chain.positionM;
    c.positionSigmaM = sigmaPerAxis(chain.covarianceM2);
    c.distanceFromReferenceM = chain.positionM.norm();
    c.distanceSigmaM = distanceSigma(chain);
    return c;
}

Vec3 PositionTracker::provisionalPositionM(const StrokeResult& provisional) const
{
    return m_chain.positionM + provisional.displacementM;
}

Vec3 PositionTracker::sigmaPerAxis(const Mat3& covarianceM2)
{
    return covarianceM2.diagonal().cwiseMax(0.0).cwiseSqrt();
}

std::vector<ChainedStroke> chainStrokes(const std::vector<StrokeResult>& strokes, std::vector<double> referenceTimesS)
{
    std::sort(referenceTimesS.begin(), referenceTimesS.end());
    PositionTracker tracker;
    std::vector<ChainedStroke> chained;
    chained.reserve(strokes.size());
    std::size_t next = 0;
    for (const StrokeResult& stroke : strokes) {
        // Live, a reference is taken before a stroke starting after it is even pressed; one
        // taken during a stroke lands on either side of its result, and add() makes both the same.
        while (next < referenceTimesS.size() && referenceTimesS[next] <= stroke.startS)
            tracker.setReference(referenceTimesS[next++]);
        chained.push_back(tracker.add(stroke));
    }
    return chained;
}

double PositionTracker::distanceSigma(const Chain& chain)
{
    const double distanceM = chain.positionM.norm();
    if (distanceM <= 0.0)
        return sigmaPerAxis(chain.covarianceM2).maxCoeff();
    const Vec3 direction = chain.positionM / distanceM;
    return std::sqrt(std::max(0.0, direction.dot(chain.covarianceM2 * direction)));
}

} // namespace accelnav::dsp
