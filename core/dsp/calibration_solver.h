#pragma once

// The numerics of the calibration fit (seed eqs. 2.5–2.8; docs/pipeline.md §3): the full model's
// Levenberg–Marquardt solution with its conditioning and predicted error, and the
// misalignment angles. No judgement here: calibration_verdict.h decides what the numbers
// allow. Internal to the calibration fit.

#include "dsp/calibration.h"
#include "dsp/types.h"

#include <vector>

namespace accelnav::dsp::detail {

/// asin of x clamped to [−1, 1], deg (misalignment angles, θ = asin(f/g)).
[[nodiscard]] double safeAsinDeg(double x);

/// What the full-model fit found, in the recording's raw units.
struct FullModelSolution {
    Vec3 biasRaw = Vec3::Zero();
    Mat3 matrix = Mat3::Identity();    ///< g per raw unit, upper triangular, positive diagonal
    int iterations = 0;
    bool converged = false;
    double reciprocalCondition = 0.0;  ///< σmin/σmax of the column-scaled Jacobian
    double predictedMagnitudeErrorMg = 0.0;
    Vec3 predictedBiasErrorMg = Vec3::Zero();
};

struct FullSolverSettings {
    double gravityG = 1.0;
    double poseMeanAccuracyMg = 0.5;   ///< the least error assumed of a pose mean (1σ), mg
    int maxIterations = 200;
};

/// Fits corrected = M·(raw − b) to |corrected| = g over the poses, in units where
/// |reading| ≈ g (`unit` raw units per g, > 0), started from the six-position solution
/// when it has positive scales, else from an algebraic ellipsoid fit.
[[nodiscard]] FullModelSolution solveFullModel(const std::vector<CalibrationPose>& poses, double unit,
                                               const Calibration* sixPosition, const FullSolverSettings& settings);

/// Per-axis scale and misalignment of a full model from its matrix.
void setSensitivityAndMisalignment(Calibration& model);

} // namespace accelnav::dsp::detail
