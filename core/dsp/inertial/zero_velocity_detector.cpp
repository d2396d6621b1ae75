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
    m_recent.clear();
    m_lastRestS.reset();
    m_stillInARow = 0;
    m_judged = 0;
}

void ZeroVelocityDetector::RecentStatistics::add(double tS, double statistic, double windowS)
{
    while (!m_window.empty() && m_window.front().tS < tS - windowS) {
        --m_counts[static_cast<std::size_t>(binOf(m_window.front().statistic))];
        if (m_minima.front().index == m_window.front().index)
            m_minima.pop_front();
        m_window.pop_front();
    }
    const Entry entry{m_added++, tS, statistic};
    m_window.push_back(entry);
    ++m_counts[static_cast<std::size_t>(binOf(statistic))];
    while (!m_minima.empty() && m_minima.back().statistic >= statistic)
        m_minima.pop_back();
    m_minima.push_back(entry);
}

void ZeroVelocityDetector::RecentStatistics::clear()
{
    m_window.clear();
    m_minima.clear();
    m_counts.fill(0);
    m_added = 0;
}

int ZeroVelocityDetector::RecentStatistics::binOf(double statistic)
{
    if (!(statistic > 1.0))   // also NaN, from readings too large to square
        return 0;
    const double bin = std::floor(std::log10(statistic) * kBinsPerDecade);
    return bin < kBins - 1 ? static_cast<int>(bin) : kBins - 1;   // also infinite
}

double ZeroVelocityDetector::RecentStatistics::median() const
{
    const std::size_t half = m_window.size() / 2;
    std::size_t below = 0;
    for (int b = 0; b < kBins; ++b) {
        below += static_cast<std::size_t>(m_counts[static_cast<std::size_t>(b)]);
        if (below > half)
            return std::pow(10.0, (b + 0.5) / kBinsPerDecade);
    }
    return std::pow(10.0, static_cast<double>(kBins) / kBinsPerDecade);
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
    verdict.threshold = m_settings.threshold;
    verdict.still = verdict.statistic < m_settings.threshold;
    return verdict;
}

ZeroVelocityDetector::Verdict ZeroVelocityDetector::withGaitThreshold(Verdict verdict)
{
    if (!m_judging || m_settings.adaptiveFactor <= 0.0)
        return verdict;
    const double tS = verdict.reading.tS;
    m_recent.add(tS, verdict.statistic, m_settings.adaptiveWindowS);
    // A runner's stance dips under the walking γ for a few readings: that is the gait's stance
    // to find, not a walking rest that holds the gait's γ back for the next strides.
    m_stillInARow = verdict.still ? m_stillInARow + 1 : 0;
    if (m_stillInARow >= m_settings.windowSamples)
        m_lastRestS = tS;
    // A session that starts in motion has no stance to follow yet; a gait whose stances the
    // fixed γ finds keeps them as they are.
    if (verdict.still || !m_lastRestS || tS - *m_lastRestS < m_settings.adaptiveWindowS)
        return verdict;
    const double gait = std::min({m_settings.adaptiveFactor * m_recent.minimum(),
                                  m_recent.median() / m_settings.adaptiveContrast, m_settings.maxThreshold});
    verdict.threshold = std::max(m_settings.threshold, gait);
    verdict.still = verdict.statistic < verdict.threshold;
    return verdict;
}

std::optional<ZeroVelocityDetector::Verdict> ZeroVelocityDetector::push(const ImuReading& reading)
{
    const auto width = static_cast<std::size_t>(m_settings.windowSamples);
    const std::size_t half = width / 2;
    m_window.push_back(reading);
    // The first readings are judged on the part of the window that exists.
    if (m_judged < half && m_window.size() >= m_judged + half + 1) {
        const Verdict v = withGaitThreshold(judge(m_judged, 0, m_window.size()));
        ++m_judged;
        return v;
    }
    if (m_window.size() < width)
        return std::nullopt;
    const Verdict v = withGaitThreshold(judge(half, 0, width));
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
        out.push_back(withGaitThreshold(judge(centre, begin, m_window.size())));
    }
    reset();
    return out;
}

} // namespace accelnav::dsp::inertial
