// Unit tests of gravity removal a_n = C_b^n f_b − g_ref (seed §3.6, §5.3; docs/pipeline.md §6), in
// the seed's Nominal mode and the Observed mode that subtracts the gravity the still
// sensor actually read.

#include "dsp/integrator.h"
#include "dsp/rotation.h"
#include "dsp/tilt.h"

#include "dsp_test_signals.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using accelnav::dsp::GravityRemover;
using accelnav::dsp::IndexRange;
using accelnav::dsp::Mat3;
using accelnav::dsp::Tilt;
using accelnav::dsp::TiltEstimator;
using accelnav::dsp::Vec3;

Q_DECLARE_METATYPE(accelnav::dsp::GravityRemover::Mode)
Q_DECLARE_METATYPE(accelnav::dsp::Vec3)

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kG = accelnav::dsp::kStandardGravityMs2;
constexpr double kRateHz = 120.0;

/// A window of n samples: rest [0, n/3), motion [n/3, 2n/3), rest [2n/3, n).
struct Window {
    std::vector<double> tS;
    std::vector<Vec3> accelG;
    IndexRange restBefore;
    IndexRange motion;
    IndexRange restAfter;
};

Window stillWindow(const Vec3& readingG, std::size_t n = 120)
{
    Window w;
    w.tS.resize(n);
    w.accelG.assign(n, readingG);
    for (std::size_t k = 0; k < n; ++k)
        w.tS[k] = static_cast<double>(k) / kRateHz;
    w.restBefore = {0, n / 3};
    w.motion = {n / 3, 2 * n / 3};
    w.restAfter = {2 * n / 3, n};
    return w;
}

/// Tilt the way the pipeline gets it: the estimator on the window's own rests.
std::vector<Tilt> estimatedTilt(const Window& w)
{
    TiltEstimator estimator;
    std::vector<Tilt> tilt;
    estimator.estimate(w.tS, w.accelG, w.restBefore, w.motion, w.restAfter, tilt);
    return tilt;
}

std::vector<Vec3> removeGravity(GravityRemover::Mode mode, const Window& w, const std::vector<Tilt>& tilt,
                                GravityRemover* remover = nullptr)
{
    GravityRemover local({mode, kG});
    GravityRemover& r = remover ? *remover : local;
    std::vector<Vec3> out;
    r.process(w.tS, w.accelG, tilt, w.restBefore, w.motion, w.restAfter, out);
    return out;
}

double largest(const std::vector<Vec3>& v)
{
    double worst = 0.0;
    for (const Vec3& x : v)
        worst = std::max(worst, x.norm());
    return worst;
}

} // namespace

class TestGravityRemoval final : public QObject {
    Q_OBJECT

private slots:
    void stillPoseLeavesNoAcceleration_data();
    void stillPoseLeavesNoAcceleration();
    void motionSurvivesGravityRemoval_data();
    void motionSurvivesGravityRemoval();
    void observedModeRemovesTheResidualThatNominalLeaves_data();
    void observedModeRemovesTheResidualThatNominalLeaves();
    void oneMilliGOfResidualGrowsTo12CmInFiveSeconds();
    void observedModeOnASensorTurningBetweenRestsLeavesTheChordError();
};

void TestGravityRemoval::stillPoseLeavesNoAcceleration_data()
{
    QTest::addColumn<GravityRemover::Mode>("mode");
    QTest::addColumn<double>("rollDeg");
    QTest::addColumn<double>("pitchDeg");
    for (auto [name, mode] : {std::pair{"nominal", GravityRemover::Mode::Nominal}, std::pair{"observed", GravityRemover::Mode::Observed}}) {
        QTest::addRow("%s, flat", name) << mode << 0.0 << 0.0;
        QTest::addRow("%s, 30°/-20°", name) << mode << 30.0 << -20.0;
        QTest::addRow("%s, -3°/4°", name) << mode << -3.0 << 4.0;
        QTest::addRow("%s, 120°/60°", name) << mode << 120.0 << 60.0;
    }
}

void TestGravityRemoval::stillPoseLeavesNoAcceleration()
{
    QFETCH(GravityRemover::Mode, mode);
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    const Tilt truth{rollDeg * kDeg, pitchDeg * kDeg};
    const Window w = stillWindow(accelnav::test::bodyReadingG(truth, Vec3::Zero()));
    const std::vector<Vec3> a = removeGravity(mode, w, estimatedTilt(w));
    QCOMPARE(a.size(), w.accelG.size());
    QVERIFY2(largest(a) < 1e-12, qPrintable(QString::number(largest(a))));   // m/s²
    // With the true tilt instead of the estimate: the same.
    QVERIFY(largest(removeGravity(mode, w, std::vector<Tilt>(w.tS.size(), truth))) < 1e-12);
}

