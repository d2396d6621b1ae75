#include "dsp/quantised_mean.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace accelnav::dsp {

namespace {

/// Golden-section minimum of a unimodal function on [lo, hi].
template <typename F>
double goldenMinimum(F f, double lo, double hi, int iterations)
{
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    double a = lo;
    double b = hi;
    double c = b - ratio * (b - a);
    double d = a + ratio * (b - a);
    double fc = f(c);
    double fd = f(d);
    for (int i = 0; i < iterations; ++i) {
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - ratio * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + ratio * (b - a);
            fd = f(d);
        }
    }
    return (a + b) / 2.0;
}

/// Readings of one window on the grid of a quantiser, as counts per level (in steps).
struct QuantisedWindow {
    std::map<long long, double> counts;
    double meanSteps = 0.0;
    double stdSteps = 0.0;
    bool underDithered = false;   ///< on the grid, at least two levels and noise below a step

    QuantisedWindow(const std::vector<double>& values, double step)
    {
        if (values.size() < 2 || !(step > 0.0))
            return;
        double sum = 0.0;
        for (double v : values) {
            const double level = v / step;
            if (std::abs(level - std::round(level)) > 1e-6)
                return;   // not on the grid: not quantised with this step
            counts[std::llround(level)] += 1.0;
            sum += level;
        }
        const double n = static_cast<double>(values.size());
        meanSteps = sum / n;
        double sumSquares = 0.0;
        for (const auto& [level, count] : counts)
            sumSquares += count * (static_cast<double>(level) - meanSteps) * (static_cast<double>(level) - meanSteps);
        stdSteps = std::sqrt(sumSquares / (n - 1.0));
        // With noise of a step or more the plain mean's bias is below 3e-9 steps.
        underDithered = counts.size() >= 2 && stdSteps < 1.0;
    }

    /// −log likelihood of level k for x = μ + N(0, σ²) read as the level whose cell
    /// [k − ½, k + ½) holds x (steps).
    [[nodiscard]] double negativeLogLikelihood(double mu, double sigma) const
    {
        double total = 0.0;
        for (const auto& [level, count] : counts) {
            const double k = static_cast<double>(level);
            const double upper = 0.5 * std::erfc(-(k + 0.5 - mu) / (sigma * std::numbers::sqrt2));
            const double lower = 0.5 * std::erfc(-(k - 0.5 - mu) / (sigma * std::numbers::sqrt2));
            total -= count * std::log(std::max(upper - lower, 1e-300));
        }
        return total;
    }

    /// The likelihood is concave in μ for a fixed σ (the normal law is log-concave).
    [[nodiscard]] double bestMean(double sigma) const
    {
        return goldenMinimum([&](double m) { return negativeLogLikelihood(m, sigma); }, meanSteps - 1.0, meanSteps + 1.0,
                             48);
    }
};

constexpr double kMinSigmaSteps = 0.05;
constexpr double kMaxSigmaSteps = 1.5;

} // namespace

double quantisedNoiseSigma(const std::vector<std::vector<double>>& windows, double step)
{
    std::vector<QuantisedWindow> usable;
    for (const std::vector<double>& values : windows) {
        QuantisedWindow w(values, step);
        if (w.underDithered)
            usable.push_back(std::move(w));
    }
    if (usable.empty())
        return 0.0;
    // One σ for all windows (the sensor's noise), each window its own μ: a window seen on
    // two levels only cannot tell μ from σ by itself. A hand's sway adds a little to some
    // windows' spread and not to others'; one σ is the compromise that keeps μ determined.
    const double logSigma = goldenMinimum(
        [&](double ls) {
            const double sigma = std::exp(ls);
            double total = 0.0;
            for (const QuantisedWindow& w : usable)
                total += w.negativeLogLikelihood(w.bestMean(sigma), sigma);
            return total;
        },
        std::log(kMinSigmaSteps), std::log(kMaxSigmaSteps), 40);
    return std::exp(logSigma) * step;
}

double unquantisedMean(const std::vector<double>& values, double step, double noiseSigma)
{
    if (values.empty())
        return 0.0;
    double sum = 0.0;
    for (double v : values)
        sum += v;
    const double mean = sum / static_cast<double>(values.size());
    const QuantisedWindow w(values, step);
    if (!w.underDithered)
        return mean;
    double sigmaSteps = noiseSigma / step;
    if (!(noiseSigma > 0.0))
        sigmaSteps = quantisedNoiseSigma({values}, step) / step;
    return w.bestMean(std::clamp(sigmaSteps, kMinSigmaSteps, kMaxSigmaSteps)) * step;
}

} // namespace accelnav::dsp
