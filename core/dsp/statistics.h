#pragma once

// The one definition of the small statistics accelnav uses: mean, standard deviation,
// root mean square, median and percentile over a range of values, and the median sample
// period of a recording. Plain C++, no Qt.
//
// The median of an even count is the mean of the two middle values (as numpy, MATLAB and
// the report's cross-checks have it), and a percentile interpolates linearly between the
// two nearest ranks (numpy's default), so percentile(v, 50) is the median.

#include "dsp/types.h"

#include <span>
#include <vector>

namespace accelnav::dsp {

/// Mean and sample standard deviation (n − 1 in the denominator, as MATLAB's std and the
/// seed's tables use); std is 0 for fewer than two values, both are 0 for none.
struct MeanStd {
    double mean = 0.0;
    double std = 0.0;
};

[[nodiscard]] MeanStd meanAndStd(std::span<const double> values);
/// √(Σx²/n); 0 for no values.
[[nodiscard]] double rootMeanSquare(std::span<const double> values);
/// The middle value, or the mean of the two middle values for an even count; 0 for none.
[[nodiscard]] double median(std::vector<double> values);
/// The value `percent` % (clamped to 0..100) of the way from the smallest to the largest,
/// interpolated between the two nearest ranks; 0 for none.
[[nodiscard]] double percentile(std::vector<double> values, double percent);

/// Per-axis mean and sample standard deviation (n − 1) of readings; std is 0 for fewer
/// than two readings, both are 0 for none.
struct MeanStd3 {
    Vec3 mean = Vec3::Zero();
    Vec3 std = Vec3::Zero();
};

[[nodiscard]] MeanStd3 meanAndStd(std::span<const Sample> samples);

/// The steps between consecutive timestamps that go forward (> 0), s, in order.
[[nodiscard]] std::vector<double> forwardStepsS(std::span<const Sample> samples);
/// The sampling period that time steps stand for, s: the mean of the steps within half a median
/// of their median (0 for none). A lost row (two periods) or a doubled one is left out, while
/// stamps rounded coarser than a tenth of the period, whose steps alternate (1 ms stamps at
/// 400 Hz step 2 or 3 ms), average to it, where their median is one of the two.
[[nodiscard]] double periodOfStepsS(std::span<const double> stepsS);
/// Median of the steps between timestamps that go forward, s; 0 when none does.
[[nodiscard]] double medianSamplePeriodS(std::span<const Sample> samples);

} // namespace accelnav::dsp
