#include "cli/options.h"

#include "cli/cli.h"
#include "dsp/simulator_scenarios.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <type_traits>

namespace accelnav::cli {

namespace {

using dsp::enumChoices;
using Protocol = acquisition::SourceConfig::Protocol;

/// The models a calibration can be fitted with (identity is no fit).
const std::vector<dsp::CalibrationModel> kFittedModels = {dsp::CalibrationModel::SixPosition, dsp::CalibrationModel::Full};

const std::map<std::string, std::string>& commandUsage()
{
    static const std::map<std::string, std::string> usage = {
        {"process",
         "accelnav-cli process SESSION.csv [--calibration CAL.json] [--preset " + enumChoices<dsp::Preset>() + "]\n"
         "             [--integrator " + enumChoices<dsp::IntegratorKind>() + "]\n"
         "             [--segmentation " + enumChoices<dsp::SegmentationMode>() + "] [--zvc " + enumChoices<dsp::ZvcMode>() + "]\n"
         "             [--json | --csv] [--trajectory] [--reference-at-start] [-o OUT]\n"
         "    Estimates every stroke of a recorded session and prints its distance,\n"
         "    displacement, path length, uncertainty, tilt change and warnings; --json and --csv\n"
         "    add the chained position from the session's '# reference:' lines (or its start).\n"},
        {"calibrate",
         "accelnav-cli calibrate CALIBRATION_SESSION.csv [--model "
             + enumChoices(kFittedModels) + "] [--gravity-g G]\n"
         "             [--json] -o CAL.json\n"
         "    Finds the still poses of a raw recording, fits the model and judges it;\n"
         "    exits 1 when the calibration is refused.\n"},
        {"simulate",
         "accelnav-cli simulate [--strokes N] [--length-cm L] [--seed S] [--rate-hz 120] [--noise-mg M]\n"
         "             [--scenario NAME] -o DIR\n"
         "    Writes DIR/session.csv, DIR/ground_truth.json, DIR/calibration_session.csv and\n"
         "    DIR/calibration.json for the simulated device (docs/simulator.md §2). --scenario picks a family\n"
         "    of pointer behaviour (docs/simulator.md): seed, drift, turn-linear, turn-progress,\n"
         "    drift-turn, tremor, sixteen-bit, thesis-hand; a 6-axis pointer (accelerometer and gyroscope,\n"
         "    200 Hz unless --rate-hz) with imu-square, imu-triangle, imu-pentagon, imu-turns, imu-steady,\n"
         "    which also writes DIR/pivot_session.csv (docs/simulator.md §5).\n"},
        {"record",
         "accelnav-cli record --port DEV [--protocol " + enumChoices<Protocol>() + "] [--baud N] [--duration S] -o SESSION.csv\n"
         "    Records a serial pointer to a session file until the duration or Ctrl-C.\n"},
        {"report",
         "accelnav-cli report SESSION... [--calibration CAL.json] (--expected-length-cm L | --ground-truth DIR)\n"
         "             [--match " + enumChoices<report::MatchMode>() + "] [--config SPEC]... [--jobs N] [-o report.pdf] [--csv DIR] [--json]\n"
         "    The seed's chapter 4 experiment on recorded sessions (files or folders): every session\n"
         "    through every configuration (--config improved, thesis, thesis,integrator=trapezoid, …;\n"
         "    by default both presets and every integrator on the thesis preset), with the seed's\n"
         "    Appendix A beside them. Exits 1 when a session was skipped.\n"},
        {"live",
         "accelnav-cli live (--port DEV | --replay FILE [--fast] | --simulate [--six-axis] [--seed S] [--strokes N] [--fast])\n"
         "             [--protocol " + enumChoices<Protocol>() + "] [--baud N] [--duration S] [--calibration CAL.json]\n"
         "             [--preset " + enumChoices<dsp::Preset>() + "] [--reference-at-start] [--igtl [ADDR:]PORT] [--igtl-rate-hz HZ]\n"
         "    Runs the live pipeline and prints one JSON line per finished stroke, then a summary line.\n"
         "    --simulate is the console's simulated pointer (seed S, 1 by default) with its factory\n"
         "    calibration unless --calibration is given; --six-axis makes it the 6-axis pointer\n"
         "    (accelerometer and gyroscope at 200 Hz, its factory calibration with the gyro bias and\n"
         "    the tip offset; docs/simulator.md §5); --strokes N ends it after N strokes.\n"
         "    --igtl serves the chained tip position over OpenIGTLink (127.0.0.1 unless ADDR is given;\n"
         "    18944 is the usual port), TRANSFORM StylusTipToReference at HZ (30) and STRING StrokeResult.\n"},
        {"pivot",
         "accelnav-cli pivot PIVOT.csv [--calibration CAL.json] [--json] -o OUT.json\n"
         "    Fits the tip's offset from the sensor to a 6-axis recording of the pointer turned about its\n"
         "    tip held in a divot (a rest first, then turns about two axes); OUT is CAL with tip_offset_cm\n"
         "    and pivot_residual_mm. Exits 1 when the recording is refused.\n"},
        {"closed-walk",
         "accelnav-cli closed-walk WALK.csv [--calibration CAL.json] [--json] -o OUT.json\n"
         "    Fits a foot-mounted sensor's accelerometer rotation from its gyro about the foot's lateral\n"
         "    axis to a 6-axis walk without a button that ends where it began (its end height);\n"
         "    OUT is CAL with accel_rotation_deg. Exits 1 when the walk is refused.\n"},
    };
    return usage;
}

/// The whole text as a number (finite, for a double); from_chars takes no sign '+' and no spaces.
template <typename Number>
bool parseNumber(const std::string& text, Number& out)
{
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    const bool finite = std::is_integral_v<Number> || std::isfinite(static_cast<double>(out));
    return ec == std::errc() && ptr == text.data() + text.size() && finite;
}

/// A usage error with the message accelnav-cli prints, raised from inside CLI11's parse.
[[noreturn]] void refuse(const std::string& message)
{
    throw CLI::ParseError(message, kExitUsage);
}

/// A setter for an option's value: out = value, converted to out's type.
template <typename T>
auto into(T& out)
{
    return [&out](const auto& value) { out = static_cast<T>(value); };
}

/// "[ADDR:]PORT" of --igtl: a port alone keeps the loopback address.
void parseEndpoint(const std::string& text, std::string& address, int& port)
{
    const std::size_t colon = text.rfind(':');
    const std::string portText = colon == std::string::npos ? text : text.substr(colon + 1);
    long long number = 0;
    if (!parseNumber(portText, number) || number < 1 || number > 65535)
        refuse("option --igtl: '" + text + "' is not [ADDR:]PORT with a port from 1 to 65535");
    if (colon != std::string::npos) {
        address = text.substr(0, colon);
        if (address.size() > 2 && address.front() == '[' && address.back() == ']')
            address = address.substr(1, address.size() - 2);   // [::1]:18944
        if (address.empty())
            refuse("option --igtl: '" + text + "' has an empty address");
    }
    port = static_cast<int>(number);
}

/// CLI11 reads more than accelnav-cli's grammar: "--name=value", "-oFILE", "--" and
/// "[a,b]" lists. Every argument that is not exactly an option name is therefore handed
/// over behind this mark, which CLI11 takes for a plain word, and unmarked when read.
constexpr char kPlainMark = '\x1e';

std::string unmarked(const std::string& text)
{
    return !text.empty() && text.front() == kPlainMark ? text.substr(1) : text;
}

/// One subcommand's grammar on CLI11: the options it owns, each checked as it is read so
/// that the first problem in the command line is the one reported and the last of a
/// repeated option the one kept; then what the words left over must be.
class CommandParser final {
public:
    CommandParser(Command command, std::string name)
        : m_name(std::move(name))
    {
        m_options.command = command;
        m_app.set_help_flag();   // --help is accelnav-cli's own: it ends the parse where it stands
        m_app.allow_extras();    // unknown options and positionals are judged in finish()
        addOptions(command);
    }

