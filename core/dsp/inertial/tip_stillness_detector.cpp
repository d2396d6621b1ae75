#include "dsp/inertial/tip_stillness_detector.h"

#include <algorithm>

namespace accelnav::dsp::inertial {

TipStillnessDetector::TipStillnessDetector(const Vec3& tipOffsetBodyM, const Settings& settings)
    : m_settings(settings)
    , m_tipOffsetM(tipOffsetBodyM)
{
}

void TipStillnessDetector::reset()
{
    *this = TipStillnessDetector(m_tipOffsetM, m_settings);
}

bool TipStillnessDetector::within(double deviationMs2) const
{
    if (deviationMs2 < m_settings.thresholdMs2)
        return true;
    // A fast turn about the still tip swings the sensor with metres per second squared of
    // lever-arm force; what the tip offset's and ω̇'s errors leave of it is not the tip moving.
    double leverArm = 0.0;
    for (const Entry& entry : m_window)
        leverArm = std::max(leverArm, entry.leverArmMs2);
    return deviationMs2 < m_settings.thresholdMs2 + m_settings.leverArmTolerance * leverArm;
}

void TipStillnessDetector::add(const Entry& entry)
{
    m_window.push_back(entry);
    m_windowSum += entry.tipForceMs2;
    while (m_window.size() > 1 && entry.tS - m_window.front().tS > m_settings.windowS) {
        m_windowSum -= m_window.front().tipForceMs2;
        m_window.pop_front();
    }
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
    const bool drifted = m_holdingForS >= m_settings.regainS && (meanForce - m_gravity).norm() >= m_settings.thresholdMs2;
    if (!m_haveGravity || drifted)
        m_gravity = meanForce;
    m_haveGravity = true;
}

bool TipStillnessDetector::push(const ImuReading& reading)
{
    const double dt = m_havePrevious ? reading.tS - m_previous.tS : 0.0;
    if (!m_havePrevious) {
        const Vec3& w = reading.angularRateRadps;
        const Vec3 leverArm = w.cross(w.cross(m_tipOffsetM));
        m_previousForceInWindow = reading.specificForceMs2;
        add({reading.tS, reading.specificForceMs2 + leverArm, leverArm.norm()});
    } else if (dt > 0.0) {
        // The step's tip force at its midpoint, where the difference of the two rates is the
        // angular acceleration: a force and an ω̇ half a sample apart would leave a 10 Hz
        // wobble about the tip 16 % uncancelled at 200 Hz.
        const Vec3 meanRate = 0.5 * (reading.angularRateRadps + m_previous.angularRateRadps);
        const Vec3 angularAccel = (reading.angularRateRadps - m_previous.angularRateRadps) / dt;
        const Vec3 leverArm = angularAccel.cross(m_tipOffsetM) + meanRate.cross(meanRate.cross(m_tipOffsetM));
        // First order in the step's angle (under 0.03 rad at 280 deg/s and 200 Hz): the frame need
        // only hold still for the window's 0.06 s, and it is one frame for all of it.
        const Vec3 halfTurn = 0.5 * dt * meanRate;
        m_bodyToWindow = (m_bodyToWindow * Quat(1.0, halfTurn.x(), halfTurn.y(), halfTurn.z())).normalized();
        const Vec3 forceInWindow = m_bodyToWindow * reading.specificForceMs2;
        // The lever-arm terms turn by a fraction of a degree between the midpoint and the
        // newest reading, which they do not feel.
        const Vec3 midpointTipForce = 0.5 * (forceInWindow + m_previousForceInWindow) + m_bodyToWindow * leverArm;
        m_previousForceInWindow = forceInWindow;
        add({reading.tS, midpointTipForce, leverArm.norm()});
    }
    m_previous = reading;
    m_havePrevious = true;

    const Vec3 mean = m_windowSum / static_cast<double>(m_window.size());
    if (!m_haveGravity && reading.tS - m_window.front().tS < 0.9 * m_settings.windowS)
        return true;   // not a window yet, and one reading's ω̇ is all noise: nothing to judge on
    followDrift(mean, dt);
    const bool still = within((mean - m_gravity).norm());
    if (still)
        m_gravity += std::min(1.0, dt / m_settings.gravityTimeConstantS) * (mean - m_gravity);
    return still;
}

} // namespace accelnav::dsp::inertial
