#pragma once

// The verdict on a calibration fit (seed §3.3.1; docs/pipeline.md §3): the checks that refuse a
// fitted model or warn about it, kept apart from the numerics that produce it
// (calibration_solver.h). Internal to the calibration fit: callers use
// fitCalibration and read CalibrationFitResult::verdict.

#include "dsp/calibration_fit.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace accelnav::dsp::detail {

inline constexpr std::array<const char*, 6> kAxisLabels = {"x+", "x-", "y+", "y-", "z+", "z-"};
inline constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

void refuse(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label = {});
void warn(CalibrationFitResult& result, FindingCode issue, std::string message, std::string label = {});

/// Angle between a reading and the line of an axis (sign ignored), deg.
[[nodiscard]] double angleToAxisLineDeg(const Vec3& reading, int axis);

/// False, with the reason, when the poses cannot be fitted at all.
[[nodiscard]] bool inputAccepted(const std::vector<CalibrationPose>& poses, const CalibrationFitSettings& settings,
                                 CalibrationFitResult& result);
void checkStillness(const std::vector<CalibrationPose>& poses, double maxStdMg, CalibrationFitResult& result);
void warnFarFromAxis(const std::vector<CalibrationPose>& poses, const Calibration& calibration, double warnDeg,
                     CalibrationFitResult& result);
/// Full model: false, with the reasons, when the fit in result.fit cannot be trusted.
[[nodiscard]] bool fullModelDetermined(const Calibration& model, const CalibrationFitSettings& settings,
                                       CalibrationFitResult& result);
void warnLowRedundancy(std::size_t n, const CalibrationFitSettings& settings, CalibrationFitResult& result);
void checkInversion(const std::vector<CalibrationPose>& poses, const Calibration& calibration,
                    const Calibration* sixPosition, CalibrationFitResult& result);
void checkScales(const Calibration& calibration, const CalibrationFitSettings& settings, CalibrationFitResult& result);
/// Per-pose and RMS residuals into result.calibration, refused when too large.
void fillResiduals(const CalibrationFitSettings& settings, CalibrationFitResult& result);
/// Adds to each MissingPose reason how long that direction was held, if at all.
void explainMissingPoses(CalibrationFitResult& result, double holdS);

} // namespace accelnav::dsp::detail
