#include "dsp/inertial/pivot_calibration.h"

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

// Unknowns: r (m), u0 (m/s²), b_a (m/s²), the tilt drift c (rad/s, two components).
constexpr int kUnknowns = 11;
using MatX = Eigen::Matrix<double, kUnknowns, kUnknowns>;
using VecX = Eigen::Matrix<double, kUnknowns, 1>;
using Mat3X = Eigen::Matrix<double, 3, kUnknowns>;
using Mat32 = Eigen::Matrix<double, 3, 2>;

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
/// start), by the midpoint rule on the bias-free rate (Solà eq. 224, zeroth order).
std::vector<Eigen::Quaterniond> integrateOrientation(const Calibrated& c)
{
    std::vector<Eigen::Quaterniond> q(c.tS.size(), Eigen::Quaterniond::Identity());
    for (std::size_t k = 1; k < q.size(); ++k) {
        const double dtS = c.tS[k] - c.tS[k - 1];
        const Vec3 meanRateRad = 0.5 * (c.gyroDps[k] + c.gyroDps[k - 1]) * kDegToRad;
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

/// The least-squares problem of the header's equation, accumulated as normal equations
/// over the smoothed samples. Unknowns: r (m), then where they are fitted u0 (the
/// gravity reading at the first rest, m/s²), b_a (m/s²) and the tilt drift c.
///
/// The tilt drift: a gyro bias left over after the rest's (its standard error) turns the
/// integrated orientation away from the true one at a steady rate, so the gravity the
/// fit predicts leans by an angle c·t about an axis of the first rest's frame; the
/// prediction's error is then Rᵀ(t)·(c t × u0), linear in c. Its component along u0
/// turns gravity about itself and is not seen, so c has two components, across u0.
struct NormalEquations {
    MatX ata = MatX::Zero();
    VecX atb = VecX::Zero();
    double btb = 0.0;
    double leverSquares = 0.0;   ///< Σ‖K‖²_F, 1/s⁴
    std::size_t rows = 0;
};

NormalEquations accumulate(const Calibrated& c, const std::vector<Eigen::Quaterniond>& q, std::size_t width,
                           const Vec3& restGravityMs2, const PivotCalibrationSettings& settings)
{
    const std::size_t n = c.tS.size();
    std::vector<Vec3> forceMs2(n);
    std::vector<Vec3> rateRad(n);
    std::vector<Mat3> centripetal(n);
    std::vector<Mat3> startToBody(n);   // C_b b0 = R(t)ᵀ: a vector of the first rest's frame in today's body frame
    std::vector<Mat32> drift(n);
    const Vec3 up = restGravityMs2.normalized();
    Mat32 across;
    across.col(0) = up.unitOrthogonal();
    across.col(1) = up.cross(across.col(0));
    const Mat3 leanOfGravity = -skew(restGravityMs2);   // c × u0 = −[u0]× c
    for (std::size_t k = 0; k < n; ++k) {
        forceMs2[k] = c.accelG[k] * kStandardGravityMs2;
        rateRad[k] = c.gyroDps[k] * kDegToRad;
        const Mat3 w = skew(rateRad[k]);
        centripetal[k] = w * w;
        startToBody[k] = q[k].toRotationMatrix().transpose();
        drift[k] = (c.tS[k] - c.tS.front()) * startToBody[k] * leanOfGravity * across;
    }
    // One moving average on every term: the equation is linear in each, so it still holds.
    const std::vector<Vec3> forceSmooth = movingAverage(forceMs2, width);
    const std::vector<Vec3> rateSmooth = movingAverage(rateRad, width);
    const std::vector<Mat3> centripetalSmooth = movingAverage(centripetal, width);
    const std::vector<Mat3> startToBodySmooth = movingAverage(startToBody, width);
    const std::vector<Mat32> driftSmooth = movingAverage(drift, width);

    NormalEquations eq;
    const std::size_t half = width / 2;
    for (std::size_t k = half + 1; k + half + 1 < n; ++k) {
        const double spanS = c.tS[k + 1] - c.tS[k - 1];
        if (!(spanS > 0.0))
            continue;
        const Vec3 accelRad = (rateSmooth[k + 1] - rateSmooth[k - 1]) / spanS;   // α of the smoothed rate
        const Mat3 lever = skew(accelRad) + centripetalSmooth[k];                // α×r + ω×(ω×r) = lever·r
        Mat3X a = Mat3X::Zero();
        Vec3 b = forceSmooth[k];
        a.block<3, 3>(0, 0) = -lever;
        if (settings.fitRestGravity)
            a.block<3, 3>(0, 3) = startToBodySmooth[k];
        else
            b -= startToBodySmooth[k] * restGravityMs2;
        if (settings.fitAccelBias)
            a.block<3, 3>(0, 6) = Mat3::Identity();
        if (settings.fitTiltDrift)
            a.block<3, 2>(0, 9) = driftSmooth[k];
        eq.ata += a.transpose() * a;
        eq.atb += a.transpose() * b;
        eq.btb += b.squaredNorm();
        eq.leverSquares += lever.squaredNorm();
        ++eq.rows;
    }
    return eq;
}

void refuse(PivotCalibrationResult& result, FindingCode code, std::string message)
{
    result.reasons.push_back({code, std::move(message), {}});
}

void solve(const NormalEquations& eq, std::size_t width, const PivotCalibrationSettings& settings,
           PivotCalibrationResult& result)
{
    // Unknowns not fitted have zero columns: pin them with a unit diagonal.
    MatX ata = eq.ata;
    int unknowns = 3;
    const std::array<std::pair<bool, int>, 3> blocks = {
        {{settings.fitRestGravity, 3}, {settings.fitAccelBias, 6}, {settings.fitTiltDrift, 9}}};
    for (const auto& [fitted, first] : blocks) {
        const int size = first == 9 ? 2 : 3;
        if (fitted)
            unknowns += size;
        else
            ata.block(first, first, size, size).setIdentity();
    }
    const Eigen::LDLT<MatX> ldlt(ata);
    const VecX x = ldlt.solve(eq.atb);
    const double rss = std::max(0.0, eq.btb - 2.0 * x.dot(eq.atb) + x.dot(eq.ata * x));
    const double observations = 3.0 * static_cast<double>(eq.rows);
    // The moving average makes the residuals of `width` neighbours one observation's worth.
    const double variance = static_cast<double>(width) * rss / std::max(1.0, observations - unknowns);
    const MatX covariance = variance * ldlt.solve(MatX::Identity());

    result.tipOffsetCm = 100.0 * x.head<3>();
    for (int i = 0; i < 3; ++i)
        result.tipOffsetSigmaMm[i] = 1000.0 * std::sqrt(std::max(0.0, covariance(i, i)));
    if (settings.fitRestGravity)
        result.restGravityG = x.segment<3>(3) / kStandardGravityMs2;
    if (settings.fitAccelBias)
        result.accelBiasG = x.segment<3>(6) / kStandardGravityMs2;
    // The lever arm whose apparent acceleration |K r|, averaged over directions of r
    // (E‖K r‖² = ‖K‖²_F/3 for a unit r) and over the samples, equals the RMS residual.
    const double meanLever = std::sqrt(eq.leverSquares / observations);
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
}

} // namespace

PivotCalibrationResult fitPivotCalibration(std::span<const Sample> raw, const Calibration& calibration,
                                           const PivotCalibrationSettings& settings)
{
    PivotCalibrationResult result;
    const bool gyro = !raw.empty() && std::all_of(raw.begin(), raw.end(), [](const Sample& s) { return s.hasGyro; });
    if (!gyro) {
        refuse(result, FindingCode::PivotNoGyro,
               "the recording has no gyroscope columns: a pivot calibration needs the angular rate");
        return result;
    }
    const double periodS = medianSamplePeriodS(raw);
    if (raw.size() < settings.minSamples || !(periodS > 0.0)) {
        refuse(result, FindingCode::PivotTooFewSamples,
               std::to_string(raw.size()) + " samples: a pivot calibration needs at least "
                   + std::to_string(settings.minSamples));
        return result;
    }
    result.sampleRateHz = 1.0 / periodS;
    Calibrated c = applyCalibration(raw, calibration);

    // The gyro bias left after the calibration's, and the gravity reading, from the first rest.
    PivotCalibrationSettings fit = settings;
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

    std::size_t moving = 0;
    for (const Vec3& w : c.gyroDps)
        moving += w.norm() > settings.restGyroDps ? 1 : 0;
    result.movingS = static_cast<double>(moving) * periodS;

    const std::vector<Eigen::Quaterniond> q = integrateOrientation(c);
    describeSweep(q, result);

    const std::size_t width = std::max<std::size_t>(3, 2 * static_cast<std::size_t>(std::lround(settings.smoothingS * result.sampleRateHz / 2.0)) + 1);
    const NormalEquations eq = accumulate(c, q, width, result.restGravityG * kStandardGravityMs2, fit);
    result.samplesUsed = eq.rows;
    if (eq.rows < settings.minSamples || result.movingS < settings.minMovingS) {
        refuse(result, FindingCode::PivotTooFewSamples,
               std::to_string(eq.rows) + " samples, " + fixedText(result.movingS, 1)
                   + " s of turning: a pivot calibration needs at least " + std::to_string(settings.minSamples)
                   + " samples and " + fixedText(settings.minMovingS, 1) + " s of turning");
    }
    solve(eq, width, fit, result);
    judge(settings, result);
    result.accepted = result.reasons.empty() && result.tipOffsetCm.allFinite();
    return result;
}

} // namespace accelnav::dsp
