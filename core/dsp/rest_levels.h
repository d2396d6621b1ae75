#pragma once

// Gravity through a stroke from the rests on both sides of it, assuming nothing about
// when the tilt changes (docs/pipeline.md §6.3).
//
// Each rest has its own level; the two share one drift rate. A pointer that drifts
// steadily fits this exactly (the two levels then differ by the drift over the stroke),
// and so does one that is still in the rests and turned while it moves (no drift, two
// levels); a single line through both rests fits only the first and a mean of each
// rest only the second. The levels are evaluated at the stroke's edges t1 and t2.
//
// What the rests cannot say is how the turn between the levels is spread over the
// stroke. The path blends two shapes a hand may follow: linear in time over [t1, t2],
// and the motion's own progress (the share of the displacement covered so far, from a
// first pass of the estimator). Either way the error of the blend is at most half
// the difference of the two shapes, which the error model takes as an uncertainty.

#include "dsp/tilt.h"
#include "dsp/types.h"

#include <vector>

namespace accelnav::dsp {

struct RestLevels {
    Vec3 beforeG = Vec3(0.0, 0.0, 1.0);   ///< still reading at t1, from the rest before
    Vec3 afterG = Vec3(0.0, 0.0, 1.0);    ///< still reading at t2, from the rest after
    Vec3 driftGPerS = Vec3::Zero();       ///< drift rate shared by both rests
    double t1S = 0.0;
    double t2S = 0.0;
    double levelsWeight = 1.0;            ///< how far the data preferred two levels to one line (0–1)

    /// The change between the edges beyond the drift: what the hand turned while moving.
    [[nodiscard]] Vec3 turnG() const { return afterG - beforeG - (t2S - t1S) * driftGPerS; }
    /// Still reading extrapolated from the rest before (tS ≤ t1) or after (tS ≥ t2).
    [[nodiscard]] Vec3 beforeAt(double tS) const { return beforeG + (tS - t1S) * driftGPerS; }
    [[nodiscard]] Vec3 afterAt(double tS) const { return afterG + (tS - t2S) * driftGPerS; }
};

struct RestLevelSettings {
    /// Prior spread of the drift rate (1σ, g/s): keeps a rate fitted on two short or
    /// noisy rests from running wild. 0.017 g/s is about 1 °/s of tilt.
    double driftPriorGPerS = 0.008;
    double noisePriorG = 0.006;   ///< per-sample noise the prior is weighed against
    /// Weigh the levels model against one line by the information criterion (false:
    /// always the levels model).
    bool compareWithLine = true;
    double complexityPerUnknown = 3.0;   ///< information-criterion cost of an unknown (2: AIC; 0: ln N, BIC)
};

/// Least-squares levels and common rate from the samples of both rests (either may be
/// empty: the other then gives both levels and no turn).
[[nodiscard]] RestLevels fitRestLevels(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                                       IndexRange restBefore, IndexRange restAfter, double t1S, double t2S,
                                       const RestLevelSettings& settings = {});

/// Share of the turn done at each sample of the window: 0 before the motion, 1 after
/// it, and inside linearWeight × the linear ramp over `found` (the motion as detected,
/// without the margins the integration adds around it) + (1 − linearWeight) × progress.
/// progress (over `motion`, may be empty) is the motion's own progress from 0 to 1.
void turnShare(const std::vector<double>& tS, IndexRange motion, IndexRange found, const std::vector<double>& progress,
               double linearWeight, std::vector<double>& share);

/// The motion's progress along its displacement: the position projected on the end
/// point, clamped to [0, 1] and made non-decreasing (noise cannot undo progress).
void progressAlong(const std::vector<Vec3>& positionM, std::vector<double>& progress);

/// The still reading at the sample at tS with `share` of the turn done.
[[nodiscard]] inline Vec3 stillReadingG(const RestLevels& levels, double tS, double share)
{
    return levels.beforeAt(tS) + share * levels.turnG();
}

/// Navigation-frame motion acceleration with the rest levels as gravity: the still
/// reading at each sample is the level of its side plus its share of the turn; the
/// tilt of each sample is that reading's (yaw 0) and the reading is subtracted before
/// rotating, so residual bias and scale error cancel with it (seed §5.3). The per-sample
/// tilt is written only when `tilt` is given (the review's traces).
/// Only the samples of `range` are computed (the others are left zero) when the caller
/// needs no more than the motion.
void removeRestLevels(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG, const RestLevels& levels,
                      const std::vector<double>& share, double gravityMs2, std::vector<Vec3>& accelNavMs2,
                      std::vector<Tilt>* tilt = nullptr, IndexRange range = {0, static_cast<std::size_t>(-1)});

} // namespace accelnav::dsp
