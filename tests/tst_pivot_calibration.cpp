// Unit tests of the pivot calibration of the tip from the pointer's accelerometer and
// gyroscope (docs/pipeline.md §15), on recordings built from exact kinematics.

#include "dsp/inertial/pivot_calibration.h"

#include "pivot_test_recording.h"

#include <QTest>

#include <cmath>
#include <random>
#include <vector>

using accelnav::dsp::Calibration;
using accelnav::dsp::CalibrationModel;
using accelnav::dsp::FindingCode;
using accelnav::dsp::hasFinding;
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
    void smallSlowSweepsWithGyroScaleErrors_data();
    void smallSlowSweepsWithGyroScaleErrors();
    void smallSlowSweepsNeedTheOrientationErrors();
    void theCalibrationsAlignmentPinsTheSmallSweeps();
    void exactDataGiveTheExactTip();
    void gyroBiasIsTakenFromTheFirstRest();
    void calibrationIsAppliedFirst();
    void oneAxisTurnIsRefused();
    void smallSweepIsRefused();
    void recordingWithoutGyroIsRefused();
    void shortRecordingIsRefused();
    void recordingWithAHoleIsRefused();
    void aSixPositionCalibrationsCouplingIsFitted();
    void hostStampsGiveTheSensorsTip_data();
    void hostStampsGiveTheSensorsTip();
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

namespace {

/// One of the small, slow sweeps below.
struct SmallSweep {
    const char* name;
    Vec3 tipM;
    double amplitudeXDeg, amplitudeYDeg, frequencyXHz, frequencyYHz;
    Vec3 gyroScale;
    Vec3 accelRotationDeg;
    unsigned seed;
    bool within2mm;   ///< false: the sweep carries too little for 2 mm, and the fit must say so
};

/// The sweeps a hand makes when it is not told to sweep wide: ±10–20° at 0.25–0.45 Hz about
/// one axis and 1.3–1.7 times that about the other, for 15 s between rests of 2.5 s, with
/// the project's simulated gyro (docs/simulator.md §5: scale 1 ± 1 %, 0.07 deg/s of noise,
/// a drifting bias) and accelerometer (2 mg of noise, its axes turned by up to 1° from the
/// gyro's, which an upper-triangular calibration cannot remove).
const std::vector<SmallSweep>& smallSweeps()
{
    static const std::vector<SmallSweep> sweeps = {
        {"11 cm along z, ±18°/±13° at 0.30/0.45 Hz, scale +0.8 %", Vec3(0.005, 0.006, 0.11), 18.0, 13.0, 0.30, 0.45,
         Vec3(1.008, 1.0076, 1.0089), Vec3(0.4, -0.5, 0.2), 11u, true},
        {"12 cm along −x, ±10°/±17° at 0.40/0.56 Hz, scale ∓0.5 %", Vec3(-0.1186, -0.0013, 0.0001), 10.0, 17.0, 0.40, 0.56,
         Vec3(1.0022, 0.9949, 0.9941), Vec3(-0.3, 0.6, -0.2), 12u, true},
        {"14 cm along −x, ±20°/±15° at 0.45/0.65 Hz, scale −1 %", Vec3(-0.138, 0.02, -0.015), 20.0, 15.0, 0.45, 0.65,
         Vec3(0.99, 0.99, 0.99), Vec3(0.0, -0.8, 0.5), 14u, true},
        {"10 cm along z, ±15°/±15° at 0.35/0.50 Hz, scale ±1 %", Vec3(0.015, -0.01, 0.098), 15.0, 15.0, 0.35, 0.50,
         Vec3(1.01, 0.99, 1.005), Vec3(0.5, 0.5, 0.5), 15u, true},
        {"9 cm along z, ±12°/±12° at 0.25/0.40 Hz, scale ±1 %", Vec3(-0.01, 0.012, 0.088), 12.0, 12.0, 0.25, 0.40,
         Vec3(0.99, 1.01, 0.995), Vec3(0.7, 0.5, -0.3), 13u, false},
    };
    return sweeps;
}

PivotRecordingSpec specOf(const SmallSweep& sweep)
{
    PivotRecordingSpec spec;
    spec.restS = 2.5;
    spec.restEndS = 2.5;
    spec.sweepS = 15.0;
    spec.tipOffsetM = sweep.tipM;
    spec.amplitudeXDeg = sweep.amplitudeXDeg;
    spec.amplitudeYDeg = sweep.amplitudeYDeg;
    spec.frequencyXHz = sweep.frequencyXHz;
    spec.frequencyYHz = sweep.frequencyYHz;
    spec.gyroScale = sweep.gyroScale;
    spec.accelRotationDeg = sweep.accelRotationDeg;
    spec.accelNoiseMg = 2.0;
    spec.gyroNoiseDps = 0.07;
    spec.gyroBiasDriftDpsPerS = Vec3(0.004, -0.003, 0.002);
    spec.seed = sweep.seed;
    return spec;
}

} // namespace

