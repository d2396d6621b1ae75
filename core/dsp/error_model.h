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
};

/// The 1σ terms and, in `total`, their root sum of squares.
[[nodiscard]] UncertaintyBreakdown estimateUncertainty(const ErrorModelInputs& in, double& totalCm);

/// Below this peak acceleration, in counts, a stroke is partly hidden by the
/// sensor's resolution (the measured peak includes noise, hence the margin over 1).
inline constexpr double kVisiblePeakCounts = 1.5;

} // namespace accelnav::dsp
