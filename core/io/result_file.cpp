#include "io/result_file.h"

#include "io/json_fields.h"
#include "io/text_fields.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <numbers>
#include <system_error>

namespace accelnav::io {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kCmPerM = 100.0;

[[nodiscard]] std::string csvNumber(double value, int decimals)
{
    return std::isfinite(value) ? json::formatNumber(value, decimals) : std::string("nan");
}

[[nodiscard]] std::string documentHead(const ResultOptions& options)
{
    return std::string("{\n  \"format\": ") + json::quoteString(kResultFormat) + ",\n  \"version\": "
         + std::to_string(kResultVersion) + ",\n  \"preset\": " + json::quoteString(options.preset)
         + ",\n  \"sample_rate_hz\": " + json::formatNumber(options.sampleRateHz, 6) + ",\n  \"strokes\": [";
}

[[nodiscard]] std::string documentEntry(const dsp::StrokeResult& stroke, bool first, bool trajectory,
                                        const dsp::ChainedStroke* chained = nullptr)
{
    return std::string(first ? "" : ",") + "\n    " + strokeToJson(stroke, trajectory, chained);
}

void writeChained(json::TextWriter& out, const dsp::ChainedStroke& chained)
{
    using namespace result_decimals;
    out.field("stroke_number", chained.number);
    out.key("position_cm");
    out.numbers(dsp::Vec3(chained.positionM * kCmPerM), kLengthCm);
    out.key("position_uncertainty_cm");
    out.numbers(dsp::Vec3(chained.positionSigmaM * kCmPerM), kLengthCm);
    out.field("distance_from_reference_cm", chained.distanceFromReferenceM * kCmPerM, kLengthCm);
    out.field("distance_from_reference_uncertainty_cm", chained.distanceSigmaM * kCmPerM, kLengthCm);
}

/// A 6-axis pointer's heading and end orientation (docs/formats.md §5).
void writeOrientation(json::TextWriter& out, const dsp::StrokeResult& stroke)
{
    using namespace result_decimals;
    if (stroke.headingDeg)
        out.field("heading_deg", *stroke.headingDeg, kAngleDeg);
    if (stroke.orientationEnd) {
        const Eigen::Quaterniond& q = *stroke.orientationEnd;
        out.key("orientation_end");
        out.beginArray(true);
        for (double c : {q.w(), q.x(), q.y(), q.z()})
            out.value(c, kQuaternion);
        out.endArray();
    }
}

/// Times, lengths and the tilt change: what the plain output prints of a stroke.
void writeMeasures(json::TextWriter& out, const dsp::StrokeResult& stroke)
{
    using namespace result_decimals;
    out.field("index", stroke.index);
    out.field("start_s", stroke.startS, kTimeS);
    out.field("end_s", stroke.endS, kTimeS);
    out.field("duration_s", stroke.durationS(), kTimeS);
    out.field("distance_cm", stroke.distanceCm(), kLengthCm);
    out.key("displacement_cm");
    const dsp::Vec3 displacementCm = stroke.displacementM * kCmPerM;
    out.numbers(displacementCm, kLengthCm);
    out.field("path_length_cm", stroke.pathLengthCm(), kLengthCm);
    out.field("uncertainty_cm", stroke.uncertaintyCm, kLengthCm);
    out.field("tilt_change_deg", stroke.tiltChangeDeg, kAngleDeg);
}

void writeWarnings(json::TextWriter& out, const dsp::StrokeResult& stroke)
{
    out.key("warnings");
    out.beginArray();
    for (const dsp::Finding& warning : stroke.warnings)
        out.value(dsp::toString(warning.code));
    out.endArray();
}

/// The button's times, the peak acceleration and the tilt at both ends.
void writeButtonAndTilt(json::TextWriter& out, const dsp::StrokeResult& stroke)
{
    using namespace result_decimals;
    out.field("button_start_s", stroke.buttonStartS, kTimeS);
    out.field("button_end_s", stroke.buttonEndS, kTimeS);
    out.field("peak_accel_ms2", stroke.peakAccelMs2, kAccelMs2);
    out.field("roll_start_deg", stroke.tiltStart.rollRad * kDegPerRad, kAngleDeg);
    out.field("pitch_start_deg", stroke.tiltStart.pitchRad * kDegPerRad, kAngleDeg);
    out.field("roll_end_deg", stroke.tiltEnd.rollRad * kDegPerRad, kAngleDeg);
    out.field("pitch_end_deg", stroke.tiltEnd.pitchRad * kDegPerRad, kAngleDeg);
}

void writeUncertaintyTerms(json::TextWriter& out, const dsp::UncertaintyBreakdown& terms)
{
    const std::array<std::pair<const char*, double>, 6> entries = {{
        {"noise", terms.noiseCm},
        {"tilt", terms.tiltCm},
        {"bias", terms.biasCm},
        {"segmentation", terms.segmentationCm},
        {"resolution", terms.resolutionCm},
        {"quantisation", terms.quantisationCm},
    }};
    out.key("uncertainty_terms_cm");
    out.beginObject();
    for (const auto& [name, valueCm] : entries) {
        out.key(name);
        out.value(valueCm, result_decimals::kLengthCm);
    }
    out.endObject();
}

/// The stroke's positions over time, one array per axis.
void writeTrajectory(json::TextWriter& out, const dsp::StrokeResult& stroke)
{
    using namespace result_decimals;
    const std::size_t count = std::min(stroke.trajectoryTS.size(), stroke.positionNavM.size());
    out.key("trajectory");
    out.beginObject();
    out.key("t_s");
    out.beginArray();
    for (std::size_t i = 0; i < count; ++i)
        out.value(stroke.trajectoryTS[i], kTimeS);
    out.endArray();
    const std::array<const char*, 3> axes = {"x_cm", "y_cm", "z_cm"};
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
        out.key(axes[static_cast<std::size_t>(axis)]);
        out.beginArray();
        for (std::size_t i = 0; i < count; ++i)
            out.value(stroke.positionNavM[i][axis] * kCmPerM, kLengthCm);
        out.endArray();
    }
    out.endObject();
}

