#include "dsp/inertial/pivot_calibration.h"

#include "dsp/inertial/sample_clock.h"
#include "dsp/statistics.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <numbers>

namespace accelnav::dsp {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Unknowns, in this order: r (m), u0 (m/s²), b_a (m/s²), the tilt drift c (rad/s, two
// components) and its rate d (rad/s², two), the gyro scale errors s (three), the
// accelerometer-to-gyro rotation δq (rad, three) and the accelerometer's cross-axis shear m
// (three: xy, xz, yz).
constexpr int kUnknowns = 22;
constexpr int kTip = 0;
constexpr int kRestGravity = 3;
constexpr int kAccelBias = 6;
constexpr int kDrift = 9;
constexpr int kDriftRate = 11;
constexpr int kGyroScale = 13;
constexpr int kAccelRotation = 16;
constexpr int kAccelShear = 19;
using MatX = Eigen::Matrix<double, kUnknowns, kUnknowns>;
using VecX = Eigen::Matrix<double, kUnknowns, 1>;
using Mat3X = Eigen::Matrix<double, 3, kUnknowns>;
using Mat32 = Eigen::Matrix<double, 3, 2>;

/// A block of unknowns: where it starts, how many, whether this fit has it.
struct Block {
    int first;
    int size;
    bool fitted;
};

std::array<Block, 8> blocksOf(const PivotCalibrationSettings& settings)
{
    return {{{kTip, 3, true},
             {kRestGravity, 3, settings.fitRestGravity},
             {kAccelBias, 3, settings.fitAccelBias},
             {kDrift, 2, settings.fitTiltDrift},
             {kDriftRate, 2, settings.fitTiltDrift && settings.fitTiltDriftRate},
             {kGyroScale, 3, settings.fitGyroScale},
             {kAccelRotation, 3, settings.fitAccelRotation},
             {kAccelShear, 3, settings.fitAccelShear}}};
}

/// The reading's change under a symmetric cross-axis coupling m = (m_xy, m_xz, m_yz) of the
/// accelerometer's axes, (M f) with M symmetric and zero on its diagonal, as columns in m.
Mat3 shearColumns(const Vec3& f)
{
    Mat3 m;
    m << f.y(), f.z(), 0.0, f.x(), 0.0, f.z(), 0.0, f.x(), f.y();
    return m;
}

/// [v]×: v × x = [v]× x.
Mat3 skew(const Vec3& v)
{
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

/// Solà (2017) eq. 101: the quaternion of a rotation vector θ (rad), q = Exp(θ).
Eigen::Quaterniond quaternionExp(const Vec3& thetaRad)
{
    const double angle = thetaRad.norm();
    if (angle < 1e-12)
        return Eigen::Quaterniond(1.0, 0.5 * thetaRad.x(), 0.5 * thetaRad.y(), 0.5 * thetaRad.z()).normalized();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, thetaRad / angle));
}

/// The rotation vector of a unit quaternion, rad (Solà eq. 105, Log), the short way round.
Vec3 rotationVector(const Eigen::Quaterniond& q)
{
    const Eigen::Quaterniond p = q.w() < 0.0 ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
    const Eigen::AngleAxisd aa(p);
    return aa.angle() * aa.axis();
}

/// Centred moving average of `width` (odd) samples; the first and last width/2 outputs
/// are left as the inputs (they are not used by the fit).
template <typename T>
std::vector<T> movingAverage(const std::vector<T>& values, std::size_t width)
{
    const std::size_t n = values.size();
    std::vector<T> out = values;
    const std::size_t half = width / 2;
    if (width < 3 || n < width)
        return out;
    T sum = values[0] - values[0];
    for (std::size_t k = 0; k < width; ++k)
        sum += values[k];
    for (std::size_t k = half;; ++k) {
        out[k] = sum / static_cast<double>(width);
        if (k + half + 1 >= n)
            break;
        sum += values[k + half + 1] - values[k - half];
    }
    return out;
}

/// The recording with the rows a short gap lost put back, their readings on the line between
/// the rows either side: the fit's moving averages and its angular acceleration count rows, and
/// a row missing reads there as a jerk of the hand. Gaps long enough to refuse are left.
std::vector<Sample> withLostRowsRestored(std::span<const Sample> raw, double periodS, double maxGapS)
{
    std::vector<Sample> out;
    out.reserve(raw.size() + raw.size() / 16);
    for (std::size_t k = 0; k < raw.size(); ++k) {
        if (k > 0) {
            const Sample& a = raw[k - 1];
            const Sample& b = raw[k];
            const double stepS = b.tS - a.tS;
            const double periods = std::round(stepS / periodS);
            if (periods >= 2.0 && stepS <= maxGapS) {
                for (double i = 1.0; i < periods; i += 1.0) {
                    const double w = i / periods;
                    Sample between = a;
                    between.tS = a.tS + w * stepS;
                    between.accelG = (1.0 - w) * a.accelG + w * b.accelG;
                    between.gyroDps = (1.0 - w) * a.gyroDps + w * b.gyroDps;
                    out.push_back(between);
                }
            }
        }
        out.push_back(raw[k]);
    }
    return out;
}

/// The recording with the calibration applied: accelerometer in g, gyro in deg/s with
/// the calibration's bias removed.
struct Calibrated {
    std::vector<double> tS;
    std::vector<Vec3> accelG;
    std::vector<Vec3> gyroDps;
};

Calibrated applyCalibration(std::span<const Sample> raw, const Calibration& calibration)
{
    Calibrated c;
    const Vec3 gyroBias = calibration.gyroBiasDps.value_or(Vec3::Zero());
    c.tS.reserve(raw.size());
    c.accelG.reserve(raw.size());
    c.gyroDps.reserve(raw.size());
    for (const Sample& s : raw) {
        c.tS.push_back(s.tS);
        c.accelG.push_back(calibration.apply(s.accelG));
        c.gyroDps.push_back(s.gyroDps - gyroBias);
    }
    return c;
}

/// The first rest: from the start while gyro and accelerometer stay near their mean
/// over the first restProbeS. Returns its length in samples.
std::size_t firstRestLength(const Calibrated& c, double rateHz, const PivotCalibrationSettings& settings)
{
    const std::size_t n = c.tS.size();
    const std::size_t probe = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(settings.restProbeS * rateHz)), 1, n);
    Vec3 gyroRef = Vec3::Zero();
    Vec3 accelRef = Vec3::Zero();
    for (std::size_t k = 0; k < probe; ++k) {
        gyroRef += c.gyroDps[k];
        accelRef += c.accelG[k];
    }
    gyroRef /= static_cast<double>(probe);
    accelRef /= static_cast<double>(probe);
    // Judged on the moving average of the smoothing, so that the noise of single samples
    // does not end the rest.
    const std::size_t width = 2 * static_cast<std::size_t>(std::lround(settings.smoothingS * rateHz / 2.0)) + 1;
    const std::vector<Vec3> gyroSmooth = movingAverage(c.gyroDps, width);
    const std::vector<Vec3> accelSmooth = movingAverage(c.accelG, width);
    std::size_t k = 0;
    while (k < n && (gyroSmooth[k] - gyroRef).norm() < settings.restGyroDps
           && (accelSmooth[k] - accelRef).norm() < settings.restAccelG)
        ++k;
    const std::size_t guard = static_cast<std::size_t>(std::lround(settings.restGuardS * rateHz));
    return k > guard ? k - guard : 0;
}

