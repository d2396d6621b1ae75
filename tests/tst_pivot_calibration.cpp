// Unit tests of the pivot calibration of the tip from the pointer's accelerometer and
// gyroscope (docs/pipeline.md §15), on recordings built from exact kinematics.

#include "dsp/inertial/pivot_calibration.h"

#include "pivot_test_recording.h"

#include <QTest>

#include <cmath>
#include <vector>

using accelnav::dsp::Calibration;
using accelnav::dsp::CalibrationModel;
using accelnav::dsp::FindingCode;
using accelnav::dsp::PivotCalibrationResult;
using accelnav::dsp::PivotCalibrationSettings;
using accelnav::dsp::Sample;
using accelnav::dsp::Vec3;
using accelnav::test::PivotRecordingSpec;
using accelnav::test::pivotRecording;

namespace {

/// Distance of the fitted tip from the true one, mm.
double tipErrorMm(const PivotCalibrationResult& result, const PivotRecordingSpec& spec)
{
    return (result.tipOffsetCm / 100.0 - spec.tipOffsetM).norm() * 1000.0;
}

QString describe(const PivotCalibrationResult& r, const PivotRecordingSpec& spec)
{
    return QStringLiteral("tip %1 %2 %3 cm (true %4 %5 %6), error %7 mm, σ %8 %9 %10 mm, residual %11 mm, swept %12°, "
                          "axes %13° %14°, %15 reasons")
        .arg(r.tipOffsetCm.x(), 0, 'f', 3).arg(r.tipOffsetCm.y(), 0, 'f', 3).arg(r.tipOffsetCm.z(), 0, 'f', 3)
        .arg(spec.tipOffsetM.x() * 100).arg(spec.tipOffsetM.y() * 100).arg(spec.tipOffsetM.z() * 100)
        .arg(tipErrorMm(r, spec), 0, 'f', 3)
        .arg(r.tipOffsetSigmaMm.x(), 0, 'f', 3).arg(r.tipOffsetSigmaMm.y(), 0, 'f', 3).arg(r.tipOffsetSigmaMm.z(), 0, 'f', 3)
        .arg(r.residualMm, 0, 'f', 2).arg(r.sweptDeg, 0, 'f', 1)
        .arg(r.sweepAxesDeg.x(), 0, 'f', 1).arg(r.sweepAxesDeg.y(), 0, 'f', 1).arg(r.reasons.size());
}

} // namespace

class TestPivotCalibration final : public QObject {
    Q_OBJECT

private slots:
    void findsTheTipWithin2mm_data();
    void findsTheTipWithin2mm();
    void exactDataGiveTheExactTip();
    void gyroBiasIsTakenFromTheFirstRest();
    void calibrationIsAppliedFirst();
    void oneAxisTurnIsRefused();
    void smallSweepIsRefused();
    void recordingWithoutGyroIsRefused();
    void shortRecordingIsRefused();
};

// The acceptance: offsets of 8–15 cm, ±20–30° about two axes, 2–5 mg and
// 0.05–0.2 deg/s of noise, a gyro bias, 100–400 Hz: the tip within 2 mm.
void TestPivotCalibration::findsTheTipWithin2mm_data()
{
    QTest::addColumn<double>("rateHz");
    QTest::addColumn<Vec3>("tipM");
    QTest::addColumn<double>("amplitudeDeg");
    QTest::addColumn<double>("accelNoiseMg");
    QTest::addColumn<double>("gyroNoiseDps");
    QTest::addColumn<unsigned>("seed");
    QTest::newRow("100 Hz, 8 cm, ±20°, 5 mg, 0.2 dps") << 100.0 << Vec3(0.01, 0.0, 0.079) << 20.0 << 5.0 << 0.2 << 1u;
    QTest::newRow("200 Hz, 12 cm, ±25°, 3 mg, 0.1 dps") << 200.0 << Vec3(0.02, -0.015, 0.118) << 25.0 << 3.0 << 0.1 << 2u;
    QTest::newRow("400 Hz, 15 cm, ±30°, 2 mg, 0.05 dps") << 400.0 << Vec3(-0.01, 0.02, -0.148) << 30.0 << 2.0 << 0.05 << 3u;
    QTest::newRow("200 Hz, 10 cm sideways, ±20°, 5 mg, 0.2 dps") << 200.0 << Vec3(0.1, 0.0, 0.0) << 20.0 << 5.0 << 0.2 << 4u;
}

