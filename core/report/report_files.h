#pragma once

// The report as files: "accelnav-report" JSON (version 1) and a folder of CSV tables,
// both with every number in its shortest exact form, so the two say the same.

#include "io/file_error.h"
#include "report/experiment_report.h"

#include <optional>
#include <string>

namespace accelnav::report {

inline constexpr const char* kReportFormat = "accelnav-report";
inline constexpr int kReportVersion = 1;

/// The CSV tables a report folder holds.
inline constexpr const char* kSummaryCsv = "summary.csv";       ///< Tables 4.2–4.3, one row per configuration
inline constexpr const char* kStrokesCsv = "strokes.csv";       ///< Appendix A / Figure 4.11 of every configuration
inline constexpr const char* kHistogramCsv = "histogram.csv";   ///< Figure 4.10 of every configuration
inline constexpr const char* kUnmatchedCsv = "unmatched.csv";
inline constexpr const char* kSkippedCsv = "skipped.csv";

/// The JSON text of a report (indented, strokes one per line).
[[nodiscard]] std::string reportToJson(const ExperimentReport& report);

/// Writes the CSV tables into directory (created if needed), each file atomically.
[[nodiscard]] std::optional<io::FileError> writeReportCsv(const ExperimentReport& report, const std::string& directory);

} // namespace accelnav::report
