#pragma once

// The error-state Kalman filter of a 6-axis pointer (docs/pipeline.md §14.3; Solà 2017,
// "Quaternion kinematics for the error-state Kalman filter", §6–7, with the angle error in
// the navigation frame; Groves 2013 §14.2 for the zero-velocity and zero-rate updates).
//
// Error state δx = [δp, δv, δθ, δa_b, δω_b] (15): the nominal NavigationState carries the
// motion, the filter only its errors. Zero-velocity updates hold the TIP still through the
// lever arm, so a pointer turned about its still tip is at rest.

#include "dsp/inertial/strapdown.h"

#include <Eigen/Core>

#include <array>

namespace accelnav::dsp::inertial {

inline constexpr int kErrorStates = 15;
using ErrorVector = Eigen::Matrix<double, kErrorStates, 1>;
using ErrorCovariance = Eigen::Matrix<double, kErrorStates, kErrorStates>;

/// Where each part of the error state starts.
namespace error_index {
inline constexpr int kPosition = 0;
inline constexpr int kVelocity = 3;
inline constexpr int kAttitude = 6;
inline constexpr int kAccelBias = 9;
inline constexpr int kGyroBias = 12;
} // namespace error_index

/// The transition Φ = I + B of one step (docs/pipeline.md §14.3): B's only blocks are
/// B_pv = I dt, B_vθ = −[f_n]× dt, B_va = B_θg = −C dt, so Φ X and Φᵀ x are a few 3 × 3 products.
struct Transition {
    double dt = 0.0;
    Mat3 velocityFromAttitude = Mat3::Zero();   ///< B_vθ
    Mat3 fromBias = Mat3::Zero();               ///< B_va = B_θg

    /// Φ X for X with kErrorStates rows.
    template <int Cols>
    [[nodiscard]] Eigen::Matrix<double, kErrorStates, Cols> timesRows(const Eigen::Matrix<double, kErrorStates, Cols>& x) const
    {
        using namespace error_index;
        Eigen::Matrix<double, kErrorStates, Cols> y = x;
        // lazyProduct: these small fixed-size products run unrolled, not through the general GEMM.
        y.template middleRows<3>(kPosition) += dt * x.template middleRows<3>(kVelocity);
        y.template middleRows<3>(kVelocity) += velocityFromAttitude.lazyProduct(x.template middleRows<3>(kAttitude))
            + fromBias.lazyProduct(x.template middleRows<3>(kAccelBias));
        y.template middleRows<3>(kAttitude) += fromBias.lazyProduct(x.template middleRows<3>(kGyroBias));
        return y;
    }

    /// P ← Φ P Φᵀ for a symmetric P, as P + R + Rᵀ + R Bᵀ with R = B P: R has three block
    /// rows (B's), and R Bᵀ lives in the 9 × 9 corner of position, velocity and attitude.
    void propagate(Eigen::Matrix<double, kErrorStates, kErrorStates>& p) const
    {
        using namespace error_index;
        Eigen::Matrix<double, 9, kErrorStates> r;
        r.middleRows<3>(kPosition) = dt * p.middleRows<3>(kVelocity);
        r.middleRows<3>(kVelocity) = velocityFromAttitude.lazyProduct(p.middleRows<3>(kAttitude))
            + fromBias.lazyProduct(p.middleRows<3>(kAccelBias));
        r.middleRows<3>(kAttitude) = fromBias.lazyProduct(p.middleRows<3>(kGyroBias));
        Eigen::Matrix<double, 9, 9> rbt;
        rbt.middleCols<3>(kPosition) = dt * r.middleCols<3>(kVelocity);
        rbt.middleCols<3>(kVelocity) = r.middleCols<3>(kAttitude).lazyProduct(velocityFromAttitude.transpose())
            + r.middleCols<3>(kAccelBias).lazyProduct(fromBias.transpose());
        rbt.middleCols<3>(kAttitude) = r.middleCols<3>(kGyroBias).lazyProduct(fromBias.transpose());
        p.topRows<9>() += r;
        p.leftCols<9>() += r.transpose();
        p.topLeftCorner<9, 9>() += 0.5 * (rbt + rbt.transpose());
    }

