#include "ui/calibration/pivot_capture.h"

#include "dsp/inertial/strapdown.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

} // namespace

PivotCapture::PivotCapture(const PivotCaptureSettings& settings)
    : m_settings(settings)
{
}

void PivotCapture::setCalibration(const dsp::Calibration& calibration)
{
    m_calibration = calibration;
    reset();
}

void PivotCapture::reset()
{
    m_recording.clear();
    m_axisDirections.clear();
    m_qBodyToNav = Eigen::Quaterniond::Identity();
    m_levelled = false;
    m_full = false;
    m_previousRateDps = dsp::Vec3::Zero();
    m_lastPointS = 0.0;
    m_turningS = 0.0;
    m_lastTurningS = -1.0;
    m_largestLeanDeg = 0.0;
    ++m_recordingNumber;
    m_endedSweep.reset();
}

void PivotCapture::push(std::span<const dsp::Sample> samples)
{
    for (const dsp::Sample& s : samples) {
        // A source that restarted (the simulated pointer set to pivot, a replay) begins anew.
        if (!m_recording.empty() && s.tS < m_recording.back().tS)
            reset();
        if (!m_recording.empty() && s.tS - m_recording.front().tS > m_settings.maxRecordingS) {
            m_full = true;
            continue;
        }
        m_recording.push_back(s);
        follow(s);
    }
}

void PivotCapture::level()
{
    // The pointer is taken to be at rest over the first levelS: gravity gives roll and pitch.
    dsp::Vec3 meanG = dsp::Vec3::Zero();
    for (const dsp::Sample& s : m_recording)
        meanG += m_calibration.apply(s.accelG);
    meanG /= static_cast<double>(m_recording.size());
    m_qBodyToNav = dsp::inertial::levelledAttitude(meanG);
    m_levelled = true;
    m_lastPointS = m_recording.back().tS;
    m_axisDirections.push_back(m_qBodyToNav * dsp::Vec3::UnitZ());
}

void PivotCapture::follow(const dsp::Sample& sample)
{
    const dsp::Vec3 rateDps = sample.gyroDps - m_calibration.gyroBiasDps.value_or(dsp::Vec3::Zero());
    if (!m_levelled) {
        if (sample.tS - m_recording.front().tS >= m_settings.levelS)
            level();
        m_previousRateDps = rateDps;
        return;
    }
    const double dtS = sample.tS - m_recording[m_recording.size() - 2].tS;
    // The midpoint rule, as the pivot fit integrates (Solà 2017 eq. 224, zeroth order).
    const dsp::Vec3 turnRad = 0.5 * (rateDps + m_previousRateDps) * kDegToRad * dtS;
    m_qBodyToNav = (m_qBodyToNav * dsp::inertial::quaternionFromRotationVector(turnRad)).normalized();
    m_previousRateDps = rateDps;
    if (rateDps.norm() > m_settings.fit.restGyroDps) {   // as the fit counts its time turning
        m_turningS += dtS;
        m_lastTurningS = sample.tS;
    }
    if (sweepEnded() && (!m_endedSweep || m_endedSweep->lastTurningS != m_lastTurningS))
        m_endedSweep = EndedSweep{m_recording.size(), m_lastTurningS};
    if (sample.tS - m_lastPointS < m_settings.pointSpacingS)
        return;
    m_lastPointS = sample.tS;
    const dsp::Vec3 axis = m_qBodyToNav * dsp::Vec3::UnitZ();
    m_axisDirections.push_back(axis);
    const double cosine = std::clamp(axis.dot(m_axisDirections.front()), -1.0, 1.0);
    m_largestLeanDeg = std::max(m_largestLeanDeg, std::acos(cosine) * kRadToDeg);
}

bool PivotCapture::sweepEnded() const
{
    return !m_recording.empty() && m_lastTurningS >= 0.0 && m_turningS >= m_settings.fit.minMovingS
        && m_recording.back().tS - m_lastTurningS >= m_settings.settleS;
}

dsp::PivotCalibrationResult PivotCapture::fit(std::size_t samples) const
{
    const std::span<const dsp::Sample> all(m_recording);
    return dsp::fitPivotCalibration(all.first(std::min(samples, all.size())), m_calibration, m_settings.fit);
}

} // namespace accelnav::ui
