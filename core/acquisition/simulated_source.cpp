#include "acquisition/simulated_source.h"

#include "dsp/simulator_scenarios.h"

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
    s.poseHoldS = std::max(0.0, config.simulatorPoseHoldS);
    s.pacing.realTime = config.simulatorRealTime;
    return s;
}

dsp::Calibration SimulatedSource::factoryCalibration(const Settings& settings)
{
    // The device is the first thing the simulator draws from its seed, so a fresh
    // simulator has the same device as the one the source runs.
    const dsp::PointerSimulator simulator(settings.simulator);
    dsp::Calibration c = simulator.device().trueCalibration();
    c.device = deviceName();
    c.rangeG = settings.simulator.rangeG > 0.0 ? settings.simulator.rangeG : 2.0;
    c.resolutionMode = settings.simulator.countsPerG > 64.0 ? "16-bit" : "8-bit";
    return c;
}

std::optional<dsp::Calibration> SimulatedSource::factoryCalibrationFor(const SourceConfig& config,
                                                                      const dsp::Calibration& chosen)
{
    // A calibration the user chose always wins, and a real pointer never gets this one.
    if (config.kind != SourceConfig::Kind::Simulated || chosen.model != dsp::CalibrationModel::Identity)
        return std::nullopt;
    return factoryCalibration(settingsFrom(config));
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
    m.device = deviceName();
    if (m_settings.simulator.rangeG > 0.0)
        m.rangeG = m_settings.simulator.rangeG;
    m.set("simulator_seed", std::to_string(m_settings.simulator.seed));
    return m;
}

void SimulatedSource::start()
{
    m_counters = {};
    m_simulator.emplace(m_settings.simulator);
    m_poseSamples.clear();
    m_nextPoseSample = 0;
    m_poseRound = 0;
    m_poseRoundStartS = 0.0;
    // The UI translates these notes (ui/live/source_messages.cpp mirrors their wording).
    const QString note = m_settings.poseHoldS > 0.0 ? QStringLiteral("simulated pointer holding calibration poses (seed %1)")
                                                    : QStringLiteral("simulated pointer (seed %1)");
    emit stateChanged(LinkHealth::State::Connected, note.arg(m_settings.simulator.seed));
    startPacing();
}

void SimulatedSource::stop()
{
    stopPacing();
}

bool SimulatedSource::produce(dsp::Sample& out)
{
    if (m_settings.poseHoldS > 0.0)
        return producePose(out);
    return m_simulator && m_simulator->next(out);
}

bool SimulatedSource::producePose(dsp::Sample& out)
{
    if (!m_simulator)
        return false;
    if (m_nextPoseSample >= m_poseSamples.size())
        planPoseRound();
    if (m_poseSamples.empty())
        return false;
    out = m_poseSamples[m_nextPoseSample++];
    out.tS += m_poseRoundStartS;
    return true;
}

void SimulatedSource::planPoseRound()
{
    const dsp::SimulatorSettings& sim = m_settings.simulator;
    const double periodS = 1.0 / sim.sampleRateHz;
    if (!m_poseSamples.empty())
        m_poseRoundStartS += m_poseSamples.back().tS + periodS;
    // The six axis poses, then the cube's corners (enough for the full model); every round
    // after the first begins in the pose the last one ended in, so the pointer never jumps.
    const std::vector<dsp::Vec3> round = dsp::fullCalibrationPoseDirections();
    std::vector<dsp::Vec3> poses;
    poses.reserve(round.size() + 1);
    if (m_poseRound > 0 && !round.empty())
        poses.push_back(round.back());
    poses.insert(poses.end(), round.begin(), round.end());
    dsp::CalibrationRecordingSettings rs;
    rs.seed = sim.seed * 1000003u + static_cast<std::uint64_t>(m_poseRound);
    rs.sampleRateHz = sim.sampleRateHz;
    rs.holdS = m_settings.poseHoldS;
    rs.transitionS = m_settings.poseTurnS;
    rs.noiseMg = sim.noiseMg;
    rs.countsPerG = sim.countsPerG;
    rs.rangeG = sim.rangeG;
    rs.gravityG = sim.gravityG;
    rs.poseDirections = std::move(poses);
    m_poseSamples = dsp::simulateCalibrationRecording(m_simulator->device(), rs);
    m_nextPoseSample = 0;
    ++m_poseRound;
}

void SimulatedSource::producedAll()
{
    emit stateChanged(LinkHealth::State::Finished,
                      QStringLiteral("simulated pointer: %1 strokes done").arg(m_settings.simulator.strokes));
}

} // namespace accelnav::acquisition
