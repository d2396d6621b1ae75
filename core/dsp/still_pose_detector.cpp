#include "dsp/still_pose_detector.h"

#include "dsp/statistics.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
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


// --- the steps of StillPoseDetector::process ------------------------------------------

using Diagnostics = StillPoseDetector::Diagnostics;
using Settings = StillPoseDetector::Settings;

/// False (with a warning) when the recording is too short or holds a non-finite number.
bool usableRecording(std::span<const Sample> samples, Diagnostics& diagnostics)
{
    if (samples.size() < 3) {
        diagnostics.warnings.push_back({FindingCode::TooFewSamples, "recording has fewer than 3 samples", {}});
        return false;
    }
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!samples[i].accelG.allFinite() || !std::isfinite(samples[i].tS)) {
            diagnostics.warnings.push_back(
                {FindingCode::NonFiniteSample, "sample " + std::to_string(i) + " is not a finite number", {}});
            return false;
        }
    }
    return true;
}

/// The configured rate, or the one of the median sample period; 0 (with a warning) when
/// the timestamps never increase.
double sampleRateOf(std::span<const Sample> samples, const Settings& settings, Diagnostics& diagnostics)
{
    double rateHz = settings.sampleRateHz;
    if (rateHz <= 0.0) {
        const double periodS = medianSamplePeriodS(samples);
        if (periodS <= 0.0) {
            diagnostics.warnings.push_back(
                {FindingCode::UnknownSampleRate, "timestamps never increase: the sample rate is unknown", {}});
            return 0.0;
        }
        rateHz = 1.0 / periodS;
    }
    diagnostics.sampleRateHz = rateHz;
    return rateHz;
}

/// Local mean and standard deviation of every sample over a centred window, and |f|.
struct LocalActivity {
    std::size_t half = 0;           ///< half the window, samples
    std::vector<double> localStd;   ///< largest per-axis standard deviation over the window
    std::vector<Vec3> localMean;
    std::vector<double> magnitudes;
};

/// From prefix sums taken relative to the first reading so large raw counts do not cancel.
LocalActivity localActivity(std::span<const Sample> samples, std::size_t half)
{
    const std::size_t n = samples.size();
    LocalActivity out;
    out.half = half;
    const Vec3 origin = samples.front().accelG;
    std::vector<Vec3> prefix(n + 1, Vec3::Zero());
    std::vector<Vec3> prefixSquares(n + 1, Vec3::Zero());
    out.magnitudes.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 d = samples[i].accelG - origin;
        prefix[i + 1] = prefix[i] + d;
        prefixSquares[i + 1] = prefixSquares[i] + d.cwiseProduct(d);
        out.magnitudes[i] = samples[i].accelG.norm();
    }
    out.localStd.resize(n);
    out.localMean.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t begin = i > half ? i - half : 0;
        const std::size_t end = std::min(n, i + half + 1);
        const double count = static_cast<double>(end - begin);
        const Vec3 mean = (prefix[end] - prefix[begin]) / count;
        const Vec3 meanSquare = (prefixSquares[end] - prefixSquares[begin]) / count;
        const Vec3 variance = (meanSquare - mean.cwiseProduct(mean)).cwiseMax(0.0) * (count / std::max(count - 1.0, 1.0));
        out.localStd[i] = std::sqrt(variance.maxCoeff());
        out.localMean[i] = mean + origin;
    }
    return out;
}

/// Rest noise and the thresholds and band derived from it, into the diagnostics; returns
/// the rest noise. Most of a calibration recording is still, so a low percentile of the
/// local std is the sensor's noise at rest. Floors: half a quantisation step (a quantised
/// quiet sensor may read exactly constant) and a tiny fraction of |g|.
double measureRestNoise(std::span<const Sample> samples, const LocalActivity& activity, const Settings& settings,
                        Diagnostics& diagnostics)
{
    const double gravityRaw = median(activity.magnitudes);
    const double quantisationStep = smallestStep(samples);
    const double restNoise = std::max({percentile(activity.localStd, settings.restNoisePercentile),
                                       quantisationStep / 2.0, kNoiseFloorOfGravity * gravityRaw});
    diagnostics.quantisationStepRaw = quantisationStep;
    diagnostics.gravityRaw = gravityRaw;
    diagnostics.restNoiseRaw = restNoise;
    diagnostics.enterThresholdRaw = settings.enterFactor * restNoise;
    diagnostics.exitThresholdRaw = settings.exitFactor * restNoise;
    // A hand sways a degree or two while holding a pose; that keeps |f| = g, so it is no
    // reason to split the pose, and a quiet sensor must not make the band narrower.
    diagnostics.bandWidthRaw = std::max(settings.bandFactor * restNoise,
                                        2.0 * std::sin(settings.swayDeg / kRadToDeg) * gravityRaw);
    if (restNoise > kHighNoiseOfGravity * gravityRaw) {
        diagnostics.warnings.push_back({FindingCode::NoisyRest,
                                        "rest noise is " + std::to_string(100.0 * restNoise / gravityRaw)
                                            + " % of gravity: the recording may hold few still stretches",
                                        {}});
    }
    return restNoise;
}

