#pragma once

// Roll and pitch from gravity (seed eqs. 5.12–5.16, docs/pipeline.md §1) and the tilt estimator
// of seed §3.4: means over the still windows, linear interpolation through the stroke.

#include "dsp/types.h"

#include <vector>

namespace accelnav::dsp {

/// Roll φ and pitch θ in radians; yaw is fixed at 0 (seed §3.4).
struct Tilt {
    double rollRad = 0.0;
    double pitchRad = 0.0;
};

/// seed eq. 5.15: φ = atan2(f_y, f_z)
[[nodiscard]] double rollFromGravity(const Vec3& fBody);
/// seed eq. 5.16: θ = atan2(−f_x, sqrt(f_y² + f_z²))
[[nodiscard]] double pitchFromGravity(const Vec3& fBody);
[[nodiscard]] Tilt tiltFromGravity(const Vec3& fBody);
/// Specific force a still sensor reads at this tilt (seed eqs. 5.12–5.14), in units of gravityMagnitude.
[[nodiscard]] Vec3 gravityInBody(const Tilt& tilt, double gravityMagnitude);

/// Estimates the tilt through one stroke from the still windows around it.
class TiltEstimator {
public:
    enum class Averaging {
        MeanOfAngles,   ///< seed eqs. 3.15–3.18: average the per-sample angles
        AngleOfMean,    ///< angles of the mean gravity vector (less biased by noise)
    };

    struct Settings {
        Averaging averaging = Averaging::AngleOfMean;
    };

    struct Diagnostics {
        Tilt before;              ///< φ1, θ1
        Tilt after;               ///< φ2, θ2
        double tiltChangeRad = 0.0;  ///< angle between the two gravity directions
    };

    TiltEstimator();
    explicit TiltEstimator(const Settings& settings);

    /// Per-sample tilt over the whole window: constant in the rests, linear from
    /// t1 to t2 (seed eqs. 3.9–3.14). `motion` is [t1, t2) in sample indices.
    void estimate(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                  IndexRange restBefore, IndexRange motion, IndexRange restAfter,
                  std::vector<Tilt>& out);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }

private:
    [[nodiscard]] Tilt averageTilt(const std::vector<Vec3>& accelBodyG, IndexRange range) const;

    Settings m_settings;
    Diagnostics m_diagnostics;
};

} // namespace accelnav::dsp
