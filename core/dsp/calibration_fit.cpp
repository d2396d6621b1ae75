#include "dsp/calibration_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::array<const char*, 6> kAxisLabels = {"x+", "x-", "y+", "y-", "z+", "z-"};
constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

/// Parameters of the full model: bias (3) and the upper triangle of M (6).
using FullParameters = Eigen::Matrix<double, 9, 1>;
using FullJacobian = Eigen::Matrix<double, Eigen::Dynamic, 9>;

void refuse(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label = {})
{
    result.verdict.reasons.push_back({issue, std::move(message), std::move(label)});
}

void warn(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label = {})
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

double safeAsinDeg(double x)
{
    return std::asin(std::clamp(x, -1.0, 1.0)) * kRadToDeg;
}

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

// --- full model: corrected = M·(raw − b), M upper triangular --------------------------
//
// A correction matrix is defined only up to a rotation of the corrected frame (|Q·M·v|
// = |M·v| for any rotation Q), and any M = Q·U with U upper triangular (QR). So the fit
// has 9 parameters: 3 bias and the 6 of an upper-triangular M. That choice keeps the
// sensor's z axis — the pointer's shaft (seed §2.2.4) — as the corrected z axis, with the
// sensor's y axis in the corrected y–z plane. The sign of each row of M is equally free
// (a reflection), and is fixed by a positive diagonal.

constexpr std::array<std::array<int, 2>, 6> kUpperEntries = {{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};

Mat3 matrixOf(const FullParameters& p)
{
    Mat3 m = Mat3::Zero();
    for (std::size_t k = 0; k < kUpperEntries.size(); ++k)
        m(kUpperEntries[k][0], kUpperEntries[k][1]) = p[static_cast<Eigen::Index>(3 + k)];
    return m;
}

FullParameters parametersOf(const Vec3& bias, const Mat3& m)
{
    FullParameters p;
    p.head<3>() = bias;
    for (std::size_t k = 0; k < kUpperEntries.size(); ++k)
        p[static_cast<Eigen::Index>(3 + k)] = m(kUpperEntries[k][0], kUpperEntries[k][1]);
    return p;
}

/// Residuals |M(u − b)| − g and their Jacobian over the parameters.
void fullResiduals(const std::vector<Vec3>& readings, const FullParameters& p, double gravity, Eigen::VectorXd& r,
                   FullJacobian& jacobian)
{
    const Vec3 bias = p.head<3>();
    const Mat3 m = matrixOf(p);
    const auto n = static_cast<Eigen::Index>(readings.size());
    r.resize(n);
    jacobian.resize(n, 9);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3 v = readings[static_cast<std::size_t>(i)] - bias;
        const Vec3 c = m * v;
        const double norm = c.norm();
        r[i] = norm - gravity;
        const Vec3 e = norm > 0.0 ? Vec3(c / norm) : Vec3(Vec3::Zero());
        const Eigen::RowVector3d dBias = -(e.transpose() * m);
        jacobian.block<1, 3>(i, 0) = dBias;
        for (std::size_t k = 0; k < kUpperEntries.size(); ++k)
            jacobian(i, static_cast<Eigen::Index>(3 + k)) = e[kUpperEntries[k][0]] * v[kUpperEntries[k][1]];
    }
}

