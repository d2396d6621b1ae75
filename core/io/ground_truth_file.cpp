#include "io/ground_truth_file.h"

#include "io/file_io.h"
#include "io/json_fields.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>

namespace accelnav::io {

namespace {

using SettingsMember = double dsp::SimulatorSettings::*;

/// The simulator's real-valued settings under their file names.
constexpr std::array<std::pair<std::string_view, SettingsMember>, 25> kSettingsFields = {{
    {"sample_rate_hz", &dsp::SimulatorSettings::sampleRateHz},
    {"length_cm", &dsp::SimulatorSettings::lengthCm},
    {"length_sd_cm", &dsp::SimulatorSettings::lengthSdCm},
    {"direction_deg", &dsp::SimulatorSettings::directionDeg},
    {"direction_sd_deg", &dsp::SimulatorSettings::directionSdDeg},
    {"duration_mean_s", &dsp::SimulatorSettings::durationMeanS},
    {"duration_sd_s", &dsp::SimulatorSettings::durationSdS},
    {"duration_min_s", &dsp::SimulatorSettings::durationMinS},
    {"duration_max_s", &dsp::SimulatorSettings::durationMaxS},
    {"rest_before_s", &dsp::SimulatorSettings::restBeforeS},
    {"rest_after_s", &dsp::SimulatorSettings::restAfterS},
    {"rest_jitter_s", &dsp::SimulatorSettings::restJitterS},
    {"tilt_start_deg", &dsp::SimulatorSettings::tiltStartDeg},
    {"tilt_drift_deg_per_s", &dsp::SimulatorSettings::tiltDriftDegPerS},
    {"bias_max_g", &dsp::SimulatorSettings::biasMaxG},
    {"scale_error_max", &dsp::SimulatorSettings::scaleErrorMax},
    {"cross_axis_max", &dsp::SimulatorSettings::crossAxisMax},
    {"noise_mg", &dsp::SimulatorSettings::noiseMg},
    {"counts_per_g", &dsp::SimulatorSettings::countsPerG},
    {"range_g", &dsp::SimulatorSettings::rangeG},
    {"press_lag_mean_s", &dsp::SimulatorSettings::pressLagMeanS},
    {"press_lag_sd_s", &dsp::SimulatorSettings::pressLagSdS},
    {"release_lag_mean_s", &dsp::SimulatorSettings::releaseLagMeanS},
    {"release_lag_sd_s", &dsp::SimulatorSettings::releaseLagSdS},
    {"lag_max_s", &dsp::SimulatorSettings::lagMaxS},
}};

/// JSON numbers are exact integers only up to int64 in Qt; larger seeds go as strings.
void writeSeed(json::TextWriter& out, std::uint64_t seed)
{
    if (seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        out.value(static_cast<std::int64_t>(seed));
    else
        out.value(std::to_string(seed));
}

bool readSeed(json::FieldReader& read, const QJsonObject& object, const std::string& path, std::uint64_t& out)
{
    const QJsonValue value = object.value(QStringLiteral("seed"));
    std::string where = "\"";
    where += json::FieldReader::join(path, "seed");
    where += '"';
    if (value.isUndefined())
        return read.fail(FileErrorKind::MissingField, "missing field " + where);
    if (value.isString()) {
        const std::string text = value.toString().toStdString();
        std::uint64_t seed = 0;
        const std::from_chars_result result = std::from_chars(text.data(), text.data() + text.size(), seed);
        if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
            return read.fail(FileErrorKind::WrongType, where + " must be a non-negative integer");
        out = seed;
        return true;
    }
    std::int64_t seed = 0;
    if (!read.integer(object, path, "seed", seed, json::Need::Required, 0, std::numeric_limits<std::int64_t>::max()))
        return false;
    out = static_cast<std::uint64_t>(seed);
    return true;
}

void writeSettings(json::TextWriter& out, const dsp::SimulatorSettings& settings)
{
    out.beginObject();
    out.key("seed");
    writeSeed(out, settings.seed);
    out.field("strokes", settings.strokes);
    for (const auto& [name, member] : kSettingsFields) {
        out.key(name);
        out.value(settings.*member);
    }
    out.endObject();
}

bool readSettings(json::FieldReader& read, const QJsonObject& object, dsp::SimulatorSettings& out)
{
    // Every field is optional: a file from a build with fewer settings keeps the defaults.
    const std::string path = "settings";
    if (object.contains(QStringLiteral("seed")) && !readSeed(read, object, path, out.seed))
        return false;
    std::int64_t strokes = out.strokes;
    if (read.integer(object, path, "strokes", strokes, json::Need::Optional, 0, std::numeric_limits<int>::max()))
        out.strokes = static_cast<int>(strokes);
    for (const auto& [name, member] : kSettingsFields)
        read.number(object, path, name, out.*member, json::Need::Optional);
    return read.ok();
}

/// A unit quaternion as [w, x, y, z].
void writeQuaternion(json::TextWriter& out, const Eigen::Quaterniond& q)
{
    out.beginArray(true);
    out.value(q.w());
    out.value(q.x());
    out.value(q.y());
    out.value(q.z());
    out.endArray();
}

/// Reads [w, x, y, z] at key when present: four finite numbers of unit norm (to 1e-6).
bool readQuaternion(json::FieldReader& read, const QJsonObject& object, const std::string& path, std::string_view key,
                    std::optional<Eigen::Quaterniond>& out)
{
    if (!object.contains(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size()))))
        return read.ok();
    QJsonArray values;
    if (!read.array(object, path, key, values, json::Need::Required))
        return false;
    const std::string where = "\"" + json::FieldReader::join(path, key) + "\"";
    if (values.size() != 4)
        return read.fail(FileErrorKind::WrongType, where + " must be 4 numbers [w, x, y, z]");
    double wxyz[4] = {};
    for (qsizetype i = 0; i < 4; ++i) {
        if (!values.at(i).isDouble() || !std::isfinite(values.at(i).toDouble()))
            return read.fail(FileErrorKind::WrongType, where + " must be 4 finite numbers [w, x, y, z]");
        wxyz[i] = values.at(i).toDouble();
    }
    const Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    if (std::abs(q.norm() - 1.0) > 1.0e-6)
        return read.fail(FileErrorKind::InvalidValue, where + " must be a unit quaternion");
    out = q;
    return true;
}

void writeImu(json::TextWriter& out, const GroundTruthImu& imu)
{
    out.beginObject();
    out.key("gyro_bias_dps");
    out.numbers(imu.gyro.biasDps);
    out.key("gyro_scale_matrix");
    out.numbers(imu.gyro.scaleMatrix);
    out.key("tip_offset_cm");
    out.numbers(imu.tipOffsetCm);
    out.key("orientation_start");
    writeQuaternion(out, imu.orientationStart);
    out.endObject();
}

bool readImu(json::FieldReader& read, const QJsonObject& object, GroundTruthImu& out)
{
    const std::string path = "imu";
    read.vec3(object, path, "gyro_bias_dps", out.gyro.biasDps, json::Need::Required);
    read.mat3(object, path, "gyro_scale_matrix", out.gyro.scaleMatrix, json::Need::Required);
    read.vec3(object, path, "tip_offset_cm", out.tipOffsetCm, json::Need::Required);
    std::optional<Eigen::Quaterniond> start;
    if (!object.contains(QStringLiteral("orientation_start")))
        return read.fail(FileErrorKind::MissingField, "missing field \"imu.orientation_start\"");
    if (readQuaternion(read, object, path, "orientation_start", start) && start)
        out.orientationStart = *start;
    return read.ok();
}

} // namespace

