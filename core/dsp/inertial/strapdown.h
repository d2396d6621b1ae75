#pragma once

// Strapdown mechanisation of a 6-axis pointer (docs/pipeline.md §14.2): the nominal state the
// error-state filter linearises about, and one step of it between two readings.
//
// Frames: navigation z up, specific force f_b = C_nbᵀ(a_n + [0, 0, g]) (docs/pipeline.md §1),
// qBodyToNav rotates body vectors into the navigation frame.

#include "dsp/types.h"

#include <Eigen/Geometry>

namespace accelnav::dsp::inertial {

using Quat = Eigen::Quaterniond;

/// One calibrated reading in SI units, at its capture time.
struct ImuReading {
    double tS = 0.0;
    Vec3 specificForceMs2 = Vec3::Zero();   ///< accelerometer, body frame
    Vec3 angularRateRadps = Vec3::Zero();   ///< gyroscope, body frame, right-hand rule
};

/// The nominal navigation state of the sensor (Solà 2017 §5.3: p, v, q, a_b, ω_b).
struct NavigationState {
    Vec3 positionM = Vec3::Zero();        ///< sensor, navigation frame
    Vec3 velocityMps = Vec3::Zero();      ///< sensor, navigation frame
    Quat qBodyToNav = Quat::Identity();
    Vec3 accelBiasMs2 = Vec3::Zero();
    Vec3 gyroBiasRadps = Vec3::Zero();
};

/// What one step computed, for the filter's Jacobian and the stroke's description.
struct StrapdownStep {
    double dtS = 0.0;
    Vec3 specificForceNavMs2 = Vec3::Zero();   ///< C_nb (f − a_b) at the step's end
    Vec3 accelNavMs2 = Vec3::Zero();           ///< that minus gravity
    Vec3 angularRateRadps = Vec3::Zero();      ///< bias-corrected mean rate over the step
};

/// Rotation vector (rad) to unit quaternion: exp of half the vector (Solà eq. 101).
[[nodiscard]] Quat quaternionFromRotationVector(const Vec3& rotationRad);

/// The navigation acceleration of a reading in a state: C_nb (f − a_b) − [0, 0, g].
[[nodiscard]] Vec3 navigationAcceleration(const NavigationState& state, const ImuReading& reading, double gravityMs2);

/// Advances state from reading `previous` to reading `current`. Each reading's force is
/// rotated by the attitude at its own time and the two are averaged (trapezoid), so the
/// accelerometer and gyro stay on one time base; the attitude turns by the mean of the
/// two rates. previousAccelNavMs2 is navigationAcceleration of `previous` in the state
/// before the step.
StrapdownStep propagate(NavigationState& state, const Vec3& previousAccelNavMs2, const ImuReading& previous,
                        const ImuReading& current, double gravityMs2);

/// Heading of the body x axis about navigation z, degrees in (−180, 180] (docs/pipeline.md §14.1).
[[nodiscard]] double headingDeg(const Quat& qBodyToNav);

/// The attitude at rest from the mean specific force: z up, x the horizontal direction of the
/// body x axis (body y where x is within 10° of vertical).
[[nodiscard]] Quat levelledAttitude(const Vec3& meanSpecificForceBody);

} // namespace accelnav::dsp::inertial
