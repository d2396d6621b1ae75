#include "dsp/gravity_trend.h"

#include "dsp/rotation.h"

namespace accelnav::dsp {

GravityTrend fitGravityTrend(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                             IndexRange restBefore, IndexRange restAfter)
{
    GravityTrend trend;
    double sumT = 0.0;
    Vec3 sumA = Vec3::Zero();
    std::size_t count = 0;
    for (IndexRange r : {restBefore, restAfter})
        for (std::size_t k = r.begin; k < r.end; ++k) {
            sumT += tS[k];
            sumA += accelBodyG[k];
            ++count;
        }
    if (count == 0)
        return trend;
    trend.tRefS = sumT / static_cast<double>(count);
    trend.atRefG = sumA / static_cast<double>(count);
    double stt = 0.0;
    Vec3 sta = Vec3::Zero();
    for (IndexRange r : {restBefore, restAfter})
        for (std::size_t k = r.begin; k < r.end; ++k) {
            const double dt = tS[k] - trend.tRefS;
            stt += dt * dt;
            sta += dt * (accelBodyG[k] - trend.atRefG);
        }
    // A rest of a few samples cannot date a drift: keep the mean then.
    if (stt > 1e-6)
        trend.slopeGPerS = sta / stt;
    return trend;
}

void removeGravityTrend(const std::vector<double>& tS, const std::vector<Vec3>& accelBodyG,
                        const GravityTrend& trend, double gravityMs2, std::vector<Tilt>& tilt,
                        std::vector<Vec3>& accelNavMs2)
{
    const std::size_t n = accelBodyG.size();
    tilt.resize(n);
    accelNavMs2.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Vec3 gravityG = trend.at(tS[k]);
        tilt[k] = tiltFromGravity(gravityG);
        accelNavMs2[k] = gravityMs2 * (bodyToNav(tilt[k]) * (accelBodyG[k] - gravityG));
    }
}

} // namespace accelnav::dsp