/// Orientation of each sample relative to the first, q_b0b (body now → body at the
/// start), by the midpoint rule on the bias-free rate (Solà eq. 224, zeroth order), the
/// reading divided by 1 + the scale error.
std::vector<Eigen::Quaterniond> integrateOrientation(const Calibrated& c, const Vec3& gyroScaleError = Vec3::Zero())
{
    std::vector<Eigen::Quaterniond> q(c.tS.size(), Eigen::Quaterniond::Identity());
    const Vec3 scale = Vec3::Ones() + gyroScaleError;
    for (std::size_t k = 1; k < q.size(); ++k) {
        const double dtS = c.tS[k] - c.tS[k - 1];
        const Vec3 meanRateRad = 0.5 * (c.gyroDps[k] + c.gyroDps[k - 1]).cwiseQuotient(scale) * kDegToRad;
        q[k] = (q[k - 1] * quaternionExp(meanRateRad * dtS)).normalized();
    }
    return q;
}

/// The swept rotation: its largest angle from the start and the RMS about its principal axes.
void describeSweep(const std::vector<Eigen::Quaterniond>& q, PivotCalibrationResult& result)
{
    Vec3 sum = Vec3::Zero();
    Mat3 sumOuter = Mat3::Zero();
    double largest = 0.0;
    for (const Eigen::Quaterniond& qk : q) {
        const Vec3 phiDeg = rotationVector(qk) * kRadToDeg;
        sum += phiDeg;
        sumOuter += phiDeg * phiDeg.transpose();
        largest = std::max(largest, phiDeg.norm());
    }
    const double n = static_cast<double>(std::max<std::size_t>(q.size(), 1));
    const Vec3 mean = sum / n;
    const Mat3 scatter = sumOuter / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Mat3> eigen(scatter);
    const Vec3 lambda = eigen.eigenvalues().cwiseMax(0.0);   // ascending
    result.sweepAxesDeg = Vec3(std::sqrt(lambda[2]), std::sqrt(lambda[1]), std::sqrt(lambda[0]));
    result.sweptDeg = largest;
}

