#include "dsp/inertial/gyro_alignment.h"

#include "dsp/inertial/strapdown.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::dsp::inertial {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Unknowns: the gyro's scale errors s (three), then the accelerometer's rotation δq (rad, three).
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr int kScale = 0;
constexpr int kRotation = 3;

/// A still pose's means: the calibrated gravity direction over the first and over the last
/// edgeS of its window (a hand-held pose wobbles, so the whole window's mean is not where the
/// turns begin and end), and the gyro's reading over the whole window (its bias).
struct PoseMeans {
    Vec3 upAtStart = Vec3::Zero();
    Vec3 upAtEnd = Vec3::Zero();
    Vec3 gyroDps = Vec3::Zero();
    double centreS = 0.0;
};

Vec3 meanDirection(std::span<const Sample> raw, std::size_t begin, std::size_t end, const Calibration& calibration)
{
    Vec3 force = Vec3::Zero();
    for (std::size_t k = begin; k < end; ++k)
        force += calibration.apply(raw[k].accelG);
    return force.normalized();
}

PoseMeans meansOf(std::span<const Sample> raw, const StillPose& pose, const Calibration& calibration, double edgeS)
{
    PoseMeans m;
    const std::size_t begin = pose.range.begin;
    const std::size_t end = std::min(pose.range.end, raw.size());
    for (std::size_t k = begin; k < end; ++k)
        m.gyroDps += raw[k].gyroDps;
    m.gyroDps /= static_cast<double>(std::max<std::size_t>(end - begin, 1));
    std::size_t startEdge = begin + 1;
    while (startEdge < end && raw[startEdge].tS - raw[begin].tS < edgeS)
        ++startEdge;
    std::size_t endEdge = end - 1;
    while (endEdge > begin && raw[end - 1].tS - raw[endEdge - 1].tS < edgeS)
        --endEdge;
    m.upAtStart = meanDirection(raw, begin, startEdge, calibration);
    m.upAtEnd = meanDirection(raw, endEdge, end, calibration);
    m.centreS = 0.5 * (raw[begin].tS + raw[end - 1].tS);
    return m;
}

/// The turn from the end of one still pose to the start of the next: gravity at both, and the
/// bias-free rate of every step between them.
struct Turn {
    Vec3 upFrom = Vec3::Zero();
    Vec3 upTo = Vec3::Zero();
    std::vector<double> stepS;
    std::vector<Vec3> stepRateDps;

    /// R (body at the end → body at the start), the rate read divided by 1 + s.
    [[nodiscard]] Mat3 rotation(const Vec3& scaleError) const
    {
        const Vec3 scale = Vec3::Ones() + scaleError;
        Quat q = Quat::Identity();
        for (std::size_t k = 0; k < stepS.size(); ++k)
            q = q * quaternionFromRotationVector(stepRateDps[k].cwiseQuotient(scale) * (kDegToRad * stepS[k]));
        return q.normalized().toRotationMatrix();
    }
};

/// Why a turn between two poses cannot be used.
enum class TurnProblem { None, GapOrOverlap, Clipped };

/// The turn between poses a and b (a earlier), or the problem (a hole in the time stamps or
/// windows that overlap, a reading at the gyro's range).
std::optional<Turn> turnBetween(std::span<const Sample> raw, const StillPose& a, const StillPose& b, const PoseMeans& ma,
                                const PoseMeans& mb, const GyroAlignmentSettings& settings, TurnProblem& problem)
{
    problem = TurnProblem::GapOrOverlap;
    if (a.range.end == 0 || b.range.begin < a.range.end || b.range.begin >= raw.size())
        return std::nullopt;
    Turn turn;
    turn.upFrom = ma.upAtEnd;
    turn.upTo = mb.upAtStart;
    const double spanS = mb.centreS - ma.centreS;
    // The bias is each pose's own mean, drawn straight between the two.
    const auto biasAt = [&](double tS) {
        const double w = spanS > 0.0 ? std::clamp((tS - ma.centreS) / spanS, 0.0, 1.0) : 0.0;
        return ((1.0 - w) * ma.gyroDps + w * mb.gyroDps).eval();
    };
    for (std::size_t k = a.range.end; k <= b.range.begin; ++k) {
        const double stepS = raw[k].tS - raw[k - 1].tS;
        if (stepS > settings.maxGapS)
            return std::nullopt;
        if (settings.gyroRangeDps > 0.0 && raw[k].gyroDps.cwiseAbs().maxCoeff() >= 0.99 * settings.gyroRangeDps) {
            problem = TurnProblem::Clipped;
            return std::nullopt;
        }
        if (!(stepS > 0.0))
            continue;   // a repeated time stamp turns nothing
        turn.stepS.push_back(stepS);
        turn.stepRateDps.push_back(0.5 * (raw[k].gyroDps + raw[k - 1].gyroDps) - biasAt(raw[k].tS - 0.5 * stepS));
    }
    problem = TurnProblem::None;
    return turn;
}

