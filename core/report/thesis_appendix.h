#pragma once

// The seed's own experiment as a result set: Appendix A (150 strokes of 3 cm, embedded
// from data/thesis/appendix_a.csv) read as a configuration named thesis-appendix-a, and
// Tables 4.2–4.3 as printed, which the appendix's rows do not reproduce.

#include "io/file_error.h"
#include "report/experiment_report.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <string>

namespace accelnav::report {

/// The nominal stroke length of the seed's experiment, cm (seed §4.2).
inline constexpr double kThesisStrokeLengthCm = 3.0;
/// The appendix as embedded in the library (Qt resource).
inline constexpr const char* kThesisAppendixResource = ":/accelnav/thesis/appendix_a.csv";

/// Tables 4.2 and 4.3 and the histogram counts of §4.2, exactly as the seed prints them.
struct ThesisPrintedTables {
    int strokes = 150;
    double meanDurationS = 0.5735;
    double meanAccelCmS2 = 0.4955;
    double meanAccelStdCmS2 = 67.6676;
    double meanDistanceCm = 2.5723;
    double rmsCm = 1.2897;
    double meanCm = 1.0713;
    double maxCm = 2.9571;
    double minCm = 0.0500;
    int underHalfCm = 53;        ///< "53 registros … error menor a 0.5cm"
    int halfToOneCm = 40;        ///< "40 registros … entre 0.5cm y 1cm"
};

/// Parses the appendix CSV (stroke,time_s,accel_mean_cm_s2,accel_std_cm_s2,distance_cm,
/// error_cm; '#' comments) into a configuration with its statistics; name stands for the
/// file in "file:line: reason" messages.
[[nodiscard]] std::optional<io::FileError> parseThesisAppendix(const QByteArray& csv, const std::string& name,
                                                               ConfigurationReport& out);
/// The embedded appendix; it always reads (a test guards the resource).
[[nodiscard]] ConfigurationReport thesisAppendix();

/// Why the printed Table 4.3 differs from the statistics of the appendix's rows, with the
/// numbers of both (translated when the console has a translator installed).
[[nodiscard]] QString printedTableNote(const ConfigurationReport& appendix, const ThesisPrintedTables& printed = {});

} // namespace accelnav::report
