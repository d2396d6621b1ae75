#include "dsp/inertial/error_state_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>

namespace accelnav::dsp::inertial {

namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

[[nodiscard]] Eigen::Matrix3d rotationAboutZ(double angleRad)
{
    return Eigen::AngleAxisd(angleRad, Vec3::UnitZ()).toRotationMatrix();
}

} // namespace

Mat3 skew(const Vec3& v)
{
    Mat3 m;
    m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
    return m;
}

ErrorStateFilter::ErrorStateFilter() : ErrorStateFilter(Settings{}) {}

ErrorStateFilter::ErrorStateFilter(const Settings& settings) : m_settings(settings) {}

void ErrorStateFilter::reset(const NavigationState& initial, const ImuReading& firstReading)
{
    using namespace error_index;
    m_state = initial;
    m_last = firstReading;
    m_lastAccelNavMs2 = navigationAcceleration(m_state, m_last, m_settings.gravityMs2);
    m_covariance.setZero();
    const double tilt = m_settings.initialTiltSigmaDeg * kRadPerDeg;
    m_covariance.diagonal().segment<3>(kVelocity).setConstant(std::pow(m_settings.zeroVelocitySigmaMps, 2));
    m_covariance(kAttitude, kAttitude) = tilt * tilt;
    m_covariance(kAttitude + 1, kAttitude + 1) = tilt * tilt;
    m_covariance.diagonal().segment<3>(kAccelBias).setConstant(std::pow(m_settings.initialAccelBiasSigmaMs2, 2));
    m_covariance.diagonal().segment<3>(kGyroBias).setConstant(std::pow(m_settings.initialGyroBiasSigmaDps * kRadPerDeg, 2));
    m_strokeStartCross.setZero();
    m_trackingStroke = false;
    m_strokeStartTipCovariance.setZero();
}

const ErrorStateFilter::Step& ErrorStateFilter::predict(const ImuReading& current)
{
    using namespace error_index;
    m_step.strapdown = propagate(m_state, m_lastAccelNavMs2, m_last, current, m_settings.gravityMs2);
    m_lastAccelNavMs2 = m_step.strapdown.accelNavMs2;
    m_last = current;

    // Solà eq. 270 with the angle error in the navigation frame, first order in dt:
    // Φ = I + B, B's only blocks B_pv = I dt, B_vθ = −[f_n]× dt, B_va = −C dt, B_θg = −C dt.
    const double dt = m_step.strapdown.dtS;
    Transition& b = m_step.transition;
    b.dt = dt;
    b.velocityFromAttitude = -skew(m_step.strapdown.specificForceNavMs2) * dt;
    b.fromBias = -m_state.qBodyToNav.toRotationMatrix() * dt;
    b.propagate(m_covariance);
    m_covariance.diagonal().segment<3>(kVelocity).array() += std::pow(m_settings.accelNoiseMs2PerRtHz, 2) * dt;
    m_covariance.diagonal().segment<3>(kAttitude).array() += std::pow(m_settings.gyroNoiseDpsPerRtHz * kRadPerDeg, 2) * dt;
    m_covariance.diagonal().segment<3>(kAccelBias).array() += std::pow(m_settings.accelBiasWalkMs2PerRtS, 2) * dt;
    m_covariance.diagonal().segment<3>(kGyroBias).array() += std::pow(m_settings.gyroBiasWalkDpsPerRtS * kRadPerDeg, 2) * dt;
    if (m_trackingStroke)
        m_strokeStartCross = b.timesRows(m_strokeStartCross);
    return m_step;
}

void ErrorStateFilter::BlockMeasurement::add(int index, const Mat3& b)
{
    at[static_cast<std::size_t>(count)] = index;
    block[static_cast<std::size_t>(count)] = b;
    ++count;
}

template <int Cols>
Eigen::Matrix<double, 3, Cols> ErrorStateFilter::BlockMeasurement::times(const Eigen::Matrix<double, kErrorStates, Cols>& x) const
{
    Eigen::Matrix<double, 3, Cols> y = Eigen::Matrix<double, 3, Cols>::Zero();
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
        y += block[k].lazyProduct(x.template middleRows<3>(at[k]));
    return y;
}