[[nodiscard]] std::string documentTail(int strokes, const std::vector<std::string>& warnings)
{
    std::string text = strokes > 0 ? "\n  ]," : "],";
    text += "\n  \"warnings\": [";
    for (std::size_t i = 0; i < warnings.size(); ++i) {
        text += i == 0 ? "\n    " : ",\n    ";
        text += json::quoteString(warnings[i]);
    }
    text += warnings.empty() ? "]" : "\n  ]";
    text += "\n}\n";
    return text;
}

} // namespace

std::string strokeToJson(const dsp::StrokeResult& stroke, bool trajectory, const dsp::ChainedStroke* chained)
{
    json::TextWriter out(json::TextWriter::Layout::Compact);
    out.beginObject();
    writeMeasures(out, stroke);
    writeWarnings(out, stroke);
    writeButtonAndTilt(out, stroke);
    writeUncertaintyTerms(out, stroke.uncertainty);
    writeOrientation(out, stroke);
    if (chained)
        writeChained(out, *chained);
    if (trajectory)
        writeTrajectory(out, stroke);
    out.endObject();
    return out.text();
}

std::string resultCsvHeader()
{
    return "index,start_s,end_s,duration_s,distance_cm,displacement_x_cm,displacement_y_cm,displacement_z_cm,"
           "path_length_cm,uncertainty_cm,tilt_change_deg,button_start_s,button_end_s,peak_accel_ms2,"
           "roll_start_deg,pitch_start_deg,roll_end_deg,pitch_end_deg,uncertainty_noise_cm,uncertainty_tilt_cm,"
           "uncertainty_bias_cm,uncertainty_segmentation_cm,uncertainty_resolution_cm,warnings\n";
}

std::string strokeToCsvRow(const dsp::StrokeResult& stroke)
{
    using namespace result_decimals;
    const dsp::Vec3 displacementCm = stroke.displacementM * kCmPerM;
    const std::string warnings = dsp::joinedCodes(stroke.warnings, ";");
    const std::array<std::pair<double, int>, 22> numbers = {{
        {stroke.startS, kTimeS},
        {stroke.endS, kTimeS},
        {stroke.durationS(), kTimeS},
        {stroke.distanceCm(), kLengthCm},
        {displacementCm.x(), kLengthCm},
        {displacementCm.y(), kLengthCm},
        {displacementCm.z(), kLengthCm},
        {stroke.pathLengthCm(), kLengthCm},
        {stroke.uncertaintyCm, kLengthCm},
        {stroke.tiltChangeDeg, kAngleDeg},
        {stroke.buttonStartS, kTimeS},
        {stroke.buttonEndS, kTimeS},
        {stroke.peakAccelMs2, kAccelMs2},
        {stroke.tiltStart.rollRad * kDegPerRad, kAngleDeg},
        {stroke.tiltStart.pitchRad * kDegPerRad, kAngleDeg},
        {stroke.tiltEnd.rollRad * kDegPerRad, kAngleDeg},
        {stroke.tiltEnd.pitchRad * kDegPerRad, kAngleDeg},
        {stroke.uncertainty.noiseCm, kLengthCm},
        {stroke.uncertainty.tiltCm, kLengthCm},
        {stroke.uncertainty.biasCm, kLengthCm},
        {stroke.uncertainty.segmentationCm, kLengthCm},
        {stroke.uncertainty.resolutionCm, kLengthCm},
    }};
    std::string row = std::to_string(stroke.index);
    for (const auto& [value, decimals] : numbers) {
        row += ',';
        row += csvNumber(value, decimals);
    }
    row += ',';
    row += csvField(warnings);
    row += '\n';
    return row;
}

