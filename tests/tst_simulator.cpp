// Tests of the seed-experiment simulator (docs/simulator.md §2): the kinematics it encodes in the
// raw samples, its device errors, noise, quantisation, button lags and calibration poses.

#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "dsp/simulator_scenarios.h"

#include <QTest>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

using namespace accelnav::dsp;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// C_b^n = Ry(θ)·Rx(φ) written out here independently of the production rotation.
Mat3 bodyToNavReference(const Tilt& tilt)
{
    const double cr = std::cos(tilt.rollRad);
    const double sr = std::sin(tilt.rollRad);
    const double cp = std::cos(tilt.pitchRad);
    const double sp = std::sin(tilt.pitchRad);
    Mat3 ry;
    ry << cp, 0.0, sp, 0.0, 1.0, 0.0, -sp, 0.0, cp;
    Mat3 rx;
    rx << 1.0, 0.0, 0.0, 0.0, cr, -sr, 0.0, sr, cr;
    return Mat3(ry * rx);
}

/// seed eqs. 5.12–5.14.
Vec3 gravityOfTilt(const Tilt& tilt, double gravityG)
{
    return gravityG * Vec3(-std::sin(tilt.pitchRad), std::sin(tilt.rollRad) * std::cos(tilt.pitchRad),
                           std::cos(tilt.rollRad) * std::cos(tilt.pitchRad));
}

/// The seed's experiment with every sensor error switched off: only kinematics left.
SimulatorSettings idealSettings()
{
    SimulatorSettings s;
    s.biasMaxG = 0.0;
    s.scaleErrorMax = 0.0;
    s.crossAxisMax = 0.0;
    s.noiseMg = 0.0;
    s.countsPerG = 0.0;
    s.rangeG = 0.0;
    return s;
}

struct Run {
    std::vector<Sample> samples;
    std::vector<SampleTruth> truths;
    std::vector<GroundTruthStroke> strokes;
    DeviceErrors device;
};

Run runSimulator(const SimulatorSettings& settings, std::size_t maxSamples = 50'000'000)
{
    Run run;
    PointerSimulator sim(settings);
    Sample s;
    SampleTruth truth;
    while (run.samples.size() < maxSamples && sim.next(s, truth)) {
        run.samples.push_back(s);
        run.truths.push_back(truth);
    }
    run.strokes = sim.strokes();
    run.device = sim.device();
    return run;
}

double standardDeviation(const std::vector<double>& v)
{
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= static_cast<double>(v.size());
    double sum = 0.0;
    for (double x : v)
        sum += (x - mean) * (x - mean);
    return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

Mat3 sampleDeviceMatrix()
{
    Mat3 m;
    m << 1.04, 0.02, -0.01,
         0.015, 0.97, 0.025,
         -0.02, 0.01, 1.02;
    return m;
}

DeviceErrors sampleDevice()
{
    DeviceErrors d;
    d.biasG = Vec3(0.04, -0.03, 0.02);
    d.sensorMatrix = sampleDeviceMatrix();
    return d;
}

std::vector<Vec3> twelvePoseDirections()
{
    // The twelve edge midpoints of a cube: every pose tilted 45° between two axes.
    std::vector<Vec3> d;
    for (double a : {1.0, -1.0}) {
        for (double b : {1.0, -1.0}) {
            d.emplace_back(a, b, 0.0);
            d.emplace_back(a, 0.0, b);
            d.emplace_back(0.0, a, b);
        }
    }
    return d;
}

/// A 6-axis pointer with every sensor error switched off: only kinematics left.
ImuPointerSettings idealImuSettings(int strokes)
{
    ImuPointerSettings s;
    s.base.seed = 11;
    s.base.strokes = strokes;
    s.base.biasMaxG = 0.0;
    s.base.scaleErrorMax = 0.0;
    s.base.crossAxisMax = 0.0;
    s.base.noiseMg = 0.0;
    s.base.countsPerG = 0.0;
    s.base.rangeG = 0.0;
    s.gyro.biasMaxDps = 0.0;
    s.gyro.biasWalkDpsPerSqrtS = 0.0;
    s.gyro.noiseDps = 0.0;
    s.gyro.scaleErrorMax = 0.0;
    s.gyro.crossAxisMax = 0.0;
    s.gyro.countsPerDps = 0.0;
    s.gyro.rangeDps = 0.0;
    return s;
}

struct ImuRun {
    std::vector<Sample> samples;
    std::vector<ImuSampleTruth> truths;
    std::vector<GroundTruthStroke> strokes;
    Vec3 tipOffsetCm = Vec3::Zero();
    GyroErrors gyro;
};

ImuRun runImuSimulator(const ImuPointerSettings& settings)
{
    ImuRun run;
    ImuPointerSimulator sim(settings);
    Sample s;
    ImuSampleTruth truth;
    while (sim.next(s, truth)) {
        run.samples.push_back(s);
        run.truths.push_back(truth);
    }
    run.strokes = sim.strokes();
    run.tipOffsetCm = sim.tipOffsetCm();
    run.gyro = sim.gyro();
    return run;
}

} // namespace

class TestSimulator final : public QObject {
    Q_OBJECT

private slots:
    void minimumJerkProfileIsAUnitStrokeWithExactPeak();
    void sameSeedGivesIdenticalSessionsAndOtherSeedsDiffer();
    void seedExperimentDefaultsMatchTable42();
    void doubleIntegralOfRecoveredMotionIsTheGroundTruthDisplacement_data();
    void doubleIntegralOfRecoveredMotionIsTheGroundTruthDisplacement();
    void restWindowsReadExactlyTheGravityOfTheirTilt_data();
    void restWindowsReadExactlyTheGravityOfTheirTilt();
    void quantisedReadingsAreWholeCountsWithinTheRange_data();
    void quantisedReadingsAreWholeCountsWithinTheRange();
    void quantiseReadingRoundsAndClipsLikeAnEightBitSensor();
    void buttonLagsTheMotionWithinTheConfiguredBounds_data();
    void buttonLagsTheMotionWithinTheConfiguredBounds();
    void noiseHasTheConfiguredSigma_data();
    void noiseHasTheConfiguredSigma();
    void deviceErrorsAreAppliedAndTrueCalibrationInvertsThem();
    void randomDevicesStayWithinTheirBounds();
    void tiltDriftsSlowlyAndStaysNearItsStartOverEightHours();
    void unboundedSimulatorKeepsProducingStrokes();
    void calibrationRecordingHoldsStillPosesNearTheRequestedDirections_data();
    void calibrationRecordingHoldsStillPosesNearTheRequestedDirections();
    void calibrationRecordingIsDeterministicAndRejectsDegenerateInput();
    void imuAtRestTheAccelerometerReadsOneGAndTheGyroItsBias();
    void imuGyroIntegralOverATurnAboutTheTipIsTheTrueTurn();
    void imuTipPathEndsWhereTheGroundTruthSays();
    void imuAccelerometerReadsTheSecondDerivativeOfTheSensorPosition();
    void imuPureRotationAboutTheTipReadsTheLeverArmForce();
    void imuSameSeedGivesTheSameSessionAndOtherSeedsDiffer();
    void imuCalibrationRecordingStillPosesReadTheGyroBias();
    void imuPivotRecordingKeepsTheTipStillWhileSweepingTwoAxes();
};

