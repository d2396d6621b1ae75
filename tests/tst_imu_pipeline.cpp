// Preset imu (docs/pipeline.md §14) against exact kinematics and against x-io's two real
// foot-mounted walks in data/xio-gait (MIT, x-io Technologies).

#include "dsp/calibration.h"
#include "dsp/inertial/imu_pipeline.h"
#include "dsp/inertial/tip_stillness_detector.h"
#include "dsp/inertial/zero_velocity_detector.h"
#include "io/session_reader.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <random>
#include <functional>
#include <string>
#include <vector>

using namespace accelnav;
using namespace accelnav::dsp;
using namespace accelnav::dsp::inertial;

namespace {

constexpr double kG = kStandardGravityMs2;
constexpr double kDeg = M_PI / 180.0;

/// Where the tip is and how the pointer is turned at a time, and whether the button is held.
struct Pose {
    Vec3 tipM = Vec3::Zero();
    Quat qBodyToNav = Quat::Identity();
    bool button = false;
};
using Motion = std::function<Pose(double)>;

/// Minimum-jerk progress 0 → 1 over [t0, t0 + T].
double minimumJerk(double t, double t0, double duration)
{
    const double s = std::clamp((t - t0) / duration, 0.0, 1.0);
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

/// Exact readings of a pointer whose tip follows `motion`, the sensor tipOffset behind it:
/// f_b = C_nbᵀ(s̈ + g), ω_b = 2 (q* q̇), by central differences of the analytic pose (h = 1e-4 s).
std::vector<Sample> readingsOf(const Motion& motion, const Vec3& tipOffsetM, double durationS, double rateHz)
{
    auto sensorAt = [&](double t) {
        const Pose p = motion(t);
        return Vec3(p.tipM - p.qBodyToNav * tipOffsetM);
    };
    const double h = 1e-4;
    std::vector<Sample> out;
    for (int k = 0; k * (1.0 / rateHz) <= durationS; ++k) {
        const double t = k / rateHz;
        const Pose p = motion(t);
        const Vec3 accelNav = (sensorAt(t + h) - 2.0 * sensorAt(t) + sensorAt(t - h)) / (h * h);
        const Quat qPlus = motion(t + h).qBodyToNav;
        const Quat qMinus = motion(t - h).qBodyToNav;
        const Quat dq((qPlus.coeffs() - qMinus.coeffs()) / (2.0 * h));
        const Quat rate = p.qBodyToNav.conjugate() * dq;
        Sample s;
        s.tS = t;
        s.accelG = (p.qBodyToNav.conjugate() * (accelNav + Vec3(0.0, 0.0, kG))) / kG;
        s.gyroDps = 2.0 * rate.vec() / kDeg;
        s.hasGyro = true;
        s.button = p.button;
        out.push_back(s);
    }
    return out;
}

std::vector<ImuStroke> runPipeline(const std::vector<Sample>& samples, const Calibration& calibration, bool button,
                                   ImuPipeline::Settings settings = {}, ImuPipeline::Diagnostics* diagnostics = nullptr)
{
    ImuPipeline pipeline(settings, calibration, button);
    std::vector<ImuStroke> strokes;
    for (const Sample& s : samples)
        for (ImuStroke& done : pipeline.push(s))
            strokes.push_back(std::move(done));
    for (ImuStroke& done : pipeline.finish())
        strokes.push_back(std::move(done));
    if (diagnostics)
        *diagnostics = pipeline.diagnostics();
    return strokes;
}

Quat yawPitch(double yawRad, double pitchRad)
{
    return Quat(Eigen::AngleAxisd(yawRad, Vec3::UnitZ())) * Quat(Eigen::AngleAxisd(pitchRad, Vec3::UnitY()));
}

/// A 3 cm square drawn by the tip: each side 0.6 s with the button held (pressed 50 ms late),
/// the pointer pitching by 20° and back while it draws, and turned 90° about the vertical on
/// its still tip (1.2 s) before every side after the first.
Pose squareWithTurns(double t)
{
    const double sideM = 0.03;
    const double restS = 1.0, sideS = 0.6, turnS = 1.2, cycleS = restS + turnS + restS + sideS;
    const Vec3 corners[5] = {{0, 0, 0}, {sideM, 0, 0}, {sideM, sideM, 0}, {0, sideM, 0}, {0, 0, 0}};
    Pose p;
    p.qBodyToNav = Quat(Eigen::AngleAxisd(-30.0 * kDeg, Vec3::UnitY()));   // held 30° from horizontal
    const int side = std::clamp(static_cast<int>(std::floor(t / cycleS)), 0, 3);
    const double local = t - side * cycleS;
    double yaw = side * 90.0 * kDeg;
    if (side > 0 && local < restS + turnS)
        yaw -= 90.0 * kDeg * (1.0 - minimumJerk(local, restS, turnS));
    const double drawStart = restS + turnS + restS;
    const double progress = minimumJerk(local, drawStart, sideS);
    const double pitch = 20.0 * kDeg * std::sin(M_PI * progress);
    p.tipM = corners[side] + (corners[side + 1] - corners[side]) * progress;
    p.qBodyToNav = yawPitch(yaw, pitch) * p.qBodyToNav;
    p.button = local > drawStart + 0.05 && local < drawStart + sideS - 0.02;
    return p;
}

/// The square of squareWithTurns as strokes: four sides of 3.000 ± 0.01 cm, the tip back within
/// 0.2 mm of where it started, the heading the three turns (270° = −90°).
void verifySquare(const std::vector<ImuStroke>& strokes)
{
    QCOMPARE(strokes.size(), std::size_t{4});
    for (const ImuStroke& s : strokes)
        QVERIFY2(std::abs(s.stroke.distanceCm() - 3.0) < 0.01, qPrintable(QString::number(s.stroke.distanceCm())));
    QVERIFY2(strokes.back().chained.positionM.norm() < 2e-4,
             qPrintable(QString::number(strokes.back().chained.positionM.norm())));
    QVERIFY2(std::abs(*strokes.back().stroke.headingDeg - (-90.0)) < 0.1,
             qPrintable(QString::number(*strokes.back().stroke.headingDeg)));
}

std::string walkPath(const char* name)
{
    return std::string(ACCELNAV_DATA_DIR) + "/xio-gait/" + name;
}

/// One of x-io's walks through preset imu (its defaults unless `settings`), each raw sample
/// changed by `change` first.
std::vector<ImuStroke> walkStrokes(const char* name, const std::function<void(Sample&)>& change = {},
                                   const ImuPipeline::Settings& settings = {})
{
    io::SessionReader reader;
    if (!reader.open(walkPath(name)) || !reader.hasGyroColumns() || reader.hasButtonColumn())
        return {};
    ImuPipeline pipeline(settings, Calibration{}, false);
    std::vector<ImuStroke> strokes;
    Sample s;
    while (reader.next(s)) {
        if (change)
            change(s);
        for (ImuStroke& d : pipeline.push(s))
            strokes.push_back(std::move(d));
    }
    for (ImuStroke& d : pipeline.finish())
        strokes.push_back(std::move(d));
    return reader.error() ? std::vector<ImuStroke>{} : strokes;
}

int strokesWith(const std::vector<ImuStroke>& strokes, FindingCode code)
{
    return static_cast<int>(std::count_if(strokes.begin(), strokes.end(),
                                          [&](const ImuStroke& s) { return hasFinding(s.stroke.warnings, code); }));
}

} // namespace

class TestImuPipeline : public QObject {
    Q_OBJECT
private slots:
    void aStillPointerStaysStill();
    void aSettledRestUpdatedEvery40MsLearnsWhatEveryReadingTeaches();
    void detectorSeparatesRestFromMotion();
    void aTurnAboutTheStillTipIsARest();
    void aSquareDrawnWithTurnsCloses();
    void theTipStaysStillWhileThePointerTurnsAboutIt();
    void aPenWithoutAButtonIsCutWhereItsTipIsStill();
    void aPensGyroBiasNeedNotBeTheCalibrations();
    void aTipGlidingAtConstantSpeedStaysInItsStroke();
    void thePivotsGyroScaleAndAccelRotationAreApplied();
    void rtsPathEndsWhereTheFilterEnds();
    void aSaturatedGyroIsReported();
    void aGyroClippingBelowAnyStatedRangeIsReported();
    void anAccelerometerAtTheEndOfItsRangeIsReported();
    void repeatedTimeStampsAreNotIntegrated();
    void aHostsBurstsOfStampsAreTheSensorsEvenClock();
    void aFootsRestsHoldTheCalibrationsBiases();
    void aRestSaysOnlyWhatItIsToldOfTheVertical();
    void aFootStillComingDownWhenSHOECallsItStillIsNotLifted();
    void aFootLandsOnTheFloorItLeft();
    void aStairIsAnotherFloor();
    void xioWalksEndNearTheirStart_data();
    void xioWalksEndNearTheirStart();
};

void TestImuPipeline::aStillPointerStaysStill()
{
    const Quat attitude = yawPitch(40.0 * kDeg, -25.0 * kDeg);
    auto still = [&](double) {
        Pose p;
        p.qBodyToNav = attitude;
        return p;
    };
    const std::vector<Sample> samples = readingsOf(still, Vec3(-0.1, 0, 0), 10.0, 200.0);
    ImuPipeline pipeline({}, Calibration{}, true);
    for (const Sample& s : samples)
        QVERIFY(pipeline.push(s).empty());
    QVERIFY(pipeline.finish().empty());
    QVERIFY(pipeline.diagnostics().aligned);
    // Exact rest readings: nothing to integrate, the tip stays at the origin.
    QVERIFY(pipeline.filter().tipPositionM(pipeline.tipOffsetBodyM()).norm() < 1e-9);
    QVERIFY(pipeline.filter().state().velocityMps.norm() < 1e-9);
}

void TestImuPipeline::aSettledRestUpdatedEvery40MsLearnsWhatEveryReadingTeaches()
{
    // 30 s still, with 2 mg and 0.05 deg/s of noise and a gyro bias that drifts by 0.2 deg/s
    // on z: updates every 40 ms standing for the readings since (the default) and updates at
    // every reading end with the same bias and the tip as still.
    const Quat attitude = yawPitch(-20.0 * kDeg, 15.0 * kDeg);
    auto still = [&](double) {
        Pose p;
        p.qBodyToNav = attitude;
        return p;
    };
    std::vector<Sample> samples = readingsOf(still, Vec3(0.12, 0, -0.01), 30.0, 200.0);
    std::mt19937 rng(7);
    std::normal_distribution<double> unit;
    for (Sample& s : samples) {
        s.accelG += 0.002 * Vec3(unit(rng), unit(rng), unit(rng));
        s.gyroDps += 0.05 * Vec3(unit(rng), unit(rng), unit(rng)) + Vec3(0.0, 0.0, 0.2 * s.tS / 30.0);
    }
    Calibration calibration;
    calibration.tipOffsetCm = Vec3(12.0, 0.0, -1.0);
    const auto run = [&](double updateEveryS) {
        ImuPipeline::Settings settings;
        settings.settledRestUpdateS = updateEveryS;
        ImuPipeline pipeline(settings, calibration, true);
        for (const Sample& s : samples)
            static_cast<void>(pipeline.push(s));
        static_cast<void>(pipeline.finish());
        return std::make_pair(Vec3(pipeline.filter().state().gyroBiasRadps / kDeg),
                              pipeline.filter().tipPositionM(pipeline.tipOffsetBodyM()));
    };
    const auto [settledBiasDps, settledTipM] = run(0.04);
    const auto [everyBiasDps, everyTipM] = run(0.0);
    QVERIFY2((settledBiasDps - everyBiasDps).norm() < 0.003,
             qPrintable(QStringLiteral("%1 vs %2 deg/s").arg(settledBiasDps.z()).arg(everyBiasDps.z())));
    // Both follow the drift, with the lag of a 1 deg/s zero-rate σ against a bias walk of
    // 0.001 deg/s/√s (a time constant of about a minute): half way to 0.2 after 30 s.
    QVERIFY2(settledBiasDps.z() > 0.07 && settledBiasDps.z() < 0.15, qPrintable(QString::number(settledBiasDps.z())));
    // 30 s of 2 mg noise moves the still tip by a few tenths of a millimetre either way.
    QVERIFY2(settledTipM.norm() < 5e-4 && everyTipM.norm() < 5e-4,
             qPrintable(QStringLiteral("%1, %2 m").arg(settledTipM.norm()).arg(everyTipM.norm())));
}

void TestImuPipeline::detectorSeparatesRestFromMotion()
{
    // Skog et al.'s statistic of a still reading is 0 and of a reading turning at 20 deg/s
    // is (20/σ_ω)² = 4e4 with σ_ω = 0.1 deg/s: above the default γ = 3e4.
    ZeroVelocityDetector detector;
    ImuReading still;
    still.specificForceMs2 = Vec3(0, 0, kG);
    ImuReading turning = still;
    turning.angularRateRadps = Vec3(0, 0, 20.0 * kDeg);
    std::vector<ZeroVelocityDetector::Verdict> verdicts;
    for (int k = 0; k < 20; ++k) {
        ImuReading r = k < 10 ? still : turning;
        r.tS = k * 0.01;
        if (auto v = detector.push(r))
            verdicts.push_back(*v);
    }
    for (const auto& v : detector.finish())
        verdicts.push_back(v);
    QCOMPARE(verdicts.size(), std::size_t{20});
    for (int k = 0; k < 20; ++k)
        QCOMPARE(verdicts[k].reading.tS, k * 0.01);
    QVERIFY(verdicts[3].still);
    QCOMPARE(verdicts[3].statistic, 0.0);
    QVERIFY(!verdicts[15].still);
    QVERIFY(std::abs(verdicts[15].statistic - 4.0e4) < 1.0);
}

void TestImuPipeline::aTurnAboutTheStillTipIsARest()
{
    // 90° about the vertical on the still tip with the button up: the sensor, 12 cm behind the
    // tip, moves 17 cm, yet no stroke is reported and the tip stays put.
    const Vec3 tipOffset(0.12, 0.0, 0.0);
    auto turn = [](double t) {
        Pose p;
        p.qBodyToNav = yawPitch(90.0 * kDeg * minimumJerk(t, 1.0, 1.5), -30.0 * kDeg);
        return p;
    };
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    const std::vector<Sample> samples = readingsOf(turn, tipOffset, 4.0, 200.0);
    ImuPipeline pipeline({}, calibration, true);
    for (const Sample& s : samples)
        QVERIFY(pipeline.push(s).empty());
    QVERIFY(pipeline.finish().empty());
    QVERIFY2(pipeline.filter().tipPositionM(tipOffset).norm() < 1e-3,
             qPrintable(QString::number(pipeline.filter().tipPositionM(tipOffset).norm())));
    QVERIFY2(std::abs(headingDeg(pipeline.filter().state().qBodyToNav) - 90.0) < 0.1,
             qPrintable(QString::number(headingDeg(pipeline.filter().state().qBodyToNav))));
}

void TestImuPipeline::aSquareDrawnWithTurnsCloses()
{
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    const std::vector<Sample> samples = readingsOf(squareWithTurns, tipOffset, 4 * 3.8 + 1.0, 200.0);
    const std::vector<ImuStroke> strokes = runPipeline(samples, calibration, true);
    QCOMPARE(strokes.size(), std::size_t{4});
    for (const ImuStroke& s : strokes) {
        // Exact readings: what is left is the trapezoid's step error (well under 0.1 mm).
        QVERIFY2(std::abs(s.stroke.distanceCm() - 3.0) < 0.01, qPrintable(QString::number(s.stroke.distanceCm())));
        QVERIFY2(s.stroke.warnings.empty(), dsp::joinedCodes(s.stroke.warnings, ",").c_str());
    }
    const ImuStroke& last = strokes.back();
    QVERIFY2(last.chained.positionM.norm() < 1e-4, qPrintable(QString::number(last.chained.positionM.norm())));
    QCOMPARE(last.chained.number, 4);
    // The heading since the reference is the three turns, 270° = −90°.
    QVERIFY(std::abs(*last.stroke.headingDeg - (-90.0)) < 0.05);
    const Quat truth = squareWithTurns(4 * 3.8 + 1.0).qBodyToNav;
    QVERIFY(last.stroke.orientationEnd->angularDistance(truth) < 0.05 * kDeg);
    // The second side runs along +y, in the reference frame whatever the pointer's heading.
    QVERIFY(std::abs(strokes[1].stroke.displacementM.y() - 0.03) < 1e-4);
}

void TestImuPipeline::theTipStaysStillWhileThePointerTurnsAboutIt()
{
    // 180° about the vertical in 1.2 s on the still tip (peak 280 deg/s, the sensor 13 cm away
    // swinging at 0.6 m/s with 2 m/s² of centripetal force), then pitched 30° and back: the tip
    // reads still throughout. The same tip pushed at 0.1 m/s² does not.
    const Vec3 tipOffset(0.12, 0.02, -0.04);
    auto turning = [](double t) {
        Pose p;
        const double pitch = 30.0 * kDeg * std::sin(M_PI * minimumJerk(t, 2.0, 1.0));
        p.qBodyToNav = yawPitch(M_PI * minimumJerk(t, 0.5, 1.2), -40.0 * kDeg + pitch);
        return p;
    };
    auto readingOf = [](const Sample& s) {
        ImuReading r;
        r.tS = s.tS;
        r.specificForceMs2 = s.accelG * kG;
        r.angularRateRadps = s.gyroDps * kDeg;
        return r;
    };
    TipStillnessDetector turningDetector(tipOffset, {});
    int stillTurning = 0;
    const std::vector<Sample> turnSamples = readingsOf(turning, tipOffset, 3.5, 200.0);
    for (const Sample& s : turnSamples)
        stillTurning += turningDetector.push(readingOf(s)) ? 1 : 0;
    QCOMPARE(stillTurning, static_cast<int>(turnSamples.size()));

    auto pushed = [](double t) {
        Pose p;
        p.qBodyToNav = yawPitch(0.0, -40.0 * kDeg);
        const double moving = std::max(0.0, t - 1.0);
        p.tipM = Vec3(0.5 * 0.1 * moving * moving, 0.0, 0.0);   // 0.1 m/s² from t = 1 s
        return p;
    };
    TipStillnessDetector pushedDetector(tipOffset, {});
    const std::vector<Sample> pushSamples = readingsOf(pushed, tipOffset, 1.5, 200.0);
    for (const Sample& s : pushSamples) {
        const bool still = pushedDetector.push(readingOf(s));
        // Still before the push; moving once the 60 ms window is mostly past its start.
        if (s.tS < 0.999)
            QVERIFY2(still, qPrintable(QString::number(s.tS)));
        if (s.tS > 1.05)
            QVERIFY2(!still, qPrintable(QString::number(s.tS)));
    }
}

void TestImuPipeline::aPenWithoutAButtonIsCutWhereItsTipIsStill()
{
    // The square of aSquareDrawnWithTurnsCloses without its button column: the three 90° turns
    // about the still tip are rests, each side is one stroke.
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    auto noButton = [](double t) {
        Pose p = squareWithTurns(t);
        p.button = false;
        return p;
    };
    const std::vector<Sample> samples = readingsOf(noButton, tipOffset, 4 * 3.8 + 1.0, 200.0);
    // The gentle first and last readings of a side fall inside its rests (the tip moves 10 µm
    // there).
    verifySquare(runPipeline(samples, calibration, false));
}

void TestImuPipeline::aPensGyroBiasNeedNotBeTheCalibrations()
{
    // The same square with a turn-on gyro bias 1.5 deg/s away from the calibration's (a
    // calibration from another day): the tip test takes the bias its first rest measures, or a
    // still tip's gravity would turn past its threshold in a third of a second and no rest would
    // ever be found.
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    calibration.gyroBiasDps = Vec3::Zero();
    auto noButton = [](double t) {
        Pose p = squareWithTurns(t);
        p.button = false;
        return p;
    };
    std::vector<Sample> samples = readingsOf(noButton, tipOffset, 4 * 3.8 + 1.0, 200.0);
    for (Sample& s : samples)
        s.gyroDps += Vec3(1.0, -0.8, 0.7);
    const std::vector<ImuStroke> strokes = runPipeline(samples, calibration, false);
    QCOMPARE(strokes.size(), std::size_t{4});
    for (const ImuStroke& s : strokes)
        QVERIFY2(std::abs(s.stroke.distanceCm() - 3.0) < 0.02, qPrintable(QString::number(s.stroke.distanceCm())));
}

void TestImuPipeline::aTipGlidingAtConstantSpeedStaysInItsStroke()
{
    // A 4 cm stroke: 0.2 s accelerating, 0.5 s gliding at 6.7 cm/s, 0.2 s braking. The glide
    // reads as still as a rest; the filter's moving tip keeps it in the stroke.
    const Vec3 tipOffset(0.11, 0.0, -0.03);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    const double rampS = 0.2, glideS = 0.5, lengthM = 0.04, startS = 1.0;
    const double speed = lengthM / (rampS + glideS);
    auto glide = [=](double t) {
        Pose p;
        p.qBodyToNav = yawPitch(0.3, -35.0 * kDeg);
        const double u = std::clamp(t - startS, 0.0, 2.0 * rampS + glideS);
        double x = 0.0;
        if (u < rampS)
            x = 0.5 * speed / rampS * u * u;
        else if (u < rampS + glideS)
            x = 0.5 * speed * rampS + speed * (u - rampS);
        else
            x = lengthM - 0.5 * speed / rampS * std::pow(2.0 * rampS + glideS - u, 2);
        p.tipM = Vec3(x, 0.0, 0.0);
        return p;
    };
    const std::vector<Sample> samples = readingsOf(glide, tipOffset, 3.0, 200.0);
    const std::vector<ImuStroke> strokes = runPipeline(samples, calibration, false);
    QCOMPARE(strokes.size(), std::size_t{1});
    QVERIFY2(std::abs(strokes[0].stroke.distanceCm() - 4.0) < 0.01, qPrintable(QString::number(strokes[0].stroke.distanceCm())));
    // Without coasting the glide is a rest: its zero-velocity updates stop the tip mid-stroke.
    ImuPipeline::Settings noCoasting;
    noCoasting.maxCoastS = 0.0;
    const std::vector<ImuStroke> cut = runPipeline(samples, calibration, false, noCoasting);
    double total = 0.0;
    for (const ImuStroke& s : cut)
        total += s.stroke.distanceCm();
    QVERIFY2(cut.size() == 2 && total < 2.0, qPrintable(QStringLiteral("%1 strokes, %2 cm").arg(cut.size()).arg(total)));
}

void TestImuPipeline::thePivotsGyroScaleAndAccelRotationAreApplied()
{
    // The same square read by a gyro whose axes read 1.2 %, −0.8 % and 1.5 % off, and an
    // accelerometer turned by (0.4°, −0.6°, 0.3°) from the gyro: the pivot fit's two corrections
    // in the calibration (docs/pipeline.md §15.1) give back the exact readings' result.
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    const Vec3 scaleError(0.012, -0.008, 0.015);
    const Vec3 rotationDeg(0.4, -0.6, 0.3);
    std::vector<Sample> samples = readingsOf(squareWithTurns, tipOffset, 4 * 3.8 + 1.0, 200.0);
    const Mat3 accelFromGyro = Eigen::AngleAxisd(rotationDeg.norm() * kDeg, rotationDeg.normalized()).toRotationMatrix();
    for (Sample& s : samples) {
        s.gyroDps = s.gyroDps.cwiseProduct(Vec3::Ones() + scaleError);
        s.accelG = accelFromGyro * s.accelG;
    }
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    const std::vector<ImuStroke> uncorrected = runPipeline(samples, calibration, true);
    calibration.gyroScaleError = scaleError;
    calibration.accelRotationDeg = rotationDeg;
    const std::vector<ImuStroke> corrected = runPipeline(samples, calibration, true);
    QCOMPARE(corrected.size(), std::size_t{4});
    QCOMPARE(uncorrected.size(), std::size_t{4});
    for (const ImuStroke& s : corrected)
        QVERIFY2(std::abs(s.stroke.distanceCm() - 3.0) < 0.01, qPrintable(QString::number(s.stroke.distanceCm())));
    QVERIFY2(corrected.back().chained.positionM.norm() < 1e-4, qPrintable(QString::number(corrected.back().chained.positionM.norm())));
    QVERIFY(std::abs(*corrected.back().stroke.headingDeg - (-90.0)) < 0.05);
    // Without them the three 90° turns read 1.5 % long: 270° × 1.5 % ≈ 4° of heading.
    const double uncorrectedHeadingErrorDeg = std::abs(*uncorrected.back().stroke.headingDeg - (-90.0));
    QVERIFY2(uncorrectedHeadingErrorDeg > 3.5 && uncorrectedHeadingErrorDeg < 4.5, qPrintable(QString::number(uncorrectedHeadingErrorDeg)));
}

void TestImuPipeline::rtsPathEndsWhereTheFilterEnds()
{
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    std::vector<Sample> samples = readingsOf(squareWithTurns, tipOffset, 4 * 3.8 + 1.0, 200.0);
    // 2 mg of bias on x: the zero-velocity update at the end of each side corrects what it did.
    for (Sample& s : samples)
        s.accelG.x() += 0.002;
    ImuPipeline::Settings settings;
    settings.keepTrajectory = true;
    const std::vector<ImuStroke> strokes = runPipeline(samples, calibration, true, settings);
    QCOMPARE(strokes.size(), std::size_t{4});
    for (const ImuStroke& s : strokes) {
        const std::vector<Vec3>& path = s.stroke.positionNavM;
        QVERIFY(path.size() > 100);
        QVERIFY((path.back() - s.stroke.displacementM).norm() < 1e-12);
        QVERIFY(path.front().norm() < 2e-4);   // one sample after the rest: the tip has barely moved
        QVERIFY(s.stroke.pathLengthM >= s.stroke.displacementM.norm() - 1e-12);
        QVERIFY(std::abs(s.stroke.distanceCm() - 3.0) < 0.1);
    }
}

void TestImuPipeline::aSaturatedGyroIsReported()
{
    const Vec3 tipOffset(0.10, 0.0, 0.0);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    std::vector<Sample> samples = readingsOf(squareWithTurns, tipOffset, 3.8 + 0.5, 200.0);
    // The pitch while drawing peaks near 90 deg/s: a 60 deg/s gyro clips there.
    ImuPipeline::Settings settings;
    settings.gyroRangeDps = 60.0;
    for (Sample& s : samples)
        s.gyroDps = s.gyroDps.cwiseMax(-60.0).cwiseMin(60.0);
    const std::vector<ImuStroke> strokes = runPipeline(samples, calibration, true, settings);
    QCOMPARE(strokes.size(), std::size_t{1});
    QVERIFY(hasFinding(strokes[0].stroke.warnings, FindingCode::GyroSaturated));
}

void TestImuPipeline::anAccelerometerAtTheEndOfItsRangeIsReported()
{
    // x-io's short walk lands at up to 4.8 g. Stated as a ±16 g part (the NGIMU's), no stride
    // is reported; as a ±2 g part clipped there, those that land harder are.
    ImuPipeline::Settings wide;
    wide.accelRangeG = 16.0;
    const std::vector<ImuStroke> recorded = walkStrokes("short_walk.csv", {}, wide);
    QVERIFY(recorded.size() >= 13);
    QCOMPARE(strokesWith(recorded, FindingCode::Saturated), 0);
    ImuPipeline::Settings narrow;
    narrow.accelRangeG = 2.0;
    const std::vector<ImuStroke> clipped = walkStrokes(
        "short_walk.csv", [](Sample& s) { s.accelG = s.accelG.cwiseMax(-2.0).cwiseMin(2.0); }, narrow);
    QVERIFY(clipped.size() >= 13);
    const int reported = strokesWith(clipped, FindingCode::Saturated);
    QVERIFY2(reported * 2 >= static_cast<int>(clipped.size()), qPrintable(QStringLiteral("%1 of %2").arg(reported).arg(clipped.size())));
}

void TestImuPipeline::aGyroClippingBelowAnyStatedRangeIsReported()
{
    // x-io's short walk states no gyro range; its foot pitches at up to 629 deg/s. Clipped at
    // ±300 deg/s, as a gyro set to a smaller range than the file says would be, the strides
    // that swing faster are reported; read as recorded, none is.
    const std::vector<ImuStroke> recorded = walkStrokes("short_walk.csv");
    QVERIFY(recorded.size() >= 13);
    QCOMPARE(strokesWith(recorded, FindingCode::GyroSaturated), 0);
    const std::vector<ImuStroke> clipped =
        walkStrokes("short_walk.csv", [](Sample& s) { s.gyroDps = s.gyroDps.cwiseMax(-300.0).cwiseMin(300.0); });
    QVERIFY(clipped.size() >= 13);
    const int reported = strokesWith(clipped, FindingCode::GyroSaturated);
    QVERIFY2(reported * 2 >= static_cast<int>(clipped.size()), qPrintable(QStringLiteral("%1 of %2").arg(reported).arg(clipped.size())));
}

void TestImuPipeline::repeatedTimeStampsAreNotIntegrated()
{
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    const std::vector<Sample> once = readingsOf(squareWithTurns, tipOffset, 4 * 3.8 + 1.0, 200.0);
    std::vector<Sample> twice;
    for (std::size_t k = 0; k < once.size(); ++k) {
        twice.push_back(once[k]);
        if (k % 80 == 7)
            twice.push_back(once[k]);   // as x-io's files repeat about one row in 80
    }
    ImuPipeline pipeline({}, calibration, true);
    std::vector<ImuStroke> a;
    for (const Sample& s : twice)
        for (ImuStroke& d : pipeline.push(s))
            a.push_back(std::move(d));
    for (ImuStroke& d : pipeline.finish())
        a.push_back(std::move(d));
    const std::vector<ImuStroke> b = runPipeline(once, calibration, true);
    QCOMPARE(pipeline.diagnostics().repeatedTimeStamps, twice.size() - once.size());
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        QVERIFY((a[i].chained.positionM - b[i].chained.positionM).norm() < 1e-12);
}

void TestImuPipeline::aHostsBurstsOfStampsAreTheSensorsEvenClock()
{
    // The square of aSquareDrawnWithTurnsCloses stamped by a host that reads the port every
    // 16 ms: three or four rows share each stamp. Taken as stamped, most rows would add no time
    // and the rest a poll's worth; on the sensor's clock (docs/pipeline.md §14.1) the square is
    // the one its own stamps give.
    const Vec3 tipOffset(0.10, 0.0, -0.02);
    Calibration calibration;
    calibration.tipOffsetCm = tipOffset * 100.0;
    // A sensor's noise, far too small to move the tip, keeps its still rows apart.
    std::vector<Sample> samples = readingsOf(squareWithTurns, tipOffset, 4 * 3.8 + 1.0, 200.0);
    std::mt19937 rng(13);
    std::normal_distribution<double> unit;
    for (Sample& s : samples) {
        s.tS = std::floor(s.tS / 0.016) * 0.016;
        s.accelG += 1e-6 * Vec3(unit(rng), unit(rng), unit(rng));
        s.gyroDps += 1e-4 * Vec3(unit(rng), unit(rng), unit(rng));
    }
    ImuPipeline::Diagnostics diagnostics;
    verifySquare(runPipeline(samples, calibration, true, {}, &diagnostics));
    // Only the rows under the first stamp, before there is a period to place them by, add no time.
    QCOMPARE(diagnostics.repeatedTimeStamps, std::size_t{3});
}

void TestImuPipeline::aFootsRestsHoldTheCalibrationsBiases()
{
    // A foot's stance rolls and its standing sways (x-io's short walk: its quiet standing
    // seconds read −0.05 to −0.18 deg/s about y), so its rests do not measure the biases: the
    // filter keeps the calibration's, however long the walk (docs/pipeline.md §14.3).
    io::SessionReader reader;
    QVERIFY(reader.open(walkPath("short_walk.csv")));
    Calibration calibration;
    calibration.gyroBiasDps = Vec3(0.05, -0.1, 0.02);
    ImuPipeline pipeline({}, calibration, false);
    Sample s;
    std::size_t strokes = 0;
    while (reader.next(s))
        strokes += pipeline.push(s).size();
    strokes += pipeline.finish().size();
    QVERIFY(strokes >= 13);
    QCOMPARE(pipeline.diagnostics().gyroBiasDps, Vec3::Zero().eval());
    QCOMPARE(pipeline.filter().state().gyroBiasRadps, Vec3::Zero().eval());
    QCOMPARE(pipeline.filter().state().accelBiasMs2, Vec3::Zero().eval());
    // The same readings as a pointer's whose button stays up (every reading a rest): its
    // rests do move the bias.
    io::SessionReader again;
    QVERIFY(again.open(walkPath("short_walk.csv")));
    ImuPipeline pointer({}, calibration, true);
    while (again.next(s)) {
        s.button = false;
        (void)pointer.push(s);
    }
    (void)pointer.finish();
    QVERIFY(pointer.filter().state().gyroBiasRadps.norm() > 0.0);
}

void TestImuPipeline::aRestSaysOnlyWhatItIsToldOfTheVertical()
{
    // A level filter whose velocity has grown uncertain at rest (no reading couples its vertical
    // to its horizontal: the force is gravity along z, the biases' priors are diagonal).
    ErrorStateFilter::Settings settings;
    settings.accelNoiseMs2PerRtHz = 0.05;
    ImuReading reading;
    reading.specificForceMs2 = Vec3(0.0, 0.0, settings.gravityMs2);
    NavigationState initial;
    initial.velocityMps = Vec3(0.04, -0.02, -0.03);
    const auto levelFilter = [&] {
        ErrorStateFilter filter(settings);
        reading.tS = 0.0;
        filter.reset(initial, reading);
        for (int k = 1; k <= 100; ++k) {
            reading.tS = k * 0.005;
            (void)filter.predict(reading);
        }
        return filter;
    };
    using error_index::kVelocity;
    const double sigma = settings.zeroVelocitySigmaMps;

    // Nothing of the vertical: its velocity and variance are as they were, the horizontal is
    // pulled to rest as always.
    ErrorStateFilter unmeasured = levelFilter();
    const Vec3 before = unmeasured.state().velocityMps;
    const double verticalVariance = unmeasured.covariance()(kVelocity + 2, kVelocity + 2);
    const double horizontalVariance = unmeasured.covariance()(kVelocity, kVelocity);
    QVERIFY(verticalVariance > 1e-4);
    (void)unmeasured.zeroVelocityUpdate(Vec3::Zero(), 1, 1.0, RestVertical{false, 0.0, 0.0});
    QCOMPARE(unmeasured.state().velocityMps.z(), before.z());
    QCOMPARE(unmeasured.covariance()(kVelocity + 2, kVelocity + 2), verticalVariance);
    const double pulled = horizontalVariance / (horizontalVariance + sigma * sigma);
    QVERIFY(std::abs(unmeasured.state().velocityMps.x() - before.x() * (1.0 - pulled)) < 1e-12);

    // A vertical velocity to be: the scalar Kalman step towards it, with the extra σ in
    // quadrature.
    ErrorStateFilter landing = levelFilter();
    const double target = -0.025, extra = 0.02;
    (void)landing.zeroVelocityUpdate(Vec3::Zero(), 1, 1.0, RestVertical{true, target, extra});
    const double gain = verticalVariance / (verticalVariance + sigma * sigma + extra * extra);
    QVERIFY(std::abs(landing.state().velocityMps.z() - (before.z() + gain * (target - before.z()))) < 1e-12);
    QVERIFY(std::abs(landing.covariance()(kVelocity + 2, kVelocity + 2) - (1.0 - gain) * verticalVariance) < 1e-12);

    // A foot back on its floor: the scalar Kalman step of the height, the horizontal untouched.
    ErrorStateFilter floored = levelFilter();
    const Vec3 position = floored.state().positionM;
    const double heightVariance = floored.covariance()(error_index::kPosition + 2, error_index::kPosition + 2);
    QVERIFY(heightVariance > 1e-6);
    const double floorM = 0.01, floorSigmaM = 0.005;
    (void)floored.heightUpdate(Vec3::Zero(), floorM, floorSigmaM);
    const double heightGain = heightVariance / (heightVariance + floorSigmaM * floorSigmaM);
    QVERIFY(std::abs(floored.state().positionM.z() - (position.z() + heightGain * (floorM - position.z()))) < 1e-12);
    QCOMPARE(floored.state().positionM.head<2>(), position.head<2>());
}

namespace {

/// A foot's stride (docs/pipeline.md §14.4): 2 s standing, then 1.2 m forward in 1 s
/// (minimum jerk) lifted by up to 8 cm (sin² of the stride's share) and pitched by up to
/// 30° and back, then standing again. At the stride's end the foot still comes down at
/// 0.08·π·|sin 2πs| m/s, with so little acceleration and rotation that SHOE calls it still.
Pose footStride(double t)
{
    const double s = std::clamp(t - 2.0, 0.0, 1.0);
    Pose p;
    p.tipM = Vec3(1.2 * minimumJerk(t, 2.0, 1.0), 0.0, 0.08 * std::pow(std::sin(M_PI * s), 2));
    const double pitch = 30.0 * kDeg * std::sin(2.0 * M_PI * s) * std::pow(std::sin(M_PI * s), 2);
    p.qBodyToNav = Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
    return p;
}

} // namespace

void TestImuPipeline::aFootStillComingDownWhenSHOECallsItStillIsNotLifted()
{
    const std::vector<Sample> samples = readingsOf(footStride, Vec3::Zero(), 5.0, 400.0);
    // No button, no tip offset: a foot. The landing alone: the floor would hide what it does.
    ImuPipeline::Settings withoutFloor;
    withoutFloor.footFloorSlope = 0.0;
    const std::vector<ImuStroke> landed = runPipeline(samples, {}, false, withoutFloor);
    QCOMPARE(landed.size(), std::size_t{1});
    // SHOE ends the stride before the foot is down, while it still descends at over 2 cm/s.
    const double endS = landed.front().stroke.endS;
    QVERIFY(endS < 2.995);
    const double descentMps = 0.08 * M_PI * std::sin(2.0 * M_PI * (endS - 2.0));
    QVERIFY2(descentMps < -0.02, qPrintable(QString::number(descentMps)));
    // The landing's rests let the strapdown bring it down: the foot ends on the floor it left.
    const Vec3 endMm = landed.front().chained.positionM * 1000.0;
    qInfo("landing foot: stride ends at %.3f s, foot coming down at %.1f cm/s; end %.2f %.2f %.2f mm", endS,
          descentMps * 100.0, endMm.x(), endMm.y(), endMm.z());
    QVERIFY2(std::abs(endMm.z()) < 2.0, qPrintable(QString::number(endMm.z())));
    QVERIFY(std::abs(endMm.x() - 1200.0) < 15.0);
    // Every reading SHOE calls still taken as still: the stride is lifted by the descent it
    // was told never happened, about half the stride's time times that speed.
    ImuPipeline::Settings plain = withoutFloor;
    plain.footLandingS = 0.0;
    const std::vector<ImuStroke> lifted = runPipeline(samples, {}, false, plain);
    QCOMPARE(lifted.size(), std::size_t{1});
    const double liftedMm = lifted.front().chained.positionM.z() * 1000.0;
    qInfo("every still reading a rest: end height %.2f mm", liftedMm);
    QVERIFY2(liftedMm > 10.0, qPrintable(QString::number(liftedMm)));
}

namespace {

/// One stride of footWalk: how far it goes forward and up.
struct Stride {
    double forwardM = 0.0;
    double riseM = 0.0;
};

/// A foot's walk along x: standing 2 s, then each stride in 1 s (minimum jerk) lifted by up to
/// 8 cm over the straight line and pitched as footStride's, then standing 1 s.
Motion footWalk(std::vector<Stride> strides)
{
    return [strides = std::move(strides)](double t) {
        Pose p;
        for (std::size_t k = 0; k < strides.size(); ++k) {
            const double startS = 2.0 + 2.0 * static_cast<double>(k);
            const Vec3 step(strides[k].forwardM, 0.0, strides[k].riseM);
            if (t < startS + 1.0) {
                const double s = std::clamp(t - startS, 0.0, 1.0);
                p.tipM += step * minimumJerk(t, startS, 1.0) + Vec3(0.0, 0.0, 0.08 * std::pow(std::sin(M_PI * s), 2));
                const double pitch = 30.0 * kDeg * std::sin(2.0 * M_PI * s) * std::pow(std::sin(M_PI * s), 2);
                p.qBodyToNav = Quat(Eigen::AngleAxisd(pitch, Vec3::UnitY()));
                return p;
            }
            p.tipM += step;
        }
        return p;
    };
}

/// The readings of `walk` with the accelerometer turned by angleDeg about body y from the
/// gyro: the sensor rotation that makes a walking foot climb (docs/pipeline.md §14.6).
std::vector<Sample> climbingReadingsOf(const Motion& walk, double durationS, double angleDeg)
{
    std::vector<Sample> samples = readingsOf(walk, Vec3::Zero(), durationS, 400.0);
    const Quat turn(Eigen::AngleAxisd(angleDeg * kDeg, Vec3::UnitY()));
    for (Sample& s : samples)
        s.accelG = turn * s.accelG;
    return samples;
}

} // namespace

void TestImuPipeline::aFootLandsOnTheFloorItLeft()
{
    // Six strides of 1.2 m on a level floor, the accelerometer turned 0.5° from the gyro: every
    // stride ends lower by millimetres that no zero-velocity update sees.
    const std::vector<Sample> samples = climbingReadingsOf(footWalk(std::vector<Stride>(6, {1.2, 0.0})), 15.0, 0.5);
    ImuPipeline::Settings withoutFloor;
    withoutFloor.footFloorSlope = 0.0;
    const std::vector<ImuStroke> climbing = runPipeline(samples, {}, false, withoutFloor);
    const std::vector<ImuStroke> floored = runPipeline(samples, {}, false);
    QCOMPARE(climbing.size(), std::size_t{6});
    QCOMPARE(floored.size(), std::size_t{6});
    const Vec3 climbedMm = climbing.back().chained.positionM * 1000.0;
    const Vec3 flooredMm = floored.back().chained.positionM * 1000.0;
    qInfo("six strides, accelerometer turned 0.5 deg: end %.1f %.1f %.1f mm without the floor, %.1f %.1f %.1f mm with it",
          climbedMm.x(), climbedMm.y(), climbedMm.z(), flooredMm.x(), flooredMm.y(), flooredMm.z());
    QVERIFY2(climbedMm.z() < -20.0, qPrintable(QString::number(climbedMm.z())));
    // Every stride lands on the floor within its σ (5 mm), and the way along it is unchanged.
    for (const ImuStroke& s : floored)
        QVERIFY2(std::abs(s.chained.positionM.z()) < 0.005, qPrintable(QString::number(s.chained.positionM.z())));
    QVERIFY(std::abs(flooredMm.x() - 7200.0) < 60.0);
    QVERIFY(std::abs(flooredMm.x() - climbedMm.x()) < 2.0);
    // Its stated vertical 1σ covers it, and is the floor's, not the walk's.
    QVERIFY(floored.back().chained.positionSigmaM.z() < 0.0055);
    QVERIFY(std::abs(flooredMm.z()) < 3.0 * 1000.0 * floored.back().chained.positionSigmaM.z());
}

void TestImuPipeline::aStairIsAnotherFloor()
{
    // Two strides on the floor, three up a stair (two risers of 17 cm a stride over two treads of
    // 30 cm), two on the landing; the accelerometer turned 0.5° from the gyro as before.
    const std::vector<Stride> strides = {{1.2, 0.0}, {1.2, 0.0}, {0.6, 0.34}, {0.6, 0.34}, {0.6, 0.34},
                                         {1.2, 0.0}, {1.2, 0.0}};
    const std::vector<Sample> samples = climbingReadingsOf(footWalk(strides), 17.0, 0.5);
    const std::vector<ImuStroke> strokes = runPipeline(samples, {}, false);
    QCOMPARE(strokes.size(), strides.size());
    double heightM = 0.0;
    double floorM = 0.0;
    for (std::size_t k = 0; k < strides.size(); ++k) {
        heightM += strides[k].riseM;
        const double endM = strokes[k].chained.positionM.z();
        qInfo("stride %zu: end height %.1f mm (true %.0f mm)", k, endM * 1000.0, heightM * 1000.0);
        if (strides[k].riseM > 0.0) {
            // A stair's stride climbs what it climbed: no floor holds it.
            QVERIFY2(std::abs(endM - heightM) < 0.01, qPrintable(QString::number(endM)));
            floorM = endM;
        } else {
            // On the floor and on the landing, each stride lands where the last one stood.
            QVERIFY2(std::abs(endM - floorM) < 0.005, qPrintable(QString::number(endM)));
        }
    }
}

void TestImuPipeline::xioWalksEndNearTheirStart_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("strides");   // x-io's count of strides
    QTest::addColumn<double>("maxHorizontalMm");
    QTest::addColumn<double>("max3dMm");
    // x-io's README: 16 and 38 strides, both walks end where they began. x-io's own method ends
    // 59 / 82 mm (horizontal / 3D) and 362 / 421 mm away. The lines: within 40 and
    // 200 mm horizontally, under 82 and 421 mm in 3D (docs/pipeline.md §14.6: 18 / 18 mm and
    // 154 / 154 mm; without the floor of §14.4, 18 / 194 and 154 / 360 mm).
    // The detector misses a few short stances, so some strides come as one motion: at least
    // 80 % of x-io's stride count, never more strokes than strides plus a few.
    QTest::newRow("short_walk") << "short_walk.csv" << 16 << 40.0 << 82.0;
    QTest::newRow("long_walk") << "long_walk.csv" << 38 << 200.0 << 421.0;
}

