#pragma once

// Uncertainty of a stroke's distance from the error model of seed chapter 5: noise
// through the double integrator, tilt error of the linear estimator (eqs. 5.32–5.33),
// residual bias and gravity (§5.3), segmentation lag (δt0, δte, §5.5) and resolution.

#include "dsp/stroke_estimator.h"

namespace accelnav::dsp {

struct ErrorModelInputs {
    double motionDurationS = 0.0;       ///< t2 − t1 of the motion itself
    double buttonDurationS = 0.0;       ///< the button window, which bounds a motion too faint to find
    double integrationDurationS = 0.0;  ///< length of the integrated range
    double sampleRateHz = 120.0;
    double noiseAxisMs2 = 0.0;          ///< per-axis white-noise σ of one sample, m/s²
    std::size_t restSamples = 0;        ///< samples in the rest windows (their mean's σ shrinks with it)
    double tiltChangeRad = 0.0;
    double gravityMs2 = kStandardGravityMs2;
    double gravityResidualMs2 = 0.0;    ///< uncorrected gravity magnitude error (nominal removal only)
    double segmentationSigmaS = 0.0;    ///< 1σ error of each of t1 and t2
    double distanceM = 0.0;             ///< the estimate itself
    double peakAccelMs2 = 0.0;
    double resolutionMs2 = 0.0;         ///< one count of the sensor
    // Gravity from the rest levels (rest_levels.h):
    bool turnPath = false;              ///< the tilt term is the unknown path of the turn
    double turnMs2 = 0.0;               ///< horizontal change of gravity between the rests beyond the drift
    double turnLinearWeight = 0.5;      ///< the blend of the two path shapes the estimate took
    double levelChangeMs2 = 0.0;        ///< horizontal change between the two rest levels, drift and turn
    bool buttonWindow = false;          ///< measured over the widened button window (no motion found)
};

/// The 1σ terms and, in `total`, their root sum of squares.
[[nodiscard]] UncertaintyBreakdown estimateUncertainty(const ErrorModelInputs& in, double& totalCm);

/// Below this peak acceleration, in counts, a stroke is partly hidden by the
/// sensor's resolution (the measured peak includes noise, hence the margin over 1).
inline constexpr double kVisiblePeakCounts = 1.5;

/// ∫₀¹ (1 − τ)(s(τ) − τ) dτ for the minimum-jerk progress s: how much a turn that
/// follows the motion's progress and one linear in time differ in the end position,
/// per unit of turn and squared duration, once ZVC has removed the velocity.
inline constexpr double kTurnShapeDifference = 1.0 / 42.0;

} // namespace accelnav::dsp