void TestSimulator::minimumJerkProfileIsAUnitStrokeWithExactPeak()
{
    QCOMPARE(minimumJerkPosition(0.0), 0.0);
    QCOMPARE(minimumJerkPosition(1.0), 1.0);
    QCOMPARE(minimumJerkPosition(-0.5), 0.0);
    QCOMPARE(minimumJerkPosition(1.5), 1.0);
    QVERIFY(std::abs(minimumJerkPosition(0.5) - 0.5) < 1e-15);   // symmetric profile
    QCOMPARE(minimumJerkAcceleration(-0.1), 0.0);
    QCOMPARE(minimumJerkAcceleration(1.1), 0.0);

    // Composite Simpson: exact for the cubic s''; (1 − τ)·s'' is quartic, error ~h⁴.
    const int n = 2000;
    const double h = 1.0 / n;
    double velocity = 0.0;
    double position = 0.0;   // Cauchy: s(1) − s(0) − s'(0) = ∫₀¹ (1 − τ) s''(τ) dτ
    double peak = 0.0;
    double worstSecondDifference = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double tau = k * h;
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
        const double a = minimumJerkAcceleration(tau);
        velocity += w * a;
        position += w * (1.0 - tau) * a;
        peak = std::max(peak, std::abs(a));
        if (k > 0 && k < n) {
            const double d2 = (minimumJerkPosition(tau + h) - 2.0 * minimumJerkPosition(tau)
                               + minimumJerkPosition(tau - h)) / (h * h);
            worstSecondDifference = std::max(worstSecondDifference, std::abs(d2 - a));
        }
    }
    velocity *= h / 3.0;
    position *= h / 3.0;
    qInfo("min-jerk: ∫s'' = %.3e, ∫∫s'' = %.15f, grid peak %.12f, |Δ²s − s''| ≤ %.2e", velocity, position, peak,
          worstSecondDifference);
    QVERIFY(std::abs(velocity) < 1e-12);
    // Simpson's error for the quartic: −h⁴/180 · d⁴/dτ⁴[(1 − τ)s''] = −h⁴/180 · (−2880) = 16h⁴.
    QVERIFY(std::abs(position - (1.0 - 16.0 * std::pow(h, 4))) < 1e-14);
    QVERIFY(worstSecondDifference < 1e-4);

    const double tauPeak = (3.0 - std::sqrt(3.0)) / 6.0;
    QVERIFY(std::abs(kMinimumJerkPeakAcceleration - 10.0 / std::sqrt(3.0)) < 1e-15);
    QVERIFY(std::abs(minimumJerkAcceleration(tauPeak) - 10.0 / std::sqrt(3.0)) < 1e-12);
    QVERIFY(std::abs(minimumJerkAcceleration(1.0 - tauPeak) + 10.0 / std::sqrt(3.0)) < 1e-12);
    QVERIFY(std::abs(kMinimumJerkPeakAcceleration - 5.7735) < 5e-5);
    QVERIFY(peak <= kMinimumJerkPeakAcceleration + 1e-12);
    QVERIFY(kMinimumJerkPeakAcceleration - peak < 1e-5);   // grid within h of the peak
}

void TestSimulator::sameSeedGivesIdenticalSessionsAndOtherSeedsDiffer()
{
    SimulatorSettings settings;
    settings.strokes = 5;
    settings.seed = 42;
    const Run a = runSimulator(settings);
    const Run b = runSimulator(settings);
    QCOMPARE(a.samples.size(), b.samples.size());
    QVERIFY(a.samples.size() > 1000);
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
        QCOMPARE(a.samples[k].tS, b.samples[k].tS);
        QCOMPARE(a.samples[k].accelG.x(), b.samples[k].accelG.x());
        QCOMPARE(a.samples[k].accelG.y(), b.samples[k].accelG.y());
        QCOMPARE(a.samples[k].accelG.z(), b.samples[k].accelG.z());
        QCOMPARE(a.samples[k].button, b.samples[k].button);
    }
    QCOMPARE(a.strokes.size(), b.strokes.size());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
        QCOMPARE(a.strokes[i].motionStartS, b.strokes[i].motionStartS);
        QCOMPARE(a.strokes[i].pressS, b.strokes[i].pressS);
        QCOMPARE(a.strokes[i].releaseS, b.strokes[i].releaseS);
    }
    QVERIFY(a.device.sensorMatrix == b.device.sensorMatrix);

    settings.seed = 43;
    const Run c = runSimulator(settings);
    QVERIFY(c.device.biasG != a.device.biasG);
    QVERIFY(c.strokes.front().motionStartS != a.strokes.front().motionStartS);
    const std::size_t n = std::min(a.samples.size(), c.samples.size());
    std::size_t differing = 0;
    for (std::size_t k = 0; k < n; ++k)
        differing += a.samples[k].accelG != c.samples[k].accelG ? 1 : 0;
    qInfo("seed 42 vs 43: %zu of %zu samples differ", differing, n);
    QVERIFY(differing > n * 9 / 10);

    // The noise stream is separate: switching noise off keeps the same strokes and device.
    settings.seed = 42;
    settings.noiseMg = 0.0;
    const Run quiet = runSimulator(settings);
    QCOMPARE(quiet.strokes.size(), a.strokes.size());
    QCOMPARE(quiet.strokes.back().motionEndS, a.strokes.back().motionEndS);
    QVERIFY(quiet.device.biasG == a.device.biasG);
}

void TestSimulator::seedExperimentDefaultsMatchTable42()
{
    const SimulatorSettings settings;
    const Run run = runSimulator(settings);
    QCOMPARE(run.strokes.size(), std::size_t(150));
    double durationSum = 0.0;
    for (std::size_t i = 0; i < run.strokes.size(); ++i) {
        const GroundTruthStroke& g = run.strokes[i];
        QCOMPARE(g.index, static_cast<int>(i));
        const double durationS = g.motionEndS - g.motionStartS;
        durationSum += durationS;
        QVERIFY(durationS >= settings.durationMinS && durationS <= settings.durationMaxS);
        QCOMPARE(g.lengthCm, 3.0);
        // 3 cm along y, exactly length × direction.
        QVERIFY((g.displacementCm - Vec3(0.0, 3.0, 0.0)).norm() < 1e-12);
        const double peakG = kMinimumJerkPeakAcceleration * 0.03 / (durationS * durationS) / kStandardGravityMs2;
        QVERIFY(std::abs(g.peakAccelG / peakG - 1.0) < 1e-12);   // T from the rounded edge times
        if (i > 0)
            QVERIFY(g.motionStartS > run.strokes[i - 1].releaseS);
    }
    const double meanDurationS = durationSum / 150.0;
    const double sessionS = run.samples.back().tS;
    qInfo("150 strokes: mean motion time %.4f s (seed 0.5735 s), session %.1f s, %zu samples", meanDurationS,
          sessionS, run.samples.size());
    // 0.12 s spread over 150 strokes: standard error 0.0098 s.
    QVERIFY(std::abs(meanDurationS - 0.5735) < 0.03);
    for (std::size_t k = 0; k < run.samples.size(); ++k)
        QCOMPARE(run.samples[k].tS, static_cast<double>(k) / 120.0);
}

void TestSimulator::doubleIntegralOfRecoveredMotionIsTheGroundTruthDisplacement_data()
{
    QTest::addColumn<double>("sampleRateHz");
    QTest::addColumn<double>("toleranceCm");   // < 0: the kink bound below
    QTest::newRow("12 kHz, 1e-4 cm") << 12000.0 << 1e-4;
    QTest::newRow("120 Hz, kink bound") << 120.0 << -1.0;
}

