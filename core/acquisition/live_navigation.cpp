#include "acquisition/live_navigation.h"

#include "dsp/inertial/strapdown.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace accelnav::acquisition {

LiveNavigation::LiveNavigation(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<TipPose>();
    qRegisterMetaType<dsp::ChainedStroke>();
}

void LiveNavigation::reset()
{
    m_tracker.reset();
    m_pose = TipPose{};
    m_filterDriven = false;
    m_pendingReferenceS.reset();
    m_latestS = 0.0;
    m_hasSamples = false;
}

void LiveNavigation::addBlock(const LiveBlock& block)
{
    // The filter's pose moves without new samples too: its look-ahead drains at the end of data.
    if (block.tS.empty() && !block.filterPose)
        return;
    if (!block.tS.empty()) {
        m_latestS = block.tS.back();
        m_hasSamples = true;
        m_pose.capturedAt = block.newestCapture;
        m_pose.streamTimeS = block.tS.back();
    }
    if (block.filterPose) {
        takeFilterPose(*block.filterPose);
        emit poseChanged(m_pose);
        return;
    }
    m_pose.distanceFromReferenceM = m_tracker.distanceFromReferenceM();
    if (block.provisional) {
        m_pose.positionM = m_tracker.provisionalPositionM(*block.provisional);
        m_pose.distanceFromReferenceM = m_pose.positionM.norm();
        m_pose.tilt = block.provisional->tiltStart;
        m_pose.provisional = true;
    } else {
        m_pose.positionM = m_tracker.positionM();
        if (!block.tilt.empty())
            m_pose.tilt = block.tilt.back();
        m_pose.provisional = false;
    }
    emit poseChanged(m_pose);
}

void LiveNavigation::addStroke(const LiveStroke& stroke)
{
    // A result proves the data reached its end, even before the block that carried it.
    m_latestS = std::max(m_latestS, stroke.endS);
    dsp::ChainedStroke chained;
    if (stroke.chained) {
        chained = *stroke.chained;
        if (referencePending(stroke.endS))
            chained.chainedBeforeReference = true;   // the filter placed it in the frame the reference ended
        else
            takeFilterPlace(chained, stroke.orientationEnd);
    } else {
        chained = m_tracker.add(stroke);
        refreshChainedPart();
    }
    m_pose.tilt = stroke.tiltEnd;
    m_pose.provisional = false;
    emit strokeChained(stroke, chained, m_pose);
    emit poseChanged(m_pose);
}

bool LiveNavigation::referencePending(double filterTimeS) const
{
    return m_pendingReferenceS && filterTimeS < *m_pendingReferenceS;
}

void LiveNavigation::takeFilterPose(const FilterPose& filter)
{
    m_filterDriven = true;
    m_pose.provisional = filter.inStroke;
    if (referencePending(filter.streamTimeS))
        return;   // the tip rests at the new origin until the filter gets there
    m_pendingReferenceS.reset();
    m_pose.positionM = filter.tipPositionM;
    m_pose.positionSigmaM = filter.tipPositionSigmaM;
    m_pose.distanceFromReferenceM = filter.tipPositionM.norm();
    m_pose.distanceSigmaM = filter.distanceSigmaM;
    m_pose.orientation = filter.qBodyToNav;
    m_pose.tilt = dsp::tiltFromGravity(filter.qBodyToNav.conjugate() * dsp::Vec3::UnitZ());
}

void LiveNavigation::takeFilterPlace(const dsp::ChainedStroke& chained, const std::optional<Eigen::Quaterniond>& orientation)
{
    m_filterDriven = true;
    m_pendingReferenceS.reset();
    m_pose.positionM = chained.positionM;
    m_pose.positionSigmaM = chained.positionSigmaM;
    m_pose.distanceFromReferenceM = chained.distanceFromReferenceM;
    m_pose.distanceSigmaM = chained.distanceSigmaM;
    m_pose.strokesSinceReference = chained.number;
    if (orientation)
        m_pose.orientation = *orientation;
}

void LiveNavigation::setReferenceNow()
{
    setReference(m_latestS);
}

void LiveNavigation::setReference(double tS)
{
    m_tracker.setReference(tS);
    refreshChainedPart();
    if (m_filterDriven) {
        // The worker's markReference re-origins the filter at this rest; its frame's x is then the
        // pointer's horizontal x now, so the heading starts again from 0 (docs/pipeline.md §14.1).
        m_pendingReferenceS = tS;
        if (m_pose.orientation) {
            const double headingRad = dsp::inertial::headingDeg(*m_pose.orientation) * M_PI / 180.0;
            m_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-headingRad, dsp::Vec3::UnitZ())) * *m_pose.orientation;
        }
    }
    emit referenceSet(tS);
    emit poseChanged(m_pose);
}

void LiveNavigation::refreshChainedPart()
{
    m_pose.positionM = m_tracker.positionM();
    m_pose.positionSigmaM = m_tracker.positionSigmaM();
    m_pose.distanceFromReferenceM = m_tracker.distanceFromReferenceM();
    m_pose.distanceSigmaM = m_tracker.distanceSigmaM();
    m_pose.strokesSinceReference = m_tracker.strokesSinceReference();
}

} // namespace accelnav::acquisition