void TestPivotCalibration::findsTheTipWithin2mm()
{
    QFETCH(double, rateHz);
    QFETCH(Vec3, tipM);
    QFETCH(double, amplitudeDeg);
    QFETCH(double, accelNoiseMg);
    QFETCH(double, gyroNoiseDps);
    QFETCH(unsigned, seed);
    PivotRecordingSpec spec;
    spec.rateHz = rateHz;
    spec.tipOffsetM = tipM;
    spec.amplitudeXDeg = amplitudeDeg;
    spec.amplitudeYDeg = 0.8 * amplitudeDeg;
    spec.accelNoiseMg = accelNoiseMg;
    spec.gyroNoiseDps = gyroNoiseDps;
    spec.seed = seed;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    qInfo("%s", qPrintable(describe(r, spec)));
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    QVERIFY2(tipErrorMm(r, spec) < 2.0, qPrintable(describe(r, spec)));
    // The stated 1σ is honest: each component within 4σ (and σ itself well under the 2 mm).
    for (int axis = 0; axis < 3; ++axis) {
        const double errorMm = std::abs(r.tipOffsetCm[axis] * 10.0 - tipM[axis] * 1000.0);
        QVERIFY2(errorMm < 4.0 * r.tipOffsetSigmaMm[axis] + 0.3, qPrintable(describe(r, spec)));
        QVERIFY2(r.tipOffsetSigmaMm[axis] < 1.0, qPrintable(describe(r, spec)));
    }
    QVERIFY2(r.sweptDeg > amplitudeDeg * 0.9, qPrintable(describe(r, spec)));
}

// Without noise and bias the only error left is that of the numerical derivatives and the
// orientation's integration: far below a tenth of a millimetre.
void TestPivotCalibration::exactDataGiveTheExactTip()
{
    PivotRecordingSpec spec;
    spec.accelNoiseMg = 0.0;
    spec.gyroNoiseDps = 0.0;
    spec.gyroBiasDps = Vec3::Zero();
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    qInfo("%s", qPrintable(describe(r, spec)));
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    QVERIFY2(tipErrorMm(r, spec) < 0.1, qPrintable(describe(r, spec)));
    QVERIFY2(r.residualMm < 0.1, qPrintable(describe(r, spec)));
}

// The rest at the start gives the gyro bias to within the noise's standard error
// (0.1 deg/s over 400 samples: 0.005 deg/s), and the tilt.
void TestPivotCalibration::gyroBiasIsTakenFromTheFirstRest()
{
    PivotRecordingSpec spec;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    const double standardError = spec.gyroNoiseDps / std::sqrt(r.restS * spec.rateHz);
    QVERIFY2((r.gyroBiasDps - spec.gyroBiasDps).cwiseAbs().maxCoeff() < 4.0 * standardError,
             qPrintable(QStringLiteral("bias %1 %2 %3, rest %4 s").arg(r.gyroBiasDps.x()).arg(r.gyroBiasDps.y())
                            .arg(r.gyroBiasDps.z()).arg(r.restS)));
    QVERIFY2(r.restS > 1.5 && r.restS <= spec.restS, qPrintable(QString::number(r.restS)));
}

