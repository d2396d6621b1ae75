#include "igtl/transform_pacer.h"

#include <algorithm>
#include <cmath>

namespace accelnav::openigtlink {

TransformPacer::TransformPacer(double rateHz)
    : m_periodNs(std::max<std::int64_t>(1, std::llround(1e9 / std::clamp(rateHz, 1e-3, 1e6))))
{
}

void TransformPacer::reset(std::int64_t nowNs)
{
    m_credit = kCapacity;
    m_creditAtNs = nowNs;
    m_lastSendNs = nowNs;
    m_lastUpdateNs = nowNs;
    m_pending = false;
}

void TransformPacer::refill(std::int64_t nowNs)
{
    if (nowNs > m_creditAtNs)
        m_credit = std::min(kCapacity, m_credit + kRefillMargin * static_cast<double>(nowNs - m_creditAtNs)
                                                      / static_cast<double>(m_periodNs));
    m_creditAtNs = std::max(m_creditAtNs, nowNs);
}

void TransformPacer::spend(std::int64_t nowNs)
{
    m_credit -= 1.0;
    m_lastSendNs = nowNs;
    m_pending = false;
}

bool TransformPacer::poseUpdated(std::int64_t nowNs)
{
    m_lastUpdateNs = nowNs;
    refill(nowNs);
    if (m_credit >= 1.0) {
        spend(nowNs);
        return true;
    }
    m_pending = true;
    return false;
}

void TransformPacer::sentOutOfBand(std::int64_t nowNs)
{
    // Taking credit here would leave every later frame waiting for it, for good, when the
    // frames come at the rate; one extra message per stroke is the price instead.
    m_lastSendNs = nowNs;
    m_pending = false;
}

std::int64_t TransformPacer::nextWakeNs() const
{
    const auto creditAt = [this](double needed) {
        const double missing = std::max(0.0, needed - m_credit);
        return m_creditAtNs + static_cast<std::int64_t>(std::ceil(missing * static_cast<double>(m_periodNs) / kRefillMargin));
    };
    if (m_pending)
        return creditAt(1.0);
    return std::max({m_lastSendNs + m_periodNs, stallAtNs(), creditAt(kCapacity)});
}

std::int64_t TransformPacer::stallAtNs() const
{
    return m_lastUpdateNs + static_cast<std::int64_t>(std::ceil(kStallPeriods * static_cast<double>(m_periodNs)));
}

bool TransformPacer::wake(std::int64_t nowNs)
{
    refill(nowNs);
    const bool repeatDue = !m_pending && nowNs - m_lastSendNs >= m_periodNs && nowNs >= stallAtNs() && m_credit >= kCapacity;
    if ((m_pending && m_credit >= 1.0) || repeatDue) {
        spend(nowNs);
        return true;
    }
    return false;
}

} // namespace accelnav::openigtlink
