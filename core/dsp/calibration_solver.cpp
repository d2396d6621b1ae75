#include "dsp/calibration_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace accelnav::dsp::detail {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

/// Parameters of the full model: bias (3) and the upper triangle of M (6).
using FullParameters = Eigen::Matrix<double, 9, 1>;
using FullJacobian = Eigen::Matrix<double, Eigen::Dynamic, 9>;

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


/// The full model's readings in units where |reading| ≈ g, so that bias and matrix
/// entries are of like size.
std::vector<Vec3> normalisedReadings(const std::vector<CalibrationPose>& poses, double unit)
{
    std::vector<Vec3> readings;
    readings.reserve(poses.size());
    for (const CalibrationPose& pose : poses)
        readings.push_back(pose.meanRawG / unit);
    return readings;
}

FullParameters startingPoint(const std::vector<Vec3>& readings, double unit, const Calibration* sixPosition,
                             double gravityG)
{
    Vec3 bias = Vec3::Zero();
    Mat3 m = Mat3::Identity();
    if (sixPosition != nullptr && sixPosition->scale.minCoeff() > 0.0) {
        bias = sixPosition->biasG / unit;
        m = Mat3(sixPosition->scale.cwiseInverse().asDiagonal()) * unit;
    } else if (!ellipsoidStart(readings, gravityG, bias, m)) {
        bias = Vec3::Zero();
        m = Mat3::Identity();
    }
    return parametersOf(bias, m);
}

/// Noise of one residual, mg: what is left over the redundant poses, and never less than
/// the poses' own standard errors or the accuracy a pose mean can have.
double residualNoiseMg(const std::vector<CalibrationPose>& poses, const Eigen::VectorXd& r,
                       const FullSolverSettings& settings)
{
    const std::size_t n = poses.size();
    double poseErrorSquares = 0.0;
    for (const CalibrationPose& pose : poses) {
        const double se = pose.sampleCount > 0 ? pose.stdMg / std::sqrt(static_cast<double>(pose.sampleCount)) : 0.0;
        poseErrorSquares += se * se;
    }
    double sigmaMg = std::max(settings.poseMeanAccuracyMg, std::sqrt(poseErrorSquares / static_cast<double>(n)));
    if (n > 9)
        sigmaMg = std::max(sigmaMg, 1000.0 * r.norm() / std::sqrt(static_cast<double>(n - 9)) / settings.gravityG);
    return sigmaMg;
}

/// The fitted bias and matrix back in raw units, each row of M signed to a positive diagonal.
void setModel(const FullParameters& parameters, double unit, FullModelSolution& out)
{
    Vec3 bias = parameters.head<3>();
    Mat3 m = matrixOf(parameters);
    for (int row = 0; row < 3; ++row) {
        if (m(row, row) < 0.0)
            m.row(row) *= -1.0;
    }
    out.biasRaw = bias * unit;
    out.matrix = m / unit;
}

} // namespace

double safeAsinDeg(double x)
{
    return std::asin(std::clamp(x, -1.0, 1.0)) * kRadToDeg;
}

FullModelSolution solveFullModel(const std::vector<CalibrationPose>& poses, double unit,
                                 const Calibration* sixPosition, const FullSolverSettings& settings)
{
    const std::vector<Vec3> readings = normalisedReadings(poses, unit);
    const LevenbergMarquardtOutcome outcome =
        levenbergMarquardt(readings, startingPoint(readings, unit, sixPosition, settings.gravityG), settings.gravityG,
                           settings.maxIterations);
    FullModelSolution out;
    out.iterations = outcome.iterations;
    out.converged = outcome.converged;

    Eigen::VectorXd r;
    FullJacobian jacobian;
    fullResiduals(readings, outcome.parameters, settings.gravityG, r, jacobian);
    out.reciprocalCondition = reciprocalCondition(jacobian);
    const double sigmaMg = residualNoiseMg(poses, r, settings);
    const FullUncertainty uncertainty =
        fullUncertainty(jacobian, outcome.parameters, sigmaMg / 1000.0 * settings.gravityG, settings.gravityG);
    out.predictedMagnitudeErrorMg = 1000.0 * uncertainty.worstMagnitude;
    out.predictedBiasErrorMg = 1000.0 * uncertainty.bias / settings.gravityG;
    setModel(outcome.parameters, unit, out);
    return out;
}

void setSensitivityAndMisalignment(Calibration& out)
{
    // Per-axis sensitivity in raw units per g: the norm of row i of M⁻¹ (raw − b = M⁻¹·f),
    // the sensor axis's response to a unit of gravity from any direction.
    const Mat3 sensor = out.matrix.inverse();
    out.scale = sensor.rowwise().norm();
    // Same angles as the six-position model (eqs. 2.7–2.8), in the fitted frame whose z
    // is the sensor's z axis: θz is therefore 0 by construction.
    const Mat3 directions = out.scale.cwiseInverse().asDiagonal() * sensor;
    out.misalignmentDeg = Vec3(safeAsinDeg(directions(0, 2)), safeAsinDeg(directions(1, 2)), safeAsinDeg(directions(2, 0)));
}

} // namespace accelnav::dsp::detail
