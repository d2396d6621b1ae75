#pragma once

// Pivot calibration of the tip from the pointer's own accelerometer and gyroscope
// (docs/pipeline.md §15). The tip rests in a divot while the hand turns the pointer about
// it, so the sensor moves on a sphere around the tip. With ω the body angular rate, α its
// derivative and r the body-frame vector from the sensor to the tip, the sensor's
// specific force in the body frame is
//
//     f_b = −(α × r + ω × (ω × r)) − C_nbᵀ g_n  (+ b_a)
//
// which is linear in r once the orientation C_nb is integrated from the gyro. The fit is
// linear least squares in r, the accelerometer bias b_a, the gravity reading at the first
// rest and the errors of the integrated orientation: a lean growing with time (the gyro
// bias left over, and its drift), the gyro's scale errors and the rotation of the
// accelerometer's axes from the gyro's, each of which tilts the gravity the fit predicts
// by an amount linear in it (docs/pipeline.md §15.1). The orientation is then integrated
// again with the corrections and the fit repeated (Gauss–Newton). Everything is smoothed by
// one moving average, so the smoothing scales both sides of the equation alike. The verdict
// refuses a recording the fit cannot trust: no gyro, too few samples, a turn about one axis
// only, too small a sweep. Pure C++ and Eigen.
//
// Sources: the PLUS toolkit's and SlicerIGT's pivot calibration of tracked styluses (the
// same unknown tip offset, there from tracker poses); J. Solà, "Quaternion kinematics for
// the error-state Kalman filter" (2017), eqs. for q̇ = ½ q ⊗ ω and the exponential map;
// P. D. Groves, "Principles of GNSS, Inertial, and Multisensor Integrated Navigation
// Systems", 2nd ed. (2013), §4.4 (the IMU error model: biases, scale factors,
// misalignments) and §14.2 (attitude error growth from them).

#include "dsp/calibration.h"
#include "dsp/finding.h"
#include "dsp/types.h"

#include <span>
#include <vector>

namespace accelnav::dsp {

/// Settings of the pivot fit and of its verdict.
struct PivotCalibrationSettings {
    double smoothingS = 0.1;          ///< moving average applied to every term of the equation, s
    double restProbeS = 0.25;         ///< the first this long of the recording is the rest's reference, s
    double restGyroDps = 1.0;         ///< the first rest lasts while |ω − ω_ref| stays below this, deg/s
    double restAccelG = 0.02;         ///< …and |f − f_ref| below this, g
    double restGuardS = 0.25;         ///< left out at the end of the rest, where the turn begins slowly, s
    double minRestS = 0.5;            ///< a shorter first rest gives neither gyro bias nor tilt, s
    bool fitAccelBias = true;         ///< fit a constant accelerometer bias b_a beside r
    bool fitRestGravity = true;       ///< fit the gravity reading at the rest (true) or take the accelerometer's (false: ~1 mm of tip per mg of accelerometer bias)
    bool fitTiltDrift = true;         ///< fit a steady lean of the integrated orientation (the gyro bias's error)
    bool fitTiltDriftRate = true;     ///< and its growth as t² (the gyro bias drifting over the recording)
    bool fitGyroScale = true;         ///< fit the gyro's scale error per axis (its lean grows with the angle turned)
    bool fitAccelRotation = true;     ///< fit the rotation of the accelerometer's axes from the gyro's
    /// fit the accelerometer's cross-axis coupling where the calibration leaves it (six-position)
    bool fitAccelShear = true;
    bool weighAxes = true;            ///< weigh each accelerometer axis's equations by the inverse of its residual variance
    int iterations = 4;               ///< fits, each integrating the orientation with the last one's corrections
    double accelBiasPriorMg = 1.0;    ///< 1σ of b_a when the calibration has an accelerometer model but no 1σ of its bias (a day's bias change), mg; none without a model
    double gyroScalePriorPercent = 3.0;   ///< 1σ of each gyro scale error without the calibration's (MEMS gyros' sensitivity tolerance, e.g. ±3 % for the MPU-6050), %
    double accelShearPriorPercent = 1.0;  ///< 1σ of each cross-axis coupling a six-position calibration leaves, %
    double accelRotationPriorDeg = 2.0;   ///< 1σ of each component of the accelerometer-to-gyro rotation without the calibration's, deg
    double calibratedAccelBiasFloorMg = 0.1;        ///< the least 1σ taken of the calibration's bias, mg
    double calibratedGyroScaleFloorPercent = 0.1;  ///< … of its gyro scale errors (a scale drifts ~0.01 %/°C), %
    double calibratedAccelRotationFloorDeg = 0.02;  ///< … of its accelerometer rotation, deg
    std::size_t minSamples = 400;     ///< fewer samples in the fit are refused
    double minMovingS = 3.0;          ///< and less time turning than this (|ω| above restGyroDps), s
    double minSweepDeg = 15.0;        ///< the largest turn from the first rest must reach this, deg
    double minAxisRatio = 0.2;        ///< √(λ2/λ1) of the swept rotation vectors' scatter must reach this
    double maxGapPeriods = 10.0;      ///< a step between samples over this many periods …
    double maxGapS = 0.1;             ///< … and over this long refuses the recording (time-gap)
    double warnTipSigmaMm = 2.0;      ///< the tip's RMS distance error √(σx² + σy² + σz²) above this is warned about: too small or slow a sweep, mm
};

/// What the pivot fit found, and how it judged it.
struct PivotCalibrationResult {
    bool accepted = false;
    std::vector<Finding> reasons;     ///< why it was refused (empty when accepted)
    std::vector<Finding> warnings;

