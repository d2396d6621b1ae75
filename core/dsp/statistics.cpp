#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

MeanStd meanAndStd(std::span<const double> values)
{
    MeanStd out;
    if (values.empty())
        return out;
    const double n = static_cast<double>(values.size());
    double sum = 0.0;
    for (double v : values)
        sum += v;
    out.mean = sum / n;
    if (values.size() < 2)
        return out;
    // Two passes: the squares of the deviations, not Σx² − n·mean², which cancels.
    double squares = 0.0;
    for (double v : values)
        squares += (v - out.mean) * (v - out.mean);
    out.std = std::sqrt(squares / (n - 1.0));
    return out;
}

double rootMeanSquare(std::span<const double> values)
{
    if (values.empty())
        return 0.0;
    double squares = 0.0;
    for (double v : values)
        squares += v * v;
    return std::sqrt(squares / static_cast<double>(values.size()));
}

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2)
        return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return (lower + upper) / 2.0;
}

} // namespace accelnav::dsp
