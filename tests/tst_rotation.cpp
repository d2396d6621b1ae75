// Unit tests of the body-to-navigation rotation C_b^n = Rz(ψ)·Ry(θ)·Rx(φ)
// (seed eqs. 2.18/3.3; docs/pipeline.md §1).

#include "dsp/rotation.h"
#include "dsp/tilt.h"

#include "dsp_test_signals.h"

#include <QTest>

#include <cmath>
#include <numbers>
#include <vector>

using accelnav::dsp::Mat3;
using accelnav::dsp::Tilt;
using accelnav::dsp::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

class TestRotation final : public QObject {
    Q_OBJECT

private slots:
    void bodyToNavIsAProperRotation_data();
    void bodyToNavIsAProperRotation();
    void bodyToNavIsTheProductOfElementaryRotations_data();
    void bodyToNavIsTheProductOfElementaryRotations();
    void stillTiltedSensorReadsGravityAlongNavZ_data();
    void stillTiltedSensorReadsGravityAlongNavZ();
    void elementaryAxesGoWhereTheConventionSays();
    void rotateBodyToNavAppliesTheMatrixWithZeroYaw();
    void rotationFromGravityEqualsTheRotationOfItsTilt();
};

namespace {

void addPoseRows()
{
    QTest::addColumn<double>("rollDeg");
    QTest::addColumn<double>("pitchDeg");
    QTest::addColumn<double>("yawDeg");
    QTest::newRow("identity") << 0.0 << 0.0 << 0.0;
    QTest::newRow("30, -20, 0") << 30.0 << -20.0 << 0.0;
    QTest::newRow("-170, 80, 0") << -170.0 << 80.0 << 0.0;
    QTest::newRow("45, 45, 60") << 45.0 << 45.0 << 60.0;
    QTest::newRow("10, -5, -135") << 10.0 << -5.0 << -135.0;
    QTest::newRow("179, -89, 12") << 179.0 << -89.0 << 12.0;
    QTest::newRow("2, 3, 0 (the benchmark's tilt)") << 2.0 << 3.0 << 0.0;
}

} // namespace

void TestRotation::bodyToNavIsAProperRotation_data()
{
    addPoseRows();
}