    /// Φᵀ x.
    [[nodiscard]] ErrorVector transposeTimes(const ErrorVector& x) const
    {
        using namespace error_index;
        ErrorVector y = x;
        y.segment<3>(kVelocity) += dt * x.segment<3>(kPosition);
        y.segment<3>(kAttitude) += velocityFromAttitude.transpose() * x.segment<3>(kVelocity);
        y.segment<3>(kAccelBias) += fromBias.transpose() * x.segment<3>(kVelocity);
        y.segment<3>(kGyroBias) += fromBias.transpose() * x.segment<3>(kAttitude);
        return y;
    }
};

/// What a rest's update says of the tip's vertical (navigation z) velocity: zero by default; a
/// landing foot's, the velocity that brings it to rest (with that velocity's own uncertainty);
/// or nothing while the foot settles (docs/pipeline.md §14.4).
struct RestVertical {
    bool measured = true;
    double velocityMps = 0.0;
    double extraSigmaMps = 0.0;   ///< added in quadrature to the rest's σ
};

class ErrorStateFilter final {
public:
    /// Noise model and initial uncertainty; defaults in docs/pipeline.md §14.3.
    struct Settings {
        double accelNoiseMs2PerRtHz = 0.002;      ///< velocity random walk: a calibrated accelerometer's noise (200 µg/√Hz)
        double gyroNoiseDpsPerRtHz = 0.01;        ///< angle random walk
        double accelBiasWalkMs2PerRtS = 1e-3;     ///< accelerometer bias instability
        double gyroBiasWalkDpsPerRtS = 1e-3;      ///< gyro bias instability
        double initialTiltSigmaDeg = 1.0;         ///< roll and pitch after levelling
        double initialAccelBiasSigmaMs2 = 0.02;
        double initialGyroBiasSigmaDps = 1.0;
        double zeroVelocitySigmaMps = 0.01;       ///< how still a rest is: one the detector finds (a foot rolls in its stance)
        double zeroRateSigmaDps = 1.0;            ///< how still a still hand turns: tremor, not only gyro noise
        double gravityMs2 = kStandardGravityMs2;
    };

    /// What a step did, for the smoother: the strapdown's step and its transition.
    struct Step {
        StrapdownStep strapdown;
        Transition transition;   ///< Φ
    };

    ErrorStateFilter();
    explicit ErrorStateFilter(const Settings& settings);

    /// Starts from a levelled state with the settings' initial uncertainty (position and
    /// heading exact: they define the navigation frame).
    void reset(const NavigationState& initial, const ImuReading& firstReading);

    /// Propagates the nominal state and the covariance to `current`.
    const Step& predict(const ImuReading& current);
    /// The tip, tipOffsetBodyM from the sensor, is still: v + C_nb(ω × r) = 0 (its vertical
    /// component as `vertical` says). Returns the correction applied. `samples`: how many still
    /// readings the one update stands for (their noise averages: σ/√samples); `sigmaScale`: how
    /// much less still this rest is than the settings' σ says.
    ErrorVector zeroVelocityUpdate(const Vec3& tipOffsetBodyM, int samples = 1, double sigmaScale = 1.0,
                                   const RestVertical& vertical = {});
    /// The pointer does not turn: the gyro reads its bias. Returns the correction applied.
    ErrorVector zeroRateUpdate(int samples = 1);
    /// The tip's height (navigation z) is heightM, within sigmaM: a foot back on the floor it
    /// stood on (docs/pipeline.md §14.4). Returns the correction applied.
    ErrorVector heightUpdate(const Vec3& tipOffsetBodyM, double heightM, double sigmaM);