/// The corrections of one fit that the next applies to the data before integrating again.
struct Corrections {
    Vec3 gyroScaleError = Vec3::Zero();     ///< reading = (1 + s)·rate: the rate is reading / (1 + s)
    Vec3 accelRotationRad = Vec3::Zero();   ///< accelerometer reading = Exp(δq)·f: f = Exp(δq)ᵀ·reading
    Vec3 restGravityMs2 = Vec3::Zero();     ///< the guess of u0 the columns below are built on
};

/// The least-squares problem of the header's equation, accumulated as normal equations
/// over the smoothed samples (docs/pipeline.md §15.1). Unknowns: r (m), then where they
/// are fitted u0 (the gravity reading at the first rest, m/s²), b_a (m/s²) and the
/// errors of the integrated orientation R(t), each a small rotation δφ(t) of the body
/// frame that makes the predicted gravity g_b = R(t)ᵀ u0 err by g_b × δφ:
///
/// - the tilt drift: a gyro bias left over after the rest's (its standard error), and the
///   bias's drift over the recording, lean the orientation by c·t + d·t² about an axis of
///   the first rest's frame; only the two components across u0 are seen;
/// - the gyro's scale errors s: the rate read is (1 + s)·ω, so to first order
///   δφ = diag(θ(t))·s with θ(t) = ∫ω dt per body axis (Groves 2013, §4.4.2 and §14.2.1);
/// - the accelerometer's axes turned by δq from the gyro's (what an upper-triangular
///   calibration matrix cannot remove): its reading is f + δq × g_b to first order.
struct LeastSquares {
    MatX ata = MatX::Zero();
    VecX atb = VecX::Zero();
    double btb = 0.0;

    [[nodiscard]] double residualSquares(const VecX& x) const
    {
        return std::max(0.0, btb - 2.0 * x.dot(atb) + x.dot(ata * x));
    }
};

/// The normal equations of each accelerometer axis apart, so that they can be weighed by
/// the inverse of that axis's residual variance (its noise: 1–5 mg, different per axis).
struct NormalEquations {
    std::array<LeastSquares, 3> axis;
    double leverSquares = 0.0;   ///< Σ‖K‖²_F, 1/s⁴
    std::size_t rows = 0;

    [[nodiscard]] LeastSquares weighed(const Vec3& weight) const
    {
        LeastSquares sum;
        for (int i = 0; i < 3; ++i) {
            sum.ata += weight[i] * axis[i].ata;
            sum.atb += weight[i] * axis[i].atb;
            sum.btb += weight[i] * axis[i].btb;
        }
        return sum;
    }

    /// 1 / (mean squared residual) of each axis at x, scaled to a mean of 1.
    [[nodiscard]] Vec3 inverseVariances(const VecX& x) const
    {
        Vec3 inverse;
        for (int i = 0; i < 3; ++i)
            inverse[i] = 1.0 / std::max(axis[i].residualSquares(x), 1e-30);
        return 3.0 * inverse / inverse.sum();
    }
};

