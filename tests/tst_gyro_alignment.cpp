// Unit tests of the gyro's scale errors and the accelerometer's rotation from the gyro, fitted
// to the turns between the still poses of a 6-axis calibration recording (docs/pipeline.md
// §3.1), on the project's simulated devices with known errors.

#include "dsp/calibration_fit.h"
#include "dsp/inertial/gyro_alignment.h"
#include "dsp/simulator_imu.h"
#include "dsp/simulator_scenarios.h"

#include <QTest>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

using accelnav::dsp::CalibrationFitResult;
using accelnav::dsp::CalibrationFitSettings;
using accelnav::dsp::CalibrationModel;
using accelnav::dsp::CalibrationRecording;
using accelnav::dsp::DeviceErrors;
using accelnav::dsp::GyroErrors;
using accelnav::dsp::GyroSettings;
using accelnav::dsp::ImuPointerSettings;
using accelnav::dsp::Mat3;
using accelnav::dsp::Sample;
using accelnav::dsp::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// A device whose accelerometer is an upper-triangular scale and cross-axis part times a known
/// rotation of its axes from the gyro's (the rotation no full calibration can remove), and whose
/// gyro has known scale errors.
struct KnownDevice {
    DeviceErrors accel;
    GyroErrors gyro;
    Vec3 accelRotationDeg;
    Vec3 gyroScaleError;
};

KnownDevice knownDevice(const Vec3& accelRotationDeg, const Vec3& gyroScaleError)
{
    KnownDevice d;
    d.accelRotationDeg = accelRotationDeg;
    d.gyroScaleError = gyroScaleError;
    Mat3 upper;
    upper << 1.012, 0.006, -0.004, 0.0, 0.986, 0.008, 0.0, 0.0, 1.018;
    // raw = S f + b with S = U·Q: the full model's M = U⁻¹ leaves Q, so corrected = Q f,
    // the reading = Exp(δq)·f of docs/pipeline.md §3.1.
    const Mat3 rotation = Eigen::AngleAxisd(accelRotationDeg.norm() * kDeg, accelRotationDeg.normalized()).toRotationMatrix();
    d.accel.sensorMatrix = upper * rotation;
    d.accel.biasG = Vec3(0.021, -0.014, 0.009);
    d.gyro.biasDps = Vec3(1.2, -0.8, 0.5);
    d.gyro.scaleMatrix = (Vec3::Ones() + gyroScaleError).asDiagonal();
    return d;
}

CalibrationFitResult calibrate(const KnownDevice& d, const GyroSettings& gyroSettings, std::uint64_t seed,
                               bool quiet = false)
{
    ImuPointerSettings pointer;
    pointer.base.seed = seed;
    accelnav::dsp::CalibrationRecordingSettings recording =
        accelnav::dsp::imuCalibrationRecordingSettings(pointer, CalibrationModel::Full);
    if (quiet) {
        recording.noiseMg = 0.0;
        recording.countsPerG = 0.0;
        recording.handTremorDeg = 0.0;
    }
    const CalibrationRecording rec = accelnav::dsp::simulateImuCalibrationSession(d.accel, d.gyro, gyroSettings, recording);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    settings.detector.sampleRateHz = recording.sampleRateHz;
    return accelnav::dsp::fitCalibrationFromRecording(rec.samples, settings);
}