void TestSimulator::doubleIntegralOfRecoveredMotionIsTheGroundTruthDisplacement()
{
    QFETCH(double, sampleRateHz);
    QFETCH(double, toleranceCm);

    SimulatorSettings settings = idealSettings();
    settings.sampleRateHz = sampleRateHz;
    settings.strokes = 6;
    settings.seed = 7;
    settings.tiltStartDeg = 20.0;        // large tilt, so a missing rotation shows
    settings.tiltDriftDegPerS = 5.0;     // and a tilt that changes during the motion
    settings.lengthSdCm = 1.0;
    settings.directionSdDeg = 40.0;
    settings.alternateDirection = true;
    settings.gravityG = 0.9981;
    const Run run = runSimulator(settings);
    QCOMPARE(run.strokes.size(), std::size_t(6));

    const double h = 1.0 / sampleRateHz;
    double worstErrorCm = 0.0;
    double worstBoundCm = 0.0;
    double worstVerticalMs2 = 0.0;
    for (const GroundTruthStroke& g : run.strokes) {
        std::vector<std::size_t> cycle;
        for (std::size_t k = 0; k < run.samples.size(); ++k) {
            if (run.truths[k].strokeIndex == g.index)
                cycle.push_back(k);
        }
        if (cycle.size() % 2 == 0)
            cycle.pop_back();   // composite Simpson needs an even number of intervals
        QVERIFY(run.samples[cycle.front()].tS < g.motionStartS);
        QVERIFY(run.samples[cycle.back()].tS > g.motionEndS);
        const double tB = run.samples[cycle.back()].tS;

        // a_n = g·(C_b^n f_b − [0, 0, g_local]) from the raw samples and the known tilt;
        // Δp = ∫∫a = ∫ (t_b − t)·a(t) dt (Cauchy's repeated integral), by Simpson.
        Vec3 displacementM = Vec3::Zero();
        Vec3 velocityMps = Vec3::Zero();
        for (std::size_t j = 0; j < cycle.size(); ++j) {
            const std::size_t k = cycle[j];
            const Vec3 accelNavMs2 = kStandardGravityMs2
                * Vec3(bodyToNavReference(run.truths[k].tilt) * run.samples[k].accelG - Vec3(0.0, 0.0, settings.gravityG));
            worstVerticalMs2 = std::max(worstVerticalMs2, std::abs(accelNavMs2.z()));
            const double w = (j == 0 || j + 1 == cycle.size()) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
            velocityMps += (w * h / 3.0) * accelNavMs2;
            displacementM += (w * h / 3.0 * (tB - run.samples[k].tS)) * accelNavMs2;
        }
        const double errorCm = (100.0 * displacementM - g.displacementCm).norm();
        worstErrorCm = std::max(worstErrorCm, errorCm);

        // Composite Simpson is exact for the cubic a(t) except in the two panels holding
        // the motion edges, where the jerk jumps by 60·L/T³ (s''' = 60 at τ = 0 and 1):
        // an error below jump · (t_b − t_edge) · h²/3 each.
        const double durationS = g.motionEndS - g.motionStartS;
        const double jerkJump = 60.0 * (g.lengthCm / 100.0) / (durationS * durationS * durationS);
        const double boundCm = 100.0 * jerkJump * h * h / 3.0 * ((tB - g.motionStartS) + (tB - g.motionEndS));
        const double allowedCm = toleranceCm > 0.0 ? toleranceCm : boundCm;
        worstBoundCm = std::max(worstBoundCm, boundCm);
        if (errorCm > allowedCm)
            qWarning("stroke %d: error %.3e cm, allowed %.3e cm", g.index, errorCm, allowedCm);
        QVERIFY(errorCm <= allowedCm);
        QVERIFY(boundCm <= allowedCm || toleranceCm > 0.0);
        QVERIFY(velocityMps.norm() < 100.0 * jerkJump * h * h);
    }
    qInfo("%.0f Hz: worst |Δp − truth| %.3e cm over 6 strokes (kink bound up to %.3e cm); worst vertical a_n %.2e m/s²",
          sampleRateHz, worstErrorCm, worstBoundCm, worstVerticalMs2);
    // The motion is horizontal in the navigation frame: the tilt is undone exactly.
    QVERIFY(worstVerticalMs2 < 1e-12);
}

void TestSimulator::restWindowsReadExactlyTheGravityOfTheirTilt_data()
{
    QTest::addColumn<double>("gravityG");
    QTest::newRow("1 g") << 1.0;
    QTest::newRow("local 0.9981 g") << 0.9981;
}

void TestSimulator::restWindowsReadExactlyTheGravityOfTheirTilt()
{
    QFETCH(double, gravityG);
    SimulatorSettings settings = idealSettings();
    settings.strokes = 10;
    settings.tiltStartDeg = 15.0;
    settings.tiltDriftDegPerS = 3.0;
    settings.gravityG = gravityG;
    const Run run = runSimulator(settings);

    std::size_t restSamples = 0;
    double worstG = 0.0;
    double rollMinDeg = 1e9;
    double rollMaxDeg = -1e9;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const SampleTruth& truth = run.truths[k];
        rollMinDeg = std::min(rollMinDeg, truth.tilt.rollRad * kRadToDeg);
        rollMaxDeg = std::max(rollMaxDeg, truth.tilt.rollRad * kRadToDeg);
        if (truth.moving)
            continue;
        ++restSamples;
        QVERIFY(truth.accelNavMs2.isZero(0.0));
        worstG = std::max(worstG, (run.samples[k].accelG - gravityOfTilt(truth.tilt, gravityG)).cwiseAbs().maxCoeff());
    }
    qInfo("%zu rest samples, worst |raw − g(tilt)| %.2e g, roll spans %.2f…%.2f°", restSamples, worstG, rollMinDeg,
          rollMaxDeg);
    QVERIFY(restSamples > run.samples.size() / 2);
    QVERIFY(worstG < 1e-14);
    QVERIFY(rollMaxDeg - rollMinDeg > 1.0);   // the tilt did move, and each rest sample followed it
}

void TestSimulator::quantisedReadingsAreWholeCountsWithinTheRange_data()
{
    QTest::addColumn<double>("lengthCm");
    QTest::addColumn<double>("durationMeanS");
    QTest::addColumn<bool>("expectClipping");
    QTest::newRow("seed experiment") << 3.0 << 0.5735 << false;
    // 5.77·0.4 m/(0.3 s)² ≈ 2.6 g along y: the readings must clip.
    QTest::newRow("violent strokes clip") << 40.0 << 0.3 << true;
}

void TestSimulator::quantisedReadingsAreWholeCountsWithinTheRange()
{
    QFETCH(double, lengthCm);
    QFETCH(double, durationMeanS);
    QFETCH(bool, expectClipping);
    SimulatorSettings settings;
    settings.strokes = 20;
    settings.lengthCm = lengthCm;
    settings.durationMeanS = durationMeanS;
    settings.durationSdS = 0.0;
    settings.durationMinS = 0.1;
    const Run run = runSimulator(settings);

    std::size_t clipped = 0;
    std::size_t notWhole = 0;
    std::size_t outside = 0;
    for (const Sample& s : run.samples) {
        for (int i = 0; i < 3; ++i) {
            const double counts = s.accelG[i] * 64.0;
            notWhole += counts != std::round(counts) ? 1 : 0;
            outside += (s.accelG[i] < -2.0 || s.accelG[i] > 2.0 - 1.0 / 64.0) ? 1 : 0;
            clipped += (s.accelG[i] == -2.0 || s.accelG[i] == 2.0 - 1.0 / 64.0) ? 1 : 0;
        }
    }
    qInfo("%zu samples: %zu values not whole counts, %zu outside ±2 g, %zu at the rails", run.samples.size(), notWhole,
          outside, clipped);
    QCOMPARE(notWhole, std::size_t(0));
    QCOMPARE(outside, std::size_t(0));
    QCOMPARE(clipped > 0, expectClipping);
}

void TestSimulator::quantiseReadingRoundsAndClipsLikeAnEightBitSensor()
{
    const double step = 1.0 / 64.0;
    QCOMPARE(quantiseReading(Vec3(0.015625, 1.0, -0.5), 64.0, 2.0), Vec3(0.015625, 1.0, -0.5));
    QCOMPARE(quantiseReading(Vec3(0.4 * step, 0.6 * step, -1.4 * step), 64.0, 2.0), Vec3(0.0, step, -step));
    // Two's complement, 8 bits: −128…+127 counts.
    QCOMPARE(quantiseReading(Vec3(5.0, -5.0, 1.99), 64.0, 2.0), Vec3(127.0 * step, -2.0, 127.0 * step));
    // ±8 g at 16 counts/g.
    QCOMPARE(quantiseReading(Vec3(9.0, 0.03, 0.04), 16.0, 8.0), Vec3(127.0 / 16.0, 0.0, 0.0625));
    QCOMPARE(quantiseReading(Vec3(0.123, -3.0, 3.0), 0.0, 2.0), Vec3(0.123, -2.0, 2.0));
    QCOMPARE(quantiseReading(Vec3(0.123, -3.0, 30.0), 0.0, 0.0), Vec3(0.123, -3.0, 30.0));
}

void TestSimulator::buttonLagsTheMotionWithinTheConfiguredBounds_data()
{
    QTest::addColumn<double>("lagMeanS");
    QTest::addColumn<double>("lagSdS");
    QTest::addColumn<double>("lagMaxS");
    QTest::newRow("seed-like 100 ± 50 ms") << 0.10 << 0.05 << 0.25;
    QTest::newRow("fixed 200 ms") << 0.20 << 0.0 << 0.25;
    QTest::newRow("slow operator clamped") << 0.30 << 0.10 << 0.20;
}

