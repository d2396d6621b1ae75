// Unit tests of the stroke uncertainty (seed ch. 5 error model): each term against its
// closed form for chosen inputs, and the noise term against the pipeline's own ZVC and
// double integration.

#include "dsp/error_model.h"
#include "dsp/integrator.h"
#include "dsp/zvc.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using accelnav::dsp::ErrorModelInputs;
using accelnav::dsp::UncertaintyBreakdown;
using accelnav::dsp::Vec3;

namespace {

constexpr double kG = accelnav::dsp::kStandardGravityMs2;
constexpr double kDeg = std::numbers::pi / 180.0;

UncertaintyBreakdown run(const ErrorModelInputs& in, double& totalCm)
{
    totalCm = -1.0;
    return accelnav::dsp::estimateUncertainty(in, totalCm);
}

double rss(const UncertaintyBreakdown& u)
{
    return std::sqrt(u.noiseCm * u.noiseCm + u.tiltCm * u.tiltCm + u.biasCm * u.biasCm
                     + u.segmentationCm * u.segmentationCm + u.resolutionCm * u.resolutionCm
                     + u.quantisationCm * u.quantisationCm);
}

} // namespace

class TestErrorModel final : public QObject {
    Q_OBJECT

private slots:
    void zeroInputsGiveZero();
    void noiseTermIsTheBrownianBridgeVariance();
    void noiseTermMatchesZvcAndDoubleTrapezoid();
    void tiltTermIsAQuarterOfTheTiltChangeOverEight();
    void biasTermIsTheRestMeanUncertaintyOverSix_data();
    void biasTermIsTheRestMeanUncertaintyOverSix();
    void segmentationTermGrowsWithTheSquareOfTheLag_data();
    void segmentationTermGrowsWithTheSquareOfTheLag();
    void resolutionTermAppearsOnlyBelowTheVisibilityLimit_data();
    void resolutionTermAppearsOnlyBelowTheVisibilityLimit();
    void totalIsTheRootSumOfSquares();
    void turnShapeDifferenceIsTheIntegralOfTheTwoPaths();
    void turnPathTermIsTheRestOfTheShapeDifference();
    void quantisationTermIsTheUnditheredLevelBias();
};

void TestErrorModel::zeroInputsGiveZero()
{
    double total = 0.0;
    const UncertaintyBreakdown u = run(ErrorModelInputs{}, total);
    QCOMPARE(u.noiseCm, 0.0);
    QCOMPARE(u.tiltCm, 0.0);
    QCOMPARE(u.biasCm, 0.0);
    QCOMPARE(u.segmentationCm, 0.0);
    QCOMPARE(u.resolutionCm, 0.0);
    QCOMPARE(total, 0.0);
}

// q = σ²·dt; end position of a Brownian bridge integrated over T: variance q·T³/12.
// σ = 0.04 m/s², 120 Hz, T = 0.6 s: 100·√(0.0016/120 · 0.216/12) = 100·√2.4e-7 = 0.0489898 cm.
void TestErrorModel::noiseTermIsTheBrownianBridgeVariance()
{
    ErrorModelInputs in;
    in.noiseAxisMs2 = 0.04;
    in.integrationDurationS = 0.6;
    in.motionDurationS = 0.5;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY2(std::abs(u.noiseCm - 0.0489898) < 1e-7, qPrintable(QString::number(u.noiseCm, 'g', 10)));
    // Doubling T multiplies it by 2^1.5; doubling σ by 2.
    ErrorModelInputs longer = in;
    longer.integrationDurationS = 1.2;
    QVERIFY(std::abs(run(longer, total).noiseCm - u.noiseCm * std::pow(2.0, 1.5)) < 1e-12);
    ErrorModelInputs noisier = in;
    noisier.noiseAxisMs2 = 0.08;
    QVERIFY(std::abs(run(noisier, total).noiseCm - 2.0 * u.noiseCm) < 1e-12);
}