QString describe(const CalibrationFitResult& fit, const KnownDevice& d)
{
    const auto& c = fit.calibration;
    if (!c.gyroScaleError || !c.accelRotationDeg || !c.gyroScaleErrorSigma || !c.accelRotationSigmaDeg)
        return QStringLiteral("no alignment (%1 turns)").arg(fit.fit.gyroAlignmentTurns);
    const Vec3 s = 100.0 * *c.gyroScaleError;
    const Vec3 se = 100.0 * *c.gyroScaleErrorSigma;
    const Vec3& r = *c.accelRotationDeg;
    const Vec3& re = *c.accelRotationSigmaDeg;
    return QStringLiteral("scale %1 %2 %3 % ± %4 %5 %6 (true %7 %8 %9); rotation %10 %11 %12° ± %13 %14 %15 (true %16 %17 %18); "
                          "%19 turns, %20° → %21° RMS")
        .arg(s.x(), 0, 'f', 3).arg(s.y(), 0, 'f', 3).arg(s.z(), 0, 'f', 3)
        .arg(se.x(), 0, 'f', 3).arg(se.y(), 0, 'f', 3).arg(se.z(), 0, 'f', 3)
        .arg(100 * d.gyroScaleError.x()).arg(100 * d.gyroScaleError.y()).arg(100 * d.gyroScaleError.z())
        .arg(r.x(), 0, 'f', 3).arg(r.y(), 0, 'f', 3).arg(r.z(), 0, 'f', 3)
        .arg(re.x(), 0, 'f', 3).arg(re.y(), 0, 'f', 3).arg(re.z(), 0, 'f', 3)
        .arg(d.accelRotationDeg.x()).arg(d.accelRotationDeg.y()).arg(d.accelRotationDeg.z())
        .arg(fit.fit.gyroAlignmentTurns).arg(fit.fit.gyroAlignmentResidualBeforeDeg, 0, 'f', 3)
        .arg(fit.fit.gyroAlignmentResidualDeg, 0, 'f', 3);
}

} // namespace

class TestGyroAlignment final : public QObject {
    Q_OBJECT

private slots:
    void exactTurnsGiveTheExactAlignment();
    void noisyTurnsGiveItWithinItsStatedSigma_data();
    void noisyTurnsGiveItWithinItsStatedSigma();
    void turnsTheGyroClippedInAreLeftOut();
    void anAccelerometerOnlyRecordingGivesNone();
    void tooFewTurnsGiveNone();
};

// No noise, no tremor, no bias walk: only the integration's error is left, and the twelve
// poses' eleven turns give the scale and the rotation to a thousandth of their size.
void TestGyroAlignment::exactTurnsGiveTheExactAlignment()
{
    const KnownDevice d = knownDevice(Vec3(0.4, -0.6, 0.3), Vec3(0.012, -0.008, 0.015));
    GyroSettings gyro;
    gyro.noiseDps = 0.0;
    gyro.biasWalkDpsPerSqrtS = 0.0;
    gyro.countsPerDps = 0.0;
    const CalibrationFitResult fit = calibrate(d, gyro, 3, true);
    qInfo("%s", qPrintable(describe(fit, d)));
    QVERIFY2(fit.verdict.accepted, qPrintable(describe(fit, d)));
    QVERIFY2(fit.calibration.gyroScaleError && fit.calibration.accelRotationDeg, qPrintable(describe(fit, d)));
    QVERIFY2((*fit.calibration.gyroScaleError - d.gyroScaleError).cwiseAbs().maxCoeff() < 1e-5, qPrintable(describe(fit, d)));
    QVERIFY2((*fit.calibration.accelRotationDeg - d.accelRotationDeg).cwiseAbs().maxCoeff() < 1e-3, qPrintable(describe(fit, d)));
    QVERIFY2(fit.fit.gyroAlignmentTurns + 1 == fit.detectedPoses.size(), qPrintable(describe(fit, d)));
    // The mismatch without the corrections is the errors' own: over 90° turns, a degree or so.
    QVERIFY2(fit.fit.gyroAlignmentResidualBeforeDeg > 0.3, qPrintable(describe(fit, d)));
    QVERIFY2(fit.fit.gyroAlignmentResidualDeg < 1e-3, qPrintable(describe(fit, d)));
}

void TestGyroAlignment::noisyTurnsGiveItWithinItsStatedSigma_data()
{
    QTest::addColumn<Vec3>("rotationDeg");
    QTest::addColumn<Vec3>("scaleError");
    QTest::addColumn<unsigned>("seed");
    QTest::newRow("0.7° about x, scale +1 %") << Vec3(0.7, 0.1, -0.2) << Vec3(0.01, 0.009, 0.011) << 11u;
    QTest::newRow("0.5° about y, scale ∓0.8 %") << Vec3(-0.1, 0.5, 0.2) << Vec3(0.008, -0.008, 0.004) << 12u;
    QTest::newRow("1° about z, scale −0.5 %") << Vec3(0.3, -0.2, 1.0) << Vec3(-0.005, -0.005, -0.005) << 13u;
    QTest::newRow("0.2°, scale ±1 %") << Vec3(0.1, -0.1, 0.15) << Vec3(0.01, -0.01, 0.002) << 14u;
}

