#pragma once

// A pipeline as a user names it: a preset and what is changed from it, written as a
// spec such as "thesis,integrator=trapezoid" (docs/cli.md §2's --preset/--integrator/
// --segmentation/--zvc, and accelnav-cli report's --config). The one place where a
// preset and its overrides become PipelineSettings, so the command line, the review
// and the report compute the same.

#include "dsp/integrator.h"
#include "dsp/pipeline_settings.h"
#include "dsp/segmentation.h"
#include "dsp/zvc.h"

#include <optional>
#include <string>

namespace accelnav::dsp {

struct PipelineChoice {
    Preset preset = Preset::Improved;
    std::optional<IntegratorKind> integrator;
    std::optional<SegmentationMode> segmentation;
    std::optional<ZvcMode> zvc;

    /// The preset's settings with the overrides applied; rangeG ≤ 0 keeps the preset's range.
    [[nodiscard]] PipelineSettings settingsFor(double sampleRateHz, double rangeG) const;
    /// "improved", "thesis,integrator=trapezoid,zvc=linear": parsePipelineChoice reads it back.
    [[nodiscard]] std::string spec() const;

    friend bool operator==(const PipelineChoice&, const PipelineChoice&) = default;
};

/// Reads a spec: a preset name, then comma-separated key=value overrides (integrator,
/// segmentation, zvc). On failure error says which part is wrong and what is allowed.
[[nodiscard]] std::optional<PipelineChoice> parsePipelineChoice(const std::string& spec, std::string& error);

} // namespace accelnav::dsp