    [[nodiscard]] ParseResult parse(const std::vector<std::string>& args);

private:
    void addValue(const std::string& names, std::function<void(const std::string&)> apply)
    {
        m_app.add_option_function<std::string>(names, [apply](const std::string& v) { apply(unmarked(v)); })
            ->trigger_on_parse();
    }
    void addFlag(const std::string& names, std::function<void()> apply)
    {
        m_app.add_flag_callback(names, std::move(apply))->trigger_on_parse();
    }
    /// A number from min to max: double, or long long for a whole number.
    template <typename Number>
    void addRange(const std::string& name, Number min, Number max, std::type_identity_t<std::function<void(Number)>> apply);
    template <typename Enum>
    void addChoice(const std::string& name, std::function<void(Enum)> apply,
                   std::vector<Enum> allowed = dsp::enumValues<Enum>());

    void addOptions(Command c);
    void addPipelineOptions();
    void addSourceOptions(Command c);
    void addSimulateOptions();
    void addReportOptions();

    [[nodiscard]] std::vector<std::string> cli11Arguments(const std::vector<std::string>& args) const;
    [[nodiscard]] std::optional<std::string> unknownOptionSoFar() const;
    [[nodiscard]] ParseResult refused(const std::string& raised) const
    {
        return {std::nullopt, unknownOptionSoFar().value_or(raised)};
    }
    [[nodiscard]] ParseResult finish();
    [[nodiscard]] std::string missingPart() const;