// The project's simulated gyro (0.07 deg/s of noise, a walking bias, quantised) and
// accelerometer (2 mg, a hand's tremor in the holds): the scale errors within 0.15 % and the
// rotation within 0.06°, each within 4σ of its stated 1σ, and that 1σ small enough to be worth
// a pivot fit's prior (a tenth of the 3 % and 2° it would otherwise have).
void TestGyroAlignment::noisyTurnsGiveItWithinItsStatedSigma()
{
    QFETCH(Vec3, rotationDeg);
    QFETCH(Vec3, scaleError);
    QFETCH(unsigned, seed);
    const KnownDevice d = knownDevice(rotationDeg, scaleError);
    const CalibrationFitResult fit = calibrate(d, GyroSettings{}, seed);
    qInfo("%s", qPrintable(describe(fit, d)));
    QVERIFY2(fit.verdict.accepted, qPrintable(describe(fit, d)));
    const auto& c = fit.calibration;
    QVERIFY2(c.gyroScaleError && c.accelRotationDeg && c.gyroScaleErrorSigma && c.accelRotationSigmaDeg && c.biasSigmaMg,
             qPrintable(describe(fit, d)));
    for (int axis = 0; axis < 3; ++axis) {
        const double scaleOff = std::abs((*c.gyroScaleError)[axis] - d.gyroScaleError[axis]);
        const double rotationOff = std::abs((*c.accelRotationDeg)[axis] - d.accelRotationDeg[axis]);
        QVERIFY2(scaleOff < 0.0015 && scaleOff < 4.0 * (*c.gyroScaleErrorSigma)[axis], qPrintable(describe(fit, d)));
        QVERIFY2(rotationOff < 0.06 && rotationOff < 4.0 * (*c.accelRotationSigmaDeg)[axis], qPrintable(describe(fit, d)));
        QVERIFY2((*c.gyroScaleErrorSigma)[axis] < 0.003 && (*c.accelRotationSigmaDeg)[axis] < 0.2, qPrintable(describe(fit, d)));
        QVERIFY2((*c.biasSigmaMg)[axis] > 0.0 && (*c.biasSigmaMg)[axis] < 1.0,
                 qPrintable(QStringLiteral("bias σ %1 mg").arg((*c.biasSigmaMg)[axis])));
    }
}

// A gyro of ±70 deg/s clips in most turns (90° in 1.5 s peaks near 110 deg/s): read as they
// are, those turns would put their lost angle into the scale. With the range known (the
// session's gyro_range_dps) they are left out and the four left give what they can, within
// its 1σ; without it, the turns disagree with gravity by tens of degrees and nothing is
// written, with a warning, rather than a scale preset imu would apply.
void TestGyroAlignment::turnsTheGyroClippedInAreLeftOut()
{
    const KnownDevice d = knownDevice(Vec3(0.4, -0.6, 0.3), Vec3(0.012, -0.008, 0.015));
    GyroSettings gyro;
    gyro.rangeDps = 70.0;
    ImuPointerSettings pointer;
    pointer.base.seed = 21;
    accelnav::dsp::CalibrationRecordingSettings recording =
        accelnav::dsp::imuCalibrationRecordingSettings(pointer, CalibrationModel::Full);
    const CalibrationRecording rec = accelnav::dsp::simulateImuCalibrationSession(d.accel, d.gyro, gyro, recording);
    for (const double rangeDps : {70.0, 0.0}) {
        CalibrationFitSettings settings;
        settings.model = CalibrationModel::Full;
        settings.detector.sampleRateHz = recording.sampleRateHz;
        settings.gyroRangeDps = rangeDps;
        const CalibrationFitResult fit = accelnav::dsp::fitCalibrationFromRecording(rec.samples, settings);
        qInfo("range %g: %s, %zu left out", rangeDps, qPrintable(describe(fit, d)), fit.fit.gyroAlignmentTurnsLeftOut);
        QVERIFY2(fit.verdict.accepted, qPrintable(describe(fit, d)));
        if (rangeDps == 0.0) {
            QVERIFY2(!fit.calibration.gyroScaleError && !fit.calibration.accelRotationDeg, qPrintable(describe(fit, d)));
            QVERIFY(fit.verdict.warned(accelnav::dsp::FindingCode::GyroAlignmentNotFitted));
            continue;
        }
        QVERIFY2(fit.fit.gyroAlignmentTurnsLeftOut > 0, qPrintable(describe(fit, d)));
        QVERIFY2(fit.calibration.gyroScaleError, qPrintable(describe(fit, d)));
        // Four turns cannot pin all six unknowns, and the 1σ says so instead of claiming the
        // eleven turns' precision (a few hundredths of a per cent).
        QVERIFY2(fit.calibration.gyroScaleErrorSigma->maxCoeff() > 0.005, qPrintable(describe(fit, d)));
        // What is left may say little (four turns), but what it says is so within its 1σ.
        for (int axis = 0; axis < 3; ++axis) {
            QVERIFY2(std::abs((*fit.calibration.gyroScaleError)[axis] - d.gyroScaleError[axis])
                         < 4.0 * (*fit.calibration.gyroScaleErrorSigma)[axis],
                     qPrintable(describe(fit, d)));
            QVERIFY2(std::abs((*fit.calibration.accelRotationDeg)[axis] - d.accelRotationDeg[axis])
                         < 4.0 * (*fit.calibration.accelRotationSigmaDeg)[axis],
                     qPrintable(describe(fit, d)));
        }
    }
}

