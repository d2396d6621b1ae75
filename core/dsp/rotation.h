#pragma once

// Body-to-navigation rotation (seed eq. 2.18/3.3 with ψ = 0; docs/pipeline.md §1) and gravity
// removal (seed §3.6, docs/pipeline.md §6).

#include "dsp/tilt.h"
#include "dsp/types.h"

#include <vector>

namespace accelnav::dsp {

/// C_b^n = Rz(ψ)·Ry(θ)·Rx(φ) (seed eq. 2.18; eq. 2.17's product order is a misprint).
[[nodiscard]] Mat3 bodyToNav(const Tilt& tilt, double yawRad = 0.0);
/// bodyToNav(tiltFromGravity(gravityBody)), yaw 0, from the gravity reading alone: the
/// sines and cosines of roll and pitch are ratios of its components, so no angle is taken.
[[nodiscard]] Mat3 bodyToNavFromGravity(const Vec3& gravityBody);

/// C_b^n · v
[[nodiscard]] Vec3 rotateBodyToNav(const Tilt& tilt, const Vec3& vBody);

/// Removes gravity from body-frame specific force, giving navigation-frame motion
/// acceleration a_n = C_b^n f_b − g_ref in m/s².
class GravityRemover {
public:
    enum class Mode {
        Nominal,    ///< subtract [0, 0, g] (seed §3.6)
        Observed,   ///< subtract the gravity vector seen in the still windows, interpolated
    };

    struct Settings {
        Mode mode = Mode::Observed;
        double gravityMs2 = kStandardGravityMs2;   ///< value of 1 g
    };

    struct Diagnostics {
        Vec3 gravityBeforeBodyG = Vec3::Zero();
        Vec3 gravityAfterBodyG = Vec3::Zero();
        double gravityResidualMg = 0.0;  ///< |observed| − 1 g, mean of both windows
    };

    GravityRemover();
    explicit GravityRemover(const Settings& settings);

    void process(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                 const std::vector<Tilt>& tilt, IndexRange restBefore, IndexRange motion,
                 IndexRange restAfter, std::vector<Vec3>& accelNavMs2);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }

private:
    Settings m_settings;
    Diagnostics m_diagnostics;
};

} // namespace accelnav::dsp