/// The gravity mismatch of every turn, three components each, at unknowns x.
Eigen::VectorXd residuals(const std::vector<Turn>& turns, const Vec6& x)
{
    const Mat3 gyroFromAccel = quaternionFromRotationVector(x.segment<3>(kRotation)).toRotationMatrix().transpose();
    Eigen::VectorXd e(3 * static_cast<Eigen::Index>(turns.size()));
    for (std::size_t i = 0; i < turns.size(); ++i) {
        const Turn& t = turns[i];
        const Vec3 from = gyroFromAccel * t.upFrom;
        const Vec3 to = gyroFromAccel * t.upTo;
        e.segment<3>(3 * static_cast<Eigen::Index>(i)) = from - t.rotation(x.segment<3>(kScale)) * to;
    }
    return e;
}

Eigen::Matrix<double, Eigen::Dynamic, 6> jacobian(const std::vector<Turn>& turns, const Vec6& x)
{
    constexpr double kStep = 1e-6;
    Eigen::Matrix<double, Eigen::Dynamic, 6> j(3 * static_cast<Eigen::Index>(turns.size()), 6);
    for (int c = 0; c < 6; ++c) {
        Vec6 plus = x;
        Vec6 minus = x;
        plus[c] += kStep;
        minus[c] -= kStep;
        j.col(c) = (residuals(turns, plus) - residuals(turns, minus)) / (2.0 * kStep);
    }
    return j;
}

double rmsAngleDeg(const Eigen::VectorXd& e, std::size_t turns)
{
    // |u_i − R u_j| is the angle between two unit vectors, for small angles.
    return kRadToDeg * std::sqrt(e.squaredNorm() / static_cast<double>(std::max<std::size_t>(turns, 1)));
}

/// The unknowns and their covariance: Gauss–Newton from zero with the priors.
struct Fit {
    Vec6 x = Vec6::Zero();
    Mat6 covariance = Mat6::Zero();
};

Fit solve(const std::vector<Turn>& turns, const GyroAlignmentSettings& settings)
{
    Vec6 prior;
    prior.segment<3>(kScale).setConstant(1.0 / std::pow(settings.gyroScalePriorPercent / 100.0, 2));
    prior.segment<3>(kRotation).setConstant(1.0 / std::pow(settings.accelRotationPriorDeg * kDegToRad, 2));
    const double dof = std::max(1.0, 2.0 * static_cast<double>(turns.size()) - 6.0);
    const double floorVariance = std::pow(settings.minMeasurementSigmaDeg * kDegToRad, 2);
    Fit fit;
    double variance = std::max(floorVariance, std::pow(rmsAngleDeg(residuals(turns, fit.x), turns.size()) * kDegToRad, 2));
    for (int iteration = 0; iteration < settings.iterations; ++iteration) {
        const Eigen::VectorXd e = residuals(turns, fit.x);
        const Eigen::Matrix<double, Eigen::Dynamic, 6> j = jacobian(turns, fit.x);
        Mat6 information = j.transpose() * j / variance;
        information.diagonal() += prior;
        const Vec6 gradient = j.transpose() * e / variance + prior.cwiseProduct(fit.x);
        fit.x -= Eigen::LDLT<Mat6>(information).solve(gradient);
        variance = std::max(floorVariance, residuals(turns, fit.x).squaredNorm() / dof);
    }
    const Eigen::Matrix<double, Eigen::Dynamic, 6> j = jacobian(turns, fit.x);
    Mat6 information = j.transpose() * j / variance;
    information.diagonal() += prior;
    fit.covariance = Eigen::LDLT<Mat6>(information).solve(Mat6::Identity());
    return fit;
}