/// Quiet stretches by hysteresis on the local std.
std::vector<IndexRange> quietRuns(const std::vector<double>& localStd, const Diagnostics& diagnostics)
{
    std::vector<IndexRange> runs;
    bool inRun = false;
    std::size_t runStart = 0;
    for (std::size_t i = 0; i < localStd.size(); ++i) {
        if (inRun && localStd[i] > diagnostics.exitThresholdRaw) {
            runs.push_back({runStart, i});
            inRun = false;
        }
        if (!inRun && localStd[i] < diagnostics.enterThresholdRaw) {
            inRun = true;
            runStart = i;
        }
    }
    if (inRun)
        runs.push_back({runStart, localStd.size()});
    return runs;
}

/// Mean, spread, nearest axis and times of the samples of one window.
StillPose describeWindow(std::span<const Sample> samples, IndexRange range, double rateHz)
{
    StillPose pose;
    const MeanStd3 statistics = meanAndStd(samples.subspan(range.begin, range.size()));
    pose.meanRaw = statistics.mean;
    pose.stdRaw = statistics.std;
    pose.meanRawUnquantised = pose.meanRaw;
    pose.nearestAxis = nearestAxisLabel(pose.meanRaw);
    pose.axisAngleDeg = angleToNearestAxisDeg(pose.meanRaw);
    pose.startS = samples[range.begin].tS;
    pose.durationS = static_cast<double>(range.size()) / rateHz;
    pose.sampleCount = range.size();
    pose.range = range;
    return pose;
}

/// A stretch of a quiet run; at the run's own ends the activity window and the guard
/// have already kept `margin` samples of stillness out, which count towards the hold.
struct Stretch {
    IndexRange range;
    bool runBegin = false;
    bool runEnd = false;
};

/// Cuts the quiet runs into pose windows. A slow turn keeps the local std low too, so
/// inside each run the pose windows are the longest pieces over which the local mean
/// stays within the band; what is left on either side is searched again.
class WindowSearch {
public:
    WindowSearch(std::span<const Sample> samples, const LocalActivity& activity, double rateHz, double restNoise,
                 const Settings& settings, Diagnostics& diagnostics)
        : m_samples(samples), m_activity(activity), m_rateHz(rateHz), m_restNoise(restNoise),
          m_diagnostics(diagnostics),
          m_guard(static_cast<std::size_t>(std::round(settings.guardS * rateHz))),
          m_holdSamples(static_cast<std::size_t>(std::ceil(settings.holdS * rateHz - 1e-9))),
          m_shortSamples(static_cast<std::size_t>(std::ceil(kShortWindowMinS * rateHz))),
          m_margin(m_guard + activity.half)
    {
    }

    /// Still windows at least the hold long, in no particular order; the shorter ones go
    /// to the diagnostics' short windows, in time order.
    std::vector<StillPose> run(const std::vector<IndexRange>& runs)
    {
        for (const IndexRange& run : runs) {
            if (run.size() > 2 * m_guard)
                m_pending.push_back({{run.begin + m_guard, run.end - m_guard}, true, true});
        }
        while (!m_pending.empty()) {
            const Stretch stretch = m_pending.back();
            m_pending.pop_back();
            if (stretch.range.size() >= m_shortSamples)
                search(stretch);
        }
        std::sort(m_diagnostics.shortWindows.begin(), m_diagnostics.shortWindows.end(),
                  [](const StillPoseDetector::ShortWindow& a, const StillPoseDetector::ShortWindow& b) {
                      return a.startS < b.startS;
                  });
        m_diagnostics.stillWindows = m_windows.size();
        return std::move(m_windows);
    }

private:
    void search(const Stretch& stretch)
    {
        const IndexRange best = longestWithinBand(m_activity.localMean, stretch.range, m_diagnostics.bandWidthRaw);
        const bool atBegin = stretch.runBegin && best.begin == stretch.range.begin;
        const bool atEnd = stretch.runEnd && best.end == stretch.range.end;
        const std::size_t stillSamples = best.size() + (atBegin ? m_margin : 0) + (atEnd ? m_margin : 0);
        const double stillS = static_cast<double>(stillSamples) / m_rateHz;
        if (stillSamples < m_holdSamples) {
            if (best.size() >= m_shortSamples) {
                const StillPose pose = describeWindow(m_samples, best, m_rateHz);
                m_diagnostics.shortWindows.push_back({pose.nearestAxis, pose.startS, stillS});
            }
            return;
        }
        const IndexRange trimmed =
            trimMotionAtEdges(m_activity.magnitudes, best, 2 * m_activity.half + 1, m_restNoise, m_holdSamples / 2);
        StillPose pose = describeWindow(m_samples, trimmed, m_rateHz);
        pose.stillS = stillS;
        m_windows.push_back(pose);
        m_pending.push_back({{stretch.range.begin, best.begin}, stretch.runBegin, false});
        m_pending.push_back({{best.end, stretch.range.end}, false, stretch.runEnd});
    }