// Without a gyro there are no turns to read, and the calibration is the accelerometer's
// alone: none of the 6-axis fields, so it is written as before.
void TestGyroAlignment::anAccelerometerOnlyRecordingGivesNone()
{
    const KnownDevice d = knownDevice(Vec3(0.4, -0.6, 0.3), Vec3(0.012, -0.008, 0.015));
    ImuPointerSettings pointer;
    accelnav::dsp::CalibrationRecordingSettings recording =
        accelnav::dsp::imuCalibrationRecordingSettings(pointer, CalibrationModel::Full);
    CalibrationRecording rec = accelnav::dsp::simulateImuCalibrationSession(d.accel, d.gyro, GyroSettings{}, recording);
    for (Sample& s : rec.samples) {
        s.hasGyro = false;
        s.gyroDps = Vec3::Zero();
    }
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    settings.detector.sampleRateHz = recording.sampleRateHz;
    const CalibrationFitResult fit = accelnav::dsp::fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY(fit.verdict.accepted);
    QVERIFY(!fit.calibration.gyroBiasDps && !fit.calibration.gyroScaleError && !fit.calibration.accelRotationDeg
            && !fit.calibration.gyroScaleErrorSigma && !fit.calibration.accelRotationSigmaDeg && !fit.calibration.biasSigmaMg);
}

// Three poses give two turns: fewer than the four it needs, so nothing is fitted rather than
// six unknowns from four equations (and a calibration gets none of the fields).
void TestGyroAlignment::tooFewTurnsGiveNone()
{
    const KnownDevice d = knownDevice(Vec3(0.4, -0.6, 0.3), Vec3(0.012, -0.008, 0.015));
    ImuPointerSettings pointer;
    accelnav::dsp::CalibrationRecordingSettings recording =
        accelnav::dsp::imuCalibrationRecordingSettings(pointer, CalibrationModel::Full);
    recording.poseDirections = {Vec3::UnitZ(), Vec3::UnitX(), Vec3::UnitY()};
    const CalibrationRecording rec = accelnav::dsp::simulateImuCalibrationSession(d.accel, d.gyro, GyroSettings{}, recording);
    accelnav::dsp::StillPoseDetector::Settings detection;
    detection.sampleRateHz = recording.sampleRateHz;
    accelnav::dsp::StillPoseDetector detector(detection);
    const std::vector<accelnav::dsp::StillPose> poses = detector.process(rec.samples);
    QCOMPARE(poses.size(), std::size_t(3));
    const auto alignment =
        accelnav::dsp::inertial::gyroAlignmentFromStillPoses(rec.samples, poses, d.accel.trueCalibration());
    QVERIFY(alignment.has_value());
    QVERIFY(alignment->outcome == accelnav::dsp::inertial::GyroAlignment::Outcome::TooFewTurns);
    QCOMPARE(alignment->turns, std::size_t(2));
}

QTEST_GUILESS_MAIN(TestGyroAlignment)
#include "tst_gyro_alignment.moc"
