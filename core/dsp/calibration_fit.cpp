#include "dsp/calibration_fit.h"

#include "dsp/calibration_solver.h"
#include "dsp/statistics.h"
#include "dsp/calibration_verdict.h"
#include "dsp/inertial/gyro_alignment.h"
#include "dsp/inertial/sample_clock.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

using namespace detail;

namespace {

/// For each of x+ x- y+ y- z+ z-, the pose carrying that label closest to its axis.
std::array<const CalibrationPose*, 6> axisPoses(const std::vector<CalibrationPose>& poses, CalibrationFitResult& result)
{
    std::array<const CalibrationPose*, 6> chosen{};
    for (std::size_t k = 0; k < kAxisLabels.size(); ++k) {
        const int axis = static_cast<int>(k / 2);
        int count = 0;
        for (const CalibrationPose& pose : poses) {
            if (pose.label != kAxisLabels[k])
                continue;
            ++count;
            if (chosen[k] == nullptr
                || angleToAxisLineDeg(pose.meanRawG, axis) < angleToAxisLineDeg(chosen[k]->meanRawG, axis))
                chosen[k] = &pose;
        }
        if (count > 1) {
            warn(result, FindingCode::DuplicatePose,
                 std::to_string(count) + " poses are labelled " + kAxisLabels[k] + "; the one closest to the axis was used",
                 kAxisLabels[k]);
        }
    }
    return chosen;
}

/// Seed eqs. 2.5–2.6 on the six axis poses, and the misalignment angles of eqs. 2.7–2.8.
/// Returns false (with a MissingPose reason) when a direction has no pose.
bool sixPositionModel(const std::vector<CalibrationPose>& poses, double gravityG, CalibrationFitResult& result,
                      Calibration& out)
{
    const std::array<const CalibrationPose*, 6> chosen = axisPoses(poses, result);
    bool complete = true;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        if (chosen[k] == nullptr) {
            refuse(result, FindingCode::MissingPose,
                   std::string("no pose with ") + kAxisLabels[k] + " up: the six-position model needs all six directions",
                   kAxisLabels[k]);
            complete = false;
        }
    }
    if (!complete)
        return false;

    out.model = CalibrationModel::SixPosition;
    for (int axis = 0; axis < 3; ++axis) {
        const double plus = chosen[static_cast<std::size_t>(2 * axis)]->meanRawG[axis];
        const double minus = chosen[static_cast<std::size_t>(2 * axis + 1)]->meanRawG[axis];
        out.biasG[axis] = (plus + minus) / 2.0;                // seed eq. 2.5
        out.scale[axis] = (plus - minus) / (2.0 * gravityG);   // seed eq. 2.6, raw units per g
    }
    // Seed eqs. 2.7–2.8, θ = asin(f/g): θx and θy from the x and y readings with z along
    // gravity, θz from the z reading with x along gravity. The half difference of the up
    // and down poses removes the bias exactly, and dividing by the axis's own scale turns
    // the reading into g, so θ is the axis's response to gravity along the other axis.
    const Vec3& zUp = chosen[4]->meanRawG;
    const Vec3& zDown = chosen[5]->meanRawG;
    const Vec3& xUp = chosen[0]->meanRawG;
    const Vec3& xDown = chosen[1]->meanRawG;
    if (out.scale.cwiseAbs().minCoeff() > 0.0) {
        out.misalignmentDeg = Vec3(safeAsinDeg((zUp.x() - zDown.x()) / (2.0 * out.scale.x() * gravityG)),
                                   safeAsinDeg((zUp.y() - zDown.y()) / (2.0 * out.scale.y() * gravityG)),
                                   safeAsinDeg((xUp.z() - xDown.z()) / (2.0 * out.scale.z() * gravityG)));
    }
    return true;
}