void TestRotation::bodyToNavIsAProperRotation()
{
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    QFETCH(double, yawDeg);
    const Mat3 c = accelnav::dsp::bodyToNav({rollDeg * kDeg, pitchDeg * kDeg}, yawDeg * kDeg);
    const Mat3 ctc = c.transpose() * c;
    QVERIFY2((ctc - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-14, "not orthonormal");
    QVERIFY2(std::abs(c.determinant() - 1.0) < 1e-14, "det ≠ 1 (a reflection?)");
}

void TestRotation::bodyToNavIsTheProductOfElementaryRotations_data()
{
    addPoseRows();
}

void TestRotation::bodyToNavIsTheProductOfElementaryRotations()
{
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    QFETCH(double, yawDeg);
    const Tilt tilt{rollDeg * kDeg, pitchDeg * kDeg};
    const Mat3 c = accelnav::dsp::bodyToNav(tilt, yawDeg * kDeg);
    const Mat3 expected = accelnav::test::elementaryBodyToNav(tilt, yawDeg * kDeg);
    QVERIFY((c - expected).cwiseAbs().maxCoeff() < 1e-14);
    // The other product order (eq. 2.17's misprint) differs whenever two angles are non-zero.
    if (rollDeg != 0.0 && pitchDeg != 0.0) {
        const Mat3 reversed = Mat3(Eigen::AngleAxisd(tilt.rollRad, Vec3::UnitX()))
            * Mat3(Eigen::AngleAxisd(tilt.pitchRad, Vec3::UnitY())) * Mat3(Eigen::AngleAxisd(yawDeg * kDeg, Vec3::UnitZ()));
        QVERIFY((c - reversed).cwiseAbs().maxCoeff() > 1e-3);
    }
}

void TestRotation::stillTiltedSensorReadsGravityAlongNavZ_data()
{
    addPoseRows();
}

// A still sensor reads f_b = (C_b^n)^T [0, 0, g] (eqs. 5.12–5.14, which do not depend on
// yaw); C_b^n must bring it back to [0, 0, g] for any yaw.
void TestRotation::stillTiltedSensorReadsGravityAlongNavZ()
{
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    QFETCH(double, yawDeg);
    const double g = accelnav::dsp::kStandardGravityMs2;
    const Tilt tilt{rollDeg * kDeg, pitchDeg * kDeg};
    const Vec3 fBody = accelnav::dsp::gravityInBody(tilt, g);
    const Vec3 fNav = accelnav::dsp::bodyToNav(tilt, yawDeg * kDeg) * fBody;
    QVERIFY2((fNav - Vec3(0.0, 0.0, g)).cwiseAbs().maxCoeff() < 1e-12,
             qPrintable(QStringLiteral("%1 %2 %3").arg(fNav.x()).arg(fNav.y()).arg(fNav.z())));
    // A moving sensor: the body reading built from physics rotates back to a_n + g.
    const Vec3 aNav(0.31, -0.12, 0.05);
    const Vec3 reading = accelnav::test::bodyReadingG(tilt, aNav, g);
    const Vec3 back = g * accelnav::dsp::rotateBodyToNav(tilt, reading) - Vec3(0.0, 0.0, g);
    QVERIFY((back - aNav).cwiseAbs().maxCoeff() < 1e-12);
}

void TestRotation::elementaryAxesGoWhereTheConventionSays()
{
    // Roll 90° about x: body y points up (a sensor on its side reads +1 g on y).
    QVERIFY((accelnav::dsp::bodyToNav({90.0 * kDeg, 0.0}) * Vec3::UnitY() - Vec3::UnitZ()).norm() < 1e-15);
    // Pitch 90° about y: body x points down (f_x = −g·sin θ, eq. 5.12).
    QVERIFY((accelnav::dsp::bodyToNav({0.0, 90.0 * kDeg}) * Vec3::UnitX() + Vec3::UnitZ()).norm() < 1e-15);
    // Yaw 90° about z: body x points along nav y.
    QVERIFY((accelnav::dsp::bodyToNav({0.0, 0.0}, 90.0 * kDeg) * Vec3::UnitX() - Vec3::UnitY()).norm() < 1e-15);
}

void TestRotation::rotateBodyToNavAppliesTheMatrixWithZeroYaw()
{
    const Tilt tilt{0.3, -0.2};
    const Vec3 v(0.4, -1.1, 2.5);
    const Vec3 rotated = accelnav::dsp::rotateBodyToNav(tilt, v);
    const Vec3 expected = accelnav::dsp::bodyToNav(tilt, 0.0) * v;
    QVERIFY((rotated - expected).cwiseAbs().maxCoeff() < 1e-15);
    QVERIFY(std::abs(rotated.norm() - v.norm()) < 1e-14);
}

QTEST_APPLESS_MAIN(TestRotation)
void TestRotation::rotationFromGravityEqualsTheRotationOfItsTilt()
{
    // Any reading, scaled or not, even straight down or along x (roll undefined: 0).
    const std::vector<Vec3> readings = {Vec3(0.0, 0.0, 1.0),        Vec3(0.03, -0.05, 0.998),  Vec3(-0.5, 0.4, 0.77),
                                        Vec3(0.2, 0.9, -0.3),       Vec3(0.0, 0.0, -1.0),      Vec3(1.0, 0.0, 0.0),
                                        Vec3(-0.01, 0.02, 2.5),     Vec3(0.7, -0.7, 0.1)};
    for (const Vec3& g : readings) {
        const Mat3 expected = accelnav::dsp::bodyToNav(accelnav::dsp::tiltFromGravity(g));
        const Mat3 actual = accelnav::dsp::bodyToNavFromGravity(g);
        QVERIFY2((expected - actual).cwiseAbs().maxCoeff() < 1e-14,
                 qPrintable(QStringLiteral("%1 %2 %3").arg(g.x()).arg(g.y()).arg(g.z())));
    }
}

#include "tst_rotation.moc"