NormalEquations accumulate(const Calibrated& c, const std::vector<Eigen::Quaterniond>& q, std::size_t width,
                           const Corrections& corrections, const PivotCalibrationSettings& settings)
{
    const std::size_t n = c.tS.size();
    std::vector<Vec3> forceMs2(n);
    std::vector<Vec3> rateRad(n);
    std::vector<Mat3> centripetal(n);
    std::vector<Vec3> knownGravityMs2(n, Vec3::Zero());   // R(t)ᵀ u0 where u0 is not fitted
    std::vector<Mat3X> columns(n, Mat3X::Zero());
    const Vec3& restGravityMs2 = corrections.restGravityMs2;
    const Vec3 up = restGravityMs2.normalized();
    Mat32 across;
    across.col(0) = up.unitOrthogonal();
    across.col(1) = up.cross(across.col(0));
    const Mat32 leanOfGravity = -skew(restGravityMs2) * across;   // c × u0 = −[u0]× c
    const Mat3 accelToGyro = quaternionExp(corrections.accelRotationRad).toRotationMatrix().transpose();
    Vec3 angleRad = Vec3::Zero();   // θ(t) = ∫ω dt per body axis
    for (std::size_t k = 0; k < n; ++k) {
        forceMs2[k] = accelToGyro * c.accelG[k] * kStandardGravityMs2;
        rateRad[k] = c.gyroDps[k].cwiseQuotient(Vec3::Ones() + corrections.gyroScaleError) * kDegToRad;
        if (k > 0)
            angleRad += 0.5 * (rateRad[k] + rateRad[k - 1]) * (c.tS[k] - c.tS[k - 1]);
        const Mat3 w = skew(rateRad[k]);
        centripetal[k] = w * w;
        const Mat3 startToBody = q[k].toRotationMatrix().transpose();   // C_b b0 = R(t)ᵀ
        const Vec3 gravityBody = startToBody * restGravityMs2;
        const double tS = c.tS[k] - c.tS.front();
        Mat3X& a = columns[k];
        if (settings.fitRestGravity)
            a.block<3, 3>(0, kRestGravity) = startToBody;
        else
            knownGravityMs2[k] = gravityBody;
        if (settings.fitAccelBias)
            a.block<3, 3>(0, kAccelBias).setIdentity();
        if (settings.fitTiltDrift) {
            a.block<3, 2>(0, kDrift) = tS * startToBody * leanOfGravity;
            if (settings.fitTiltDriftRate)
                a.block<3, 2>(0, kDriftRate) = tS * tS * startToBody * leanOfGravity;
        }
        // The reading is corrected by the last fit's s and δq; these columns fit what is left.
        if (settings.fitGyroScale)
            a.block<3, 3>(0, kGyroScale) = -skew(gravityBody) * angleRad.asDiagonal();
        if (settings.fitAccelRotation)
            a.block<3, 3>(0, kAccelRotation) = -skew(gravityBody);
        if (settings.fitAccelShear)
            a.block<3, 3>(0, kAccelShear) = shearColumns(gravityBody);
    }
    // One moving average on every term: the equation is linear in each, so it still holds.
    const std::vector<Vec3> forceSmooth = movingAverage(forceMs2, width);
    const std::vector<Vec3> rateSmooth = movingAverage(rateRad, width);
    const std::vector<Mat3> centripetalSmooth = movingAverage(centripetal, width);
    const std::vector<Vec3> knownGravitySmooth = movingAverage(knownGravityMs2, width);
    const std::vector<Mat3X> columnsSmooth = movingAverage(columns, width);

    NormalEquations eq;
    const std::size_t half = width / 2;
    for (std::size_t k = half + 1; k + half + 1 < n; ++k) {
        const double spanS = c.tS[k + 1] - c.tS[k - 1];
        if (!(spanS > 0.0))
            continue;
        const Vec3 accelRad = (rateSmooth[k + 1] - rateSmooth[k - 1]) / spanS;   // α of the smoothed rate
        const Mat3 lever = skew(accelRad) + centripetalSmooth[k];                // α×r + ω×(ω×r) = lever·r
        Mat3X a = columnsSmooth[k];
        a.block<3, 3>(0, kTip) = -lever;
        const Vec3 b = forceSmooth[k] - knownGravitySmooth[k];
        for (int i = 0; i < 3; ++i) {
            eq.axis[i].ata += a.row(i).transpose() * a.row(i);
            eq.axis[i].atb += a.row(i).transpose() * b[i];
            eq.axis[i].btb += b[i] * b[i];
        }
        eq.leverSquares += lever.squaredNorm();
        ++eq.rows;
    }
    return eq;
}

void refuse(PivotCalibrationResult& result, FindingCode code, std::string message)
{
    result.reasons.push_back({code, std::move(message), {}});
}