GroundTruth groundTruthOf(const dsp::ImuPointerSimulator& simulator)
{
    GroundTruth truth;
    truth.seed = simulator.settings().base.seed;
    truth.sampleRateHz = simulator.settings().base.sampleRateHz;
    truth.device = simulator.device();
    truth.strokes = simulator.strokes();
    truth.settings = simulator.settings().base;
    GroundTruthImu imu;
    imu.gyro = simulator.gyro();
    imu.tipOffsetCm = simulator.tipOffsetCm();
    imu.orientationStart = simulator.orientationAtStart();
    truth.imu = imu;
    return truth;
}

GroundTruth groundTruthOf(const dsp::PointerSimulator& simulator)
{
    GroundTruth truth;
    truth.seed = simulator.settings().seed;
    truth.sampleRateHz = simulator.settings().sampleRateHz;
    truth.device = simulator.device();
    truth.strokes = simulator.strokes();
    truth.settings = simulator.settings();
    return truth;
}

std::optional<FileError> groundTruthToJson(const GroundTruth& truth, QByteArray& json, const std::string& name)
{
    if (!(truth.sampleRateHz > 0.0) || !std::isfinite(truth.sampleRateHz))
        return makeFileError(FileErrorKind::InvalidValue, name, 0, "\"sample_rate_hz\" must be positive");
    if (!truth.device.biasG.allFinite() || !truth.device.sensorMatrix.allFinite())
        return makeFileError(FileErrorKind::NonFinite, name, 0, "\"device\" is not finite");
    if (truth.imu && (!truth.imu->gyro.biasDps.allFinite() || !truth.imu->gyro.scaleMatrix.allFinite()
                      || !truth.imu->tipOffsetCm.allFinite() || !truth.imu->orientationStart.coeffs().allFinite()))
        return makeFileError(FileErrorKind::NonFinite, name, 0, "\"imu\" is not finite");

    json::TextWriter out;
    out.beginObject();
    out.field("format", kGroundTruthFormat);
    out.field("version", kGroundTruthVersion);
    out.key("seed");
    writeSeed(out, truth.seed);
    out.field("sample_rate_hz", truth.sampleRateHz);
    out.key("device");
    out.beginObject();
    out.key("bias_g");
    out.numbers(truth.device.biasG);
    out.key("sensor_matrix");
    out.numbers(truth.device.sensorMatrix);
    out.endObject();
    if (truth.settings) {
        out.key("settings");
        writeSettings(out, *truth.settings);
    }
    if (truth.imu) {
        out.key("imu");
        writeImu(out, *truth.imu);
    }
    out.key("strokes");
    out.beginArray();
    for (const dsp::GroundTruthStroke& stroke : truth.strokes) {
        out.beginObject(true);
        out.field("index", stroke.index);
        out.field("motion_start_s", stroke.motionStartS);
        out.field("motion_end_s", stroke.motionEndS);
        out.field("press_s", stroke.pressS);
        out.field("release_s", stroke.releaseS);
        out.key("displacement_cm");
        out.numbers(stroke.displacementCm);
        out.field("length_cm", stroke.lengthCm);
        out.field("peak_accel_g", stroke.peakAccelG);
        if (stroke.tipEndCm) {
            out.key("tip_end_cm");
            out.numbers(*stroke.tipEndCm);
        }
        if (stroke.headingEndDeg)
            out.field("heading_end_deg", *stroke.headingEndDeg);
        if (stroke.orientationEnd) {
            out.key("orientation_end");
            writeQuaternion(out, *stroke.orientationEnd);
        }
        out.endObject();
    }
    out.endArray();
    out.endObject();
    json = QByteArray::fromStdString(out.text() + "\n");
    return std::nullopt;
}

