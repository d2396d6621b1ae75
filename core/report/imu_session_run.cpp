#include "report/imu_session_run.h"

namespace accelnav::report {

dsp::inertial::ImuPipeline::Settings imuSettingsFor(const io::SessionMetadata& metadata, bool keepTrajectory)
{
    dsp::inertial::ImuPipeline::Settings settings;
    settings.gyroRangeDps = metadata.gyroRangeDps.value_or(0.0);
    settings.accelRangeG = metadata.rangeG.value_or(0.0);
    if (!metadata.groundIsLevel())
        settings.footFloorSlope = 0.0;
    settings.keepTrajectory = keepTrajectory;
    return settings;
}

ImuSessionRun::ImuSessionRun(const dsp::inertial::ImuPipeline::Settings& settings, const dsp::Calibration& calibration,
                             bool hasButton)
    : m_pipeline(settings, calibration, hasButton)
{
}

void ImuSessionRun::push(const dsp::Sample& sample, const std::vector<double>& referenceTimesS)
{
    // docs/pipeline.md §14.1: a "# reference:" line re-origins the frame at the next rest.
    for (; m_referencesSeen < referenceTimesS.size(); ++m_referencesSeen)
        m_pipeline.setReference(referenceTimesS[m_referencesSeen]);
    keep(m_pipeline.push(sample));
}

void ImuSessionRun::finish()
{
    keep(m_pipeline.finish());
}

void ImuSessionRun::keep(std::vector<dsp::inertial::ImuStroke>&& done)
{
    for (dsp::inertial::ImuStroke& s : done) {
        m_strokes.push_back(std::move(s.stroke));
        m_chained.push_back(s.chained);
    }
}

std::vector<std::string> ImuSessionRun::warnings() const
{
    std::vector<std::string> out;
    const dsp::inertial::ImuPipeline::Diagnostics& d = m_pipeline.diagnostics();
    if (!d.aligned)
        out.emplace_back("the pointer never rested long enough to level the filter: no strokes");
    if (d.samplesBeforeAlignment > 0)
        out.push_back(std::to_string(d.samplesBeforeAlignment)
                      + (d.samplesBeforeAlignment == 1 ? " sample before the first rest was" : " samples before the first rest were")
                      + " not used");
    if (d.unreportedMotions > 0)
        out.push_back(std::to_string(d.unreportedMotions)
                      + (d.unreportedMotions == 1 ? " motion too short to report was" : " motions too short to report were")
                      + " integrated into the position");
    return out;
}

} // namespace accelnav::report
