#include "acquisition/live_navigation.h"

#include <algorithm>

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
    m_latestS = 0.0;
    m_hasSamples = false;
}

void LiveNavigation::addBlock(const LiveBlock& block)
{
    if (block.tS.empty())
        return;
    m_latestS = block.tS.back();
    m_hasSamples = true;
    m_pose.capturedAt = block.newestCapture;
    m_pose.streamTimeS = block.tS.back();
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

void LiveNavigation::addStroke(const dsp::StrokeResult& stroke)
{
    // A result proves the data reached its end, even before the block that carried it.
    m_latestS = std::max(m_latestS, stroke.endS);
    const dsp::ChainedStroke chained = m_tracker.add(stroke);
    refreshChainedPart();
    m_pose.tilt = stroke.tiltEnd;
    m_pose.provisional = false;
    emit strokeChained(stroke, chained, m_pose);
    emit poseChanged(m_pose);
}

void LiveNavigation::setReferenceNow()
{
    setReference(m_latestS);
}

void LiveNavigation::setReference(double tS)
{
    m_tracker.setReference(tS);
    refreshChainedPart();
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