std::optional<FileError> writeGroundTruth(const std::string& path, const GroundTruth& truth)
{
    QByteArray json;
    if (std::optional<FileError> problem = groundTruthToJson(truth, json, path))
        return problem;
    return writeFileBytes(path, json);
}

std::optional<FileError> parseGroundTruth(const QByteArray& bytes, const std::string& name, GroundTruth& out)
{
    QJsonObject root;
    if (std::optional<FileError> problem = json::parseObject(bytes, name, root))
        return problem;
    json::FieldReader read(name);
    if (!read.formatAndVersion(root, kGroundTruthFormat, kGroundTruthVersion))
        return read.error();

    GroundTruth truth;
    if (!readSeed(read, root, "", truth.seed))
        return read.error();
    if (read.number(root, "", "sample_rate_hz", truth.sampleRateHz, json::Need::Required))
        read.positive("", "sample_rate_hz", truth.sampleRateHz);
    QJsonObject device;
    if (read.object(root, "", "device", device, json::Need::Required)) {
        read.vec3(device, "device", "bias_g", truth.device.biasG, json::Need::Required);
        read.mat3(device, "device", "sensor_matrix", truth.device.sensorMatrix, json::Need::Required);
    }
    QJsonObject settings;
    if (read.object(root, "", "settings", settings, json::Need::Optional) && !settings.isEmpty()) {
        dsp::SimulatorSettings simulator;
        if (readSettings(read, settings, simulator))
            truth.settings = simulator;
    }
    QJsonObject imu;
    if (root.contains(QStringLiteral("imu")) && read.object(root, "", "imu", imu, json::Need::Required)) {
        GroundTruthImu six;
        if (readImu(read, imu, six))
            truth.imu = six;
    }
    QJsonArray strokes;
    read.array(root, "", "strokes", strokes, json::Need::Required);
    truth.strokes.reserve(static_cast<std::size_t>(strokes.size()));
    for (qsizetype i = 0; i < strokes.size() && read.ok(); ++i) {
        const std::string path = "strokes[" + std::to_string(i) + "]";
        if (!strokes.at(i).isObject()) {
            read.fail(FileErrorKind::WrongType, "\"" + path + "\" must be an object");
            break;
        }
        const QJsonObject item = strokes.at(i).toObject();
        dsp::GroundTruthStroke stroke;
        std::int64_t index = 0;
        if (read.integer(item, path, "index", index, json::Need::Required, 0, std::numeric_limits<int>::max()))
            stroke.index = static_cast<int>(index);
        read.number(item, path, "motion_start_s", stroke.motionStartS, json::Need::Required);
        read.number(item, path, "motion_end_s", stroke.motionEndS, json::Need::Required);
        read.number(item, path, "press_s", stroke.pressS, json::Need::Required);
        read.number(item, path, "release_s", stroke.releaseS, json::Need::Required);
        read.vec3(item, path, "displacement_cm", stroke.displacementCm, json::Need::Required);
        if (read.number(item, path, "length_cm", stroke.lengthCm, json::Need::Required))
            read.positive(path, "length_cm", stroke.lengthCm, true);
        read.number(item, path, "peak_accel_g", stroke.peakAccelG, json::Need::Required);
        // A 6-axis pointer's fields, each optional (docs/formats.md §4).
        if (item.contains(QStringLiteral("tip_end_cm"))) {
            dsp::Vec3 tipEnd = dsp::Vec3::Zero();
            if (read.vec3(item, path, "tip_end_cm", tipEnd, json::Need::Required))
                stroke.tipEndCm = tipEnd;
        }
        if (item.contains(QStringLiteral("heading_end_deg"))) {
            double heading = 0.0;
            if (read.number(item, path, "heading_end_deg", heading, json::Need::Required))
                stroke.headingEndDeg = heading;
        }
        readQuaternion(read, item, path, "orientation_end", stroke.orientationEnd);
        truth.strokes.push_back(stroke);
    }
    if (!read.ok())
        return read.error();
    out = std::move(truth);
    return std::nullopt;
}

std::optional<FileError> readGroundTruth(const std::string& path, GroundTruth& out)
{
    QByteArray bytes;
    if (std::optional<FileError> problem = readFileBytes(path, kGroundTruthMaxBytes, bytes))
        return problem;
    return parseGroundTruth(bytes, path, out);
}

} // namespace accelnav::io