/// The full model. Returns false when it cannot be determined (reasons recorded).
bool fullModel(const std::vector<CalibrationPose>& poses, const CalibrationFitSettings& settings,
               const Calibration* sixPosition, CalibrationFitResult& result, Calibration& out)
{
    out.model = CalibrationModel::Full;
    const std::size_t n = poses.size();
    if (n < static_cast<std::size_t>(settings.minFullPoses)) {
        refuse(result, FindingCode::TooFewPoses,
               "the full model has 9 parameters (3 bias, 6 of a triangular matrix) and each pose gives one constraint: "
                   + std::to_string(settings.minFullPoses) + " poses needed, " + std::to_string(n) + " given");
        return false;
    }
    // Work in units where |reading| ≈ g so bias and matrix entries are of like size.
    double meanNorm = 0.0;
    for (const CalibrationPose& pose : poses)
        meanNorm += pose.meanRawG.norm();
    meanNorm /= static_cast<double>(n);
    if (!(meanNorm > 0.0)) {
        refuse(result, FindingCode::PoorlyConditioned, "all pose readings are zero");
        return false;
    }
    const FullModelSolution solution = solveFullModel(
        poses, meanNorm / settings.gravityG, sixPosition,
        {settings.gravityG, settings.poseMeanAccuracyMg, settings.maxIterations});
    result.fit.iterations = solution.iterations;
    result.fit.converged = solution.converged;
    result.fit.reciprocalCondition = solution.reciprocalCondition;
    result.fit.predictedMagnitudeErrorMg = solution.predictedMagnitudeErrorMg;
    result.fit.predictedBiasErrorMg = solution.predictedBiasErrorMg;
    out.biasG = solution.biasRaw;
    out.matrix = solution.matrix;
    if (!fullModelDetermined(out, settings, result))
        return false;
    setSensitivityAndMisalignment(out);
    warnLowRedundancy(n, settings, result);
    return true;
}

} // namespace

double poseResidualMg(const Calibration& calibration, const Vec3& rawReading, double gravityG)
{
    return 1000.0 * (calibration.apply(rawReading).norm() - gravityG) / gravityG;
}

CalibrationPose calibrationPoseFrom(const StillPose& pose, double gravityG, bool unquantisedMean)
{
    CalibrationPose out;
    out.label = pose.label;
    out.meanRawG = unquantisedMean ? pose.meanRawUnquantised : pose.meanRaw;
    const double magnitude = pose.meanRaw.norm();
    out.stdMg = magnitude > 0.0 ? 1000.0 * gravityG * pose.maxStdRaw() / magnitude : 0.0;
    out.startS = pose.startS;
    out.durationS = pose.durationS;
    out.sampleCount = pose.sampleCount;
    return out;
}

CalibrationPose summarisePose(std::span<const Sample> samples, const std::string& label, double gravityG,
                              double quantisationStep)
{
    StillPose still;
    still.label = label;
    if (!samples.empty()) {
        const MeanStd3 statistics = meanAndStd(samples);
        still.meanRaw = statistics.mean;
        still.stdRaw = statistics.std;
        const double n = static_cast<double>(samples.size());
        std::vector<double> axisValues(samples.size());
        for (int axis = 0; axis < 3; ++axis) {
            for (std::size_t i = 0; i < samples.size(); ++i)
                axisValues[i] = samples[i].accelG[axis];
            still.meanRawUnquantised[axis] = dsp::unquantisedMean(axisValues, quantisationStep);
        }
        still.startS = samples.front().tS;
        const double spanS = samples.back().tS - samples.front().tS;
        still.durationS = n > 1.0 ? spanS * n / (n - 1.0) : 0.0;
        still.sampleCount = samples.size();
    }
    return calibrationPoseFrom(still, gravityG, quantisationStep > 0.0);
}

