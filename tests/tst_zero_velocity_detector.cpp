// SHOE and the gait's threshold (docs/pipeline.md §14.4): a stance a walk's fixed γ finds is
// judged as before; a runner's stance, which never gets that still, is found once the fixed γ
// has found no rest a window long for a stride window; a slow continuous motion is never cut
// into rests.

#include "dsp/inertial/zero_velocity_detector.h"

#include <QtTest>

#include <cmath>
#include <vector>

using namespace accelnav::dsp;
using accelnav::dsp::inertial::ImuReading;
using accelnav::dsp::inertial::ZeroVelocityDetector;

namespace {

constexpr double kPeriodS = 0.005;   // 200 Hz
constexpr double kGravityMs2 = 9.80665;

/// A reading at rest on its face that turns at `rateDps` about z: SHOE's statistic is then
/// exactly (rate / σ_ω)², the accelerometer adding nothing.
ImuReading turning(int k, double rateDps)
{
    ImuReading r;
    r.tS = k * kPeriodS;
    r.specificForceMs2 = Vec3(0.0, 0.0, kGravityMs2);
    r.angularRateRadps = Vec3(0.0, 0.0, rateDps * M_PI / 180.0);
    return r;
}

double statisticOf(double rateDps, const ZeroVelocityDetector::Settings& s)
{
    const double ratio = rateDps / s.gyroSigmaDps;
    return ratio * ratio;
}

/// A gait: `stanceS` turning at stanceDps, then `swingS` at swingDps, from reading `first` on;
/// in the middle of each stance `dipReadings` readings do not turn at all.
struct Gait {
    double stanceS = 0.1;
    double stanceDps = 30.0;
    double swingS = 0.3;
    double swingDps = 400.0;
    int dipReadings = 0;
    [[nodiscard]] double periodS() const { return stanceS + swingS; }
    [[nodiscard]] bool inStance(double sinceStartS) const { return std::fmod(sinceStartS, periodS()) < stanceS; }
    [[nodiscard]] bool inDip(double sinceStartS) const
    {
        const long reading = std::lround(std::fmod(sinceStartS, periodS()) / kPeriodS);
        const long first = std::lround(stanceS / kPeriodS / 2.0) - dipReadings / 2;
        return reading >= first && reading < first + dipReadings;
    }
    [[nodiscard]] double rateDps(double sinceStartS) const
    {
        if (!inStance(sinceStartS))
            return swingDps;
        return inDip(sinceStartS) ? 0.0 : stanceDps;
    }
};

/// Every verdict of a session: `restS` still (rate 0), then `gaitS` of the gait.
std::vector<ZeroVelocityDetector::Verdict> judge(ZeroVelocityDetector& detector, double restS, const Gait& gait,
                                                 double gaitS)
{
    std::vector<ZeroVelocityDetector::Verdict> out;
    const int restReadings = static_cast<int>(std::lround(restS / kPeriodS));
    const int total = restReadings + static_cast<int>(std::lround(gaitS / kPeriodS));
    for (int k = 0; k < total; ++k) {
        const double rate = k < restReadings ? 0.0 : gait.rateDps((k - restReadings) * kPeriodS);
        if (auto v = detector.push(turning(k, rate)))
            out.push_back(*v);
    }
    for (const ZeroVelocityDetector::Verdict& v : detector.finish())
        out.push_back(v);
    return out;
}

} // namespace

class TestZeroVelocityDetector final : public QObject {
    Q_OBJECT

private slots:
    void aWalksStancesAreJudgedByTheFixedThreshold();
    void aRunnersStancesAreFoundOnceTheFixedThresholdFindsNone();
    void aRunnersStancesDippingUnderTheFixedThresholdAreFoundToo();
    void aSlowContinuousTurnIsNeverARest();
    void aSessionThatStartsInMotionHasNoGaitToFollow();
    void readingsTooLargeToSquareAreMotion();
};

void TestZeroVelocityDetector::aWalksStancesAreJudgedByTheFixedThreshold()
{
    // A walking stance turns at 5 deg/s: statistic 2500, under γ = 3·10⁴.
    ZeroVelocityDetector detector;
    Gait walk;
    walk.stanceS = 0.4;
    walk.stanceDps = 5.0;
    walk.swingS = 0.7;
    const std::vector<ZeroVelocityDetector::Verdict> verdicts = judge(detector, 1.0, walk, 10.0);
    int stillInGait = 0;
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        QCOMPARE(v.threshold, detector.settings().threshold);
        QCOMPARE(v.still, v.statistic < detector.settings().threshold);
        stillInGait += v.reading.tS > 1.1 && v.still ? 1 : 0;
    }
    QVERIFY(stillInGait > 0);
}

