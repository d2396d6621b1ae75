#include "dsp/simulator.h"

#include "dsp/rotation.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace accelnav::dsp {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kShortestMotionS = 1.0e-3;
// The noise stream is seeded apart from the plan, so changing the noise setting keeps
// the same strokes, tilt and device (the benchmark compares noise levels on them).
constexpr std::uint64_t kNoiseStreamSalt = 0x9E3779B97F4A7C15ULL;
// Likewise the draws beyond the seed's experiment, so turning them on leaves the
// seed's strokes, device and noise as they were.
constexpr std::uint64_t kHandStreamSalt = 0xD1B54A32D192ED03ULL;
constexpr std::uint64_t kJitterStreamSalt = 0x8CB92BA72F3D8DD7ULL;
// A press and a release drawn independently are kept at least this far apart.
constexpr double kShortestButtonS = 0.1;
// A turn between two poses closer than twice this swings out by the difference, so
// that every transition is clearly a movement.
constexpr double kMinimumTurnRad = 30.0 * kDegToRad;
// Share of handTremorDeg taken by the constant offset from the ideal pose; the rest
// is the slow wobble while it is held.
constexpr double kPoseOffsetShare = 0.8;
constexpr double kWobbleMinHz = 0.2;
constexpr double kWobbleMaxHz = 0.8;

