#pragma once

// Result files of accelnav-cli (docs/formats.md §5): the "accelnav-result" JSON document, one
// compact JSON line per stroke (accelnav-cli live) and a CSV with one row per stroke.
// Strokes are written as they come, so an eight-hour session never holds its strokes'
// per-sample data.

#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"
#include "io/file_error.h"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace accelnav::io {

inline constexpr const char* kResultFormat = "accelnav-result";
inline constexpr int kResultVersion = 1;

/// Digits after the point in result files: µs for times, 0.1 mm… 1 µm for lengths.
namespace result_decimals {
inline constexpr int kTimeS = 6;
inline constexpr int kLengthCm = 4;
inline constexpr int kAngleDeg = 4;
inline constexpr int kAccelMs2 = 4;
inline constexpr int kQuaternion = 9;   ///< orientation_end: 1e-9, well under the 1e-6 a pose is compared to
} // namespace result_decimals

/// What the result document says about the run as a whole.
struct ResultOptions {
    std::string preset = "improved";
    double sampleRateHz = 120.0;
    bool trajectory = false;   ///< add each stroke's P_n(t) as t_s/x_cm/y_cm/z_cm arrays
};

enum class ResultFormat {
    Json,        ///< the accelnav-result document
    JsonLines,   ///< one compact stroke object per line (accelnav-cli live)
    Csv,         ///< a header and one row per stroke
};

/// One stroke as a compact one-line JSON object (no newline). With `chained`, the object also
/// holds the chained position (docs/pipeline.md §11): position_cm, position_uncertainty_cm (1σ per axis),
/// distance_from_reference_cm and its 1σ, and the stroke's number since the reference.
[[nodiscard]] std::string strokeToJson(const dsp::StrokeResult& stroke, bool trajectory = false,
                                       const dsp::ChainedStroke* chained = nullptr);
/// The CSV header line, with its newline.
[[nodiscard]] std::string resultCsvHeader();
/// One CSV row with the header's scalar fields, with its newline.
[[nodiscard]] std::string strokeToCsvRow(const dsp::StrokeResult& stroke);
/// The whole result document for strokes already in memory.
/// With `chained` (one per stroke), each stroke object holds its chained position.
[[nodiscard]] std::string resultToJson(const std::vector<dsp::StrokeResult>& strokes, const ResultOptions& options,
                                       const std::vector<std::string>& warnings = {},
                                       const std::vector<dsp::ChainedStroke>* chained = nullptr);

/// Writes a result to a file or to standard output stroke by stroke; finish() closes it.
class ResultWriter final {
public:
    ResultWriter(ResultFormat format, ResultOptions options);
    /// Closes the output if finish() was not called; a JSON document is then left unterminated.
    ~ResultWriter();
    ResultWriter(const ResultWriter&) = delete;
    ResultWriter& operator=(const ResultWriter&) = delete;

    /// Opens path for writing ("-" is standard output) and writes what precedes the strokes.
    [[nodiscard]] std::optional<FileError> open(const std::string& path);
    /// Appends one stroke; JSON lines are flushed at once so a live reader sees them.
    [[nodiscard]] std::optional<FileError> writeStroke(const dsp::StrokeResult& stroke,
                                                       const dsp::ChainedStroke* chained = nullptr);
    /// Writes the run's warnings (JSON only), closes the document and the file.
    [[nodiscard]] std::optional<FileError> finish(const std::vector<std::string>& warnings = {});

    [[nodiscard]] int strokesWritten() const { return m_strokes; }

private:
    [[nodiscard]] std::optional<FileError> put(const std::string& text);
    [[nodiscard]] std::optional<FileError> ioError(const char* what);

    ResultFormat m_format;
    ResultOptions m_options;
    std::string m_path;
    std::FILE* m_file = nullptr;
    bool m_ownsFile = false;
    int m_strokes = 0;
    std::optional<FileError> m_error;
};

} // namespace accelnav::io