CalibrationFitResult fitCalibration(const std::vector<CalibrationPose>& poses, const CalibrationFitSettings& settings)
{
    CalibrationFitResult result;
    Calibration& calibration = result.calibration;
    calibration.model = settings.model;
    calibration.gravityG = settings.gravityG;
    calibration.poses = poses;
    result.fit.posesUsed = poses.size();

    if (!inputAccepted(poses, settings, result))
        return result;
    checkStillness(poses, settings.maxPoseStdMg, result);

    // The six-position solution: the model itself, or the full model's starting point.
    Calibration sixPosition = calibration;
    CalibrationFitResult sixScratch;
    const bool haveSix = settings.model == CalibrationModel::SixPosition
        ? sixPositionModel(poses, settings.gravityG, result, sixPosition)
        : sixPositionModel(poses, settings.gravityG, sixScratch, sixPosition);

    bool fitted = false;
    if (settings.model == CalibrationModel::SixPosition) {
        fitted = haveSix;
        if (fitted) {
            calibration = sixPosition;
            warnFarFromAxis(poses, calibration, settings.poseAxisWarnDeg, result);
        }
    } else if (settings.model == CalibrationModel::Full) {
        fitted = fullModel(poses, settings, haveSix ? &sixPosition : nullptr, result, calibration);
    } else {
        refuse(result, FindingCode::UnsupportedModel, "only the six-position and full models are fitted");
    }

    if (fitted) {
        checkInversion(poses, calibration, haveSix ? &sixPosition : nullptr, result);
        checkScales(calibration, settings, result);
        if (calibration.scale.cwiseAbs().minCoeff() > 0.0)
            fillResiduals(settings, result);
    } else if (haveSix) {
        checkInversion(poses, sixPosition, &sixPosition, result);
    }
    if (fitted && !(calibration.biasG.allFinite() && calibration.scale.allFinite() && calibration.matrix.allFinite())) {
        refuse(result, FindingCode::ImplausibleScale, "the fitted model is not finite (a scale of zero?)");
    }
    result.verdict.accepted = fitted && result.verdict.reasons.empty();
    return result;
}

double quantisationAccuracyMg(const std::vector<StillPose>& poses, double step, double gravityG)
{
    if (poses.empty() || !(step > 0.0))
        return 0.0;
    // A reading whose noise is well below a step sits on one level: its mean is only known
    // to ±step/√12. Noise dithers the quantiser and the uncertainty falls off as the
    // quantiser's bias does, exp(−2π²σ²/step²). What matters to |corrected| is the part
    // along the reading, so the axes are weighted by the pose's direction.
    double sumSquares = 0.0;
    for (const StillPose& pose : poses) {
        const double magnitude = pose.meanRaw.norm();
        if (!(magnitude > 0.0))
            continue;
        const Vec3 direction = pose.meanRaw / magnitude;
        double alongSquares = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
            const double ratio = pose.stdRaw[axis] / step;
            const double accuracy = step / std::sqrt(12.0) * std::exp(-2.0 * std::numbers::pi * std::numbers::pi * ratio * ratio);
            alongSquares += accuracy * accuracy * direction[axis] * direction[axis];
        }
        sumSquares += alongSquares / (magnitude * magnitude);
    }
    return 1000.0 * gravityG * std::sqrt(sumSquares / static_cast<double>(poses.size()));
}

std::optional<GyroBiasEstimate> gyroBiasFromStillPoses(std::span<const Sample> samples,
                                                       const std::vector<StillPose>& poses)
{
    const bool gyro = !samples.empty()
        && std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.hasGyro; });
    if (!gyro)
        return std::nullopt;
    Vec3 sum = Vec3::Zero();
    Vec3 sumSquares = Vec3::Zero();
    std::size_t n = 0;
    for (const StillPose& pose : poses) {
        for (std::size_t k = pose.range.begin; k < std::min(pose.range.end, samples.size()); ++k) {
            sum += samples[k].gyroDps;
            sumSquares += samples[k].gyroDps.cwiseAbs2();
            ++n;
        }
    }
    if (n == 0)
        return std::nullopt;
    GyroBiasEstimate out;
    const double count = static_cast<double>(n);
    out.biasDps = sum / count;
    out.samples = n;
    if (n > 1) {
        const Vec3 variance = ((sumSquares - count * out.biasDps.cwiseAbs2()) / (count - 1.0)).cwiseMax(0.0);
        out.standardErrorDps = (variance / count).cwiseSqrt();
    }
    return out;
}

