#include "dsp/calibration_verdict.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

namespace detail {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

} // namespace

void refuse(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label)
{
    result.verdict.reasons.push_back({issue, std::move(message), std::move(label)});
}

void warn(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label)
{
    result.verdict.warnings.push_back({issue, std::move(message), std::move(label)});
}

/// Angle between a reading and the line of an axis (sign ignored, so an inverted axis
/// is reported as inverted rather than as far from its orientation), deg.
double angleToAxisLineDeg(const Vec3& reading, int axis)
{
    const double norm = reading.norm();
    if (norm <= 0.0)
        return 90.0;
    return std::acos(std::clamp(std::abs(reading[axis]) / norm, 0.0, 1.0)) * kRadToDeg;
}

/// The refusals that stop a fit before it starts: no pose, a gravity or raw unit that is
/// not positive, a pose that is not a number.
bool inputAccepted(const std::vector<CalibrationPose>& poses, const CalibrationFitSettings& settings,
                   CalibrationFitResult& result)
{
    if (poses.empty()) {
        refuse(result, FindingCode::NoPoses, "no still pose to calibrate from");
        return false;
    }
    if (!(settings.gravityG > 0.0) || !(settings.rawPerG > 0.0)) {
        refuse(result, FindingCode::ImplausibleScale, "gravity and nominal raw units per g must be positive");
        return false;
    }
    for (const CalibrationPose& pose : poses) {
        if (!pose.meanRawG.allFinite() || !std::isfinite(pose.stdMg)) {
            refuse(result, FindingCode::InvalidPose, "pose " + pose.label + " has a reading that is not a number",
                   pose.label);
            return false;
        }
    }
    return true;
}

void checkStillness(const std::vector<CalibrationPose>& poses, double maxStdMg, CalibrationFitResult& result)
{
    for (const CalibrationPose& pose : poses) {
        if (pose.stdMg > maxStdMg) {
            refuse(result, FindingCode::PoseNotStill,
                   "pose " + pose.label + " was not still: standard deviation " + fixedText(pose.stdMg, 1) + " mg > "
                       + fixedText(maxStdMg, 1) + " mg",
                   pose.label);
        }
    }
}

/// Axis poses far from their axis: the six-position model takes their readings as ±g.
/// The angle is that of the calibrated reading, so a bias does not pass for a tilt.
void warnFarFromAxis(const std::vector<CalibrationPose>& poses, const Calibration& calibration, double warnDeg,
                     CalibrationFitResult& result)
{
    for (const CalibrationPose& pose : poses) {
        Vec3 axisVector;
        if (!axisFromLabel(pose.label, axisVector))
            continue;
        Eigen::Index axis = 0;
        axisVector.cwiseAbs().maxCoeff(&axis);
        const double angleDeg = angleToAxisLineDeg(calibration.apply(pose.meanRawG), static_cast<int>(axis));
        if (angleDeg > warnDeg) {
            warn(result, FindingCode::PoseFarFromAxis,
                 "pose " + pose.label + " is " + fixedText(angleDeg, 1) + "° from its axis (limit " + fixedText(warnDeg, 1) + "°)",
                 pose.label);
        }
    }
}

/// Full model: refuses a fit that the poses cannot determine or that did not converge.
bool fullModelDetermined(const Calibration& model, const CalibrationFitSettings& settings, CalibrationFitResult& result)
{
    bool determined = true;
    if (result.fit.reciprocalCondition < settings.minReciprocalCondition) {
        refuse(result, FindingCode::PoorlyConditioned,
               "the poses' orientations cannot determine the full model (reciprocal condition "
                   + fixedText(result.fit.reciprocalCondition, 6) + " < " + fixedText(settings.minReciprocalCondition, 6)
                   + "): spread the poses over all directions");
        determined = false;
    }
    if (determined && result.fit.predictedMagnitudeErrorMg > settings.maxPredictedErrorMg) {
        refuse(result, FindingCode::PoorlyConditioned,
               "the poses leave some directions undetermined: |corrected| there is only known to ±"
                   + fixedText(result.fit.predictedMagnitudeErrorMg, 2) + " mg (1σ, limit "
                   + fixedText(settings.maxPredictedErrorMg, 2) + " mg); add poses in the directions not yet held");
        determined = false;
    }
    if (!result.fit.converged || !model.matrix.allFinite() || !model.biasG.allFinite()) {
        refuse(result, FindingCode::DidNotConverge,
               "the full-model fit did not converge in " + std::to_string(result.fit.iterations) + " iterations");
        determined = false;
    }
    return determined;
}

/// Full model: warns when barely more poses than parameters leave the residual little to say.
void warnLowRedundancy(std::size_t n, const CalibrationFitSettings& settings, CalibrationFitResult& result)
{
    if (n < static_cast<std::size_t>(settings.minFullPoses + settings.redundantPosesWanted)) {
        warn(result, FindingCode::LowRedundancy,
             std::to_string(n) + " poses for 9 parameters: the residual says little about the fit; "
                 + std::to_string(settings.minFullPoses + settings.redundantPosesWanted) + " or more poses are better");
    }
}

