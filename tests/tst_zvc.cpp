// Unit tests of zero-velocity compensation (seed §3.7 eq. 3.19, §5.4.2 eqs. 5.35–5.37;
// docs/pipeline.md §8). Windows are rest [0, m0), motion [m0, m1), rest [m1, n) at 120 Hz, with
// the motion's edges on samples.

#include "dsp/integrator.h"
#include "dsp/zvc.h"

#include "dsp_test_signals.h"

#include <QTest>

#include <cmath>
#include <vector>

using accelnav::dsp::IndexRange;
using accelnav::dsp::IntegratorKind;
using accelnav::dsp::Vec3;
using accelnav::dsp::ZeroVelocityCompensator;
using accelnav::dsp::ZvcMode;

Q_DECLARE_METATYPE(accelnav::dsp::IntegratorKind)
Q_DECLARE_METATYPE(accelnav::dsp::ZvcMode)
Q_DECLARE_METATYPE(accelnav::dsp::Vec3)

namespace {

constexpr double kRateHz = 120.0;
constexpr double kT = 1.0 / kRateHz;

/// One ZVC run and everything it wrote.
struct ZvcRun {
    std::vector<Vec3> compensated;
    std::vector<Vec3> velocityRaw;
    std::vector<Vec3> velocity;
    std::vector<Vec3> position;   ///< the compensated velocity integrated once more
    ZeroVelocityCompensator::Diagnostics diagnostics;
};

ZvcRun runZvc(ZvcMode mode, IntegratorKind kind, const std::vector<Vec3>& a, IndexRange restBefore, IndexRange motion,
              IndexRange restAfter)
{
    ZeroVelocityCompensator::Settings s;
    s.mode = mode;
    s.integrator = kind;
    s.sampleRateHz = kRateHz;
    ZeroVelocityCompensator zvc(s);
    ZvcRun run;
    zvc.process(a, restBefore, motion, restAfter, run.compensated, run.velocityRaw, run.velocity);
    run.diagnostics = zvc.diagnostics();
    accelnav::dsp::Integrator position({kind, kRateHz});
    position.integrate(run.velocity, run.position);
    return run;
}

double largest(const std::vector<Vec3>& v)
{
    double worst = 0.0;
    for (const Vec3& x : v)
        worst = std::max(worst, x.cwiseAbs().maxCoeff());
    return worst;
}

/// A 3 cm minimum-jerk stroke along nav y over [m0, m1 − 1] in a window of n samples.
struct MotionWindow {
    std::vector<Vec3> accelMs2;
    std::vector<double> tS;
    IndexRange restBefore;
    IndexRange motion;
    IndexRange restAfter;
    accelnav::test::MinimumJerkStroke stroke;
};

MotionWindow motionWindow(std::size_t m0 = 36, std::size_t m1 = 97, std::size_t n = 145)
{
    MotionWindow w;
    w.restBefore = {0, m0};
    w.motion = {m0, m1};
    w.restAfter = {m1, n};
    w.stroke = {static_cast<double>(m0) * kT, static_cast<double>(m1 - 1 - m0) * kT, 0.03};
    w.tS.resize(n);
    w.accelMs2.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        w.tS[k] = static_cast<double>(k) * kT;
        w.accelMs2[k] = Vec3(0.0, w.stroke.accelMs2(w.tS[k]), 0.0);
    }
    return w;
}

} // namespace

class TestZvc final : public QObject {
    Q_OBJECT

private slots:
    void stillRecordingStaysAtRest_data();
    void stillRecordingStaysAtRest();
    void printedSimpsonLeavesFivePercentOfABias();
    void constantBiasOnAKnownMotionIsRemovedExactly_data();
    void constantBiasOnAKnownMotionIsRemovedExactly();
    void linearDriftIsRemovedByTheLinearModelOnly();
    void linearModelFallsBackToConstantWithoutBothRests();
    void noneLeavesTheInputUnchanged();
    void modeNamesRoundTrip();
};

