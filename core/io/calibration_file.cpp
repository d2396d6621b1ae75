#include "io/calibration_file.h"

#include "io/file_io.h"
#include "io/json_fields.h"
#include "io/text_fields.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace accelnav::io {

namespace {

// A calibration matrix is near the identity (scale errors of a few per cent), so its
// determinant is near 1; one this small maps distinct readings onto nearly the same one.
constexpr double kMinAbsDeterminant = 1e-6;
constexpr double kMaxGyroScaleError = 0.5;   ///< a gyro reading 50 % off its rate is no calibrated gyro
constexpr double kMaxAccelRotationDeg = 20.0;

[[nodiscard]] std::optional<FileError> refuse(FileErrorKind kind, const std::string& name, std::string reason)
{
    return makeFileError(kind, name, 0, std::move(reason));
}

[[nodiscard]] std::optional<FileError> requireFinite(double value, const std::string& name, const std::string& field)
{
    if (std::isfinite(value))
        return std::nullopt;
    return refuse(FileErrorKind::NonFinite, name, doubleQuoted(field) + " is not finite");
}

[[nodiscard]] std::optional<FileError> requirePositive(double value, const std::string& name, const std::string& field,
                                                       bool allowZero)
{
    if (std::optional<FileError> problem = requireFinite(value, name, field))
        return problem;
    if (value > 0.0 || (allowZero && value == 0.0))
        return std::nullopt;
    return refuse(FileErrorKind::InvalidValue, name,
                  doubleQuoted(field) + " must be " + (allowZero ? "zero or positive" : "positive") + ", found "
                      + json::formatNumber(value));
}

/// 1-based line of the first occurrence of "key" in the document, 0 when it is not there.
[[nodiscard]] std::int64_t lineOfKey(const QByteArray& bytes, const std::string& key)
{
    const qsizetype at = bytes.indexOf(QByteArray::fromStdString(doubleQuoted(key)));
    if (at < 0)
        return 0;
    return 1 + static_cast<std::int64_t>(std::count(bytes.cbegin(), bytes.cbegin() + at, '\n'));
}

/// The key and the reason when the gyro scale or accelerometer rotation is out of range (the
/// fits hold them within a few % and a few degrees, their priors; far beyond, the file is not
/// a calibration of a working pointer), or a 1σ of them or of the bias is negative.
[[nodiscard]] std::optional<std::pair<const char*, std::string>> pointerCorrectionProblem(const dsp::Calibration& calibration)
{
    if (calibration.gyroScaleError && !(calibration.gyroScaleError->cwiseAbs().maxCoeff() <= kMaxGyroScaleError))
        return std::pair{"gyro_scale_error", std::string("\"gyro_scale_error\" must be finite and within ±0.5")};
    if (calibration.accelRotationDeg && !(calibration.accelRotationDeg->norm() <= kMaxAccelRotationDeg))
        return std::pair{"accel_rotation_deg", std::string("\"accel_rotation_deg\" must be finite and under 20°")};
    // A 1σ is zero or positive; NaN fails both comparisons.
    const std::array<std::pair<const char*, const std::optional<dsp::Vec3>*>, 3> sigmas = {
        {{"gyro_scale_error_sigma", &calibration.gyroScaleErrorSigma},
         {"accel_rotation_sigma_deg", &calibration.accelRotationSigmaDeg},
         {"bias_sigma_mg", &calibration.biasSigmaMg}}};
    for (const auto& [key, sigma] : sigmas)
        if (*sigma && !((*sigma)->minCoeff() >= 0.0 && (*sigma)->allFinite()))
            return std::pair{key, "\"" + std::string(key) + "\" must be finite and zero or positive"};
    return std::nullopt;
}

/// A 6-axis pointer's fields (docs/formats.md §3): each read only when present, and a
/// problem names the line of its key.
[[nodiscard]] std::optional<FileError> readPointerFields(const QJsonObject& root, const QByteArray& bytes,
                                                         const std::string& name, dsp::Calibration& calibration)
{
    const auto located = [&](json::FieldReader& read, const char* key) {
        FileError error = *read.error();
        error.line = lineOfKey(bytes, key);
        return error;
    };
    const std::array<std::pair<const char*, std::optional<dsp::Vec3>*>, 7> vectors = {
        {{"gyro_bias_dps", &calibration.gyroBiasDps},
         {"tip_offset_cm", &calibration.tipOffsetCm},
         {"gyro_scale_error", &calibration.gyroScaleError},
         {"gyro_scale_error_sigma", &calibration.gyroScaleErrorSigma},
         {"accel_rotation_deg", &calibration.accelRotationDeg},
         {"accel_rotation_sigma_deg", &calibration.accelRotationSigmaDeg},
         {"bias_sigma_mg", &calibration.biasSigmaMg}}};
    for (const auto& [key, field] : vectors) {
        if (!root.contains(QLatin1String(key)))
            continue;
        json::FieldReader read(name);
        dsp::Vec3 value = dsp::Vec3::Zero();
        if (!read.vec3(root, "", key, value, json::Need::Required))
            return located(read, key);
        *field = value;
    }
    if (root.contains(QLatin1String("pivot_residual_mm"))) {
        json::FieldReader read(name);
        double value = 0.0;
        if (!read.number(root, "", "pivot_residual_mm", value, json::Need::Required)
            || !read.positive("", "pivot_residual_mm", value, true))
            return located(read, "pivot_residual_mm");
        calibration.pivotResidualMm = value;
    }
    if (const auto problem = pointerCorrectionProblem(calibration))
        return makeFileError(FileErrorKind::InvalidValue, name, lineOfKey(bytes, problem->first), problem->second);
    return std::nullopt;
}

} // namespace