template <int Rows>
Eigen::Matrix<double, Rows, 3> ErrorStateFilter::BlockMeasurement::transposedTimes(const Eigen::Matrix<double, Rows, kErrorStates>& x) const
{
    Eigen::Matrix<double, Rows, 3> y = Eigen::Matrix<double, Rows, 3>::Zero();
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
        y += x.template middleCols<3>(at[k]).lazyProduct(block[k].transpose());
    return y;
}

void ErrorStateFilter::BlockMeasurement::dropRow(int row)
{
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k)
        block[k].row(row).setZero();
}

ErrorVector ErrorStateFilter::update(const BlockMeasurement& h, const Vec3& innovation, const Vec3& sigma)
{
    const Mat3 variance = sigma.cwiseProduct(sigma).asDiagonal();
    const Eigen::Matrix<double, 3, kErrorStates> hp = h.times(m_covariance);
    const Mat3 s = h.transposedTimes(hp) + variance;
    // S = H P Hᵀ + R is 3 × 3 and far from singular (a dropped row is R's alone): its
    // closed-form inverse is exact enough and several times cheaper than a factorisation
    // solved for 15 columns.
    const Eigen::Matrix<double, kErrorStates, 3> gain = (s.inverse() * hp).transpose();
    const ErrorVector correction = gain * innovation;
    // Joseph form: stays symmetric and positive under round-off over hours of rests. Factored,
    // (I − K H) P (I − K H)ᵀ + K R Kᵀ = A − (A Hᵀ − K R) Kᵀ with A = P − K (H P), so that no
    // 15 × 15 product but one is formed.
    const ErrorCovariance a = m_covariance - gain.lazyProduct(hp);
    const Eigen::Matrix<double, kErrorStates, 3> aHtMinusKr = h.transposedTimes(a) - gain * variance;
    const ErrorCovariance joseph = a - aHtMinusKr.lazyProduct(gain.transpose());
    m_covariance = 0.5 * (joseph + joseph.transpose());
    if (m_trackingStroke)
        m_strokeStartCross -= gain.lazyProduct(h.times(m_strokeStartCross));
    inject(correction);
    return correction;
}

ErrorVector ErrorStateFilter::zeroVelocityUpdate(const Vec3& tipOffsetBodyM, int samples, double sigmaScale,
                                                  const RestVertical& vertical)
{
    using namespace error_index;
    const Mat3 bodyToNav = m_state.qBodyToNav.toRotationMatrix();
    const Vec3 leverVelocity = bodyToNav * correctedRateRadps().cross(tipOffsetBodyM);
    BlockMeasurement h;
    h.add(kVelocity, Mat3::Identity());
    h.add(kAttitude, -skew(leverVelocity));
    h.add(kGyroBias, bodyToNav * skew(tipOffsetBodyM));
    Vec3 innovation = -(m_state.velocityMps + leverVelocity);
    const double restSigma = sigmaScale * m_settings.zeroVelocitySigmaMps / std::sqrt(std::max(1, samples));
    Vec3 sigma = Vec3::Constant(restSigma);
    if (!vertical.measured) {
        h.dropRow(2);
        innovation.z() = 0.0;
    } else {
        innovation.z() += vertical.velocityMps;
        sigma.z() = std::hypot(restSigma, vertical.extraSigmaMps);
    }
    return update(h, innovation, sigma);
}

ErrorVector ErrorStateFilter::zeroRateUpdate(int samples)
{
    BlockMeasurement h;
    h.add(error_index::kGyroBias, Mat3::Identity());
    return update(h, correctedRateRadps(),
                  Vec3::Constant(m_settings.zeroRateSigmaDps * kRadPerDeg / std::sqrt(std::max(1, samples))));
}

ErrorVector ErrorStateFilter::heightUpdate(const Vec3& tipOffsetBodyM, double heightM, double sigmaM)
{
    // The tip's z row of δp_tip = δp − [C r]× δθ; the x and y rows say nothing.
    using namespace error_index;
    BlockMeasurement h;
    h.add(kPosition, Mat3::Identity());
    h.add(kAttitude, -skew(m_state.qBodyToNav * tipOffsetBodyM));
    h.dropRow(0);
    h.dropRow(1);
    const Vec3 innovation(0.0, 0.0, heightM - tipPositionM(tipOffsetBodyM).z());
    return update(h, innovation, Vec3::Constant(sigmaM));
}

