#include "dsp/zvc.h"

#include <Eigen/Dense>

#include <algorithm>

namespace accelnav::dsp {

ZeroVelocityCompensator::ZeroVelocityCompensator()
    : ZeroVelocityCompensator(Settings{})
{
}

ZeroVelocityCompensator::ZeroVelocityCompensator(const Settings& settings)
    : m_settings(settings)
    , m_integrator({settings.integrator, settings.sampleRateHz})
{
}

void ZeroVelocityCompensator::process(const std::vector<Vec3>& accelNavMs2, IndexRange range,
                                      IndexRange stillAfter, std::vector<Vec3>& compensatedMs2,
                                      std::vector<Vec3>& velocityRawMs, std::vector<Vec3>& velocityMs)
{
    m_diagnostics = {};
    const std::size_t n = range.size();
    compensatedMs2.assign(accelNavMs2.begin() + static_cast<std::ptrdiff_t>(range.begin),
                          accelNavMs2.begin() + static_cast<std::ptrdiff_t>(range.end));
    m_integrator.integrate(compensatedMs2, velocityRawMs);
    if (n < 2 || m_settings.mode == ZvcMode::None) {
        velocityMs = velocityRawMs;
        return;
    }
    const Vec3 dv = velocityRawMs.back() - velocityRawMs.front();
    m_diagnostics.endVelocityBeforeMs = dv;

    const double dtS = 1.0 / m_settings.sampleRateHz;
    const double spanS = static_cast<double>(n - 1) * dtS;
    Vec3 b = dv / spanS;   // seed eq. 3.19 / 5.37: constant error over [t1, t2]
    Vec3 k = Vec3::Zero();

    if (m_settings.mode == ZvcMode::LinearDrift) {
        // seed eq. 5.36: Δa(τ) = k·τ + b, so the velocity error is b·τ + k·τ²/2.
        // Fit b and k in least squares to the velocity where the pointer is known still
        // (the samples from stillAfter.begin to the end), v(t1) being zero by construction.
        const std::size_t from = stillAfter.empty() ? range.end : std::max(stillAfter.begin, range.begin);
        const std::size_t rows = range.end - from;
        if (rows >= m_settings.minStillSamples) {
            Eigen::MatrixXd a(rows, 2);
            Eigen::MatrixXd y(rows, 3);
            for (std::size_t r = 0; r < rows; ++r) {
                const std::size_t idx = from - range.begin + r;
                const double tau = static_cast<double>(idx) * dtS;
                a(static_cast<Eigen::Index>(r), 0) = tau;
                a(static_cast<Eigen::Index>(r), 1) = tau * tau / 2.0;
                y.row(static_cast<Eigen::Index>(r)) = (velocityRawMs[idx] - velocityRawMs.front()).transpose();
            }
            const Eigen::MatrixXd coeffs = a.colPivHouseholderQr().solve(y);
            b = coeffs.row(0).transpose();
            k = coeffs.row(1).transpose();
        } else {
            m_diagnostics.fellBackToConstant = true;
        }
    }
    m_diagnostics.constantTermMs2 = b;
    m_diagnostics.slopeTermMs3 = k;
    for (std::size_t i = 0; i < n; ++i) {
        const double tau = static_cast<double>(i) * dtS;
        compensatedMs2[i] -= b + k * tau;
    }
    m_integrator.integrate(compensatedMs2, velocityMs);
    m_diagnostics.endVelocityAfterMs = velocityMs.back() - velocityMs.front();
}

const char* toString(ZvcMode mode)
{
    switch (mode) {
    case ZvcMode::None: return "none";
    case ZvcMode::Constant: return "constant";
    case ZvcMode::LinearDrift: return "linear";
    }
    return "constant";
}

bool parseZvcMode(const std::string& text, ZvcMode& out)
{
    for (ZvcMode m : {ZvcMode::None, ZvcMode::Constant, ZvcMode::LinearDrift}) {
        if (text == toString(m)) {
            out = m;
            return true;
        }
    }
    return false;
}

} // namespace accelnav::dsp
