#include "dsp/pipeline_settings.h"

namespace accelnav::dsp {

PipelineSettings presetSettings(Preset preset, double sampleRateHz)
{
    PipelineSettings s;
    s.preset = preset;
    s.sampleRateHz = sampleRateHz;
    s.lowPass.sampleRateHz = sampleRateHz;
    if (preset == Preset::Thesis) {
        // The seed's pipeline as printed (fig. 3.1): button window (§3.5), mean of the
        // per-sample angles (eqs. 3.15–3.18), nominal 1 g removed (§3.6), Simpson 1/3 with
        // the printed coefficients (eq. 2.25), constant ZVC (eq. 3.19).
        s.segmentation = SegmentationMode::Button;
        s.tilt.averaging = TiltEstimator::Averaging::MeanOfAngles;
        s.gravity = GravityReference::Nominal;
        s.integrator = IntegratorKind::Simpson13Printed;
        s.zvc = ZvcMode::Constant;
        s.segmentationSigmaS = 0.1;   // seed §5.5: the operator lags by tens to hundreds of ms
    } else {
        s.segmentation = SegmentationMode::Refined;
        s.tilt.averaging = TiltEstimator::Averaging::AngleOfMean;
        s.gravity = GravityReference::RestLevels;
        s.integrator = IntegratorKind::Trapezoid;
        s.zvc = ZvcMode::Constant;
        s.segmentationSigmaS = 0.015;
        // Below about one count the departure of a quantised reading is a flip between
        // two levels, not a motion.
        s.refine.minThresholdG = 1.0 / s.countsPerG;
        // A hand presses up to about 0.35 s after the motion starts and releases up to
        // 0.15 s before it ends: when no motion can be found, the widened button window
        // still holds all of it.
        s.refine.fallbackLeadS = 0.4;
        s.refine.fallbackLagS = 0.2;
        s.refine.restUseS = 0.6;
        s.refine.minButtonShare = 0.5;
        // A fine resolution (the 16-bit format) does not make a few mg of drift or
        // tremor a motion: a 3 cm stroke of 1 s still peaks at 18 mg.
        s.refine.minMotionG = 0.005;
        s.neighbourLagS = 0.2;
        s.neighbourLeadS = 0.4;
        s.refine.faintSmoothingS = 0.3;
        s.refine.faintFloorShare = 0.4;
    }
    return s;
}

} // namespace accelnav::dsp
