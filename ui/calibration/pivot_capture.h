#pragma once

// The wizard's pivot step on live raw samples (docs/pipeline.md §15): the tip rests in a
// divot while the hand swings the pointer about it. PivotCapture keeps the recording for
// dsp::fitPivotCalibration, integrates the attitude from the gyro for the live picture of
// the directions covered, and tells when a sweep has ended (the pointer still again after
// turning), which is when the wizard fits the tip. Plain C++: tests feed it recordings.

#include "dsp/calibration.h"
#include "dsp/inertial/pivot_calibration.h"
#include "dsp/types.h"

#include <Eigen/Geometry>

#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace accelnav::ui {

/// How the pivot step records and when it judges a sweep to be over.
struct PivotCaptureSettings {
    double maxRecordingS = 90.0;   ///< samples past this long are not kept (the fit needs 10–20 s), s
    double levelS = 0.25;          ///< the attitude starts level from the mean force over this, s
    double pointSpacingS = 0.02;   ///< one direction of the picture per this much time, s
    double settleS = 1.0;          ///< still this long after turning: the sweep is over, s
    dsp::PivotCalibrationSettings fit;   ///< its restGyroDps also tells turning from still here
};

/// Records a pivot and follows the pointer's axis for the picture.
class PivotCapture final {
public:
    explicit PivotCapture(const PivotCaptureSettings& settings = {});

    /// The calibration applied to the picture's attitude and to the fit (accelerometer, gyro bias).
    void setCalibration(const dsp::Calibration& calibration);
    [[nodiscard]] const dsp::Calibration& calibration() const { return m_calibration; }
    /// Feeds raw samples in time order; time running backwards starts a new recording.
    void push(std::span<const dsp::Sample> samples);
    /// Forgets the recording (a new pivot begins).
    void reset();
    /// Recordings begun so far (reset, or the source's time running backwards): a result of an earlier one is stale.
    [[nodiscard]] int recordingNumber() const { return m_recordingNumber; }

    [[nodiscard]] const std::vector<dsp::Sample>& recording() const { return m_recording; }
    [[nodiscard]] bool full() const { return m_full; }
    /// The pointer's axis (body z, the tip is along −z) in the levelled frame (z up), one per pointSpacingS.
    [[nodiscard]] const std::vector<dsp::Vec3>& axisDirections() const { return m_axisDirections; }
    /// Time spent turning so far, s.
    [[nodiscard]] double turningS() const { return m_turningS; }
    /// Largest angle of the axis from its direction at the start, deg.
    [[nodiscard]] double largestLeanDeg() const { return m_largestLeanDeg; }
    /// Turned for the fit's minimum time and still for settleS since: a sweep is ready to fit.
    [[nodiscard]] bool sweepEnded() const;
    /// The last sweep that ended, as the recording stood at that moment: latched as the samples
    /// go by, so a block of many seconds (a fast replay) cannot carry a sweep's end past unseen.
    struct EndedSweep {
        std::size_t samples = 0;    ///< recording length when it ended
        double lastTurningS = 0.0;  ///< its last turning sample, s (a new sweep changes it)
    };
    [[nodiscard]] const std::optional<EndedSweep>& endedSweep() const { return m_endedSweep; }
    /// Time of the last turning sample (a new sweep changes it), s.
    [[nodiscard]] double lastTurningS() const { return m_lastTurningS; }

    /// The tip offset fitted to the recording (its first `samples`, all by default) with the calibration.
    [[nodiscard]] dsp::PivotCalibrationResult fit(std::size_t samples = std::numeric_limits<std::size_t>::max()) const;

private:
    void follow(const dsp::Sample& sample);
    void level();

    PivotCaptureSettings m_settings;
    dsp::Calibration m_calibration;
    std::vector<dsp::Sample> m_recording;
    std::vector<dsp::Vec3> m_axisDirections;
    Eigen::Quaterniond m_qBodyToNav = Eigen::Quaterniond::Identity();
    bool m_levelled = false;
    bool m_full = false;
    dsp::Vec3 m_previousRateDps = dsp::Vec3::Zero();
    double m_lastPointS = 0.0;
    double m_turningS = 0.0;
    double m_lastTurningS = -1.0;
    double m_largestLeanDeg = 0.0;
    int m_recordingNumber = 0;
    std::optional<EndedSweep> m_endedSweep;
};

} // namespace accelnav::ui
