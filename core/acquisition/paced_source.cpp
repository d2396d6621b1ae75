#include "acquisition/paced_source.h"

#include <QTimer>

#include <algorithm>

namespace accelnav::acquisition {

PacedSource::PacedSource(const Pacing& pacing, QObject* parent)
    : SampleSource(parent)
    , m_pacing(pacing)
{
    m_pacing.tickMs = std::max(1, m_pacing.tickMs);
    m_pacing.chunkSamples = std::max<std::size_t>(1, m_pacing.chunkSamples);
}

PacedSource::~PacedSource() = default;

void PacedSource::startPacing()
{
    if (!m_timer) {
        m_timer = new QTimer(this);
        m_timer->setTimerType(Qt::PreciseTimer);
        connect(m_timer, &QTimer::timeout, this, &PacedSource::onTick);
    }
    m_batch.reserve(m_pacing.chunkSamples);
    m_havePending = false;
    m_originSet = false;
    m_start = SteadyClock::now();
    m_active = true;
    m_timer->start(m_pacing.realTime ? m_pacing.tickMs : 0);
}

void PacedSource::stopPacing()
{
    m_active = false;
    if (m_timer)
        m_timer->stop();
}

void PacedSource::onTick()
{
    if (!m_active)
        return;
    const SteadyTime now = SteadyClock::now();
    const double elapsedS = secondsOf(now - m_start);
    m_batch.clear();
    bool ended = false;
    // Bounded per turn in both modes: a real-time source that fell behind catches up over
    // a few turns instead of blocking the worker.
    while (m_batch.size() < m_pacing.chunkSamples) {
        if (!m_havePending) {
            if (!produce(m_pending)) {
                ended = true;
                break;
            }
            m_havePending = true;
            if (!m_originSet) {
                m_originSet = true;
                m_originS = m_pending.tS;
            }
        }
        if (m_pacing.realTime && m_pending.tS - m_originS > elapsedS)
            break;
        m_batch.push_back(m_pending);
        m_havePending = false;
    }
    if (!m_batch.empty()) {
        m_counters.samples += m_batch.size();
        emit samplesCaptured(m_batch, now);
    }
    if (ended && m_active) {
        stopPacing();
        producedAll();
    }
}

} // namespace accelnav::acquisition
