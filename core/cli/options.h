#pragma once

// Command-line grammar of accelnav-cli (docs/cli.md §1), parsed into plain values with no
// side effects, so it can be tested and fuzzed on its own.

#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/enum_names.h"
#include "dsp/pipeline_choice.h"
#include "report/experiment_report.h"

#include <optional>
#include <string>
#include <vector>

namespace accelnav::cli {

enum class Command { Help, Version, Process, Calibrate, Simulate, Record, Live, Report, Pivot, ClosedWalk };

/// The subcommands by the name they are typed with (Help and Version are options, not names).
inline constexpr dsp::EnumNames<Command, 8> kCommandNames = {{
    {Command::Process, "process"},
    {Command::Calibrate, "calibrate"},
    {Command::Simulate, "simulate"},
    {Command::Record, "record"},
    {Command::Live, "live"},
    {Command::Report, "report"},
    {Command::Pivot, "pivot"},
    {Command::ClosedWalk, "closed-walk"},
}};
constexpr const auto& enumNames(Command) { return kCommandNames; }

enum class OutputFormat { Text, Json, Csv };

enum class LiveSource { None, Port, Replay, Simulate };

/// Every option of every subcommand; each command reads the ones it owns.
struct Options {
    Command command = Command::Help;
    std::string helpTopic;                 ///< `accelnav-cli help process`, `process --help`
    // process / calibrate / record
    std::string input;                     ///< SESSION.csv (pivot: PIVOT.csv, closed-walk: WALK.csv)
    std::string output;                    ///< -o: file or directory; empty = stdout
    std::string calibration;               ///< --calibration CAL.json
    dsp::PipelineChoice pipeline;          ///< --preset and the --integrator/--segmentation/--zvc overrides
    bool presetGiven = false;              ///< --preset was on the line (else imu for a session with a gyro)
    OutputFormat format = OutputFormat::Text;
    bool trajectory = false;
    // calibrate
    dsp::CalibrationModel model = dsp::CalibrationModel::SixPosition;
    double gravityG = 1.0;
    // simulate
    int strokes = 150;
    double lengthCm = 3.0;
    unsigned long long seed = 1;
    double rateHz = 120.0;
    bool rateGiven = false;                ///< --rate-hz was given (the 6-axis families default to 200 Hz)
    std::optional<double> noiseMg;
    std::string scenario;                  ///< --scenario: a family of simulator_scenarios.h; empty = the seed's experiment
    // record / live
    LiveSource source = LiveSource::None;
    std::string port;
    std::string replay;
    acquisition::SourceConfig::Protocol protocol = acquisition::SourceConfig::Protocol::Zstar3;
    int baud = 0;                          ///< 0: the protocol's default
    double durationS = 0.0;                ///< 0: until interrupted
    bool realTime = true;                  ///< replay at recorded speed
    bool sixAxis = false;                  ///< live --simulate --six-axis: the 6-axis simulated pointer
    bool strokesGiven = false;             ///< live --simulate --strokes N (else strokes forever)
    // report (also input-free -o: the PDF; --calibration; --json)
    std::vector<std::string> inputs;       ///< SESSION... files or folders
    std::optional<double> expectedLengthCm;
    std::string groundTruth;               ///< --ground-truth DIR
    report::MatchMode match = report::MatchMode::ByTime;   ///< --match (ground truth only)
    std::vector<dsp::PipelineChoice> configs;              ///< --config SPEC, in the order given
    int jobs = 0;                          ///< 0: one thread per core
    std::string csvDirectory;              ///< --csv DIR
    // chained position (process, live)
    bool referenceAtStart = false;         ///< --reference-at-start: ignore the session's "# reference:" lines
    // live: OpenIGTLink server
    bool igtl = false;                     ///< --igtl given
    std::string igtlAddress = "127.0.0.1"; ///< loopback unless an address is given
    int igtlPort = 18944;
    double igtlRateHz = 30.0;              ///< --igtl-rate-hz: TRANSFORM messages per second
};

/// A parse either gives Options or a usage error to print (exit code 2).
struct ParseResult {
    std::optional<Options> options;
    std::string error;
};

[[nodiscard]] ParseResult parseArguments(const std::vector<std::string>& args);

/// The usage text, whole or for one subcommand.
[[nodiscard]] std::string usageText(const std::string& topic = {});

} // namespace accelnav::cli