void TestSimulator::buttonLagsTheMotionWithinTheConfiguredBounds()
{
    QFETCH(double, lagMeanS);
    QFETCH(double, lagSdS);
    QFETCH(double, lagMaxS);
    SimulatorSettings settings;
    settings.strokes = 150;
    settings.seed = 11;
    settings.pressLagMeanS = lagMeanS;
    settings.pressLagSdS = lagSdS;
    settings.releaseLagMeanS = lagMeanS;
    settings.releaseLagSdS = lagSdS;
    settings.lagMaxS = lagMaxS;
    const Run run = runSimulator(settings);
    QCOMPARE(run.strokes.size(), std::size_t(150));

    double pressSum = 0.0;
    double releaseSum = 0.0;
    double pressMin = 1e9;
    double pressMax = -1e9;
    for (const GroundTruthStroke& g : run.strokes) {
        const double pressLag = g.pressS - g.motionStartS;
        const double releaseLag = g.releaseS - g.motionEndS;
        QVERIFY(pressLag >= 0.0 && pressLag <= lagMaxS + 1e-12);
        QVERIFY(releaseLag >= 0.0 && releaseLag <= lagMaxS + 1e-12);
        pressSum += pressLag;
        releaseSum += releaseLag;
        pressMin = std::min(pressMin, pressLag);
        pressMax = std::max(pressMax, pressLag);
    }
    const double pressMean = pressSum / 150.0;
    const double releaseMean = releaseSum / 150.0;
    qInfo("press lag mean %.4f s (%.4f…%.4f), release lag mean %.4f s", pressMean, pressMin, pressMax, releaseMean);
    // The clamped normal's mean, within 4 standard errors (σ/√150) plus the clamp's shift.
    const double expected = std::min(lagMeanS, lagMaxS);
    const double allowed = 4.0 * lagSdS / std::sqrt(150.0) + (lagMeanS > lagMaxS ? lagSdS : 0.0) + 1e-12;
    QVERIFY(std::abs(pressMean - expected) <= allowed);
    QVERIFY(std::abs(releaseMean - expected) <= allowed);
    if (lagMeanS > lagMaxS)
        QVERIFY(std::abs(pressMax - lagMaxS) < 1e-12);

    // Button edges in the samples: the first sample at or after press/release.
    const double h = 1.0 / settings.sampleRateHz;
    std::vector<double> rises;
    std::vector<double> falls;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const bool before = k > 0 && run.samples[k - 1].button;
        if (run.samples[k].button && !before)
            rises.push_back(run.samples[k].tS);
        if (!run.samples[k].button && before)
            falls.push_back(run.samples[k].tS);
        // Held only between the press and release of the stroke whose cycle holds the sample.
        const GroundTruthStroke& g = run.strokes[static_cast<std::size_t>(run.truths[k].strokeIndex)];
        QCOMPARE(run.samples[k].button, run.samples[k].tS >= g.pressS && run.samples[k].tS < g.releaseS);
    }
    QCOMPARE(rises.size(), run.strokes.size());
    QCOMPARE(falls.size(), run.strokes.size());
    for (std::size_t i = 0; i < rises.size(); ++i) {
        QVERIFY(rises[i] >= run.strokes[i].pressS && rises[i] < run.strokes[i].pressS + h);
        QVERIFY(falls[i] >= run.strokes[i].releaseS && falls[i] < run.strokes[i].releaseS + h);
        QVERIFY(rises[i] >= run.strokes[i].motionStartS);
        QVERIFY(falls[i] > run.strokes[i].motionEndS);
    }
}

void TestSimulator::noiseHasTheConfiguredSigma_data()
{
    QTest::addColumn<double>("noiseMg");
    QTest::newRow("1 mg") << 1.0;
    QTest::newRow("4 mg (default)") << 4.0;
    QTest::newRow("10 mg") << 10.0;
}

void TestSimulator::noiseHasTheConfiguredSigma()
{
    QFETCH(double, noiseMg);
    SimulatorSettings settings;   // device errors on: noise is added after them
    settings.strokes = 100;
    settings.noiseMg = noiseMg;
    settings.countsPerG = 0.0;
    settings.rangeG = 0.0;
    const Run run = runSimulator(settings);
    const DeviceErrors& d = run.device;

    std::vector<double> axis[3];
    double cross = 0.0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const Vec3 residualG = run.samples[k].accelG
            - Vec3(d.sensorMatrix * run.truths[k].specificForceBodyG + d.biasG);
        for (int i = 0; i < 3; ++i)
            axis[i].push_back(residualG[i] * 1000.0);
        cross += residualG.x() * residualG.y() * 1.0e6;
    }
    const auto n = static_cast<double>(axis[0].size());
    const double correlationXY = cross / n / (noiseMg * noiseMg);
    // Relative standard error of a standard deviation: 1/√(2n) ≈ 0.4 % for n ≈ 31 000.
    const double relTolerance = 5.0 / std::sqrt(2.0 * n);
    for (int i = 0; i < 3; ++i) {
        double mean = 0.0;
        for (double x : axis[i])
            mean += x;
        mean /= n;
        const double sigma = standardDeviation(axis[i]);
        qInfo("axis %d: σ %.4f mg (set %.1f, ±%.1f %%), mean %.4f mg over %.0f samples", i, sigma, noiseMg,
              100.0 * relTolerance, mean, n);
        QVERIFY(std::abs(sigma / noiseMg - 1.0) < relTolerance);
        QVERIFY(std::abs(mean) < 5.0 * noiseMg / std::sqrt(n));
    }
    qInfo("x–y correlation %.4f", correlationXY);
    QVERIFY(std::abs(correlationXY) < 5.0 / std::sqrt(n));
}

void TestSimulator::deviceErrorsAreAppliedAndTrueCalibrationInvertsThem()
{
    SimulatorSettings settings;
    settings.strokes = 4;
    settings.noiseMg = 0.0;
    settings.countsPerG = 0.0;
    settings.rangeG = 0.0;
    const Run run = runSimulator(settings);
    const DeviceErrors& d = run.device;
    const Calibration cal = d.trueCalibration();
    QCOMPARE(cal.model, CalibrationModel::Full);
    QVERIFY(cal.biasG == d.biasG);
    QVERIFY((cal.matrix * d.sensorMatrix - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-14);
    QVERIFY(d.biasG.cwiseAbs().maxCoeff() > 0.005);   // the errors are really there

    double worstRawG = 0.0;
    double worstCalibratedG = 0.0;
    double worstUncalibratedG = 0.0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const Vec3& f = run.truths[k].specificForceBodyG;
        const Vec3& raw = run.samples[k].accelG;
        worstRawG = std::max(worstRawG, (raw - Vec3(d.sensorMatrix * f + d.biasG)).cwiseAbs().maxCoeff());
        worstCalibratedG = std::max(worstCalibratedG, (cal.apply(raw) - f).cwiseAbs().maxCoeff());
        worstUncalibratedG = std::max(worstUncalibratedG, (raw - f).cwiseAbs().maxCoeff());
    }
    qInfo("device bias (%.4f, %.4f, %.4f) g; worst |raw − (M f + b)| %.1e g, |cal(raw) − f| %.1e g, |raw − f| %.4f g",
          d.biasG.x(), d.biasG.y(), d.biasG.z(), worstRawG, worstCalibratedG, worstUncalibratedG);
    QVERIFY(worstRawG < 1e-14);
    QVERIFY(worstCalibratedG < 1e-14);
    QVERIFY(worstUncalibratedG > 0.01);

    // The calibration of a known device, checked element by element.
    const DeviceErrors known = sampleDevice();
    const Calibration knownCal = known.trueCalibration();
    const Vec3 f(0.3, -0.2, 0.93);
    const Vec3 raw = sampleDeviceMatrix() * f + Vec3(0.04, -0.03, 0.02);
    QVERIFY((knownCal.apply(raw) - f).norm() < 1e-15);
    QVERIFY((knownCal.matrix - sampleDeviceMatrix().inverse()).norm() < 1e-15);
}