std::optional<FileError> validateCalibration(const dsp::Calibration& calibration, const std::string& name)
{
    // An identity model carries nothing but a 6-axis sensor's own fields (a tip found by
    // `pivot`, a foot's accelerometer rotation found by `closed-walk`, without an accelerometer
    // calibration); on its own it is no calibration.
    const bool sensorOnly = calibration.tipOffsetCm.has_value() || calibration.gyroBiasDps.has_value()
        || calibration.accelRotationDeg.has_value();
    if (calibration.model == dsp::CalibrationModel::Identity && !sensorOnly)
        return refuse(FileErrorKind::InvalidValue, name,
                      "model \"identity\" is not a calibration (expected \"six-position\" or \"full\")");
    if (calibration.gyroBiasDps && !calibration.gyroBiasDps->allFinite())
        return refuse(FileErrorKind::NonFinite, name, "\"gyro_bias_dps\" is not finite");
    if (calibration.tipOffsetCm && !calibration.tipOffsetCm->allFinite())
        return refuse(FileErrorKind::NonFinite, name, "\"tip_offset_cm\" is not finite");
    if (const auto problem = pointerCorrectionProblem(calibration))
        return refuse(FileErrorKind::InvalidValue, name, problem->second);
    if (calibration.pivotResidualMm) {
        if (std::optional<FileError> problem =
                requirePositive(*calibration.pivotResidualMm, name, "pivot_residual_mm", true))
            return problem;
    }
    if (!calibration.biasG.allFinite())
        return refuse(FileErrorKind::NonFinite, name, "\"bias_g\" is not finite");
    if (calibration.model != dsp::CalibrationModel::Full) {
        // seed eq. 2.6: corrected = (raw − bias) / scale, so scale must be usable as a divisor.
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            if (std::optional<FileError> problem = requirePositive(
                    calibration.scale[axis], name, "scale[" + std::to_string(axis) + "]", false))
                return problem;
        }
    } else {
        if (!calibration.scale.allFinite())
            return refuse(FileErrorKind::NonFinite, name, "\"scale\" is not finite");
        if (!calibration.matrix.allFinite())
            return refuse(FileErrorKind::NonFinite, name, "\"matrix\" is not finite");
        const double determinant = calibration.matrix.determinant();
        if (!(std::abs(determinant) >= kMinAbsDeterminant))
            return refuse(FileErrorKind::SingularMatrix, name,
                          "\"matrix\" is singular (determinant " + json::formatNumber(determinant) + ")");
    }
    if (!calibration.misalignmentDeg.allFinite())
        return refuse(FileErrorKind::NonFinite, name, "\"misalignment_deg\" is not finite");
    if (std::optional<FileError> problem = requirePositive(calibration.gravityG, name, "gravity_g", false))
        return problem;
    if (std::optional<FileError> problem = requirePositive(calibration.residualMg, name, "residual_mg", true))
        return problem;
    if (std::optional<FileError> problem = requirePositive(calibration.rangeG, name, "range_g", false))
        return problem;
    if (calibration.sensorIndex < 0 || calibration.sensorIndex > 15)
        return refuse(FileErrorKind::InvalidValue, name,
                      "\"sensor_index\" must be from 0 to 15, found " + std::to_string(calibration.sensorIndex));
    for (std::size_t i = 0; i < calibration.poses.size(); ++i) {
        const dsp::CalibrationPose& pose = calibration.poses[i];
        const std::string path = "poses[" + std::to_string(i) + "].";
        if (!pose.meanRawG.allFinite())
            return refuse(FileErrorKind::NonFinite, name, doubleQuoted(path + "mean_raw_g") + " is not finite");
        if (std::optional<FileError> problem = requirePositive(pose.stdMg, name, path + "std_mg", true))
            return problem;
        if (std::optional<FileError> problem = requireFinite(pose.startS, name, path + "start_s"))
            return problem;
        if (std::optional<FileError> problem = requirePositive(pose.durationS, name, path + "duration_s", true))
            return problem;
        if (std::optional<FileError> problem = requireFinite(pose.residualMg, name, path + "residual_mg"))
            return problem;
    }
    return std::nullopt;
}

