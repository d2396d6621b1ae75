#include "report/report_files.h"

#include "io/file_io.h"
#include "io/json_fields.h"
#include "io/text_fields.h"
#include "report/thesis_appendix.h"

#include <QByteArray>
#include <QDir>
#include <QString>

#include <algorithm>
#include <functional>
#include <vector>

namespace accelnav::report {

namespace {

using io::csvField;
using io::json::formatNumber;

// --- JSON ---

void writeStatistics(io::json::TextWriter& out, const dsp::AccuracySummary& s)
{
    const bool coverageKnown = s.withUncertainty > 0;
    out.beginObject();
    out.field("n", static_cast<std::int64_t>(s.strokes));
    const std::pair<const char*, double> numbers[] = {
        {"rms_cm", s.rmsErrorCm},         {"mean_cm", s.meanErrorCm},  {"median_cm", s.medianErrorCm},
        {"std_cm", s.stdErrorCm},         {"min_cm", s.minErrorCm},    {"max_cm", s.maxErrorCm},
        {"mean_signed_cm", s.meanSignedErrorCm}, {"under_0_5cm", s.shareUnderHalfCm}, {"under_1cm", s.shareUnder1Cm},
        {"mean_estimate_cm", s.meanEstimatedCm},
    };
    for (const auto& [name, value] : numbers) {
        out.key(name);
        out.value(value);
    }
    out.key("covered_1sigma");
    coverageKnown ? out.value(s.coveredAt1Sigma) : out.rawValue("null");
    out.key("covered_2sigma");
    coverageKnown ? out.value(s.coveredByUncertainty) : out.rawValue("null");
    out.field("missed", static_cast<std::int64_t>(s.missed));
    out.field("extra", static_cast<std::int64_t>(s.spurious));
    out.endObject();
}

void writeAverages(io::json::TextWriter& out, const MotionAverages& a)
{
    out.beginObject();
    out.field("duration_s", a.durationS);
    out.field("accel_mean_cm_s2", a.accelMeanCmS2);
    out.field("accel_std_cm_s2", a.accelStdCmS2);
    out.field("distance_cm", a.distanceCm);
    out.endObject();
}

void writeStroke(io::json::TextWriter& out, const StrokeRow& row)
{
    out.beginObject(true);
    out.field("session", row.session);
    out.field("index", row.match.resultIndex);
    out.field("truth_index", row.match.truthIndex);
    out.field("start_s", row.startS);
    out.field("duration_s", row.durationS);
    out.field("accel_mean_cm_s2", row.accelMeanCmS2);
    out.field("accel_std_cm_s2", row.accelStdCmS2);
    out.field("distance_cm", row.match.estimatedCm);
    out.field("true_cm", row.match.trueLengthCm);
    out.field("error_cm", row.match.errorCm);
    out.field("signed_error_cm", row.match.signedErrorCm);
    out.key("uncertainty_cm");
    row.match.hasUncertainty ? out.value(row.match.uncertaintyCm) : out.rawValue("null");
    out.endObject();
}

void writeConfiguration(io::json::TextWriter& out, const ConfigurationReport& c)
{
    out.beginObject();
    out.field("name", c.name);
    out.key("statistics");
    writeStatistics(out, c.statistics);
    out.key("averages");
    writeAverages(out, c.averages);
    out.key("histogram");
    out.beginObject(true);
    out.field("bin_cm", kHistogramBinCm);
    out.key("counts");
    out.beginArray(true);
    for (int count : c.histogram)
        out.value(count);
    out.endArray();
    out.endObject();
    out.key("strokes");
    out.beginArray();
    for (const StrokeRow& row : c.strokes)
        writeStroke(out, row);
    out.endArray();
    out.endObject();
}

void writeTruth(io::json::TextWriter& out, const TruthSettings& truth)
{
    out.beginObject(true);
    out.key("kind");
    if (truth.kind == TruthKind::ExpectedLength) {
        out.value("expected-length");
        out.field("length_cm", truth.expectedLengthCm);
    } else {
        out.value("ground-truth");
        out.field("directory", truth.groundTruthDirectory);
        out.field("match", toString(truth.match));
    }
    out.endObject();
}

void writeCalibration(io::json::TextWriter& out, const ExperimentReport& report)
{
    if (report.calibrationPath.empty()) {
        out.rawValue("null");
        return;
    }
    out.beginObject(true);
    out.field("path", report.calibrationPath);
    out.field("model", dsp::toString(report.calibration.model));
    out.field("device", report.calibration.device);
    out.field("created", report.calibration.created);
    out.field("residual_mg", report.calibration.residualMg);
    out.endObject();
}

void writeSessions(io::json::TextWriter& out, const std::vector<SessionSummary>& sessions)
{
    out.beginArray();
    for (const SessionSummary& s : sessions) {
        out.beginObject(true);
        out.field("session", s.path);
        out.key("ground_truth");
        s.groundTruth.empty() ? out.rawValue("null") : out.value(s.groundTruth);
        out.field("sample_rate_hz", s.sampleRateHz);
        out.field("samples", s.samples);
        out.key("warnings");
        out.beginArray(true);
        for (const std::string& w : s.warnings)
            out.value(w);
        out.endArray();
        out.endObject();
    }
    out.endArray();
}

void writePrintedTables(io::json::TextWriter& out, const ExperimentReport& report)
{
    const ThesisPrintedTables printed;
    out.beginObject();
    const std::pair<const char*, double> numbers[] = {
        {"rms_cm", printed.rmsCm},       {"mean_cm", printed.meanCm},        {"max_cm", printed.maxCm},
        {"min_cm", printed.minCm},       {"under_0_5cm", static_cast<double>(printed.underHalfCm) / printed.strokes},
        {"under_1cm", static_cast<double>(printed.underHalfCm + printed.halfToOneCm) / printed.strokes},
        {"mean_duration_s", printed.meanDurationS}, {"mean_accel_cm_s2", printed.meanAccelCmS2},
        {"mean_accel_std_cm_s2", printed.meanAccelStdCmS2}, {"mean_distance_cm", printed.meanDistanceCm},
    };
    out.field("n", printed.strokes);
    for (const auto& [name, value] : numbers) {
        out.key(name);
        out.value(value);
    }
    const auto appendix = std::find_if(report.configurations.begin(), report.configurations.end(),
                                       [](const ConfigurationReport& c) { return c.isThesisAppendix(); });
    if (appendix != report.configurations.end()) {
        out.field("note", printedTableNote(*appendix).toStdString());
    }
    out.endObject();
}

void writeUnmatched(io::json::TextWriter& out, const std::vector<Unmatched>& unmatched)
{
    out.beginArray();
    for (const Unmatched& u : unmatched) {
        out.beginObject(true);
        out.field("configuration", u.configuration);
        out.field("session", u.session);
        out.field("kind", toString(u.kind));
        out.field("index", u.index);
        out.field("time_s", u.timeS);
        out.endObject();
    }
    out.endArray();
}

void writeSkipped(io::json::TextWriter& out, const std::vector<Skipped>& skipped)
{
    out.beginArray();
    for (const Skipped& s : skipped) {
        out.beginObject(true);
        out.field("session", s.session);
        out.field("reason", s.reason);
        if (!s.wholeSession())
            out.field("configuration", s.configuration);
        out.endObject();
    }
    out.endArray();
}

// --- CSV ---

/// One CSV line from already formatted fields.
std::string csvLine(const std::vector<std::string>& fields)
{
    std::string line;
    for (const std::string& f : fields)
        line += (line.empty() ? "" : ",") + f;
    return line + '\n';
}

std::string numberOrEmpty(bool known, double value)
{
    return known ? formatNumber(value) : std::string();
}

std::string summaryCsv(const ExperimentReport& report)
{
    std::string text = csvLine({"configuration", "n", "rms_cm", "mean_cm", "median_cm", "std_cm", "min_cm", "max_cm",
                                "mean_signed_cm", "under_0_5cm", "under_1cm", "covered_1sigma", "covered_2sigma",
                                "missed", "extra", "mean_duration_s", "mean_accel_cm_s2", "mean_accel_std_cm_s2",
                                "mean_distance_cm"});
    for (const ConfigurationReport& c : report.configurations) {
        const dsp::AccuracySummary& s = c.statistics;
        const bool coverage = s.withUncertainty > 0;
        text += csvLine({csvField(c.name), std::to_string(s.strokes), formatNumber(s.rmsErrorCm),
                         formatNumber(s.meanErrorCm), formatNumber(s.medianErrorCm), formatNumber(s.stdErrorCm),
                         formatNumber(s.minErrorCm), formatNumber(s.maxErrorCm), formatNumber(s.meanSignedErrorCm),
                         formatNumber(s.shareUnderHalfCm), formatNumber(s.shareUnder1Cm),
                         numberOrEmpty(coverage, s.coveredAt1Sigma), numberOrEmpty(coverage, s.coveredByUncertainty),
                         std::to_string(s.missed), std::to_string(s.spurious), formatNumber(c.averages.durationS),
                         formatNumber(c.averages.accelMeanCmS2), formatNumber(c.averages.accelStdCmS2),
                         formatNumber(c.averages.distanceCm)});
    }
    return text;
}

std::string strokesCsv(const ExperimentReport& report)
{
    std::string text = csvLine({"configuration", "session", "index", "truth_index", "start_s", "duration_s",
                                "accel_mean_cm_s2", "accel_std_cm_s2", "distance_cm", "true_cm", "error_cm",
                                "signed_error_cm", "uncertainty_cm"});
    for (const ConfigurationReport& c : report.configurations)
        for (const StrokeRow& r : c.strokes)
            text += csvLine({csvField(c.name), csvField(r.session), std::to_string(r.match.resultIndex),
                             std::to_string(r.match.truthIndex), formatNumber(r.startS), formatNumber(r.durationS),
                             formatNumber(r.accelMeanCmS2), formatNumber(r.accelStdCmS2),
                             formatNumber(r.match.estimatedCm), formatNumber(r.match.trueLengthCm),
                             formatNumber(r.match.errorCm), formatNumber(r.match.signedErrorCm),
                             numberOrEmpty(r.match.hasUncertainty, r.match.uncertaintyCm)});
    return text;
}

std::string histogramCsv(const ExperimentReport& report)
{
    std::string text = csvLine({"configuration", "from_cm", "to_cm", "count"});
    for (const ConfigurationReport& c : report.configurations)
        for (std::size_t k = 0; k < c.histogram.size(); ++k)
            text += csvLine({csvField(c.name), formatNumber(static_cast<double>(k) * kHistogramBinCm),
                             formatNumber(static_cast<double>(k + 1) * kHistogramBinCm),
                             std::to_string(c.histogram[k])});
    return text;
}

std::string unmatchedCsv(const ExperimentReport& report)
{
    std::string text = csvLine({"configuration", "session", "kind", "index", "time_s"});
    for (const Unmatched& u : report.unmatched)
        text += csvLine({csvField(u.configuration), csvField(u.session), toString(u.kind), std::to_string(u.index),
                         formatNumber(u.timeS)});
    return text;
}

std::string skippedCsv(const ExperimentReport& report)
{
    std::string text = csvLine({"session", "reason"});
    for (const Skipped& s : report.skipped)
        text += csvLine({csvField(s.session), csvField(s.reason)});
    return text;
}

} // namespace

std::string reportToJson(const ExperimentReport& report)
{
    io::json::TextWriter out;
    out.beginObject();
    out.field("format", kReportFormat);
    out.field("version", kReportVersion);
    out.key("truth");
    writeTruth(out, report.truth);
    out.key("calibration");
    writeCalibration(out, report);
    out.key("sessions");
    writeSessions(out, report.sessions);
    out.key("best");
    const int best = report.bestConfiguration();
    best < 0 ? out.rawValue("null") : out.value(report.configurations[static_cast<std::size_t>(best)].name);
    out.key("configurations");
    out.beginArray();
    for (const ConfigurationReport& c : report.configurations)
        writeConfiguration(out, c);
    out.endArray();
    out.key("thesis_printed");
    writePrintedTables(out, report);
    out.key("unmatched");
    writeUnmatched(out, report.unmatched);
    out.key("skipped");
    writeSkipped(out, report.skipped);
    out.field("cancelled", report.cancelled);
    out.endObject();
    return out.text() + "\n";
}

std::optional<io::FileError> writeReportCsv(const ExperimentReport& report, const std::string& directory)
{
    if (!QDir().mkpath(QString::fromStdString(directory)))
        return io::makeFileError(io::FileErrorKind::WriteFailed, directory, 0, "cannot create the directory");
    const std::pair<const char*, std::function<std::string(const ExperimentReport&)>> tables[] = {
        {kSummaryCsv, summaryCsv},     {kStrokesCsv, strokesCsv}, {kHistogramCsv, histogramCsv},
        {kUnmatchedCsv, unmatchedCsv}, {kSkippedCsv, skippedCsv},
    };
    const QDir dir(QString::fromStdString(directory));
    for (const auto& [name, table] : tables) {
        const std::string path = dir.filePath(QString::fromLatin1(name)).toStdString();
        if (std::optional<io::FileError> error = io::writeFileBytes(path, QByteArray::fromStdString(table(report))))
            return error;
    }
    return std::nullopt;
}

} // namespace accelnav::report
