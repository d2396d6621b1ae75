#pragma once

// Zero-velocity compensation (seed §3.7 eq. 3.19, §5.4.2 eqs. 5.35–5.37; docs/pipeline.md §8).

#include "dsp/enum_names.h"
#include "dsp/integrator.h"
#include "dsp/types.h"

#include <string>
#include <vector>

namespace accelnav::dsp {

enum class ZvcMode {
    None,
    Constant,     ///< seed eq. 3.19: subtract (v(t2) − v(t1)) / (t2 − t1) over the stroke
    LinearDrift,  ///< seed eq. 5.36: subtract k_a·t + b_a fitted to a_n over both rests
                  ///< (0 ≤ t ≤ t1, t2 ≤ t ≤ te), then the constant of eq. 3.19 for what remains
};

/// Removes the acceleration error that makes the velocity at the end of a stroke
/// non-zero. Works on the samples `motion` of a window; the pointer is at rest in
/// restBefore and restAfter (outside motion), where the linear model is fitted.
class ZeroVelocityCompensator {
public:
    struct Settings {
        ZvcMode mode = ZvcMode::Constant;
        IntegratorKind integrator = IntegratorKind::Trapezoid;
        double sampleRateHz = 120.0;
        std::size_t minRestSamples = 8;    ///< fewer rest samples: LinearDrift falls back to Constant
    };

    struct Diagnostics {
        Vec3 endVelocityBeforeMps = Vec3::Zero(); ///< v(t2) − v(t1) before compensation
        Vec3 endVelocityAfterMps = Vec3::Zero();  ///< the same after compensation
        Vec3 constantTermMs2 = Vec3::Zero();      ///< b_a at t1, the rest fit and eq. 3.19's constant together
        Vec3 slopeTermMs3 = Vec3::Zero();         ///< k_a (0 for the constant model)
        bool fellBackToConstant = false;
    };

    ZeroVelocityCompensator();
    explicit ZeroVelocityCompensator(const Settings& settings);

    /// Writes, over `motion` (motion.size() values each), the compensated acceleration
    /// and the velocity before and after compensation.
    void process(const std::vector<Vec3>& accelNavMs2, IndexRange restBefore, IndexRange motion,
                 IndexRange restAfter, std::vector<Vec3>& compensatedMs2, std::vector<Vec3>& velocityRawMps,
                 std::vector<Vec3>& velocityMps);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }

private:
    Settings m_settings;
    Diagnostics m_diagnostics;
    Integrator m_integrator;
};

/// The compensations' names (docs/cli.md's --zvc), in the order they are offered.
inline constexpr EnumNames<ZvcMode, 3> kZvcModeNames = {{
    {ZvcMode::None, "none"},
    {ZvcMode::Constant, "constant"},
    {ZvcMode::LinearDrift, "linear"},
}};
constexpr const auto& enumNames(ZvcMode) { return kZvcModeNames; }

[[nodiscard]] inline const char* toString(ZvcMode mode) { return enumName(mode); }
[[nodiscard]] inline bool parseZvcMode(const std::string& text, ZvcMode& out) { return parseEnum(text, out); }

} // namespace accelnav::dsp