/// Uniform in [0, 1) from the top 53 bits: the same on every standard library.
double uniform01(std::mt19937_64& rng)
{
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

double uniformIn(std::mt19937_64& rng, double lo, double hi)
{
    return lo + (hi - lo) * uniform01(rng);
}

/// Standard normal by Box–Muller, discarding the second value (for the sparse plan draws).
double standardNormal(std::mt19937_64& rng)
{
    const double u1 = 1.0 - uniform01(rng);   // (0, 1], so the log is finite
    const double u2 = uniform01(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

/// Standard normal by Box–Muller, keeping the second value for the next call (per-sample noise).
double standardNormal(std::mt19937_64& rng, double& spare, bool& hasSpare)
{
    if (hasSpare) {
        hasSpare = false;
        return spare;
    }
    const double u1 = 1.0 - uniform01(rng);
    const double u2 = uniform01(rng);
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare = r * std::sin(2.0 * std::numbers::pi * u2);
    hasSpare = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
}

Vec3 noiseVector(std::mt19937_64& rng, double sigmaG, double& spare, bool& hasSpare)
{
    const double nx = standardNormal(rng, spare, hasSpare);
    const double ny = standardNormal(rng, spare, hasSpare);
    const double nz = standardNormal(rng, spare, hasSpare);
    return sigmaG * Vec3(nx, ny, nz);
}

Vec3 anyPerpendicular(const Vec3& d)
{
    const Vec3 a = d.cwiseAbs();
    Vec3 axis = Vec3::UnitX();
    if (a.y() <= a.x() && a.y() <= a.z())
        axis = Vec3::UnitY();
    else if (a.z() <= a.x() && a.z() <= a.y())
        axis = Vec3::UnitZ();
    return d.cross(axis).normalized();
}

/// Unit vector turned from unit d by angle towards the unit vector toward (⟂ d).
Vec3 turnTowards(const Vec3& d, const Vec3& toward, double angleRad)
{
    return Vec3(std::cos(angleRad) * d + std::sin(angleRad) * toward);
}

/// How one pose is held: the ideal direction, a constant offset from it within the
/// tremor bound, and a slow two-axis wobble (a hand is never perfectly still).
struct HeldPose {
    Vec3 ideal = Vec3::UnitZ();
    Vec3 held = Vec3::UnitZ();
    Vec3 wobbleAxisA = Vec3::UnitX();
    Vec3 wobbleAxisB = Vec3::UnitY();
    double wobbleAmplitudeRad = 0.0;
    double wobbleHzA = 0.0;
    double wobbleHzB = 0.0;
    double wobblePhaseA = 0.0;
    double wobblePhaseB = 0.0;

    [[nodiscard]] Vec3 directionAt(double localS) const
    {
        const double wa = wobbleAmplitudeRad * std::sin(2.0 * std::numbers::pi * wobbleHzA * localS + wobblePhaseA);
        const double wb = wobbleAmplitudeRad * std::sin(2.0 * std::numbers::pi * wobbleHzB * localS + wobblePhaseB);
        // Small-angle wobble: the angle from `held` is atan(|w|) ≤ |w| ≤ √2·amplitude.
        return Vec3(held + wa * wobbleAxisA + wb * wobbleAxisB).normalized();
    }
};

HeldPose planHeldPose(std::mt19937_64& rng, const Vec3& ideal, double tremorRad)
{
    HeldPose p;
    p.ideal = ideal;
    const Vec3 e1 = anyPerpendicular(ideal);
    const Vec3 e2 = ideal.cross(e1);
    const double offsetRad = kPoseOffsetShare * tremorRad * uniform01(rng);
    const double azimuthRad = uniformIn(rng, 0.0, 2.0 * std::numbers::pi);
    p.held = turnTowards(ideal, Vec3(std::cos(azimuthRad) * e1 + std::sin(azimuthRad) * e2), offsetRad);
    p.wobbleAxisA = anyPerpendicular(p.held);
    p.wobbleAxisB = p.held.cross(p.wobbleAxisA);
    // √2 · amplitude stays within the share of the bound the offset left free.
    p.wobbleAmplitudeRad = (1.0 - kPoseOffsetShare) * tremorRad / std::numbers::sqrt2;
    p.wobbleHzA = uniformIn(rng, kWobbleMinHz, kWobbleMaxHz);
    p.wobbleHzB = uniformIn(rng, kWobbleMinHz, kWobbleMaxHz);
    p.wobblePhaseA = uniformIn(rng, 0.0, 2.0 * std::numbers::pi);
    p.wobblePhaseB = uniformIn(rng, 0.0, 2.0 * std::numbers::pi);
    return p;
}

/// Direction along a hand-made turn from unit a to unit b at progress s in [0, 1]:
/// the great circle, swung out of its plane when the two poses are close.
Vec3 turnPath(const Vec3& a, const Vec3& b, double s)
{
    const double cosAngle = std::clamp(a.dot(b), -1.0, 1.0);
    const double angleRad = std::acos(cosAngle);
    Vec3 normal = a.cross(b);
    if (normal.norm() < 1.0e-9)
        normal = anyPerpendicular(a);
    normal.normalize();
    Vec3 onCircle = a;
    if (std::numbers::pi - angleRad < 1.0e-6) {
        // Opposite poses: any half great circle will do; turn through the normal.
        onCircle = turnTowards(a, normal, std::numbers::pi * s);
        return onCircle;
    }
    if (angleRad > 1.0e-9)
        onCircle = (std::sin((1.0 - s) * angleRad) * a + std::sin(s * angleRad) * b) / std::sin(angleRad);
    const double lift = std::tan(std::max(0.0, kMinimumTurnRad - angleRad / 2.0));
    return Vec3(onCircle + lift * std::sin(std::numbers::pi * s) * normal).normalized();
}

// --- the steps of simulateCalibrationSession ------------------------------------------

/// The directions of gravity to hold, unit vectors in the body: the six axis directions
/// unless the settings name others (those of zero length or not finite are skipped).
std::vector<Vec3> calibrationDirections(const CalibrationRecordingSettings& settings)
{
    std::vector<Vec3> ideal;
    if (settings.poseDirections.empty()) {
        ideal = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
    } else {
        for (const Vec3& d : settings.poseDirections) {
            if (d.allFinite() && d.norm() > 1.0e-9)
                ideal.push_back(d.normalized());
        }
    }
    return ideal;
}

std::vector<HeldPose> planHeldPoses(std::mt19937_64& rng, const std::vector<Vec3>& ideal, double handTremorDeg)
{
    const double tremorRad = std::max(0.0, handTremorDeg) * kDegToRad;
    std::vector<HeldPose> held;
    held.reserve(ideal.size());
    for (const Vec3& d : ideal)
        held.push_back(planHeldPose(rng, d, tremorRad));
    return held;
}

/// Each pose is held for holdS, then turned to the next in transitionS.
struct CalibrationSchedule {
    double holdS = 0.0;
    double transitionS = 0.0;
    double periodS = 0.0;
    double totalS = 0.0;
    std::size_t poseCount = 0;

    /// The pose held, or being turned away from, at tS.
    [[nodiscard]] std::size_t poseAt(double tS) const
    {
        return std::min(poseCount - 1, static_cast<std::size_t>(std::floor(tS / periodS)));
    }
};

CalibrationSchedule calibrationSchedule(const CalibrationRecordingSettings& settings, std::size_t poseCount)
{
    CalibrationSchedule out;
    out.holdS = std::max(0.0, settings.holdS);
    out.transitionS = std::max(0.0, settings.transitionS);
    out.periodS = out.holdS + out.transitionS;
    out.poseCount = poseCount;
    out.totalS = static_cast<double>(poseCount) * out.holdS + static_cast<double>(poseCount - 1) * out.transitionS;
    return out;
}

/// The recording's poses with their still intervals; the mean force is summed later.
std::vector<SimulatedPose> scheduledPoses(const std::vector<Vec3>& ideal, const CalibrationSchedule& schedule)
{
    std::vector<SimulatedPose> poses(schedule.poseCount);
    for (std::size_t i = 0; i < schedule.poseCount; ++i) {
        poses[i].directionBody = ideal[i];
        poses[i].stillStartS = static_cast<double>(i) * schedule.periodS;
        poses[i].stillEndS = poses[i].stillStartS + schedule.holdS;
    }
    return poses;
}

/// Gravity's direction in the body `localS` after pose i's hold began: the held pose with
/// its tremor, or the turn to the next pose.
Vec3 gravityDirectionAt(const std::vector<HeldPose>& held, const CalibrationSchedule& schedule, std::size_t i,
                        double localS)
{
    if (localS < schedule.holdS || i + 1 == schedule.poseCount)
        return held[i].directionAt(localS);
    // A smooth hand-made turn, still-to-still (minimum-jerk progress).
    const double tau = (localS - schedule.holdS) / schedule.transitionS;
    const Vec3 from = held[i].directionAt(schedule.holdS);
    const Vec3 to = held[i + 1].directionAt(0.0);
    return turnPath(from, to, minimumJerkPosition(tau));
}

} // namespace

Calibration DeviceErrors::trueCalibration() const
{
    Calibration c;
    c.model = CalibrationModel::Full;
    c.biasG = biasG;
    c.matrix = sensorMatrix.inverse();
    c.scale = sensorMatrix.diagonal();
    c.gravityG = 1.0;
    c.device = "simulated";
    return c;
}

DeviceErrors randomDevice(std::mt19937_64& rng, double biasMaxG, double scaleErrorMax, double crossAxisMax)
{
    DeviceErrors d;
    for (int i = 0; i < 3; ++i)
        d.biasG[i] = uniformIn(rng, -biasMaxG, biasMaxG);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            d.sensorMatrix(row, col) = row == col ? 1.0 + uniformIn(rng, -scaleErrorMax, scaleErrorMax)
                                                  : uniformIn(rng, -crossAxisMax, crossAxisMax);
        }
    }
    return d;
}

