#pragma once

// The settings of the whole estimator pipeline and its two named presets (docs/pipeline.md §2).

#include "dsp/enum_names.h"
#include "dsp/fir_filter.h"
#include "dsp/integrator.h"
#include "dsp/rest_levels.h"
#include "dsp/rotation.h"
#include "dsp/segmentation.h"
#include "dsp/tilt.h"
#include "dsp/zvc.h"

#include <string>

namespace accelnav::dsp {

enum class Preset {
    Thesis,    ///< the seed's pipeline exactly as printed
    Improved,  ///< the default for an accelerometer: what the benchmark shows is better
    Imu,       ///< a 6-axis pointer: the error-state filter of core/dsp/inertial (docs/pipeline.md §14)
};

/// What is taken as gravity and tilt through a stroke (docs/pipeline.md §6).
enum class GravityReference {
    Nominal,        ///< tilt from the rests, interpolated; [0, 0, 1 g] subtracted (seed §3.4, §3.6)
    ObservedMeans,  ///< tilt as above; the rests' mean gravity vectors subtracted, interpolated
    ObservedTrend,  ///< a line through all rest samples gives tilt and gravity (gravity_trend.h)
    RestLevels,     ///< each rest's own level, a common drift, the turn spread over the stroke (rest_levels.h)
};

struct PipelineSettings {
    Preset preset = Preset::Improved;
    double sampleRateHz = 120.0;
    bool lowPassEnabled = true;
    FirFilter::Settings lowPass;
    SegmentationMode segmentation = SegmentationMode::Refined;
    RefineSettings refine;
    TiltEstimator::Settings tilt;
    GravityReference gravity = GravityReference::RestLevels;
    RestLevelSettings restLevels;
    double turnLinearWeight = 0.5;            ///< RestLevels: share of the turn path taken as linear in time (rest: the motion's progress)
    IntegratorKind integrator = IntegratorKind::Trapezoid;
    ZvcMode zvc = ZvcMode::Constant;
    double gravityMs2 = kStandardGravityMs2;  ///< value of 1 g used to convert g to m/s²
    double countsPerG = 64.0;                 ///< sensor resolution, for the visibility check
    double rangeG = 2.0;                      ///< full scale, for the saturation check
    double noiseDensityUgPerRtHz = 350.0;     ///< seed eq. 2.9, for the error model
    double segmentationSigmaS = 0.01;         ///< 1σ uncertainty of a refined edge
    double neighbourLagS = 0.0;               ///< left out after the last stroke's release: its motion may not be over
    double neighbourLeadS = 0.0;              ///< left out before the next stroke's press: its motion may have begun
    double refineFloorCounts = 1.0;           ///< floor of the refinement threshold, in counts of the sensor
    bool keepTraces = false;                  ///< keep per-sample traces for review plots
};

[[nodiscard]] PipelineSettings presetSettings(Preset preset, double sampleRateHz = 120.0);

/// The presets' names (docs/cli.md §2's --preset), the default first as choices list them.
inline constexpr EnumNames<Preset, 3> kPresetNames = {{
    {Preset::Improved, "improved"},
    {Preset::Thesis, "thesis"},
    {Preset::Imu, "imu"},
}};
constexpr const auto& enumNames(Preset) { return kPresetNames; }

/// The gravity references' names, as result files and settings spell them.
inline constexpr EnumNames<GravityReference, 4> kGravityReferenceNames = {{
    {GravityReference::Nominal, "nominal"},
    {GravityReference::ObservedMeans, "observed-means"},
    {GravityReference::ObservedTrend, "observed-trend"},
    {GravityReference::RestLevels, "rest-levels"},
}};
constexpr const auto& enumNames(GravityReference) { return kGravityReferenceNames; }

[[nodiscard]] inline const char* toString(Preset preset) { return enumName(preset); }
[[nodiscard]] inline const char* toString(GravityReference gravity) { return enumName(gravity); }
[[nodiscard]] inline bool parseGravityReference(const std::string& text, GravityReference& out)
{
    return parseEnum(text, out);
}
[[nodiscard]] inline bool parsePreset(const std::string& text, Preset& out) { return parseEnum(text, out); }

} // namespace accelnav::dsp
