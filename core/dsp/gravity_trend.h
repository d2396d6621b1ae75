#pragma once

// The still gravity vector as a straight line in time through both rest windows of a
// stroke (docs/pipeline.md §6.2, "observed-trend"). A line fitted
// to all rest samples places the slow tilt drift at the right times, where two window
// means would date it to the middle of each window; with a quantised sensor and little
// noise it also recovers the sub-count level from when the reading flips.

#include "dsp/tilt.h"
#include "dsp/types.h"

#include <vector>

namespace accelnav::dsp {

struct GravityTrend {
    Vec3 atRefG = Vec3(0.0, 0.0, 1.0);   ///< gravity reading at tRefS, g
    Vec3 slopeGPerS = Vec3::Zero();
    double tRefS = 0.0;

    [[nodiscard]] Vec3 at(double tS) const { return atRefG + (tS - tRefS) * slopeGPerS; }
};

/// Least-squares line through the samples of both rests; a single rest gives its mean.
[[nodiscard]] GravityTrend fitGravityTrend(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                                           IndexRange restBefore, IndexRange restAfter);

/// Navigation-frame motion acceleration with the trend as gravity: the tilt of each
/// sample is that of the trend at its time (yaw 0), and the trend is subtracted before
/// rotating, so residual bias and scale error cancel with it (seed §5.3).
void removeGravityTrend(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                        const GravityTrend& trend, double gravityMs2, std::vector<Tilt>& tilt,
                        std::vector<Vec3>& accelNavMs2);

} // namespace accelnav::dsp
