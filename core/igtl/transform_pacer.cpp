#include "igtl/transform_pacer.h"

namespace accelnav::openigtlink {

bool TransformPacer::poseUpdated()
{
    if (!m_slotUsed) {
        m_slotUsed = true;
        return true;
    }
    m_pending = true;
    return false;
}

void TransformPacer::sentOutOfBand()
{
    m_slotUsed = true;
    m_pending = false;
}

bool TransformPacer::slotEnded()
{
    // A pose that waited opens the new slot; an empty slot closes with a repeat of the latest.
    const bool send = m_pending || !m_slotUsed;
    m_slotUsed = m_pending;
    m_pending = false;
    return send;
}

void TransformPacer::reset()
{
    m_slotUsed = false;
    m_pending = false;
}

} // namespace accelnav::openigtlink
