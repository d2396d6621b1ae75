#include "dsp/inertial/closed_walk_calibration.h"

#include "dsp/inertial/imu_pipeline.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <string>

namespace accelnav::dsp {

namespace {

struct Walk {
    int strides = 0;
    double walkedM = 0.0;
    Vec3 endM = Vec3::Zero();
};

/// The walk through preset imu's defaults with `calibration`, but for the floor: the climb is
/// what is measured, and a floor would take it out stride by stride (docs/pipeline.md §14.7).
Walk walkWith(std::span<const Sample> samples, const Calibration& calibration)
{
    inertial::ImuPipeline::Settings settings;
    settings.footFloorSlope = 0.0;
    inertial::ImuPipeline pipeline(settings, calibration, false);
    Walk walk;
    const auto add = [&walk](const std::vector<inertial::ImuStroke>& strokes) {
        for (const inertial::ImuStroke& s : strokes) {
            ++walk.strides;
            walk.walkedM += s.stroke.displacementM.norm();
            walk.endM = s.chained.positionM;
        }
    };
    for (const Sample& s : samples)
        add(pipeline.push(s));
    add(pipeline.finish());
    return walk;
}

/// The unit axis the gyro turns about most: the principal axis of its readings.
Vec3 principalRateAxis(std::span<const Sample> samples)
{
    Vec3 mean = Vec3::Zero();
    for (const Sample& s : samples)
        mean += s.gyroDps;
    mean /= static_cast<double>(samples.size());
    Mat3 scatter = Mat3::Zero();
    for (const Sample& s : samples)
        scatter += (s.gyroDps - mean) * (s.gyroDps - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
    Vec3 axis = eigen.eigenvectors().col(2);   // eigenvalues ascend
    // A sign of its own: its largest component positive.
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    return axis(largest) < 0.0 ? Vec3(-axis) : axis;
}

Calibration turnedAbout(Calibration calibration, const Vec3& axis, double angleDeg)
{
    calibration.accelRotationDeg = calibration.accelRotationDeg.value_or(Vec3::Zero()) + angleDeg * axis;
    return calibration;
}

void refuse(ClosedWalkResult& result, FindingCode code, const std::string& message)
{
    result.accepted = false;
    result.reasons.push_back({code, message, {}});
}

} // namespace

ClosedWalkResult fitClosedWalk(std::span<const Sample> samples, const Calibration& calibration, bool hasButton,
                               const ClosedWalkSettings& settings)
{
    ClosedWalkResult result;
    const bool gyro = !samples.empty() && samples.front().hasGyro;
    if (!gyro || hasButton || calibration.tipOffsetCm) {
        refuse(result, FindingCode::ClosedWalkNotAFoot,
               !gyro      ? "the recording has no gyroscope columns"
               : hasButton ? "the recording has a button column: a pointer's strokes, not a foot's strides"
                           : "the calibration has a tip offset: a pen's, not a foot's");
        return result;
    }
    result.lateralAxisBody = principalRateAxis(samples);

    const Walk given = walkWith(samples, calibration);
    result.strides = given.strides;
    result.walkedM = given.walkedM;
    result.endBeforeM = given.endM;
    if (given.strides < settings.minStrides || given.walkedM < settings.minWalkedM) {
        refuse(result, FindingCode::ClosedWalkTooShort,
               std::to_string(given.strides) + " strides over " + fixedText(given.walkedM, 1)
                   + " m: a closed walk needs at least " + std::to_string(settings.minStrides) + " strides and "
                   + fixedText(settings.minWalkedM, 0) + " m");
        return result;
    }

    // The end height is a line in the turn (a stride's climb is the turn times its length).
    const double a = settings.trialAngleDeg;
    const double below = walkWith(samples, turnedAbout(calibration, result.lateralAxisBody, -a)).endM.z();
    const double above = walkWith(samples, turnedAbout(calibration, result.lateralAxisBody, a)).endM.z();
    const double slope = (above - below) / (2.0 * a);                   // least squares over −a, 0, +a
    const double intercept = (below + given.endM.z() + above) / 3.0;
    result.rotationDeg = slope != 0.0 ? -intercept / slope : 0.0;
    if (!std::isfinite(result.rotationDeg) || std::abs(result.rotationDeg) > settings.maxRotationDeg) {
        refuse(result, FindingCode::ClosedWalkImplausible,
               "closing the walk's " + fixedText(1000.0 * given.endM.z(), 0) + " mm of height would take "
                   + fixedText(result.rotationDeg, 2) + " deg about the lateral axis, more than the "
                   + fixedText(settings.maxRotationDeg, 1) + " deg a sensor's misalignment can be");
        return result;
    }
    const Calibration fitted = turnedAbout(calibration, result.lateralAxisBody, result.rotationDeg);
    result.accelRotationDeg = *fitted.accelRotationDeg;
    result.endAfterM = walkWith(samples, fitted).endM;
    const double closedM = std::max(settings.closingShare * std::abs(given.endM.z()), settings.closedMm / 1000.0);
    if (std::abs(result.endAfterM.z()) > closedM) {
        refuse(result, FindingCode::ClosedWalkImplausible,
               "turned by " + fixedText(result.rotationDeg, 2) + " deg the walk still ends "
                   + fixedText(1000.0 * result.endAfterM.z(), 0) + " mm from its start's height ("
                   + fixedText(1000.0 * given.endM.z(), 0) + " mm before): its climb is not a rotation of the accelerometer");
        return result;
    }
    result.accepted = true;
    return result;
}

Calibration withClosedWalkResult(Calibration calibration, const ClosedWalkResult& fit)
{
    calibration.accelRotationDeg = fit.accelRotationDeg;
    return calibration;
}

} // namespace accelnav::dsp
