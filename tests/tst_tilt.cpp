// Unit tests of roll/pitch from gravity (seed eqs. 5.12–5.16, docs/pipeline.md §1) and of the tilt
// estimator through a stroke (seed §3.4, eqs. 3.9–3.18).

#include "dsp/tilt.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using accelnav::dsp::IndexRange;
using accelnav::dsp::Tilt;
using accelnav::dsp::TiltEstimator;
using accelnav::dsp::Vec3;

Q_DECLARE_METATYPE(accelnav::dsp::Vec3)

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Tilt deg(double rollDeg, double pitchDeg)
{
    return {rollDeg * kDeg, pitchDeg * kDeg};
}

} // namespace

class TestTilt final : public QObject {
    Q_OBJECT

private slots:
    void anglesFromHandComputedPoses_data();
    void anglesFromHandComputedPoses();
    void gravityInBodyReadsTheSeedEquations();
    void tiltFromGravityInvertsGravityInBody();
    void gravityInBodyInvertsTiltFromGravity();
    void estimatorHoldsTheRestsAndInterpolatesLinearlyInTime();
    void averagingModesDifferOnNoisyRests_data();
    void averagingModesDifferOnNoisyRests();
    void tiltChangeIsTheAngleBetweenTheGravityDirections();
    void missingRestTakesTheOtherOne();
};

// Readings in g written out by hand from f = g·(−sinθ, sinφ·cosθ, cosφ·cosθ) (eqs. 5.12–5.14):
// sin 30° = 0.5, cos 30° = 0.8660254038, sin 20° = 0.3420201433, cos 20° = 0.9396926208,
// cos 30°·cos 20° = 0.8137976813, 0.5·cos 20° = 0.4698463104.
void TestTilt::anglesFromHandComputedPoses_data()
{
    QTest::addColumn<Vec3>("fG");
    QTest::addColumn<double>("rollDeg");
    QTest::addColumn<double>("pitchDeg");
    QTest::newRow("flat, face up") << Vec3(0.0, 0.0, 1.0) << 0.0 << 0.0;
    QTest::newRow("rolled 30°") << Vec3(0.0, 0.5, 0.8660254038) << 30.0 << 0.0;
    QTest::newRow("pitched -20°") << Vec3(0.3420201433, 0.0, 0.9396926208) << 0.0 << -20.0;
    QTest::newRow("rolled 30°, pitched -20°") << Vec3(0.3420201433, 0.4698463104, 0.8137976813) << 30.0 << -20.0;
    QTest::newRow("same, at 0.98 g") << Vec3(0.3351797404, 0.4604493842, 0.7975217277) << 30.0 << -20.0;
    // sin 45° = 0.7071067812, sin 10°·cos 45° = 0.1227878040, cos 10°·cos 45° = 0.6963642403.
    QTest::newRow("rolled -10°, pitched 45°") << Vec3(-0.7071067812, -0.1227878040, 0.6963642403) << -10.0 << 45.0;
    QTest::newRow("rolled 150° (face down)") << Vec3(0.0, 0.5, -0.8660254038) << 150.0 << 0.0;
    QTest::newRow("on its side, y up") << Vec3(0.0, 1.0, 0.0) << 90.0 << 0.0;
}

void TestTilt::anglesFromHandComputedPoses()
{
    QFETCH(Vec3, fG);
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    // The readings carry ten significant digits: 1e-9 rad is ≈ 6e-8°.
    const Tilt t = accelnav::dsp::tiltFromGravity(fG);
    QVERIFY2(std::abs(t.rollRad - rollDeg * kDeg) < 1e-9, qPrintable(QString::number(t.rollRad / kDeg, 'g', 12)));
    QVERIFY2(std::abs(t.pitchRad - pitchDeg * kDeg) < 1e-9, qPrintable(QString::number(t.pitchRad / kDeg, 'g', 12)));
    QCOMPARE(accelnav::dsp::rollFromGravity(fG), t.rollRad);
    QCOMPARE(accelnav::dsp::pitchFromGravity(fG), t.pitchRad);
}

void TestTilt::gravityInBodyReadsTheSeedEquations()
{
    const double g = 9.80665;
    const Vec3 f = accelnav::dsp::gravityInBody(deg(30.0, -20.0), g);
    const Vec3 expected = g * Vec3(0.3420201433, 0.4698463104, 0.8137976813);
    QVERIFY((f - expected).cwiseAbs().maxCoeff() < 1e-9);
    QVERIFY((accelnav::dsp::gravityInBody(deg(0.0, 0.0), 1.0) - Vec3(0.0, 0.0, 1.0)).norm() < 1e-15);
    // Pitch nose up 90°: gravity along −x (eq. 5.12).
    QVERIFY((accelnav::dsp::gravityInBody(deg(0.0, 90.0), 1.0) - Vec3(-1.0, 0.0, 0.0)).norm() < 1e-15);
    QVERIFY(std::abs(f.norm() - g) < 1e-12);
}