void addGyroAlignment(std::span<const Sample> samples, const std::vector<StillPose>& poses, CalibrationFitResult& result,
                      double gyroRangeDps)
{
    Calibration& c = result.calibration;
    const bool gyro = !samples.empty()
        && std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.hasGyro; });
    if (!gyro || c.model == CalibrationModel::Identity)
        return;
    if (c.model == CalibrationModel::Full) {
        // The bias is in raw units; the pivot fit's is after the matrix.
        const Vec3& rawSigma = result.fit.predictedBiasErrorMg;
        Vec3 sigma;
        for (int i = 0; i < 3; ++i)
            sigma[i] = c.matrix.row(i).cwiseProduct(rawSigma.transpose()).norm();
        c.biasSigmaMg = sigma;
    }
    inertial::GyroAlignmentSettings settings;
    settings.gyroRangeDps = gyroRangeDps;
    // The turns are integrated step by step on the sensor's clock (docs/pipeline.md §14.1); the
    // poses are index ranges into the recording, so its repeated rows keep their places.
    const std::vector<Sample> onClock = inertial::onSampleClock(samples, inertial::RepeatedRows::KeepInPlace);
    const std::optional<inertial::GyroAlignment> alignment
        = inertial::gyroAlignmentFromStillPoses(onClock, poses, c, settings);
    if (!alignment)
        return;
    using Outcome = inertial::GyroAlignment::Outcome;
    if (alignment->outcome == Outcome::TurnsDisagree) {
        warn(result, FindingCode::GyroAlignmentNotFitted,
             "the gyro's turns between the poses disagree with the gravity read by " + fixedText(alignment->residualDeg, 2)
                 + "° RMS after the fit: its scale and alignment are not written (a gyro that clipped in the turns? "
                   "turn more slowly, or give the recording's gyro_range_dps)");
        return;
    }
    if (alignment->outcome == Outcome::TooFewTurns) {
        if (alignment->clippedTurns + alignment->outlierTurns > 0)
            warn(result, FindingCode::GyroAlignmentNotFitted,
                 std::to_string(alignment->clippedTurns) + " turns between the poses reached the gyro's range and "
                     + std::to_string(alignment->outlierTurns)
                     + " disagreed with gravity: too few are left for its scale and alignment; turn more slowly");
        return;
    }
    c.gyroScaleError = alignment->gyroScaleError;
    c.gyroScaleErrorSigma = alignment->gyroScaleErrorSigma;
    c.accelRotationDeg = alignment->accelRotationDeg;
    c.accelRotationSigmaDeg = alignment->accelRotationSigmaDeg;
    result.fit.gyroAlignmentTurns = alignment->turns;
    result.fit.gyroAlignmentTurnsLeftOut = alignment->clippedTurns + alignment->outlierTurns;
    result.fit.gyroAlignmentResidualDeg = alignment->residualDeg;
    result.fit.gyroAlignmentResidualBeforeDeg = alignment->residualBeforeDeg;
}

CalibrationFitResult fitCalibrationFromRecording(std::span<const Sample> samples, const CalibrationFitSettings& settings)
{
    StillPoseDetector detector(settings.detector);
    std::vector<StillPose> detected = detector.process(samples);
    std::vector<CalibrationPose> poses;
    poses.reserve(detected.size());
    for (const StillPose& pose : detected)
        poses.push_back(calibrationPoseFrom(
            pose, settings.gravityG, settings.model == CalibrationModel::Full && settings.unquantisedMeansForFull));

    CalibrationFitSettings fitSettings = settings;
    fitSettings.poseMeanAccuracyMg = std::max(
        settings.poseMeanAccuracyMg, quantisationAccuracyMg(detected, detector.diagnostics().quantisationStepRaw, settings.gravityG));
    CalibrationFitResult result = fitCalibration(poses, fitSettings);
    result.detectedPoses = std::move(detected);
    result.detection = detector.diagnostics();
    for (const Finding& detection : result.detection.warnings)
        warn(result, FindingCode::DetectionWarning, detection.message);

    explainMissingPoses(result, settings.detector.holdS);
    if (const std::optional<GyroBiasEstimate> gyro = gyroBiasFromStillPoses(samples, result.detectedPoses)) {
        result.calibration.gyroBiasDps = gyro->biasDps;
        result.fit.gyroBiasStandardErrorDps = gyro->standardErrorDps;
        result.fit.gyroSamples = gyro->samples;
        addGyroAlignment(samples, result.detectedPoses, result, settings.gyroRangeDps);
    }
    return result;
}

} // namespace accelnav::dsp
