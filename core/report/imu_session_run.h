#pragma once

// Preset imu over one recorded session (docs/pipeline.md §14): the one loop through which
// `accelnav-cli process`, the experiment report and the session review turn a 6-axis
// session into its strokes, so the three give the same strokes of the same file.

#include "dsp/calibration.h"
#include "dsp/inertial/imu_pipeline.h"
#include "io/session_format.h"

#include <string>
#include <vector>

namespace accelnav::report {

/// The imu preset's settings for a session: its gyro range from the metadata (docs/pipeline.md §14).
[[nodiscard]] dsp::inertial::ImuPipeline::Settings imuSettingsFor(const io::SessionMetadata& metadata,
                                                                  bool keepTrajectory);

/// Streams a session's samples through preset imu and keeps its strokes and their places.
class ImuSessionRun final {
public:
    ImuSessionRun(const dsp::inertial::ImuPipeline::Settings& settings, const dsp::Calibration& calibration,
                  bool hasButton);

    /// Feeds one sample after the session's "# reference:" times read so far (docs/pipeline.md
    /// §14.1); times already passed on are not passed again. An empty list chains from the start.
    void push(const dsp::Sample& sample, const std::vector<double>& referenceTimesS);
    /// End of data: the stroke still open, if any.
    void finish();

    [[nodiscard]] std::vector<dsp::StrokeResult>& strokes() { return m_strokes; }
    [[nodiscard]] const std::vector<dsp::StrokeResult>& strokes() const { return m_strokes; }
    [[nodiscard]] const std::vector<dsp::ChainedStroke>& chained() const { return m_chained; }
    [[nodiscard]] const dsp::inertial::ImuPipeline::Diagnostics& diagnostics() const { return m_pipeline.diagnostics(); }
    /// What the run noticed, worded as accelnav-cli process words it.
    [[nodiscard]] std::vector<std::string> warnings() const;

private:
    void keep(std::vector<dsp::inertial::ImuStroke>&& done);

    dsp::inertial::ImuPipeline m_pipeline;
    std::vector<dsp::StrokeResult> m_strokes;
    std::vector<dsp::ChainedStroke> m_chained;
    std::size_t m_referencesSeen = 0;
};

} // namespace accelnav::report
