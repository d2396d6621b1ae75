// Tests of calibration fitting and its verdict (seed §2.2.3, §3.3.1, eqs. 2.5–2.8,
// Table 4.1; docs/pipeline.md §3): the six-position model reproduces the seed's equations, the
// full model recovers a simulated device's bias and its |corrected| = 1 g in every
// direction, bad pose sets are refused with a reason, and the real imucal recording
// gives the calibration published with it.

#include "dsp/calibration_fit.h"
#include "dsp/simulator.h"

#include "calibration_test_data.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace accelnav::dsp;
using namespace accelnav::test;

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// imucal's FerrarisCalibration default `grav`: its unit of 1 g, m/s².
constexpr double kImucalGravityMs2 = 9.81;

std::string imucalPath(const char* file)
{
    return std::string(ACCELNAV_DATA_DIR) + "/imucal/" + file;
}

/// Worst |‖apply(raw(f))‖ − 1| over many true unit specific forces f, relative: the
/// magnitude a calibration gives in every orientation (a correction is only defined up
/// to a rotation, so magnitudes are compared, not matrices).
double worstMagnitudeError(const Calibration& calibration, const SyntheticDevice& device)
{
    std::mt19937_64 rng(12345);
    std::normal_distribution<double> gauss(0.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 4000; ++i) {
        const Vec3 f = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
        const Vec3 raw = device.sensor * f + device.biasG;
        worst = std::max(worst, std::abs(calibration.apply(raw).norm() - 1.0));
    }
    return worst;
}

/// Seed eqs. 2.5–2.6 evaluated here on the true hold windows of a six-axis recording.
void equations25And26(const SyntheticRecording& rec, Vec3& bias, Vec3& scale)
{
    for (int axis = 0; axis < 3; ++axis) {
        const double plus = meanOver(rec.samples, rec.holds[static_cast<std::size_t>(2 * axis)])[axis];
        const double minus = meanOver(rec.samples, rec.holds[static_cast<std::size_t>(2 * axis + 1)])[axis];
        bias[axis] = (plus + minus) / 2.0;
        scale[axis] = (plus - minus) / 2.0;
    }
}

/// Poses labelled by what was held (as the wizard does), not by what the data says.
std::vector<CalibrationPose> posesLabelledByIntent(const SyntheticRecording& rec, const std::vector<SyntheticPose>& held)
{
    std::vector<CalibrationPose> poses;
    int free = 0;
    for (std::size_t k = 0; k < rec.holds.size(); ++k) {
        const std::span<const Sample> window(rec.samples.data() + rec.holds[k].begin, rec.holds[k].size());
        const Vec3 up = held[k].upBody.normalized();
        const std::string label = angleToNearestAxisDeg(up) < 1.0 ? nearestAxisLabel(up) : "pose " + std::to_string(++free);
        poses.push_back(summarisePose(window, label));
    }
    return poses;
}

struct ImucalPublished {
    Vec3 biasCounts;         ///< b_a
    Vec3 countsPerMs2;       ///< diagonal of K_a
    Mat3 rotation;           ///< R_a
    bool ok = false;
};

ImucalPublished readPublished()
{
    ImucalPublished out;
    QFile file(QString::fromStdString(imucalPath("example_cal.json")));
    if (!file.open(QIODevice::ReadOnly))
        return out;
    const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
    const QJsonArray b = json.value("b_a").toArray();
    const QJsonArray k = json.value("K_a").toArray();
    const QJsonArray r = json.value("R_a").toArray();
    if (b.size() != 3 || k.size() != 3 || r.size() != 3 || json.value("cal_type").toString() != "Ferraris")
        return out;
    for (int i = 0; i < 3; ++i) {
        out.biasCounts[i] = b[i].toDouble();
        out.countsPerMs2[i] = k[i].toArray()[i].toDouble();
        for (int j = 0; j < 3; ++j)
            out.rotation(i, j) = r[i].toArray()[j].toDouble();
    }
    out.ok = true;
    return out;
}

/// imucal's labels for the six static poses.
const std::map<std::string, std::string> kImucalPoseName = {{"x+", "x_p"}, {"x-", "x_a"}, {"y+", "y_p"},
                                                            {"y-", "y_a"}, {"z+", "z_p"}, {"z-", "z_a"}};

CalibrationFitSettings imucalSettings()
{
    CalibrationFitSettings s;
    s.rawPerG = 2048.0;   // a 16-bit ±16 g accelerometer: 2048 counts per g nominal
    return s;
}

} // namespace

class TestCalibrationFit final : public QObject {
    Q_OBJECT

private slots:
    void seedTable41GivesEquations25And26Exactly();
    void sixPositionReproducesEquationsOnThePoseMeans_data();
    void sixPositionReproducesEquationsOnThePoseMeans();
    void misalignmentIsTheResponseToGravityAlongAnotherAxis();
    void fullRecoversBiasAndMagnitudeFromTwelvePoses_data();
    void fullRecoversBiasAndMagnitudeFromTwelvePoses();
    void projectSimulatorRecordingsMeetTheTargets_data();
    void projectSimulatorRecordingsMeetTheTargets();
    void fullNeedsNoAxisPoses_data();
    void fullNeedsNoAxisPoses();
    void fullBeatsSixPositionOnACrossAxisDevice();
    void fullCorrectionIsUpperTriangularUpToARotation();
    void fullRefusesSixPosesForNineParameters();
    void localGravityIsTheTargetMagnitude();
    void fitIsAPureFunctionOfThePoses();
    void unquantisedMeanRemovesTheQuantiserBias();
    void fullTakesTheUnquantisedPoseMeans();
    void coarseQuantisationWidensThePredictedError();
    void missingPoseIsRefused();
    void poseTakenWhileMovingIsRefused();
    void noisyPoseIsRefusedAsNotStill();
    void invertedAxisIsRefused_data();
    void invertedAxisIsRefused();
    void implausibleScaleIsRefused_data();
    void implausibleScaleIsRefused();
    void largeResidualIsRefused();
    void posesCrowdedInOneDirectionAreRefused_data();
    void posesCrowdedInOneDirectionAreRefused();
    void poseFarFromItsAxisIsWarned();
    void imucalConventionIsTheRowNormOfThePoseDifferences();
    void imucalRecordingGivesThePublishedCalibration();
    void imucalWithALargeOffsetIsAccepted();
    void imucalWithAPoseRemovedIsRefused();
    void imucalWithAPoseTakenWhileMovingIsRefused();
    void sixAxisRecordingGivesTheGyroBias();
};