void ErrorStateFilter::inject(const ErrorVector& correction)
{
    using namespace error_index;
    m_state.positionM += correction.segment<3>(kPosition);
    m_state.velocityMps += correction.segment<3>(kVelocity);
    m_state.qBodyToNav = (quaternionFromRotationVector(correction.segment<3>(kAttitude)) * m_state.qBodyToNav).normalized();
    m_state.accelBiasMs2 += correction.segment<3>(kAccelBias);
    m_state.gyroBiasRadps += correction.segment<3>(kGyroBias);
    m_lastAccelNavMs2 = navigationAcceleration(m_state, m_last, m_settings.gravityMs2);
}

void ErrorStateFilter::setReferenceHere(const Vec3& tipOffsetBodyM)
{
    using namespace error_index;
    const Mat3 turn = rotationAboutZ(-headingDeg(m_state.qBodyToNav) * kRadPerDeg);
    const Vec3 tip = tipPositionM(tipOffsetBodyM);
    m_state.positionM = turn * (m_state.positionM - tip);
    m_state.velocityMps = turn * m_state.velocityMps;
    m_state.qBodyToNav = (Quat(turn) * m_state.qBodyToNav).normalized();
    ErrorCovariance t = ErrorCovariance::Identity();
    t.block<3, 3>(kPosition, kPosition) = turn;
    t.block<3, 3>(kVelocity, kVelocity) = turn;
    t.block<3, 3>(kAttitude, kAttitude) = turn;
    m_covariance = t * m_covariance * t.transpose();
    // The tip's position and the heading define the new frame: they are exact there.
    for (int i : {kPosition, kPosition + 1, kPosition + 2, kAttitude + 2}) {
        m_covariance.row(i).setZero();
        m_covariance.col(i).setZero();
    }
    m_lastAccelNavMs2 = navigationAcceleration(m_state, m_last, m_settings.gravityMs2);
    markStrokeStart(tipOffsetBodyM);
}

void ErrorStateFilter::markStrokeStart(const Vec3& tipOffsetBodyM)
{
    const TipJacobian j = tipPositionJacobian(tipOffsetBodyM);
    m_trackingStroke = true;
    m_strokeStartCross = m_covariance.lazyProduct(j.transpose());
    m_strokeStartTipCovariance = j.lazyProduct(m_strokeStartCross);
    m_strokeStartTipOffset = tipOffsetBodyM;
}

Vec3 ErrorStateFilter::tipPositionM(const Vec3& tipOffsetBodyM) const
{
    return m_state.positionM + m_state.qBodyToNav * tipOffsetBodyM;
}

Vec3 ErrorStateFilter::tipVelocityMps(const Vec3& tipOffsetBodyM) const
{
    return m_state.velocityMps + m_state.qBodyToNav * correctedRateRadps().cross(tipOffsetBodyM);
}

ErrorStateFilter::TipJacobian ErrorStateFilter::tipPositionJacobian(const Vec3& tipOffsetBodyM) const
{
    // δp_tip = δp + δθ × (C r) = δp − [C r]× δθ.
    TipJacobian j = TipJacobian::Zero();
    j.block<3, 3>(0, error_index::kPosition) = Mat3::Identity();
    j.block<3, 3>(0, error_index::kAttitude) = -skew(m_state.qBodyToNav * tipOffsetBodyM);
    return j;
}

Mat3 ErrorStateFilter::tipPositionCovariance(const Vec3& tipOffsetBodyM) const
{
    const TipJacobian j = tipPositionJacobian(tipOffsetBodyM);
    return j * m_covariance * j.transpose();
}

Mat3 ErrorStateFilter::tipDisplacementCovariance(const Vec3& tipOffsetBodyM) const
{
    const TipJacobian j = tipPositionJacobian(tipOffsetBodyM);
    const Mat3 cross = j * m_strokeStartCross;
    Mat3 c = j * m_covariance * j.transpose() - cross - cross.transpose() + m_strokeStartTipCovariance;
    return 0.5 * (c + c.transpose());
}

} // namespace accelnav::dsp::inertial