std::string resultToJson(const std::vector<dsp::StrokeResult>& strokes, const ResultOptions& options,
                         const std::vector<std::string>& warnings, const std::vector<dsp::ChainedStroke>* chained)
{
    std::string text = documentHead(options);
    for (std::size_t i = 0; i < strokes.size(); ++i)
        text += documentEntry(strokes[i], i == 0, options.trajectory,
                              chained && i < chained->size() ? &(*chained)[i] : nullptr);
    text += documentTail(static_cast<int>(strokes.size()), warnings);
    return text;
}

ResultWriter::ResultWriter(ResultFormat format, ResultOptions options)
    : m_format(format)
    , m_options(std::move(options))
{
}

ResultWriter::~ResultWriter()
{
    if (m_file != nullptr && m_ownsFile)
        std::fclose(m_file);
}

std::optional<FileError> ResultWriter::ioError(const char* what)
{
    const int errorNumber = errno;
    m_error = makeFileError(FileErrorKind::WriteFailed, m_path, 0,
                            std::string(what) + ": "
                                + (errorNumber != 0 ? std::generic_category().message(errorNumber)
                                                    : std::string("unknown error")));
    return m_error;
}

std::optional<FileError> ResultWriter::open(const std::string& path)
{
    m_path = path == "-" ? std::string("<stdout>") : path;
    m_error.reset();
    m_strokes = 0;
    if (path == "-") {
        m_file = stdout;
        m_ownsFile = false;
    } else {
        errno = 0;
        m_file = std::fopen(path.c_str(), "wb");
        if (m_file == nullptr) {
            const int errorNumber = errno;
            m_error = makeFileError(FileErrorKind::OpenFailed, m_path, 0,
                                    "cannot create: " + std::generic_category().message(errorNumber));
            return m_error;
        }
        m_ownsFile = true;
    }
    switch (m_format) {
    case ResultFormat::Json: return put(documentHead(m_options));
    case ResultFormat::Csv: return put(resultCsvHeader());
    case ResultFormat::JsonLines: return std::nullopt;
    }
    return std::nullopt;
}

std::optional<FileError> ResultWriter::put(const std::string& text)
{
    if (m_error)
        return m_error;
    if (m_file == nullptr) {
        m_error = makeFileError(FileErrorKind::NotOpen, m_path, 0, "the result file is not open");
        return m_error;
    }
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), m_file) != text.size())
        return ioError("cannot write");
    return std::nullopt;
}

std::optional<FileError> ResultWriter::writeStroke(const dsp::StrokeResult& stroke, const dsp::ChainedStroke* chained)
{
    std::optional<FileError> problem;
    switch (m_format) {
    case ResultFormat::Json:
        problem = put(documentEntry(stroke, m_strokes == 0, m_options.trajectory, chained));
        break;
    case ResultFormat::Csv:
        problem = put(strokeToCsvRow(stroke));
        break;
    case ResultFormat::JsonLines:
        problem = put(strokeToJson(stroke, m_options.trajectory, chained) + "\n");
        if (!problem && std::fflush(m_file) != 0)
            problem = ioError("cannot write");
        break;
    }
    if (!problem)
        ++m_strokes;
    return problem;
}

std::optional<FileError> ResultWriter::finish(const std::vector<std::string>& warnings)
{
    std::optional<FileError> problem;
    if (m_format == ResultFormat::Json)
        problem = put(documentTail(m_strokes, warnings));
    if (m_file == nullptr)
        return problem ? problem : m_error;
    errno = 0;
    if (std::fflush(m_file) != 0 && !problem)
        problem = ioError("cannot write");
    if (m_ownsFile) {
        errno = 0;
        if (std::fclose(m_file) != 0 && !problem)
            problem = ioError("cannot close");
    }
    m_file = nullptr;
    return problem;
}

} // namespace accelnav::io