void TestTilt::tiltFromGravityInvertsGravityInBody()
{
    // Pitch strictly inside ±90°, where roll is defined.
    for (double rollDeg = -175.0; rollDeg <= 175.0; rollDeg += 12.5) {
        for (double pitchDeg = -85.0; pitchDeg <= 85.0; pitchDeg += 8.5) {
            for (double g : {1.0, 0.97, 9.80665}) {
                const Tilt back = accelnav::dsp::tiltFromGravity(accelnav::dsp::gravityInBody(deg(rollDeg, pitchDeg), g));
                QVERIFY2(std::abs(back.rollRad - rollDeg * kDeg) < 1e-12 && std::abs(back.pitchRad - pitchDeg * kDeg) < 1e-12,
                         qPrintable(QStringLiteral("%1°, %2°").arg(rollDeg).arg(pitchDeg)));
            }
        }
    }
}

void TestTilt::gravityInBodyInvertsTiltFromGravity()
{
    const std::vector<Vec3> readings = {
        {0.01, -0.02, 1.03}, {-0.7, 0.1, 0.7}, {0.3, -0.9, -0.2}, {0.0, 0.0, -1.0}, {0.5, 0.5, 0.5}, {-0.02, 0.99, 0.05},
    };
    for (const Vec3& f : readings) {
        const Vec3 back = accelnav::dsp::gravityInBody(accelnav::dsp::tiltFromGravity(f), f.norm());
        QVERIFY((back - f).norm() < 1e-14);
    }
}

// seed eqs. 3.9–3.14: φ(t) = a·t + b with a = (φ2 − φ1)/(t2 − t1), b = φ1 − a·t1, and the
// same for θ; φ1/θ1 before t1, φ2/θ2 from t2. Here t1 = tS[motion.begin] and t2 is the
// last motion sample tS[motion.end − 1] (the pipeline's convention for t2 throughout).
// Uneven time stamps check the interpolation runs in time, not in sample index.
void TestTilt::estimatorHoldsTheRestsAndInterpolatesLinearlyInTime()
{
    const Tilt before = deg(5.0, -3.0);
    const Tilt after = deg(8.0, 1.5);
    std::vector<double> tS(160);
    std::vector<Vec3> a(160);
    for (std::size_t k = 0; k < tS.size(); ++k) {
        const auto kd = static_cast<double>(k);
        tS[k] = kd / 120.0 + 0.002 * std::sin(1.7 * kd);   // jittered but increasing
        if (k < 10 || k >= 150)
            a[k] = Vec3(0.9, -0.4, 0.1);   // outside the rest windows: must be ignored
        else if (k < 50)
            a[k] = accelnav::dsp::gravityInBody(before, 1.0);
        else if (k < 110)
            a[k] = Vec3(0.2 * std::sin(kd), 0.5, 1.4);   // the stroke: never used for tilt
        else
            a[k] = accelnav::dsp::gravityInBody(after, 1.0);
    }
    TiltEstimator estimator;
    std::vector<Tilt> out;
    estimator.estimate(tS, a, IndexRange{10, 50}, IndexRange{50, 110}, IndexRange{110, 150}, out);
    QCOMPARE(out.size(), tS.size());

    const double t1 = tS[50];
    const double t2 = tS[109];
    const double aRoll = (after.rollRad - before.rollRad) / (t2 - t1);    // eq. 3.11
    const double bRoll = -aRoll * t1 + before.rollRad;                     // eq. 3.12
    const double cPitch = (after.pitchRad - before.pitchRad) / (t2 - t1); // eq. 3.13
    const double dPitch = -cPitch * t1 + before.pitchRad;                  // eq. 3.14
    for (std::size_t k = 0; k < tS.size(); ++k) {
        double roll = before.rollRad;
        double pitch = before.pitchRad;
        if (k >= 110) {
            roll = after.rollRad;
            pitch = after.pitchRad;
        } else if (k >= 50) {
            roll = aRoll * tS[k] + bRoll;
            pitch = cPitch * tS[k] + dPitch;
        }
        QVERIFY2(std::abs(out[k].rollRad - roll) < 1e-12 && std::abs(out[k].pitchRad - pitch) < 1e-12,
                 qPrintable(QStringLiteral("k = %1: %2°/%3°").arg(k).arg(out[k].rollRad / kDeg).arg(out[k].pitchRad / kDeg)));
    }
    QVERIFY(std::abs(estimator.diagnostics().before.rollRad - before.rollRad) < 1e-12);
    QVERIFY(std::abs(estimator.diagnostics().after.pitchRad - after.pitchRad) < 1e-12);
}