    /// The tip, at rest, becomes the origin and the frame turns to its heading (docs/pipeline.md §14.1).
    void setReferenceHere(const Vec3& tipOffsetBodyM);
    /// Remembers the tip's error now, so tipDisplacementCovariance can give the stroke's.
    void markStrokeStart(const Vec3& tipOffsetBodyM);
    /// The stroke's displacement covariance is no longer wanted (until the next markStrokeStart):
    /// its cross-covariance stops being carried at every step.
    void endStroke() { m_trackingStroke = false; }

    [[nodiscard]] Vec3 tipPositionM(const Vec3& tipOffsetBodyM) const;
    [[nodiscard]] Vec3 tipVelocityMps(const Vec3& tipOffsetBodyM) const;
    /// Covariance of the tip's position, navigation frame, m².
    [[nodiscard]] Mat3 tipPositionCovariance(const Vec3& tipOffsetBodyM) const;
    /// Covariance of the tip's displacement since markStrokeStart, m².
    [[nodiscard]] Mat3 tipDisplacementCovariance(const Vec3& tipOffsetBodyM) const;

    [[nodiscard]] const NavigationState& state() const { return m_state; }
    [[nodiscard]] const ErrorCovariance& covariance() const { return m_covariance; }
    [[nodiscard]] const ImuReading& lastReading() const { return m_last; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    /// The last predict()'s strapdown step and transition.
    [[nodiscard]] const Step& lastStep() const { return m_step; }
    /// The bias-corrected rate of the last reading, rad/s.
    [[nodiscard]] Vec3 correctedRateRadps() const { return m_last.angularRateRadps - m_state.gyroBiasRadps; }

private:
    using TipJacobian = Eigen::Matrix<double, 3, kErrorStates>;
    [[nodiscard]] TipJacobian tipPositionJacobian(const Vec3& tipOffsetBodyM) const;
    /// A three-row measurement whose H is a few 3 × 3 blocks, each over one part of the error
    /// state (a zero-velocity update has three, a zero-rate update one): the update works on
    /// the blocks, never on a dense H.
    struct BlockMeasurement {
        std::array<int, 3> at{};        ///< error_index of each block's columns
        std::array<Mat3, 3> block{};
        int count = 0;
        void add(int index, const Mat3& b);
        /// H X for X with kErrorStates rows.
        template <int Cols>
        [[nodiscard]] Eigen::Matrix<double, 3, Cols> times(const Eigen::Matrix<double, kErrorStates, Cols>& x) const;
        /// X Hᵀ for X with kErrorStates columns.
        template <int Rows>
        [[nodiscard]] Eigen::Matrix<double, Rows, 3> transposedTimes(const Eigen::Matrix<double, Rows, kErrorStates>& x) const;
        /// The measurement's row `row` says nothing (its innovation must be 0 too).
        void dropRow(int row);
    };
    /// One update; `sigma` is each row's measurement noise (uncorrelated).
    ErrorVector update(const BlockMeasurement& h, const Vec3& innovation, const Vec3& sigma);
    void inject(const ErrorVector& correction);

    Settings m_settings;
    NavigationState m_state;
    ErrorCovariance m_covariance = ErrorCovariance::Zero();
    ImuReading m_last;
    Vec3 m_lastAccelNavMs2 = Vec3::Zero();
    Step m_step;
    // Cov(δx, δp_tip at the stroke's start) and Var(δp_tip at the start), for the displacement.
    Eigen::Matrix<double, kErrorStates, 3> m_strokeStartCross = Eigen::Matrix<double, kErrorStates, 3>::Zero();
    Mat3 m_strokeStartTipCovariance = Mat3::Zero();
    bool m_trackingStroke = false;
    Vec3 m_strokeStartTipOffset = Vec3::Zero();
};

/// The skew-symmetric matrix of v: [v]× w = v × w.
[[nodiscard]] Mat3 skew(const Vec3& v);

} // namespace accelnav::dsp::inertial