void TestCalibrationFit::seedTable41GivesEquations25And26Exactly()
{
    // Seed Table 4.1: Vref(+1 g) and Vref(−1 g) per axis, g.
    const Vec3 plus(1.095238095, 1.015079365, 1.034126984);
    const Vec3 minus(-1.014578032, -1.007142857, -0.98015873);
    std::vector<CalibrationPose> poses;
    for (int axis = 0; axis < 3; ++axis) {
        CalibrationPose up;
        up.label = std::string(1, static_cast<char>('x' + axis)) + "+";
        up.meanRawG = Vec3::Zero();
        up.meanRawG[axis] = plus[axis];
        CalibrationPose down = up;
        down.label.back() = '-';
        down.meanRawG[axis] = minus[axis];
        poses.push_back(up);
        poses.push_back(down);
    }
    const CalibrationFitResult result = fitCalibration(poses);
    QCOMPARE(result.calibration.model, CalibrationModel::SixPosition);
    for (int axis = 0; axis < 3; ++axis) {
        QVERIFY(std::abs(result.calibration.biasG[axis] - (plus[axis] + minus[axis]) / 2.0) < 1e-12);   // eq. 2.5
        QVERIFY(std::abs(result.calibration.scale[axis] - (plus[axis] - minus[axis]) / 2.0) < 1e-12);  // eq. 2.6
    }
    // The worked numbers: x bias 40.33 mg, scale 1.054908; z bias 26.98 mg, scale 1.007143.
    QVERIFY(std::abs(result.calibration.biasG.x() - 0.0403300315) < 1e-9);
    QVERIFY(std::abs(result.calibration.scale.x() - 1.0549080635) < 1e-9);
    QVERIFY(std::abs(result.calibration.biasG.z() - 0.026984127) < 1e-9);
    QVERIFY(std::abs(result.calibration.scale.z() - 1.007142857) < 1e-9);
    const Calibration seed = Calibration::fromSeedTable41();
    QVERIFY((seed.biasG - result.calibration.biasG).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY((seed.scale - result.calibration.scale).cwiseAbs().maxCoeff() < 1e-12);
    // Each pose's own axis is corrected to exactly ±1 g.
    for (const CalibrationPose& pose : result.calibration.poses) {
        Vec3 axis;
        QVERIFY(axisFromLabel(pose.label, axis));
        QVERIFY(std::abs(result.calibration.apply(pose.meanRawG).dot(axis) - 1.0) < 1e-12);
    }
    QVERIFY(result.verdict.accepted);
}

void TestCalibrationFit::sixPositionReproducesEquationsOnThePoseMeans_data()
{
    QTest::addColumn<quint64>("seed");
    for (quint64 seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u})
        QTest::newRow(("device " + std::to_string(seed)).c_str()) << seed;
}

void TestCalibrationFit::sixPositionReproducesEquationsOnThePoseMeans()
{
    QFETCH(quint64, seed);
    // A ZSTAR3-like device at the acceptance bounds: bias ±50 mg, scale ±5 %, cross-axis
    // ±3 %, 4 mg noise, 1/64 g quantisation, poses held by hand within 1.5°.
    std::mt19937_64 rng(seed);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.seed = 100 + seed;
    const SyntheticRecording rec = synthesiseRecording(device, sixAxisPoses(), s);
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY2(result.verdict.accepted, result.verdict.reasons.empty() ? "" : result.verdict.reasons[0].message.c_str());
    QCOMPARE(result.detectedPoses.size(), std::size_t(6));

    Vec3 bias;
    Vec3 scale;
    equations25And26(rec, bias, scale);
    // The detected windows are the true holds less their edges: within 1 mg and 0.2 %.
    QVERIFY2((result.calibration.biasG - bias).cwiseAbs().maxCoeff() < 1e-3,
             std::to_string((result.calibration.biasG - bias).cwiseAbs().maxCoeff()).c_str());
    QVERIFY((result.calibration.scale.cwiseQuotient(scale) - Vec3::Ones()).cwiseAbs().maxCoeff() < 2e-3);
    // And near the device itself: eq. 2.5 on poses held within 1.5° mixes in ≤ 3 % of
    // cross-axis times sin 1.5°, with quantisation, well under 3 mg.
    QVERIFY((result.calibration.biasG - device.biasG).cwiseAbs().maxCoeff() < 3e-3);
    QVERIFY((result.calibration.scale - device.sensor.diagonal()).cwiseAbs().maxCoeff() < 3e-3);
    QVERIFY(result.calibration.residualMg < 2.0);
}

void TestCalibrationFit::misalignmentIsTheResponseToGravityAlongAnotherAxis()
{
    // Sensor x leans 2° towards z, sensor y −1° towards z, sensor z 1.5° towards x; poses ideal.
    SyntheticDevice device;
    device.sensor << std::cos(2.0 / kRadToDeg), 0.0, std::sin(2.0 / kRadToDeg), 0.0, std::cos(1.0 / kRadToDeg),
        -std::sin(1.0 / kRadToDeg), std::sin(1.5 / kRadToDeg), 0.0, std::cos(1.5 / kRadToDeg);
    device.biasG = Vec3(0.02, -0.03, 0.01);
    SyntheticSettings s;
    s.tremorDeg = 0.0;
    s.wobbleDeg = 0.0;
    s.countsPerG = 0.0;
    s.noiseMg = 1.0;
    const SyntheticRecording rec = synthesiseRecording(device, sixAxisPoses(), s);
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY(result.verdict.accepted);
    // seed eqs. 2.7–2.8: θ = asin(f/g) of the bias-free reading of one axis with another along gravity.
    QVERIFY2(std::abs(result.calibration.misalignmentDeg.x() - 2.0) < 0.02,
             std::to_string(result.calibration.misalignmentDeg.x()).c_str());
    QVERIFY(std::abs(result.calibration.misalignmentDeg.y() + 1.0) < 0.02);
    QVERIFY(std::abs(result.calibration.misalignmentDeg.z() - 1.5) < 0.02);
}

void TestCalibrationFit::fullRecoversBiasAndMagnitudeFromTwelvePoses_data()
{
    QTest::addColumn<quint64>("seed");
    for (quint64 seed : {11u, 12u, 13u, 14u, 15u, 16u, 17u, 18u, 19u, 20u})
        QTest::newRow(("device " + std::to_string(seed)).c_str()) << seed;
}