void TestGravityRemoval::motionSurvivesGravityRemoval_data()
{
    QTest::addColumn<GravityRemover::Mode>("mode");
    QTest::newRow("nominal") << GravityRemover::Mode::Nominal;
    QTest::newRow("observed") << GravityRemover::Mode::Observed;
}

// A tilted sensor moving along nav y during the motion window only: the acceleration
// comes back exactly, in the navigation frame.
void TestGravityRemoval::motionSurvivesGravityRemoval()
{
    QFETCH(GravityRemover::Mode, mode);
    const Tilt truth{4.0 * kDeg, -2.5 * kDeg};
    Window w = stillWindow(accelnav::test::bodyReadingG(truth, Vec3::Zero()), 150);
    const accelnav::test::MinimumJerkStroke stroke{w.tS[w.motion.begin], w.tS[w.motion.end - 1] - w.tS[w.motion.begin], 0.03};
    for (std::size_t k = w.motion.begin; k < w.motion.end; ++k)
        w.accelG[k] = accelnav::test::bodyReadingG(truth, Vec3(0.0, stroke.accelMs2(w.tS[k]), 0.0));
    const std::vector<Vec3> a = removeGravity(mode, w, estimatedTilt(w));
    for (std::size_t k = 0; k < a.size(); ++k) {
        const Vec3 expected(0.0, stroke.accelMs2(w.tS[k]), 0.0);
        QVERIFY2((a[k] - expected).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(k)));
    }
}

// A device with a residual bias b and scale error S: reading r = S·f + b, still.
// "self tilt": the tilt comes from r itself (as in the pipeline), so C·r = |r|·e_z and
//   Nominal leaves g·(|r| − 1) along nav z;
// "true tilt": the tilt comes from elsewhere (the true pose), and Nominal leaves
//   g·C·(r − f), horizontal components included.
// Observed subtracts the gravity the rests read and leaves nothing in either case.
void TestGravityRemoval::observedModeRemovesTheResidualThatNominalLeaves_data()
{
    QTest::addColumn<bool>("selfTilt");
    QTest::addColumn<Vec3>("biasG");
    QTest::addColumn<Vec3>("scale");
    QTest::newRow("self tilt, bias") << true << Vec3(0.01, -0.02, 0.015) << Vec3(1.0, 1.0, 1.0);
    QTest::newRow("self tilt, bias and scale") << true << Vec3(0.01, -0.02, 0.015) << Vec3(1.02, 0.97, 1.01);
    QTest::newRow("true tilt, bias") << false << Vec3(0.01, -0.02, 0.015) << Vec3(1.0, 1.0, 1.0);
    QTest::newRow("true tilt, bias and scale") << false << Vec3(0.01, -0.02, 0.015) << Vec3(1.02, 0.97, 1.01);
    QTest::newRow("true tilt, 1 mg on z") << false << Vec3(0.0, 0.0, 0.001) << Vec3(1.0, 1.0, 1.0);
}

void TestGravityRemoval::observedModeRemovesTheResidualThatNominalLeaves()
{
    QFETCH(bool, selfTilt);
    QFETCH(Vec3, biasG);
    QFETCH(Vec3, scale);
    const Tilt truth{10.0 * kDeg, -5.0 * kDeg};
    const Vec3 f = accelnav::test::bodyReadingG(truth, Vec3::Zero());
    const Vec3 r = scale.cwiseProduct(f) + biasG;
    const Window w = stillWindow(r);
    const std::vector<Tilt> tilt = selfTilt ? estimatedTilt(w) : std::vector<Tilt>(w.tS.size(), truth);

    GravityRemover nominal({GravityRemover::Mode::Nominal, kG});
    const std::vector<Vec3> aNominal = removeGravity(GravityRemover::Mode::Nominal, w, tilt, &nominal);
    const Vec3 expected = selfTilt ? Vec3(0.0, 0.0, kG * (r.norm() - 1.0))
                                   : Vec3(kG * (accelnav::test::elementaryBodyToNav(truth) * (r - f)));
    for (const Vec3& a : aNominal)
        QVERIFY2((a - expected).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QStringLiteral("%1 %2 %3").arg(a.x()).arg(a.y()).arg(a.z())));
    QVERIFY(expected.norm() > 5e-3);   // ≥ 0.5 mg: the residual is really there
    QVERIFY(std::abs(nominal.diagnostics().gravityResidualMg - (r.norm() - 1.0) * 1000.0) < 1e-9);
    qInfo("nominal residual %.4f m/s² (%.2f mg)", expected.norm(), expected.norm() / kG * 1000.0);

    const std::vector<Vec3> aObserved = removeGravity(GravityRemover::Mode::Observed, w, tilt);
    QVERIFY2(largest(aObserved) < 1e-12, qPrintable(QString::number(largest(aObserved))));
}