// A still pointer, noise-free or with a constant acceleration bias: after ZVC the
// velocity and the position stay at zero (1e-9). The motion spans 121 samples, 120
// periods: whole panels of both Simpson rules, whose step response then rises by exactly
// 120·T from the first to the last sample, as eq. 3.19 assumes.
void TestZvc::stillRecordingStaysAtRest_data()
{
    QTest::addColumn<ZvcMode>("mode");
    QTest::addColumn<IntegratorKind>("kind");
    QTest::addColumn<Vec3>("biasMs2");
    for (auto [modeName, mode] : {std::pair{"constant", ZvcMode::Constant}, std::pair{"linear", ZvcMode::LinearDrift}}) {
        for (auto [kindName, kind] : {std::pair{"running-sum", IntegratorKind::RunningSum}, std::pair{"trapezoid", IntegratorKind::Trapezoid},
                                      std::pair{"simpson13", IntegratorKind::Simpson13}, std::pair{"simpson38", IntegratorKind::Simpson38}}) {
            QTest::addRow("%s, %s, noise-free", modeName, kindName) << mode << kind << Vec3(0.0, 0.0, 0.0);
            QTest::addRow("%s, %s, bias", modeName, kindName) << mode << kind << Vec3(0.02, -0.05, 0.1);
        }
    }
}

