#pragma once

// A pivot recording built from exact kinematics, for the pivot calibration's tests
// (docs/pipeline.md §15): the tip is fixed at the origin, the pointer's orientation
// follows a smooth sweep about two body axes after a rest, and the sensor at −C_nb·r
// reads the specific force of its position's second derivative (taken numerically, not
// from the fit's own formula) and the angular rate of the orientation's derivative. The
// device's errors: accelerometer bias and noise, its axes turned from the gyro's and coupled
// to each other; gyro
// bias, its steady drift, scale per axis and noise. The tip offset is in the gyro's axes.

#include "dsp/types.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace accelnav::test {

struct PivotRecordingSpec {
    double rateHz = 200.0;
    double restS = 2.0;              ///< still before the sweep
    double restEndS = 1.0;           ///< still after it
    double sweepS = 20.0;
    double amplitudeXDeg = 25.0;     ///< about the body x axis
    double amplitudeYDeg = 20.0;     ///< about the body y axis (0: a one-axis sweep)
    double frequencyXHz = 0.7;
    double frequencyYHz = 0.52;
    dsp::Vec3 tipOffsetM{0.02, -0.015, 0.12};   ///< sensor to tip, body frame
    dsp::Vec3 initialTiltDeg{8.0, -5.0, 30.0};  ///< roll, pitch, yaw of the pointer at rest
    double accelNoiseMg = 3.0;
    double gyroNoiseDps = 0.1;
    dsp::Vec3 gyroBiasDps{0.6, -0.4, 0.25};
    dsp::Vec3 gyroBiasDriftDpsPerS = dsp::Vec3::Zero();   ///< the bias changes by this each second
    dsp::Vec3 gyroScale = dsp::Vec3::Ones();               ///< reading = scale ⊙ rate + bias
    dsp::Vec3 accelBiasG = dsp::Vec3::Zero();
    dsp::Vec3 accelRotationDeg = dsp::Vec3::Zero();        ///< rotation vector of the accelerometer's axes from the gyro's
    dsp::Vec3 accelCouplingXyXzYz = dsp::Vec3::Zero();     ///< symmetric cross-axis coupling of the accelerometer's axes
    unsigned seed = 7;
};

/// Body-to-navigation orientation at time t of the recording.
inline Eigen::Quaterniond pivotOrientation(const PivotRecordingSpec& spec, double tS)
{
    constexpr double kDeg = std::numbers::pi / 180.0;
    const double tau = tS - spec.restS;
    double envelope = 0.0;   // smooth start and end of the sweep over 2 s each
    if (tau > 0.0 && tau < spec.sweepS) {
        const double ramp = std::min({1.0, tau / 2.0, (spec.sweepS - tau) / 2.0});
        envelope = 0.5 - 0.5 * std::cos(std::numbers::pi * ramp);
    }
    const double a = spec.amplitudeXDeg * kDeg * envelope * std::sin(2.0 * std::numbers::pi * spec.frequencyXHz * tau);
    const double b = spec.amplitudeYDeg * kDeg * envelope * std::sin(2.0 * std::numbers::pi * spec.frequencyYHz * tau + 0.7);
    const Eigen::Quaterniond start = Eigen::AngleAxisd(spec.initialTiltDeg.z() * kDeg, dsp::Vec3::UnitZ())
        * Eigen::AngleAxisd(spec.initialTiltDeg.y() * kDeg, dsp::Vec3::UnitY())
        * Eigen::AngleAxisd(spec.initialTiltDeg.x() * kDeg, dsp::Vec3::UnitX());
    return start * Eigen::AngleAxisd(a, dsp::Vec3::UnitX()) * Eigen::AngleAxisd(b, dsp::Vec3::UnitY());
}

/// The samples of the recording: accelerometer in g, gyro in deg/s, both with their errors.
inline std::vector<dsp::Sample> pivotRecording(const PivotRecordingSpec& spec)
{
    constexpr double kGravityMs2 = 9.80665;
    const dsp::Vec3 gravityNavMs2(0.0, 0.0, -kGravityMs2);
    std::mt19937 random(spec.seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    const auto sensorAt = [&](double t) -> dsp::Vec3 {
        return -(pivotOrientation(spec, t).toRotationMatrix() * spec.tipOffsetM);
    };
    const std::size_t n = static_cast<std::size_t>(std::lround((spec.restS + spec.sweepS + spec.restEndS) * spec.rateHz));
    const double rotationRad = spec.accelRotationDeg.norm() * std::numbers::pi / 180.0;
    const dsp::Mat3 gyroToAccel = rotationRad > 0.0
        ? Eigen::AngleAxisd(rotationRad, spec.accelRotationDeg.normalized()).toRotationMatrix()
        : dsp::Mat3::Identity();
    const dsp::Vec3& m = spec.accelCouplingXyXzYz;
    dsp::Mat3 coupling;
    coupling << 1.0, m.x(), m.y(), m.x(), 1.0, m.z(), m.y(), m.z(), 1.0;
    std::vector<dsp::Sample> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) / spec.rateHz;
        const Eigen::Quaterniond q = pivotOrientation(spec, t);
        // ω_b = 2·vec(q* ⊗ q̇) (Solà eq. 49), q̇ by a central difference.
        constexpr double kRateStepS = 1e-6;
        const Eigen::Quaterniond qPlus = pivotOrientation(spec, t + kRateStepS);
        const Eigen::Quaterniond qMinus = pivotOrientation(spec, t - kRateStepS);
        const Eigen::Quaterniond qDot((qPlus.coeffs() - qMinus.coeffs()) / (2.0 * kRateStepS));
        const dsp::Vec3 rateBodyRad = 2.0 * (q.conjugate() * qDot).vec();
        constexpr double kAccelStepS = 1e-3;
        const dsp::Vec3 accelNavMs2 =
            (sensorAt(t + kAccelStepS) - 2.0 * sensorAt(t) + sensorAt(t - kAccelStepS)) / (kAccelStepS * kAccelStepS);
        const dsp::Vec3 forceBodyMs2
            = coupling * (gyroToAccel * (q.conjugate().toRotationMatrix() * (accelNavMs2 - gravityNavMs2)));
        dsp::Sample& s = samples[k];
        s.tS = t;
        s.hasGyro = true;
        for (int axis = 0; axis < 3; ++axis) {
            s.accelG[axis] = forceBodyMs2[axis] / kGravityMs2 + spec.accelBiasG[axis]
                + spec.accelNoiseMg / 1000.0 * unit(random);
            s.gyroDps[axis] = spec.gyroScale[axis] * rateBodyRad[axis] * 180.0 / std::numbers::pi + spec.gyroBiasDps[axis]
                + spec.gyroBiasDriftDpsPerS[axis] * t + spec.gyroNoiseDps * unit(random);
        }
    }
    return samples;
}

} // namespace accelnav::test
