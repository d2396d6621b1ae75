#pragma once

// The report's inputs as a user gives them: session files and folders of sessions, and
// where each session's ground truth lies.

#include "report/experiment_report.h"

#include <optional>
#include <string>
#include <vector>

namespace accelnav::report {

struct SessionInputs {
    std::vector<std::string> files;   ///< sessions in the order given, folders expanded
    std::vector<Skipped> skipped;     ///< inputs that name no session
};

/// Files as given; a folder stands for its *.csv files at any depth, sorted by path,
/// except calibration recordings (names starting with "calibration", as accelnav-cli
/// simulate and the console's wizard write them). A file is never listed twice.
[[nodiscard]] SessionInputs expandSessionInputs(const std::vector<std::string>& inputs);

/// Where the ground truth of a session may be, in the order they are tried:
/// DIR/<stem>.json, DIR/<stem>_ground_truth.json, DIR/<session's folder name>/ground_truth.json
/// (accelnav-cli simulate's layout, for runs/*/session.csv with --ground-truth runs) and,
/// when DIR is the session's own folder, DIR/ground_truth.json.
[[nodiscard]] std::vector<std::string> groundTruthCandidates(const std::string& session, const std::string& directory);

/// Whether any of the sessions (files and folders, as given) has gyro columns.
[[nodiscard]] bool anySessionHasGyro(const std::vector<std::string>& inputs);

/// The report's configurations when the user names none: defaultConfigurations(), with
/// preset imu beside improved when any of the sessions has a gyroscope (docs/formats.md §8).
[[nodiscard]] std::vector<Configuration> defaultConfigurationsFor(const std::vector<std::string>& inputs);

/// The run's warning for a session whose button column is never pressed, so that its button
/// cuts no stroke (docs/formats.md §5); none when it is pressed or there is no such column.
/// Not for a run that cuts its strokes without the button (--segmentation auto).
[[nodiscard]] std::optional<std::string> neverPressedWarning(bool hasButtonColumn, bool pressed);

} // namespace accelnav::report