void TestSimulator::randomDevicesStayWithinTheirBounds()
{
    std::mt19937_64 rng(3);
    double biasMax = 0.0;
    double scaleMax = 0.0;
    double crossMax = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const DeviceErrors d = randomDevice(rng, 0.05, 0.05, 0.03);
        biasMax = std::max(biasMax, d.biasG.cwiseAbs().maxCoeff());
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                if (r == c)
                    scaleMax = std::max(scaleMax, std::abs(d.sensorMatrix(r, c) - 1.0));
                else
                    crossMax = std::max(crossMax, std::abs(d.sensorMatrix(r, c)));
            }
        }
    }
    qInfo("1000 devices: |bias| ≤ %.5f g, |scale − 1| ≤ %.5f, |cross| ≤ %.5f", biasMax, scaleMax, crossMax);
    QVERIFY(biasMax <= 0.05 && biasMax > 0.049);
    QVERIFY(scaleMax <= 0.05 && scaleMax > 0.049);
    QVERIFY(crossMax <= 0.03 && crossMax > 0.0295);
    const DeviceErrors perfect = randomDevice(rng, 0.0, 0.0, 0.0);
    QVERIFY(perfect.biasG.isZero(0.0));
    QVERIFY(perfect.sensorMatrix == Mat3::Identity());
}

void TestSimulator::tiltDriftsSlowlyAndStaysNearItsStartOverEightHours()
{
    SimulatorSettings settings;
    settings.strokes = 0;
    settings.seed = 5;
    PointerSimulator sim(settings);
    const auto eightHours = static_cast<std::size_t>(8.0 * 3600.0 * settings.sampleRateHz);
    Sample s;
    SampleTruth truth;
    QVERIFY(sim.next(s, truth));
    const Tilt start = truth.tilt;
    Tilt previous = truth.tilt;
    double worstStepDegPerS = 0.0;
    double worstFromStartDeg = 0.0;
    double sumSquaresDeg2 = 0.0;
    const auto began = std::chrono::steady_clock::now();
    for (std::size_t k = 1; k < eightHours; ++k) {
        QVERIFY(sim.next(s, truth));
        const double stepDeg = std::max(std::abs(truth.tilt.rollRad - previous.rollRad),
                                        std::abs(truth.tilt.pitchRad - previous.pitchRad)) * kRadToDeg;
        worstStepDegPerS = std::max(worstStepDegPerS, stepDeg * settings.sampleRateHz);
        const double fromStartDeg = std::max(std::abs(truth.tilt.rollRad - start.rollRad),
                                             std::abs(truth.tilt.pitchRad - start.pitchRad)) * kRadToDeg;
        worstFromStartDeg = std::max(worstFromStartDeg, fromStartDeg);
        sumSquaresDeg2 += fromStartDeg * fromStartDeg;
        previous = truth.tilt;
    }
    const double elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    double worstStrokeTiltChangeDeg = 0.0;
    for (const GroundTruthStroke& g : sim.strokes()) {
        worstStrokeTiltChangeDeg = std::max(worstStrokeTiltChangeDeg,
                                            std::max(std::abs(g.tiltAtEnd.rollRad - g.tiltAtStart.rollRad),
                                                     std::abs(g.tiltAtEnd.pitchRad - g.tiltAtStart.pitchRad)) * kRadToDeg);
    }
    qInfo("8 h (%zu samples, %zu strokes) in %.2f s: tilt rate ≤ %.3f °/s, RMS drift from start %.2f°, worst %.2f°, "
          "worst change across a stroke %.3f°",
          eightHours, sim.strokes().size(), elapsedS, worstStepDegPerS,
          std::sqrt(sumSquaresDeg2 / static_cast<double>(eightHours)), worstFromStartDeg, worstStrokeTiltChangeDeg);
    // Rate = drift·U(−1, 1) − deviation/30 s, the deviation from the start (= the centre).
    const double rateBoundDegPerS = settings.tiltDriftDegPerS + worstFromStartDeg / settings.tiltReversionS;
    QVERIFY(worstStepDegPerS <= rateBoundDegPerS + 1e-9);
    // The mean reversion keeps the support's tilt near its start (stationary σ ≈ 2°).
    QVERIFY(worstFromStartDeg < 12.0);
    QVERIFY(worstFromStartDeg > 1.0);
    QVERIFY(worstStrokeTiltChangeDeg <= rateBoundDegPerS * settings.durationMaxS + 1e-9);
    QVERIFY(worstStrokeTiltChangeDeg > 0.1);
}

void TestSimulator::unboundedSimulatorKeepsProducingStrokes()
{
    SimulatorSettings settings;
    settings.strokes = 0;
    PointerSimulator sim(settings);
    Sample s;
    const auto tenMinutes = static_cast<std::size_t>(600.0 * settings.sampleRateHz);
    for (std::size_t k = 0; k < tenMinutes; ++k)
        QVERIFY(sim.next(s));
    // A cycle lasts rest + motion + rest: between 0.7 + 0.25 + 0.7 s and 1.3 + 1.2 + 1.3 s.
    const std::size_t n = sim.strokes().size();
    qInfo("unbounded: %zu strokes in 600 s", n);
    QVERIFY(n >= static_cast<std::size_t>(600.0 / 3.8) && n <= static_cast<std::size_t>(600.0 / 1.65) + 1);

    settings.strokes = 3;
    PointerSimulator bounded(settings);
    std::size_t count = 0;
    double lastS = 0.0;
    while (bounded.next(s)) {
        ++count;
        lastS = s.tS;
    }
    QCOMPARE(bounded.strokes().size(), std::size_t(3));
    QVERIFY(lastS > bounded.strokes().back().releaseS);
    QVERIFY(!bounded.next(s));
    QCOMPARE(count, static_cast<std::size_t>(std::llround(lastS * settings.sampleRateHz)) + 1);
}

void TestSimulator::calibrationRecordingHoldsStillPosesNearTheRequestedDirections_data()
{
    QTest::addColumn<bool>("twelvePoses");
    QTest::addColumn<bool>("randomDeviceErrors");
    QTest::newRow("six axis poses, known device") << false << false;
    QTest::newRow("six axis poses, random device") << false << true;
    QTest::newRow("twelve poses, known device") << true << false;
}