void TestCalibrationFit::fullRecoversBiasAndMagnitudeFromTwelvePoses()
{
    QFETCH(quint64, seed);
    std::mt19937_64 rng(seed);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.seed = 200 + seed;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY2(result.verdict.accepted, result.verdict.reasons.empty() ? "" : result.verdict.reasons[0].message.c_str());
    QCOMPARE(result.calibration.model, CalibrationModel::Full);
    QCOMPARE(result.calibration.poses.size(), std::size_t(12));
    // Acceptance: bias within 2 mg, |corrected| within 0.75 % of 1 g in every orientation.
    const double biasErrorG = (result.calibration.biasG - device.biasG).cwiseAbs().maxCoeff();
    QVERIFY2(biasErrorG < 2e-3, std::to_string(biasErrorG).c_str());
    const double magnitudeError = worstMagnitudeError(result.calibration, device);
    QVERIFY2(magnitudeError < 7.5e-3, std::to_string(magnitudeError).c_str());
    QVERIFY(result.fit.converged);
    QVERIFY(result.calibration.residualMg < 2.0);
    // The predicted worst-direction error bounds the real one within a factor of 3.
    QVERIFY(1000.0 * magnitudeError < 3.0 * result.fit.predictedMagnitudeErrorMg);
}

void TestCalibrationFit::projectSimulatorRecordingsMeetTheTargets_data()
{
    QTest::addColumn<quint64>("seed");
    QTest::addColumn<double>("tremorDeg");
    for (quint64 seed : {1u, 2u, 3u, 4u, 5u, 6u})
        QTest::newRow(("device " + std::to_string(seed)).c_str()) << seed << (seed % 2 == 0 ? 2.0 : 1.0);
}

void TestCalibrationFit::projectSimulatorRecordingsMeetTheTargets()
{
    // The project's own simulator (dsp/simulator.h), independent of this file's generator:
    // devices at the acceptance bounds, ZSTAR3 noise and quantisation, poses held by hand
    // within 1–2°. Twelve poses, full model: bias within 2 mg, |corrected| within 0.75 %.
    QFETCH(quint64, seed);
    QFETCH(double, tremorDeg);
    std::mt19937_64 rng(4000 + seed);
    const DeviceErrors device = randomDevice(rng, 0.05, 0.05, 0.03);
    SyntheticDevice asSynthetic;
    asSynthetic.sensor = device.sensorMatrix;
    asSynthetic.biasG = device.biasG;
    CalibrationRecordingSettings settings;
    settings.seed = seed;
    settings.handTremorDeg = tremorDeg;
    for (const SyntheticPose& p : twelvePoses())
        settings.poseDirections.push_back(p.upBody);
    const CalibrationRecording twelve = simulateCalibrationSession(device, settings);
    CalibrationFitSettings full;
    full.model = CalibrationModel::Full;
    const CalibrationFitResult fullResult = fitCalibrationFromRecording(twelve.samples, full);
    QVERIFY2(fullResult.verdict.accepted, fullResult.verdict.reasons.empty() ? "" : fullResult.verdict.reasons[0].message.c_str());
    QVERIFY((fullResult.calibration.biasG - device.biasG).cwiseAbs().maxCoeff() < 2e-3);
    QVERIFY(worstMagnitudeError(fullResult.calibration, asSynthetic) < 7.5e-3);
    // The device's own inverse (what a perfect fit gives) and ours agree on |corrected|.
    const Calibration truth = device.trueCalibration();
    for (const SimulatedPose& pose : twelve.poses) {
        const Vec3 raw = device.sensorMatrix * pose.meanForceBodyG + device.biasG;
        QVERIFY(std::abs(fullResult.calibration.apply(raw).norm() - truth.apply(raw).norm()) < 7.5e-3);
    }

    // Six axis poses: six-position is eqs. 2.5–2.6 on the pose means (within 1 mg, 0.2 %),
    // and the full model refuses them.
    settings.poseDirections.clear();
    const CalibrationRecording six = simulateCalibrationSession(device, settings);
    QCOMPARE(six.poses.size(), std::size_t(6));
    const CalibrationFitResult sixResult = fitCalibrationFromRecording(six.samples);
    QVERIFY(sixResult.verdict.accepted);
    for (int axis = 0; axis < 3; ++axis) {
        std::array<double, 2> means{};
        for (std::size_t sign = 0; sign < 2; ++sign) {
            const SimulatedPose& pose = six.poses[static_cast<std::size_t>(2 * axis) + sign];
            double sum = 0.0;
            int count = 0;
            for (const Sample& sample : six.samples) {
                if (sample.tS >= pose.stillStartS && sample.tS < pose.stillEndS) {
                    sum += sample.accelG[axis];
                    ++count;
                }
            }
            means[sign] = sum / count;
        }
        QVERIFY(std::abs(sixResult.calibration.biasG[axis] - (means[0] + means[1]) / 2.0) < 1e-3);
        QVERIFY(std::abs(sixResult.calibration.scale[axis] / ((means[0] - means[1]) / 2.0) - 1.0) < 2e-3);
    }
    QVERIFY(fitCalibrationFromRecording(six.samples, full).verdict.refusedFor(FindingCode::TooFewPoses));
}

void TestCalibrationFit::fullNeedsNoAxisPoses_data()
{
    QTest::addColumn<bool>("strong");
    QTest::newRow("device within the acceptance bounds") << false;
    QTest::newRow("0.4 g of bias, scales 0.75 and 1.25") << true;
}

