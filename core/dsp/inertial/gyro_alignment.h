#pragma once

// The gyro's scale errors and the rotation of the accelerometer's axes from the gyro's, from
// the turns between the still poses of a 6-axis calibration recording (docs/pipeline.md §3.1).
// Between two still poses i and j the gyro integrates the turn R_ij (body at j → body at i);
// gravity, read by the calibrated accelerometer at both, must have turned by the same R_ij:
//
//     u_i = R_ij(s) u_j,   u = Exp(δq)ᵀ f̂_cal / |f_cal|,
//
// with s the gyro's scale errors (reading = (1 + s)·rate + bias) and δq the rotation vector of
// the accelerometer's axes from the gyro's (reading = Exp(δq)·f). Each turn gives two equations
// (the component along gravity is second order), so the eleven turns of a twelve-pose recording
// over-determine the six unknowns; they are solved by Gauss–Newton with weak priors (the parts'
// tolerances) that keep an axis the recording hardly turned about at its prior. The gyro bias
// over a turn is interpolated between the two poses' own means, so a bias that walks during the
// recording does not enter as a scale error. A turn the gyro clipped in is left out, and so is
// one whose mismatch after the fit is out of all proportion to the others' (a clip the range
// was not known for, a knock), one at a time with the fit repeated.
//
// Why here and not in the pivot fit: over a pivot sweep the tip's tangential acceleration and a
// rotation of the accelerometer's axes are, to first order, the same signal (both ∝ the swept
// angle), so the pivot fit alone knows the tip's sideways offset to ~35 mm per degree of that
// rotation; from the calibration's 90° turns it is known to a few hundredths of a degree.
//
// Sources: D. Tedaldi, A. Pretto, E. Menegatti, "A robust and easy to implement method for IMU
// calibration without external equipments", ICRA 2014 (the gyro calibrated against the
// accelerometer's gravity between static poses); P. D. Groves (2013) §4.4 (the error model);
// J. Solà (2017), eq. 101 (the exponential map).

#include "dsp/calibration.h"
#include "dsp/still_pose_detector.h"
#include "dsp/types.h"

#include <optional>
#include <span>
#include <vector>

namespace accelnav::dsp::inertial {

struct GyroAlignmentSettings {
    double minTurnDeg = 20.0;              ///< turns smaller than this are counted as not informative
    std::size_t minTurns = 4;              ///< fewer informative turns give nothing
    double maxGapS = 0.1;                  ///< a turn whose time stamps jump by more is left out
    double edgeS = 0.3;                    ///< gravity where a turn leaves a pose and reaches the next: the mean over this much of the pose's window
    double gyroRangeDps = 0.0;             ///< full scale: a turn whose reading reaches it is left out (0: unknown)
    double outlierFactor = 4.0;            ///< a turn whose mismatch exceeds this many times the RMS of the others …
    double outlierFloorDeg = 0.05;         ///< … and this is left out and the fit repeated (a clipped gyro, a knock)
    double maxResidualDeg = 0.5;           ///< turns that still disagree with gravity by more (RMS) give no alignment
    double gyroScalePriorPercent = 3.0;    ///< 1σ of each scale error before the data, %
    double accelRotationPriorDeg = 2.0;    ///< 1σ of each rotation component before the data, deg
    double minMeasurementSigmaDeg = 0.005; ///< the least error assumed of one turn's gravity match, deg
    int iterations = 6;
};

/// What the turns gave, each with its 1σ.
struct GyroAlignment {
    enum class Outcome {
        Fitted,          ///< the values below hold
        TooFewTurns,     ///< fewer informative turns than minTurns (after those left out)
        TurnsDisagree,   ///< the fit left the turns further from gravity than maxResidualDeg
    };
    Outcome outcome = Outcome::Fitted;
    Vec3 gyroScaleError = Vec3::Zero();
    Vec3 gyroScaleErrorSigma = Vec3::Zero();
    Vec3 accelRotationDeg = Vec3::Zero();
    Vec3 accelRotationSigmaDeg = Vec3::Zero();
    std::size_t turns = 0;                 ///< turns used (all consecutive pose pairs without a gap)
    std::size_t informativeTurns = 0;      ///< of them, those of at least minTurnDeg
    std::size_t clippedTurns = 0;          ///< left out: the gyro reached its range
    std::size_t outlierTurns = 0;          ///< left out: their mismatch was out of all proportion to the others'
    double residualDeg = 0.0;              ///< RMS angle between gravity read and gravity turned by the gyro, after the fit
    double residualBeforeDeg = 0.0;        ///< the same with no correction
};

/// Fits the alignment to a raw 6-axis recording and its still poses (in time order or not);
/// `calibration` is the accelerometer's model just fitted to those poses. Nothing when a sample
/// has no gyro; an outcome other than Fitted when the turns cannot give it.
[[nodiscard]] std::optional<GyroAlignment> gyroAlignmentFromStillPoses(std::span<const Sample> raw,
                                                                        const std::vector<StillPose>& poses,
                                                                        const Calibration& calibration,
                                                                        const GyroAlignmentSettings& settings = {});

} // namespace accelnav::dsp::inertial