void TestImuPipeline::xioWalksEndNearTheirStart()
{
    QFETCH(QString, file);
    QFETCH(int, strides);
    QFETCH(double, maxHorizontalMm);
    QFETCH(double, max3dMm);
    const std::vector<ImuStroke> strokes = walkStrokes(qPrintable(file));
    QVERIFY(static_cast<int>(strokes.size()) * 5 >= strides * 4);
    QVERIFY(static_cast<int>(strokes.size()) <= strides + 4);
    const Vec3 endMm = strokes.back().chained.positionM * 1000.0;
    const double horizontalMm = std::hypot(endMm.x(), endMm.y());
    qInfo("%s: %zu strides, end %.1f %.1f %.1f mm (horizontal %.1f mm)", qPrintable(file), strokes.size(), endMm.x(),
          endMm.y(), endMm.z(), horizontalMm);
    QVERIFY2(horizontalMm < maxHorizontalMm, qPrintable(QString::number(horizontalMm)));
    QVERIFY2(endMm.norm() < max3dMm, qPrintable(QString::number(endMm.norm())));
    // The stated horizontal 1σ covers the horizontal end error within 3σ.
    const Vec3 sigmaMm = strokes.back().chained.positionSigmaM * 1000.0;
    QVERIFY(horizontalMm < 3.0 * std::hypot(sigmaMm.x(), sigmaMm.y()));
    // The strides chain in one frame: each stride's displacement is its end minus its start.
    for (const ImuStroke& d : strokes)
        QVERIFY((d.chained.positionM - d.chained.startPositionM - d.stroke.displacementM).norm() < 1e-12);
}

QTEST_APPLESS_MAIN(TestImuPipeline)
#include "tst_imu_pipeline.moc"
