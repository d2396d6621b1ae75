#include "dsp/inertial/tip_stillness_detector.h"

#include <algorithm>

namespace accelnav::dsp::inertial {

TipStillnessDetector::TipStillnessDetector(const Vec3& tipOffsetBodyM, const Settings& settings)
    : m_settings(settings)
    , m_tipOffsetM(tipOffsetBodyM)
{
}

TipStillnessDetector::Entry TipStillnessDetector::entryAt(double tS, const Vec3& forceMs2, const Vec3& rateRadps,
                                                         const Vec3& angularAccelRadps2) const
{
    const Vec3 leverArm = angularAccelRadps2.cross(m_tipOffsetM) + rateRadps.cross(rateRadps.cross(m_tipOffsetM));
    return {tS, forceMs2 + leverArm, leverArm.norm()};
}

void TipStillnessDetector::turnWindow(const Mat3& previousToNew)
{
    for (Entry& entry : m_window)
        entry.tipForceMs2 = previousToNew * entry.tipForceMs2;
    m_gravityBody = previousToNew * m_gravityBody;
    m_holdingForce = previousToNew * m_holdingForce;
}

Vec3 TipStillnessDetector::windowMean() const
{
    Vec3 sum = Vec3::Zero();
    for (const Entry& entry : m_window)
        sum += entry.tipForceMs2;
    return sum / static_cast<double>(m_window.size());
}

double TipStillnessDetector::threshold() const
{
    // A fast turn about the still tip swings the sensor with metres per second squared of
    // lever-arm force; what the tip offset's and ω̇'s errors leave of it is not the tip moving.
    double leverArm = 0.0;
    for (const Entry& entry : m_window)
        leverArm = std::max(leverArm, entry.leverArmMs2);
    return m_settings.thresholdMs2 + m_settings.leverArmTolerance * leverArm;
}

void TipStillnessDetector::followDrift(const Vec3& meanForce, double dt)
{
    // A tip force held within regainSpreadMs2 for regainS is a rest even when the gravity
    // remembered has drifted away from it with the gyro's bias over a long stroke.
    if (m_haveGravity && (meanForce - m_holdingForce).norm() < m_settings.regainSpreadMs2) {
        m_holdingForS += dt;
    } else {
        m_holdingForce = meanForce;
        m_holdingForS = 0.0;
    }
    const bool drifted = m_holdingForS >= m_settings.regainS
        && (meanForce - m_gravityBody).norm() >= m_settings.thresholdMs2;
    if (!m_haveGravity || drifted)
        m_gravityBody = meanForce;
    m_haveGravity = true;
}

bool TipStillnessDetector::push(const ImuReading& reading)
{
    const double dt = m_havePrevious ? reading.tS - m_previous.tS : 0.0;
    if (!m_havePrevious) {
        m_window.push_back(entryAt(reading.tS, reading.specificForceMs2, reading.angularRateRadps, Vec3::Zero()));
    } else if (dt > 0.0) {
        // The step's tip force at its midpoint, where the difference of the two rates is the
        // angular acceleration: a force and an ω̇ half a sample apart would leave a 10 Hz
        // wobble about the tip 16 % uncancelled at 200 Hz.
        const Vec3 meanRate = 0.5 * (reading.angularRateRadps + m_previous.angularRateRadps);
        const Vec3 angularAccel = (reading.angularRateRadps - m_previous.angularRateRadps) / dt;
        // A vector fixed in the navigation frame, seen from the body: v_new = Exp(ω̄ dt)ᵀ v_old.
        const Mat3 previousToNew = quaternionFromRotationVector(meanRate * dt).toRotationMatrix().transpose();
        turnWindow(previousToNew);
        // Both forces in the newest frame; the lever-arm terms turn by a fraction of a degree
        // between the midpoint and it, which they do not feel.
        const Vec3 midpointForce = 0.5 * (reading.specificForceMs2 + previousToNew * m_previous.specificForceMs2);
        m_window.push_back(entryAt(reading.tS, midpointForce, meanRate, angularAccel));
    }
    m_previous = reading;
    m_havePrevious = true;
    while (m_window.size() > 1 && reading.tS - m_window.front().tS > m_settings.windowS)
        m_window.pop_front();

    const Vec3 mean = windowMean();
    followDrift(mean, dt);
    const bool still = (mean - m_gravityBody).norm() < threshold();
    if (still)
        m_gravityBody += std::min(1.0, dt / m_settings.gravityTimeConstantS) * (mean - m_gravityBody);
    return still;
}

} // namespace accelnav::dsp::inertial
