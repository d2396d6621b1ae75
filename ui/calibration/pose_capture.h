#pragma once

// Live recognition of calibration poses for the wizard (seed §2.2.3.1, §3.3.1; docs/pipeline.md §3):
// raw samples stream in, the orientation is recognised from gravity, a pose is captured
// once the pointer has been still for the hold time, and it keeps averaging while it is
// held. Poses come in any order; a moving, drifting, duplicate or (six-position) tilted
// pose is refused with a reason. Plain C++: tests feed it simulated recordings.

#include "dsp/calibration.h"
#include "dsp/calibration_fit.h"
#include "dsp/types.h"

#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace accelnav::ui {

/// How still and for how long a pose must be held, and which orientations count.
struct PoseCaptureSettings {
    double holdS = 2.0;                ///< still this long before the pose is captured, s
    double windowS = 0.25;             ///< window of the stillness measure, s
    double stillStdMg = 15.0;          ///< still while every axis' standard deviation over the window is below this, mg
    double driftDeg = 2.0;             ///< the orientation may wander this much during a hold, deg
    double axisMaxDeg = 20.0;          ///< closer than this to an axis: an axis pose ("x+"), deg
    double sameOrientationDeg = 10.0;  ///< free poses closer than this to a captured pose repeat it, deg
    double guardS = 0.1;               ///< trimmed from both ends of a hold, s
    double maxPoseS = 10.0;            ///< a held pose keeps averaging up to this long, s
    bool freePoses = false;            ///< accept orientations far from every axis as "pose N" (full model)
    bool unquantisedMean = false;      ///< full model: the mean freed of the quantiser's bias
    double gravityG = 1.0;             ///< local gravity, g (the unit of stdMg)
    double keptStreamS = 600.0;        ///< a 6-axis pointer: this much of the stream is kept for the turns between poses, s
};

/// Why a pose was not taken.
enum class PoseRefusal {
    Moving,        ///< the pointer was not still (standard deviation over the limit)
    Drifting,      ///< still in the short term, but the orientation wandered during the hold
    Duplicate,     ///< this orientation was captured already
    NotNearAxis,   ///< six-position model: no axis is along gravity
};

/// Something the wizard tells the user about.
struct PoseEvent {
    enum class Kind { Captured, Finalised, Refused };
    Kind kind = Kind::Captured;
    std::string label;                 ///< the pose ("x+", "pose 7"), or the nearest axis when refused
    PoseRefusal refusal = PoseRefusal::Moving;
    double valueMg = 0.0;              ///< Moving: the standard deviation, mg
    double valueDeg = 0.0;             ///< Drifting: the wander; NotNearAxis: the angle to the axis, deg
};

/// What the sensor is doing now, for the live display.
struct PoseCaptureStatus {
    bool haveData = false;
    dsp::Vec3 meanG = dsp::Vec3::Zero();   ///< mean raw reading over the window
    double magnitudeG = 0.0;
    double windowStdMg = 0.0;              ///< largest per-axis standard deviation over the window
    bool still = false;
    std::string nearestAxis;               ///< "x+" … of the mean reading
    double axisAngleDeg = 0.0;             ///< angle between the mean reading and that axis
    double holdProgress = 0.0;             ///< 0 … 1 of the hold time, while holding a new pose
    std::string holdingLabel;              ///< the pose being held or refined, if any
};

/// Recognises and captures still poses from a stream of raw samples.
class PoseCapture final {
public:
    explicit PoseCapture(const PoseCaptureSettings& settings = {});

    /// Feeds raw (uncalibrated) samples in time order.
    void push(std::span<const dsp::Sample> samples);
    /// Ends the hold in progress (end of data): a pose being refined is finalised.
    void finish();

    /// Events since the last call.
    [[nodiscard]] std::vector<PoseEvent> takeEvents();
    [[nodiscard]] const PoseCaptureStatus& status() const { return m_status; }
    /// Poses captured so far, in capture order (a held pose's mean is still improving).
    [[nodiscard]] const std::vector<dsp::CalibrationPose>& poses() const { return m_poses; }
    [[nodiscard]] bool hasPose(const std::string& label) const;
    /// True while the pose just captured is still held and averaging.
    [[nodiscard]] bool refining() const { return m_run.capturedIndex.has_value(); }
    /// A 6-axis pointer's gyro bias: the mean gyro reading over the captured poses' samples
    /// (dsp::gyroBiasFromStillPoses, as `accelnav-cli calibrate` takes it); nothing when a
    /// sample has no gyro or no pose is captured.
    [[nodiscard]] std::optional<dsp::GyroBiasEstimate> gyroBias() const;
    /// A 6-axis pointer's stream, turns and holds alike (its last keptStreamS), for what the
    /// turns between its still poses give (dsp::addGyroAlignment, as `accelnav-cli calibrate`
    /// has it). Empty without a gyro.
    [[nodiscard]] std::span<const dsp::Sample> gyroStream() const { return m_stream; }
    /// Forgets one pose so it can be taken again.
    void removePose(const std::string& label);
    void reset();

    void setSettings(const PoseCaptureSettings& settings);
    [[nodiscard]] const PoseCaptureSettings& settings() const { return m_settings; }

private:
    struct Run {
        bool active = false;
        dsp::Vec3 referenceG = dsp::Vec3::Zero();   ///< window mean when the run began
        std::vector<dsp::Sample> samples;
        std::string label;
        double axisAngleDeg = 0.0;
        bool decided = false;                        ///< captured or refused already
        std::optional<std::size_t> capturedIndex;    ///< index into m_poses while refining
        double lastSummaryS = 0.0;
    };
    struct Episode {
        std::string label;
        double startS = 0.0;
        double unsteadyStdSumMg = 0.0;   ///< window standard deviations while not still
        int unsteadyWindows = 0;
        double worstDriftDeg = 0.0;
        bool drifted = false;
        bool reported = false;
    };

    void update(const dsp::Sample& sample);
    void keepInStream(const dsp::Sample& sample);
    void endRun(bool finalise);
    void decide(double nowS);
    void summariseRun(bool trimEnd);
    void watchEpisode(double nowS, double runS);
    [[nodiscard]] std::string labelFor(const dsp::Vec3& meanG, double& angleDeg) const;
    /// Full model: every pose's mean freed of the quantiser's bias with one noise σ
    /// shared by all poses (a window on two levels cannot tell its mean from σ alone).
    void unquantiseMeans();

    PoseCaptureSettings m_settings;
    std::deque<dsp::Sample> m_window;
    PoseCaptureStatus m_status;
    Run m_run;
    Episode m_episode;
    std::vector<dsp::CalibrationPose> m_poses;
    std::vector<std::vector<dsp::Sample>> m_poseSamples;   ///< the samples behind each pose (its mean's window)
    std::vector<dsp::Sample> m_stream;   ///< a 6-axis pointer's samples, turns and holds alike (gyroStream)
    std::vector<PoseEvent> m_events;
    int m_freePoseCount = 0;
    double m_smallestStep = 0.0;   ///< smallest change seen between readings, raw units
};

} // namespace accelnav::ui
