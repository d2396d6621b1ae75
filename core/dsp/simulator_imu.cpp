#include "dsp/simulator_imu.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kShortestMotionS = 1.0e-3;
constexpr double kShortestButtonS = 0.1;
// Streams of the 6-axis pointer, apart from the accelerometer-only simulator's.
constexpr std::uint64_t kImuPlanSalt = 0x6A09E667F3BCC909ULL;
constexpr std::uint64_t kAccelNoiseSalt = 0xBB67AE8584CAA73BULL;
constexpr std::uint64_t kGyroNoiseSalt = 0x3C6EF372FE94F82BULL;
constexpr std::uint64_t kBiasWalkSalt = 0xA54FF53A5F1D36F1ULL;
constexpr std::uint64_t kPivotSalt = 0x510E527FADE682D1ULL;
// Uniform draws per stroke cycle, always all of them, so one setting does not shift the others.
constexpr std::size_t kCycleUniforms = 16;
// A drawing turn starts and ends within this share of the motion from its ends.
constexpr double kDrawTurnInsetShare = 0.15;
// Central difference step for the calibration recording's body rate (its path is smooth).
constexpr double kRateStepS = 1.0e-5;

double uniformIn(std::mt19937_64& rng, double lo, double hi)
{
    return lo + (hi - lo) * uniformDraw(rng);
}

Vec3 normalVector(std::mt19937_64& rng)
{
    const double x = normalDraw(rng);
    const double y = normalDraw(rng);
    const double z = normalDraw(rng);
    return Vec3(x, y, z);
}

/// A direction uniform on the sphere from two uniforms in [0, 1).
Vec3 sphereDirection(double uZ, double uAzimuth)
{
    const double z = 2.0 * uZ - 1.0;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double az = kTwoPi * uAzimuth;
    return Vec3(rho * std::cos(az), rho * std::sin(az), z);
}

/// Angle of the body z axis from the vertical, rad.
double tiltFromVertical(const Quaterniond& q)
{
    const Vec3 zNav = q * Vec3::UnitZ();
    return std::acos(std::clamp(zNav.z(), -1.0, 1.0));
}

Quaterniond tiltedOrientation(double rollRad, double pitchRad)
{
    // C = Ry(θ)·Rx(φ), yaw 0 (docs/pipeline.md §1).
    return Quaterniond(AngleAxisd(pitchRad, Vec3::UnitY()) * AngleAxisd(rollRad, Vec3::UnitX()));
}

Vec3 drawTipOffsetCm(std::mt19937_64& rng, const ImuPointerSettings& s)
{
    const double lengthCm = uniformIn(rng, s.tipOffsetMinCm, s.tipOffsetMaxCm);
    const double tiltRad = uniformIn(rng, 0.0, s.tipOffsetTiltMaxDeg) * kDegToRad;
    const double azimuthRad = uniformIn(rng, 0.0, kTwoPi);
    return lengthCm * Vec3(std::sin(tiltRad) * std::cos(azimuthRad), std::sin(tiltRad) * std::sin(azimuthRad),
                           -std::cos(tiltRad));
}

Quaterniond drawStartOrientation(std::mt19937_64& rng, double tiltStartDeg)
{
    const double roll = uniformIn(rng, -tiltStartDeg, tiltStartDeg) * kDegToRad;
    const double pitch = uniformIn(rng, -tiltStartDeg, tiltStartDeg) * kDegToRad;
    return tiltedOrientation(roll, pitch);
}

/// A smooth envelope: 0 before startS, up over rampS, 1, down over rampS to 0 at endS;
/// its value and first two time derivatives.
struct Envelope {
    double value = 0.0;
    double rate = 0.0;
    double acceleration = 0.0;
};

Envelope envelopeAt(double tS, double startS, double endS, double rampS)
{
    Envelope e;
    if (tS <= startS || tS >= endS || !(rampS > 0.0))
        return e;
    if (tS < startS + rampS) {
        const double tau = (tS - startS) / rampS;
        e.value = minimumJerkPosition(tau);
        e.rate = minimumJerkVelocity(tau) / rampS;
        e.acceleration = minimumJerkAcceleration(tau) / (rampS * rampS);
    } else if (tS > endS - rampS) {
        const double tau = (endS - tS) / rampS;
        e.value = minimumJerkPosition(tau);
        e.rate = -minimumJerkVelocity(tau) / rampS;
        e.acceleration = minimumJerkAcceleration(tau) / (rampS * rampS);
    } else {
        e.value = 1.0;
    }
    return e;
}