void TestCalibrationFit::fullNeedsNoAxisPoses()
{
    // Twelve orientations, none near an axis: the fit starts from an algebraic ellipsoid
    // instead of the six-position solution, close enough for a few Gauss–Newton steps.
    QFETCH(bool, strong);
    std::mt19937_64 rng(77);
    SyntheticDevice device = randomSyntheticDevice(rng);
    if (strong) {
        device.biasG = Vec3(0.4, -0.3, 0.35);
        device.sensor << 0.75, 0.05, 0.0, 0.0, 1.25, -0.04, 0.03, 0.0, 0.8;
    }
    std::vector<SyntheticPose> poses;
    const std::vector<Vec3> directions = {Vec3(1, 1, 1),   Vec3(-1, 1, 1), Vec3(1, -1, 1),  Vec3(1, 1, -1),
                                          Vec3(-1, -1, 1), Vec3(-1, 1, -1), Vec3(1, -1, -1), Vec3(-1, -1, -1),
                                          Vec3(2, 1, 0),   Vec3(0, -2, 1),  Vec3(1, 0, 2),   Vec3(-1, 0, -2)};
    for (const Vec3& d : directions) {
        SyntheticPose p;
        p.upBody = d.normalized();
        poses.push_back(p);
    }
    SyntheticSettings s;
    s.seed = 78;
    s.rangeG = 4.0;
    const SyntheticRecording rec = synthesiseRecording(device, poses, s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY2(result.verdict.accepted, result.verdict.reasons.empty() ? "" : result.verdict.reasons[0].message.c_str());
    // No six-position solution to start from.
    QVERIFY(fitCalibration(result.calibration.poses).verdict.refusedFor(FindingCode::MissingPose));
    QVERIFY2(result.fit.iterations <= 6, std::to_string(result.fit.iterations).c_str());
    QVERIFY((result.calibration.biasG - device.biasG).cwiseAbs().maxCoeff() < 2e-3);
    QVERIFY(worstMagnitudeError(result.calibration, device) < 7.5e-3);
}

void TestCalibrationFit::fullBeatsSixPositionOnACrossAxisDevice()
{
    SyntheticDevice device;
    device.biasG = Vec3(0.04, -0.03, 0.02);
    device.sensor << 1.04, 0.03, -0.025, 0.03, 0.96, 0.03, -0.02, 0.028, 1.02;
    SyntheticSettings s;
    s.seed = 9;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult full = fitCalibrationFromRecording(rec.samples, settings);
    settings.model = CalibrationModel::SixPosition;
    const CalibrationFitResult six = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY(full.verdict.accepted);
    const double fullError = worstMagnitudeError(full.calibration, device);
    const double sixError = worstMagnitudeError(six.calibration, device);
    // The per-axis model cannot undo 3 % cross-axis coupling (≈ 3 % off along the
    // diagonals); the full model can.
    QVERIFY2(sixError > 0.02, std::to_string(sixError).c_str());
    QVERIFY2(fullError < 0.25 * sixError, std::to_string(fullError).c_str());
    QVERIFY(full.calibration.residualMg < 0.2 * six.calibration.residualMg);
}

void TestCalibrationFit::fullCorrectionIsUpperTriangularUpToARotation()
{
    std::mt19937_64 rng(5);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.seed = 6;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY(result.verdict.accepted);
    const Mat3& m = result.calibration.matrix;
    QCOMPARE(m(1, 0), 0.0);
    QCOMPARE(m(2, 0), 0.0);
    QCOMPARE(m(2, 1), 0.0);
    QVERIFY(m.diagonal().minCoeff() > 0.0);
    // M · sensor is a rotation: the correction undoes the device up to the frame's choice.
    const Mat3 product = m * device.sensor;
    QVERIFY2((product.transpose() * product - Mat3::Identity()).cwiseAbs().maxCoeff() < 4e-3,
             std::to_string((product.transpose() * product - Mat3::Identity()).cwiseAbs().maxCoeff()).c_str());
    QVERIFY(product.determinant() > 0.0);
    // Reported scale: each sensor axis's sensitivity, the row norms of M⁻¹ (≈ of the device).
    QVERIFY((result.calibration.scale - device.sensor.rowwise().norm()).cwiseAbs().maxCoeff() < 3e-3);
    QCOMPARE(result.calibration.misalignmentDeg.z(), 0.0);
}

void TestCalibrationFit::fullRefusesSixPosesForNineParameters()
{
    std::mt19937_64 rng(3);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, sixAxisPoses(), s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::TooFewPoses));

    // Nine poses (six axes and three diagonals) determine it, with a warning that
    // nothing is left over to judge the fit by.
    std::vector<SyntheticPose> nine = twelvePoses();
    nine.resize(9);
    const SyntheticRecording rec9 = synthesiseRecording(device, nine, s);
    const CalibrationFitResult result9 = fitCalibrationFromRecording(rec9.samples, settings);
    QVERIFY2(result9.verdict.accepted, result9.verdict.reasons.empty() ? "" : result9.verdict.reasons[0].message.c_str());
    QVERIFY(result9.verdict.warned(FindingCode::LowRedundancy));
    QVERIFY(result9.calibration.residualMg < 0.01);   // nine equations, nine unknowns
}

void TestCalibrationFit::localGravityIsTheTargetMagnitude()
{
    std::mt19937_64 rng(21);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.gravityG = 0.9975;    // local gravity below standard, in g
    s.seed = 22;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    CalibrationFitSettings settings;
    settings.gravityG = s.gravityG;
    const CalibrationFitResult six = fitCalibrationFromRecording(rec.samples, settings);
    CalibrationFitSettings standard;
    const CalibrationFitResult sixStandard = fitCalibrationFromRecording(rec.samples, standard);
    // eq. 2.6 divides by the local gravity: the scale is raw units per g.
    QVERIFY((six.calibration.scale * s.gravityG - sixStandard.calibration.scale).cwiseAbs().maxCoeff() < 1e-12);
    QCOMPARE(six.calibration.gravityG, s.gravityG);

    settings.model = CalibrationModel::Full;
    const CalibrationFitResult full = fitCalibrationFromRecording(rec.samples, settings);
    QVERIFY(full.verdict.accepted);
    for (const CalibrationPose& pose : full.calibration.poses)
        QVERIFY(std::abs(full.calibration.apply(pose.meanRawG).norm() - s.gravityG) < 2e-3);
    // Against 1 g instead, every pose would be 2.5 mg short: the full fit at 1 g scales up.
    standard.model = CalibrationModel::Full;
    const CalibrationFitResult fullStandard = fitCalibrationFromRecording(rec.samples, standard);
    QVERIFY(std::abs(fullStandard.calibration.matrix.determinant() / full.calibration.matrix.determinant()
                     - std::pow(1.0 / s.gravityG, 3.0))
            < 1e-6);
}

void TestCalibrationFit::fitIsAPureFunctionOfThePoses()
{
    std::mt19937_64 rng(31);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    for (CalibrationModel model : {CalibrationModel::SixPosition, CalibrationModel::Full}) {
        CalibrationFitSettings settings;
        settings.model = model;
        const CalibrationFitResult fromRecording = fitCalibrationFromRecording(rec.samples, settings);
        // The same poses handed over directly (as the wizard does) give the same model.
        const CalibrationFitResult fromPoses = fitCalibration(fromRecording.calibration.poses, settings);
        const CalibrationFitResult again = fitCalibration(fromRecording.calibration.poses, settings);
        QCOMPARE(fromPoses.verdict.accepted, fromRecording.verdict.accepted);
        QVERIFY((fromPoses.calibration.biasG - fromRecording.calibration.biasG).norm() == 0.0);
        QVERIFY((fromPoses.calibration.matrix - fromRecording.calibration.matrix).norm() == 0.0);
        QVERIFY((fromPoses.calibration.scale - again.calibration.scale).norm() == 0.0);
        QCOMPARE(fromPoses.calibration.residualMg, again.calibration.residualMg);
    }
}

