#include "dsp/still_pose_detector.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>

namespace accelnav::dsp {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kShortWindowMinS = 0.25;       ///< shorter still stretches are not worth reporting
constexpr double kNoiseFloorOfGravity = 1e-4;   ///< rest-noise floor for noise-free input, fraction of |g|
constexpr double kHighNoiseOfGravity = 0.02;    ///< rest noise above this fraction of |g| is suspicious

double angleBetweenDeg(const Vec3& a, const Vec3& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

double percentile(std::vector<double> values, double percent)
{
    if (values.empty())
        return 0.0;
    const double clamped = std::clamp(percent, 0.0, 100.0);
    const auto k = static_cast<std::size_t>(std::floor(clamped / 100.0 * static_cast<double>(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

/// Median sample period from the timestamps; 0 when they never increase.
double medianPeriodS(std::span<const Sample> samples)
{
    std::vector<double> periods;
    periods.reserve(samples.size());
    for (std::size_t i = 1; i < samples.size(); ++i) {
        const double dt = samples[i].tS - samples[i - 1].tS;
        if (dt > 0.0)
            periods.push_back(dt);
    }
    return percentile(std::move(periods), 50.0);
}

/// Smallest non-zero step between consecutive readings: the quantisation step of an
/// integer-valued sensor (1 count, or 1/64 g for the ZSTAR3), tiny for analog data.
double smallestStep(std::span<const Sample> samples)
{
    double step = 0.0;
    for (std::size_t i = 1; i < samples.size(); ++i) {
        for (int axis = 0; axis < 3; ++axis) {
            const double d = std::abs(samples[i].accelG[axis] - samples[i - 1].accelG[axis]);
            if (d > 0.0 && (step == 0.0 || d < step))
                step = d;
        }
    }
    return step;
}

/// Mean and per-axis sample standard deviation of samples [begin, end).
void windowStatistics(std::span<const Sample> samples, std::size_t begin, std::size_t end, Vec3& mean, Vec3& stdDev)
{
    mean = Vec3::Zero();
    for (std::size_t i = begin; i < end; ++i)
        mean += samples[i].accelG;
    const double n = static_cast<double>(end - begin);
    mean /= n;
    Vec3 sumSquares = Vec3::Zero();
    for (std::size_t i = begin; i < end; ++i) {
        const Vec3 d = samples[i].accelG - mean;
        sumSquares += d.cwiseProduct(d);
    }
    stdDev = n > 1.0 ? Vec3((sumSquares / (n - 1.0)).cwiseSqrt()) : Vec3(Vec3::Zero());
}

/// Standard error of the pose's mean on its noisiest axis: small is a well-determined pose.
double standardError(const StillPose& pose)
{
    return pose.maxStdRaw() / std::sqrt(static_cast<double>(std::max<std::size_t>(pose.sampleCount, 1)));
}

/// Longest piece of [range) over which every axis of `values` spans at most `width`
/// (max − min), by two pointers with monotonic queues of the running max and min.
IndexRange longestWithinBand(const std::vector<Vec3>& values, IndexRange range, double width)
{
    std::array<std::deque<std::size_t>, 3> maxQueue;
    std::array<std::deque<std::size_t>, 3> minQueue;
    IndexRange best{range.begin, range.begin};
    std::size_t left = range.begin;
    for (std::size_t right = range.begin; right < range.end; ++right) {
        for (std::size_t axis = 0; axis < 3; ++axis) {
            const auto a = static_cast<Eigen::Index>(axis);
            std::deque<std::size_t>& maxQ = maxQueue[axis];
            std::deque<std::size_t>& minQ = minQueue[axis];
            while (!maxQ.empty() && values[maxQ.back()][a] <= values[right][a])
                maxQ.pop_back();
            maxQ.push_back(right);
            while (!minQ.empty() && values[minQ.back()][a] >= values[right][a])
                minQ.pop_back();
            minQ.push_back(right);
        }
        const auto spread = [&] {
            double worst = 0.0;
            for (std::size_t axis = 0; axis < 3; ++axis) {
                const auto a = static_cast<Eigen::Index>(axis);
                worst = std::max(worst, values[maxQueue[axis].front()][a] - values[minQueue[axis].front()][a]);
            }
            return worst;
        };
        while (spread() > width) {
            ++left;
            for (std::size_t axis = 0; axis < 3; ++axis) {
                while (maxQueue[axis].front() < left)
                    maxQueue[axis].pop_front();
                while (minQueue[axis].front() < left)
                    minQueue[axis].pop_front();
            }
        }
        if (right + 1 - left > best.size())
            best = {left, right + 1};
    }
    return best;
}

/// The start and end of a hand movement are gentle (minimum jerk) and can hide in the
/// noise of the local std. A hand's acceleration changes |f| while a sway of the held
/// direction does not, so edge blocks whose mean magnitude departs from the window's
/// core by more than 3 standard errors are cut off, half a block at a time.
IndexRange trimMotionAtEdges(const std::vector<double>& magnitudes, IndexRange window, std::size_t block,
                             double noise, std::size_t minimumSize)
{
    if (window.size() < 2 * block || minimumSize < block)
        return window;
    const auto meanOf = [&](std::size_t begin, std::size_t end) {
        double sum = 0.0;
        for (std::size_t i = begin; i < end; ++i)
            sum += magnitudes[i];
        return sum / static_cast<double>(end - begin);
    };
    const double core = meanOf(window.begin + window.size() / 4, window.end - window.size() / 4);
    const double limit = 3.0 * noise / std::sqrt(static_cast<double>(block));
    const std::size_t step = std::max<std::size_t>(1, block / 2);
    IndexRange out = window;
    while (out.size() >= minimumSize + step && std::abs(meanOf(out.end - block, out.end) - core) > limit)
        out.end -= step;
    while (out.size() >= minimumSize + step && std::abs(meanOf(out.begin, out.begin + block) - core) > limit)
        out.begin += step;
    return out;
}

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

StillPose pooled(const std::vector<StillPose>& windows)
{
    StillPose out = windows.front();
    double n = 0.0;
    Vec3 sum = Vec3::Zero();
    Vec3 sumUnquantised = Vec3::Zero();
    double durationS = 0.0;
    double stillS = 0.0;
    for (const StillPose& w : windows) {
        const double nk = static_cast<double>(w.sampleCount);
        stillS += w.stillS;
        sum += nk * w.meanRaw;
        sumUnquantised += nk * w.meanRawUnquantised;
        n += nk;
        durationS += w.durationS;
    }
    const Vec3 mean = sum / n;
    Vec3 sumSquares = Vec3::Zero();
    for (const StillPose& w : windows) {
        const double nk = static_cast<double>(w.sampleCount);
        const Vec3 d = w.meanRaw - mean;
        sumSquares += (nk - 1.0) * w.stdRaw.cwiseProduct(w.stdRaw) + nk * d.cwiseProduct(d);
    }
    out.meanRaw = mean;
    out.meanRawUnquantised = sumUnquantised / n;
    out.stdRaw = n > 1.0 ? Vec3((sumSquares / (n - 1.0)).cwiseSqrt()) : Vec3(Vec3::Zero());
    out.sampleCount = static_cast<std::size_t>(n);
    out.durationS = durationS;
    out.stillS = stillS;
    out.windowCount = windows.size();
    for (const StillPose& w : windows) {
        if (w.startS < out.startS) {
            out.startS = w.startS;
            out.range = w.range;
        }
    }
    return out;
}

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

std::string nearestAxisLabel(const Vec3& reading)
{
    Eigen::Index axis = 0;
    reading.cwiseAbs().maxCoeff(&axis);
    static constexpr std::array<const char*, 3> kNames = {"x", "y", "z"};
    return std::string(kNames[static_cast<std::size_t>(axis)]) + (reading[axis] >= 0.0 ? "+" : "-");
}

double angleToNearestAxisDeg(const Vec3& reading)
{
    const double norm = reading.norm();
    if (norm <= 0.0)
        return 90.0;
    return std::acos(std::clamp(reading.cwiseAbs().maxCoeff() / norm, -1.0, 1.0)) * kRadToDeg;
}

bool axisFromLabel(const std::string& label, Vec3& out)
{
    if (label.size() != 2 || (label[1] != '+' && label[1] != '-'))
        return false;
    const int axis = label[0] - 'x';
    if (axis < 0 || axis > 2)
        return false;
    out = Vec3::Zero();
    out[axis] = label[1] == '+' ? 1.0 : -1.0;
    return true;
}

StillPoseDetector::StillPoseDetector() = default;

StillPoseDetector::StillPoseDetector(const Settings& settings)
    : m_settings(settings)
{
}

void StillPoseDetector::reset()
{
    m_diagnostics = Diagnostics{};
}

std::vector<StillPose> StillPoseDetector::process(std::span<const Sample> samples)
{
    reset();
    std::vector<StillPose> poses;
    const std::size_t n = samples.size();
    if (n < 3) {
        m_diagnostics.warnings.push_back({FindingCode::TooFewSamples, "recording has fewer than 3 samples", {}});
        return poses;
    }

    for (std::size_t i = 0; i < n; ++i) {
        if (!samples[i].accelG.allFinite() || !std::isfinite(samples[i].tS)) {
            m_diagnostics.warnings.push_back(
                {FindingCode::NonFiniteSample, "sample " + std::to_string(i) + " is not a finite number", {}});
            return poses;
        }
    }

    double rateHz = m_settings.sampleRateHz;
    if (rateHz <= 0.0) {
        const double periodS = medianPeriodS(samples);
        if (periodS <= 0.0) {
            m_diagnostics.warnings.push_back(
                {FindingCode::UnknownSampleRate, "timestamps never increase: the sample rate is unknown", {}});
            return poses;
        }
        rateHz = 1.0 / periodS;
    }
    m_diagnostics.sampleRateHz = rateHz;

    // Local mean and standard deviation over a centred window, from prefix sums taken
    // relative to the first reading so large raw counts do not cancel.
    const auto half = static_cast<std::size_t>(std::max(1.0, std::round(m_settings.activityWindowS * rateHz / 2.0)));
    const Vec3 origin = samples.front().accelG;
    std::vector<Vec3> prefix(n + 1, Vec3::Zero());
    std::vector<Vec3> prefixSquares(n + 1, Vec3::Zero());
    std::vector<double> magnitudes(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 d = samples[i].accelG - origin;
        prefix[i + 1] = prefix[i] + d;
        prefixSquares[i + 1] = prefixSquares[i] + d.cwiseProduct(d);
        magnitudes[i] = samples[i].accelG.norm();
    }
    std::vector<double> localStd(n);
    std::vector<Vec3> localMean(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t begin = i > half ? i - half : 0;
        const std::size_t end = std::min(n, i + half + 1);
        const double count = static_cast<double>(end - begin);
        const Vec3 mean = (prefix[end] - prefix[begin]) / count;
        const Vec3 meanSquare = (prefixSquares[end] - prefixSquares[begin]) / count;
        const Vec3 variance = (meanSquare - mean.cwiseProduct(mean)).cwiseMax(0.0) * (count / std::max(count - 1.0, 1.0));
        localStd[i] = std::sqrt(variance.maxCoeff());
        localMean[i] = mean + origin;
    }

    // Rest noise: most of a calibration recording is still, so a low percentile of the
    // local std is the sensor's noise at rest. Floors: half a quantisation step (a
    // quantised quiet sensor may read exactly constant) and a tiny fraction of |g|.
    const double gravityRaw = percentile(magnitudes, 50.0);
    const double quantisationStep = smallestStep(samples);
    const double restNoise = std::max({percentile(localStd, m_settings.restNoisePercentile), quantisationStep / 2.0,
                                       kNoiseFloorOfGravity * gravityRaw});
    m_diagnostics.quantisationStepRaw = quantisationStep;
    m_diagnostics.gravityRaw = gravityRaw;
    m_diagnostics.restNoiseRaw = restNoise;
    m_diagnostics.enterThresholdRaw = m_settings.enterFactor * restNoise;
    m_diagnostics.exitThresholdRaw = m_settings.exitFactor * restNoise;
    // A hand sways a degree or two while holding a pose; that keeps |f| = g, so it is no
    // reason to split the pose, and a quiet sensor must not make the band narrower.
    m_diagnostics.bandWidthRaw = std::max(m_settings.bandFactor * restNoise,
                                          2.0 * std::sin(m_settings.swayDeg / kRadToDeg) * gravityRaw);
    if (restNoise > kHighNoiseOfGravity * gravityRaw) {
        m_diagnostics.warnings.push_back({FindingCode::NoisyRest,
                                          "rest noise is " + std::to_string(100.0 * restNoise / gravityRaw)
                                              + " % of gravity: the recording may hold few still stretches",
                                          {}});
    }

    // Hysteresis on the local std finds the quiet stretches; a slow turn keeps the local
    // std low too, so inside each stretch the pose windows are the longest pieces over
    // which the local mean stays within the band.
    std::vector<IndexRange> runs;
    bool inRun = false;
    std::size_t runStart = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (inRun && localStd[i] > m_diagnostics.exitThresholdRaw) {
            runs.push_back({runStart, i});
            inRun = false;
        }
        if (!inRun && localStd[i] < m_diagnostics.enterThresholdRaw) {
            inRun = true;
            runStart = i;
        }
    }
    if (inRun)
        runs.push_back({runStart, n});

    const auto guard = static_cast<std::size_t>(std::round(m_settings.guardS * rateHz));
    const auto holdSamples = static_cast<std::size_t>(std::ceil(m_settings.holdS * rateHz - 1e-9));
    const auto shortSamples = static_cast<std::size_t>(std::ceil(kShortWindowMinS * rateHz));
    std::vector<StillPose> windows;
    const auto describe = [&](IndexRange range) {
        StillPose pose;
        windowStatistics(samples, range.begin, range.end, pose.meanRaw, pose.stdRaw);
        pose.meanRawUnquantised = pose.meanRaw;
        pose.nearestAxis = nearestAxisLabel(pose.meanRaw);
        pose.axisAngleDeg = angleToNearestAxisDeg(pose.meanRaw);
        pose.startS = samples[range.begin].tS;
        pose.durationS = static_cast<double>(range.size()) / rateHz;
        pose.sampleCount = range.size();
        pose.range = range;
        return pose;
    };
    // A stretch of a quiet run; at the run's own ends the activity window and the guard
    // have already kept `margin` samples of stillness out, which count towards the hold.
    struct Stretch {
        IndexRange range;
        bool runBegin = false;
        bool runEnd = false;
    };
    const std::size_t margin = guard + half;
    std::vector<Stretch> pending;
    for (const IndexRange& run : runs) {
        if (run.size() > 2 * guard)
            pending.push_back({{run.begin + guard, run.end - guard}, true, true});
    }
    while (!pending.empty()) {
        const Stretch stretch = pending.back();
        pending.pop_back();
        if (stretch.range.size() < shortSamples)
            continue;
        const IndexRange best = longestWithinBand(localMean, stretch.range, m_diagnostics.bandWidthRaw);
        const bool atBegin = stretch.runBegin && best.begin == stretch.range.begin;
        const bool atEnd = stretch.runEnd && best.end == stretch.range.end;
        const std::size_t stillSamples = best.size() + (atBegin ? margin : 0) + (atEnd ? margin : 0);
        const double stillS = static_cast<double>(stillSamples) / rateHz;
        if (stillSamples < holdSamples) {
            if (best.size() >= shortSamples) {
                const StillPose pose = describe(best);
                m_diagnostics.shortWindows.push_back({pose.nearestAxis, pose.startS, stillS});
            }
            continue;
        }
        StillPose pose = describe(trimMotionAtEdges(magnitudes, best, 2 * half + 1, restNoise, holdSamples / 2));
        pose.stillS = stillS;
        windows.push_back(pose);
        pending.push_back({{stretch.range.begin, best.begin}, stretch.runBegin, false});
        pending.push_back({{best.end, stretch.range.end}, false, stretch.runEnd});
    }
    std::sort(m_diagnostics.shortWindows.begin(), m_diagnostics.shortWindows.end(),
              [](const ShortWindow& a, const ShortWindow& b) { return a.startS < b.startS; });
    m_diagnostics.stillWindows = windows.size();

    // Means freed of the quantiser's bias, with the noise σ of each axis shared by all poses.
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::vector<double>> values(windows.size());
        for (std::size_t w = 0; w < windows.size(); ++w) {
            for (std::size_t i = windows[w].range.begin; i < windows[w].range.end; ++i)
                values[w].push_back(samples[i].accelG[axis]);
        }
        const double sigma = quantisedNoiseSigma(values, quantisationStep);
        m_diagnostics.quantisedNoiseRaw[axis] = sigma;
        if (sigma > 0.0) {
            for (std::size_t w = 0; w < windows.size(); ++w)
                windows[w].meanRawUnquantised[axis] = unquantisedMean(values[w], quantisationStep, sigma);
        }
    }

    // Group windows by orientation, best-determined first, so KeepBest keeps the head.
    std::stable_sort(windows.begin(), windows.end(),
                     [](const StillPose& a, const StillPose& b) { return standardError(a) < standardError(b); });
    std::vector<std::vector<StillPose>> groups;
    for (const StillPose& w : windows) {
        auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<StillPose>& g) {
            return angleBetweenDeg(g.front().meanRaw, w.meanRaw) < m_settings.sameOrientationDeg;
        });
        if (group == groups.end())
            groups.push_back({w});
        else
            group->push_back(w);
    }
    for (const std::vector<StillPose>& group : groups) {
        m_diagnostics.repeatsDiscarded += group.size() - 1;
        poses.push_back(m_settings.repeated == RepeatedPosePolicy::Merge ? pooled(group) : group.front());
    }

    std::sort(poses.begin(), poses.end(), [](const StillPose& a, const StillPose& b) { return a.startS < b.startS; });
    int freeIndex = 0;
    for (StillPose& pose : poses) {
        pose.nearestAxis = nearestAxisLabel(pose.meanRaw);
        pose.axisAngleDeg = angleToNearestAxisDeg(pose.meanRaw);
        pose.label = pose.axisAngleDeg <= m_settings.axisPoseMaxDeg ? pose.nearestAxis
                                                                    : "pose " + std::to_string(++freeIndex);
    }
    return poses;
}

} // namespace accelnav::dsp
