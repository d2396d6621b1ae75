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

double percentile(std::vector<double> values, double percent)
{
    if (values.empty())
        return 0.0;
    const double rank = std::clamp(percent, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
    const auto lower = static_cast<std::size_t>(std::floor(rank));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lower), values.end());
    const double below = values[lower];
    const double fraction = rank - static_cast<double>(lower);
    if (fraction <= 0.0 || lower + 1 >= values.size())
        return below;
    const double above = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lower + 1), values.end());
    return below + fraction * (above - below);
}

MeanStd3 meanAndStd(std::span<const Sample> samples)
{
    MeanStd3 out;
    if (samples.empty())
        return out;
    for (const Sample& s : samples)
        out.mean += s.accelG;
    const double n = static_cast<double>(samples.size());
    out.mean /= n;
    if (samples.size() < 2)
        return out;
    Vec3 sumSquares = Vec3::Zero();
    for (const Sample& s : samples) {
        const Vec3 d = s.accelG - out.mean;
        sumSquares += d.cwiseProduct(d);
    }
    out.std = (sumSquares / (n - 1.0)).cwiseSqrt();
    return out;
}

std::vector<double> forwardStepsS(std::span<const Sample> samples)
{
    std::vector<double> steps;
    steps.reserve(samples.size());
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double dt = samples[i].tS - samples[i - 1].tS;
        if (dt > 0.0)
            steps.push_back(dt);
    }
    return steps;
}

double periodOfStepsS(std::span<const double> stepsS)
{
    if (stepsS.empty())
        return 0.0;
    const double medianS = median(std::vector<double>(stepsS.begin(), stepsS.end()));
    double sumS = 0.0;
    std::size_t count = 0;
    for (const double stepS : stepsS) {
        if (std::abs(stepS - medianS) <= 0.5 * medianS) {
            sumS += stepS;
            ++count;
        }
    }
    return count > 0 ? sumS / static_cast<double>(count) : 0.0;
}

double medianSamplePeriodS(std::span<const Sample> samples)
{
    return median(forwardStepsS(samples));
}

} // namespace accelnav::dsp