void TestZeroVelocityDetector::aRunnersStancesAreFoundOnceTheFixedThresholdFindsNone()
{
    // A running stance turns at 30 deg/s (statistic 9·10⁴, three times γ) for 0.1 s in every
    // 0.4 s; the swing at 400 deg/s (1.6·10⁷).
    ZeroVelocityDetector detector;
    const ZeroVelocityDetector::Settings& s = detector.settings();
    const Gait run;
    const double restS = 1.0;
    const std::vector<ZeroVelocityDetector::Verdict> verdicts = judge(detector, restS, run, 10.0);
    const double stanceStatistic = statisticOf(run.stanceDps, s);
    QVERIFY(stanceStatistic > 2.0 * s.threshold);
    // From one window after the last fixed rest: the gait's γ is adaptiveFactor times the
    // stance's statistic (the window's median, the swing's, is far above it).
    const double expected = s.adaptiveFactor * stanceStatistic;
    QVERIFY(expected < statisticOf(run.swingDps, s) / s.adaptiveContrast && expected < s.maxThreshold);
    const double halfWindowS = (s.windowSamples / 2 + 1) * kPeriodS;   // readings a window's edge reaches
    int stances = 0;
    int stancesFound = 0;
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        const double sinceGaitS = v.reading.tS - restS;
        if (sinceGaitS < s.adaptiveWindowS + run.periodS())
            continue;
        const double phaseS = std::fmod(sinceGaitS, run.periodS());
        const bool deepInStance = phaseS > halfWindowS && phaseS < run.stanceS - halfWindowS;
        const bool deepInSwing = phaseS > run.stanceS + halfWindowS && phaseS < run.periodS() - halfWindowS;
        if (deepInStance) {
            ++stances;
            stancesFound += v.still ? 1 : 0;
            QCOMPARE(v.threshold, expected);
        }
        if (deepInSwing)
            QVERIFY2(!v.still, qPrintable(QString::number(v.reading.tS)));
    }
    QVERIFY(stances > 100);
    QCOMPARE(stancesFound, stances);
}

void TestZeroVelocityDetector::aRunnersStancesDippingUnderTheFixedThresholdAreFoundToo()
{
    // The running gait, each stance holding still for 4 readings in its middle: the windows
    // centred on the dip's inner two hold one turning reading (statistic 900 / 5 / σ_ω², under
    // γ), two readings in a row still under the fixed γ, fewer than a window. Such a dip is no
    // walking rest: the gait's γ follows the stances from one window after the last real rest,
    // as without the dips, and finds every stance whole.
    ZeroVelocityDetector detector;
    const ZeroVelocityDetector::Settings& s = detector.settings();
    Gait run;
    run.dipReadings = 4;
    const double restS = 1.0;
    const std::vector<ZeroVelocityDetector::Verdict> verdicts = judge(detector, restS, run, 10.0);
    const double halfWindowS = (s.windowSamples / 2 + 1) * kPeriodS;
    int dipsUnderFixed = 0;
    int stances = 0;
    int stancesFound = 0;
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        const double sinceGaitS = v.reading.tS - restS;
        if (sinceGaitS < 0.0)
            continue;
        dipsUnderFixed += v.statistic < s.threshold ? 1 : 0;
        if (sinceGaitS < s.adaptiveWindowS + run.periodS())
            continue;
        const double phaseS = std::fmod(sinceGaitS, run.periodS());
        if (phaseS > halfWindowS && phaseS < run.stanceS - halfWindowS) {
            ++stances;
            stancesFound += v.still ? 1 : 0;
            if (v.statistic >= s.threshold)   // the dip is still under the fixed γ anyway
                QVERIFY(v.threshold > s.threshold);
        }
        if (phaseS > run.stanceS + halfWindowS && phaseS < run.periodS() - halfWindowS)
            QVERIFY2(!v.still, qPrintable(QString::number(v.reading.tS)));
    }
    // Two readings of every one of the 25 strides are under the fixed γ.
    QCOMPARE(dipsUnderFixed, 2 * static_cast<int>(std::lround(10.0 / run.periodS())));
    QVERIFY(stances > 100);
    QCOMPARE(stancesFound, stances);
}

void TestZeroVelocityDetector::aSlowContinuousTurnIsNeverARest()
{
    // 8 s turning steadily at 30 deg/s after a rest: the statistic is flat at three times γ,
    // its median no deeper than its minimum, so the gait's γ never rises above the fixed one.
    ZeroVelocityDetector detector;
    Gait steady;
    steady.stanceDps = 30.0;
    steady.swingDps = 30.0;
    const std::vector<ZeroVelocityDetector::Verdict> verdicts = judge(detector, 1.0, steady, 8.0);
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        if (v.reading.tS < 1.1)
            continue;
        QVERIFY2(!v.still, qPrintable(QString::number(v.reading.tS)));
        QCOMPARE(v.threshold, detector.settings().threshold);
    }
}

void TestZeroVelocityDetector::aSessionThatStartsInMotionHasNoGaitToFollow()
{
    // The running gait from the first reading: no rest has been seen, so there is no gait to
    // follow, and nothing is still.
    ZeroVelocityDetector detector;
    const std::vector<ZeroVelocityDetector::Verdict> verdicts = judge(detector, 0.0, Gait{}, 5.0);
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        QVERIFY(!v.still);
        QCOMPARE(v.threshold, detector.settings().threshold);
    }
}

void TestZeroVelocityDetector::readingsTooLargeToSquareAreMotion()
{
    // After a rest, 2 s whose force overflows the statistic (inf, and NaN once the mean force's
    // direction is inf / inf): motion, and the gait's γ stays a number.
    ZeroVelocityDetector detector;
    std::vector<ZeroVelocityDetector::Verdict> verdicts;
    for (int k = 0; k < 600; ++k) {
        ImuReading r = turning(k, 0.0);
        if (k >= 200)
            r.specificForceMs2 = Vec3(1e200 * (k % 2 == 0 ? 1.0 : -1.0), 0.0, 1e300);
        if (auto v = detector.push(r))
            verdicts.push_back(*v);
    }
    for (const ZeroVelocityDetector::Verdict& v : detector.finish())
        verdicts.push_back(v);
    QCOMPARE(verdicts.size(), std::size_t{600});
    for (const ZeroVelocityDetector::Verdict& v : verdicts) {
        QVERIFY(std::isfinite(v.threshold));
        if (v.reading.tS > 200 * kPeriodS)
            QVERIFY(!v.still);
    }
}

QTEST_APPLESS_MAIN(TestZeroVelocityDetector)
#include "tst_zero_velocity_detector.moc"
