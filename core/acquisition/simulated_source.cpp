#include "acquisition/simulated_source.h"

#include "dsp/simulator_scenarios.h"
#include "io/session_writer.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <string>

namespace accelnav::acquisition {

namespace {

/// Seeds of the calibration and pivoting rounds: one per round, apart from the strokes'.
constexpr std::uint64_t kRoundSeedFactor = 1000003u;

/// value as the session file holds it: `decimals` digits after the point (docs/formats.md §2.5).
double atFileResolution(double value, int decimals)
{
    std::array<char, 64> text{};
    const std::to_chars_result written =
        std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed, decimals);
    if (written.ec != std::errc())
        return value;
    double parsed = value;
    static_cast<void>(std::from_chars(text.data(), written.ptr, parsed));
    return parsed;
}

/// The 6-axis pointer's sample as its recording holds it, so that `process` on the file
/// sees the very numbers the live run saw.
void roundToFileResolution(dsp::Sample& s)
{
    const io::SessionWriter::Settings file;
    s.tS = atFileResolution(s.tS, file.timeDecimals);
    for (int axis = 0; axis < 3; ++axis) {
        s.accelG[axis] = atFileResolution(s.accelG[axis], file.accelDecimals);
        s.gyroDps[axis] = atFileResolution(s.gyroDps[axis], file.gyroDecimals);
    }
}

} // namespace

dsp::ImuPointerSettings liveImuPointerSettings()
{
    dsp::ImuPointerSettings s;
    s.base.strokes = 0;
    return s;
}

SimulatedSource::Settings SimulatedSource::settingsFrom(const SourceConfig& config)
{
    Settings s;
    s.simulator.seed = config.simulatorSeed;
    s.simulator.strokes = std::max(0, config.simulatorStrokes);
    if (config.sampleRateHz > 0.0)
        s.simulator.sampleRateHz = config.sampleRateHz;
    s.sixAxis = config.simulatorSixAxis;
    s.imu.base.seed = config.simulatorSeed;
    s.imu.base.strokes = s.simulator.strokes;
    // SourceConfig's default rate is the accelerometer-only pointer's; the 6-axis one keeps its 200 Hz.
    if (config.sampleRateHz > 0.0 && config.sampleRateHz != SourceConfig{}.sampleRateHz)
        s.imu.base.sampleRateHz = config.sampleRateHz;
    s.poseHoldS = std::max(0.0, config.simulatorPoseHoldS);
    s.pivoting = config.simulatorPivoting;
    s.pacing.realTime = config.simulatorRealTime;
    return s;
}