// The term must describe what the pipeline does: constant ZVC (eq. 3.19) and a double
// trapezoid are linear, so the end position is Σ w_i·a_i and its variance under white
// noise is exactly σ²·Σ w_i²; the weights come from feeding unit impulses through
// ZeroVelocityCompensator and Integrator. Discretisation keeps the two within a few %.
void TestErrorModel::noiseTermMatchesZvcAndDoubleTrapezoid()
{
    constexpr double kRateHz = 120.0;
    constexpr std::size_t kSamples = 73;   // T = 72 periods = 0.6 s
    const double sigma = 0.04;
    accelnav::dsp::ZeroVelocityCompensator zvc({accelnav::dsp::ZvcMode::Constant, accelnav::dsp::IntegratorKind::Trapezoid, kRateHz});
    accelnav::dsp::Integrator position({accelnav::dsp::IntegratorKind::Trapezoid, kRateHz});
    double sumW2 = 0.0;
    std::vector<Vec3> a(kSamples);
    std::vector<Vec3> compensated;
    std::vector<Vec3> velocityRaw;
    std::vector<Vec3> velocity;
    std::vector<Vec3> p;
    for (std::size_t i = 0; i < kSamples; ++i) {
        std::fill(a.begin(), a.end(), Vec3::Zero());
        a[i] = Vec3(1.0, 0.0, 0.0);
        zvc.process(a, {0, 0}, {0, kSamples}, {kSamples, kSamples}, compensated, velocityRaw, velocity);
        position.integrate(velocity, p);
        sumW2 += p.back().x() * p.back().x();
    }
    const double pipelineCm = 100.0 * sigma * std::sqrt(sumW2);

    ErrorModelInputs in;
    in.noiseAxisMs2 = sigma;
    in.integrationDurationS = static_cast<double>(kSamples - 1) / kRateHz;
    in.motionDurationS = in.integrationDurationS;
    in.sampleRateHz = kRateHz;
    double total = 0.0;
    const double modelCm = run(in, total).noiseCm;
    qInfo("noise through ZVC and double trapezoid: %.5f cm, error model %.5f cm", pipelineCm, modelCm);
    QVERIFY2(std::abs(pipelineCm / modelCm - 1.0) < 0.05, qPrintable(QString::number(pipelineCm / modelCm)));
}

// g·sin(Δ/4)·T²/8: Δ = 2°, T = 0.6 s: 100·9.80665·sin 0.5°·0.36/8 = 0.385101 cm.
void TestErrorModel::tiltTermIsAQuarterOfTheTiltChangeOverEight()
{
    ErrorModelInputs in;
    in.tiltChangeRad = 2.0 * kDeg;
    in.integrationDurationS = 0.6;
    in.motionDurationS = 0.5;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY2(std::abs(u.tiltCm - 0.385101) < 1e-6, qPrintable(QString::number(u.tiltCm, 'g', 10)));
    QVERIFY(std::abs(u.tiltCm - 100.0 * kG * std::sin(0.5 * kDeg) * 0.36 / 8.0) < 1e-12);
    QCOMPARE(u.noiseCm, 0.0);
    QCOMPARE(u.biasCm, 0.0);
}

// (σ/√(N/2) + 0.1·|g residual|)·T²/6, T = 0.6 s (T²/6 = 0.06 s²).
void TestErrorModel::biasTermIsTheRestMeanUncertaintyOverSix_data()
{
    QTest::addColumn<double>("noise");
    QTest::addColumn<int>("restSamples");
    QTest::addColumn<double>("gravityResidual");
    QTest::addColumn<double>("expectedCm");
    // 0.04/√60 = 0.00516398 m/s² → 0.0309839 cm.
    QTest::newRow("rest of 120 samples") << 0.04 << 120 << 0.0 << 0.0309839;
    // No rest at all: the single-sample σ, 0.04·0.06 = 0.24 cm.
    QTest::newRow("no rest samples") << 0.04 << 0 << 0.0 << 0.24;
    // Nominal gravity 5 mm/s² off: 0.1·0.005·0.06 m = 0.003 cm.
    QTest::newRow("gravity residual") << 0.0 << 120 << 0.005 << 0.003;
    QTest::newRow("gravity residual, negative") << 0.0 << 120 << -0.005 << 0.003;
}