// A sensor pitched 30° whose y reading alternates ±δ (vibration or noise). The angle of
// the mean vector is exactly 30°; the mean of the per-sample angles (eqs. 3.15–3.18)
// is pulled towards 0 because each noisy sample has a longer √(f_y² + f_z²):
// θ = atan2(sin 30°, √(δ² + cos² 30°)). Roll averages to 0 in both modes.
void TestTilt::averagingModesDifferOnNoisyRests_data()
{
    QTest::addColumn<double>("deltaG");
    QTest::newRow("δ = 0") << 0.0;
    QTest::newRow("δ = 0.05 g") << 0.05;
    QTest::newRow("δ = 0.1 g") << 0.1;
}

void TestTilt::averagingModesDifferOnNoisyRests()
{
    QFETCH(double, deltaG);
    const double s30 = 0.5;
    const double c30 = std::sqrt(3.0) / 2.0;
    std::vector<double> tS(100);
    std::vector<Vec3> a(100);
    for (std::size_t k = 0; k < a.size(); ++k) {
        tS[k] = static_cast<double>(k) / 120.0;
        a[k] = Vec3(-s30, k % 2 == 0 ? deltaG : -deltaG, c30);
    }
    const IndexRange rest{0, 40};
    const IndexRange motion{40, 60};
    const IndexRange restAfter{60, 100};

    TiltEstimator meanOfAngles({TiltEstimator::Averaging::MeanOfAngles});
    TiltEstimator angleOfMean({TiltEstimator::Averaging::AngleOfMean});
    std::vector<Tilt> out;
    meanOfAngles.estimate(tS, a, rest, motion, restAfter, out);
    const Tilt m = meanOfAngles.diagnostics().before;
    angleOfMean.estimate(tS, a, rest, motion, restAfter, out);
    const Tilt v = angleOfMean.diagnostics().before;

    const double biasedPitch = std::atan2(s30, std::hypot(deltaG, c30));
    QVERIFY2(std::abs(m.pitchRad - biasedPitch) < 1e-14, qPrintable(QString::number(m.pitchRad / kDeg, 'g', 12)));
    QVERIFY(std::abs(m.rollRad) < 1e-14);
    QVERIFY2(std::abs(v.pitchRad - 30.0 * kDeg) < 1e-14, qPrintable(QString::number(v.pitchRad / kDeg, 'g', 12)));
    QVERIFY(std::abs(v.rollRad) < 1e-14);
    // The bias is real, not rounding: 0.041° at δ = 0.05 g, 0.164° at δ = 0.1 g.
    if (deltaG > 0.0)
        QVERIFY(m.pitchRad < v.pitchRad - 0.03 * kDeg);
}

void TestTilt::tiltChangeIsTheAngleBetweenTheGravityDirections()
{
    // Flat before, (3°, 4°) after: g_after·g_before = cos 3°·cos 4°, 4.9985369° (not 3 + 4).
    std::vector<double> tS(90);
    std::vector<Vec3> a(90);
    for (std::size_t k = 0; k < a.size(); ++k) {
        tS[k] = static_cast<double>(k) / 120.0;
        a[k] = k < 45 ? Vec3(0.0, 0.0, 1.0) : accelnav::dsp::gravityInBody(deg(3.0, 4.0), 1.0);
    }
    TiltEstimator estimator;
    std::vector<Tilt> out;
    estimator.estimate(tS, a, IndexRange{0, 30}, IndexRange{30, 60}, IndexRange{60, 90}, out);
    const double expected = std::acos(std::cos(3.0 * kDeg) * std::cos(4.0 * kDeg));
    QVERIFY(std::abs(estimator.diagnostics().tiltChangeRad - expected) < 1e-9);
    QVERIFY(std::abs(expected / kDeg - 4.9985369) < 1e-6);
}

void TestTilt::missingRestTakesTheOtherOne()
{
    const Tilt after = deg(-4.0, 2.0);
    std::vector<double> tS(60);
    std::vector<Vec3> a(60);
    for (std::size_t k = 0; k < a.size(); ++k) {
        tS[k] = static_cast<double>(k) / 120.0;
        a[k] = k < 30 ? Vec3(0.3, 0.3, 0.3) : accelnav::dsp::gravityInBody(after, 1.0);
    }
    TiltEstimator estimator;
    std::vector<Tilt> out;
    estimator.estimate(tS, a, IndexRange{0, 0}, IndexRange{0, 30}, IndexRange{30, 60}, out);
    for (const Tilt& t : out)
        QVERIFY(std::abs(t.rollRad - after.rollRad) < 1e-12 && std::abs(t.pitchRad - after.pitchRad) < 1e-12);
    QVERIFY(std::abs(estimator.diagnostics().tiltChangeRad) < 1e-7);
}

QTEST_APPLESS_MAIN(TestTilt)
#include "tst_tilt.moc"