/// One sweep angle A·e(t)·sin(w(t − t0) + φ) and its first two derivatives.
struct SweepAngle {
    double amplitudeRad = 0.0;
    double angularHz = 0.0;   ///< w, rad/s
    double phaseRad = 0.0;

    void at(double localS, const Envelope& e, double& angle, double& rate, double& acceleration) const
    {
        const double theta = angularHz * localS + phaseRad;
        const double s = std::sin(theta);
        const double c = std::cos(theta);
        angle = amplitudeRad * e.value * s;
        rate = amplitudeRad * (e.rate * s + e.value * angularHz * c);
        acceleration = amplitudeRad * (e.acceleration * s + 2.0 * e.rate * angularHz * c - e.value * angularHz * angularHz * s);
    }
};

} // namespace

GyroErrors randomGyro(std::mt19937_64& rng, const GyroSettings& settings)
{
    GyroErrors g;
    for (int i = 0; i < 3; ++i)
        g.biasDps[i] = uniformIn(rng, -settings.biasMaxDps, settings.biasMaxDps);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) {
            g.scaleMatrix(row, col) = row == col ? 1.0 + uniformIn(rng, -settings.scaleErrorMax, settings.scaleErrorMax)
                                                 : uniformIn(rng, -settings.crossAxisMax, settings.crossAxisMax);
        }
    }
    return g;
}

SimulatorSettings imuPointerBaseSettings()
{
    SimulatorSettings s;
    s.sampleRateHz = 200.0;
    s.restBeforeS = 1.0;
    s.restAfterS = 1.0;
    s.restJitterS = 0.5;
    s.durationSpread = Spread::Uniform;
    s.durationMinS = 0.4;
    s.durationMaxS = 1.2;
    s.lengthSpread = Spread::Uniform;
    s.lengthMinCm = 2.0;
    s.lengthMaxCm = 5.0;
    s.directionSpread = Spread::Uniform;
    s.buttonSpread = Spread::Uniform;
    s.tiltStartDeg = 10.0;
    s.biasMaxG = 0.03;
    s.scaleErrorMax = 0.02;
    s.crossAxisMax = 0.01;
    s.noiseMg = 2.0;
    s.countsPerG = 8192.0;
    s.rangeG = 4.0;
    return s;
}

Vec3 leverArmSpecificForceG(const Mat3& bodyToNav, const Vec3& rateBodyRadS, const Vec3& angularAccelBodyRadS2,
                            const Vec3& tipAccelNavMs2, const Vec3& tipOffsetBodyM, double gravityG)
{
    // p_s = p_tip − C r, so a_s = a_tip − C (α × r + ω × (ω × r)); f_b = Cᵀ (a_s + [0, 0, g]).
    const Vec3 leverBodyMs2 = angularAccelBodyRadS2.cross(tipOffsetBodyM)
        + rateBodyRadS.cross(rateBodyRadS.cross(tipOffsetBodyM));
    const Vec3 sensorAccelNavMs2 = tipAccelNavMs2 - bodyToNav * leverBodyMs2;
    return Vec3(bodyToNav.transpose() * (sensorAccelNavMs2 / kStandardGravityMs2 + Vec3(0.0, 0.0, gravityG)));
}

double headingDeg(const Quaterniond& qBodyToNav)
{
    const Mat3 c = qBodyToNav.toRotationMatrix();
    double deg = std::atan2(c(1, 0), c(0, 0)) * kRadToDeg;
    if (deg <= -180.0)
        deg += 360.0;
    return deg;
}

Tilt tiltOf(const Quaterniond& qBodyToNav)
{
    const Mat3 c = qBodyToNav.toRotationMatrix();
    Tilt t;
    t.pitchRad = std::asin(std::clamp(-c(2, 0), -1.0, 1.0));
    t.rollRad = std::atan2(c(2, 1), c(2, 2));
    return t;
}