void TestErrorModel::biasTermIsTheRestMeanUncertaintyOverSix()
{
    QFETCH(double, noise);
    QFETCH(int, restSamples);
    QFETCH(double, gravityResidual);
    QFETCH(double, expectedCm);
    ErrorModelInputs in;
    in.noiseAxisMs2 = noise;
    in.restSamples = static_cast<std::size_t>(restSamples);
    in.gravityResidualMs2 = gravityResidual;
    in.integrationDurationS = 0.6;
    in.motionDurationS = 0.5;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY2(std::abs(u.biasCm - expectedCm) < 1e-7, qPrintable(QString::number(u.biasCm, 'g', 10)));
}

// √2·15·D·(δ/T_m)² (both edges): D = 3 cm, T_m = 0.5 s.
void TestErrorModel::segmentationTermGrowsWithTheSquareOfTheLag_data()
{
    QTest::addColumn<double>("sigmaS");
    QTest::addColumn<double>("expectedCm");
    QTest::newRow("no lag") << 0.0 << 0.0;
    // δ = 10 ms: 100·√2·15·0.03·0.0004 = 0.0254558 cm.
    QTest::newRow("10 ms") << 0.01 << 0.0254558;
    // δ = 100 ms (the thesis's operator): 100·√2·15·0.03·0.04 = 2.54558 cm.
    QTest::newRow("100 ms") << 0.1 << 2.54558;
}

void TestErrorModel::segmentationTermGrowsWithTheSquareOfTheLag()
{
    QFETCH(double, sigmaS);
    QFETCH(double, expectedCm);
    ErrorModelInputs in;
    in.segmentationSigmaS = sigmaS;
    in.distanceM = 0.03;
    in.motionDurationS = 0.5;
    in.integrationDurationS = 0.6;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY2(std::abs(u.segmentationCm - expectedCm) < 1e-5, qPrintable(QString::number(u.segmentationCm, 'g', 10)));
    QCOMPARE(total, u.segmentationCm);
}

// One count of the ±2 g, 64 counts/g sensor is 9.80665/64 = 0.153229 m/s². A stroke
// whose peak stays below kVisiblePeakCounts counts may be hidden by up to one count of a
// minimum-jerk stroke: res·T²/(10/√3) with T the longer of the found motion and the
// button window: 100·0.153229·0.25/5.773503 = 0.663501 cm for T = 0.5 s, 1.300461 cm
// for a 0.7 s button window. At or above the limit, nothing.
void TestErrorModel::resolutionTermAppearsOnlyBelowTheVisibilityLimit_data()
{
    QTest::addColumn<double>("peakCounts");
    QTest::addColumn<double>("resolutionMs2");
    QTest::addColumn<double>("buttonS");
    QTest::addColumn<double>("expectedCm");
    const double res = kG / 64.0;
    const double limit = accelnav::dsp::kVisiblePeakCounts;
    QTest::newRow("peak 0.5 count") << 0.5 << res << 0.0 << 0.663501;
    QTest::newRow("peak just under the limit") << 0.999 * limit << res << 0.0 << 0.663501;
    QTest::newRow("peak just under, longer button window") << 0.999 * limit << res << 0.7 << 1.300461;
    QTest::newRow("peak just under, shorter button window") << 0.999 * limit << res << 0.3 << 0.663501;
    QTest::newRow("peak at the limit") << limit << res << 0.7 << 0.0;
    QTest::newRow("peak 4.5 counts (a 3 cm stroke)") << 4.5 << res << 0.7 << 0.0;
    QTest::newRow("no resolution given") << 0.5 << 0.0 << 0.7 << 0.0;
}

void TestErrorModel::resolutionTermAppearsOnlyBelowTheVisibilityLimit()
{
    QFETCH(double, peakCounts);
    QFETCH(double, resolutionMs2);
    QFETCH(double, buttonS);
    QFETCH(double, expectedCm);
    ErrorModelInputs in;
    in.resolutionMs2 = resolutionMs2;
    in.peakAccelMs2 = peakCounts * kG / 64.0;
    in.motionDurationS = 0.5;
    in.buttonDurationS = buttonS;
    in.integrationDurationS = 0.6;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY2(std::abs(u.resolutionCm - expectedCm) < 1e-6, qPrintable(QString::number(u.resolutionCm, 'g', 10)));
    QVERIFY(accelnav::dsp::kVisiblePeakCounts >= 1.0);   // below one count nothing is visible at all
}

