#include "dsp/integrator.h"

namespace accelnav::dsp {

Integrator::Integrator()
    : Integrator(Settings{})
{
}

Integrator::Integrator(const Settings& settings)
    : m_settings(settings)
    , m_dtS(1.0 / settings.sampleRateHz)
{
    reset();
}

void Integrator::reset()
{
    m_x.fill(Vec3::Zero());
    m_y.fill(Vec3::Zero());
}

Vec3 Integrator::update(const Vec3& x)
{
    const double t = m_dtS;
    const Vec3& x1 = m_x[0];
    const Vec3& x2 = m_x[1];
    const Vec3& x3 = m_x[2];
    Vec3 y;
    switch (m_settings.kind) {
    case IntegratorKind::RunningSum:
        y = m_y[0] + t * x;
        break;
    case IntegratorKind::Trapezoid:
        y = m_y[0] + t / 2.0 * (x + x1);
        break;
    case IntegratorKind::Simpson13:
        y = m_y[1] + t / 3.0 * (x + 4.0 * x1 + x2);
        break;
    case IntegratorKind::Simpson38:
        y = m_y[2] + 3.0 * t / 8.0 * (x + 3.0 * x1 + 3.0 * x2 + x3);
        break;
    case IntegratorKind::Simpson13Printed:
        // seed eq. 2.25 as printed; the true coefficients are 1/3, 4/3, 1/3.
        y = m_y[1] + t * (0.3 * x + 1.3 * x1 + 0.3 * x2);
        break;
    case IntegratorKind::Simpson38Printed:
        // seed eq. 2.27 as printed: a three-step rule over a two-step recursion.
        y = m_y[1] + t * (0.25 * x + 0.75 * x1 + 0.75 * x2 + 0.25 * x3);
        break;
    }
    m_x[2] = m_x[1];
    m_x[1] = m_x[0];
    m_x[0] = x;
    m_y[2] = m_y[1];
    m_y[1] = m_y[0];
    m_y[0] = y;
    return y;
}

void Integrator::integrate(const std::vector<Vec3>& in, std::vector<Vec3>& out)
{
    reset();
    out.resize(in.size());
    for (std::size_t k = 0; k < in.size(); ++k)
        out[k] = update(in[k]);
}

double Integrator::dcGain(IntegratorKind kind)
{
    switch (kind) {
    case IntegratorKind::Simpson13Printed: return (0.3 + 1.3 + 0.3) / 2.0;     // 0.95
    case IntegratorKind::Simpson38Printed: return (0.25 + 0.75 + 0.75 + 0.25) / 2.0;
    default: return 1.0;
    }
}

} // namespace accelnav::dsp