// --- ImuReadout --------------------------------------------------------------------------

ImuReadout::ImuReadout(std::uint64_t seed, const DeviceErrors& accel, const GyroErrors& gyro, double sampleRateHz,
                       double noiseMg, double countsPerG, double rangeG, const GyroSettings& gyroSettings)
    : m_accel(accel)
    , m_gyro(gyro)
    , m_gyroSettings(gyroSettings)
    , m_noiseG(noiseMg / 1000.0)
    , m_countsPerG(countsPerG)
    , m_rangeG(rangeG)
    , m_walkStepDps(sampleRateHz > 0.0 ? gyroSettings.biasWalkDpsPerSqrtS / std::sqrt(sampleRateHz) : 0.0)
    , m_biasDps(gyro.biasDps)
    , m_accelNoise(seed ^ kAccelNoiseSalt)
    , m_gyroNoise(seed ^ kGyroNoiseSalt)
    , m_walk(seed ^ kBiasWalkSalt)
{
}

Sample ImuReadout::read(double tS, const Vec3& specificForceBodyG, const Vec3& rateBodyRadS)
{
    const Vec3 accelNoiseG = m_noiseG * normalVector(m_accelNoise);
    const Vec3 gyroNoiseDps = m_gyroSettings.noiseDps * normalVector(m_gyroNoise);
    const Vec3 rawG = m_accel.sensorMatrix * specificForceBodyG + m_accel.biasG + accelNoiseG;
    const Vec3 rawDps = m_gyro.scaleMatrix * (rateBodyRadS * kRadToDeg) + m_biasDps + gyroNoiseDps;
    Sample s;
    s.tS = tS;
    s.accelG = quantiseReading(rawG, m_countsPerG, m_rangeG);
    s.gyroDps = quantiseReading(rawDps, m_gyroSettings.countsPerDps, m_gyroSettings.rangeDps);
    s.hasGyro = true;
    // Bias instability: a random walk whose 1σ step over 1 s is biasWalkDpsPerSqrtS.
    m_biasDps += m_walkStepDps * normalVector(m_walk);
    return s;
}

// --- ImuPointerSimulator -----------------------------------------------------------------

double ImuPointerSimulator::Turn::progress(double tS) const
{
    const double spanS = endS - startS;
    return spanS > 0.0 ? minimumJerkPosition((tS - startS) / spanS) : (tS >= endS ? 1.0 : 0.0);
}

double ImuPointerSimulator::Turn::rate(double tS) const
{
    const double spanS = endS - startS;
    return spanS > 0.0 ? angleRad * minimumJerkVelocity((tS - startS) / spanS) / spanS : 0.0;
}

double ImuPointerSimulator::Turn::acceleration(double tS) const
{
    const double spanS = endS - startS;
    return spanS > 0.0 ? angleRad * minimumJerkAcceleration((tS - startS) / spanS) / (spanS * spanS) : 0.0;
}

ImuPointerSimulator::ImuPointerSimulator(const ImuPointerSettings& settings)
    : m_settings(settings)
    , m_planRng(settings.base.seed ^ kImuPlanSalt)
    , m_device(randomDevice(m_planRng, settings.base.biasMaxG, settings.base.scaleErrorMax, settings.base.crossAxisMax))
    , m_gyro(randomGyro(m_planRng, settings.gyro))
    , m_tipOffsetCm(drawTipOffsetCm(m_planRng, settings))
    , m_qStart(drawStartOrientation(m_planRng, settings.base.tiltStartDeg))
    , m_readout(settings.base.seed, m_device, m_gyro, settings.base.sampleRateHz, settings.base.noiseMg,
                settings.base.countsPerG, settings.base.rangeG, settings.gyro)
{
    m_cycle.qStart = m_qStart;
    m_cycle.draw.startS = m_cycle.draw.endS = 0.0;
    m_finished = !(settings.base.sampleRateHz > 0.0) || settings.base.strokes < 0;
    if (!m_finished)
        planNextCycle();
}

Quaterniond ImuPointerSimulator::orientationAt(double tS) const
{
    const Turn& a = m_cycle.draw;
    const Turn& b = m_cycle.aboutTip;
    return Quaterniond(m_cycle.qStart * AngleAxisd(a.angleRad * a.progress(tS), a.axisBody)
                       * AngleAxisd(b.angleRad * b.progress(tS), b.axisBody))
        .normalized();
}