void TestCalibrationFit::unquantisedMeanRemovesTheQuantiserBias()
{
    // 4 mg of noise through a 1/64 g (15.6 mg) quantiser: the plain mean is off by up to
    // step/π·exp(−2π²σ²/step²) ≈ 1.36 mg depending on where μ falls between levels.
    const double step = 1.0 / 64.0;
    const double sigma = 0.004;
    std::mt19937_64 rng(2);
    std::normal_distribution<double> gauss(0.0, sigma);
    double worstPlain = 0.0;
    double worstUnquantised = 0.0;
    std::vector<std::vector<double>> windows;
    std::vector<double> truths;
    for (int k = 0; k < 16; ++k) {
        const double mu = 0.5 + step * (static_cast<double>(k) + 0.37) / 16.0;
        std::vector<double> values(2000);
        for (double& v : values)
            v = std::round((mu + gauss(rng)) / step) * step;
        windows.push_back(values);
        truths.push_back(mu);
    }
    const double sigmaFitted = quantisedNoiseSigma(windows, step);
    QVERIFY2(std::abs(sigmaFitted / sigma - 1.0) < 0.05, std::to_string(sigmaFitted).c_str());
    for (std::size_t k = 0; k < windows.size(); ++k) {
        double plain = 0.0;
        for (double v : windows[k])
            plain += v;
        plain /= static_cast<double>(windows[k].size());
        worstPlain = std::max(worstPlain, std::abs(plain - truths[k]));
        worstUnquantised = std::max(worstUnquantised, std::abs(unquantisedMean(windows[k], step, sigmaFitted) - truths[k]));
    }
    QVERIFY2(worstPlain > 1.0e-3, std::to_string(worstPlain).c_str());
    // 2000 samples: 4σ/√n ≈ 0.36 mg of pure noise is all that remains.
    QVERIFY2(worstUnquantised < 0.45e-3, std::to_string(worstUnquantised).c_str());
    // Well-dithered or off-grid readings keep their plain mean.
    QCOMPARE(unquantisedMean({0.1, 0.2, 0.35}, step), (0.1 + 0.2 + 0.35) / 3.0);
    QCOMPARE(unquantisedMean({1.0, 3.0, 5.0, 7.0}, 1.0), 4.0);
}

void TestCalibrationFit::fullTakesTheUnquantisedPoseMeans()
{
    std::mt19937_64 rng(71);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    for (CalibrationModel model : {CalibrationModel::SixPosition, CalibrationModel::Full}) {
        CalibrationFitSettings settings;
        settings.model = model;
        const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
        QCOMPARE(result.calibration.poses.size(), result.detectedPoses.size());
        double differenceG = 0.0;
        for (std::size_t k = 0; k < result.detectedPoses.size(); ++k) {
            const StillPose& detected = result.detectedPoses[k];
            // Six-position: the seed's plain averages; full: the quantiser's bias removed.
            const Vec3& expected = model == CalibrationModel::Full ? detected.meanRawUnquantised : detected.meanRaw;
            QVERIFY((result.calibration.poses[k].meanRawG - expected).norm() == 0.0);
            differenceG = std::max(differenceG, (detected.meanRawUnquantised - detected.meanRaw).cwiseAbs().maxCoeff());
        }
        QVERIFY(differenceG > 2e-4);   // the two means do differ at 64 counts/g
    }
}

void TestCalibrationFit::coarseQuantisationWidensThePredictedError()
{
    // 0.3 mg of noise behind a 15.6 mg step: a pose's reading along gravity never leaves
    // its level, so its mean is only known to ±step/√12 = 4.5 mg whatever the sample count.
    std::mt19937_64 rng(81);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.noiseMg = 0.3;
    s.tremorAccelMg = 0.0;
    s.wobbleDeg = 0.1;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    StillPoseDetector detector;
    const std::vector<StillPose> poses = detector.process(rec.samples);
    QCOMPARE(poses.size(), std::size_t(12));
    const double accuracyMg = quantisationAccuracyMg(poses, detector.diagnostics().quantisationStepRaw);
    const double stepMg = 1000.0 / 64.0;
    // (in mg of each pose's own magnitude, which a device scale of 1 ± 5 % shifts by up to 5 %)
    QVERIFY2(accuracyMg > 0.6 * stepMg / std::sqrt(12.0) && accuracyMg < 1.06 * stepMg / std::sqrt(12.0),
             std::to_string(accuracyMg).c_str());
    // Well dithered (4 mg behind a 3.9 mg step) the quantiser costs nothing.
    SyntheticSettings fine;
    fine.countsPerG = 256.0;
    const SyntheticRecording fineRec = synthesiseRecording(device, twelvePoses(), fine);
    StillPoseDetector fineDetector;
    const std::vector<StillPose> finePoses = fineDetector.process(fineRec.samples);
    QVERIFY(quantisationAccuracyMg(finePoses, fineDetector.diagnostics().quantisationStepRaw) < 0.01);

    // The fit's predicted error owns up to it: at least the real error in the worst direction.
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    const double worstMg = 1000.0 * worstMagnitudeError(result.calibration, device);
    QVERIFY2(result.fit.predictedMagnitudeErrorMg > worstMg,
             (std::to_string(result.fit.predictedMagnitudeErrorMg) + " vs " + std::to_string(worstMg)).c_str());
}

void TestCalibrationFit::missingPoseIsRefused()
{
    std::mt19937_64 rng(41);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses.erase(poses.begin() + 3);   // no y-
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, poses, s);
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::MissingPose));
    QCOMPARE(result.verdict.reasons.size(), std::size_t(1));
    QCOMPARE(result.verdict.reasons.front().subject, std::string("y-"));
    QVERIFY(result.verdict.reasons.front().message.find("y-") != std::string::npos);
    QVERIFY(fitCalibration({}).verdict.refusedFor(FindingCode::NoPoses));
    // A pose whose mean is not a number is refused, not fitted into a NaN calibration.
    std::vector<CalibrationPose> captured =
        fitCalibrationFromRecording(synthesiseRecording(device, sixAxisPoses(), s).samples).calibration.poses;
    QCOMPARE(captured.size(), std::size_t(6));
    captured[2].meanRawG.x() = std::numeric_limits<double>::quiet_NaN();
    const CalibrationFitResult invalid = fitCalibration(captured);
    QVERIFY(!invalid.verdict.accepted);
    QVERIFY(invalid.verdict.refusedFor(FindingCode::InvalidPose));
}

void TestCalibrationFit::poseTakenWhileMovingIsRefused()
{
    // x- "held" while the hand keeps turning (25° over 3 s): never still for the hold time.
    std::mt19937_64 rng(42);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses[1].movingDeg = 25.0;
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, poses, s);
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::MissingPose));
    QCOMPARE(result.verdict.reasons.front().subject, std::string("x-"));
    // The reason says it was held, but not still for long enough.
    QVERIFY2(result.verdict.reasons.front().message.find("lasted") != std::string::npos,
             result.verdict.reasons.front().message.c_str());
}

