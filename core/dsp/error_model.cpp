#include "dsp/error_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::dsp {

UncertaintyBreakdown estimateUncertainty(const ErrorModelInputs& in, double& totalCm)
{
    UncertaintyBreakdown u;
    const double tInt = std::max(in.integrationDurationS, 0.0);
    const double tMotion = std::max(in.motionDurationS, 1.0 / in.sampleRateHz);
    const double dtS = 1.0 / in.sampleRateHz;

    // White acceleration noise q = σ²·dt; with the velocity pinned to zero at both ends
    // (a Brownian bridge) the end position has variance q·T³/12.
    u.noiseCm = 100.0 * in.noiseAxisMs2 * std::sqrt(dtS * tInt * tInt * tInt / 12.0);

    if (in.turnPath) {
        // The rests say how far the hand turned, not when: a hand that followed either
        // shape of the blend leaves the rest of the difference between the shapes.
        const double weight = std::clamp(in.turnLinearWeight, 0.0, 1.0);
        u.tiltCm = 100.0 * in.turnMs2 * tInt * tInt * kTurnShapeDifference * std::max(weight, 1.0 - weight);
        // With no motion found, nothing says when in the window the reading changed: a
        // change ramping anywhere in it leaves up to ΔL·T²/12 after ZVC.
        if (in.buttonWindow)
            u.tiltCm = std::max(u.tiltCm, 100.0 * in.levelChangeMs2 * tInt * tInt / 12.0);
    } else {
        // The linear tilt estimator (seed eqs. 5.32–5.33) may be off by about a quarter of
        // the tilt change mid-stroke; an error that steps there leaves E·T²/8 after ZVC.
        const double tiltErrorMs2 = in.gravityMs2 * std::sin(0.25 * in.tiltChangeRad);
        u.tiltCm = 100.0 * tiltErrorMs2 * tInt * tInt / 8.0;
    }

    // A constant bias is removed by ZVC; what stays is the difference between the two
    // rest estimates ramping through the stroke, which leaves E·T²/6.
    const double restMeanSigma = in.restSamples > 0
        ? in.noiseAxisMs2 / std::sqrt(static_cast<double>(in.restSamples) / 2.0) : in.noiseAxisMs2;
    u.biasCm = 100.0 * (restMeanSigma + std::abs(in.gravityResidualMs2) * 0.1) * tInt * tInt / 6.0;

    // Missing δ of a minimum-jerk motion at an edge leaves a velocity of 30·D/T·(δ/T)²
    // there, which ZVC spreads into about half of it times T: 15·D·(δ/T)² per edge.
    const double ratio = in.segmentationSigmaS / tMotion;
    u.segmentationCm = 100.0 * std::sqrt(2.0) * 15.0 * in.distanceM * ratio * ratio;

    // A motion whose peak stays within a count or so is partly invisible: a
    // minimum-jerk stroke of duration T peaking at one count covers count·T²/5.77,
    // all of which the sensor may miss.
    // The motion found in the data may be only the visible part of it, so the longer
    // of it and the button window is taken.
    if (in.resolutionMs2 > 0.0 && in.peakAccelMs2 < kVisiblePeakCounts * in.resolutionMs2) {
        const double t = std::max(tMotion, in.buttonDurationS);
        u.resolutionCm = 100.0 * in.resolutionMs2 * t * t / (10.0 / std::sqrt(3.0));
    }

    // A rest level read through a quantiser is biased towards the nearest count unless
    // noise dithers it: the bias's first harmonic has RMS q/(π√2)·exp(−2π²σ²/q²) per
    // level (σ the noise before quantisation, from the measured one by Sheppard's
    // correction). The two levels' biases differ when the tilt has moved between them,
    // and a difference ramping through the stroke leaves δ·T²/12 after ZVC.
    if (in.resolutionMs2 > 0.0) {
        const double q = in.resolutionMs2;
        const double sigma2 = std::max(0.0, in.noiseAxisMs2 * in.noiseAxisMs2 - q * q / 12.0);
        const double levelBiasMs2 = q / (std::numbers::pi * std::sqrt(2.0))
            * std::exp(-2.0 * std::numbers::pi * std::numbers::pi * sigma2 / (q * q));
        u.quantisationCm = 100.0 * std::sqrt(2.0) * levelBiasMs2 * tInt * tInt / 12.0;
    }

    totalCm = std::sqrt(u.noiseCm * u.noiseCm + u.tiltCm * u.tiltCm + u.biasCm * u.biasCm
                        + u.segmentationCm * u.segmentationCm + u.resolutionCm * u.resolutionCm
                        + u.quantisationCm * u.quantisationCm);
    return u;
}

} // namespace accelnav::dsp