ImuPointerSimulator::Turn ImuPointerSimulator::planDrawTurn(const Quaterniond& qStart, double motionStartS,
                                                            double motionEndS, const std::vector<double>& u) const
{
    const ImuPointerSettings& s = m_settings;
    Turn turn;
    const double spanS = motionEndS - motionStartS;
    turn.startS = motionStartS + kDrawTurnInsetShare * u[9] * spanS;
    turn.endS = motionEndS - kDrawTurnInsetShare * u[10] * spanS;
    turn.axisBody = sphereDirection(u[7], u[8]);
    turn.angleRad = (s.drawTurnMinDeg + u[6] * (s.drawTurnMaxDeg - s.drawTurnMinDeg)) * kDegToRad;
    // A hand keeps the pointer upright: the turn that tilts it less when one would go too far.
    const double maxTiltRad = s.maxTiltDeg * kDegToRad;
    const double tiltThere = tiltFromVertical(qStart * AngleAxisd(turn.angleRad, turn.axisBody));
    if (tiltThere > maxTiltRad) {
        const double tiltBack = tiltFromVertical(qStart * AngleAxisd(-turn.angleRad, turn.axisBody));
        if (tiltBack < tiltThere)
            turn.angleRad = -turn.angleRad;
    }
    return turn;
}

ImuPointerSimulator::CycleDraws ImuPointerSimulator::drawCycle()
{
    // Always the same count, in the same order: a setting that goes unused moves no other draw.
    CycleDraws d;
    d.u.resize(kCycleUniforms);
    for (double& v : d.u)
        v = uniformDraw(m_planRng);
    d.durationZ = normalDraw(m_planRng);
    d.lengthZ = normalDraw(m_planRng);
    d.directionZ = normalDraw(m_planRng);
    d.pressZ = normalDraw(m_planRng);
    d.releaseZ = normalDraw(m_planRng);
    return d;
}

ImuPointerSimulator::StrokePlan ImuPointerSimulator::planStroke(const CycleDraws& d) const
{
    const SimulatorSettings& s = m_settings.base;
    const std::vector<double>& u = d.u;
    StrokePlan p;
    const double periodS = 1.0 / s.sampleRateHz;
    const double minDurationS = std::max({s.durationMinS, kShortestMotionS, 2.0 * periodS});
    p.durationS = s.durationSpread == Spread::Uniform
        ? minDurationS + u[2] * std::max(0.0, s.durationMaxS - minDurationS)
        : std::clamp(s.durationMeanS + s.durationSdS * d.durationZ, minDurationS, std::max(minDurationS, s.durationMaxS));
    p.lengthCm = s.lengthSpread == Spread::Uniform ? std::max(0.0, s.lengthMinCm + u[3] * (s.lengthMaxCm - s.lengthMinCm))
                                                   : std::max(0.0, s.lengthCm + s.lengthSdCm * d.lengthZ);
    if (!s.directionCycleDeg.empty())
        p.directionDeg = s.directionCycleDeg[static_cast<std::size_t>(m_plannedStrokes) % s.directionCycleDeg.size()];
    else if (s.directionSpread == Spread::Uniform)
        p.directionDeg = 360.0 * u[4];
    else
        p.directionDeg = s.directionDeg + s.directionSdDeg * d.directionZ;
    if (s.alternateDirection && m_plannedStrokes % 2 == 1)
        p.directionDeg += 180.0;

    if (s.buttonSpread == Spread::Uniform) {
        p.pressLagS = std::min(s.pressLagMinS + u[5] * (s.pressLagMaxS - s.pressLagMinS), p.durationS);
        p.releaseLagS = s.releaseLagMinS + u[11] * (s.releaseLagMaxS - s.releaseLagMinS);
        p.releaseLagS = std::max(p.releaseLagS, p.pressLagS + kShortestButtonS - p.durationS);
        p.releaseBoundS = std::max({0.0, s.releaseLagMaxS, p.releaseLagS});
    } else {
        const double lagMaxS = std::max(0.0, s.lagMaxS);
        p.pressLagS = std::clamp(s.pressLagMeanS + s.pressLagSdS * d.pressZ, 0.0, std::min(lagMaxS, p.durationS));
        p.releaseLagS = std::clamp(s.releaseLagMeanS + s.releaseLagSdS * d.releaseZ, 0.0, lagMaxS);
        p.releaseBoundS = lagMaxS;
    }

    const bool last = s.strokes > 0 && m_plannedStrokes + 1 == s.strokes;
    p.turnsAfter = !last && m_settings.tipTurnMaxDeg > 0.0;
    p.restBeforeS = std::max(-std::min(0.0, p.pressLagS) + periodS, s.restBeforeS + s.restJitterS * (2.0 * u[0] - 1.0));
    if (m_plannedStrokes == 0)
        p.restBeforeS = std::max(p.restBeforeS, m_settings.firstRestS);
    p.restAfterS = std::max(p.releaseBoundS + periodS + (p.turnsAfter ? m_settings.tipTurnRestS : 0.0),
                            s.restAfterS + s.restJitterS * (2.0 * u[1] - 1.0));
    return p;
}