dsp::Calibration SimulatedSource::factoryCalibration(const Settings& settings)
{
    // The device is the first thing the simulator draws from its seed, so a fresh
    // simulator has the same device as the one the source runs.
    if (settings.sixAxis) {
        const dsp::ImuPointerSimulator simulator(settings.imu);
        dsp::Calibration c = simulator.device().trueCalibration();
        c.device = sixAxisDeviceName();
        c.rangeG = settings.imu.base.rangeG > 0.0 ? settings.imu.base.rangeG : 2.0;
        c.resolutionMode = settings.imu.base.countsPerG > 64.0 ? "16-bit" : "8-bit";
        c.gyroBiasDps = simulator.gyro().biasDps;
        c.tipOffsetCm = simulator.tipOffsetCm();
        return c;
    }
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

double SimulatedSource::rateHz() const
{
    return m_settings.sixAxis ? m_settings.imu.base.sampleRateHz : m_settings.simulator.sampleRateHz;
}

std::uint64_t SimulatedSource::seed() const
{
    return m_settings.sixAxis ? m_settings.imu.base.seed : m_settings.simulator.seed;
}

io::SessionMetadata SimulatedSource::sessionMetadata() const
{
    io::SessionMetadata m;
    m.formatVersion = io::kSessionFormatVersion;
    m.sampleRateHz = rateHz();
    if (m_settings.sixAxis) {
        m.device = sixAxisDeviceName();
        if (m_settings.imu.base.rangeG > 0.0)
            m.rangeG = m_settings.imu.base.rangeG;
        if (m_settings.imu.gyro.rangeDps > 0.0)
            m.gyroRangeDps = m_settings.imu.gyro.rangeDps;
    } else {
        m.device = deviceName();
        if (m_settings.simulator.rangeG > 0.0)
            m.rangeG = m_settings.simulator.rangeG;
    }
    m.set("simulator_seed", std::to_string(seed()));
    return m;
}

void SimulatedSource::start()
{
    m_counters = {};
    if (m_settings.sixAxis)
        m_imuSimulator.emplace(m_settings.imu);
    else
        m_simulator.emplace(m_settings.simulator);
    m_roundSamples.clear();
    m_nextRoundSample = 0;
    m_round = 0;
    m_roundStartS = 0.0;
    // The UI translates these notes (ui/live/source_messages.cpp mirrors their wording).
    QString note = QStringLiteral("simulated pointer (seed %1)");
    if (m_settings.pivoting)
        note = QStringLiteral("simulated pointer pivoting about its tip (seed %1)");
    else if (m_settings.poseHoldS > 0.0)
        note = QStringLiteral("simulated pointer holding calibration poses (seed %1)");
    emit stateChanged(LinkHealth::State::Connected, note.arg(seed()));
    startPacing();
}

void SimulatedSource::stop()
{
    stopPacing();
}

bool SimulatedSource::produce(dsp::Sample& out)
{
    if (m_settings.pivoting || m_settings.poseHoldS > 0.0)
        return produceRound(out);
    if (m_imuSimulator) {
        if (!m_imuSimulator->next(out))
            return false;
        roundToFileResolution(out);
        return true;
    }
    return m_simulator && m_simulator->next(out);
}

bool SimulatedSource::produceRound(dsp::Sample& out)
{
    if (!m_simulator && !m_imuSimulator)
        return false;
    if (m_nextRoundSample >= m_roundSamples.size())
        planRound();
    if (m_roundSamples.empty())
        return false;
    out = m_roundSamples[m_nextRoundSample++];
    out.tS += m_roundStartS;
    if (m_imuSimulator)
        roundToFileResolution(out);
    return true;
}

void SimulatedSource::planRound()
{
    // Time runs on from round to round, one sample period after the last one's end.
    if (!m_roundSamples.empty())
        m_roundStartS += m_roundSamples.back().tS + 1.0 / rateHz();
    m_roundSamples = m_settings.pivoting ? pivotRound() : poseRound();
    m_nextRoundSample = 0;
    ++m_round;
}

std::vector<dsp::Sample> SimulatedSource::poseRound() const
{
    // The six axis poses, then the cube's corners (enough for the full model); every round
    // after the first begins in the pose the last one ended in, so the pointer never jumps.
    const std::vector<dsp::Vec3> round = dsp::fullCalibrationPoseDirections();
    std::vector<dsp::Vec3> poses;
    poses.reserve(round.size() + 1);
    if (m_round > 0 && !round.empty())
        poses.push_back(round.back());
    poses.insert(poses.end(), round.begin(), round.end());
    const dsp::SimulatorSettings& sim = m_settings.sixAxis ? m_settings.imu.base : m_settings.simulator;
    dsp::CalibrationRecordingSettings rs;
    rs.seed = sim.seed * kRoundSeedFactor + static_cast<std::uint64_t>(m_round);
    rs.sampleRateHz = sim.sampleRateHz;
    rs.holdS = m_settings.poseHoldS;
    rs.transitionS = m_settings.poseTurnS;
    rs.noiseMg = sim.noiseMg;
    rs.countsPerG = sim.countsPerG;
    rs.rangeG = sim.rangeG;
    rs.gravityG = sim.gravityG;
    rs.poseDirections = std::move(poses);
    // The 6-axis device's gyro reads the turns between the poses and its bias while still.
    if (m_imuSimulator)
        return dsp::simulateImuCalibrationSession(m_imuSimulator->device(), m_imuSimulator->gyro(),
                                                  m_settings.imu.gyro, rs)
            .samples;
    return dsp::simulateCalibrationRecording(m_simulator->device(), rs);
}

std::vector<dsp::Sample> SimulatedSource::pivotRound() const
{
    const dsp::SimulatorSettings& sim = m_settings.sixAxis ? m_settings.imu.base : m_settings.simulator;
    dsp::PivotRecordingSettings ps;
    ps.seed = sim.seed * kRoundSeedFactor + static_cast<std::uint64_t>(m_round);
    ps.sampleRateHz = sim.sampleRateHz;
    ps.tiltStartDeg = 0.0;   // every round rests upright at both ends, so one follows the other without a jump
    ps.noiseMg = sim.noiseMg;
    ps.countsPerG = sim.countsPerG;
    ps.rangeG = sim.rangeG;
    ps.gravityG = sim.gravityG;
    if (m_imuSimulator)
        return dsp::simulatePivotRecording(m_imuSimulator->device(), m_imuSimulator->gyro(), m_settings.imu.gyro,
                                           m_imuSimulator->tipOffsetCm(), ps);
    // The accelerometer-only pointer makes the same motion (a tip 10 cm below the sensor)
    // with no gyro to read it: the pivot step can show why it refuses such a recording.
    std::vector<dsp::Sample> samples = dsp::simulatePivotRecording(m_simulator->device(), dsp::GyroErrors{},
                                                                   dsp::GyroSettings{}, dsp::Vec3(0.0, 0.0, -10.0), ps);
    for (dsp::Sample& s : samples) {
        s.gyroDps = dsp::Vec3::Zero();
        s.hasGyro = false;
    }
    return samples;
}

void SimulatedSource::producedAll()
{
    const int strokes = m_settings.sixAxis ? m_settings.imu.base.strokes : m_settings.simulator.strokes;
    emit stateChanged(LinkHealth::State::Finished, QStringLiteral("simulated pointer: %1 strokes done").arg(strokes));
}

} // namespace accelnav::acquisition
