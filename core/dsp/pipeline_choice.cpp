#include "dsp/pipeline_choice.h"

#include <string_view>

namespace accelnav::dsp {

namespace {

/// Reads one value of an enum by its name into out; false if it names none.
template <typename Enum>
bool parseOverride(std::string_view text, std::optional<Enum>& out)
{
    const std::optional<Enum> value = enumFromName<Enum>(text);
    if (value)
        out = value;
    return value.has_value();
}

bool applyOverride(std::string_view part, PipelineChoice& choice, std::string& error)
{
    const std::size_t eq = part.find('=');
    const std::string_view key = part.substr(0, eq);
    const std::string_view value = eq == std::string_view::npos ? std::string_view{} : part.substr(eq + 1);
    auto refuse = [&](const std::string& allowed) {
        error = "'" + std::string(value) + "' is not a " + std::string(key) + " (" + allowed + ")";
        return false;
    };
    if (key == "integrator")
        return parseOverride(value, choice.integrator) || refuse(enumChoices<IntegratorKind>());
    if (key == "segmentation")
        return parseOverride(value, choice.segmentation) || refuse(enumChoices<SegmentationMode>());
    if (key == "zvc")
        return parseOverride(value, choice.zvc) || refuse(enumChoices<ZvcMode>());
    error = "'" + std::string(part) + "' is not integrator=, segmentation= or zvc=";
    return false;
}

} // namespace

PipelineSettings PipelineChoice::settingsFor(double sampleRateHz, double rangeG) const
{
    PipelineSettings s = presetSettings(preset, sampleRateHz);
    if (integrator)
        s.integrator = *integrator;
    if (segmentation)
        s.segmentation = *segmentation;
    if (zvc)
        s.zvc = *zvc;
    if (rangeG > 0.0)
        s.rangeG = rangeG;
    return s;
}

std::string PipelineChoice::spec() const
{
    std::string text = toString(preset);
    if (integrator)
        text += std::string(",integrator=") + toString(*integrator);
    if (segmentation)
        text += std::string(",segmentation=") + toString(*segmentation);
    if (zvc)
        text += std::string(",zvc=") + toString(*zvc);
    return text;
}

std::optional<PipelineChoice> parsePipelineChoice(const std::string& spec, std::string& error)
{
    PipelineChoice choice;
    const std::string_view text = spec;
    const std::size_t comma = text.find(',');
    const std::string preset(text.substr(0, comma));
    if (!parsePreset(preset, choice.preset)) {
        error = "'" + preset + "' is not a preset (" + enumChoices<Preset>() + ")";
        return std::nullopt;
    }
    for (std::size_t from = comma; from != std::string_view::npos;) {
        const std::size_t next = text.find(',', from + 1);
        const std::string_view part = text.substr(from + 1, next == std::string_view::npos ? next : next - from - 1);
        if (!applyOverride(part, choice, error))
            return std::nullopt;
        from = next;
    }
    return choice;
}

} // namespace accelnav::dsp
