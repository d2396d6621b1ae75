#include "dsp/calibration.h"

namespace accelnav::dsp {

Vec3 Calibration::apply(const Vec3& rawG) const
{
    switch (model) {
    case CalibrationModel::Identity:
        return rawG;
    case CalibrationModel::SixPosition:
        return (rawG - biasG).cwiseQuotient(scale);
    case CalibrationModel::Full:
        return matrix * (rawG - biasG);
    }
    return rawG;
}

Calibration Calibration::fromAxisExtremes(const Vec3& plusG, const Vec3& minusG)
{
    Calibration c;
    c.model = CalibrationModel::SixPosition;
    c.biasG = (plusG + minusG) / 2.0;   // seed eq. 2.5
    c.scale = (plusG - minusG) / 2.0;   // seed eq. 2.6, in g per g
    return c;
}

Calibration Calibration::fromSeedTable41()
{
    // seed Table 4.1: Vref(+1 g) and Vref(−1 g) per axis.
    Calibration c = fromAxisExtremes(Vec3(1.095238095, 1.015079365, 1.034126984),
                                     Vec3(-1.014578032, -1.007142857, -0.98015873));
    c.device = "ZSTAR3 MMA7456L";
    c.resolutionMode = "8-bit";
    return c;
}

} // namespace accelnav::dsp