std::optional<FileError> calibrationToJson(const dsp::Calibration& calibration, QByteArray& json,
                                           const std::string& name)
{
    if (std::optional<FileError> problem = validateCalibration(calibration, name))
        return problem;
    json::TextWriter out;
    out.beginObject();
    out.field("format", kCalibrationFormat);
    out.field("version", kCalibrationVersion);
    out.field("model", dsp::toString(calibration.model));
    out.key("bias_g");
    out.numbers(calibration.biasG);
    out.key("scale");
    out.numbers(calibration.scale);
    if (calibration.model == dsp::CalibrationModel::Full) {
        out.key("matrix");
        out.numbers(calibration.matrix);
    }
    out.key("misalignment_deg");
    out.numbers(calibration.misalignmentDeg);
    out.field("gravity_g", calibration.gravityG);
    out.field("residual_mg", calibration.residualMg);
    out.key("poses");
    out.beginArray();
    for (const dsp::CalibrationPose& pose : calibration.poses) {
        out.beginObject(true);
        out.field("label", pose.label);
        out.key("mean_raw_g");
        out.numbers(pose.meanRawG);
        out.field("std_mg", pose.stdMg);
        out.field("start_s", pose.startS);
        out.field("duration_s", pose.durationS);
        out.field("samples", static_cast<std::int64_t>(pose.sampleCount));
        out.field("residual_mg", pose.residualMg);
        out.endObject();
    }
    out.endArray();
    out.field("created", calibration.created);
    out.field("device", calibration.device);
    out.field("range_g", calibration.rangeG);
    out.field("resolution_mode", calibration.resolutionMode);
    out.field("sensor_index", calibration.sensorIndex);
    // A 6-axis pointer's fields, each only when present (docs/formats.md §3).
    const auto vectorIfPresent = [&out](const char* key, const std::optional<dsp::Vec3>& value) {
        if (value) {
            out.key(key);
            out.numbers(*value);
        }
    };
    vectorIfPresent("gyro_bias_dps", calibration.gyroBiasDps);
    vectorIfPresent("tip_offset_cm", calibration.tipOffsetCm);
    if (calibration.pivotResidualMm)
        out.field("pivot_residual_mm", *calibration.pivotResidualMm);
    vectorIfPresent("gyro_scale_error", calibration.gyroScaleError);
    vectorIfPresent("gyro_scale_error_sigma", calibration.gyroScaleErrorSigma);
    vectorIfPresent("accel_rotation_deg", calibration.accelRotationDeg);
    vectorIfPresent("accel_rotation_sigma_deg", calibration.accelRotationSigmaDeg);
    vectorIfPresent("bias_sigma_mg", calibration.biasSigmaMg);
    out.endObject();
    json = QByteArray::fromStdString(out.text() + "\n");
    return std::nullopt;
}

std::optional<FileError> writeCalibration(const std::string& path, const dsp::Calibration& calibration)
{
    QByteArray json;
    if (std::optional<FileError> problem = calibrationToJson(calibration, json, path))
        return problem;
    return writeFileBytes(path, json);
}