    Vec3 tipOffsetCm = Vec3::Zero();       ///< sensor to tip, body frame, cm
    Vec3 tipOffsetSigmaMm = Vec3::Zero();  ///< 1σ of each component from the fit's residual, mm
    double residualMm = 0.0;               ///< RMS acceleration residual as a lever arm, mm (docs/pipeline.md §15)
    double sweptDeg = 0.0;                 ///< largest turn from the orientation at the first rest, deg
    Vec3 sweepAxesDeg = Vec3::Zero();      ///< RMS turn about the swept rotation's principal axes, largest first, deg
    Vec3 gyroBiasDps = Vec3::Zero();       ///< the gyro bias removed (calibration's plus the rest's), deg/s
    Vec3 accelBiasG = Vec3::Zero();        ///< the fitted accelerometer bias b_a (0 when not fitted), g
    Vec3 gyroScaleError = Vec3::Zero();    ///< fitted gyro scale error per axis: reading = (1 + s)·rate + bias (0 when not fitted)
    Vec3 gyroScaleErrorSigma = Vec3::Zero();
    Vec3 accelRotationDeg = Vec3::Zero();  ///< rotation vector of the accelerometer's axes from the gyro's, deg (0 when not fitted)
    Vec3 accelRotationSigmaDeg = Vec3::Zero();
    Vec3 restGravityG = Vec3::Zero();      ///< the gravity reading at the first rest (body frame), g
    double restS = 0.0;                    ///< length of the first rest, s
    double movingS = 0.0;                  ///< time spent turning, s
    double sampleRateHz = 0.0;
    std::size_t samplesUsed = 0;

    [[nodiscard]] bool refusedFor(FindingCode code) const { return hasFinding(reasons, code); }
};

/// Fits the tip offset to a pivot recording of raw samples; `calibration` (accelerometer
/// model, gyro bias) is applied to them first. An identity calibration takes them as they are.
/// A gyro scale or accelerometer rotation in `calibration` is where the fit starts, and with
/// its 1σ the prior it refines (docs/pipeline.md §15.2).
[[nodiscard]] PivotCalibrationResult fitPivotCalibration(std::span<const Sample> recording, const Calibration& calibration,
                                                         const PivotCalibrationSettings& settings = {});

/// `calibration` with what an accepted pivot fit found: the tip and its residual, and the gyro
/// scale errors and accelerometer-to-gyro rotation with their 1σ (in place of any it had).
[[nodiscard]] Calibration withPivotResult(Calibration calibration, const PivotCalibrationResult& fit);

} // namespace accelnav::dsp