/// 1/σ² of each unknown's prior (0: none; docs/pipeline.md §15.2). They keep an unknown that
/// the recording does not show (the scale of an axis it hardly turned about) at its prior
/// instead of leaving the normal equations singular, and enter the covariance.
///
/// - The gyro's scale errors and the accelerometer's rotation: the 1σ the calibration gives
///   them (calibrate's, from the turns between its poses, §3.1), not under a floor for what
///   may have changed since; without one, the spread of the parts' tolerances.
/// - b_a: the calibration's 1σ of its bias (the full model), not under a floor; a
///   calibration without one, that of a day's change; none without a calibration.
VecX priorPrecision(const PivotCalibrationSettings& settings, const Calibration& calibration)
{
    VecX precision = VecX::Zero();
    const auto set = [&](int first, const Vec3& sigma) {
        for (int i = 0; i < 3; ++i)
            if (sigma[i] > 0.0)
                precision[first + i] = 1.0 / (sigma[i] * sigma[i]);
    };
    const auto stated = [](const std::optional<Vec3>& sigma, double floor, double fallback) {
        return sigma ? sigma->cwiseMax(floor).eval() : Vec3::Constant(fallback);
    };
    if (settings.fitAccelBias && calibration.model != CalibrationModel::Identity)
        set(kAccelBias, stated(calibration.biasSigmaMg, settings.calibratedAccelBiasFloorMg, settings.accelBiasPriorMg)
                            * (1e-3 * kStandardGravityMs2));
    if (settings.fitGyroScale)
        set(kGyroScale, stated(calibration.gyroScaleErrorSigma, settings.calibratedGyroScaleFloorPercent / 100.0,
                               settings.gyroScalePriorPercent / 100.0));
    if (settings.fitAccelRotation)
        set(kAccelRotation, stated(calibration.accelRotationSigmaDeg, settings.calibratedAccelRotationFloorDeg,
                                   settings.accelRotationPriorDeg)
                                * kDegToRad);
    if (settings.fitAccelShear)
        set(kAccelShear, Vec3::Constant(settings.accelShearPriorPercent / 100.0));
    return precision;
}

/// Where the priors centre the unknowns of one fit: the scale and rotation unknowns are
/// increments on the corrections already applied, and it is their sum that has the prior.
VecX priorMeanOf(const Corrections& corrections, const Corrections& centre)
{
    VecX mean = VecX::Zero();
    mean.segment<3>(kGyroScale) = centre.gyroScaleError - corrections.gyroScaleError;
    mean.segment<3>(kAccelRotation) = centre.accelRotationRad - corrections.accelRotationRad;
    return mean;
}

/// The fit's solution and covariance (its variance from the residual).
struct Solution {
    VecX x = VecX::Zero();
    MatX covariance = MatX::Zero();
};

Solution solve(const LeastSquares& eq, std::size_t rows, std::size_t width, const PivotCalibrationSettings& settings,
               const VecX& prior, const VecX& priorMean)
{
    // Unknowns not fitted have zero columns: pin them with a unit diagonal.
    MatX ata = eq.ata;
    int unknowns = 0;
    for (const Block& block : blocksOf(settings)) {
        if (block.fitted)
            unknowns += block.size;
        else
            ata.block(block.first, block.first, block.size, block.size).setIdentity();
    }
    const double observations = 3.0 * static_cast<double>(rows);
    const auto residualSquares = [&](const VecX& x) { return eq.residualSquares(x); };
    // The moving average makes the residuals of `width` neighbours one observation's worth,
    // so the data's information is AᵀA / variance with the variance scaled by the width.
    const auto varianceOf = [&](double rss) {
        return static_cast<double>(width) * rss / std::max(1.0, observations - unknowns);
    };
    // First with the priors alone as weights (they pin what the data cannot see), which
    // gives the variance the priors are weighed against; then weighed properly.
    MatX weighted = ata;
    const VecX firstWeight = prior * (1e-6 * (eq.btb / std::max(1.0, observations)));
    weighted.diagonal() += firstWeight;
    Solution s;
    s.x = Eigen::LDLT<MatX>(weighted).solve(eq.atb + firstWeight.cwiseProduct(priorMean));
    const double variance = varianceOf(residualSquares(s.x));
    weighted = ata;
    weighted.diagonal() += variance * prior;
    const Eigen::LDLT<MatX> ldlt(weighted);
    s.x = ldlt.solve(eq.atb + variance * prior.cwiseProduct(priorMean));
    s.covariance = varianceOf(residualSquares(s.x)) * ldlt.solve(MatX::Identity());
    return s;
}