Vec3 quantiseReading(const Vec3& rawG, double countsPerG, double rangeG)
{
    Vec3 out = rawG;
    for (int i = 0; i < 3; ++i) {
        if (countsPerG > 0.0) {
            double counts = std::round(rawG[i] * countsPerG);
            if (rangeG > 0.0) {
                const double top = std::floor(rangeG * countsPerG);
                counts = std::clamp(counts, -top, top - 1.0);
            }
            out[i] = counts / countsPerG;
        } else if (rangeG > 0.0) {
            out[i] = std::clamp(rawG[i], -rangeG, rangeG);
        }
    }
    return out;
}

double minimumJerkPosition(double tau)
{
    if (tau <= 0.0)
        return 0.0;
    if (tau >= 1.0)
        return 1.0;
    const double t3 = tau * tau * tau;
    return t3 * (10.0 + tau * (-15.0 + 6.0 * tau));
}

double minimumJerkVelocity(double tau)
{
    if (tau <= 0.0 || tau >= 1.0)
        return 0.0;
    const double t2 = tau * tau;
    return t2 * (30.0 + tau * (-60.0 + 30.0 * tau));
}

double uniformDraw(std::mt19937_64& rng)
{
    return uniform01(rng);
}

double normalDraw(std::mt19937_64& rng)
{
    return standardNormal(rng);
}

double minimumJerkAcceleration(double tau)
{
    if (tau <= 0.0 || tau >= 1.0)
        return 0.0;
    // d²/dτ² (10τ³ − 15τ⁴ + 6τ⁵) = 60τ − 180τ² + 120τ³
    return tau * (60.0 + tau * (-180.0 + 120.0 * tau));
}

