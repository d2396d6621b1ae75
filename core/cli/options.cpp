#include "cli/options.h"

#include "dsp/pipeline_choice.h"
#include "dsp/simulator_scenarios.h"

#include <charconv>
#include <cmath>
#include <map>
#include <type_traits>

namespace accelnav::cli {

namespace {

const std::map<std::string, std::string>& commandUsage()
{
    static const std::map<std::string, std::string> usage = {
        {"process",
         "accelnav-cli process SESSION.csv [--calibration CAL.json] [--preset improved|thesis]\n"
         "             [--integrator running-sum|trapezoid|simpson13|simpson38|simpson13-printed|simpson38-printed]\n"
         "             [--segmentation button|refined|auto] [--zvc none|constant|linear]\n"
         "             [--json | --csv] [--trajectory] [--reference-at-start] [-o OUT]\n"
         "    Estimates every stroke of a recorded session and prints its distance,\n"
         "    displacement, path length, uncertainty, tilt change and warnings; --json and --csv\n"
         "    add the chained position from the session's '# reference:' lines (or its start).\n"},
        {"calibrate",
         "accelnav-cli calibrate CALIBRATION_SESSION.csv [--model six-position|full] [--gravity-g G]\n"
         "             [--json] -o CAL.json\n"
         "    Finds the still poses of a raw recording, fits the model and judges it;\n"
         "    exits 1 when the calibration is refused.\n"},
        {"simulate",
         "accelnav-cli simulate [--strokes N] [--length-cm L] [--seed S] [--rate-hz 120] [--noise-mg M]\n"
         "             [--scenario NAME] -o DIR\n"
         "    Writes DIR/session.csv, DIR/ground_truth.json, DIR/calibration_session.csv and\n"
         "    DIR/calibration.json for the simulated device (SPEC §8). --scenario picks a family\n"
         "    of pointer behaviour (docs/simulator.md): seed, drift, turn-linear, turn-progress,\n"
         "    drift-turn, tremor, sixteen-bit, thesis-hand.\n"},
        {"record",
         "accelnav-cli record --port DEV [--protocol zstar3|line] [--baud N] [--duration S] -o SESSION.csv\n"
         "    Records a serial pointer to a session file until the duration or Ctrl-C.\n"},
        {"report",
         "accelnav-cli report SESSION... [--calibration CAL.json] (--expected-length-cm L | --ground-truth DIR)\n"
         "             [--match time|order] [--config SPEC]... [--jobs N] [-o report.pdf] [--csv DIR] [--json]\n"
         "    The seed's chapter 4 experiment on recorded sessions (files or folders): every session\n"
         "    through every configuration (--config improved, thesis, thesis,integrator=trapezoid, …;\n"
         "    by default both presets and every integrator on the thesis preset), with the seed's\n"
         "    Appendix A beside them. Exits 1 when a session was skipped.\n"},
        {"live",
         "accelnav-cli live (--port DEV | --replay FILE [--fast] | --simulate) [--protocol zstar3|line] [--baud N]\n"
         "             [--duration S] [--calibration CAL.json] [--preset improved|thesis]\n"
         "             [--reference-at-start] [--igtl [ADDR:]PORT] [--igtl-rate-hz HZ]\n"
         "    Runs the live pipeline and prints one JSON line per finished stroke, then a summary line.\n"
         "    --igtl serves the chained tip position over OpenIGTLink (127.0.0.1 unless ADDR is given;\n"
         "    18944 is the usual port), TRANSFORM StylusTipToReference at HZ (30) and STRING StrokeResult.\n"},
    };
    return usage;
}

bool parseDouble(const std::string& text, double& out)
{
    const char* first = text.data();
    const char* last = first + text.size();
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last && std::isfinite(out);
}

template <typename Int>
bool parseInteger(const std::string& text, Int& out)
{
    const char* first = text.data();
    const char* last = first + text.size();
    const auto [ptr, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && ptr == last;
}

/// What a report command line lacks, or empty when it is complete.
std::string reportUsageProblem(const Options& o)
{
    if (o.inputs.empty())
        return "report needs at least one session file or folder (try accelnav-cli report --help)";
    if (o.expectedLengthCm.has_value() == !o.groundTruth.empty())
        return "report needs one of --expected-length-cm L and --ground-truth DIR";
    return {};
}

/// "[ADDR:]PORT" of --igtl: a port alone keeps the loopback address.
bool parseEndpoint(const std::string& text, std::string& address, int& port, std::string& error)
{
    const std::size_t colon = text.rfind(':');
    const std::string portText = colon == std::string::npos ? text : text.substr(colon + 1);
    long long number = 0;
    if (!parseInteger(portText, number) || number < 1 || number > 65535) {
        error = "option --igtl: '" + text + "' is not [ADDR:]PORT with a port from 1 to 65535";
        return false;
    }
    if (colon != std::string::npos) {
        address = text.substr(0, colon);
        if (address.size() > 2 && address.front() == '[' && address.back() == ']')
            address = address.substr(1, address.size() - 2);   // [::1]:18944
        if (address.empty()) {
            error = "option --igtl: '" + text + "' has an empty address";
            return false;
        }
    }
    port = static_cast<int>(number);
    return true;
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
    for (const char* name : {"process", "calibrate", "simulate", "record", "live", "report"})
        text += "  " + usage.at(name);
    text += "  accelnav-cli --help | --version\n\n"
            "Exit codes: 0 success, 1 processing failed (e.g. calibration refused),\n"
            "2 bad usage or unreadable input (the message names the file and line).\n";
    return text;
}

ParseResult parseArguments(const std::vector<std::string>& args)
{
    ParseResult result;
    Options o;
    if (args.empty()) {
        result.error = "no command given (try --help)";
        return result;
    }

    const std::string& first = args.front();
    static const std::map<std::string, Command> commands = {
        {"process", Command::Process}, {"calibrate", Command::Calibrate}, {"simulate", Command::Simulate},
        {"record", Command::Record},   {"live", Command::Live},         {"report", Command::Report},
    };
    if (first == "--help" || first == "-h" || first == "help") {
        o.command = Command::Help;
        if (args.size() > 1)
            o.helpTopic = args[1];
        result.options = o;
        return result;
    }
    if (first == "--version") {
        o.command = Command::Version;
        result.options = o;
        return result;
    }
    const auto cmd = commands.find(first);
    if (cmd == commands.end()) {
        result.error = "unknown command '" + first + "' (try --help)";
        return result;
    }
    o.command = cmd->second;

    std::vector<std::string> positional;
    int sources = 0;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&](std::string& out) {
            if (i + 1 >= args.size()) {
                result.error = "option " + a + " needs a value";
                return false;
            }
            out = args[++i];
            return true;
        };
        auto number = [&](double& out, double min, double max) {
            std::string text;
            if (!value(text))
                return false;
            if (!parseDouble(text, out) || out < min || out > max) {
                result.error = "option " + a + ": '" + text + "' is not a number from " + std::to_string(min)
                    + " to " + std::to_string(max);
                return false;
            }
            return true;
        };
        auto integer = [&](auto& out, long long min, long long max) {
            std::string text;
            if (!value(text))
                return false;
            long long v = 0;
            if (!parseInteger(text, v) || v < min || v > max) {
                result.error = "option " + a + ": '" + text + "' is not a whole number from " + std::to_string(min)
                    + " to " + std::to_string(max);
                return false;
            }
            out = static_cast<std::remove_reference_t<decltype(out)>>(v);
            return true;
        };
        auto choice = [&](std::string& out, std::initializer_list<const char*> allowed) {
            if (!value(out))
                return false;
            for (const char* c : allowed)
                if (out == c)
                    return true;
            std::string list;
            for (const char* c : allowed) {
                if (!list.empty())
                    list += '|';
                list += c;
            }
            result.error = "option " + a + ": '" + out + "' is not one of " + list;
            return false;
        };

        bool ok = true;
        const Command c = o.command;
        if (a == "--help" || a == "-h") {
            o.helpTopic = first;
            o.command = Command::Help;
            result.options = o;
            return result;
        } else if (a == "-o" || a == "--output") {
            ok = value(o.output);
        } else if (a == "--calibration" && (c == Command::Process || c == Command::Live || c == Command::Report)) {
            ok = value(o.calibration);
        } else if (a == "--preset" && (c == Command::Process || c == Command::Live)) {
            ok = choice(o.preset, {"improved", "thesis"});
        } else if (a == "--integrator" && (c == Command::Process || c == Command::Live)) {
            std::string v;
            ok = choice(v, {"running-sum", "trapezoid", "simpson13", "simpson38", "simpson13-printed", "simpson38-printed"});
            o.integrator = v;
        } else if (a == "--segmentation" && (c == Command::Process || c == Command::Live)) {
            std::string v;
            ok = choice(v, {"button", "refined", "auto"});
            o.segmentation = v;
        } else if (a == "--zvc" && (c == Command::Process || c == Command::Live)) {
            std::string v;
            ok = choice(v, {"none", "constant", "linear"});
            o.zvc = v;
        } else if (a == "--json" && (c == Command::Process || c == Command::Calibrate || c == Command::Report)) {
            o.format = OutputFormat::Json;
        } else if (a == "--csv" && c == Command::Process) {
            o.format = OutputFormat::Csv;
        } else if (a == "--csv" && c == Command::Report) {
            ok = value(o.csvDirectory);
        } else if (a == "--expected-length-cm" && c == Command::Report) {
            double v = 0.0;
            ok = number(v, 0.01, 100.0);
            o.expectedLengthCm = v;
        } else if (a == "--ground-truth" && c == Command::Report) {
            ok = value(o.groundTruth);
        } else if (a == "--match" && c == Command::Report) {
            ok = choice(o.match, {"time", "order"});
        } else if (a == "--config" && c == Command::Report) {
            std::string spec;
            std::string problem;
            ok = value(spec);
            if (ok && !dsp::parsePipelineChoice(spec, problem)) {
                result.error = "option --config: " + problem;
                return result;
            }
            o.configs.push_back(spec);
        } else if (a == "--jobs" && c == Command::Report) {
            ok = integer(o.jobs, 0, 1024);
        } else if (a == "--trajectory" && c == Command::Process) {
            o.trajectory = true;
        } else if (a == "--model" && c == Command::Calibrate) {
            ok = choice(o.model, {"six-position", "full"});
        } else if (a == "--gravity-g" && c == Command::Calibrate) {
            ok = number(o.gravityG, 0.5, 1.5);
        } else if (a == "--strokes" && c == Command::Simulate) {
            ok = integer(o.strokes, 1, 100000);
        } else if (a == "--length-cm" && c == Command::Simulate) {
            ok = number(o.lengthCm, 0.01, 100.0);
        } else if (a == "--seed" && c == Command::Simulate) {
            ok = integer(o.seed, 0, 1LL << 62);
        } else if (a == "--rate-hz" && c == Command::Simulate) {
            ok = number(o.rateHz, 10.0, 2000.0);
        } else if (a == "--scenario" && c == Command::Simulate) {
            ok = value(o.scenario);
            if (ok && !dsp::scenarioSettings(o.scenario, 1, 1)) {
                std::string names;
                for (const dsp::SimulatorScenario& sc : dsp::simulatorScenarios())
                    names += (names.empty() ? "" : "|") + std::string(sc.name);
                result.error = "option --scenario: '" + o.scenario + "' is not one of " + names;
                ok = false;
            }
        } else if (a == "--noise-mg" && c == Command::Simulate) {
            double v = 0.0;
            ok = number(v, 0.0, 500.0);
            o.noiseMg = v;
        } else if (a == "--port" && (c == Command::Record || c == Command::Live)) {
            ok = value(o.port);
            o.source = LiveSource::Port;
            ++sources;
        } else if (a == "--replay" && c == Command::Live) {
            ok = value(o.replay);
            o.source = LiveSource::Replay;
            ++sources;
        } else if (a == "--fast" && c == Command::Live) {
            o.realTime = false;
        } else if (a == "--simulate" && c == Command::Live) {
            o.source = LiveSource::Simulate;
            ++sources;
        } else if (a == "--protocol" && (c == Command::Record || c == Command::Live)) {
            ok = choice(o.protocol, {"zstar3", "line"});
        } else if (a == "--baud" && (c == Command::Record || c == Command::Live)) {
            ok = integer(o.baud, 300, 4000000);
        } else if (a == "--duration" && (c == Command::Record || c == Command::Live)) {
            ok = number(o.durationS, 0.0, 7.0 * 24 * 3600);
        } else if (a == "--reference-at-start" && (c == Command::Process || c == Command::Live)) {
            o.referenceAtStart = true;
        } else if (a == "--igtl" && c == Command::Live) {
            std::string text;
            ok = value(text) && parseEndpoint(text, o.igtlAddress, o.igtlPort, result.error);
            o.igtl = true;
        } else if (a == "--igtl-rate-hz" && c == Command::Live) {
            ok = number(o.igtlRateHz, 1.0, 1000.0);
        } else if (a.size() > 1 && a[0] == '-') {
            result.error = "unknown option '" + a + "' for " + first + " (try accelnav-cli " + first + " --help)";
            return result;
        } else {
            positional.push_back(a);
        }
        if (!ok)
            return result;
    }