void TestSimulator::calibrationRecordingHoldsStillPosesNearTheRequestedDirections()
{
    QFETCH(bool, twelvePoses);
    QFETCH(bool, randomDeviceErrors);
    CalibrationRecordingSettings settings;
    settings.seed = 9;
    if (twelvePoses)
        settings.poseDirections = twelvePoseDirections();
    std::mt19937_64 rng(17);
    const DeviceErrors device = randomDeviceErrors ? randomDevice(rng, 0.05, 0.05, 0.03) : sampleDevice();
    const Calibration cal = device.trueCalibration();
    const CalibrationRecording rec = simulateCalibrationSession(device, settings);

    const std::size_t poseCount = twelvePoses ? 12 : 6;
    QCOMPARE(rec.poses.size(), poseCount);
    const double periodS = settings.holdS + settings.transitionS;
    const double totalS = static_cast<double>(poseCount) * periodS - settings.transitionS;
    QCOMPARE(rec.samples.size(), static_cast<std::size_t>(std::ceil(totalS * settings.sampleRateHz)));
    for (std::size_t k = 0; k < rec.samples.size(); ++k)
        QCOMPARE(rec.samples[k].tS, static_cast<double>(k) / settings.sampleRateHz);
    const std::vector<Sample> plain = simulateCalibrationRecording(device, settings);
    QCOMPARE(plain.size(), rec.samples.size());
    QVERIFY(plain.back().accelG == rec.samples.back().accelG);

    const Vec3 sixDefault[6] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitZ()};
    std::vector<Vec3> stillMeanCal(poseCount, Vec3::Zero());
    double worstAngleDeg = 0.0;
    double worstNormMg = 0.0;
    double worstDeviceMg = 0.0;
    double stdMinMg = 1e9;
    double stdMaxMg = 0.0;
    double runMinS = 1e9;
    double runMaxS = 0.0;
    for (std::size_t i = 0; i < poseCount; ++i) {
        const SimulatedPose& pose = rec.poses[i];
        const Vec3 ideal = twelvePoses ? settings.poseDirections[i].normalized() : sixDefault[i];
        QVERIFY((pose.directionBody - ideal).norm() < 1e-15);
        QCOMPARE(pose.stillStartS, static_cast<double>(i) * periodS);
        QCOMPARE(pose.stillEndS - pose.stillStartS, settings.holdS);

        std::vector<double> axis[3];
        Vec3 rawSum = Vec3::Zero();
        std::size_t first = rec.samples.size();
        std::size_t last = 0;
        for (std::size_t k = 0; k < rec.samples.size(); ++k) {
            const double tS = rec.samples[k].tS;
            if (tS < pose.stillStartS || tS >= pose.stillEndS)
                continue;
            first = std::min(first, k);
            last = k;
            rawSum += rec.samples[k].accelG;
            for (int a = 0; a < 3; ++a)
                axis[a].push_back(rec.samples[k].accelG[a] * 1000.0);
        }
        const double count = static_cast<double>(axis[0].size());
        QVERIFY(std::abs(count - settings.holdS * settings.sampleRateHz) <= 1.0);
        const Vec3 meanRaw = rawSum / count;
        const Vec3 meanCal = cal.apply(meanRaw);
        stillMeanCal[i] = meanCal;
        // Held within the tremor bound of the requested direction, at 1 g.
        const double angleDeg = std::acos(std::clamp(meanCal.normalized().dot(ideal), -1.0, 1.0)) * kRadToDeg;
        worstAngleDeg = std::max(worstAngleDeg, angleDeg);
        worstNormMg = std::max(worstNormMg, std::abs(meanCal.norm() - settings.gravityG) * 1000.0);
        // The raw window is what the device reads of the true force (quantisation with
        // 4 mg noise leaves the mean within about 1 mg).
        const Vec3 expectedRaw = device.sensorMatrix * pose.meanForceBodyG + device.biasG;
        worstDeviceMg = std::max(worstDeviceMg, (meanRaw - expectedRaw).cwiseAbs().maxCoeff() * 1000.0);
        QVERIFY(std::abs(pose.meanForceBodyG.norm() - settings.gravityG) < 1e-4);
        for (int a = 0; a < 3; ++a) {
            const double sd = standardDeviation(axis[a]);
            stdMinMg = std::min(stdMinMg, sd);
            stdMaxMg = std::max(stdMaxMg, sd);
        }

        // A plain detector: from the middle of the window outwards while the calibrated
        // reading stays within 40 mg (10σ of the noise) of the still mean.
        std::size_t lo = (first + last) / 2;
        std::size_t hi = lo;
        const auto near = [&](std::size_t k) { return (cal.apply(rec.samples[k].accelG) - meanCal).norm() < 0.040; };
        while (lo > 0 && near(lo - 1))
            --lo;
        while (hi + 1 < rec.samples.size() && near(hi + 1))
            ++hi;
        QVERIFY(lo <= first && hi >= last);   // the whole window is still
        const bool inner = i > 0 && i + 1 < poseCount;
        if (inner) {
            const double runS = static_cast<double>(hi - lo + 1) / settings.sampleRateHz;
            runMinS = std::min(runMinS, runS);
            runMaxS = std::max(runMaxS, runS);
        }
    }
    qInfo("%zu poses: mean within %.3f° of the ideal (tremor bound %.1f°), |mean| − 1 g ≤ %.2f mg, raw mean − (M f + b) ≤ "
          "%.2f mg, per-axis σ %.2f…%.2f mg, detected still runs %.2f…%.2f s (hold %.1f s)",
          poseCount, worstAngleDeg, settings.handTremorDeg, worstNormMg, worstDeviceMg, stdMinMg, stdMaxMg, runMinS,
          runMaxS, settings.holdS);
    QVERIFY(worstAngleDeg < settings.handTremorDeg + 0.2);
    QVERIFY(worstAngleDeg > 0.05);   // a hand does not hold the ideal exactly
    QVERIFY(worstNormMg < 3.0);
    QVERIFY(worstDeviceMg < 2.5);
    // 4 mg noise through a 15.6 mg step: on a level σ ≈ 15.6·√(2·P(z > 1.95)) ≈ 3.5 mg, midway
    // between two levels the reading toggles and σ ≈ half a step, 7.8 mg; the 0.2° wobble adds ≤ 1.8 mg rms.
    QVERIFY(stdMinMg > 2.5);
    QVERIFY(stdMaxMg < 9.0);
    // Still runs barely longer than the hold: the turns leave the pose within 0.3 s.
    QVERIFY(runMinS >= settings.holdS);
    QVERIFY(runMaxS <= settings.holdS + 2.0 * 0.3);

    // Mid-transition the pointer is far from both poses it joins.
    double nearestMg = 1e9;
    for (std::size_t i = 0; i + 1 < poseCount; ++i) {
        const double midS = static_cast<double>(i) * periodS + settings.holdS + settings.transitionS / 2.0;
        const auto k = static_cast<std::size_t>(std::llround(midS * settings.sampleRateHz));
        const Vec3 f = cal.apply(rec.samples[k].accelG);
        nearestMg = std::min({nearestMg, (f - stillMeanCal[i]).norm() * 1000.0, (f - stillMeanCal[i + 1]).norm() * 1000.0});
    }
    qInfo("mid-transition: at least %.0f mg from both neighbouring poses", nearestMg);
    QVERIFY(nearestMg > 250.0);

    // Without the device errors the raw means would be wrong: they are applied.
    if (!randomDeviceErrors && !twelvePoses) {
        const Vec3 rawXPlus = device.sensorMatrix * rec.poses[0].meanForceBodyG + device.biasG;
        QVERIFY(std::abs(rawXPlus.x() - 1.08) < 0.02);   // 1.04 scale + 0.04 bias
    }
}