StrokeKinematics strokeKinematicsAt(const GroundTruthStroke& stroke, const Vec3& originM, double tS)
{
    const double durationS = stroke.motionEndS - stroke.motionStartS;
    const double tau = (tS - stroke.motionStartS) / durationS;
    const Vec3 strokeM = stroke.displacementCm / 100.0;
    StrokeKinematics k;
    k.positionM = originM + minimumJerkPosition(tau) * strokeM;
    k.accelMs2 = (minimumJerkAcceleration(tau) / (durationS * durationS)) * strokeM;
    k.moving = tS >= stroke.motionStartS && tS < stroke.motionEndS;
    return k;
}

PointerSimulator::PointerSimulator(const SimulatorSettings& settings)
    : m_settings(settings)
    , m_planRng(settings.seed)
    , m_handRng(settings.seed ^ kHandStreamSalt)
    , m_jitterRng(settings.seed ^ kJitterStreamSalt)
    , m_noiseRng(settings.seed ^ kNoiseStreamSalt)
{
    m_device = randomDevice(m_planRng, settings.biasMaxG, settings.scaleErrorMax, settings.crossAxisMax);
    m_tiltCentre.rollRad = uniformIn(m_planRng, -settings.tiltStartDeg, settings.tiltStartDeg) * kDegToRad;
    m_tiltCentre.pitchRad = uniformIn(m_planRng, -settings.tiltStartDeg, settings.tiltStartDeg) * kDegToRad;
    m_cycle.rollStartRad = m_tiltCentre.rollRad;
    m_cycle.pitchStartRad = m_tiltCentre.pitchRad;
    m_finished = !(settings.sampleRateHz > 0.0) || settings.strokes < 0;
    if (!m_finished)
        planNextCycle();
}

Tilt PointerSimulator::tiltAt(double tS) const
{
    const double dtS = tS - m_cycle.startS;
    const GroundTruthStroke& g = m_cycle.stroke;
    const double durationS = g.motionEndS - g.motionStartS;
    const double tau = durationS > 0.0 ? std::clamp((tS - g.motionStartS) / durationS, 0.0, 1.0) : 0.0;
    const double turned = m_cycle.turnFollowsProgress ? minimumJerkPosition(tau) : tau;
    Tilt t;
    t.rollRad = m_cycle.rollStartRad + m_cycle.rollRateRadPerS * dtS + turned * m_cycle.turn.rollRad;
    t.pitchRad = m_cycle.pitchStartRad + m_cycle.pitchRateRadPerS * dtS + turned * m_cycle.turn.pitchRad;
    return t;
}

Vec3 PointerSimulator::tremorAt(double tS) const
{
    const GroundTruthStroke& g = m_cycle.stroke;
    if (m_settings.tremorMg <= 0.0 || (tS >= g.motionStartS && tS < g.motionEndS))
        return Vec3::Zero();
    const double phase = 2.0 * std::numbers::pi * m_cycle.tremorHz * (tS - m_cycle.startS) + m_cycle.tremorPhaseRad;
    return (m_settings.tremorMg / 1000.0 * std::sin(phase)) * m_cycle.tremorDirection;
}