std::optional<FileError> parseCalibration(const QByteArray& bytes, const std::string& name, dsp::Calibration& out)
{
    QJsonObject root;
    if (std::optional<FileError> problem = json::parseObject(bytes, name, root))
        return problem;
    json::FieldReader read(name);
    if (!read.formatAndVersion(root, kCalibrationFormat, kCalibrationVersion))
        return read.error();

    dsp::Calibration calibration;
    std::string model;
    if (!read.string(root, "", "model", model, json::Need::Required))
        return read.error();
    const bool sensorOnly = root.contains(QLatin1String("tip_offset_cm")) || root.contains(QLatin1String("gyro_bias_dps"))
        || root.contains(QLatin1String("accel_rotation_deg"));
    if (model == dsp::toString(dsp::CalibrationModel::Identity) && !sensorOnly)
        return refuse(FileErrorKind::InvalidValue, name,
                      "model \"identity\" is not a calibration (expected \"six-position\" or \"full\")");
    if (!dsp::parseCalibrationModel(model, calibration.model))
        return refuse(FileErrorKind::InvalidValue, name,
                      "model must be \"six-position\" or \"full\", found " + doubleQuoted(model));
    const bool full = calibration.model == dsp::CalibrationModel::Full;

    read.vec3(root, "", "bias_g", calibration.biasG, json::Need::Required);
    read.vec3(root, "", "scale", calibration.scale, full ? json::Need::Optional : json::Need::Required);
    read.mat3(root, "", "matrix", calibration.matrix, full ? json::Need::Required : json::Need::Optional);
    read.vec3(root, "", "misalignment_deg", calibration.misalignmentDeg, json::Need::Optional);
    read.number(root, "", "gravity_g", calibration.gravityG, json::Need::Optional);
    read.number(root, "", "residual_mg", calibration.residualMg, json::Need::Optional);
    read.string(root, "", "created", calibration.created, json::Need::Optional);
    read.string(root, "", "device", calibration.device, json::Need::Optional);
    read.number(root, "", "range_g", calibration.rangeG, json::Need::Optional);
    read.string(root, "", "resolution_mode", calibration.resolutionMode, json::Need::Optional);
    std::int64_t sensorIndex = 0;
    if (read.integer(root, "", "sensor_index", sensorIndex, json::Need::Optional, 0, 15))
        calibration.sensorIndex = static_cast<int>(sensorIndex);

    QJsonArray poses;
    read.array(root, "", "poses", poses, json::Need::Optional);
    for (qsizetype i = 0; i < poses.size() && read.ok(); ++i) {
        const std::string path = "poses[" + std::to_string(i) + "]";
        if (!poses.at(i).isObject()) {
            read.fail(FileErrorKind::WrongType, doubleQuoted(path) + " must be an object");
            break;
        }
        const QJsonObject item = poses.at(i).toObject();
        dsp::CalibrationPose pose;
        read.string(item, path, "label", pose.label, json::Need::Required);
        read.vec3(item, path, "mean_raw_g", pose.meanRawG, json::Need::Required);
        read.number(item, path, "std_mg", pose.stdMg, json::Need::Optional);
        read.number(item, path, "start_s", pose.startS, json::Need::Optional);
        read.number(item, path, "duration_s", pose.durationS, json::Need::Optional);
        std::int64_t samples = 0;
        if (read.integer(item, path, "samples", samples, json::Need::Optional, 0,
                         std::numeric_limits<std::int64_t>::max()))
            pose.sampleCount = static_cast<std::size_t>(samples);
        read.number(item, path, "residual_mg", pose.residualMg, json::Need::Optional);
        calibration.poses.push_back(std::move(pose));
    }
    if (!read.ok())
        return read.error();
    if (std::optional<FileError> problem = readPointerFields(root, bytes, name, calibration))
        return problem;
    if (std::optional<FileError> problem = validateCalibration(calibration, name))
        return problem;
    out = std::move(calibration);
    return std::nullopt;
}

std::optional<FileError> readCalibration(const std::string& path, dsp::Calibration& out)
{
    QByteArray bytes;
    if (std::optional<FileError> problem = readFileBytes(path, kCalibrationMaxBytes, bytes))
        return problem;
    return parseCalibration(bytes, path, out);
}

} // namespace accelnav::io
