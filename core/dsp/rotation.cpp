#include "dsp/rotation.h"

#include <cmath>

namespace accelnav::dsp {

Mat3 bodyToNav(const Tilt& tilt, double yawRad)
{
    const double sr = std::sin(tilt.rollRad);
    const double cr = std::cos(tilt.rollRad);
    const double sp = std::sin(tilt.pitchRad);
    const double cp = std::cos(tilt.pitchRad);
    const double sy = std::sin(yawRad);
    const double cy = std::cos(yawRad);
    Mat3 c;
    // seed eq. 2.18 / 3.3 (the product Rz(ψ)·Ry(θ)·Rx(φ)).
    c << cp * cy, -cr * sy + sr * sp * cy, sr * sy + cr * sp * cy,
         cp * sy, cr * cy + sr * sp * sy, -sr * cy + cr * sp * sy,
         -sp, sr * cp, cr * cp;
    return c;
}

Mat3 bodyToNavFromGravity(const Vec3& gravityBody)
{
    // φ = atan2(f_y, f_z), θ = atan2(−f_x, √(f_y² + f_z²)) (seed eqs. 5.15–5.16), so
    // sin φ = f_y/h, cos φ = f_z/h, sin θ = −f_x/|f|, cos θ = h/|f| with h = √(f_y² + f_z²).
    const double h = std::hypot(gravityBody.y(), gravityBody.z());
    const double norm = std::hypot(gravityBody.x(), h);
    const double sr = h > 0.0 ? gravityBody.y() / h : 0.0;
    const double cr = h > 0.0 ? gravityBody.z() / h : 1.0;
    const double sp = norm > 0.0 ? -gravityBody.x() / norm : 0.0;
    const double cp = norm > 0.0 ? h / norm : 1.0;
    Mat3 c;
    // bodyToNav with ψ = 0.
    c << cp, sr * sp, cr * sp,
         0.0, cr, -sr,
         -sp, sr * cp, cr * cp;
    return c;
}

Vec3 rotateBodyToNav(const Tilt& tilt, const Vec3& vBody)
{
    return bodyToNav(tilt) * vBody;
}

GravityRemover::GravityRemover()
    : GravityRemover(Settings{})
{
}

GravityRemover::GravityRemover(const Settings& settings)
    : m_settings(settings)
{
}

void GravityRemover::process(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                             const std::vector<Tilt>& tilt, IndexRange restBefore, IndexRange motion,
                             IndexRange restAfter, std::vector<Vec3>& accelNavMs2)
{
    const double g = m_settings.gravityMs2;
    accelNavMs2.resize(accelBodyG.size());

    Vec3 before = meanOver(accelBodyG, restBefore);
    Vec3 after = meanOver(accelBodyG, restAfter);
    shareMissingRest(before, after, restBefore, restAfter);
    m_diagnostics.gravityBeforeBodyG = before;
    m_diagnostics.gravityAfterBodyG = after;
    m_diagnostics.gravityResidualMg = ((before.norm() + after.norm()) / 2.0 - 1.0) * 1000.0;

    const bool observed = m_settings.mode == Mode::Observed && !(restBefore.empty() && restAfter.empty());
    const MotionTimes times = motionTimes(tS, motion);
    const double t1 = times.startS;
    const double span = times.spanS();
    const Vec3 gravityNav(0.0, 0.0, g);
    for (std::size_t k = 0; k < accelBodyG.size(); ++k) {
        const Mat3 c = bodyToNav(tilt[k]);
        if (!observed) {
            accelNavMs2[k] = g * (c * accelBodyG[k]) - gravityNav;   // seed §3.6
            continue;
        }
        // The gravity the still sensor actually read, carried linearly through the
        // stroke like the tilt: residual bias and scale error cancel with it (seed §5.3).
        double u = 0.0;
        if (k >= motion.end)
            u = 1.0;
        else if (k >= motion.begin && span > 0.0)
            u = (tS[k] - t1) / span;
        const Vec3 gravityBody = before + u * (after - before);
        accelNavMs2[k] = g * (c * (accelBodyG[k] - gravityBody));
    }
}

} // namespace accelnav::dsp
