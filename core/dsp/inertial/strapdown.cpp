#include "dsp/inertial/strapdown.h"

#include <cmath>

namespace accelnav::dsp::inertial {

Quat quaternionFromRotationVector(const Vec3& rotationRad)
{
    const double angle = rotationRad.norm();
    if (angle < 1e-12)
        return Quat(1.0, 0.5 * rotationRad.x(), 0.5 * rotationRad.y(), 0.5 * rotationRad.z()).normalized();
    const Vec3 axis = rotationRad / angle;
    return Quat(Eigen::AngleAxisd(angle, axis));
}

Vec3 navigationAcceleration(const NavigationState& state, const ImuReading& reading, double gravityMs2)
{
    return state.qBodyToNav * (reading.specificForceMs2 - state.accelBiasMs2) - Vec3(0.0, 0.0, gravityMs2);
}

StrapdownStep propagate(NavigationState& state, const Vec3& previousAccelNavMs2, const ImuReading& previous,
                        const ImuReading& current, double gravityMs2)
{
    StrapdownStep step;
    step.dtS = current.tS - previous.tS;
    step.angularRateRadps = 0.5 * (previous.angularRateRadps + current.angularRateRadps) - state.gyroBiasRadps;
    state.qBodyToNav = (state.qBodyToNav * quaternionFromRotationVector(step.angularRateRadps * step.dtS)).normalized();
    step.specificForceNavMs2 = state.qBodyToNav * (current.specificForceMs2 - state.accelBiasMs2);
    step.accelNavMs2 = step.specificForceNavMs2 - Vec3(0.0, 0.0, gravityMs2);
    const Vec3 velocityBefore = state.velocityMps;
    state.velocityMps += 0.5 * (previousAccelNavMs2 + step.accelNavMs2) * step.dtS;
    state.positionM += 0.5 * (velocityBefore + state.velocityMps) * step.dtS;
    return step;
}

double headingDeg(const Quat& qBodyToNav)
{
    const Vec3 bodyXNav = qBodyToNav * Vec3::UnitX();
    return std::atan2(bodyXNav.y(), bodyXNav.x()) * 180.0 / M_PI;
}

Quat levelledAttitude(const Vec3& meanSpecificForceBody)
{
    const Vec3 upBody = meanSpecificForceBody.normalized();   // navigation z in body coordinates
    Vec3 forwardBody = Vec3::UnitX();
    if (std::abs(upBody.dot(forwardBody)) > std::cos(10.0 * M_PI / 180.0))
        forwardBody = Vec3::UnitY();
    const Vec3 xBody = (forwardBody - upBody * upBody.dot(forwardBody)).normalized();
    const Vec3 yBody = upBody.cross(xBody);
    Mat3 navToBodyColumns;   // columns: navigation axes in body coordinates = C_bn's columns
    navToBodyColumns.col(0) = xBody;
    navToBodyColumns.col(1) = yBody;
    navToBodyColumns.col(2) = upBody;
    return Quat(Mat3(navToBodyColumns.transpose())).normalized();   // C_nb = C_bnᵀ
}

} // namespace accelnav::dsp::inertial