/// Algebraic ellipsoid fit, a starting point when the six axis poses are not there:
/// uᵀAu + 2lᵀu = 1 is linear in A and l; then (u − b)ᵀ Q (u − b) = 1 with b = −A⁻¹l.
bool ellipsoidStart(const std::vector<Vec3>& readings, double gravity, Vec3& bias, Mat3& m)
{
    const auto n = static_cast<Eigen::Index>(readings.size());
    Eigen::MatrixXd design(n, 9);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Vec3& u = readings[static_cast<std::size_t>(i)];
        design.row(i) << u.x() * u.x(), u.y() * u.y(), u.z() * u.z(), 2.0 * u.x() * u.y(), 2.0 * u.x() * u.z(),
            2.0 * u.y() * u.z(), 2.0 * u.x(), 2.0 * u.y(), 2.0 * u.z();
    }
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
    const Eigen::VectorXd q = design.colPivHouseholderQr().solve(ones);
    Mat3 a;
    a << q[0], q[3], q[4], q[3], q[1], q[5], q[4], q[5], q[2];
    const Vec3 linear(q[6], q[7], q[8]);
    const Eigen::FullPivLU<Mat3> lu(a);
    if (!lu.isInvertible())
        return false;
    bias = -lu.solve(linear);
    const double level = 1.0 + bias.dot(a * bias);
    if (!(level > 0.0))
        return false;
    const Mat3 shape = a / level;
    const Eigen::LLT<Mat3> llt(shape);
    if (llt.info() != Eigen::Success)
        return false;
    m = gravity * Mat3(llt.matrixU());
    return m.allFinite() && bias.allFinite();
}

struct LevenbergMarquardtOutcome {
    FullParameters parameters;
    int iterations = 0;
    bool converged = false;
};

LevenbergMarquardtOutcome levenbergMarquardt(const std::vector<Vec3>& readings, FullParameters p, double gravity,
                                             int maxIterations)
{
    Eigen::VectorXd r;
    FullJacobian jacobian;
    fullResiduals(readings, p, gravity, r, jacobian);
    double cost = r.squaredNorm();
    double lambda = 1e-3;
    LevenbergMarquardtOutcome outcome;
    const double tinyCost = 1e-24 * gravity * gravity * static_cast<double>(readings.size());
    for (int iteration = 0; iteration < maxIterations; ++iteration) {
        outcome.iterations = iteration + 1;
        if (cost <= tinyCost) {
            outcome.converged = true;
            break;
        }
        const Eigen::Matrix<double, 9, 9> normal = jacobian.transpose() * jacobian;
        const FullParameters gradient = jacobian.transpose() * r;
        bool stepped = false;
        bool smallStep = false;
        while (lambda < 1e16) {
            Eigen::Matrix<double, 9, 9> damped = normal;
            damped.diagonal() += lambda * normal.diagonal().cwiseMax(1e-12);
            const FullParameters step = damped.ldlt().solve(-gradient);
            const FullParameters trial = p + step;
            Eigen::VectorXd trialResiduals;
            FullJacobian trialJacobian;
            fullResiduals(readings, trial, gravity, trialResiduals, trialJacobian);
            const double trialCost = trialResiduals.squaredNorm();
            if (std::isfinite(trialCost) && trialCost < cost) {
                smallStep = step.norm() <= 1e-12 * (p.norm() + 1e-12) || cost - trialCost <= 1e-15 * cost;
                p = trial;
                r = trialResiduals;
                jacobian = trialJacobian;
                cost = trialCost;
                lambda = std::max(lambda / 3.0, 1e-12);
                stepped = true;
                break;
            }
            lambda *= 4.0;
        }
        if (!stepped || smallStep) {
            // No step lowers the cost any more: a minimum, as long as the gradient vanishes.
            outcome.converged = gradient.norm() <= 1e-8 * (jacobian.norm() * (r.norm() + gravity)) || smallStep;
            break;
        }
    }
    outcome.parameters = p;
    return outcome;
}

/// σmin/σmax of the Jacobian with unit-norm columns: near 0 when the poses cannot
/// separate some combination of the parameters (e.g. all poses near one orientation).
double reciprocalCondition(const FullJacobian& jacobian)
{
    FullJacobian scaled = jacobian;
    for (Eigen::Index k = 0; k < scaled.cols(); ++k) {
        const double norm = scaled.col(k).norm();
        if (norm > 0.0)
            scaled.col(k) /= norm;
    }
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled);
    const Eigen::VectorXd& sigma = svd.singularValues();
    if (sigma.size() < 9 || sigma[0] <= 0.0)
        return 0.0;
    return sigma[sigma.size() - 1] / sigma[0];
}

