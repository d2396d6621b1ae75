#pragma once

// The one definition of the small statistics accelnav reports: mean, standard deviation,
// root mean square and median over a range of values. Plain C++, no Qt.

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

} // namespace accelnav::dsp
