#include "dsp/simulator_scenarios.h"

#include "dsp/calibration_fit.h"

#include <algorithm>
#include <functional>
#include <random>

namespace accelnav::dsp {

namespace {

constexpr std::uint64_t kSessionDrawSalt = 0x2545F4914F6CDD1DULL;

/// Uniform in [lo, hi) from the top 53 bits, the same on every standard library.
double sessionUniform(std::mt19937_64& rng, double lo, double hi)
{
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
}

/// A hand rather than the seed's support: rests of 0.5–2 s, strokes of 0.25–1.5 s and
/// 1–6 cm in any horizontal direction, the button pressed from 0.15 s before to 0.35 s
/// after the motion starts and released likewise around its end, white noise of
/// 1–6 mg, sampling instants within ±0.5 ms of the 120 Hz grid.
void handBehaviour(SimulatorSettings& s, std::mt19937_64& sessionRng)
{
    s.restBeforeS = 1.25;
    s.restAfterS = 1.25;
    s.restJitterS = 0.75;
    s.durationSpread = Spread::Uniform;
    s.durationMinS = 0.25;
    s.durationMaxS = 1.5;
    s.lengthSpread = Spread::Uniform;
    s.lengthMinCm = 1.0;
    s.lengthMaxCm = 6.0;
    s.directionSpread = Spread::Uniform;
    s.buttonSpread = Spread::Uniform;
    s.pressLagMinS = -0.15;
    s.pressLagMaxS = 0.35;
    s.releaseLagMinS = -0.15;
    s.releaseLagMaxS = 0.35;
    s.noiseMg = sessionUniform(sessionRng, 1.0, 6.0);
    s.sampleJitterS = 0.5e-3;
}

void noDrift(SimulatorSettings& s)
{
    s.tiltDriftDegPerS = 0.0;
}

/// The hand turns the pointer by 1–2° while it moves; `progressShare` of the strokes
/// turn with the motion's own progress, the rest linearly in time.
void turnWhileMoving(SimulatorSettings& s, double progressShare)
{
    s.motionTurnMinDeg = 1.0;
    s.motionTurnMaxDeg = 2.0;
    s.motionTurnProgressShare = progressShare;
}

struct Family {
    SimulatorScenario scenario;
    std::function<void(SimulatorSettings&, std::mt19937_64&)> apply;
};

const std::vector<Family>& families()
{
    static const std::vector<Family> all = {
        {{"seed", "the seed's experiment (docs/simulator.md §2): 3 cm along y, durations of Table 4.2, button 0.1 s late, "
                  "slow drift, 4 mg"},
         [](SimulatorSettings&, std::mt19937_64&) {}},
        {{"drift", "a hand: the tilt drifts slowly (±0.5 °/s) through rests and strokes alike, no turn while moving"},
         [](SimulatorSettings& s, std::mt19937_64& rng) { handBehaviour(s, rng); }},
        {{"turn-linear", "a hand: still in the rests, turned by 1–2° while moving, linearly in time"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             noDrift(s);
             turnWhileMoving(s, 0.0);
         }},
        {{"turn-progress", "a hand: still in the rests, turned by 1–2° while moving, with the motion's own progress"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             noDrift(s);
             turnWhileMoving(s, 1.0);
         }},
        {{"drift-turn", "a hand doing both: slow drift throughout and a 1–2° turn while moving (either path)"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             turnWhileMoving(s, 0.5);
         }},
        {{"tremor", "drift-turn with physiological tremor in the rests: 8–12 Hz, 1–4 mg"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             turnWhileMoving(s, 0.5);
             s.tremorMg = sessionUniform(rng, 1.0, 4.0);
         }},
        {{"sixteen-bit", "drift-turn read in the ZSTAR3's 16-bit format (16384 counts/g at ±2 g)"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             turnWhileMoving(s, 0.5);
             s.countsPerG = 16384.0;
         }},
        {{"thesis-hand", "the seed's 3 cm strokes and durations drawn by a hand: drift, 1–2° turns, button "
                         "from 0.15 s early to 0.35 s late"},
         [](SimulatorSettings& s, std::mt19937_64& rng) {
             handBehaviour(s, rng);
             turnWhileMoving(s, 0.5);
             s.durationSpread = Spread::Normal;
             s.durationMinS = 0.25;
             s.durationMaxS = 1.2;
             s.lengthSpread = Spread::Normal;
             s.lengthCm = 3.0;
         }},
    };
    return all;
}

} // namespace

const std::vector<SimulatorScenario>& simulatorScenarios()
{
    static const std::vector<SimulatorScenario> list = [] {
        std::vector<SimulatorScenario> out;
        for (const Family& f : families())
            out.push_back(f.scenario);
        return out;
    }();
    return list;
}

std::optional<SimulatorSettings> scenarioSettings(std::string_view name, std::uint64_t seed, int strokes)
{
    const auto& all = families();
    const auto found = std::find_if(all.begin(), all.end(), [&](const Family& f) { return f.scenario.name == name; });
    if (found == all.end())
        return std::nullopt;
    SimulatorSettings s;
    s.seed = seed;
    s.strokes = strokes;
    std::mt19937_64 sessionRng(seed ^ kSessionDrawSalt);
    found->apply(s, sessionRng);
    return s;
}

std::vector<Vec3> fullCalibrationPoseDirections()
{
    std::vector<Vec3> dirs;
    for (int axis = 0; axis < 3; ++axis)
        for (double sign : {1.0, -1.0}) {
            Vec3 d = Vec3::Zero();
            d[axis] = sign;
            dirs.push_back(d);
        }
    for (double x : {1.0, -1.0})
        for (double y : {1.0, -1.0})
            for (double z : {1.0, -1.0})
                dirs.push_back(Vec3(x, y, z).normalized());
    return dirs;
}

SimulatedSession simulateSession(const SimulatorSettings& settings, CalibrationModel model)
{
    SimulatedSession session;
    session.settings = settings;
    PointerSimulator simulator(settings);
    Sample sample;
    while (simulator.next(sample))
        session.samples.push_back(sample);
    session.truth = simulator.strokes();
    session.device = simulator.device();

    CalibrationRecordingSettings recording;
    recording.seed = settings.seed + 1;
    recording.sampleRateHz = settings.sampleRateHz;
    recording.noiseMg = settings.noiseMg;
    recording.countsPerG = settings.countsPerG;
    recording.rangeG = settings.rangeG;
    if (model == CalibrationModel::Full)
        recording.poseDirections = fullCalibrationPoseDirections();
    CalibrationFitSettings fit;
    fit.model = model;
    const CalibrationFitResult fitted = fitCalibrationFromRecording(simulateCalibrationRecording(session.device, recording), fit);
    session.calibrationFitted = fitted.verdict.accepted;
    session.calibration = fitted.verdict.accepted ? fitted.calibration : session.device.trueCalibration();
    return session;
}

// --- the 6-axis families --------------------------------------------------------------------

namespace {

constexpr std::uint64_t kImuSessionDrawSalt = 0x9B05688C2B3E6C1FULL;
constexpr std::uint64_t kPivotSeedOffset = 2;

/// Turns of a hand drawing a polygon with a 6-axis pointer: up to maxDrawDeg while the tip
/// moves, up to maxTipDeg about the vertical through the still tip between strokes.
void imuTurns(ImuPointerSettings& s, double maxDrawDeg, double maxTipDeg)
{
    s.drawTurnMinDeg = 0.0;
    s.drawTurnMaxDeg = maxDrawDeg;
    s.tipTurnMinDeg = 0.0;
    s.tipTurnMaxDeg = maxTipDeg;
}

struct ImuFamily {
    ImuScenario scenario;
    double maxDrawTurnDeg = 30.0;
    double maxTipTurnDeg = 180.0;
};

const std::vector<ImuFamily>& imuFamilies()
{
    static const std::vector<ImuFamily> all = {
        {{"imu-square", "a square of 2–5 cm sides: turns of up to 30° while drawing and up to 180° about the tip between sides", 4},
         30.0, 180.0},
        {{"imu-triangle", "a triangle of 2–5 cm sides: turns of up to 30° while drawing and up to 180° about the tip", 3},
         30.0, 180.0},
        {{"imu-pentagon", "a pentagon of 2–5 cm sides: turns of up to 30° while drawing and up to 180° about the tip", 5},
         30.0, 180.0},
        {{"imu-turns", "a square whose every gap turns the pointer by 90–180° about the tip, and 15–30° while drawing", 4},
         30.0, 180.0},
        {{"imu-steady", "a square drawn nearly without turning (up to 3° while drawing, none about the tip): "
                        "what the accelerometer alone can do",
          4},
         3.0, 0.0},
    };
    return all;
}

} // namespace

const std::vector<ImuScenario>& imuScenarios()
{
    static const std::vector<ImuScenario> list = [] {
        std::vector<ImuScenario> out;
        for (const ImuFamily& f : imuFamilies())
            out.push_back(f.scenario);
        return out;
    }();
    return list;
}

const ImuScenario* findImuScenario(std::string_view name)
{
    const auto& all = imuScenarios();
    const auto found = std::find_if(all.begin(), all.end(), [&](const ImuScenario& s) { return s.name == name; });
    return found == all.end() ? nullptr : &*found;
}

std::optional<ImuPointerSettings> imuScenarioSettings(std::string_view name, std::uint64_t seed, int strokes)
{
    const auto& all = imuFamilies();
    const auto found = std::find_if(all.begin(), all.end(), [&](const ImuFamily& f) { return f.scenario.name == name; });
    if (found == all.end())
        return std::nullopt;
    ImuPointerSettings s;
    s.base.seed = seed;
    s.base.strokes = strokes;
    imuTurns(s, found->maxDrawTurnDeg, found->maxTipTurnDeg);
    if (found->scenario.name == "imu-turns") {
        s.drawTurnMinDeg = 15.0;
        s.tipTurnMinDeg = 90.0;
    }
    std::mt19937_64 sessionRng(seed ^ kImuSessionDrawSalt);
    // A regular polygon: one side length for the session, its first side in any direction.
    s.base.lengthSpread = Spread::Normal;
    s.base.lengthSdCm = 0.0;
    s.base.lengthCm = sessionUniform(sessionRng, 2.0, 5.0);
    const double firstDeg = sessionUniform(sessionRng, 0.0, 360.0);
    const double sense = sessionUniform(sessionRng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0;
    s.base.noiseMg = sessionUniform(sessionRng, 1.0, 3.0);
    const int sides = found->scenario.sides;
    s.base.directionCycleDeg.clear();
    for (int k = 0; k < sides; ++k)
        s.base.directionCycleDeg.push_back(firstDeg + sense * 360.0 * k / sides);
    return s;
}

CalibrationRecordingSettings imuCalibrationRecordingSettings(const ImuPointerSettings& settings, CalibrationModel model)
{
    CalibrationRecordingSettings recording;
    recording.seed = settings.base.seed + 1;
    recording.sampleRateHz = settings.base.sampleRateHz;
    recording.noiseMg = settings.base.noiseMg;
    recording.countsPerG = settings.base.countsPerG;
    recording.rangeG = settings.base.rangeG;
    recording.gravityG = settings.base.gravityG;
    if (model == CalibrationModel::Full)
        recording.poseDirections = fullCalibrationPoseDirections();
    return recording;
}

PivotRecordingSettings imuPivotRecordingSettings(const ImuPointerSettings& settings)
{
    PivotRecordingSettings pivot;
    pivot.seed = settings.base.seed + kPivotSeedOffset;
    pivot.sampleRateHz = settings.base.sampleRateHz;
    pivot.noiseMg = settings.base.noiseMg;
    pivot.countsPerG = settings.base.countsPerG;
    pivot.rangeG = settings.base.rangeG;
    pivot.gravityG = settings.base.gravityG;
    return pivot;
}

Vec3 meanGyroOverStillPoses(const CalibrationRecording& recording)
{
    Vec3 sum = Vec3::Zero();
    std::size_t count = 0;
    for (const SimulatedPose& pose : recording.poses) {
        for (const Sample& s : recording.samples) {
            if (s.tS >= pose.stillStartS && s.tS < pose.stillEndS) {
                sum += s.gyroDps;
                ++count;
            }
        }
    }
    return count > 0 ? Vec3(sum / static_cast<double>(count)) : Vec3::Zero();
}

SimulatedImuSession simulateImuSession(const ImuPointerSettings& settings, CalibrationModel model)
{
    SimulatedImuSession session;
    session.settings = settings;
    ImuPointerSimulator simulator(settings);
    Sample sample;
    while (simulator.next(sample))
        session.samples.push_back(sample);
    session.truth = simulator.strokes();
    session.device = simulator.device();
    session.gyro = simulator.gyro();
    session.tipOffsetCm = simulator.tipOffsetCm();
    session.orientationAtStart = simulator.orientationAtStart();
    session.calibrationRecording = simulateImuCalibrationSession(session.device, session.gyro, settings.gyro,
                                                                 imuCalibrationRecordingSettings(settings, model));
    session.pivotRecording = simulatePivotRecording(session.device, session.gyro, settings.gyro, session.tipOffsetCm,
                                                    imuPivotRecordingSettings(settings));

    CalibrationFitSettings fit;
    fit.model = model;
    const CalibrationFitResult fitted = fitCalibrationFromRecording(session.calibrationRecording.samples, fit);
    session.calibrationFitted = fitted.verdict.accepted;
    session.calibration = fitted.verdict.accepted ? fitted.calibration : session.device.trueCalibration();
    session.calibration.gyroBiasDps = meanGyroOverStillPoses(session.calibrationRecording);
    session.calibration.tipOffsetCm = session.tipOffsetCm;
    return session;
}

} // namespace accelnav::dsp