/// The turn whose mismatch at x is out of all proportion to the others', if there is one.
std::optional<std::size_t> outlier(const std::vector<Turn>& turns, const Vec6& x, const GyroAlignmentSettings& settings)
{
    const Eigen::VectorXd e = residuals(turns, x);
    const auto n = static_cast<Eigen::Index>(turns.size());
    Eigen::Index worst = 0;
    for (Eigen::Index i = 1; i < n; ++i)
        if (e.segment<3>(3 * i).squaredNorm() > e.segment<3>(3 * worst).squaredNorm())
            worst = i;
    const double worstDeg = kRadToDeg * e.segment<3>(3 * worst).norm();
    const double othersSquares = e.squaredNorm() - e.segment<3>(3 * worst).squaredNorm();
    const double othersRmsDeg = kRadToDeg * std::sqrt(othersSquares / static_cast<double>(std::max<Eigen::Index>(n - 1, 1)));
    if (worstDeg > settings.outlierFloorDeg && worstDeg > settings.outlierFactor * othersRmsDeg)
        return static_cast<std::size_t>(worst);
    return std::nullopt;
}

} // namespace

std::optional<GyroAlignment> gyroAlignmentFromStillPoses(std::span<const Sample> raw, const std::vector<StillPose>& poses,
                                                         const Calibration& calibration,
                                                         const GyroAlignmentSettings& settings)
{
    if (raw.empty() || !std::all_of(raw.begin(), raw.end(), [](const Sample& s) { return s.hasGyro; }))
        return std::nullopt;
    std::vector<StillPose> ordered;
    for (const StillPose& pose : poses)
        if (!pose.range.empty() && pose.range.end <= raw.size())
            ordered.push_back(pose);
    std::sort(ordered.begin(), ordered.end(),
              [](const StillPose& a, const StillPose& b) { return a.range.begin < b.range.begin; });

    GyroAlignment out;
    std::vector<Turn> turns;
    std::vector<double> turnAnglesDeg;
    for (std::size_t i = 0; i + 1 < ordered.size(); ++i) {
        const PoseMeans a = meansOf(raw, ordered[i], calibration, settings.edgeS);
        const PoseMeans b = meansOf(raw, ordered[i + 1], calibration, settings.edgeS);
        TurnProblem problem = TurnProblem::None;
        std::optional<Turn> turn = turnBetween(raw, ordered[i], ordered[i + 1], a, b, settings, problem);
        out.clippedTurns += problem == TurnProblem::Clipped ? 1 : 0;
        if (!turn)
            continue;
        turnAnglesDeg.push_back(Eigen::AngleAxisd(turn->rotation(Vec3::Zero())).angle() * kRadToDeg);
        turns.push_back(std::move(*turn));
    }
    const auto informative = [&] {
        return static_cast<std::size_t>(std::count_if(turnAnglesDeg.begin(), turnAnglesDeg.end(),
                                                      [&](double a) { return a >= settings.minTurnDeg; }));
    };
    const auto tooFew = [&] {
        out.outcome = GyroAlignment::Outcome::TooFewTurns;
        out.turns = turns.size();
        out.informativeTurns = informative();
        return out;
    };
    if (informative() < settings.minTurns)
        return tooFew();
    out.residualBeforeDeg = rmsAngleDeg(residuals(turns, Vec6::Zero()), turns.size());
    Fit fit = solve(turns, settings);
    // One turn at a time, while enough are left to fit.
    while (turns.size() > settings.minTurns) {
        const std::optional<std::size_t> worst = outlier(turns, fit.x, settings);
        if (!worst)
            break;
        turns.erase(turns.begin() + static_cast<std::ptrdiff_t>(*worst));
        turnAnglesDeg.erase(turnAnglesDeg.begin() + static_cast<std::ptrdiff_t>(*worst));
        ++out.outlierTurns;
        if (informative() < settings.minTurns)
            return tooFew();
        fit = solve(turns, settings);
    }
    out.turns = turns.size();
    out.informativeTurns = informative();
    const Vec6 sigma = fit.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
    out.gyroScaleError = fit.x.segment<3>(kScale);
    out.gyroScaleErrorSigma = sigma.segment<3>(kScale);
    out.accelRotationDeg = fit.x.segment<3>(kRotation) * kRadToDeg;
    out.accelRotationSigmaDeg = sigma.segment<3>(kRotation) * kRadToDeg;
    out.residualDeg = rmsAngleDeg(residuals(turns, fit.x), turns.size());
    if (out.residualDeg > settings.maxResidualDeg)
        out.outcome = GyroAlignment::Outcome::TurnsDisagree;
    return out;
}

} // namespace accelnav::dsp::inertial