/// Inverted axes: a negative six-position scale, or an axis pose whose corrected reading
/// points away from its labelled axis (the full model fixes its row signs by a positive
/// diagonal, so only the labels can tell).
void checkInversion(const std::vector<CalibrationPose>& poses, const Calibration& calibration,
                    const Calibration* sixPosition, CalibrationFitResult& result)
{
    std::array<bool, 3> inverted{};
    std::array<std::string, 3> evidence;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        const double scale = sixPosition != nullptr ? sixPosition->scale[static_cast<Eigen::Index>(axis)] : 0.0;
        if (scale < 0.0) {
            inverted[axis] = true;
            const std::string name = kAxisNames[axis];
            evidence[axis] = "the " + name + "+ pose reads below the " + name + "- pose (six-position scale "
                + fixedText(scale, 4) + ")";
        }
    }
    for (const CalibrationPose& pose : poses) {
        Vec3 axisVector;
        if (!axisFromLabel(pose.label, axisVector))
            continue;
        const Vec3 corrected = calibration.apply(pose.meanRawG);
        Eigen::Index axis = 0;
        axisVector.cwiseAbs().maxCoeff(&axis);
        const auto index = static_cast<std::size_t>(axis);
        if (corrected[axis] * axisVector[axis] < 0.0 && !inverted[index]) {
            inverted[index] = true;
            evidence[index] = "the pose labelled " + pose.label + " reads " + fixedText(corrected[axis], 3) + " g on "
                + kAxisNames[index] + " after calibration";
        }
    }
    for (std::size_t axis = 0; axis < 3; ++axis) {
        if (!inverted[axis])
            continue;
        const std::string name = kAxisNames[axis];
        refuse(result, FindingCode::AxisInverted,
               name + " axis is inverted: " + evidence[axis] + "; check the axis wiring or the pose labels", name + "+");
    }
}

void checkScales(const Calibration& calibration, const CalibrationFitSettings& settings, CalibrationFitResult& result)
{
    for (int axis = 0; axis < 3; ++axis) {
        const double gPerG = calibration.scale[axis] / settings.rawPerG;
        if (gPerG < 0.0)
            continue;  // reported as inverted
        if (gPerG < settings.minScale || gPerG > settings.maxScale) {
            refuse(result, FindingCode::ImplausibleScale,
                   std::string(kAxisNames[static_cast<std::size_t>(axis)]) + " scale " + fixedText(gPerG, 4)
                       + " g/g is outside the plausible " + fixedText(settings.minScale, 2) + "–"
                       + fixedText(settings.maxScale, 2) + " g/g (nominal " + fixedText(settings.rawPerG, 4) + " raw/g)");
        }
    }
}

void fillResiduals(const CalibrationFitSettings& settings, CalibrationFitResult& result)
{
    Calibration& calibration = result.calibration;
    double sumSquares = 0.0;
    double worst = 0.0;
    const CalibrationPose* worstPose = nullptr;
    for (CalibrationPose& pose : calibration.poses) {
        pose.residualMg = poseResidualMg(calibration, pose.meanRawG, settings.gravityG);
        sumSquares += pose.residualMg * pose.residualMg;
        if (std::abs(pose.residualMg) >= worst) {
            worst = std::abs(pose.residualMg);
            worstPose = &pose;
        }
    }
    calibration.residualMg = calibration.poses.empty()
        ? 0.0
        : std::sqrt(sumSquares / static_cast<double>(calibration.poses.size()));
    result.fit.maxAbsResidualMg = worst;
    if (calibration.residualMg > settings.maxResidualRmsMg) {
        refuse(result, FindingCode::ResidualTooLarge,
               "RMS residual " + fixedText(calibration.residualMg, 2) + " mg exceeds " + fixedText(settings.maxResidualRmsMg, 2)
                   + " mg: |corrected| is not 1 g in every pose");
    }
    if (worstPose != nullptr && worst > settings.maxPoseResidualMg) {
        refuse(result, FindingCode::ResidualTooLarge,
               "pose " + worstPose->label + " residual " + fixedText(worstPose->residualMg, 2) + " mg exceeds "
                   + fixedText(settings.maxPoseResidualMg, 2) + " mg",
               worstPose->label);
    }
}

/// Says why a direction is missing when it was held, but not long enough.
void explainMissingPoses(CalibrationFitResult& result, double holdS)
{
    for (Finding& finding : result.verdict.reasons) {
        if (finding.code != FindingCode::MissingPose)
            continue;
        double longestS = 0.0;
        for (const StillPoseDetector::ShortWindow& w : result.detection.shortWindows) {
            if (w.nearestAxis == finding.subject)
                longestS = std::max(longestS, w.durationS);
        }
        finding.message += longestS > 0.0
            ? "; the longest still stretch with " + finding.subject + " up lasted " + fixedText(longestS, 2)
                + " s, the hold time is " + fixedText(holdS, 2) + " s (moved while held?)"
            : "; no still stretch with " + finding.subject + " up was found";
    }
}

} // namespace detail

} // namespace accelnav::dsp
