#include "dsp/inertial/zero_velocity_detector.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp::inertial {

ZeroVelocityDetector::ZeroVelocityDetector() : ZeroVelocityDetector(Settings{}) {}

ZeroVelocityDetector::ZeroVelocityDetector(const Settings& settings) : m_settings(settings)
{
    m_settings.windowSamples = std::max(1, m_settings.windowSamples | 1);
}

void ZeroVelocityDetector::reset()
{
    m_window.clear();
    m_judged = 0;
}

ZeroVelocityDetector::Verdict ZeroVelocityDetector::judge(std::size_t centre, std::size_t begin, std::size_t end) const
{
    Verdict verdict;
    verdict.reading = m_window[centre];
    if (!m_judging)
        return verdict;
    Vec3 meanForce = Vec3::Zero();
    for (std::size_t j = begin; j < end; ++j)
        meanForce += m_window[j].specificForceMs2;
    const double norm = meanForce.norm();
    const Vec3 gravityDirection = norm > 0.0 ? Vec3(meanForce / norm) : Vec3::UnitZ();
    const double accelVariance = m_settings.accelSigmaMs2 * m_settings.accelSigmaMs2;
    const double gyroSigmaRadps = m_settings.gyroSigmaDps * M_PI / 180.0;
    const double gyroVariance = gyroSigmaRadps * gyroSigmaRadps;
    double accelSum = 0.0;
    double rateSum = 0.0;
    for (std::size_t j = begin; j < end; ++j) {
        accelSum += (m_window[j].specificForceMs2 - m_settings.gravityMs2 * gravityDirection).squaredNorm();
        rateSum += m_window[j].angularRateRadps.squaredNorm();
    }
    const auto count = static_cast<double>(end - begin);
    verdict.statistic = (accelSum / accelVariance + rateSum / gyroVariance) / count;
    verdict.still = verdict.statistic < m_settings.threshold;
    return verdict;
}

std::optional<ZeroVelocityDetector::Verdict> ZeroVelocityDetector::push(const ImuReading& reading)
{
    const auto width = static_cast<std::size_t>(m_settings.windowSamples);
    const std::size_t half = width / 2;
    m_window.push_back(reading);
    // The first readings are judged on the part of the window that exists.
    if (m_judged < half && m_window.size() >= m_judged + half + 1) {
        const Verdict v = judge(m_judged, 0, m_window.size());
        ++m_judged;
        return v;
    }
    if (m_window.size() < width)
        return std::nullopt;
    const Verdict v = judge(half, 0, width);
    m_window.pop_front();
    m_judged = half;
    return v;
}

std::vector<ZeroVelocityDetector::Verdict> ZeroVelocityDetector::finish()
{
    std::vector<Verdict> out;
    const std::size_t half = static_cast<std::size_t>(m_settings.windowSamples) / 2;
    for (std::size_t centre = m_judged; centre < m_window.size(); ++centre) {
        const std::size_t begin = centre > half ? centre - half : 0;
        out.push_back(judge(centre, begin, m_window.size()));
    }
    reset();
    return out;
}

} // namespace accelnav::dsp::inertial