    std::string m_name;
    CLI::App m_app;
    Options m_options;
    int m_sources = 0;   ///< --port, --replay and --simulate given, repeats counted
};

template <typename Number>
void CommandParser::addRange(const std::string& name, Number min, Number max,
                             std::type_identity_t<std::function<void(Number)>> apply)
{
    addValue(name, [name, min, max, apply](const std::string& text) {
        Number v{};
        if (!parseNumber(text, v) || v < min || v > max)
            refuse("option " + name + ": '" + text + "' is not a " + (std::is_integral_v<Number> ? "whole " : "")
                   + "number from " + std::to_string(min) + " to " + std::to_string(max));
        apply(v);
    });
}

template <typename Enum>
void CommandParser::addChoice(const std::string& name, std::function<void(Enum)> apply, std::vector<Enum> allowed)
{
    addValue(name, [name, apply, allowed](const std::string& text) {
        const std::optional<Enum> value = dsp::enumFromName<Enum>(text);
        if (!value || std::find(allowed.begin(), allowed.end(), *value) == allowed.end())
            refuse("option " + name + ": '" + text + "' is not one of " + enumChoices(allowed));
        apply(*value);
    });
}

void CommandParser::addOptions(Command c)
{
    Options& o = m_options;
    addFlag("-h,--help", [] { throw CLI::CallForHelp(); });
    addValue("-o,--output", into(o.output));
    if (c == Command::Process || c == Command::Live || c == Command::Report || c == Command::Pivot
        || c == Command::ClosedWalk)
        addValue("--calibration", into(o.calibration));
    if (c == Command::Process || c == Command::Live)
        addPipelineOptions();
    if (c == Command::Process || c == Command::Calibrate || c == Command::Report || c == Command::Pivot
        || c == Command::ClosedWalk)
        addFlag("--json", [&o] { o.format = OutputFormat::Json; });
    if (c == Command::Process) {
        addFlag("--csv", [&o] { o.format = OutputFormat::Csv; });
        addFlag("--trajectory", [&o] { o.trajectory = true; });
    }
    if (c == Command::Calibrate) {
        addChoice<dsp::CalibrationModel>("--model", into(o.model), kFittedModels);
        addRange("--gravity-g", 0.5, 1.5, into(o.gravityG));
    }
    if (c == Command::Simulate)
        addSimulateOptions();
    if (c == Command::Record || c == Command::Live)
        addSourceOptions(c);
    if (c == Command::Report)
        addReportOptions();
}

void CommandParser::addPipelineOptions()
{
    dsp::PipelineChoice& p = m_options.pipeline;
    addChoice<dsp::Preset>("--preset", [this, &p](dsp::Preset preset) {
        p.preset = preset;
        m_options.presetGiven = true;
    });
    addChoice<dsp::IntegratorKind>("--integrator", into(p.integrator));
    addChoice<dsp::SegmentationMode>("--segmentation", into(p.segmentation));
    addChoice<dsp::ZvcMode>("--zvc", into(p.zvc));
    addFlag("--reference-at-start", [this] { m_options.referenceAtStart = true; });
}

void CommandParser::addSourceOptions(Command c)
{
    Options& o = m_options;
    auto choose = [this](LiveSource s) {
        m_options.source = s;
        ++m_sources;
    };
    addValue("--port", [&o, choose](const std::string& v) {
        o.port = v;
        choose(LiveSource::Port);
    });
    addChoice<Protocol>("--protocol", into(o.protocol));
    addRange<long long>("--baud", 300, 4000000, into(o.baud));
    addRange("--duration", 0.0, 7.0 * 24 * 3600, into(o.durationS));
    if (c != Command::Live)
        return;
    addValue("--replay", [&o, choose](const std::string& v) {
        o.replay = v;
        choose(LiveSource::Replay);
    });
    addFlag("--simulate", [choose] { choose(LiveSource::Simulate); });
    addFlag("--six-axis", [&o] { o.sixAxis = true; });
    addRange<long long>("--strokes", 1, 100000, [&o](long long n) {
        o.strokes = static_cast<int>(n);
        o.strokesGiven = true;
    });
    addRange<long long>("--seed", 0, 1LL << 62, into(o.seed));
    addFlag("--fast", [&o] { o.realTime = false; });
    addValue("--igtl", [&o](const std::string& v) {
        parseEndpoint(v, o.igtlAddress, o.igtlPort);
        o.igtl = true;
    });
    addRange("--igtl-rate-hz", 1.0, 1000.0, into(o.igtlRateHz));
}

void CommandParser::addSimulateOptions()
{
    Options& o = m_options;
    addRange<long long>("--strokes", 1, 100000, into(o.strokes));
    addRange("--length-cm", 0.01, 100.0, into(o.lengthCm));
    addRange<long long>("--seed", 0, 1LL << 62, into(o.seed));
    addRange("--rate-hz", 10.0, 2000.0, [&o](double v) {
        o.rateHz = v;
        o.rateGiven = true;
    });
    addRange("--noise-mg", 0.0, 500.0, into(o.noiseMg));
    addValue("--scenario", [&o](const std::string& v) {
        o.scenario = v;
        std::string names;
        for (const dsp::SimulatorScenario& sc : dsp::simulatorScenarios())
            names += (names.empty() ? "" : "|") + std::string(sc.name);
        // The message lists the accelerometer-only families as it always has; the 6-axis
        // ones (imu-…) are in the command's help.
        if (!dsp::scenarioSettings(v, 1, 1) && !dsp::findImuScenario(v))
            refuse("option --scenario: '" + v + "' is not one of " + names);
    });
}

void CommandParser::addReportOptions()
{
    Options& o = m_options;
    addValue("--csv", into(o.csvDirectory));
    addRange("--expected-length-cm", 0.01, 100.0, into(o.expectedLengthCm));
    addValue("--ground-truth", into(o.groundTruth));
    addChoice<report::MatchMode>("--match", into(o.match));
    addValue("--config", [&o](const std::string& spec) {
        std::string problem;
        const std::optional<dsp::PipelineChoice> choice = dsp::parsePipelineChoice(spec, problem);
        if (!choice)
            refuse("option --config: " + problem);
        o.configs.push_back(*choice);
    });
    addRange<long long>("--jobs", 0, 1024, into(o.jobs));
}

std::vector<std::string> CommandParser::cli11Arguments(const std::vector<std::string>& args) const
{
    std::vector<std::string> reversed;   // CLI11 takes its arguments last first
    for (auto it = args.rbegin(); it + 1 != args.rend(); ++it) {
        const bool optionName = it->size() > 1 && it->front() == '-' && m_app.get_option_no_throw(*it) != nullptr;
        reversed.push_back(optionName ? *it : kPlainMark + *it);
    }
    return reversed;
}

/// The first word read so far that looks like an option but is none of this command's:
/// it came before whatever CLI11 stopped at, so it is the problem to report.
std::optional<std::string> CommandParser::unknownOptionSoFar() const
{
    for (const std::string& word : m_app.remaining()) {
        const std::string a = unmarked(word);
        if (a.size() > 1 && a[0] == '-')
            return "unknown option '" + a + "' for " + m_name + " (try accelnav-cli " + m_name + " --help)";
    }
    return std::nullopt;
}

ParseResult CommandParser::parse(const std::vector<std::string>& args)
{
    std::vector<std::string> words = cli11Arguments(args);
    try {
        m_app.parse(words);
    } catch (const CLI::CallForHelp&) {
        if (const std::optional<std::string> unknown = unknownOptionSoFar())
            return {std::nullopt, *unknown};
        m_options.helpTopic = m_name;
        m_options.command = Command::Help;
        return {m_options, {}};
    } catch (const CLI::ArgumentMismatch&) {
        // An option's value is taken whatever it looks like, so only the last word can lack one.
        return refused("option " + args.back() + " needs a value");
    } catch (const CLI::ParseError& e) {
        return refused(e.what());
    }
    return finish();
}

/// What the command still lacks once every option is read, or empty.
std::string CommandParser::missingPart() const
{
    const Command c = m_options.command;
    if (c == Command::Report && m_options.inputs.empty())
        return "report needs at least one session file or folder (try accelnav-cli report --help)";
    if (c == Command::Report && m_options.expectedLengthCm.has_value() == !m_options.groundTruth.empty())
        return "report needs one of --expected-length-cm L and --ground-truth DIR";
    if ((c == Command::Calibrate || c == Command::Simulate || c == Command::Record || c == Command::Pivot
         || c == Command::ClosedWalk)
        && m_options.output.empty())
        return m_name + " needs -o " + (c == Command::Simulate ? "DIR" : "FILE");
    if (c == Command::Record && m_options.port.empty())
        return "record needs --port DEV";
    if (c == Command::Live && m_sources > 1)
        return "live takes only one of --port, --replay and --simulate";
    if (c == Command::Live && m_options.source == LiveSource::None)
        return "live needs one of --port DEV, --replay FILE or --simulate";
    if (c == Command::Live && m_options.source != LiveSource::Simulate && (m_options.sixAxis || m_options.strokesGiven))
        return std::string("live ") + (m_options.sixAxis ? "--six-axis" : "--strokes") + " is an option of --simulate";
    return {};
}

ParseResult CommandParser::finish()
{
    if (const std::optional<std::string> unknown = unknownOptionSoFar())
        return {std::nullopt, *unknown};
    std::vector<std::string> positional;
    for (const std::string& word : m_app.remaining())
        positional.push_back(unmarked(word));
    const Command c = m_options.command;
    std::string problem;
    if (std::find(positional.begin(), positional.end(), std::string()) != positional.end()) {
        problem = m_name + " was given an empty file name";
    } else if (c == Command::Report) {
        m_options.inputs = std::move(positional);
    } else if (c == Command::Process || c == Command::Calibrate || c == Command::Pivot || c == Command::ClosedWalk) {
        if (positional.size() == 1)
            m_options.input = positional.front();
        else
            problem = m_name + " needs exactly one "
                + (c == Command::Pivot ? "pivot recording" : c == Command::ClosedWalk ? "walk" : "session file")
                + " (try accelnav-cli " + m_name + " --help)";
    } else if (!positional.empty()) {
        problem = "unexpected argument '" + positional.front() + "' for " + m_name;
    }
    if (problem.empty())
        problem = missingPart();
    if (!problem.empty())
        return {std::nullopt, problem};
    return {m_options, {}};
}

} // namespace

std::string usageText(const std::string& topic)
{
    const auto& usage = commandUsage();
    if (const auto it = usage.find(topic); it != usage.end())
        return "usage: " + it->second;
    std::string text =
        "accelnav-cli: the accelnav estimator pipeline without the console\n\n"
        "usage:\n";
    for (const dsp::EnumName<Command>& command : kCommandNames)
        text += "  " + usage.at(command.name);
    text += "  accelnav-cli --help | --version\n\n"
            "Exit codes: 0 success, 1 processing failed (e.g. calibration refused),\n"
            "2 bad usage or unreadable input (the message names the file and line).\n";
    return text;
}

ParseResult parseArguments(const std::vector<std::string>& args)
{
    if (args.empty())
        return {std::nullopt, "no command given (try --help)"};
    const std::string& first = args.front();
    Options o;
    if (first == "--help" || first == "-h" || first == "help") {
        o.command = Command::Help;
        o.helpTopic = args.size() > 1 ? args[1] : std::string{};
        return {o, {}};
    }
    if (first == "--version") {
        o.command = Command::Version;
        return {o, {}};
    }
    const std::optional<Command> command = dsp::enumFromName<Command>(first);
    if (!command)
        return {std::nullopt, "unknown command '" + first + "' (try --help)"};
    return CommandParser(*command, first).parse(args);
}

} // namespace accelnav::cli