    std::span<const Sample> m_samples;
    const LocalActivity& m_activity;
    double m_rateHz;
    double m_restNoise;
    Diagnostics& m_diagnostics;
    std::size_t m_guard;
    std::size_t m_holdSamples;
    std::size_t m_shortSamples;
    std::size_t m_margin;
    std::vector<Stretch> m_pending;
    std::vector<StillPose> m_windows;
};

/// Means freed of the quantiser's bias, with the noise σ of each axis shared by all windows.
void removeQuantiserBias(std::span<const Sample> samples, std::vector<StillPose>& windows, Diagnostics& diagnostics)
{
    const double step = diagnostics.quantisationStepRaw;
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<std::vector<double>> values(windows.size());
        for (std::size_t w = 0; w < windows.size(); ++w) {
            for (std::size_t i = windows[w].range.begin; i < windows[w].range.end; ++i)
                values[w].push_back(samples[i].accelG[axis]);
        }
        const double sigma = quantisedNoiseSigma(values, step);
        diagnostics.quantisedNoiseRaw[axis] = sigma;
        if (sigma > 0.0) {
            for (std::size_t w = 0; w < windows.size(); ++w)
                windows[w].meanRawUnquantised[axis] = unquantisedMean(values[w], step, sigma);
        }
    }
}

/// One pose per orientation: windows grouped best-determined first, so KeepBest keeps
/// the head of each group.
std::vector<StillPose> combineRepeats(std::vector<StillPose> windows, const Settings& settings,
                                      Diagnostics& diagnostics)
{
    std::stable_sort(windows.begin(), windows.end(),
                     [](const StillPose& a, const StillPose& b) { return standardError(a) < standardError(b); });
    std::vector<std::vector<StillPose>> groups;
    for (const StillPose& w : windows) {
        auto group = std::find_if(groups.begin(), groups.end(), [&](const std::vector<StillPose>& g) {
            return angleBetweenDeg(g.front().meanRaw, w.meanRaw) < settings.sameOrientationDeg;
        });
        if (group == groups.end())
            groups.push_back({w});
        else
            group->push_back(w);
    }
    std::vector<StillPose> poses;
    for (const std::vector<StillPose>& group : groups) {
        diagnostics.repeatsDiscarded += group.size() - 1;
        poses.push_back(settings.repeated == RepeatedPosePolicy::Merge ? pooled(group) : group.front());
    }
    return poses;
}

/// Time order, and the labels: the nearest axis, or "pose N" far from every axis.
void labelInTimeOrder(std::vector<StillPose>& poses, double axisPoseMaxDeg)
{
    std::sort(poses.begin(), poses.end(), [](const StillPose& a, const StillPose& b) { return a.startS < b.startS; });
    int freeIndex = 0;
    for (StillPose& pose : poses) {
        pose.nearestAxis = nearestAxisLabel(pose.meanRaw);
        pose.axisAngleDeg = angleToNearestAxisDeg(pose.meanRaw);
        pose.label = pose.axisAngleDeg <= axisPoseMaxDeg ? pose.nearestAxis : "pose " + std::to_string(++freeIndex);
    }
}

} // namespace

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
    if (!usableRecording(samples, m_diagnostics))
        return {};
    const double rateHz = sampleRateOf(samples, m_settings, m_diagnostics);
    if (rateHz <= 0.0)
        return {};
    const auto half = static_cast<std::size_t>(std::max(1.0, std::round(m_settings.activityWindowS * rateHz / 2.0)));
    const LocalActivity activity = localActivity(samples, half);
    const double restNoise = measureRestNoise(samples, activity, m_settings, m_diagnostics);
    const std::vector<IndexRange> runs = quietRuns(activity.localStd, m_diagnostics);
    std::vector<StillPose> windows =
        WindowSearch(samples, activity, rateHz, restNoise, m_settings, m_diagnostics).run(runs);
    removeQuantiserBias(samples, windows, m_diagnostics);
    std::vector<StillPose> poses = combineRepeats(std::move(windows), m_settings, m_diagnostics);
    labelInTimeOrder(poses, m_settings.axisPoseMaxDeg);
    return poses;
}

} // namespace accelnav::dsp
