#pragma once

// The digital integrators of seed §2.2.5 and §3.8 (docs/pipeline.md §7).

#include "dsp/enum_names.h"
#include "dsp/types.h"

#include <array>
#include <string>
#include <vector>

namespace accelnav::dsp {

enum class IntegratorKind {
    RunningSum,        ///< y_k = y_{k−1} + T·x_k
    Trapezoid,         ///< y_k = y_{k−1} + T/2·(x_k + x_{k−1})
    Simpson13,         ///< y_k = y_{k−2} + T/3·(x_k + 4x_{k−1} + x_{k−2})
    Simpson38,         ///< y_k = y_{k−3} + 3T/8·(x_k + 3x_{k−1} + 3x_{k−2} + x_{k−3})
    Simpson13Printed,  ///< seed eq. 2.25 as printed: T·(0.3, 1.3, 0.3) over y_{k−2}, DC gain 0.95
    Simpson38Printed,  ///< seed eq. 2.27 as printed: T·(0.25, 0.75, 0.75, 0.25) over y_{k−2}
};

/// Recursive integrator of one of the kinds above, for three axes at once. Inputs
/// and outputs before the first sample are zero (the pointer starts at rest).
class Integrator {
public:
    struct Settings {
        IntegratorKind kind = IntegratorKind::Trapezoid;
        double sampleRateHz = 120.0;
    };

    Integrator();
    explicit Integrator(const Settings& settings);

    void reset();
    [[nodiscard]] Vec3 update(const Vec3& x);

    /// Integrate a whole block from rest.
    void integrate(const std::vector<Vec3>& in, std::vector<Vec3>& out);

    /// Gain of the rule for a constant input, per unit of T (1 for the exact rules).
    [[nodiscard]] static double dcGain(IntegratorKind kind);

private:
    Settings m_settings;
    double m_dtS;
    std::array<Vec3, 3> m_x;   ///< x_{k−1}, x_{k−2}, x_{k−3}
    std::array<Vec3, 3> m_y;   ///< y_{k−1}, y_{k−2}, y_{k−3}
};

/// The integrators' names (docs/cli.md's --integrator), in the order they are offered.
inline constexpr EnumNames<IntegratorKind, 6> kIntegratorNames = {{
    {IntegratorKind::RunningSum, "running-sum"},
    {IntegratorKind::Trapezoid, "trapezoid"},
    {IntegratorKind::Simpson13, "simpson13"},
    {IntegratorKind::Simpson38, "simpson38"},
    {IntegratorKind::Simpson13Printed, "simpson13-printed"},
    {IntegratorKind::Simpson38Printed, "simpson38-printed"},
}};
constexpr const auto& enumNames(IntegratorKind) { return kIntegratorNames; }

[[nodiscard]] inline const char* toString(IntegratorKind kind) { return enumName(kind); }
[[nodiscard]] inline bool parseIntegratorKind(const std::string& text, IntegratorKind& out) { return parseEnum(text, out); }

} // namespace accelnav::dsp
