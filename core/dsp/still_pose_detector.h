#pragma once

// Still-pose detection for calibration (seed §2.2.3.1, §3.3.1; docs/pipeline.md §3): finds the
// windows of a continuous raw recording in which the pointer was held still, and which
// axis pointed up in each. Raw, uncalibrated input in any unit (g for accelnav
// sessions, counts for foreign IMUs): every threshold is a multiple of the recording's
// own rest noise or of its own gravity magnitude, so nothing here assumes a unit.

#include "dsp/finding.h"
#include "dsp/quantised_mean.h"
#include "dsp/types.h"

#include <span>
#include <string>
#include <vector>

namespace accelnav::dsp {

/// One still pose found in a recording, in the recording's raw units.
struct StillPose {
    std::string label;            ///< "x+" (x axis up, reading +g), "x-", …; "pose N" far from every axis
    std::string nearestAxis;      ///< the nearest axis label even when `label` is "pose N"
    double axisAngleDeg = 0.0;    ///< angle between the mean reading and its nearest axis, deg
    Vec3 meanRaw = Vec3::Zero();  ///< mean reading over the window, raw units
    Vec3 meanRawUnquantised = Vec3::Zero();  ///< the mean freed of the quantiser's bias (see unquantisedMean)
    Vec3 stdRaw = Vec3::Zero();   ///< per-axis sample standard deviation, raw units
    double startS = 0.0;          ///< time of the first sample of the window, s
    double durationS = 0.0;       ///< time of the samples averaged, s (sum over windows when merged)
    double stillS = 0.0;          ///< time the pointer was still, with the edges kept out of the mean, s
    std::size_t sampleCount = 0;
    IndexRange range;             ///< sample indices of the window (of the first one when merged)
    std::size_t windowCount = 1;  ///< still windows that went into this pose

    /// Largest per-axis standard deviation, raw units.
    [[nodiscard]] double maxStdRaw() const { return stdRaw.maxCoeff(); }
};

/// How still windows in the same orientation are combined.
enum class RepeatedPosePolicy {
    KeepBest,  ///< keep the window whose mean is best determined (smallest std/√n)
    Merge,     ///< pool all the windows' samples into one pose
};

/// Finds still poses in a raw recording. Offline: `process` takes the whole recording.
class StillPoseDetector final {
public:
    struct Settings {
        double holdS = 1.5;                ///< shortest stillness that counts as a pose, s
        double activityWindowS = 0.2;      ///< window of the local mean and standard deviation, s
        double restNoisePercentile = 20.0; ///< percentile of the local std taken as the rest noise, %
        double enterFactor = 2.5;          ///< still begins when the local std < this × rest noise
        double exitFactor = 4.0;           ///< still ends when the local std > this × rest noise (hysteresis)
        double bandFactor = 6.0;           ///< the local mean stays within a band this × rest noise wide (per axis)
        double swayDeg = 2.0;              ///< but the band is never narrower than a sway of ± this, deg
        double guardS = 0.1;               ///< trimmed from both ends of a still window, s
        double sameOrientationDeg = 5.0;   ///< windows whose means are closer than this are one pose, deg
        double axisPoseMaxDeg = 20.0;      ///< farther than this from every axis: a free pose "pose N", deg
        double sampleRateHz = 0.0;         ///< 0: taken from the median sample period
        RepeatedPosePolicy repeated = RepeatedPosePolicy::KeepBest;
    };

    /// A still stretch that was too short to be a pose, kept so a refusal can say why.
    struct ShortWindow {
        std::string nearestAxis;
        double startS = 0.0;
        double durationS = 0.0;   ///< time it was still, s (as StillPose::stillS)
    };

    struct Diagnostics {
        double sampleRateHz = 0.0;
        double restNoiseRaw = 0.0;        ///< rest noise (local std), raw units
        double enterThresholdRaw = 0.0;   ///< local std below which a still window begins
        double exitThresholdRaw = 0.0;    ///< local std above which it ends
        double bandWidthRaw = 0.0;        ///< largest range (max − min) of the local mean in a window
        double gravityRaw = 0.0;          ///< median magnitude of the recording, raw units
        double quantisationStepRaw = 0.0; ///< smallest step between readings (1 count, 1/64 g, …)
        Vec3 quantisedNoiseRaw = Vec3::Zero();  ///< per-axis noise σ behind the quantiser (0: well dithered)
        std::size_t stillWindows = 0;     ///< windows at least holdS long, before grouping
        std::size_t repeatsDiscarded = 0; ///< windows dropped or merged because their orientation repeats
        std::vector<ShortWindow> shortWindows;  ///< still stretches of 0.25 s .. holdS
        std::vector<Finding> warnings;    ///< why the recording gave few or no poses
    };

    StillPoseDetector();
    explicit StillPoseDetector(const Settings& settings);

    /// Still poses of a raw recording, in time order.
    [[nodiscard]] std::vector<StillPose> process(std::span<const Sample> samples);

    void reset();
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }

private:
    Settings m_settings;
    Diagnostics m_diagnostics;
};

/// Nearest axis label of a reading: the axis with the largest |component| and its sign.
[[nodiscard]] std::string nearestAxisLabel(const Vec3& reading);
/// Angle between a reading and its nearest axis, deg.
[[nodiscard]] double angleToNearestAxisDeg(const Vec3& reading);
/// Unit vector of an axis label ("x+" → (1, 0, 0), "z-" → (0, 0, −1)); false for other labels.
[[nodiscard]] bool axisFromLabel(const std::string& label, Vec3& out);

} // namespace accelnav::dsp