// seed §5.3: a 1 mg gravity residual left in the acceleration, double integrated,
// is ½·(0.001·9.80665 m/s²)·(5 s)² = 12.26 cm after 5 s. From rest, the trapezoid puts
// T²·c·(k(k + 1)/2 + ¼) at sample k = 600, i.e. 12.28 cm: 12.26 cm within 0.03 cm.
void TestGravityRemoval::oneMilliGOfResidualGrowsTo12CmInFiveSeconds()
{
    const Tilt truth{1.0 * kDeg, 2.0 * kDeg};
    const Window w = stillWindow(accelnav::dsp::gravityInBody(truth, 1.001), 601);
    for (auto mode : {GravityRemover::Mode::Nominal, GravityRemover::Mode::Observed}) {
        const std::vector<Vec3> a = removeGravity(mode, w, estimatedTilt(w));
        accelnav::dsp::Integrator velocity({accelnav::dsp::IntegratorKind::Trapezoid, kRateHz});
        accelnav::dsp::Integrator position({accelnav::dsp::IntegratorKind::Trapezoid, kRateHz});
        Vec3 p = Vec3::Zero();
        for (const Vec3& x : a)
            p = position.update(velocity.update(x));
        const double errorCm = p.norm() * 100.0;
        if (mode == GravityRemover::Mode::Nominal) {
            qInfo("1 mg for 5 s, nominal removal: %.3f cm", errorCm);
            QVERIFY2(std::abs(errorCm - 12.26) < 0.03, qPrintable(QString::number(errorCm)));
            QVERIFY(std::abs(p.z() * 100.0 - errorCm) < 1e-9);   // along nav z
            const double t = 1.0 / kRateHz;
            const double discreteM = t * t * 0.001 * kG * (600.0 * 601.0 / 2.0 + 0.25);
            QVERIFY(std::abs(p.z() - discreteM) < 1e-12);
        } else {
            QVERIFY2(errorCm < 1e-9, qPrintable(QString::number(errorCm)));
        }
    }
}

// A still sensor whose tilt turns by Δ between the rests. Nominal removal with the
// interpolated tilt is exact. Observed mode interpolates the two observed gravity
// vectors along the chord, not the arc, so mid-stroke it is short by up to
// 1 − cos(Δ/2) g: 9.3 mm/s² for Δ = 5°, along nav z, symmetric about mid-stroke.
void TestGravityRemoval::observedModeOnASensorTurningBetweenRestsLeavesTheChordError()
{
    const Tilt before{0.0, 0.0};
    const Tilt after{3.0 * kDeg, 4.0 * kDeg};
    Window w = stillWindow(Vec3::Zero(), 180);
    const double t1 = w.tS[w.motion.begin];
    const double t2 = w.tS[w.motion.end - 1];
    std::vector<Tilt> tilt(w.tS.size());
    for (std::size_t k = 0; k < w.tS.size(); ++k) {
        const double u = std::clamp((w.tS[k] - t1) / (t2 - t1), 0.0, 1.0);
        tilt[k] = {before.rollRad + u * (after.rollRad - before.rollRad), before.pitchRad + u * (after.pitchRad - before.pitchRad)};
        w.accelG[k] = accelnav::test::bodyReadingG(tilt[k], Vec3::Zero());
    }
    QVERIFY(largest(removeGravity(GravityRemover::Mode::Nominal, w, tilt)) < 1e-12);

    const std::vector<Vec3> a = removeGravity(GravityRemover::Mode::Observed, w, tilt);
    const double delta = std::acos(accelnav::dsp::gravityInBody(before, 1.0).dot(accelnav::dsp::gravityInBody(after, 1.0)));
    const double bound = kG * (1.0 - std::cos(delta / 2.0));
    const double worst = largest(a);
    qInfo("observed mode, tilt change %.2f°: largest residual %.4f m/s² (chord bound %.4f)", delta / kDeg, worst, bound);
    QVERIFY2(worst <= 1.02 * bound && worst > 0.9 * bound, qPrintable(QString::number(worst)));
    for (std::size_t k = 0; k < a.size(); ++k) {
        if (k < w.motion.begin || k >= w.motion.end)
            QVERIFY(a[k].norm() < 1e-12);   // the rests themselves are exact
        else
            QVERIFY(std::abs(a[k].z()) >= 0.99 * a[k].norm() - 1e-12);
    }
}

QTEST_APPLESS_MAIN(TestGravityRemoval)
#include "tst_gravity_removal.moc"