void describe(const Solution& s, const NormalEquations& eq, const PivotCalibrationSettings& settings,
              const Corrections& corrections, PivotCalibrationResult& result)
{
    result.tipOffsetCm = 100.0 * s.x.segment<3>(kTip);
    for (int i = 0; i < 3; ++i)
        result.tipOffsetSigmaMm[i] = 1000.0 * std::sqrt(std::max(0.0, s.covariance(kTip + i, kTip + i)));
    result.restGravityG = corrections.restGravityMs2 / kStandardGravityMs2;
    if (settings.fitRestGravity)
        result.restGravityG = s.x.segment<3>(kRestGravity) / kStandardGravityMs2;
    if (settings.fitAccelBias)
        result.accelBiasG = s.x.segment<3>(kAccelBias) / kStandardGravityMs2;
    // The corrections the last fit was made with, and its increments on them.
    if (settings.fitGyroScale)
        result.gyroScaleError = (Vec3::Ones() + corrections.gyroScaleError)
                                    .cwiseProduct(Vec3::Ones() + s.x.segment<3>(kGyroScale))
            - Vec3::Ones();
    if (settings.fitAccelRotation)
        result.accelRotationDeg = (corrections.accelRotationRad + s.x.segment<3>(kAccelRotation)) * kRadToDeg;
    for (int i = 0; i < 3; ++i) {
        result.gyroScaleErrorSigma[i] = std::sqrt(std::max(0.0, s.covariance(kGyroScale + i, kGyroScale + i)));
        result.accelRotationSigmaDeg[i] = kRadToDeg * std::sqrt(std::max(0.0, s.covariance(kAccelRotation + i, kAccelRotation + i)));
    }
    // The lever arm whose apparent acceleration |K r|, averaged over directions of r
    // (E‖K r‖² = ‖K‖²_F/3 for a unit r) and over the samples, equals the RMS residual.
    const double observations = 3.0 * static_cast<double>(eq.rows);
    const double meanLever = std::sqrt(eq.leverSquares / std::max(1.0, observations));
    const double rss = eq.weighed(Vec3::Ones()).residualSquares(s.x);
    const double rmsResidual = std::sqrt(rss / static_cast<double>(std::max<std::size_t>(eq.rows, 1)));
    result.residualMm = meanLever > 0.0 ? 1000.0 * rmsResidual / meanLever : 0.0;
}

void judge(const PivotCalibrationSettings& settings, PivotCalibrationResult& result)
{
    const double ratio = result.sweepAxesDeg[0] > 0.0 ? result.sweepAxesDeg[1] / result.sweepAxesDeg[0] : 0.0;
    if (ratio < settings.minAxisRatio)
        refuse(result, FindingCode::PivotSingleAxis,
               "the pointer turned about one axis only (RMS " + fixedText(result.sweepAxesDeg[0], 1) + "° about the first, "
                   + fixedText(result.sweepAxesDeg[1], 1) + "° about the second; the second must reach "
                   + fixedText(100.0 * settings.minAxisRatio, 0)
                   + " % of the first): the tip's offset along that axis cannot be seen");
    if (result.sweptDeg < settings.minSweepDeg)
        refuse(result, FindingCode::PivotSweepTooSmall,
               "the pointer turned by " + fixedText(result.sweptDeg, 1) + "° at most, less than "
                   + fixedText(settings.minSweepDeg, 0) + "°");
    // Only of a recording that is not refused: a refusal says more.
    if (result.reasons.empty() && result.tipOffsetSigmaMm.norm() > settings.warnTipSigmaMm)
        result.warnings.push_back({FindingCode::PivotSweepTooSmall,
                                   "the sweep gives the tip to " + fixedText(result.tipOffsetSigmaMm.norm(), 1)
                                       + " mm RMS (1σ of each axis " + fixedText(result.tipOffsetSigmaMm.x(), 1) + ", "
                                       + fixedText(result.tipOffsetSigmaMm.y(), 1) + ", "
                                       + fixedText(result.tipOffsetSigmaMm.z(), 1)
                                       + " mm): turn it wider (±20–30°) or faster (0.5–1 Hz) for a tip within "
                                       + fixedText(settings.warnTipSigmaMm, 0) + " mm",
                                   {}});
}

} // namespace

