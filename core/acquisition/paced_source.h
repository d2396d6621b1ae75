#pragma once

// The shared pacing of the sources that generate their own samples (file replay, the
// simulated pointer): either at the rate of the samples' time stamps, against the steady
// clock, or as fast as possible in chunks that leave the event loop free between them,
// so a stop request is served at once either way.

#include "acquisition/sample_source.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class QTimer;

namespace accelnav::acquisition {

/// A source that produces samples on a timer, in real time or as fast as possible.
class PacedSource : public SampleSource {
    Q_OBJECT
public:
    struct Pacing {
        bool realTime = true;            ///< follow the time stamps; false: as fast as possible
        int tickMs = 10;                 ///< real time: period of the pacing timer, ms
        std::size_t chunkSamples = 512;  ///< as fast as possible: samples per event-loop turn
    };

    explicit PacedSource(const Pacing& pacing, QObject* parent = nullptr);
    ~PacedSource() override;

    [[nodiscard]] const Pacing& pacing() const { return m_pacing; }

protected:
    /// Begins producing (the stream must be ready); the first sample's time is the pacing origin.
    void startPacing();
    void stopPacing();
    /// The next sample; false at the end of the data.
    [[nodiscard]] virtual bool produce(dsp::Sample& out) = 0;
    /// Called once after produce() returned false and the last batch went out.
    virtual void producedAll() = 0;

private:
    void onTick();

    Pacing m_pacing;
    QTimer* m_timer = nullptr;
    std::vector<dsp::Sample> m_batch;
    dsp::Sample m_pending;
    bool m_havePending = false;
    bool m_originSet = false;
    double m_originS = 0.0;
    SteadyTime m_start;
    bool m_active = false;
};

} // namespace accelnav::acquisition