void TestCalibrationFit::noisyPoseIsRefusedAsNotStill()
{
    // Poses captured elsewhere (the wizard): one of them was shaken, 40 mg of spread.
    std::mt19937_64 rng(43);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    SyntheticRecording rec = synthesiseRecording(device, sixAxisPoses(), s);
    std::normal_distribution<double> shake(0.0, 0.04);
    for (std::size_t i = rec.holds[4].begin; i < rec.holds[4].end; ++i)
        rec.samples[i].accelG += Vec3(shake(rng), shake(rng), shake(rng));
    const std::vector<CalibrationPose> poses = posesLabelledByIntent(rec, sixAxisPoses());
    QVERIFY(poses[4].stdMg > 35.0);
    const CalibrationFitResult result = fitCalibration(poses);
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::PoseNotStill));
    QCOMPARE(result.verdict.reasons.front().subject, std::string("z+"));
    // The recording itself: the shaken stretch is not detected as still at all.
    QVERIFY(fitCalibrationFromRecording(rec.samples).verdict.refusedFor(FindingCode::MissingPose));
}

void TestCalibrationFit::invertedAxisIsRefused_data()
{
    QTest::addColumn<int>("model");
    QTest::addColumn<bool>("withoutYDown");
    QTest::addColumn<QString>("evidence");
    QTest::newRow("six-position") << static_cast<int>(CalibrationModel::SixPosition) << false << "scale -0.99";
    QTest::newRow("full") << static_cast<int>(CalibrationModel::Full) << false << "scale -0.99";
    // Without y- no six-position solution exists: the labelled y+ pose's corrected reading tells.
    QTest::newRow("full, no six-position") << static_cast<int>(CalibrationModel::Full) << true << "reads -";
}

void TestCalibrationFit::invertedAxisIsRefused()
{
    QFETCH(int, model);
    QFETCH(bool, withoutYDown);
    QFETCH(QString, evidence);
    // The sensor's y axis is wired the wrong way round: holding y up reads −1 g. The
    // gravity readings alone cannot see it; the labels of what was held can.
    SyntheticDevice device;
    device.biasG = Vec3(0.01, 0.02, -0.01);
    device.sensor = Vec3(1.01, -0.99, 1.0).asDiagonal();
    SyntheticSettings s;
    std::vector<SyntheticPose> held = twelvePoses();
    if (withoutYDown)
        held.erase(held.begin() + 3);
    const SyntheticRecording rec = synthesiseRecording(device, held, s);
    CalibrationFitSettings settings;
    settings.model = static_cast<CalibrationModel>(model);
    const CalibrationFitResult result = fitCalibration(posesLabelledByIntent(rec, held), settings);
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::AxisInverted));
    const auto reason = std::find_if(result.verdict.reasons.begin(), result.verdict.reasons.end(),
                                     [](const Finding& f) { return f.code == FindingCode::AxisInverted; });
    QCOMPARE(reason->subject, std::string("y+"));
    QVERIFY2(reason->message.find(evidence.toStdString()) != std::string::npos, reason->message.c_str());
    QCOMPARE(std::count_if(result.verdict.reasons.begin(), result.verdict.reasons.end(),
                           [](const Finding& f) { return f.code == FindingCode::AxisInverted; }),
             std::ptrdiff_t(1));

    // The same device wired correctly is accepted.
    device.sensor = Vec3(1.01, 0.99, 1.0).asDiagonal();
    const SyntheticRecording good = synthesiseRecording(device, held, s);
    const CalibrationFitResult fine = fitCalibration(posesLabelledByIntent(good, held), settings);
    QVERIFY2(fine.verdict.accepted, fine.verdict.reasons.empty() ? "" : fine.verdict.reasons[0].message.c_str());
}

void TestCalibrationFit::implausibleScaleIsRefused_data()
{
    QTest::addColumn<double>("scaleY");
    QTest::addColumn<bool>("accepted");
    QTest::newRow("0.60 g/g") << 0.60 << false;
    QTest::newRow("0.75 g/g") << 0.75 << true;
    QTest::newRow("1.25 g/g") << 1.25 << true;
    QTest::newRow("1.40 g/g") << 1.40 << false;
}

void TestCalibrationFit::implausibleScaleIsRefused()
{
    QFETCH(double, scaleY);
    QFETCH(bool, accepted);
    SyntheticDevice device;
    device.sensor = Vec3(1.0, scaleY, 1.0).asDiagonal();
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    for (CalibrationModel model : {CalibrationModel::SixPosition, CalibrationModel::Full}) {
        CalibrationFitSettings settings;
        settings.model = model;
        const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
        QCOMPARE(result.verdict.accepted, accepted);
        QCOMPARE(result.verdict.refusedFor(FindingCode::ImplausibleScale), !accepted);
        QVERIFY(std::abs(result.calibration.scale.y() - scaleY) < 3e-3);
    }
}

void TestCalibrationFit::largeResidualIsRefused()
{
    // 8 % cross-axis coupling: the six-position model leaves the diagonal poses far from 1 g.
    SyntheticDevice device;
    device.sensor << 1.0, 0.08, 0.0, 0.08, 1.0, 0.0, 0.0, 0.0, 1.0;
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, twelvePoses(), s);
    const CalibrationFitResult six = fitCalibrationFromRecording(rec.samples);
    QVERIFY(!six.verdict.accepted);
    QVERIFY(six.verdict.refusedFor(FindingCode::ResidualTooLarge));
    QVERIFY(six.calibration.residualMg > 10.0);
    // The pose (1, 1, 0)/√2 reads |S f| = √(1.08²) ≈ 1.08 g: +80 mg, the worst.
    const auto diagonal = std::find_if(six.calibration.poses.begin(), six.calibration.poses.end(),
                                       [](const CalibrationPose& p) { return p.meanRawG.x() > 0.6 && p.meanRawG.y() > 0.6; });
    QVERIFY(diagonal != six.calibration.poses.end());
    QVERIFY2(std::abs(diagonal->residualMg - 80.0) < 6.0, std::to_string(diagonal->residualMg).c_str());
    // The full model takes the coupling in and passes.
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    QVERIFY(fitCalibrationFromRecording(rec.samples, settings).verdict.accepted);
    // A stricter threshold refuses even a good full fit.
    settings.maxResidualRmsMg = 0.01;
    QVERIFY(fitCalibrationFromRecording(rec.samples, settings).verdict.refusedFor(FindingCode::ResidualTooLarge));
}

void TestCalibrationFit::posesCrowdedInOneDirectionAreRefused_data()
{
    QTest::addColumn<double>("capDeg");
    QTest::addColumn<bool>("singular");
    // Within 40° of z up the bias along z and the scales cannot be told apart (the
    // Jacobian is near singular); over a hemisphere they can, but the directions never
    // held are extrapolated, and the predicted error there is what refuses them.
    QTest::newRow("40° cap") << 40.0 << true;
    QTest::newRow("hemisphere") << 85.0 << false;
}