void PointerSimulator::planHandBehaviour(Cycle& next, double& durationS, double& lengthCm, double& directionDeg,
                                         double& pressLagS, double& releaseLagS)
{
    const SimulatorSettings& s = m_settings;
    // Always the same draws, whatever is switched on (see planNextCycle).
    const double durationU = uniform01(m_handRng);
    const double lengthU = uniform01(m_handRng);
    const double directionU = uniform01(m_handRng);
    const double pressU = uniform01(m_handRng);
    const double releaseU = uniform01(m_handRng);
    const double turnU = uniform01(m_handRng);
    const double turnAzimuthU = uniform01(m_handRng);
    const double turnShapeU = uniform01(m_handRng);
    const double tremorHzU = uniform01(m_handRng);
    const double tremorPhaseU = uniform01(m_handRng);
    const Vec3 tremorDirection(standardNormal(m_handRng), standardNormal(m_handRng), standardNormal(m_handRng));

    const double minDurationS = std::max({s.durationMinS, kShortestMotionS, 2.0 / s.sampleRateHz});
    if (s.durationSpread == Spread::Uniform)
        durationS = minDurationS + durationU * std::max(0.0, s.durationMaxS - minDurationS);
    if (s.lengthSpread == Spread::Uniform)
        lengthCm = std::max(0.0, s.lengthMinCm + lengthU * (s.lengthMaxCm - s.lengthMinCm));
    if (s.directionSpread == Spread::Uniform)
        directionDeg = 360.0 * directionU;
    if (s.buttonSpread == Spread::Uniform) {
        // A press before the motion comes from the rest before; a release may come
        // before the motion has ended, but never right after the press.
        pressLagS = std::min(s.pressLagMinS + pressU * (s.pressLagMaxS - s.pressLagMinS), durationS);
        releaseLagS = s.releaseLagMinS + releaseU * (s.releaseLagMaxS - s.releaseLagMinS);
        releaseLagS = std::max(releaseLagS, pressLagS + kShortestButtonS - durationS);
    }
    const double turnRad = (s.motionTurnMinDeg + turnU * (s.motionTurnMaxDeg - s.motionTurnMinDeg)) * kDegToRad;
    const double azimuthRad = 2.0 * std::numbers::pi * turnAzimuthU;
    next.turn.rollRad = turnRad * std::cos(azimuthRad);
    next.turn.pitchRad = turnRad * std::sin(azimuthRad);
    next.turnFollowsProgress = turnShapeU < s.motionTurnProgressShare;
    next.tremorHz = s.tremorMinHz + tremorHzU * (s.tremorMaxHz - s.tremorMinHz);
    next.tremorPhaseRad = 2.0 * std::numbers::pi * tremorPhaseU;
    if (tremorDirection.norm() > 1e-9)
        next.tremorDirection = tremorDirection.normalized();
}

void PointerSimulator::planNextCycle()
{
    const SimulatorSettings& s = m_settings;
    if (m_plannedStrokes > 0 && !m_strokeRecorded)
        m_strokes.push_back(m_cycle.stroke);
    if (s.strokes > 0 && m_plannedStrokes >= s.strokes) {
        m_finished = true;
        return;
    }

    // The new cycle carries on where the last one ended: time, position and tilt.
    Cycle next;
    if (m_plannedStrokes > 0) {
        const Tilt end = tiltAt(m_cycle.endS);
        next.startS = m_cycle.endS;
        next.rollStartRad = end.rollRad;
        next.pitchStartRad = end.pitchRad;
        next.originM = m_cycle.originM + m_cycle.stroke.displacementCm / 100.0;
    } else {
        next.rollStartRad = m_cycle.rollStartRad;
        next.pitchStartRad = m_cycle.pitchStartRad;
    }

    // Always the same number of draws per cycle, so that one setting set to zero does
    // not change the other draws of the same seed.
    const double restBeforeJitter = uniformIn(m_planRng, -1.0, 1.0);
    const double restAfterJitter = uniformIn(m_planRng, -1.0, 1.0);
    const double durationZ = standardNormal(m_planRng);
    const double lengthZ = standardNormal(m_planRng);
    const double directionZ = standardNormal(m_planRng);
    const double pressZ = standardNormal(m_planRng);
    const double releaseZ = standardNormal(m_planRng);
    const double rollDrift = uniformIn(m_planRng, -1.0, 1.0);
    const double pitchDrift = uniformIn(m_planRng, -1.0, 1.0);

    const double minDurationS = std::max({s.durationMinS, kShortestMotionS, 2.0 / s.sampleRateHz});
    double durationS = std::clamp(s.durationMeanS + s.durationSdS * durationZ, minDurationS,
                                  std::max(minDurationS, s.durationMaxS));
    double lengthCm = std::max(0.0, s.lengthCm + s.lengthSdCm * lengthZ);
    const double baseDirectionDeg = s.directionCycleDeg.empty()
        ? s.directionDeg
        : s.directionCycleDeg[static_cast<std::size_t>(m_plannedStrokes) % s.directionCycleDeg.size()];
    double directionDeg = baseDirectionDeg + s.directionSdDeg * directionZ;
    const double lagMaxS = std::max(0.0, s.lagMaxS);
    // The press cannot come after the motion has ended.
    double pressLagS = std::clamp(s.pressLagMeanS + s.pressLagSdS * pressZ, 0.0, std::min(lagMaxS, durationS));
    double releaseLagS = std::clamp(s.releaseLagMeanS + s.releaseLagSdS * releaseZ, 0.0, lagMaxS);
    planHandBehaviour(next, durationS, lengthCm, directionDeg, pressLagS, releaseLagS);
    if (s.alternateDirection && m_plannedStrokes % 2 == 1)
        directionDeg += 180.0;
    // The button is pressed within the rest before and released before the next motion.
    const double restBeforeS = std::max(-std::min(0.0, pressLagS) + 1.0 / s.sampleRateHz,
                                        s.restBeforeS + s.restJitterS * restBeforeJitter);
    const double releaseLagBoundS = s.buttonSpread == Spread::Uniform ? std::max(0.0, s.releaseLagMaxS) : lagMaxS;
    const double restAfterS = std::max({releaseLagBoundS + 1.0 / s.sampleRateHz, s.restAfterS + s.restJitterS * restAfterJitter});

    GroundTruthStroke& g = next.stroke;
    g.index = m_plannedStrokes;
    g.motionStartS = next.startS + restBeforeS;
    g.motionEndS = g.motionStartS + durationS;
    g.pressS = g.motionStartS + pressLagS;
    g.releaseS = g.motionEndS + releaseLagS;
    g.lengthCm = lengthCm;
    g.directionDeg = directionDeg;
    g.displacementCm = lengthCm * Vec3(std::cos(directionDeg * kDegToRad), std::sin(directionDeg * kDegToRad), 0.0);
    g.peakAccelG = kMinimumJerkPeakAcceleration * (lengthCm / 100.0) / (durationS * durationS) / kStandardGravityMs2;
    next.endS = g.motionEndS + restAfterS;

    // Slow drift, linear within the cycle and pulled back towards the initial tilt
    // (the seed's support keeps the tilt nearly constant, seed §3.10).
    const double driftRadPerS = s.tiltDriftDegPerS * kDegToRad;
    const double reversionPerS = s.tiltReversionS > 0.0 ? 1.0 / s.tiltReversionS : 0.0;
    next.rollRateRadPerS = driftRadPerS * rollDrift - (next.rollStartRad - m_tiltCentre.rollRad) * reversionPerS;
    next.pitchRateRadPerS = driftRadPerS * pitchDrift - (next.pitchStartRad - m_tiltCentre.pitchRad) * reversionPerS;

    m_cycle = next;
    m_cycle.stroke.tiltAtStart = tiltAt(g.motionStartS);
    m_cycle.stroke.tiltAtEnd = tiltAt(g.motionEndS);
    m_strokeRecorded = false;
    ++m_plannedStrokes;
}

