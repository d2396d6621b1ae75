#include "dsp/tilt.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

double rollFromGravity(const Vec3& fBody)
{
    return std::atan2(fBody.y(), fBody.z());
}

double pitchFromGravity(const Vec3& fBody)
{
    return std::atan2(-fBody.x(), std::hypot(fBody.y(), fBody.z()));
}

Tilt tiltFromGravity(const Vec3& fBody)
{
    return {rollFromGravity(fBody), pitchFromGravity(fBody)};
}

Vec3 gravityInBody(const Tilt& tilt, double gravityMagnitude)
{
    const double sr = std::sin(tilt.rollRad);
    const double cr = std::cos(tilt.rollRad);
    const double sp = std::sin(tilt.pitchRad);
    const double cp = std::cos(tilt.pitchRad);
    return gravityMagnitude * Vec3(-sp, sr * cp, cr * cp);   // seed eqs. 5.12–5.14
}

TiltEstimator::TiltEstimator()
    : TiltEstimator(Settings{})
{
}

TiltEstimator::TiltEstimator(const Settings& settings)
    : m_settings(settings)
{
}

Tilt TiltEstimator::averageTilt(const std::vector<Vec3>& accelBodyG, IndexRange range) const
{
    if (range.empty())
        return {};
    if (m_settings.averaging == Averaging::AngleOfMean) {
        Vec3 sum = Vec3::Zero();
        for (std::size_t k = range.begin; k < range.end; ++k)
            sum += accelBodyG[k];
        return tiltFromGravity(sum / static_cast<double>(range.size()));
    }
    // seed eqs. 3.15–3.18 with chapter 5's signs (5.15–5.16): mean of the angles.
    double roll = 0.0;
    double pitch = 0.0;
    for (std::size_t k = range.begin; k < range.end; ++k) {
        roll += rollFromGravity(accelBodyG[k]);
        pitch += pitchFromGravity(accelBodyG[k]);
    }
    const double n = static_cast<double>(range.size());
    return {roll / n, pitch / n};
}

void TiltEstimator::estimate(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                             IndexRange restBefore, IndexRange motion, IndexRange restAfter,
                             std::vector<Tilt>& out)
{
    Tilt before = averageTilt(accelBodyG, restBefore);
    Tilt after = averageTilt(accelBodyG, restAfter);
    shareMissingRest(before, after, restBefore, restAfter);
    m_diagnostics.before = before;
    m_diagnostics.after = after;
    const Vec3 gBefore = gravityInBody(before, 1.0);
    const Vec3 gAfter = gravityInBody(after, 1.0);
    m_diagnostics.tiltChangeRad = std::acos(std::clamp(gBefore.dot(gAfter), -1.0, 1.0));

    out.resize(tS.size());
    const MotionTimes times = motionTimes(tS, motion);
    const double t1 = times.startS;
    const double span = times.spanS();
    for (std::size_t k = 0; k < tS.size(); ++k) {
        if (k < motion.begin) {
            out[k] = before;
        } else if (k >= motion.end) {
            out[k] = after;
        } else {
            // seed eqs. 3.9–3.14: φ(t) = a·t + b with a = (φ2 − φ1)/(t2 − t1).
            const double u = span > 0.0 ? (tS[k] - t1) / span : 0.0;
            out[k] = {before.rollRad + u * (after.rollRad - before.rollRad),
                      before.pitchRad + u * (after.pitchRad - before.pitchRad)};
        }
    }
}

} // namespace accelnav::dsp