PivotCalibrationResult fitPivotCalibration(std::span<const Sample> recording, const Calibration& calibration,
                                           const PivotCalibrationSettings& settings)
{
    PivotCalibrationResult result;
    const bool gyro = !recording.empty()
        && std::all_of(recording.begin(), recording.end(), [](const Sample& s) { return s.hasGyro; });
    if (!gyro) {
        refuse(result, FindingCode::PivotNoGyro,
               "the recording has no gyroscope columns: a pivot calibration needs the angular rate");
        return result;
    }
    // The angular acceleration comes from neighbouring rows: a jittered stamp, or a row counted
    // twice, would read as a jerk of the hand (docs/pipeline.md §14.1).
    const std::vector<Sample> onClock = inertial::onSampleClock(recording, inertial::RepeatedRows::Drop);
    const std::span<const Sample> raw = onClock;
    const double periodS = medianSamplePeriodS(raw);
    if (raw.size() < settings.minSamples || !(periodS > 0.0)) {
        refuse(result, FindingCode::PivotTooFewSamples,
               std::to_string(raw.size()) + " samples: a pivot calibration needs at least "
                   + std::to_string(settings.minSamples));
        return result;
    }
    result.sampleRateHz = 1.0 / periodS;
    // The orientation is integrated from sample to sample: across a hole in the recording the
    // turn is not known, and the fit would take the wrong orientation for the right one.
    const double gapS = std::max(settings.maxGapPeriods * periodS, settings.maxGapS);
    for (std::size_t k = 1; k < raw.size(); ++k) {
        const double stepS = raw[k].tS - raw[k - 1].tS;
        if (stepS > gapS) {
            refuse(result, FindingCode::TimeGap,
                   "the time stamps jump by " + fixedText(stepS, 3) + " s at " + fixedText(raw[k - 1].tS, 3)
                       + " s: the turn across the gap is unknown; record the sweep again without it");
            return result;
        }
    }
    Calibrated c = applyCalibration(withLostRowsRestored(raw, periodS, gapS), calibration);

    // The gyro bias left after the calibration's, and the gravity reading, from the first rest.
    PivotCalibrationSettings fit = settings;
    // The full model's matrix takes out the accelerometer's cross-axis coupling; a six-position
    // calibration leaves it, and read against gravity it tilts the lever arm. (Without any
    // calibration the scale errors are left too, and a coupling fitted then takes the bias's
    // place: the recording is taken as it is.)
    fit.fitAccelShear = settings.fitAccelShear && calibration.model == CalibrationModel::SixPosition;
    const std::size_t rest = firstRestLength(c, result.sampleRateHz, settings);
    result.restS = static_cast<double>(rest) * periodS;
    result.gyroBiasDps = calibration.gyroBiasDps.value_or(Vec3::Zero());
    if (result.restS >= settings.minRestS) {
        Vec3 restGyro = Vec3::Zero();
        Vec3 restAccel = Vec3::Zero();
        for (std::size_t k = 0; k < rest; ++k) {
            restGyro += c.gyroDps[k];
            restAccel += c.accelG[k];
        }
        restGyro /= static_cast<double>(rest);
        result.restGravityG = restAccel / static_cast<double>(rest);
        for (Vec3& w : c.gyroDps)
            w -= restGyro;
        result.gyroBiasDps += restGyro;
    } else {
        // Only the direction of this guess is used (across it the drift is fitted).
        const std::size_t probe = std::min(c.accelG.size(), static_cast<std::size_t>(std::lround(settings.restProbeS * result.sampleRateHz)) + 1);
        result.restGravityG = Vec3::Zero();
        for (std::size_t k = 0; k < probe; ++k)
            result.restGravityG += c.accelG[k] / static_cast<double>(probe);
        fit.fitRestGravity = true;
        result.warnings.push_back({FindingCode::PivotTooFewSamples,
                                   "no rest of " + fixedText(settings.minRestS, 1)
                                       + " s at the start: the gyro bias is the calibration's and the tilt is fitted",
                                   {}});
    }

    // The lever arm is read against gravity: a cross-axis coupling the calibration leaves (the
    // six-position model has none) tilts it by up to a few mm (the wizard's thirty devices:
    // median 3 mm with six-position, 0.8 mm with the full model). Fitted (fitAccelShear) it
    // costs less, not nothing (held-out six-position devices: 1.4 mm median, 4 mm at worst).
    if (calibration.model != CalibrationModel::Full)
        result.warnings.push_back({FindingCode::PivotPartialCalibration,
                                   std::string("the accelerometer's calibration is ")
                                       + (calibration.model == CalibrationModel::Identity ? "none" : "the six-position model")
                                       + ", which leaves its cross-axis coupling: the tip may be off by a few mm; "
                                         "calibrate with the full model (tilted poses too) for a tip within 2 mm",
                                   {}});

    std::size_t moving = 0;
    for (const Vec3& w : c.gyroDps)
        moving += w.norm() > settings.restGyroDps ? 1 : 0;
    result.movingS = static_cast<double>(moving) * periodS;

    const std::vector<Eigen::Quaterniond> q = integrateOrientation(c);
    describeSweep(q, result);

    const std::size_t width = std::max<std::size_t>(3, 2 * static_cast<std::size_t>(std::lround(settings.smoothingS * result.sampleRateHz / 2.0)) + 1);
    const VecX prior = priorPrecision(fit, calibration);
    // The fit starts from the calibration's gyro scale and accelerometer rotation, and its
    // priors are centred there.
    Corrections centre;
    centre.gyroScaleError = calibration.gyroScaleError.value_or(Vec3::Zero());
    centre.accelRotationRad = calibration.accelRotationDeg.value_or(Vec3::Zero()) * kDegToRad;
    Corrections corrections = centre;
    corrections.restGravityMs2 = result.restGravityG * kStandardGravityMs2;
    // Gauss–Newton on the orientation's errors: each fit's scale and rotation are applied to
    // the readings, the orientation integrated again, and what is left fitted anew.
    std::vector<Eigen::Quaterniond> corrected = integrateOrientation(c, corrections.gyroScaleError);
    NormalEquations eq;
    Solution solution;
    Vec3 axisWeight = Vec3::Ones();
    const int iterations = (fit.fitGyroScale || fit.fitAccelRotation) ? std::max(1, settings.iterations) : 1;
    for (int iteration = 0; iteration < iterations; ++iteration) {
        if (iteration > 0)
            corrected = integrateOrientation(c, corrections.gyroScaleError);
        eq = accumulate(c, corrected, width, corrections, fit);
        const VecX priorMean = priorMeanOf(corrections, centre);
        solution = solve(eq.weighed(axisWeight), eq.rows, width, fit, prior, priorMean);
        if (settings.weighAxes) {
            axisWeight = eq.inverseVariances(solution.x);
            solution = solve(eq.weighed(axisWeight), eq.rows, width, fit, prior, priorMean);
        }
        const bool last = iteration + 1 == iterations;
        if (!last) {
            if (fit.fitGyroScale)
                corrections.gyroScaleError = (Vec3::Ones() + corrections.gyroScaleError)
                                                 .cwiseProduct(Vec3::Ones() + solution.x.segment<3>(kGyroScale))
                    - Vec3::Ones();
            if (fit.fitAccelRotation)
                corrections.accelRotationRad += solution.x.segment<3>(kAccelRotation);
            if (fit.fitRestGravity)
                corrections.restGravityMs2 = solution.x.segment<3>(kRestGravity);
        }
    }
    result.samplesUsed = eq.rows;
    if (eq.rows < settings.minSamples || result.movingS < settings.minMovingS) {
        refuse(result, FindingCode::PivotTooFewSamples,
               std::to_string(eq.rows) + " samples, " + fixedText(result.movingS, 1)
                   + " s of turning: a pivot calibration needs at least " + std::to_string(settings.minSamples)
                   + " samples and " + fixedText(settings.minMovingS, 1) + " s of turning");
    }
    describe(solution, eq, fit, corrections, result);
    judge(settings, result);
    result.accepted = result.reasons.empty() && result.tipOffsetCm.allFinite();
    return result;
}

Calibration withPivotResult(Calibration calibration, const PivotCalibrationResult& fit)
{
    calibration.tipOffsetCm = fit.tipOffsetCm;
    calibration.pivotResidualMm = fit.residualMm;
    calibration.gyroScaleError = fit.gyroScaleError;
    calibration.gyroScaleErrorSigma = fit.gyroScaleErrorSigma;
    calibration.accelRotationDeg = fit.accelRotationDeg;
    calibration.accelRotationSigmaDeg = fit.accelRotationSigmaDeg;
    return calibration;
}

} // namespace accelnav::dsp