bool PointerSimulator::next(Sample& out)
{
    SampleTruth truth;
    return next(out, truth);
}

bool PointerSimulator::next(Sample& out, SampleTruth& truth)
{
    if (m_finished)
        return false;
    double tS = static_cast<double>(m_sampleIndex) / m_settings.sampleRateHz;
    if (m_settings.sampleJitterS > 0.0) {
        // Within half a period, so the instants stay in order.
        const double jitterS = std::min(m_settings.sampleJitterS, 0.49 / m_settings.sampleRateHz);
        tS = std::max(0.0, tS + uniformIn(m_jitterRng, -jitterS, jitterS));
    }
    while (tS >= m_cycle.endS) {
        planNextCycle();
        if (m_finished)
            return false;
    }
    ++m_sampleIndex;

    const GroundTruthStroke& g = m_cycle.stroke;
    if (!m_strokeRecorded && tS >= g.motionStartS) {
        m_strokes.push_back(g);
        m_strokeRecorded = true;
    }

    const StrokeKinematics tip = strokeKinematicsAt(g, m_cycle.originM, tS);
    truth.tilt = tiltAt(tS);
    truth.positionNavM = tip.positionM;
    truth.accelNavMs2 = tip.accelMs2;
    truth.strokeIndex = g.index;
    truth.moving = tip.moving;

    // docs/pipeline.md §1: f_b = (C_b^n)^T (a_n + [0, 0, g]), in g.
    const Mat3 bodyToNavigation = bodyToNav(truth.tilt);
    const Vec3 forceNavG = truth.accelNavMs2 / kStandardGravityMs2 + Vec3(0.0, 0.0, m_settings.gravityG) + tremorAt(tS);
    truth.specificForceBodyG = bodyToNavigation.transpose() * forceNavG;

    const Vec3 noiseG = noiseVector(m_noiseRng, m_settings.noiseMg / 1000.0, m_spareNormal, m_hasSpareNormal);
    const Vec3 rawG = m_device.sensorMatrix * truth.specificForceBodyG + m_device.biasG + noiseG;

    out.tS = tS;
    out.accelG = quantiseReading(rawG, m_settings.countsPerG, m_settings.rangeG);
    out.button = tS >= g.pressS && tS < g.releaseS;
    out.sensor = 0;
    return true;
}

