#pragma once

// The worker's one seam between the per-sample loop and the estimator (docs/architecture.md §3):
// an accelerometer-only source runs StrokePipeline exactly as before; a source whose samples carry
// a gyro runs ImuPipeline (preset imu, docs/pipeline.md §14) unless the thesis preset was chosen.
// Which one is decided at the first sample pushed, from its hasGyro.

#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/inertial/imu_pipeline.h"
#include "dsp/pipeline_settings.h"
#include "dsp/stroke_pipeline.h"

#include <optional>
#include <variant>
#include <vector>

namespace accelnav::acquisition {

/// StrokePipeline or ImuPipeline behind one push/finish, chosen by the first sample.
class LivePipeline final {
public:
    /// What a source says about itself that the imu preset needs.
    struct SourceTraits {
        bool hasButton = true;        ///< strokes from the button; false: cut at the detector's rests
        double gyroRangeDps = 0.0;    ///< full scale, for gyro-saturated (0: unknown, not checked)
        double accelRangeG = 0.0;     ///< the accelerometer's, for saturation (0: unknown, not checked)
        bool levelGround = true;      ///< a foot's strides land on the floor they left (docs/formats.md §2.1 ground)
    };
    enum class Kind { Undecided, Accelerometer, Imu };

    LivePipeline(const dsp::PipelineSettings& settings, const dsp::Calibration& calibration, const SourceTraits& traits);

    /// Feeds one raw sample; the strokes it completed (usually none).
    [[nodiscard]] std::vector<LiveStroke> push(const dsp::Sample& raw);
    /// End of data: the stroke still open, if any.
    [[nodiscard]] std::vector<LiveStroke> finish();
    /// Preset imu: the tip, at rest at stream time tS, becomes the origin (docs/pipeline.md §14.1).
    /// The accelerometer-only chain is LiveNavigation's (PositionTracker): nothing to do here.
    void setReference(double tS);

    [[nodiscard]] Kind kind() const;
    /// Calibrated acceleration of the last sample pushed, g.
    [[nodiscard]] const dsp::Vec3& lastCalibratedG() const { return m_lastCalibratedG; }
    [[nodiscard]] bool inStroke() const;
    /// Accelerometer only: button presses too short to measure, no stroke made (finding press-too-short).
    [[nodiscard]] std::size_t pressesTooShort() const;
    /// Accelerometer only: released, waiting for the rest after it (the filter has no such state).
    [[nodiscard]] bool awaitingRestAfter() const;
    /// Accelerometer only: the stroke in progress estimated so far (imu: the filter pose says it).
    [[nodiscard]] std::optional<dsp::StrokeResult> provisional();
    /// Preset imu once levelled: where the filter has the tip now.
    [[nodiscard]] std::optional<FilterPose> filterPose() const;

    /// The imu preset's settings for a live source: process's, with the per-stroke path kept for the views.
    [[nodiscard]] static dsp::inertial::ImuPipeline::Settings imuSettings(const SourceTraits& traits);

private:
    void choose(const dsp::Sample& first);

    dsp::PipelineSettings m_settings;
    dsp::Calibration m_calibration;
    SourceTraits m_traits;
    std::variant<std::monostate, dsp::StrokePipeline, dsp::inertial::ImuPipeline> m_pipeline;
    dsp::Vec3 m_lastCalibratedG = dsp::Vec3::Zero();
    std::vector<double> m_referencesBeforeChoice;   ///< set before the first sample: for the imu preset once chosen
};

} // namespace accelnav::acquisition