    if (o.command == Command::Report) {
        o.inputs = std::move(positional);
        result.error = reportUsageProblem(o);
        if (result.error.empty())
            result.options = o;
        return result;
    }
    const bool needsInput = o.command == Command::Process || o.command == Command::Calibrate;
    if (needsInput) {
        if (positional.size() != 1) {
            result.error = first + " needs exactly one session file (try accelnav-cli " + first + " --help)";
            return result;
        }
        o.input = positional.front();
    } else if (!positional.empty()) {
        result.error = "unexpected argument '" + positional.front() + "' for " + first;
        return result;
    }
    if ((o.command == Command::Calibrate || o.command == Command::Simulate || o.command == Command::Record)
        && o.output.empty()) {
        result.error = first + " needs -o " + (o.command == Command::Simulate ? "DIR" : "FILE");
        return result;
    }
    if (o.command == Command::Record && o.port.empty()) {
        result.error = "record needs --port DEV";
        return result;
    }
    if (o.command == Command::Live && sources > 1) {
        result.error = "live takes only one of --port, --replay and --simulate";
        return result;
    }
    if (o.command == Command::Live && o.source == LiveSource::None) {
        result.error = "live needs one of --port DEV, --replay FILE or --simulate";
        return result;
    }
    result.options = o;
    return result;
}

} // namespace accelnav::cli