/// The recording's motion: each pose as the hand holds it and the turns between them.
struct CalibrationPath::Plan {
    std::vector<HeldPose> held;
    CalibrationSchedule schedule;
    std::vector<SimulatedPose> poses;
};

CalibrationPath::CalibrationPath(const CalibrationRecordingSettings& settings)
{
    const std::vector<Vec3> ideal = calibrationDirections(settings);
    if (ideal.empty())
        return;
    std::mt19937_64 rng(settings.seed);
    auto plan = std::make_shared<Plan>();
    plan->held = planHeldPoses(rng, ideal, settings.handTremorDeg);
    plan->schedule = calibrationSchedule(settings, plan->held.size());
    if (!(plan->schedule.periodS > 0.0) || !(plan->schedule.totalS > 0.0))
        return;
    plan->poses = scheduledPoses(ideal, plan->schedule);
    m_plan = std::move(plan);
}

double CalibrationPath::durationS() const
{
    return m_plan ? m_plan->schedule.totalS : 0.0;
}

const std::vector<SimulatedPose>& CalibrationPath::poses() const
{
    static const std::vector<SimulatedPose> none;
    return m_plan ? m_plan->poses : none;
}

int CalibrationPath::heldPoseAt(double tS) const
{
    if (!m_plan)
        return -1;
    const CalibrationSchedule& schedule = m_plan->schedule;
    const std::size_t i = schedule.poseAt(std::max(0.0, tS));
    const double localS = tS - static_cast<double>(i) * schedule.periodS;
    return localS < schedule.holdS ? static_cast<int>(i) : -1;
}

Vec3 CalibrationPath::gravityDirectionBody(double tS) const
{
    if (!m_plan)
        return Vec3::UnitZ();
    const CalibrationSchedule& schedule = m_plan->schedule;
    const std::size_t i = schedule.poseAt(std::max(0.0, tS));
    const double localS = tS - static_cast<double>(i) * schedule.periodS;
    return gravityDirectionAt(m_plan->held, schedule, i, localS);
}

CalibrationRecording simulateCalibrationSession(const DeviceErrors& device, const CalibrationRecordingSettings& settings)
{
    CalibrationRecording rec;
    if (!(settings.sampleRateHz > 0.0))
        return rec;
    const CalibrationPath path(settings);
    if (path.empty())
        return rec;

    std::mt19937_64 noiseRng(settings.seed ^ kNoiseStreamSalt);
    double spare = 0.0;
    bool hasSpare = false;
    rec.poses = path.poses();
    std::vector<std::size_t> stillCounts(rec.poses.size(), 0);
    const auto sampleCount = static_cast<std::size_t>(std::ceil(path.durationS() * settings.sampleRateHz));
    rec.samples.reserve(sampleCount);
    for (std::size_t k = 0; k < sampleCount; ++k) {
        const double tS = static_cast<double>(k) / settings.sampleRateHz;
        if (tS >= path.durationS())
            break;
        const Vec3 forceG = settings.gravityG * path.gravityDirectionBody(tS);
        if (const int held = path.heldPoseAt(tS); held >= 0) {
            rec.poses[static_cast<std::size_t>(held)].meanForceBodyG += forceG;
            ++stillCounts[static_cast<std::size_t>(held)];
        }
        const Vec3 noiseG = noiseVector(noiseRng, settings.noiseMg / 1000.0, spare, hasSpare);
        const Vec3 rawG = device.sensorMatrix * forceG + device.biasG + noiseG;
        Sample s;
        s.tS = tS;
        s.accelG = quantiseReading(rawG, settings.countsPerG, settings.rangeG);
        rec.samples.push_back(s);
    }
    for (std::size_t i = 0; i < rec.poses.size(); ++i) {
        if (stillCounts[i] > 0)
            rec.poses[i].meanForceBodyG /= static_cast<double>(stillCounts[i]);
    }
    return rec;
}

std::vector<Sample> simulateCalibrationRecording(const DeviceErrors& device, const CalibrationRecordingSettings& settings)
{
    return simulateCalibrationSession(device, settings).samples;
}

} // namespace accelnav::dsp
