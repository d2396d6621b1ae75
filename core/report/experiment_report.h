#pragma once

// The experiment report (the seed's chapter 4 on any set of recorded sessions): what a
// run was asked to do, and what it found per configuration — the Appendix A table, the
// Table 4.2 averages, the Table 4.3 statistics and the data of Figures 4.10 and 4.11 —
// with every stroke or session that could not be scored listed, never dropped.

#include "dsp/accuracy.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_choice.h"

#include <optional>
#include <string>
#include <vector>

namespace accelnav::report {

/// Width of the bins of the seed's Figure 4.10, cm.
inline constexpr double kHistogramBinCm = 0.5;
/// The configuration name of the seed's own Appendix A.
inline constexpr const char* kThesisAppendixName = "thesis-appendix-a";

/// Where the true length of each stroke comes from.
enum class TruthKind {
    ExpectedLength,     ///< every stroke has the same known length (the seed's 3 cm)
    GroundTruthFiles,   ///< an "accelnav-ground-truth" JSON per session (docs/formats.md §4)
};

/// How estimated strokes find their true strokes in a ground-truth file.
enum class MatchMode {
    ByTime,    ///< the estimate's button window overlaps the true press–release
    ByOrder,   ///< the k-th estimate is the k-th true stroke
};

/// The matchings' names (`accelnav-cli report --match`).
inline constexpr dsp::EnumNames<MatchMode, 2> kMatchModeNames = {{
    {MatchMode::ByTime, "time"},
    {MatchMode::ByOrder, "order"},
}};
constexpr const auto& enumNames(MatchMode) { return kMatchModeNames; }

[[nodiscard]] inline const char* toString(MatchMode mode) { return dsp::enumName(mode); }

struct TruthSettings {
    TruthKind kind = TruthKind::ExpectedLength;
    double expectedLengthCm = 3.0;
    std::string groundTruthDirectory;
    MatchMode match = MatchMode::ByTime;
};

/// One pipeline the report runs: its name (the spec) and what it means.
struct Configuration {
    std::string name;
    dsp::PipelineChoice choice;
};

/// One row of the seed's Appendix A: a stroke, its motion and how far off it was.
struct StrokeRow {
    std::string session;             ///< the session file as it was given
    double startS = 0.0;             ///< t1 in the session
    double durationS = 0.0;          ///< t2 − t1
    double accelMeanCmS2 = 0.0;      ///< mean acceleration along the stroke during the motion
    double accelStdCmS2 = 0.0;       ///< its sample standard deviation
    dsp::StrokeMatch match;          ///< estimate, truth, error, uncertainty
};

/// The seed's Table 4.2: the averages of the Appendix A columns.
struct MotionAverages {
    double durationS = 0.0;
    double accelMeanCmS2 = 0.0;
    double accelStdCmS2 = 0.0;
    double distanceCm = 0.0;
};

/// Everything the report says about one configuration.
struct ConfigurationReport {
    std::string name;
    std::optional<dsp::PipelineChoice> choice;   ///< none for the seed's appendix
    std::vector<StrokeRow> strokes;              ///< Appendix A and Figure 4.11, in session order
    dsp::AccuracySummary statistics;             ///< Table 4.3 and beyond
    MotionAverages averages;                     ///< Table 4.2
    std::vector<int> histogram;                  ///< Figure 4.10: counts per kHistogramBinCm from 0

    [[nodiscard]] bool isThesisAppendix() const { return !choice.has_value(); }
};

/// A stroke or a session that was read but could not be paired with truth.
struct Unmatched {
    enum class Kind {
        ExtraStroke,    ///< an estimate no true stroke explains
        MissedStroke,   ///< a true stroke no estimate measured
        NoStrokes,      ///< the session gave no stroke at all
    };
    std::string configuration;
    std::string session;
    Kind kind = Kind::ExtraStroke;
    int index = -1;          ///< the stroke's index (estimate or truth); -1 for NoStrokes
    double timeS = 0.0;      ///< its start (estimate) or press (truth)
};

[[nodiscard]] const char* toString(Unmatched::Kind kind);

/// An input the report could not use, with the reason as "file:line: reason".
struct Skipped {
    std::string session;
    std::string reason;
    std::string configuration;   ///< empty: the whole session; else only this configuration could not run it

    [[nodiscard]] bool wholeSession() const { return configuration.empty(); }
};

/// A session the report read.
struct SessionSummary {
    std::string path;
    std::string groundTruth;             ///< the file its truth came from, if any
    double sampleRateHz = 0.0;
    std::int64_t samples = 0;
    std::vector<std::string> warnings;   ///< "file:line: reason" the reader reported; a button never pressed
};

/// The whole report.
struct ExperimentReport {
    TruthSettings truth;
    std::string calibrationPath;         ///< empty: raw readings taken as calibrated
    dsp::Calibration calibration;
    std::vector<SessionSummary> sessions;
    std::vector<ConfigurationReport> configurations;
    std::vector<Unmatched> unmatched;
    std::vector<Skipped> skipped;
    bool cancelled = false;

    /// The configuration of the user's with the lowest RMS error (the seed's appendix is
    /// not a candidate); -1 when none scored a stroke.
    [[nodiscard]] int bestConfiguration() const;
};

/// Table 4.3, Table 4.2 and Figure 4.10 of a configuration from its rows.
void computeStatistics(ConfigurationReport& configuration, std::size_t truthCount, std::size_t resultCount);

/// Counts of errors per bin [k·binCm, (k+1)·binCm), up to the bin of the largest error.
[[nodiscard]] std::vector<int> errorHistogram(const std::vector<StrokeRow>& rows, double binCm = kHistogramBinCm);

/// The thesis's comparison when the user names none: both presets, then every integrator
/// on the thesis preset (seed §2.2.5; Simpson 1/3 as printed is the thesis preset itself).
[[nodiscard]] std::vector<Configuration> defaultConfigurations();

/// The configurations of the given choices, each named by its spec; duplicates are kept once.
[[nodiscard]] std::vector<Configuration> configurationsOf(const std::vector<dsp::PipelineChoice>& choices);

/// Reads --config specs; duplicates are kept once. Empty with error set on a bad spec.
[[nodiscard]] std::optional<std::vector<Configuration>> parseConfigurations(const std::vector<std::string>& specs,
                                                                           std::string& error);

} // namespace accelnav::report
