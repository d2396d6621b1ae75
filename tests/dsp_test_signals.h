#pragma once

// Synthetic signals shared by the dsp unit tests: the minimum-jerk stroke of the
// seed's experiment in closed form, and white noise that is the same on every
// platform. Test support only; production code never includes this header.

#include "dsp/tilt.h"
#include "dsp/types.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <random>

namespace accelnav::test {

/// Minimum-jerk stroke of length lengthM and duration durationS starting at startS:
/// x(τ) = D·(10s³ − 15s⁴ + 6s⁵), s = (τ − startS)/durationS, at rest outside it.
struct MinimumJerkStroke {
    double startS = 0.0;
    double durationS = 0.5;
    double lengthM = 0.03;

    [[nodiscard]] double positionM(double tS) const
    {
        const double s = clampedPhase(tS);
        return lengthM * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    }

    [[nodiscard]] double velocityMps(double tS) const
    {
        const double s = clampedPhase(tS);
        return lengthM / durationS * s * s * (30.0 - 60.0 * s + 30.0 * s * s);
    }

    [[nodiscard]] double accelMs2(double tS) const
    {
        const double s = clampedPhase(tS);
        if (s <= 0.0 || s >= 1.0)
            return 0.0;
        return lengthM / (durationS * durationS) * s * (60.0 - 180.0 * s + 120.0 * s * s);
    }

    /// 10/√3 · D / T², the largest |acceleration| (at s = (3 ∓ √3)/6).
    [[nodiscard]] double peakAccelMs2() const
    {
        return 10.0 / std::sqrt(3.0) * lengthM / (durationS * durationS);
    }

private:
    [[nodiscard]] double clampedPhase(double tS) const
    {
        const double s = (tS - startS) / durationS;
        return s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    }
};

/// Gaussian white noise from std::mt19937_64 (whose sequence the standard fixes)
/// through Box–Muller, because std::normal_distribution differs between libraries.
class WhiteNoise {
public:
    explicit WhiteNoise(std::uint64_t seed)
        : m_rng(seed)
    {
    }

    [[nodiscard]] double uniform()
    {
        // 53 random bits in (0, 1]: never 0, so the logarithm below is finite.
        return (static_cast<double>(m_rng() >> 11) + 1.0) * 0x1.0p-53;
    }

    [[nodiscard]] double gaussian(double sigma)
    {
        if (m_hasSpare) {
            m_hasSpare = false;
            return sigma * m_spare;
        }
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double phi = 2.0 * 3.14159265358979323846 * uniform();
        m_spare = r * std::sin(phi);
        m_hasSpare = true;
        return sigma * r * std::cos(phi);
    }

    [[nodiscard]] dsp::Vec3 gaussianVec(double sigma)
    {
        const double x = gaussian(sigma);
        const double y = gaussian(sigma);
        const double z = gaussian(sigma);
        return {x, y, z};
    }

private:
    std::mt19937_64 m_rng;
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

/// C_b^n = Rz(ψ)·Ry(θ)·Rx(φ) from Eigen's elementary rotations (docs/pipeline.md §1), independent of
/// dsp::bodyToNav so that the tests can check it.
[[nodiscard]] inline dsp::Mat3 elementaryBodyToNav(const dsp::Tilt& tilt, double yawRad = 0.0)
{
    const Eigen::AngleAxisd rz(yawRad, dsp::Vec3::UnitZ());
    const Eigen::AngleAxisd ry(tilt.pitchRad, dsp::Vec3::UnitY());
    const Eigen::AngleAxisd rx(tilt.rollRad, dsp::Vec3::UnitX());
    return dsp::Mat3(rz.toRotationMatrix() * ry.toRotationMatrix() * rx.toRotationMatrix());
}

/// What a still or moving sensor at this tilt reads, in g: f_b = (C_b^n)^T (a_n + [0, 0, g]) / g
/// (docs/pipeline.md §1), so the tests build body-frame samples from physics, not from the code under test.
[[nodiscard]] inline dsp::Vec3 bodyReadingG(const dsp::Tilt& tilt, const dsp::Vec3& accelNavMs2,
                                           double gravityMs2 = dsp::kStandardGravityMs2)
{
    const dsp::Mat3 c = elementaryBodyToNav(tilt);
    const dsp::Vec3 specificForceNav = accelNavMs2 + dsp::Vec3(0.0, 0.0, gravityMs2);
    return dsp::Vec3(c.transpose() * specificForceNav) / gravityMs2;
}

} // namespace accelnav::test