void ImuPointerSimulator::placeStroke(Cycle& next, const StrokePlan& p, const CycleDraws& d) const
{
    const std::vector<double>& u = d.u;
    GroundTruthStroke& g = next.stroke;
    g.index = m_plannedStrokes;
    g.motionStartS = next.startS + p.restBeforeS;
    g.motionEndS = g.motionStartS + p.durationS;
    g.pressS = g.motionStartS + p.pressLagS;
    g.releaseS = g.motionEndS + p.releaseLagS;
    g.lengthCm = p.lengthCm;
    g.directionDeg = p.directionDeg;
    g.displacementCm = p.lengthCm * Vec3(std::cos(p.directionDeg * kDegToRad), std::sin(p.directionDeg * kDegToRad), 0.0);
    g.peakAccelG = kMinimumJerkPeakAcceleration * (p.lengthCm / 100.0) / (p.durationS * p.durationS) / kStandardGravityMs2;

    next.draw = planDrawTurn(next.qStart, g.motionStartS, g.motionEndS, u);
    const Quaterniond qDrawn = Quaterniond(next.qStart * AngleAxisd(next.draw.angleRad, next.draw.axisBody)).normalized();
    next.aboutTip.startS = g.motionEndS + p.restAfterS;
    next.aboutTip.endS = next.aboutTip.startS;
    if (p.turnsAfter) {
        // About the vertical through the tip: a body-fixed axis, the vertical seen from the body.
        next.aboutTip.axisBody = qDrawn.conjugate() * Vec3::UnitZ();
        const double sign = u[12] < 0.5 ? -1.0 : 1.0;
        next.aboutTip.angleRad = sign * (m_settings.tipTurnMinDeg + u[13] * (m_settings.tipTurnMaxDeg - m_settings.tipTurnMinDeg)) * kDegToRad;
        next.aboutTip.endS = next.aboutTip.startS + m_settings.tipTurnMinS + u[14] * (m_settings.tipTurnMaxS - m_settings.tipTurnMinS);
    }
    next.endS = next.aboutTip.endS;

    g.tiltAtStart = tiltOf(next.qStart);
    g.tiltAtEnd = tiltOf(qDrawn);
    g.tipEndCm = Vec3((next.originM + g.displacementCm / 100.0) * 100.0);
    g.headingEndDeg = headingDeg(qDrawn);
    g.orientationEnd = qDrawn;
}

void ImuPointerSimulator::planNextCycle()
{
    const SimulatorSettings& s = m_settings.base;
    if (m_plannedStrokes > 0 && !m_strokeRecorded)
        m_strokes.push_back(m_cycle.stroke);
    if (s.strokes > 0 && m_plannedStrokes >= s.strokes) {
        m_finished = true;
        return;
    }
    Cycle next;
    if (m_plannedStrokes > 0) {
        next.startS = m_cycle.endS;
        next.qStart = orientationAt(m_cycle.endS);
        next.originM = m_cycle.originM + m_cycle.stroke.displacementCm / 100.0;
    } else {
        next.qStart = m_qStart;
    }
    const CycleDraws draws = drawCycle();
    placeStroke(next, planStroke(draws), draws);
    m_cycle = next;
    m_strokeRecorded = false;
    ++m_plannedStrokes;
}