void TestCalibrationFit::posesCrowdedInOneDirectionAreRefused()
{
    QFETCH(double, capDeg);
    QFETCH(bool, singular);
    std::mt19937_64 rng(51);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    std::vector<SyntheticPose> poses;
    for (int k = 0; k < 12; ++k) {
        const double tilt = capDeg / kRadToDeg * (k % 2 == 0 ? 1.0 : 0.5);
        const double azimuth = 2.0 * std::numbers::pi * k / 12.0;
        SyntheticPose p;
        p.upBody = Vec3(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
        poses.push_back(p);
    }
    SyntheticSettings s;
    const SyntheticRecording rec = synthesiseRecording(device, poses, s);
    CalibrationFitSettings settings;
    settings.model = CalibrationModel::Full;
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples, settings);
    QCOMPARE(result.calibration.poses.size(), std::size_t(12));
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::PoorlyConditioned));
    QCOMPARE(result.fit.reciprocalCondition < settings.minReciprocalCondition, singular);
    QCOMPARE(std::any_of(result.verdict.reasons.begin(), result.verdict.reasons.end(),
                         [](const Finding& f) { return f.message.find("reciprocal condition") != std::string::npos; }),
             singular);
    QVERIFY(result.fit.predictedMagnitudeErrorMg > settings.maxPredictedErrorMg);
    // Rightly: the refused fit is off by more than the 0.75 % target somewhere.
    QVERIFY2(worstMagnitudeError(result.calibration, device) > 7.5e-3,
             std::to_string(worstMagnitudeError(result.calibration, device)).c_str());
}

void TestCalibrationFit::poseFarFromItsAxisIsWarned()
{
    // x+ held 12° off its axis: eq. 2.6 then reads cos 12° = 0.978 g as "+1 g".
    std::mt19937_64 rng(61);
    const SyntheticDevice device = randomSyntheticDevice(rng, 0.02, 0.02, 0.0);
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses[0].upBody = Vec3(std::cos(12.0 / kRadToDeg), std::sin(12.0 / kRadToDeg), 0.0);
    SyntheticSettings s;
    s.tremorDeg = 0.0;
    const SyntheticRecording rec = synthesiseRecording(device, poses, s);
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY(result.verdict.warned(FindingCode::PoseFarFromAxis));
    QCOMPARE(result.verdict.warnings.front().subject, std::string("x+"));
    // The x scale comes out (cos 12° + 1)/2 of the device's, as eq. 2.6 says.
    QVERIFY(std::abs(result.calibration.scale.x() / device.sensor(0, 0) - (std::cos(12.0 / kRadToDeg) + 1.0) / 2.0)
            < 2e-3);
}

void TestCalibrationFit::imucalConventionIsTheRowNormOfThePoseDifferences()
{
    // With imucal's own windows (every sample of each label), eq. 2.5 is b_a exactly and
    // K_a is the norm of row i of (U_p − U_n) / (2 · 9.81 m/s²): the x sensitivity counts
    // the x readings of all three pose pairs. So counts per g = K_a · 9.81 (imucal's g),
    // which exceeds eq. 2.6's diagonal by 1/cos of the axis's misalignment.
    const ImucalSession session = readImucalSession(imucalPath("annotated_session.csv"));
    QVERIFY2(session.error.empty(), session.error.c_str());
    const ImucalPublished published = readPublished();
    QVERIFY(published.ok);
    std::vector<CalibrationPose> poses;
    for (const auto& [label, name] : kImucalPoseName) {
        std::vector<Sample> window;
        for (std::size_t i = 0; i < session.samples.size(); ++i) {
            if (session.labels[i] == name)
                window.push_back(session.samples[i]);
        }
        poses.push_back(summarisePose(window, label));
    }
    const CalibrationFitResult result = fitCalibration(poses, imucalSettings());
    QVERIFY(result.verdict.accepted);
    QVERIFY((result.calibration.biasG - published.biasCounts).cwiseAbs().maxCoeff() < 1e-9);
    std::map<std::string, Vec3> mean;
    for (const CalibrationPose& p : poses)
        mean[p.label] = p.meanRawG;
    for (int i = 0; i < 3; ++i) {
        const Vec3 halfDifferences((mean["x+"][i] - mean["x-"][i]) / 2.0, (mean["y+"][i] - mean["y-"][i]) / 2.0,
                                   (mean["z+"][i] - mean["z-"][i]) / 2.0);
        QVERIFY(std::abs(halfDifferences[i] - result.calibration.scale[i]) < 1e-9);
        QVERIFY(std::abs(halfDifferences.norm() / kImucalGravityMs2 / published.countsPerMs2[i] - 1.0) < 1e-12);
    }
    // Misalignment (eqs. 2.7–2.8) is R_a's off-diagonal response: θx ↔ R_a(0, 2), θy ↔ R_a(1, 2), θz ↔ R_a(2, 0).
    const Vec3 expected(std::asin(published.rotation(0, 2)), std::asin(published.rotation(1, 2)),
                        std::asin(published.rotation(2, 0)));
    QVERIFY((result.calibration.misalignmentDeg - expected * kRadToDeg).cwiseAbs().maxCoeff() < 2e-3);
}

void TestCalibrationFit::imucalRecordingGivesThePublishedCalibration()
{
    const ImucalSession session = readImucalSession(imucalPath("annotated_session.csv"));
    QVERIFY2(session.error.empty(), session.error.c_str());
    const ImucalPublished published = readPublished();
    QVERIFY(published.ok);

    // Acceleration only: the poses are found without the label column.
    const CalibrationFitResult result = fitCalibrationFromRecording(session.samples, imucalSettings());
    QVERIFY2(result.verdict.accepted, result.verdict.reasons.empty() ? "" : result.verdict.reasons[0].message.c_str());
    QCOMPARE(result.calibration.poses.size(), std::size_t(6));
    for (const StillPose& pose : result.detectedPoses) {
        for (std::size_t i = pose.range.begin; i < pose.range.end; ++i)
            QCOMPARE(session.labels[i], kImucalPoseName.at(pose.label));
    }
    const Vec3 countsPerG = published.countsPerMs2 * kImucalGravityMs2;
    for (int i = 0; i < 3; ++i) {
        const double scale = result.calibration.scale[i];
        const double bias = result.calibration.biasG[i];
        qInfo("axis %c: scale %.3f counts/g (imucal K_a·9.81 = %.3f, %+.4f %%), bias %.3f counts (b_a %.3f, %+.3f counts)",
              'x' + i, scale, countsPerG[i], 100.0 * (scale / countsPerG[i] - 1.0), bias, published.biasCounts[i],
              bias - published.biasCounts[i]);
        // Scale within 0.5 % (eq. 2.6's diagonal sits 1/cos(misalignment) ≈ 1e-4 below K_a's row norm).
        QVERIFY(std::abs(scale / countsPerG[i] - 1.0) < 0.005);
        // Bias within 0.5 % of the axis's 1 g (≈ 10 counts); a relative bound on the bias itself
        // is meaningless for x (−6 counts), so also: within 0.25 counts (0.12 mg), which is
        // the standard error of a 900-sample mean of 7-count noise, our windows being a
        // little shorter than imucal's.
        QVERIFY(std::abs(bias - published.biasCounts[i]) < 0.005 * countsPerG[i]);
        QVERIFY(std::abs(bias - published.biasCounts[i]) < 0.25);
    }
    // Misalignment as in R_a within 0.05°.
    const Vec3 expected(std::asin(published.rotation(0, 2)), std::asin(published.rotation(1, 2)),
                        std::asin(published.rotation(2, 0)));
    QVERIFY((result.calibration.misalignmentDeg - expected * kRadToDeg).cwiseAbs().maxCoeff() < 0.05);
    // A good calibration: each pose within a mg of 1 g.
    QVERIFY(result.calibration.residualMg < 1.0);
    // The full model has 9 parameters: six poses cannot determine it.
    CalibrationFitSettings full = imucalSettings();
    full.model = CalibrationModel::Full;
    QVERIFY(fitCalibrationFromRecording(session.samples, full).verdict.refusedFor(FindingCode::TooFewPoses));
}