void TestSimulator::calibrationRecordingIsDeterministicAndRejectsDegenerateInput()
{
    const DeviceErrors device = sampleDevice();
    CalibrationRecordingSettings settings;
    const std::vector<Sample> a = simulateCalibrationRecording(device, settings);
    const std::vector<Sample> b = simulateCalibrationRecording(device, settings);
    QCOMPARE(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        QVERIFY(a[k].accelG == b[k].accelG);
    settings.seed = 2;
    const std::vector<Sample> c = simulateCalibrationRecording(device, settings);
    QVERIFY(c[10].accelG != a[10].accelG || c[100].accelG != a[100].accelG);

    CalibrationRecordingSettings bad;
    bad.poseDirections = {Vec3::Zero(), Vec3(std::nan(""), 0.0, 1.0)};
    QVERIFY(simulateCalibrationSession(device, bad).samples.empty());
    bad = CalibrationRecordingSettings();
    bad.sampleRateHz = 0.0;
    QVERIFY(simulateCalibrationRecording(device, bad).empty());
    bad = CalibrationRecordingSettings();
    bad.holdS = 0.0;
    bad.transitionS = 0.0;
    QVERIFY(simulateCalibrationRecording(device, bad).empty());

    SimulatorSettings noRate;
    noRate.sampleRateHz = 0.0;
    PointerSimulator sim(noRate);
    Sample s;
    QVERIFY(!sim.next(s));
    QVERIFY(sim.strokes().empty());
}

void TestSimulator::imuAtRestTheAccelerometerReadsOneGAndTheGyroItsBias()
{
    ImuPointerSettings settings;
    settings.base.seed = 5;
    settings.base.strokes = 2;
    const ImuRun run = runImuSimulator(settings);
    ImuPointerSimulator sim(settings);
    const Calibration exact = sim.device().trueCalibration();
    // The first rest: at least firstRestS still, 1.5 s of it well clear of any press.
    std::vector<double> magnitudeG;
    Vec3 gyroMinusBias = Vec3::Zero();
    std::vector<double> gyroX;
    std::size_t n = 0;
    for (std::size_t k = 0; k < run.samples.size() && run.samples[k].tS < 1.5; ++k) {
        QVERIFY(run.samples[k].hasGyro);
        QVERIFY(!run.truths[k].moving && !run.truths[k].turningAboutTip);
        QVERIFY(run.truths[k].rateBodyRadS.norm() == 0.0);
        const Vec3 corrected = exact.matrix * (run.samples[k].accelG - exact.biasG);
        magnitudeG.push_back(corrected.norm());
        gyroMinusBias += run.samples[k].gyroDps - run.truths[k].gyroBiasDps;
        gyroX.push_back(run.samples[k].gyroDps.x());
        ++n;
    }
    QCOMPARE(n, std::size_t(300));
    double mean = 0.0;
    for (double m : magnitudeG)
        mean += m;
    mean /= static_cast<double>(n);
    // 2 mg noise per axis: the mean of 300 magnitudes is within 1 mg of 1 g (5σ ≈ 0.6 mg).
    QVERIFY2(std::abs(mean - 1.0) < 1.0e-3, qPrintable(QString::number(mean, 'g', 10)));
    QVERIFY(standardDeviation(magnitudeG) > 1.0e-3 && standardDeviation(magnitudeG) < 3.5e-3);
    // The gyro's mean minus its bias: 0.07 °/s noise and 1/16.4 °/s counts over 300 samples,
    // 5σ ≈ 0.021 °/s.
    gyroMinusBias /= static_cast<double>(n);
    QVERIFY2(gyroMinusBias.cwiseAbs().maxCoeff() < 0.025, qPrintable(QString::number(gyroMinusBias.norm())));
    QVERIFY(std::abs(run.truths.front().gyroBiasDps.x() - run.gyro.biasDps.x()) < 1e-15);
    QVERIFY(run.gyro.biasDps.cwiseAbs().maxCoeff() <= settings.gyro.biasMaxDps);
    const double sd = standardDeviation(gyroX);
    QVERIFY2(sd > 0.06 && sd < 0.085, qPrintable(QString::number(sd)));
}

void TestSimulator::imuGyroIntegralOverATurnAboutTheTipIsTheTrueTurn()
{
    ImuPointerSettings settings = idealImuSettings(2);
    settings.drawTurnMaxDeg = 0.0;
    settings.tipTurnMinDeg = 120.0;
    settings.tipTurnMaxDeg = 120.0;
    const ImuRun run = runImuSimulator(settings);
    const double dtS = 1.0 / settings.base.sampleRateHz;
    Vec3 integralDeg = Vec3::Zero();
    std::size_t first = run.samples.size();
    std::size_t last = 0;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
        if (!run.truths[k].turningAboutTip)
            continue;
        first = std::min(first, k);
        last = k;
        integralDeg += run.samples[k].gyroDps * dtS;
        // The tip is still, the sensor on a horizontal circle about it.
        QVERIFY((run.truths[k].tipPositionNavM - run.truths[first].tipPositionNavM).norm() < 1e-15);
        QVERIFY(std::abs(run.truths[k].sensorPositionNavM.z() - run.truths[first].sensorPositionNavM.z()) < 1e-12);
        QVERIFY(std::abs((run.truths[k].sensorPositionNavM - run.truths[k].tipPositionNavM).norm()
                         - run.tipOffsetCm.norm() / 100.0) < 1e-12);
    }
    QVERIFY(last > first + 150);   // 1–2 s at 200 Hz
    // The rate is zero at both ends (minimum jerk), so the rectangle sum is the trapezoid's.
    QVERIFY2(std::abs(integralDeg.norm() - 120.0) < 0.01, qPrintable(QString::number(integralDeg.norm(), 'g', 10)));
    // About the vertical: the body axis of the integral is the vertical seen from the body.
    const Vec3 upBody = run.truths[first].qBodyToNav.conjugate() * Vec3::UnitZ();
    QVERIFY(std::abs(std::abs(integralDeg.normalized().dot(upBody)) - 1.0) < 1e-9);
    // The true turn: the heading changed by ±120° from the end of stroke 0 to that of stroke 1.
    const double change = std::remainder(*run.strokes[1].headingEndDeg - *run.strokes[0].headingEndDeg, 360.0);
    QVERIFY2(std::abs(std::abs(change) - 120.0) < 1e-9, qPrintable(QString::number(change, 'g', 12)));
    QVERIFY(std::abs(integralDeg.dot(upBody) - change) < 0.01);
}

void TestSimulator::imuTipPathEndsWhereTheGroundTruthSays()
{
    const ImuPointerSettings settings = *imuScenarioSettings("imu-square", 7, 4);
    const ImuRun run = runImuSimulator(settings);
    QCOMPARE(run.strokes.size(), std::size_t(4));
    const Vec3 rM = run.tipOffsetCm / 100.0;
    QVERIFY(rM.norm() >= 0.08 && rM.norm() <= 0.15);
    // The reference: the tip at the origin, body x horizontal along nav x.
    QVERIFY(run.truths.front().tipPositionNavM.norm() == 0.0);
    QVERIFY(std::abs(headingDeg(run.truths.front().qBodyToNav)) < 1e-12);
    for (const GroundTruthStroke& g : run.strokes) {
        QVERIFY(g.tipEndCm && g.headingEndDeg && g.orientationEnd);
        std::size_t k = 0;
        while (k < run.samples.size() && run.samples[k].tS < g.motionEndS)
            ++k;
        QVERIFY(k < run.samples.size());
        const ImuSampleTruth& t = run.truths[k];
        const Vec3 tipM = t.sensorPositionNavM + t.qBodyToNav.toRotationMatrix() * rM;
        QVERIFY2((tipM * 100.0 - *g.tipEndCm).norm() < 1e-10, qPrintable(QString::number((tipM * 100.0 - *g.tipEndCm).norm())));
        QVERIFY(t.qBodyToNav.angularDistance(*g.orientationEnd) < 1e-12);
        QVERIFY(std::abs(headingDeg(t.qBodyToNav) - *g.headingEndDeg) < 1e-9);
        QVERIFY(std::abs(g.displacementCm.norm() - g.lengthCm) < 1e-12);
    }
    // A closed square: the last stroke ends at the start.
    QVERIFY(run.strokes.back().tipEndCm->norm() < 1e-12);
    // The pointer turned: some stroke ends more than 20° from the start heading.
    double largest = 0.0;
    for (const GroundTruthStroke& g : run.strokes)
        largest = std::max(largest, std::abs(*g.headingEndDeg));
    QVERIFY(largest > 20.0);
}

void TestSimulator::imuAccelerometerReadsTheSecondDerivativeOfTheSensorPosition()
{
    ImuPointerSettings settings = idealImuSettings(4);
    settings.drawTurnMinDeg = 20.0;
    settings.drawTurnMaxDeg = 30.0;
    // Sampled finely: the jerk jumps where a motion or a turn starts and ends, where a
    // central difference errs by about h times the jump.
    settings.base.sampleRateHz = 4000.0;
    const ImuRun run = runImuSimulator(settings);
    const double dtS = 1.0 / settings.base.sampleRateHz;
    double worstMs2 = 0.0;
    double peakMs2 = 0.0;
    for (std::size_t k = 1; k + 1 < run.samples.size(); ++k) {
        const Vec3 secondDifference = (run.truths[k + 1].sensorPositionNavM - 2.0 * run.truths[k].sensorPositionNavM
                                       + run.truths[k - 1].sensorPositionNavM) / (dtS * dtS);
        // docs/pipeline.md §1: a_n = C f_b − [0, 0, g]
        const Vec3 fromAccelerometer = (run.truths[k].qBodyToNav.toRotationMatrix() * run.samples[k].accelG - Vec3::UnitZ())
            * kStandardGravityMs2;
        worstMs2 = std::max(worstMs2, (secondDifference - fromAccelerometer).norm());
        peakMs2 = std::max(peakMs2, fromAccelerometer.norm());
    }
    // h²/12 times the fourth derivative, h/4 times a jump of the jerk: under 5 mm/s² here.
    QVERIFY2(worstMs2 < 0.005, qPrintable(QString::number(worstMs2)));
    QVERIFY(peakMs2 > 0.5);
}