bool ImuPointerSimulator::next(Sample& out)
{
    ImuSampleTruth truth;
    return next(out, truth);
}

bool ImuPointerSimulator::next(Sample& out, ImuSampleTruth& truth)
{
    if (m_finished)
        return false;
    const double tS = static_cast<double>(m_sampleIndex) / m_settings.base.sampleRateHz;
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
    const Turn& a = m_cycle.draw;
    const Turn& b = m_cycle.aboutTip;

    truth.qBodyToNav = orientationAt(tS);
    // The two turns never overlap, so the body rate is the active one's axis times its rate.
    truth.rateBodyRadS = a.rate(tS) * a.axisBody + b.rate(tS) * b.axisBody;
    truth.angularAccelBodyRadS2 = a.acceleration(tS) * a.axisBody + b.acceleration(tS) * b.axisBody;
    truth.tipPositionNavM = tip.positionM;
    truth.tipAccelNavMs2 = tip.accelMs2;
    const Mat3 c = truth.qBodyToNav.toRotationMatrix();
    const Vec3 rM = m_tipOffsetCm / 100.0;
    truth.sensorPositionNavM = truth.tipPositionNavM - c * rM;
    truth.sensorAccelNavMs2 = truth.tipAccelNavMs2
        - c * (truth.angularAccelBodyRadS2.cross(rM) + truth.rateBodyRadS.cross(truth.rateBodyRadS.cross(rM)));
    truth.specificForceBodyG = leverArmSpecificForceG(c, truth.rateBodyRadS, truth.angularAccelBodyRadS2,
                                                      truth.tipAccelNavMs2, rM, m_settings.base.gravityG);
    truth.gyroBiasDps = m_readout.gyroBiasDps();
    truth.strokeIndex = g.index;
    truth.moving = tip.moving;
    truth.turningAboutTip = tS >= b.startS && tS < b.endS;

    out = m_readout.read(tS, truth.specificForceBodyG, truth.rateBodyRadS);
    out.button = tS >= g.pressS && tS < g.releaseS;
    out.sensor = 0;
    return true;
}

// --- recordings of the same device ---------------------------------------------------------

CalibrationRecording simulateImuCalibrationSession(const DeviceErrors& device, const GyroErrors& gyro,
                                                   const GyroSettings& gyroSettings,
                                                   const CalibrationRecordingSettings& settings)
{
    CalibrationRecording rec;
    if (!(settings.sampleRateHz > 0.0))
        return rec;
    const CalibrationPath path(settings);
    if (path.empty())
        return rec;
    ImuReadout readout(settings.seed, device, gyro, settings.sampleRateHz, settings.noiseMg, settings.countsPerG,
                       settings.rangeG, gyroSettings);
    rec.poses = path.poses();
    std::vector<std::size_t> stillCounts(rec.poses.size(), 0);
    const auto sampleCount = static_cast<std::size_t>(std::ceil(path.durationS() * settings.sampleRateHz));
    rec.samples.reserve(sampleCount);
    for (std::size_t k = 0; k < sampleCount; ++k) {
        const double tS = static_cast<double>(k) / settings.sampleRateHz;
        if (tS >= path.durationS())
            break;
        const Vec3 up = path.gravityDirectionBody(tS);
        // A nav-fixed unit vector seen from the body moves as u̇ = −ω × u, so the rate
        // that moves it without spinning about it is ω = u̇ × u.
        const Vec3 upRate = (path.gravityDirectionBody(tS + kRateStepS) - path.gravityDirectionBody(tS - kRateStepS))
            / (2.0 * kRateStepS);
        const Vec3 forceG = settings.gravityG * up;
        if (const int held = path.heldPoseAt(tS); held >= 0) {
            rec.poses[static_cast<std::size_t>(held)].meanForceBodyG += forceG;
            ++stillCounts[static_cast<std::size_t>(held)];
        }
        rec.samples.push_back(readout.read(tS, forceG, upRate.cross(up)));
    }
    for (std::size_t i = 0; i < rec.poses.size(); ++i) {
        if (stillCounts[i] > 0)
            rec.poses[i].meanForceBodyG /= static_cast<double>(stillCounts[i]);
    }
    return rec;
}