void TestErrorModel::totalIsTheRootSumOfSquares()
{
    ErrorModelInputs in;
    in.motionDurationS = 0.55;
    in.integrationDurationS = 0.7;
    in.noiseAxisMs2 = 0.035;
    in.restSamples = 90;
    in.tiltChangeRad = 1.5 * kDeg;
    in.gravityResidualMs2 = 0.02;
    in.segmentationSigmaS = 0.015;
    in.distanceM = 0.03;
    in.peakAccelMs2 = 0.2;
    in.resolutionMs2 = kG / 64.0;
    double total = 0.0;
    const UncertaintyBreakdown u = run(in, total);
    QVERIFY(u.noiseCm > 0.0 && u.tiltCm > 0.0 && u.biasCm > 0.0 && u.segmentationCm > 0.0 && u.resolutionCm > 0.0);
    QVERIFY(std::abs(total - rss(u)) < 1e-12);
    QVERIFY(std::isfinite(total));
}

QTEST_APPLESS_MAIN(TestErrorModel)
void TestErrorModel::turnShapeDifferenceIsTheIntegralOfTheTwoPaths()
{
    // ∫₀¹ (1 − τ)(s(τ) − τ) dτ for the minimum-jerk progress s, by the midpoint rule.
    constexpr int kSteps = 200000;
    double sum = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double tau = (i + 0.5) / kSteps;
        const double s = tau * tau * tau * (10.0 + tau * (-15.0 + 6.0 * tau));
        sum += (1.0 - tau) * (s - tau) / kSteps;
    }
    QVERIFY(std::abs(std::abs(sum) - accelnav::dsp::kTurnShapeDifference) < 1e-10);
}

void TestErrorModel::turnPathTermIsTheRestOfTheShapeDifference()
{
    ErrorModelInputs in;
    in.motionDurationS = 0.6;
    in.integrationDurationS = 0.6;
    in.turnPath = true;
    in.turnMs2 = 0.3;   // about 1.75° of turn
    in.turnLinearWeight = 0.5;
    double total = 0.0;
    const double differenceCm = 100.0 * 0.3 * 0.36 / 42.0;
    QVERIFY(std::abs(run(in, total).tiltCm - 0.5 * differenceCm) < 1e-12);
    in.turnLinearWeight = 1.0;   // committed to one shape: the other may be the hand's
    QVERIFY(std::abs(run(in, total).tiltCm - differenceCm) < 1e-12);
    in.turnLinearWeight = 0.5;
    in.buttonWindow = true;      // no motion found: the change may be anywhere in the window
    in.levelChangeMs2 = 0.4;
    QVERIFY(std::abs(run(in, total).tiltCm - 100.0 * 0.4 * 0.36 / 12.0) < 1e-12);
}

void TestErrorModel::quantisationTermIsTheUnditheredLevelBias()
{
    ErrorModelInputs in;
    in.motionDurationS = 0.6;
    in.integrationDurationS = 0.6;
    in.resolutionMs2 = accelnav::dsp::kStandardGravityMs2 / 64.0;
    const double q = in.resolutionMs2;
    double total = 0.0;
    // No noise at all: the first harmonic's RMS q/(π√2) per level, √2 of it between two.
    in.noiseAxisMs2 = 0.0;
    QVERIFY(std::abs(run(in, total).quantisationCm - 100.0 * q / std::numbers::pi * 0.36 / 12.0) < 1e-12);
    // A reading that only flips between counts (σ² = q²/12) is still undithered.
    in.noiseAxisMs2 = q / std::sqrt(12.0);
    QVERIFY(std::abs(run(in, total).quantisationCm - 100.0 * q / std::numbers::pi * 0.36 / 12.0) < 1e-9);
    // Noise of half a count before quantisation: exp(−2π²/4) of it.
    in.noiseAxisMs2 = std::sqrt(0.25 * q * q + q * q / 12.0);
    QVERIFY(std::abs(run(in, total).quantisationCm
                     - 100.0 * q / std::numbers::pi * std::exp(-std::numbers::pi * std::numbers::pi / 2.0) * 0.36 / 12.0)
            < 1e-9);
    // A count of noise dithers the levels: nothing left.
    in.noiseAxisMs2 = 1.5 * q;
    QVERIFY(run(in, total).quantisationCm < 1e-6);
}

#include "tst_error_model.moc"