void TestPivotCalibration::smallSlowSweepsWithGyroScaleErrors_data()
{
    QTest::addColumn<int>("index");
    for (std::size_t i = 0; i < smallSweeps().size(); ++i)
        QTest::newRow(smallSweeps()[i].name) << static_cast<int>(i);
}

// A 1 % scale error on a ±15° sweep leans the integrated orientation by 0.15°, which
// tilts the gravity the fit subtracts by 2.6 cm/s²: at 0.35 Hz that is the apparent
// acceleration of a 5 mm lever arm. Fitted with the tip, the scale errors and the
// accelerometer's rotation cost a little of the noise instead; where the sweep carries
// too little for 2 mm, the stated 1σ says so and the fit warns.
void TestPivotCalibration::smallSlowSweepsWithGyroScaleErrors()
{
    QFETCH(int, index);
    const SmallSweep& sweep = smallSweeps()[static_cast<std::size_t>(index)];
    const PivotRecordingSpec spec = specOf(sweep);
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{});
    qInfo("%s; gyro scale error %.2f %.2f %.2f %%, accelerometer rotation %.2f %.2f %.2f deg", qPrintable(describe(r, spec)),
          100.0 * r.gyroScaleError.x(), 100.0 * r.gyroScaleError.y(), 100.0 * r.gyroScaleError.z(), r.accelRotationDeg.x(),
          r.accelRotationDeg.y(), r.accelRotationDeg.z());
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    for (int axis = 0; axis < 3; ++axis) {
        const double errorMm = std::abs(r.tipOffsetCm[axis] * 10.0 - spec.tipOffsetM[axis] * 1000.0);
        QVERIFY2(errorMm < 4.0 * r.tipOffsetSigmaMm[axis] + 0.3, qPrintable(describe(r, spec)));
    }
    if (sweep.within2mm) {
        QVERIFY2(tipErrorMm(r, spec) < 2.0, qPrintable(describe(r, spec)));
    } else {
        QVERIFY2(hasFinding(r.warnings, FindingCode::PivotSweepTooSmall), qPrintable(describe(r, spec)));
        QVERIFY2(r.tipOffsetSigmaMm.norm() > 2.0, qPrintable(describe(r, spec)));
    }
    // The scale errors of the two axes it turned about, to a percent (not run away into the
    // other unknowns; their prior is 3 %).
    for (int axis = 0; axis < 2; ++axis)
        QVERIFY2(std::abs(r.gyroScaleError[axis] - (spec.gyroScale[axis] - 1.0)) < 0.01,
                 qPrintable(QStringLiteral("axis %1: %2 %").arg(axis).arg(100.0 * r.gyroScaleError[axis])));
}

// The same recordings without the orientation's errors among the unknowns (the fit as it
// was: tip, gravity at the rest, b_a and a linear tilt drift): the tip is off by more than
// the 2 mm on every one, which is what the regression above guards against.
void TestPivotCalibration::smallSlowSweepsNeedTheOrientationErrors()
{
    PivotCalibrationSettings plain;
    plain.fitTiltDriftRate = false;
    plain.fitGyroScale = false;
    plain.fitAccelRotation = false;
    plain.weighAxes = false;
    for (const SmallSweep& sweep : smallSweeps()) {
        const PivotRecordingSpec spec = specOf(sweep);
        const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(pivotRecording(spec), Calibration{}, plain);
        qInfo("%s: %s", sweep.name, qPrintable(describe(r, spec)));
        QVERIFY2(tipErrorMm(r, spec) > 2.0, qPrintable(describe(r, spec)));
    }
}

