#include "igtl/transform_pacer.h"

#include <algorithm>
#include <cmath>

namespace accelnav::openigtlink {

namespace {

using std::chrono::nanoseconds;
using Fraction = std::chrono::duration<double, std::nano>;

/// Whole nanoseconds at or after a fractional duration (a wake-up early finds no credit yet).
[[nodiscard]] nanoseconds ceilNs(Fraction d)
{
    return std::chrono::ceil<nanoseconds>(d);
}

} // namespace

TransformPacer::TransformPacer(double rateHz)
    : m_period(std::max<nanoseconds::rep>(
          1, std::llround((Fraction(std::chrono::seconds{1}) / std::clamp(rateHz, 1e-3, 1e6)).count())))
{
}

void TransformPacer::reset(Time now)
{
    m_credit = kCapacity;
    m_creditAt = now;
    m_lastSend = now;
    m_lastUpdate = now;
    m_pending = false;
}

void TransformPacer::refill(Time now)
{
    if (now > m_creditAt)
        m_credit = std::min(kCapacity, m_credit + kRefillMargin * Fraction(now - m_creditAt) / m_period);
    m_creditAt = std::max(m_creditAt, now);
}

void TransformPacer::spend(Time now)
{
    m_credit -= 1.0;
    m_lastSend = now;
    m_pending = false;
}

bool TransformPacer::poseUpdated(Time now)
{
    m_lastUpdate = now;
    refill(now);
    if (m_credit >= 1.0) {
        spend(now);
        return true;
    }
    m_pending = true;
    return false;
}

void TransformPacer::sentOutOfBand(Time now)
{
    // Taking credit here would leave every later frame waiting for it, for good, when the
    // frames come at the rate; one extra message per stroke is the price instead.
    m_lastSend = now;
    m_pending = false;
}

TransformPacer::Time TransformPacer::nextWake() const
{
    const auto creditAt = [this](double needed) {
        const double missing = std::max(0.0, needed - m_credit);
        return m_creditAt + ceilNs(missing * Fraction(m_period) / kRefillMargin);
    };
    if (m_pending)
        return creditAt(1.0);
    return std::max({m_lastSend + m_period, stallAt(), creditAt(kCapacity)});
}

TransformPacer::Time TransformPacer::stallAt() const
{
    return m_lastUpdate + ceilNs(kStallPeriods * Fraction(m_period));
}

bool TransformPacer::wake(Time now)
{
    refill(now);
    const bool repeatDue = !m_pending && now - m_lastSend >= m_period && now >= stallAt() && m_credit >= kCapacity;
    if ((m_pending && m_credit >= 1.0) || repeatDue) {
        spend(now);
        return true;
    }
    return false;
}

} // namespace accelnav::openigtlink