/// Predicted 1σ error of |corrected| over all directions of gravity, relative to g, and
/// of the bias, from the fit's covariance σ²(JᵀJ)⁻¹: what the poses' orientations let the
/// model know, where the residual only says how well it fits the poses themselves.
struct FullUncertainty {
    double worstMagnitude = 0.0;   ///< relative to g
    Vec3 bias = Vec3::Zero();      ///< normalised units (≈ g)
};

FullUncertainty fullUncertainty(const FullJacobian& jacobian, const FullParameters& p, double sigma, double gravity)
{
    FullUncertainty out;
    const Eigen::Matrix<double, 9, 9> normal = jacobian.transpose() * jacobian;
    const Eigen::Matrix<double, 9, 9> covariance =
        sigma * sigma * Eigen::Matrix<double, 9, 9>(normal.completeOrthogonalDecomposition().pseudoInverse());
    out.bias = covariance.diagonal().head<3>().cwiseMax(0.0).cwiseSqrt();
    const Mat3 m = matrixOf(p);
    const Mat3 inverse = m.inverse();
    // Directions spread evenly over the sphere (a Fibonacci lattice).
    constexpr int kDirections = 400;
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < kDirections; ++k) {
        const double z = 1.0 - 2.0 * (static_cast<double>(k) + 0.5) / kDirections;
        const double radius = std::sqrt(1.0 - z * z);
        const Vec3 d(radius * std::cos(golden * k), radius * std::sin(golden * k), z);
        const Vec3 v = inverse * (gravity * d);
        FullParameters gradient;
        gradient.head<3>() = -(d.transpose() * m).transpose();
        for (std::size_t e = 0; e < kUpperEntries.size(); ++e)
            gradient[static_cast<Eigen::Index>(3 + e)] = d[kUpperEntries[e][0]] * v[kUpperEntries[e][1]];
        const double variance = gradient.dot(covariance * gradient);
        out.worstMagnitude = std::max(out.worstMagnitude, std::sqrt(std::max(variance, 0.0)) / gravity);
    }
    return out;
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
    const double unit = meanNorm / settings.gravityG;
    std::vector<Vec3> readings;
    readings.reserve(n);
    for (const CalibrationPose& pose : poses)
        readings.push_back(pose.meanRawG / unit);

    Vec3 bias = Vec3::Zero();
    Mat3 m = Mat3::Identity();
    if (sixPosition != nullptr && sixPosition->scale.minCoeff() > 0.0) {
        bias = sixPosition->biasG / unit;
        m = Mat3(sixPosition->scale.cwiseInverse().asDiagonal()) * unit;
    } else if (!ellipsoidStart(readings, settings.gravityG, bias, m)) {
        bias = Vec3::Zero();
        m = Mat3::Identity();
    }
    const LevenbergMarquardtOutcome outcome =
        levenbergMarquardt(readings, parametersOf(bias, m), settings.gravityG, settings.maxIterations);
    result.fit.iterations = outcome.iterations;
    result.fit.converged = outcome.converged;

    Eigen::VectorXd r;
    FullJacobian jacobian;
    fullResiduals(readings, outcome.parameters, settings.gravityG, r, jacobian);
    result.fit.reciprocalCondition = reciprocalCondition(jacobian);

    // Noise of one residual: what is left over the redundant poses, and never less than
    // the poses' own standard errors or the accuracy a pose mean can have.
    double poseErrorSquares = 0.0;
    for (const CalibrationPose& pose : poses) {
        const double se = pose.sampleCount > 0 ? pose.stdMg / std::sqrt(static_cast<double>(pose.sampleCount)) : 0.0;
        poseErrorSquares += se * se;
    }
    double sigmaMg = std::max(settings.poseMeanAccuracyMg, std::sqrt(poseErrorSquares / static_cast<double>(n)));
    if (n > 9)
        sigmaMg = std::max(sigmaMg, 1000.0 * r.norm() / std::sqrt(static_cast<double>(n - 9)) / settings.gravityG);
    const FullUncertainty uncertainty =
        fullUncertainty(jacobian, outcome.parameters, sigmaMg / 1000.0 * settings.gravityG, settings.gravityG);
    result.fit.predictedMagnitudeErrorMg = 1000.0 * uncertainty.worstMagnitude;
    result.fit.predictedBiasErrorMg = 1000.0 * uncertainty.bias / settings.gravityG;

    bias = outcome.parameters.head<3>();
    m = matrixOf(outcome.parameters);
    for (int row = 0; row < 3; ++row) {
        if (m(row, row) < 0.0)
            m.row(row) *= -1.0;
    }
    out.biasG = bias * unit;
    out.matrix = m / unit;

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
    if (!outcome.converged || !out.matrix.allFinite() || !out.biasG.allFinite()) {
        refuse(result, FindingCode::DidNotConverge,
               "the full-model fit did not converge in " + std::to_string(outcome.iterations) + " iterations");
        determined = false;
    }
    if (!determined)
        return false;

    // Per-axis sensitivity in raw units per g: the norm of row i of M⁻¹ (raw − b = M⁻¹·f),
    // the sensor axis's response to a unit of gravity from any direction.
    const Mat3 sensor = out.matrix.inverse();
    out.scale = sensor.rowwise().norm();
    // Same angles as the six-position model (eqs. 2.7–2.8), in the fitted frame whose z
    // is the sensor's z axis: θz is therefore 0 by construction.
    const Mat3 directions = out.scale.cwiseInverse().asDiagonal() * sensor;
    out.misalignmentDeg = Vec3(safeAsinDeg(directions(0, 2)), safeAsinDeg(directions(1, 2)), safeAsinDeg(directions(2, 0)));

    if (n < static_cast<std::size_t>(settings.minFullPoses + settings.redundantPosesWanted)) {
        warn(result, FindingCode::LowRedundancy,
             std::to_string(n) + " poses for 9 parameters: the residual says little about the fit; "
                 + std::to_string(settings.minFullPoses + settings.redundantPosesWanted) + " or more poses are better");
    }
    return true;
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
        Vec3 sum = Vec3::Zero();
        for (const Sample& s : samples)
            sum += s.accelG;
        const double n = static_cast<double>(samples.size());
        still.meanRaw = sum / n;
        Vec3 sumSquares = Vec3::Zero();
        for (const Sample& s : samples) {
            const Vec3 d = s.accelG - still.meanRaw;
            sumSquares += d.cwiseProduct(d);
        }
        still.stdRaw = n > 1.0 ? Vec3((sumSquares / (n - 1.0)).cwiseSqrt()) : Vec3(Vec3::Zero());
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

    if (poses.empty()) {
        refuse(result, FindingCode::NoPoses, "no still pose to calibrate from");
        return result;
    }
    if (!(settings.gravityG > 0.0) || !(settings.rawPerG > 0.0)) {
        refuse(result, FindingCode::ImplausibleScale, "gravity and nominal raw units per g must be positive");
        return result;
    }
    for (const CalibrationPose& pose : poses) {
        if (!pose.meanRawG.allFinite() || !std::isfinite(pose.stdMg)) {
            refuse(result, FindingCode::InvalidPose, "pose " + pose.label + " has a reading that is not a number",
                   pose.label);
            return result;
        }
    }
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

    // Say why a direction is missing when it was held, but not long enough.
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
                + " s, the hold time is " + fixedText(settings.detector.holdS, 2) + " s (moved while held?)"
            : "; no still stretch with " + finding.subject + " up was found";
    }
    return result;
}

} // namespace accelnav::dsp