void TestCalibrationFit::imucalWithALargeOffsetIsAccepted()
{
    ImucalSession session = readImucalSession(imucalPath("annotated_session.csv"));
    QVERIFY(session.error.empty());
    const CalibrationFitResult before = fitCalibrationFromRecording(session.samples, imucalSettings());
    for (Sample& s : session.samples)
        s.accelG.y() += 400.0;   // ≈ 0.2 g of offset on y
    const CalibrationFitResult after = fitCalibrationFromRecording(session.samples, imucalSettings());
    QVERIFY(after.verdict.accepted);
    QVERIFY(std::abs(after.calibration.biasG.y() - before.calibration.biasG.y() - 400.0) < 1e-6);
    QVERIFY((after.calibration.scale - before.calibration.scale).cwiseAbs().maxCoeff() < 1e-6);
    QVERIFY(std::abs(after.calibration.residualMg - before.calibration.residualMg) < 1e-6);
}

void TestCalibrationFit::imucalWithAPoseRemovedIsRefused()
{
    const ImucalSession session = readImucalSession(imucalPath("annotated_session.csv"));
    QVERIFY(session.error.empty());
    std::vector<Sample> withoutZDown;
    for (std::size_t i = 0; i < session.samples.size(); ++i) {
        if (session.labels[i] != "z_a")
            withoutZDown.push_back(session.samples[i]);
    }
    const CalibrationFitResult result = fitCalibrationFromRecording(withoutZDown, imucalSettings());
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::MissingPose));
    QCOMPARE(result.verdict.reasons.front().subject, std::string("z-"));
}

void TestCalibrationFit::imucalWithAPoseTakenWhileMovingIsRefused()
{
    // The y_p pose turned steadily by 20° about x while it was "held": its readings are
    // rotated progressively (about the pose's own mean, so the sensor noise is kept).
    ImucalSession session = readImucalSession(imucalPath("annotated_session.csv"));
    QVERIFY(session.error.empty());
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < session.samples.size(); ++i) {
        if (session.labels[i] == "y_p")
            indices.push_back(i);
    }
    QVERIFY(indices.size() > 500);
    const Vec3 bias(-6.0, -48.0, -29.0);
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const double angle = 20.0 / kRadToDeg * static_cast<double>(k) / static_cast<double>(indices.size());
        Vec3& a = session.samples[indices[k]].accelG;
        a = Eigen::AngleAxisd(angle, Vec3::UnitX()) * (a - bias) + bias;
    }
    const CalibrationFitResult result = fitCalibrationFromRecording(session.samples, imucalSettings());
    QVERIFY(!result.verdict.accepted);
    QVERIFY(result.verdict.refusedFor(FindingCode::MissingPose));
    QCOMPARE(result.verdict.reasons.front().subject, std::string("y+"));
}

QTEST_APPLESS_MAIN(TestCalibrationFit)
// A 6-axis recording: the gyro reads its bias and white noise in the holds and turns at
// 60 deg/s between them. The bias is the mean over the detected windows, within 4 of its
// standard errors (0.1 deg/s over ~2000 samples: ~0.002 deg/s), and no turn leaks in.
void TestCalibrationFit::sixAxisRecordingGivesTheGyroBias()
{
    std::mt19937_64 rng(11);
    const SyntheticDevice device = randomSyntheticDevice(rng);
    SyntheticSettings s;
    s.seed = 111;
    SyntheticRecording rec = synthesiseRecording(device, sixAxisPoses(), s);
    const Vec3 biasDps(0.8, -1.3, 0.35);
    constexpr double kNoiseDps = 0.1;
    std::normal_distribution<double> noise(0.0, kNoiseDps);
    for (std::size_t k = 0; k < rec.samples.size(); ++k) {
        const bool held = std::any_of(rec.holds.begin(), rec.holds.end(),
                                      [k](const IndexRange& h) { return k >= h.begin && k < h.end; });
        Sample& sample = rec.samples[k];
        sample.hasGyro = true;
        sample.gyroDps = biasDps + Vec3(noise(rng), noise(rng), noise(rng)) + (held ? Vec3::Zero() : Vec3(60.0, -40.0, 20.0));
    }
    const CalibrationFitResult result = fitCalibrationFromRecording(rec.samples);
    QVERIFY(result.verdict.accepted);
    QVERIFY(result.calibration.gyroBiasDps.has_value());
    const Vec3 error = *result.calibration.gyroBiasDps - biasDps;
    const Vec3 standardError = result.fit.gyroBiasStandardErrorDps;
    QVERIFY(result.fit.gyroSamples > 1000);
    for (int axis = 0; axis < 3; ++axis) {
        QVERIFY2(std::abs(standardError[axis] - kNoiseDps / std::sqrt(static_cast<double>(result.fit.gyroSamples))) < 2e-4,
                 qPrintable(QString::number(standardError[axis])));
        QVERIFY2(std::abs(error[axis]) < 4.0 * standardError[axis],
                 qPrintable(QStringLiteral("axis %1: error %2, σ %3").arg(axis).arg(error[axis]).arg(standardError[axis])));
    }
    // The accelerometer model is the one the same recording gives without a gyro.
    for (Sample& sample : rec.samples)
        sample.hasGyro = false;
    const CalibrationFitResult accelOnly = fitCalibrationFromRecording(rec.samples);
    QVERIFY(!accelOnly.calibration.gyroBiasDps.has_value());
    QVERIFY(accelOnly.calibration.biasG == result.calibration.biasG);
    QVERIFY(accelOnly.calibration.scale == result.calibration.scale);
}

#include "tst_calibration_fit.moc"