// A raw recording with a 30 mg accelerometer bias and its calibration gives the tip the
// calibrated one gives (both with an accelerometer model, so b_a has the same prior).
void TestPivotCalibration::calibrationIsAppliedFirst()
{
    PivotRecordingSpec spec;
    Calibration none;
    none.model = CalibrationModel::SixPosition;   // bias 0, scale 1: the readings as they are
    const PivotCalibrationResult clean = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), none);
    spec.accelBiasG = Vec3(0.03, -0.02, 0.025);
    Calibration calibration;
    calibration.model = CalibrationModel::SixPosition;
    calibration.biasG = spec.accelBiasG;
    calibration.gyroBiasDps = spec.gyroBiasDps;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), calibration);
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    QVERIFY2((r.tipOffsetCm - clean.tipOffsetCm).norm() < 1e-6, qPrintable(describe(r, spec)));
    QVERIFY2((r.gyroBiasDps - clean.gyroBiasDps).norm() < 1e-9, qPrintable(describe(r, spec)));
    // Without the calibration the bias is fitted as b_a (with the gravity at the rest,
    // which the bias also shifts), so the tip stays within the 2 mm and b_a is the bias.
    const PivotCalibrationResult uncalibrated = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    QVERIFY2(tipErrorMm(uncalibrated, spec) < 2.0, qPrintable(describe(uncalibrated, spec)));
    QVERIFY2((uncalibrated.accelBiasG - spec.accelBiasG).cwiseAbs().maxCoeff() < 0.001,
             qPrintable(QStringLiteral("b_a %1 %2 %3 g").arg(uncalibrated.accelBiasG.x()).arg(uncalibrated.accelBiasG.y())
                            .arg(uncalibrated.accelBiasG.z())));
}

void TestPivotCalibration::oneAxisTurnIsRefused()
{
    PivotRecordingSpec spec;
    spec.amplitudeYDeg = 0.0;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    QVERIFY2(!r.accepted, qPrintable(describe(r, spec)));
    QVERIFY(r.refusedFor(FindingCode::PivotSingleAxis));
    QVERIFY(!r.refusedFor(FindingCode::PivotSweepTooSmall));
    QVERIFY(r.sweepAxesDeg.y() < 0.05 * r.sweepAxesDeg.x());
    // A second axis of a fifth of the first is enough.
    spec.amplitudeYDeg = 0.3 * spec.amplitudeXDeg;
    const PivotCalibrationResult two = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    QVERIFY2(two.accepted, qPrintable(describe(two, spec)));
}

void TestPivotCalibration::smallSweepIsRefused()
{
    PivotRecordingSpec spec;
    spec.amplitudeXDeg = 9.0;
    spec.amplitudeYDeg = 7.0;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    QVERIFY2(!r.accepted, qPrintable(describe(r, spec)));
    QVERIFY(r.refusedFor(FindingCode::PivotSweepTooSmall));
    QVERIFY(!r.refusedFor(FindingCode::PivotSingleAxis));
    QVERIFY(r.sweptDeg < 15.0 && r.sweptDeg > 8.0);
}

void TestPivotCalibration::recordingWithoutGyroIsRefused()
{
    std::vector<Sample> samples = pivotRecording(PivotRecordingSpec{});
    for (Sample& s : samples)
        s.hasGyro = false;
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(samples, Calibration{});
    QVERIFY(!r.accepted);
    QVERIFY(r.refusedFor(FindingCode::PivotNoGyro));
    QCOMPARE(r.reasons.size(), std::size_t{1});
}

void TestPivotCalibration::shortRecordingIsRefused()
{
    std::vector<Sample> samples = pivotRecording(PivotRecordingSpec{});
    samples.resize(300);
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(samples, Calibration{});
    QVERIFY(!r.accepted);
    QVERIFY(r.refusedFor(FindingCode::PivotTooFewSamples));
    // Long enough in samples, but only the rest and a second of turning.
    samples = pivotRecording(PivotRecordingSpec{});
    samples.resize(static_cast<std::size_t>(3.0 * 200.0));
    const PivotCalibrationResult brief = accelnav::dsp::fitPivotCalibration(samples, Calibration{});
    QVERIFY(brief.refusedFor(FindingCode::PivotTooFewSamples));
}

QTEST_APPLESS_MAIN(TestPivotCalibration)

#include "tst_pivot_calibration.moc"