void TestSimulator::imuPureRotationAboutTheTipReadsTheLeverArmForce()
{
    ImuPointerSettings settings = idealImuSettings(2);
    settings.drawTurnMaxDeg = 0.0;
    settings.tipTurnMinDeg = 150.0;
    settings.tipTurnMaxDeg = 150.0;
    settings.base.sampleRateHz = 4000.0;   // for the central difference below
    const ImuRun run = runImuSimulator(settings);
    const Vec3 rM = run.tipOffsetCm / 100.0;
    const double dtS = 1.0 / settings.base.sampleRateHz;
    std::size_t checked = 0;
    double largestLeverG = 0.0;
    for (std::size_t k = 1; k + 1 < run.samples.size(); ++k) {
        if (!run.truths[k].turningAboutTip)
            continue;
        const Vec3 omega = run.samples[k].gyroDps * kDegToRad;   // an ideal gyro reads ω
        const Vec3 alpha = run.truths[k].angularAccelBodyRadS2;
        // α is dω/dt: the gyro's central difference agrees to h/4 times a jump of dα/dt.
        const Vec3 alphaDifference = (run.samples[k + 1].gyroDps - run.samples[k - 1].gyroDps) * kDegToRad / (2.0 * dtS);
        QVERIFY2((alphaDifference - alpha).norm() < 0.005, qPrintable(QString::number((alphaDifference - alpha).norm())));
        const Mat3 bodyToNav = run.truths[k].qBodyToNav.toRotationMatrix();
        const Vec3 leverG = -(alpha.cross(rM) + omega.cross(omega.cross(rM))) / kStandardGravityMs2;
        const Vec3 expected = leverG + bodyToNav.transpose() * Vec3::UnitZ();
        QVERIFY2((run.samples[k].accelG - expected).norm() < 1e-12,
                 qPrintable(QString::number((run.samples[k].accelG - expected).norm())));
        largestLeverG = std::max(largestLeverG, leverG.norm());
        ++checked;
    }
    QVERIFY(checked > 3000);
    QVERIFY(largestLeverG > 0.01);   // the lever arm is felt: not a trivial check
}

void TestSimulator::imuSameSeedGivesTheSameSessionAndOtherSeedsDiffer()
{
    const ImuPointerSettings settings = *imuScenarioSettings("imu-pentagon", 3, 5);
    const ImuRun a = runImuSimulator(settings);
    const ImuRun b = runImuSimulator(settings);
    QCOMPARE(a.samples.size(), b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
        QVERIFY(a.samples[k].tS == b.samples[k].tS && a.samples[k].accelG == b.samples[k].accelG
                && a.samples[k].gyroDps == b.samples[k].gyroDps && a.samples[k].button == b.samples[k].button);
    }
    const ImuRun c = runImuSimulator(*imuScenarioSettings("imu-pentagon", 4, 5));
    QVERIFY(c.samples.size() != a.samples.size() || c.samples[500].gyroDps != a.samples[500].gyroDps);
    // The button is pressed once per stroke and released before the turn about the tip.
    for (const GroundTruthStroke& g : a.strokes)
        QVERIFY(g.releaseS > g.pressS + 0.09);
    for (std::size_t k = 0; k < a.samples.size(); ++k)
        QVERIFY(!(a.samples[k].button && a.truths[k].turningAboutTip));
}

void TestSimulator::imuCalibrationRecordingStillPosesReadTheGyroBias()
{
    ImuPointerSettings settings;
    const ImuPointerSimulator sim(settings);
    CalibrationRecordingSettings recording = imuCalibrationRecordingSettings(settings, CalibrationModel::SixPosition);
    const CalibrationRecording rec = simulateImuCalibrationSession(sim.device(), sim.gyro(), settings.gyro, recording);
    QCOMPARE(rec.poses.size(), std::size_t(6));
    QVERIFY(!rec.samples.empty() && rec.samples.front().hasGyro);
    // The hand's slow wobble turns by at most 0.28° within a 3 s hold (under 0.1 °/s on
    // average), the noise and the walk add under 0.02 °/s.
    const Vec3 mean = meanGyroOverStillPoses(rec);
    QVERIFY2((mean - sim.gyro().biasDps).cwiseAbs().maxCoeff() < 0.06,
             qPrintable(QString::number((mean - sim.gyro().biasDps).norm())));
    // The turns between poses are seen by the gyro: over the first one it turns by 90°.
    double turnDeg = 0.0;
    for (const Sample& s : rec.samples)
        if (s.tS >= rec.poses[0].stillEndS && s.tS < rec.poses[1].stillStartS)
            turnDeg += (s.gyroDps - sim.gyro().biasDps).norm() / recording.sampleRateHz;
    QVERIFY2(turnDeg > 85.0, qPrintable(QString::number(turnDeg)));
}

void TestSimulator::imuPivotRecordingKeepsTheTipStillWhileSweepingTwoAxes()
{
    const ImuPointerSettings settings = idealImuSettings(1);
    const ImuPointerSimulator sim(settings);
    PivotRecordingSettings pivot = imuPivotRecordingSettings(settings);
    pivot.noiseMg = 0.0;
    pivot.countsPerG = 0.0;
    pivot.rangeG = 0.0;
    const std::vector<Sample> samples = simulatePivotRecording(sim.device(), sim.gyro(), settings.gyro, sim.tipOffsetCm(), pivot);
    const double dtS = 1.0 / pivot.sampleRateHz;
    QCOMPARE(samples.size(), static_cast<std::size_t>(std::llround((pivot.restStartS + pivot.sweepS + pivot.restEndS) / dtS)));
    // Integrate the gyro into the body's turn since the start and check the accelerometer
    // against the lever-arm force of a still tip, with α from the gyro's differences.
    const Vec3 rM = sim.tipOffsetCm() / 100.0;
    const Vec3 upAtStart = samples.front().accelG;
    QVERIFY(std::abs(upAtStart.norm() - 1.0) < 1e-12);
    Eigen::Quaterniond turned = Eigen::Quaterniond::Identity();   // body now to body at the start
    double largestTurnDeg = 0.0;
    double worstG = 0.0;
    Vec3 axisSwing = Vec3::Zero();
    for (std::size_t k = 1; k + 1 < samples.size(); ++k) {
        const Vec3 omegaMid = 0.5 * (samples[k - 1].gyroDps + samples[k].gyroDps) * kDegToRad;
        if (omegaMid.norm() > 0.0)
            turned = turned * Eigen::Quaterniond(Eigen::AngleAxisd(omegaMid.norm() * dtS, omegaMid.normalized()));
        largestTurnDeg = std::max(largestTurnDeg, 2.0 * std::acos(std::min(1.0, std::abs(turned.w()))) * kRadToDeg);
        const Vec3 omega = samples[k].gyroDps * kDegToRad;
        const Vec3 alpha = (samples[k + 1].gyroDps - samples[k - 1].gyroDps) * kDegToRad / (2.0 * dtS);
        const Vec3 expected = turned.conjugate() * upAtStart - (alpha.cross(rM) + omega.cross(omega.cross(rM))) / kStandardGravityMs2;
        worstG = std::max(worstG, (samples[k].accelG - expected).norm());
        // How far the pointer's axis (sensor to tip) swung, per axis of the start's body frame.
        axisSwing = axisSwing.cwiseMax((turned * rM.normalized() - rM.normalized()).cwiseAbs());
    }
    QVERIFY2(worstG < 2e-3, qPrintable(QString::number(worstG)));
    QVERIFY2(largestTurnDeg > 20.0 && largestTurnDeg < 60.0, qPrintable(QString::number(largestTurnDeg)));
    // Two independent axes: the pointer's axis swings in two directions, not one.
    std::vector<double> swing{axisSwing.x(), axisSwing.y(), axisSwing.z()};
    std::sort(swing.begin(), swing.end());
    QVERIFY2(swing[1] > 0.2, qPrintable(QString::number(swing[1])));
    // Still at both ends.
    QVERIFY(samples.front().gyroDps.norm() == 0.0 && samples.back().gyroDps.norm() == 0.0);
}

QTEST_APPLESS_MAIN(TestSimulator)
#include "tst_simulator.moc"
