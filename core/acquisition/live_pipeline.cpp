#include "acquisition/live_pipeline.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace accelnav::acquisition {

namespace {

std::vector<LiveStroke> fromImu(std::vector<dsp::inertial::ImuStroke>&& done)
{
    std::vector<LiveStroke> out;
    out.reserve(done.size());
    for (dsp::inertial::ImuStroke& s : done)
        out.emplace_back(std::move(s.stroke), s.chained);
    return out;
}

std::vector<LiveStroke> fromAccelerometer(std::optional<dsp::StrokeResult>&& done)
{
    std::vector<LiveStroke> out;
    if (done)
        out.emplace_back(std::move(*done));
    return out;
}

} // namespace

LivePipeline::LivePipeline(const dsp::PipelineSettings& settings, const dsp::Calibration& calibration,
                           const SourceTraits& traits)
    : m_settings(settings)
    , m_calibration(calibration)
    , m_traits(traits)
{
}

dsp::inertial::ImuPipeline::Settings LivePipeline::imuSettings(const SourceTraits& traits)
{
    // The same settings as `process` (core/cli/process_command.cpp), so a replay gives its strokes;
    // the smoother runs at each stroke's end, when the rest after it has come.
    dsp::inertial::ImuPipeline::Settings s;
    s.gyroRangeDps = traits.gyroRangeDps;
    s.accelRangeG = traits.accelRangeG;
    if (!traits.levelGround)
        s.footFloorSlope = 0.0;
    s.keepTrajectory = true;
    return s;
}

void LivePipeline::choose(const dsp::Sample& first)
{
    // docs/architecture.md §3: a gyro runs the imu preset unless the thesis preset was chosen.
    if (first.hasGyro && m_settings.preset != dsp::Preset::Thesis) {
        auto& imu = m_pipeline.emplace<dsp::inertial::ImuPipeline>(imuSettings(m_traits), m_calibration, m_traits.hasButton);
        for (const double tS : m_referencesBeforeChoice)
            imu.setReference(tS);
    } else {
        m_pipeline.emplace<dsp::StrokePipeline>(m_settings, m_calibration);
    }
    std::vector<double>().swap(m_referencesBeforeChoice);
}

LivePipeline::Kind LivePipeline::kind() const
{
    if (std::holds_alternative<dsp::StrokePipeline>(m_pipeline))
        return Kind::Accelerometer;
    if (std::holds_alternative<dsp::inertial::ImuPipeline>(m_pipeline))
        return Kind::Imu;
    return Kind::Undecided;
}

std::vector<LiveStroke> LivePipeline::push(const dsp::Sample& raw)
{
    if (std::holds_alternative<std::monostate>(m_pipeline))
        choose(raw);
    if (auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline)) {
        std::optional<dsp::StrokeResult> done = strokes->push(raw);
        m_lastCalibratedG = strokes->lastCalibrated().accelG;
        return fromAccelerometer(std::move(done));
    }
    auto& imu = std::get<dsp::inertial::ImuPipeline>(m_pipeline);
    m_lastCalibratedG = m_calibration.apply(raw.accelG);
    return fromImu(imu.push(raw));
}

std::vector<LiveStroke> LivePipeline::finish()
{
    if (auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline))
        return fromAccelerometer(strokes->finish());
    if (auto* imu = std::get_if<dsp::inertial::ImuPipeline>(&m_pipeline))
        return fromImu(imu->finish());
    return {};
}

void LivePipeline::setReference(double tS)
{
    if (auto* imu = std::get_if<dsp::inertial::ImuPipeline>(&m_pipeline))
        imu->setReference(tS);
    else if (std::holds_alternative<std::monostate>(m_pipeline))
        m_referencesBeforeChoice.push_back(tS);
}

bool LivePipeline::inStroke() const
{
    if (const auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline))
        return strokes->inStroke();
    if (const auto* imu = std::get_if<dsp::inertial::ImuPipeline>(&m_pipeline))
        return imu->inStroke();
    return false;
}

std::size_t LivePipeline::pressesTooShort() const
{
    const auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline);
    return strokes ? strokes->diagnostics().pressesTooShort : 0;
}

bool LivePipeline::awaitingRestAfter() const
{
    const auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline);
    return strokes && strokes->awaitingRestAfter();
}

std::optional<dsp::StrokeResult> LivePipeline::provisional()
{
    auto* strokes = std::get_if<dsp::StrokePipeline>(&m_pipeline);
    if (!strokes || !(strokes->inStroke() || strokes->awaitingRestAfter()))
        return std::nullopt;
    return strokes->provisional();
}

std::optional<FilterPose> LivePipeline::filterPose() const
{
    const auto* imu = std::get_if<dsp::inertial::ImuPipeline>(&m_pipeline);
    if (!imu || !imu->diagnostics().aligned)
        return std::nullopt;
    const dsp::inertial::ErrorStateFilter& filter = imu->filter();
    const dsp::Vec3 leverM = imu->tipOffsetBodyM();
    FilterPose pose;
    pose.streamTimeS = filter.lastReading().tS;
    pose.tipPositionM = filter.tipPositionM(leverM);
    const dsp::Mat3 covariance = filter.tipPositionCovariance(leverM);
    pose.tipPositionSigmaM = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    const double distanceM = pose.tipPositionM.norm();
    pose.distanceSigmaM = distanceM > 1e-9
        ? std::sqrt(std::max(0.0, pose.tipPositionM.dot(covariance * pose.tipPositionM)) / (distanceM * distanceM))
        : std::sqrt(std::max(0.0, covariance.diagonal().maxCoeff()));
    pose.qBodyToNav = filter.state().qBodyToNav;
    pose.inStroke = imu->inStroke();
    // The filter estimates what is left after the calibration's bias; the user reads the whole.
    constexpr double kDegPerRad = 180.0 / std::numbers::pi;
    pose.gyroBiasDps = m_calibration.gyroBiasDps.value_or(dsp::Vec3::Zero()) + filter.state().gyroBiasRadps * kDegPerRad;
    const auto biasIndex = dsp::inertial::error_index::kGyroBias;
    pose.gyroBiasSigmaDps =
        filter.covariance().block<3, 3>(biasIndex, biasIndex).diagonal().cwiseMax(0.0).cwiseSqrt() * kDegPerRad;
    return pose;
}

} // namespace accelnav::acquisition
