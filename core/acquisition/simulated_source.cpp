#include "acquisition/simulated_source.h"

#include <algorithm>
#include <string>

namespace accelnav::acquisition {

SimulatedSource::Settings SimulatedSource::settingsFrom(const SourceConfig& config)
{
    Settings s;
    s.simulator.seed = config.simulatorSeed;
    s.simulator.strokes = std::max(0, config.simulatorStrokes);
    if (config.sampleRateHz > 0.0)
        s.simulator.sampleRateHz = config.sampleRateHz;
    s.pacing.realTime = config.simulatorRealTime;
    return s;
}

SimulatedSource::SimulatedSource(const Settings& settings, QObject* parent)
    : PacedSource(settings.pacing, parent)
    , m_settings(settings)
{
}

SimulatedSource::~SimulatedSource() = default;

io::SessionMetadata SimulatedSource::sessionMetadata() const
{
    io::SessionMetadata m;
    m.formatVersion = io::kSessionFormatVersion;
    m.sampleRateHz = m_settings.simulator.sampleRateHz;
    m.device = "accelnav simulated pointer";
    if (m_settings.simulator.rangeG > 0.0)
        m.rangeG = m_settings.simulator.rangeG;
    m.set("simulator_seed", std::to_string(m_settings.simulator.seed));
    return m;
}

void SimulatedSource::start()
{
    m_counters = {};
    m_simulator.emplace(m_settings.simulator);
    emit stateChanged(LinkHealth::State::Connected,
                      QStringLiteral("simulated pointer (seed %1)").arg(m_settings.simulator.seed));
    startPacing();
}

void SimulatedSource::stop()
{
    stopPacing();
}

bool SimulatedSource::produce(dsp::Sample& out)
{
    return m_simulator && m_simulator->next(out);
}

void SimulatedSource::producedAll()
{
    emit stateChanged(LinkHealth::State::Finished,
                      QStringLiteral("simulated pointer: %1 strokes done").arg(m_settings.simulator.strokes));
}

} // namespace accelnav::acquisition
