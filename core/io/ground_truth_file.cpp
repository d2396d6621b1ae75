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

} // namespace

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
