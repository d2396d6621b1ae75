// Unit tests of applying a calibration (seed §2.2.3, §3.3.1, Table 4.1; docs/pipeline.md §3).
// Fitting a calibration from poses lives in calibration_fit.h and is not tested here.

#include "dsp/calibration.h"

#include <QTest>

#include <Eigen/LU>

#include <cmath>
#include <string>

using accelnav::dsp::Calibration;
using accelnav::dsp::CalibrationModel;
using accelnav::dsp::Mat3;
using accelnav::dsp::Vec3;

Q_DECLARE_METATYPE(accelnav::dsp::Vec3)

class TestCalibrationApply final : public QObject {
    Q_OBJECT

private slots:
    void identityPassesTheRawReading();
    void seedTable41GivesBiasAndScaleOfEquations25And26_data();
    void seedTable41GivesBiasAndScaleOfEquations25And26();
    void seedTable41MapsItsOwnPosesToPlusMinusOneG();
    void sixPositionInvertsBiasAndScale_data();
    void sixPositionInvertsBiasAndScale();
    void fullModelInvertsCrossAxisCoupling();
    void modelNamesRoundTrip();
};

void TestCalibrationApply::identityPassesTheRawReading()
{
    const Calibration identity;
    QCOMPARE(identity.model, CalibrationModel::Identity);
    const Vec3 raw(0.015625, -0.03125, 1.0);
    QCOMPARE(identity.apply(raw), raw);
}

// bias = (g+ + g−)/2 (eq. 2.5) and scale = (g+ − g−)/2 (eq. 2.6) of the seed's readings,
// worked out by hand: x (1.095238095 − 1.014578032)/2 = 0.0403300315,
// (1.095238095 + 1.014578032)/2 = 1.0549080635; y 0.003968254, 1.011111111;
// z 0.026984127, 1.007142857.
void TestCalibrationApply::seedTable41GivesBiasAndScaleOfEquations25And26_data()
{
    QTest::addColumn<int>("axis");
    QTest::addColumn<double>("biasG");
    QTest::addColumn<double>("scale");
    QTest::newRow("x") << 0 << 0.0403300315 << 1.0549080635;
    QTest::newRow("y") << 1 << 0.003968254 << 1.011111111;
    QTest::newRow("z") << 2 << 0.026984127 << 1.007142857;
}

void TestCalibrationApply::seedTable41GivesBiasAndScaleOfEquations25And26()
{
    QFETCH(int, axis);
    QFETCH(double, biasG);
    QFETCH(double, scale);
    const Calibration c = Calibration::fromSeedTable41();
    QCOMPARE(c.model, CalibrationModel::SixPosition);
    QVERIFY(std::abs(c.biasG[axis] - biasG) < 1e-9);
    QVERIFY(std::abs(c.scale[axis] - scale) < 1e-9);
}

void TestCalibrationApply::seedTable41MapsItsOwnPosesToPlusMinusOneG()
{
    const Calibration c = Calibration::fromSeedTable41();
    const Vec3 plus(1.095238095, 1.015079365, 1.034126984);
    const Vec3 minus(-1.014578032, -1.007142857, -0.98015873);
    for (int axis = 0; axis < 3; ++axis) {
        // In the pose "axis along gravity" the other two axes read their bias.
        Vec3 up = c.biasG;
        up[axis] = plus[axis];
        Vec3 down = c.biasG;
        down[axis] = minus[axis];
        Vec3 expectedUp = Vec3::Zero();
        expectedUp[axis] = 1.0;
        QVERIFY((c.apply(up) - expectedUp).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY((c.apply(down) + expectedUp).cwiseAbs().maxCoeff() < 1e-12);
    }
}

// A device reading raw = scale ∘ f + bias is brought back to f exactly.
void TestCalibrationApply::sixPositionInvertsBiasAndScale_data()
{
    QTest::addColumn<Vec3>("fG");
    QTest::newRow("flat") << Vec3(0.0, 0.0, 1.0);
    QTest::newRow("tilted") << Vec3(0.1736, -0.0872, 0.9810);
    QTest::newRow("moving") << Vec3(0.45, -1.2, 0.3);
}

void TestCalibrationApply::sixPositionInvertsBiasAndScale()
{
    QFETCH(Vec3, fG);
    const Vec3 bias(0.04, -0.012, 0.027);
    const Vec3 scale(1.055, 0.98, 1.007);
    const Calibration c = Calibration::fromAxisExtremes(scale + bias, -scale + bias);
    QVERIFY((c.biasG - bias).cwiseAbs().maxCoeff() < 1e-15);
    QVERIFY((c.scale - scale).cwiseAbs().maxCoeff() < 1e-15);
    const Vec3 raw = scale.cwiseProduct(fG) + bias;
    QVERIFY((c.apply(raw) - fG).cwiseAbs().maxCoeff() < 1e-14);
}

void TestCalibrationApply::fullModelInvertsCrossAxisCoupling()
{
    Mat3 sensor;
    sensor << 1.03, 0.02, -0.01,
              -0.015, 0.97, 0.025,
              0.01, -0.02, 1.01;
    const Vec3 bias(0.02, -0.03, 0.01);
    Calibration c;
    c.model = CalibrationModel::Full;
    c.biasG = bias;
    c.matrix = sensor.inverse();
    for (const Vec3& f : {Vec3(0.0, 0.0, 1.0), Vec3(0.6, -0.8, 0.0), Vec3(-0.3, 0.2, -0.93)})
        QVERIFY((c.apply(sensor * f + bias) - f).cwiseAbs().maxCoeff() < 1e-14);
    // The per-axis model cannot undo the coupling: its best diagonal still misses.
    Calibration diagonal = Calibration::fromAxisExtremes(sensor.diagonal() + bias, -sensor.diagonal() + bias);
    const Vec3 f(0.6, -0.8, 0.0);
    QVERIFY((diagonal.apply(sensor * f + bias) - f).cwiseAbs().maxCoeff() > 0.01);
}

void TestCalibrationApply::modelNamesRoundTrip()
{
    for (CalibrationModel m : {CalibrationModel::Identity, CalibrationModel::SixPosition, CalibrationModel::Full}) {
        CalibrationModel parsed = CalibrationModel::Identity;
        QVERIFY(accelnav::dsp::parseCalibrationModel(accelnav::dsp::toString(m), parsed));
        QCOMPARE(parsed, m);
    }
    QCOMPARE(std::string(accelnav::dsp::toString(CalibrationModel::SixPosition)), std::string("six-position"));
    QCOMPARE(std::string(accelnav::dsp::toString(CalibrationModel::Full)), std::string("full"));
    CalibrationModel parsed = CalibrationModel::Full;
    QVERIFY(!accelnav::dsp::parseCalibrationModel("six_position", parsed));
    QVERIFY(!accelnav::dsp::parseCalibrationModel("", parsed));
    QCOMPARE(parsed, CalibrationModel::Full);
}

QTEST_APPLESS_MAIN(TestCalibrationApply)
#include "tst_calibration_apply.moc"
