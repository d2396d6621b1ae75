#pragma once

// Applying a sensor calibration (seed §2.2.3, §3.3.1; docs/pipeline.md §3). The fitting of a
// calibration from still poses lives in calibration_fit.h.

#include "dsp/enum_names.h"
#include "dsp/types.h"

#include <optional>
#include <string>
#include <vector>

namespace accelnav::dsp {

enum class CalibrationModel {
    Identity,     ///< no calibration: raw counts are taken as g
    SixPosition,  ///< corrected = (raw − bias) / scale per axis (seed eqs. 2.5–2.6)
    Full,         ///< corrected = matrix · (raw − bias), 3×3 scale and cross-axis
};

/// One still pose that went into a calibration, kept so the fit can be recomputed.
struct CalibrationPose {
    std::string label;              ///< "x+", "y-", … or "pose 7" for free orientations
    Vec3 meanRawG = Vec3::Zero();   ///< mean raw reading over the still window, g
    double stdMg = 0.0;             ///< largest per-axis standard deviation in the window, mg
    double startS = 0.0;            ///< start of the still window in the recording, s
    double durationS = 0.0;         ///< length of the still window, s
    std::size_t sampleCount = 0;
    double residualMg = 0.0;        ///< |corrected| − gravity after the fit, mg
};

/// A calibration and the facts needed to judge whether it applies to a device.
struct Calibration {
    CalibrationModel model = CalibrationModel::Identity;
    Vec3 biasG = Vec3::Zero();
    Vec3 scale = Vec3::Ones();          ///< six-position model, g per g
    Mat3 matrix = Mat3::Identity();     ///< full model
    Vec3 misalignmentDeg = Vec3::Zero();///< seed eqs. 2.7–2.8, reported only
    double gravityG = 1.0;              ///< local gravity magnitude the fit aimed at, in g
    double residualMg = 0.0;            ///< RMS of the per-pose residuals
    std::vector<CalibrationPose> poses;
    std::string created;                ///< ISO 8601 UTC
    std::string device;
    double rangeG = 2.0;
    std::string resolutionMode;         ///< e.g. "8-bit"
    int sensorIndex = 0;
    // A 6-axis pointer (docs/formats.md §3):
    std::optional<Vec3> gyroBiasDps;     ///< gyro reading at rest, deg/s, from the still poses
    std::optional<Vec3> tipOffsetCm;     ///< sensor to tip, body frame, cm, from a pivot calibration
    std::optional<double> pivotResidualMm;///< RMS residual of that pivot fit, mm
    /// The gyro's scale errors, reading = (1 + s)·rate + bias, and the rotation vector of the
    /// accelerometer's axes from the gyro's (deg): from the turns between a 6-axis calibration's
    /// still poses (docs/pipeline.md §3.1), refined by a pivot fit (§15.1). Preset imu applies
    /// them; the accelerometer-only presets do not. Each with its 1σ, which the pivot fit takes
    /// as its prior.
    std::optional<Vec3> gyroScaleError;
    std::optional<Vec3> gyroScaleErrorSigma;
    std::optional<Vec3> accelRotationDeg;
    std::optional<Vec3> accelRotationSigmaDeg;
    /// 1σ of the fitted accelerometer bias, mg (the full model's covariance): how far the pivot
    /// fit may move the bias.
    std::optional<Vec3> biasSigmaMg;

    /// Raw reading in g to calibrated specific force in g.
    [[nodiscard]] Vec3 apply(const Vec3& rawG) const;

    /// The thesis's own calibration: Table 4.1 of the seed through eqs. 2.5–2.6.
    [[nodiscard]] static Calibration fromSeedTable41();

    /// Six-position model from the per-axis readings along (+) and against (−) gravity.
    [[nodiscard]] static Calibration fromAxisExtremes(const Vec3& plusG, const Vec3& minusG);
};

/// The models' names as calibration files and `accelnav-cli calibrate --model` spell them.
inline constexpr EnumNames<CalibrationModel, 3> kCalibrationModelNames = {{
    {CalibrationModel::Identity, "identity"},
    {CalibrationModel::SixPosition, "six-position"},
    {CalibrationModel::Full, "full"},
}};
constexpr const auto& enumNames(CalibrationModel) { return kCalibrationModelNames; }

[[nodiscard]] inline const char* toString(CalibrationModel model) { return enumName(model); }
[[nodiscard]] inline bool parseCalibrationModel(const std::string& text, CalibrationModel& out)
{
    return parseEnum(text, out);
}

} // namespace accelnav::dsp