void TestZvc::stillRecordingStaysAtRest()
{
    QFETCH(ZvcMode, mode);
    QFETCH(IntegratorKind, kind);
    QFETCH(Vec3, biasMs2);
    const std::vector<Vec3> a(60 + 121 + 60, biasMs2);
    const ZvcRun run = runZvc(mode, kind, a, {0, 60}, {60, 181}, {181, 241});
    QCOMPARE(run.velocity.size(), std::size_t{121});
    QCOMPARE(run.compensated.size(), std::size_t{121});
    QVERIFY2(largest(run.velocity) < 1e-9, qPrintable(QString::number(largest(run.velocity))));
    QVERIFY2(largest(run.position) < 1e-9, qPrintable(QString::number(largest(run.position))));
    QVERIFY(largest(run.compensated) < 1e-12);
    QVERIFY((run.diagnostics.constantTermMs2 - biasMs2).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(run.diagnostics.endVelocityAfterMps.cwiseAbs().maxCoeff() < 1e-12);
    // Before compensation the bias had built up b·(t2 − t1) of velocity.
    QVERIFY((run.diagnostics.endVelocityBeforeMps - biasMs2 * 120.0 * kT).cwiseAbs().maxCoeff() < 1e-12);
}

// The thesis preset's pairing: eq. 3.19 with the printed Simpson 1/3 (DC gain 0.95)
// measures 0.95·c·(t2 − t1) of velocity and removes only 0.95·c, so 0.05·c remains and
// the end velocity after ZVC is 0.95·0.05·c·(t2 − t1), not zero.
void TestZvc::printedSimpsonLeavesFivePercentOfABias()
{
    const Vec3 c(0.02, -0.05, 0.1);
    const std::vector<Vec3> a(60 + 121 + 60, c);
    const ZvcRun run = runZvc(ZvcMode::Constant, IntegratorKind::Simpson13Printed, a, {0, 60}, {60, 181}, {181, 241});
    const double spanS = 120.0 * kT;
    QVERIFY((run.diagnostics.constantTermMs2 - 0.95 * c).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((run.compensated.front() - 0.05 * c).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((run.diagnostics.endVelocityAfterMps - 0.95 * 0.05 * spanS * c).cwiseAbs().maxCoeff() < 1e-12);
}

// seed eq. 3.19 is linear in the input: a constant c added to any motion raises the
// measured end velocity by c·(t2 − t1) and is taken out again exactly. The trapezoid
// integrates a minimum-jerk acceleration whose edges fall on samples without error at
// the end (Euler–Maclaurin: a'(t1) = a'(t2) and a''' is constant), so the compensated
// acceleration is the motion itself, and the velocity matches the true one within the
// trapezoid's running error T²/12·(a'(t) − a'(t1)), at most T²/12·90·D/T_m³ (a' runs
// from 60·D/T_m³ at the edges to −30·D/T_m³ mid-stroke).
void TestZvc::constantBiasOnAKnownMotionIsRemovedExactly_data()
{
    QTest::addColumn<ZvcMode>("mode");
    QTest::newRow("constant") << ZvcMode::Constant;
    QTest::newRow("linear") << ZvcMode::LinearDrift;
}

void TestZvc::constantBiasOnAKnownMotionIsRemovedExactly()
{
    QFETCH(ZvcMode, mode);
    const MotionWindow w = motionWindow();
    const Vec3 c(0.03, -0.07, 0.011);
    std::vector<Vec3> biased = w.accelMs2;
    for (Vec3& a : biased)
        a += c;
    const ZvcRun clean = runZvc(mode, IntegratorKind::Trapezoid, w.accelMs2, w.restBefore, w.motion, w.restAfter);
    const ZvcRun run = runZvc(mode, IntegratorKind::Trapezoid, biased, w.restBefore, w.motion, w.restAfter);
    QCOMPARE(run.compensated.size(), w.motion.size());

    const double runningErrorMps = kT * kT / 12.0 * 90.0 * w.stroke.lengthM / std::pow(w.stroke.durationS, 3.0);
    double worstVelocityError = 0.0;
    for (std::size_t i = 0; i < w.motion.size(); ++i) {
        const std::size_t k = w.motion.begin + i;
        QVERIFY((run.compensated[i] - clean.compensated[i]).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY2((run.compensated[i] - w.accelMs2[k]).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(i)));
        const Vec3 trueVelocity(0.0, w.stroke.velocityMps(w.tS[k]), 0.0);
        worstVelocityError = std::max(worstVelocityError, (run.velocity[i] - trueVelocity).norm());
    }
    QVERIFY2(worstVelocityError <= runningErrorMps + 1e-12,
             qPrintable(QStringLiteral("%1 > %2 m/s").arg(worstVelocityError).arg(runningErrorMps)));
    QVERIFY((run.diagnostics.constantTermMs2 - c).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(run.diagnostics.endVelocityAfterMps.norm() < 1e-12);
    // The stroke's length comes back within 0.1 mm (the second trapezoid's error).
    QVERIFY2(std::abs(run.position.back().y() - 0.03) < 1e-4, qPrintable(QString::number(run.position.back().y())));
    QVERIFY(std::abs(run.position.back().x()) < 1e-12 && std::abs(run.position.back().z()) < 1e-12);
}

// An acceleration error drifting as b + k·τ (τ from t1; seed eq. 5.36) through the
// rests and the stroke. The linear model fits it on the rests and leaves the motion
// exactly. The constant model removes b + k·T_m/2 and leaves k·(τ − T_m/2) in the
// stroke: the velocity is still zero at t2 but the position is off by −k·T_m³/12
// (continuous). The trapezoid from rest gives exactly
//   −k·T_m³/12 + k·T²·T_m/12 − k·T·T_m/4·(T_m + T/2),
// the second term its error on the quadratic velocity, the third its half-sample start:
// v(t1) = T/2·a(t1) = −k·T·T_m/4 instead of 0, carried through the whole stroke.
void TestZvc::linearDriftIsRemovedByTheLinearModelOnly()
{
    const MotionWindow w = motionWindow();
    const Vec3 b(0.04, 0.05, -0.02);
    const Vec3 k(0.1, 0.2, 0.05);
    std::vector<Vec3> drifting = w.accelMs2;
    for (std::size_t i = 0; i < drifting.size(); ++i)
        drifting[i] += b + k * (w.tS[i] - w.tS[w.motion.begin]);

    const ZvcRun linear = runZvc(ZvcMode::LinearDrift, IntegratorKind::Trapezoid, drifting, w.restBefore, w.motion, w.restAfter);
    QVERIFY(!linear.diagnostics.fellBackToConstant);
    for (std::size_t i = 0; i < w.motion.size(); ++i)
        QVERIFY2((linear.compensated[i] - w.accelMs2[w.motion.begin + i]).cwiseAbs().maxCoeff() < 1e-9, qPrintable(QString::number(i)));
    QVERIFY((linear.diagnostics.slopeTermMs3 - k).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY((linear.diagnostics.constantTermMs2 - b).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY(std::abs(linear.position.back().y() - 0.03) < 1e-4);

    const ZvcRun constant = runZvc(ZvcMode::Constant, IntegratorKind::Trapezoid, drifting, w.restBefore, w.motion, w.restAfter);
    const double spanS = static_cast<double>(w.motion.size() - 1) * kT;
    QVERIFY((constant.diagnostics.constantTermMs2 - (b + k * spanS / 2.0)).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(constant.diagnostics.endVelocityAfterMps.norm() < 1e-12);
    const Vec3 clean = linear.position.back();
    const Vec3 error = constant.position.back() - clean;
    const Vec3 continuous = -k * std::pow(spanS, 3.0) / 12.0;
    const Vec3 discrete = continuous + k * (kT * kT * spanS / 12.0) - k * (kT * spanS / 4.0 * (spanS + kT / 2.0));
    qInfo("constant ZVC under a drift of %.2f m/s³: position error %.4f cm (−k·T³/12 = %.4f cm)", k.y(),
          error.y() * 100.0, continuous.y() * 100.0);
    QVERIFY2((error - discrete).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(error.y(), 'g', 12)));
    QVERIFY((error - continuous).cwiseAbs().maxCoeff() < 0.06 * continuous.cwiseAbs().maxCoeff());
}

void TestZvc::linearModelFallsBackToConstantWithoutBothRests()
{
    const MotionWindow w = motionWindow();
    std::vector<Vec3> drifting = w.accelMs2;
    for (std::size_t i = 0; i < drifting.size(); ++i)
        drifting[i] += Vec3(0.04, 0.05, -0.02) + Vec3(0.1, 0.2, 0.05) * w.tS[i];
    const ZvcRun constant = runZvc(ZvcMode::Constant, IntegratorKind::Trapezoid, drifting, w.restBefore, w.motion, w.restAfter);
    for (IndexRange restAfter : {IndexRange{w.motion.end, w.motion.end}, IndexRange{w.motion.end, w.motion.end + 3}}) {
        const IndexRange restBefore = restAfter.empty() ? w.restBefore : IndexRange{w.motion.begin - 3, w.motion.begin};
        const ZvcRun linear = runZvc(ZvcMode::LinearDrift, IntegratorKind::Trapezoid, drifting, restBefore, w.motion, restAfter);
        QVERIFY(linear.diagnostics.fellBackToConstant);
        for (std::size_t i = 0; i < w.motion.size(); ++i)
            QVERIFY((linear.compensated[i] - constant.compensated[i]).cwiseAbs().maxCoeff() < 1e-12);
    }
}

void TestZvc::noneLeavesTheInputUnchanged()
{
    const MotionWindow w = motionWindow();
    std::vector<Vec3> biased = w.accelMs2;
    for (Vec3& a : biased)
        a += Vec3(0.01, 0.02, 0.03);
    const ZvcRun run = runZvc(ZvcMode::None, IntegratorKind::Trapezoid, biased, w.restBefore, w.motion, w.restAfter);
    QCOMPARE(run.compensated.size(), w.motion.size());
    for (std::size_t i = 0; i < w.motion.size(); ++i) {
        QCOMPARE(run.compensated[i], biased[w.motion.begin + i]);
        QCOMPARE(run.velocity[i], run.velocityRaw[i]);
    }
    // The raw velocity is the plain trapezoid integral of the motion slice.
    accelnav::dsp::Integrator integrator({IntegratorKind::Trapezoid, kRateHz});
    std::vector<Vec3> slice(biased.begin() + static_cast<std::ptrdiff_t>(w.motion.begin),
                            biased.begin() + static_cast<std::ptrdiff_t>(w.motion.end));
    std::vector<Vec3> expected;
    integrator.integrate(slice, expected);
    for (std::size_t i = 0; i < expected.size(); ++i)
        QCOMPARE(run.velocityRaw[i], expected[i]);
    QCOMPARE(run.diagnostics.constantTermMs2, Vec3::Zero());
    QCOMPARE(run.diagnostics.slopeTermMs3, Vec3::Zero());
}

void TestZvc::modeNamesRoundTrip()
{
    for (ZvcMode m : {ZvcMode::None, ZvcMode::Constant, ZvcMode::LinearDrift}) {
        ZvcMode parsed = ZvcMode::None;
        QVERIFY(accelnav::dsp::parseZvcMode(accelnav::dsp::toString(m), parsed));
        QCOMPARE(parsed, m);
    }
    ZvcMode parsed = ZvcMode::LinearDrift;
    QVERIFY(!accelnav::dsp::parseZvcMode("Constant", parsed));
    QVERIFY(!accelnav::dsp::parseZvcMode("", parsed));
    QCOMPARE(parsed, ZvcMode::LinearDrift);
}

QTEST_APPLESS_MAIN(TestZvc)
#include "tst_zvc.moc"