std::vector<Sample> simulatePivotRecording(const DeviceErrors& device, const GyroErrors& gyro,
                                           const GyroSettings& gyroSettings, const Vec3& tipOffsetCm,
                                           const PivotRecordingSettings& settings)
{
    std::vector<Sample> samples;
    if (!(settings.sampleRateHz > 0.0))
        return samples;
    std::mt19937_64 rng(settings.seed ^ kPivotSalt);
    const Quaterniond qRest = drawStartOrientation(rng, settings.tiltStartDeg);
    // Two sweeps, about the navigation x and y axes through the tip: C(t) = Rx(a)·Ry(b)·C0.
    SweepAngle aboutX;
    SweepAngle aboutY;
    aboutX.amplitudeRad = uniformIn(rng, settings.sweepMinDeg, settings.sweepMaxDeg) * kDegToRad;
    aboutY.amplitudeRad = uniformIn(rng, settings.sweepMinDeg, settings.sweepMaxDeg) * kDegToRad;
    aboutX.angularHz = kTwoPi * uniformIn(rng, settings.sweepMinHz, settings.sweepMaxHz);
    aboutY.angularHz = kTwoPi * uniformIn(rng, settings.sweepMinHz, settings.sweepMaxHz);
    aboutX.phaseRad = 0.0;
    aboutY.phaseRad = uniformIn(rng, 0.25, 0.75) * std::numbers::pi;   // out of phase: the tip end draws an ellipse

    ImuReadout readout(settings.seed, device, gyro, settings.sampleRateHz, settings.noiseMg, settings.countsPerG,
                       settings.rangeG, gyroSettings);
    const double sweepStartS = std::max(0.0, settings.restStartS);
    const double sweepEndS = sweepStartS + std::max(0.0, settings.sweepS);
    const double totalS = sweepEndS + std::max(0.0, settings.restEndS);
    const double rampS = std::min(settings.rampS, 0.5 * (sweepEndS - sweepStartS));
    const Vec3 rM = tipOffsetCm / 100.0;
    const auto sampleCount = static_cast<std::size_t>(std::ceil(totalS * settings.sampleRateHz));
    samples.reserve(sampleCount);
    for (std::size_t k = 0; k < sampleCount; ++k) {
        const double tS = static_cast<double>(k) / settings.sampleRateHz;
        if (tS >= totalS)
            break;
        const Envelope e = envelopeAt(tS, sweepStartS, sweepEndS, rampS);
        double a = 0.0, aRate = 0.0, aAccel = 0.0, b = 0.0, bRate = 0.0, bAccel = 0.0;
        aboutX.at(tS - sweepStartS, e, a, aRate, aAccel);
        aboutY.at(tS - sweepStartS, e, b, bRate, bAccel);
        const Mat3 rx = AngleAxisd(a, Vec3::UnitX()).toRotationMatrix();
        const Mat3 c = rx * AngleAxisd(b, Vec3::UnitY()).toRotationMatrix() * qRest.toRotationMatrix();
        // ω_n = ȧ x̂ + ḃ Rx(a) ŷ; α_n its derivative; body rates are Cᵀ of them (Cᵀ ω_n is
        // the body rate, and d/dt(Cᵀ ω_n) = Cᵀ α_n since Ċᵀ ω_n = −Cᵀ(ω_n × ω_n) = 0).
        const Vec3 yTurned = rx * Vec3::UnitY();
        const Vec3 rateNav = aRate * Vec3::UnitX() + bRate * yTurned;
        const Vec3 accelNav = aAccel * Vec3::UnitX() + bAccel * yTurned + bRate * aRate * Vec3::UnitX().cross(yTurned);
        const Vec3 rateBody = c.transpose() * rateNav;
        const Vec3 angularAccelBody = c.transpose() * accelNav;
        const Vec3 forceG = leverArmSpecificForceG(c, rateBody, angularAccelBody, Vec3::Zero(), rM, settings.gravityG);
        samples.push_back(readout.read(tS, forceG, rateBody));
    }
    return samples;
}

} // namespace accelnav::dsp
