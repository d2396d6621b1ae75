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

void ZeroVelocityCompensator::process(const std::vector<Vec3>& accelNavMs2, IndexRange restBefore,
                                      IndexRange motion, IndexRange restAfter, std::vector<Vec3>& compensatedMs2,
                                      std::vector<Vec3>& velocityRawMps, std::vector<Vec3>& velocityMps)
{
    m_diagnostics = {};
    const std::size_t n = motion.size();
    compensatedMs2.assign(accelNavMs2.begin() + static_cast<std::ptrdiff_t>(motion.begin),
                          accelNavMs2.begin() + static_cast<std::ptrdiff_t>(motion.end));
    m_integrator.integrate(compensatedMs2, velocityRawMps);
    if (n < 2 || m_settings.mode == ZvcMode::None) {
        velocityMps = velocityRawMps;
        return;
    }
    m_diagnostics.endVelocityBeforeMps = velocityRawMps.back() - velocityRawMps.front();
    const double dtS = 1.0 / m_settings.sampleRateHz;
    auto tau = [&](std::size_t k) {   // time since t1, for indices on either side of it
        return (static_cast<double>(k) - static_cast<double>(motion.begin)) * dtS;
    };

    Vec3 slope = Vec3::Zero();
    Vec3 offset = Vec3::Zero();
    if (m_settings.mode == ZvcMode::LinearDrift) {
        // seed eq. 5.36: k_a and b_a from a_n in 0 ≤ t ≤ t1 and t2 ≤ t ≤ te, where the
        // pointer is still and a_n is pure error.
        if (restBefore.size() + restAfter.size() >= m_settings.minRestSamples && !restBefore.empty()
            && !restAfter.empty()) {
            Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
            Eigen::Matrix<double, 2, 3> aty = Eigen::Matrix<double, 2, 3>::Zero();
            for (IndexRange r : {restBefore, restAfter})
                for (std::size_t k = r.begin; k < r.end; ++k) {
                    const Eigen::Vector2d row(1.0, tau(k));
                    ata += row * row.transpose();
                    aty += row * accelNavMs2[k].transpose();
                }
            const Eigen::Matrix<double, 2, 3> coeffs = ata.ldlt().solve(aty);
            offset = coeffs.row(0).transpose();
            slope = coeffs.row(1).transpose();
        } else {
            m_diagnostics.fellBackToConstant = true;
        }
        for (std::size_t i = 0; i < n; ++i)
            compensatedMs2[i] -= offset + slope * tau(motion.begin + i);
        m_integrator.integrate(compensatedMs2, velocityMps);
    } else {
        velocityMps = velocityRawMps;
    }
    // seed eq. 3.19 / 5.37: what velocity is left at t2 comes from a constant error.
    const double spanS = static_cast<double>(n - 1) * dtS;
    const Vec3 constant = (velocityMps.back() - velocityMps.front()) / spanS;
    for (Vec3& a : compensatedMs2)
        a -= constant;
    m_diagnostics.constantTermMs2 = offset + constant;
    m_diagnostics.slopeTermMs3 = slope;
    m_integrator.integrate(compensatedMs2, velocityMps);
    m_diagnostics.endVelocityAfterMps = velocityMps.back() - velocityMps.front();
}

} // namespace accelnav::dsp