// What `calibrate` found from the turns between its poses (docs/pipeline.md §3.1: the gyro's
// scale to ~0.1 %, the accelerometer's rotation to a few hundredths of a degree, the bias to
// ~0.3 mg) given as the calibration's values and 1σ, each a little off the truth: the fit
// starts there and keeps them within their 1σ, which separates the tip's sideways offset from
// the rotation it is collinear with. The four small sweeps that gave 0.5–1.1 mm alone then give
// the tip within 1 mm, the slowest (2.6 mm alone, and warned about) within 2 mm, and each states
// a smaller 1σ than from the sweep alone.
void TestPivotCalibration::theCalibrationsAlignmentPinsTheSmallSweeps()
{
    for (const SmallSweep& sweep : smallSweeps()) {
        const PivotRecordingSpec spec = specOf(sweep);
        const std::vector<Sample> recording = pivotRecording(spec);
        Calibration plain;
        plain.model = CalibrationModel::Full;   // bias 0, matrix I: the readings as they are
        Calibration aligned = plain;
        aligned.gyroScaleError = spec.gyroScale - Vec3::Ones() + Vec3(0.0008, -0.0005, 0.0006);
        aligned.gyroScaleErrorSigma = Vec3::Constant(0.001);
        aligned.accelRotationDeg = spec.accelRotationDeg + Vec3(0.02, -0.015, 0.01);
        aligned.accelRotationSigmaDeg = Vec3::Constant(0.03);
        aligned.biasSigmaMg = Vec3::Constant(0.3);
        const PivotCalibrationResult alone = accelnav::dsp::fitPivotCalibration(recording, plain);
        const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(recording, aligned);
        qInfo("%s: %s; from the sweep alone %.2f mm, σ %.2f mm", sweep.name, qPrintable(describe(r, spec)),
              tipErrorMm(alone, spec), alone.tipOffsetSigmaMm.norm());
        QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
        QVERIFY2(tipErrorMm(r, spec) < (sweep.within2mm ? 1.0 : 2.0), qPrintable(describe(r, spec)));
        QVERIFY2(r.tipOffsetSigmaMm.norm() < 0.8 * alone.tipOffsetSigmaMm.norm(), qPrintable(describe(r, spec)));
        for (int axis = 0; axis < 3; ++axis) {
            const double errorMm = std::abs(r.tipOffsetCm[axis] * 10.0 - spec.tipOffsetM[axis] * 1000.0);
            QVERIFY2(errorMm < 4.0 * r.tipOffsetSigmaMm[axis] + 0.1, qPrintable(describe(r, spec)));
            // Kept within a few of their 1σ of where the calibration put them.
            QVERIFY2(std::abs(r.accelRotationDeg[axis] - (*aligned.accelRotationDeg)[axis]) < 0.1,
                     qPrintable(QStringLiteral("rotation %1: %2°").arg(axis).arg(r.accelRotationDeg[axis])));
            QVERIFY2(r.accelRotationSigmaDeg[axis] > 0.0 && r.accelRotationSigmaDeg[axis] < 0.0315,
                     qPrintable(QString::number(r.accelRotationSigmaDeg[axis])));
        }
    }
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

void TestPivotCalibration::recordingWithAHoleIsRefused()
{
    // Two seconds of the sweep missing (a link that dropped them): the turn across them is
    // unknown, so the fit would put the tip anywhere. A few missing samples are not a hole.
    std::vector<Sample> samples = pivotRecording(PivotRecordingSpec{});
    std::vector<Sample> few = samples;
    few.erase(few.begin() + 2000, few.begin() + 2005);
    const PivotCalibrationResult kept = accelnav::dsp::fitPivotCalibration(few, Calibration{});
    QVERIFY2(kept.accepted, qPrintable(QString::fromStdString(accelnav::dsp::joinedCodes(kept.reasons, ","))));
    samples.erase(samples.begin() + 2000, samples.begin() + 2400);
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(samples, Calibration{});
    QVERIFY(!r.accepted);
    QVERIFY(r.refusedFor(FindingCode::TimeGap));
    QVERIFY2(r.reasons.front().message.find("jump by 2.005 s") != std::string::npos, r.reasons.front().message.c_str());
}

void TestPivotCalibration::aSixPositionCalibrationsCouplingIsFitted()
{
    // An accelerometer whose axes are coupled by 1.5, −1 and 0.8 % (a MEMS part's cross-axis
    // sensitivity), calibrated with the six-position model, which has no such terms: read
    // against gravity the coupling tilts the lever arm by millimetres, unless the fit takes it
    // as three more unknowns (docs/pipeline.md §15.1).
    PivotRecordingSpec spec;
    spec.accelCouplingXyXzYz = Vec3(0.015, -0.010, 0.008);
    Calibration sixPosition;
    sixPosition.model = CalibrationModel::SixPosition;
    const std::vector<Sample> recording = pivotRecording(spec);
    const PivotCalibrationResult fitted = accelnav::dsp::fitPivotCalibration(recording, sixPosition);
    PivotCalibrationSettings without;
    without.fitAccelShear = false;
    const PivotCalibrationResult left = accelnav::dsp::fitPivotCalibration(recording, sixPosition, without);
    qInfo("coupling fitted: %s", qPrintable(describe(fitted, spec)));
    qInfo("coupling left:   %s", qPrintable(describe(left, spec)));
    QVERIFY2(fitted.accepted, qPrintable(describe(fitted, spec)));
    QVERIFY2(tipErrorMm(fitted, spec) < 1.0, qPrintable(describe(fitted, spec)));
    QVERIFY2(tipErrorMm(left, spec) > 2.0 * tipErrorMm(fitted, spec), qPrintable(describe(left, spec)));
    // The warning that the model leaves the coupling stays: fitted, it costs less, not nothing.
    QVERIFY(hasFinding(fitted.warnings, FindingCode::PivotPartialCalibration));
}

void TestPivotCalibration::hostStampsGiveTheSensorsTip_data()
{
    QTest::addColumn<QString>("stamps");
    QTest::newRow("jittered by ±1.5 ms") << QStringLiteral("jitter");
    QTest::newRow("a 16 ms poll's bursts") << QStringLiteral("burst");
    QTest::newRow("one row in 80 written twice") << QStringLiteral("repeat");
    QTest::newRow("one row in 97 lost") << QStringLiteral("lost");
}

void TestPivotCalibration::hostStampsGiveTheSensorsTip()
{
    // The sweep's angular acceleration comes from neighbouring rows: taken from stamps a host
    // wrote (jittered, in bursts of one stamp, a row twice) it reads as a jerk of the hand that
    // moved the tip by 8–10 mm. On the sensor's clock (docs/pipeline.md §14.1), and with a lost
    // row put back between its neighbours, the tip is the one the sensor's own stamps give.
    QFETCH(QString, stamps);
    PivotRecordingSpec spec;
    const std::vector<Sample> exact = pivotRecording(spec);
    std::vector<Sample> hosted;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.0015, 0.0015);
    for (std::size_t k = 0; k < exact.size(); ++k) {
        hosted.push_back(exact[k]);
        if (stamps == QLatin1String("jitter"))
            hosted.back().tS += jitter(rng);
        else if (stamps == QLatin1String("burst"))
            hosted.back().tS = std::floor(exact[k].tS / 0.016) * 0.016;
        else if (stamps == QLatin1String("repeat") && k % 80 == 40)
            hosted.push_back(exact[k]);
        else if (stamps == QLatin1String("lost") && k % 97 == 50)
            hosted.pop_back();
    }
    const PivotCalibrationResult reference = accelnav::dsp::fitPivotCalibration(exact, Calibration{});
    const PivotCalibrationResult r = accelnav::dsp::fitPivotCalibration(hosted, Calibration{});
    qInfo("%s", qPrintable(describe(r, spec)));
    QVERIFY2(r.accepted, qPrintable(describe(r, spec)));
    const double fromReferenceMm = (r.tipOffsetCm - reference.tipOffsetCm).norm() * 10.0;
    QVERIFY2(tipErrorMm(r, spec) < 2.0, qPrintable(describe(r, spec)));
    QVERIFY2(fromReferenceMm < 0.5, qPrintable(QStringLiteral("%1 mm from the sensor's stamps' tip").arg(fromReferenceMm)));
}

QTEST_APPLESS_MAIN(TestPivotCalibration)

#include "tst_pivot_calibration.moc"
