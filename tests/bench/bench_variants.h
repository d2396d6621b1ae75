#pragma once

// The presets and variants every accuracy benchmark compares (bench_accuracy on the
// simulated families, bench_sessions on recorded or independently simulated sessions).

#include "dsp/pipeline_settings.h"

#include <functional>
#include <string>
#include <vector>

namespace accelnav::bench {

struct Variant {
    std::string name;
    dsp::PipelineSettings settings;
};

/// Each variant is a preset with one stage changed, to show what that stage is worth.
inline std::vector<Variant> variants()
{
    auto variant = [](const char* name, dsp::Preset preset, const std::function<void(dsp::PipelineSettings&)>& change) {
        dsp::PipelineSettings v = dsp::presetSettings(preset);
        change(v);
        return Variant{name, v};
    };
    const auto same = [](dsp::PipelineSettings&) {};
    return {
        variant("improved", dsp::Preset::Improved, same),
        variant("thesis", dsp::Preset::Thesis, same),
        variant("thesis, refined, trapezoid", dsp::Preset::Thesis,
                [](dsp::PipelineSettings& v) {
                    v.segmentation = dsp::SegmentationMode::Refined;
                    v.integrator = dsp::IntegratorKind::Trapezoid;
                }),
        variant("improved, one gravity line (before)", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) {
                    v.gravity = dsp::GravityReference::ObservedTrend;
                    v.zvc = dsp::ZvcMode::LinearDrift;
                }),
        variant("improved, rest means", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) { v.gravity = dsp::GravityReference::ObservedMeans; }),
        variant("improved, turn linear", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.turnLinearWeight = 1.0; }),
        variant("improved, turn with progress", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.turnLinearWeight = 0.0; }),
        variant("improved, two levels always", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.restLevels.compareWithLine = false; }),
        variant("improved, line weighed by AIC", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.restLevels.complexityPerUnknown = 2.0; }),
        variant("improved, line weighed by BIC", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.restLevels.complexityPerUnknown = 0.0; }),
        variant("improved, rests of 1 s", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.refine.restUseS = 1.0; }),
        variant("improved, padding 0.1 s", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.refine.paddingS = 0.1; }),
        variant("improved, neighbours kept", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) {
                    v.neighbourLagS = 0.0;
                    v.neighbourLeadS = 0.0;
                }),
        variant("improved, button window", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) { v.segmentation = dsp::SegmentationMode::Button; }),
        variant("improved, no widened fallback", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) {
                    v.refine.fallbackLeadS = 0.0;
                    v.refine.fallbackLagS = 0.0;
                }),
        variant("improved, no faint pass", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.refine.faintSmoothingS = 0.0; }),
        variant("improved, ZVC eq. 5.36", dsp::Preset::Improved, [](dsp::PipelineSettings& v) { v.zvc = dsp::ZvcMode::LinearDrift; }),
        variant("improved, auto (no button)", dsp::Preset::Improved,
                [](dsp::PipelineSettings& v) { v.segmentation = dsp::SegmentationMode::Auto; }),
    };
}

} // namespace accelnav::bench
