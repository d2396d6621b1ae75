#include "acquisition/drop_counter.h"

#include <cmath>

namespace accelnav::acquisition {

DropCounter::DropCounter(double sampleRateHz)
    : m_sampleRateHz(sampleRateHz > 0.0 ? sampleRateHz : 120.0)
{
}

void DropCounter::reset()
{
    m_seen = {};
}

std::uint64_t DropCounter::update(const dsp::Sample& sample)
{
    const std::size_t board = sample.sensor & 0x0Fu;
    std::uint64_t missing = 0;
    if (m_seen[board]) {
        const double steps = (sample.tS - m_lastTimeS[board]) * m_sampleRateHz;
        if (steps > 1.5)
            missing = static_cast<std::uint64_t>(std::llround(steps)) - 1;
    }
    m_seen[board] = true;
    m_lastTimeS[board] = sample.tS;
    return missing;
}

} // namespace accelnav::acquisition
