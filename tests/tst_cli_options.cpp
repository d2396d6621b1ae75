// accelnav-cli's grammar (core/cli/options.h) on a fixed set of argument vectors: every
// option of every command with good, bad, missing and repeated values, unknown options,
// the help forms and the seed corpus of the cli_options fuzz target. Each vector's parse
// (the usage error, or every option that differs from its default) is compared with the
// one recorded in tests/fixtures/cli_options/parses.txt, which was written by the
// hand-written parser the CLI11 one replaced: the grammar and its messages stay as they were.
//
// Fixture format: pairs of lines, "args: A B C" (each argument escaped, see escape())
// then "=> RESULT". Set ACCELNAV_RECORD_CLI_OPTIONS=1 to rewrite the results from the
// parser of today (only when the grammar is meant to change).

#include "cli/options.h"
#include "dsp/pipeline_choice.h"

#include <QFile>
#include <QTest>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using accelnav::cli::Command;
using accelnav::cli::LiveSource;
using accelnav::cli::Options;
using accelnav::cli::OutputFormat;

const char* const kFixture = ACCELNAV_TEST_FIXTURES "/cli_options/parses.txt";

/// Bytes outside printable ASCII, the backslash and the quote as \xNN; "" for an empty
/// argument; spaces too when `spaces` (they separate the arguments of a line).
std::string escape(const std::string& text, bool spaces)
{
    if (text.empty() && spaces)
        return "\"\"";
    std::string out;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 || byte > 0x7e || c == '\\' || c == '"' || (spaces && c == ' ')) {
            char hex[5];
            std::snprintf(hex, sizeof hex, "\\x%02x", byte);
            out += hex;
        } else {
            out += c;
        }
    }
    return out;
}

std::string unescape(const std::string& text)
{
    if (text == "\"\"")
        return {};
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 3 < text.size() && text[i + 1] == 'x') {
            out += static_cast<char>(std::stoi(text.substr(i + 2, 2), nullptr, 16));
            i += 3;
        } else {
            out += text[i];
        }
    }
    return out;
}

std::vector<std::string> splitArguments(const std::string& line)
{
    std::vector<std::string> args;
    std::size_t from = 0;
    while (from < line.size()) {
        const std::size_t space = line.find(' ', from);
        const std::size_t end = space == std::string::npos ? line.size() : space;
        args.push_back(unescape(line.substr(from, end - from)));
        from = end + 1;
    }
    return args;
}

std::string number(double v)
{
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

const char* commandName(Command c)
{
    switch (c) {
    case Command::Help: return "help";
    case Command::Version: return "version";
    case Command::Process: return "process";
    case Command::Calibrate: return "calibrate";
    case Command::Simulate: return "simulate";
    case Command::Record: return "record";
    case Command::Live: return "live";
    case Command::Report: return "report";
    case Command::Pivot: return "pivot";
    case Command::ClosedWalk: return "closed-walk";
    }
    return "?";
}

const char* formatName(OutputFormat f)
{
    return f == OutputFormat::Json ? "json" : f == OutputFormat::Csv ? "csv" : "text";
}

const char* sourceName(LiveSource s)
{
    switch (s) {
    case LiveSource::None: return "none";
    case LiveSource::Port: return "port";
    case LiveSource::Replay: return "replay";
    case LiveSource::Simulate: return "simulate";
    }
    return "?";
}

template <typename T, typename Show>
std::string optionalText(const std::optional<T>& value, Show show)
{
    return value ? show(*value) : std::string("(none)");
}

std::string listText(const std::vector<std::string>& values)
{
    std::string text = "[";
    for (const std::string& v : values)
        text += (text.size() > 1 ? "," : "") + escape(v, true);
    return text + "]";
}

/// Each --config as the report names it (the spec written back), so that two ways of
/// writing one configuration compare equal, as they do in the report.
std::string configsText(const std::vector<accelnav::dsp::PipelineChoice>& choices)
{
    std::vector<std::string> names;
    for (const accelnav::dsp::PipelineChoice& choice : choices)
        names.push_back(choice.spec());
    return listText(names);
}

template <typename Enum>
std::string nameText(Enum value)
{
    return accelnav::dsp::enumName(value);
}

/// Every field of Options as name=value, in declaration order.
std::vector<std::pair<std::string, std::string>> fields(const Options& o)
{
    auto text = [](const std::string& s) { return escape(s, true); };
    return {
        {"command", commandName(o.command)},
        {"helpTopic", text(o.helpTopic)},
        {"input", text(o.input)},
        {"output", text(o.output)},
        {"calibration", text(o.calibration)},
        {"preset", nameText(o.pipeline.preset)},
        {"integrator", optionalText(o.pipeline.integrator, nameText<accelnav::dsp::IntegratorKind>)},
        {"segmentation", optionalText(o.pipeline.segmentation, nameText<accelnav::dsp::SegmentationMode>)},
        {"zvc", optionalText(o.pipeline.zvc, nameText<accelnav::dsp::ZvcMode>)},
        {"format", formatName(o.format)},
        {"trajectory", o.trajectory ? "true" : "false"},
        {"model", nameText(o.model)},
        {"gravityG", number(o.gravityG)},
        {"strokes", std::to_string(o.strokes)},
        {"lengthCm", number(o.lengthCm)},
        {"seed", std::to_string(o.seed)},
        {"rateHz", number(o.rateHz)},
        {"noiseMg", optionalText(o.noiseMg, number)},
        {"scenario", text(o.scenario)},
        {"source", sourceName(o.source)},
        {"port", text(o.port)},
        {"replay", text(o.replay)},
        {"protocol", nameText(o.protocol)},
        {"baud", std::to_string(o.baud)},
        {"durationS", number(o.durationS)},
        {"realTime", o.realTime ? "true" : "false"},
        {"sixAxis", o.sixAxis ? "true" : "false"},
        {"strokesGiven", o.strokesGiven ? "true" : "false"},
        {"inputs", listText(o.inputs)},
        {"expectedLengthCm", optionalText(o.expectedLengthCm, number)},
        {"groundTruth", text(o.groundTruth)},
        {"match", nameText(o.match)},
        {"configs", configsText(o.configs)},
        {"jobs", std::to_string(o.jobs)},
        {"csvDirectory", text(o.csvDirectory)},
        {"referenceAtStart", o.referenceAtStart ? "true" : "false"},
        {"igtl", o.igtl ? "true" : "false"},
        {"igtlAddress", text(o.igtlAddress)},
        {"igtlPort", std::to_string(o.igtlPort)},
        {"igtlRateHz", number(o.igtlRateHz)},
    };
}

/// The usage error, or the fields that differ from Options{}.
std::string describe(const accelnav::cli::ParseResult& parsed)
{
    if (!parsed.options)
        return "error: " + escape(parsed.error, false);
    if (!parsed.error.empty())
        return "options and an error: " + escape(parsed.error, false);
    const auto defaults = fields(Options{});
    const auto given = fields(*parsed.options);
    std::string text = "ok:";
    for (std::size_t i = 0; i < given.size(); ++i)
        if (given[i].second != defaults[i].second)
            text += " " + given[i].first + "=" + given[i].second;
    return text;
}

std::string describeDefaults()
{
    std::string text = "defaults:";
    for (const auto& [name, value] : fields(Options{}))
        text += " " + name + "=" + value;
    return text;
}

} // namespace

class TestCliOptions final : public QObject {
    Q_OBJECT

private:
    struct Case {
        int line = 0;
        std::string args;
        std::string expected;
    };

    static std::vector<Case> readFixture(std::string& defaults)
    {
        QFile file(QString::fromUtf8(kFixture));
        if (!file.open(QIODevice::ReadOnly))
            return {};
        std::vector<Case> cases;
        int line = 0;
        while (!file.atEnd()) {
            std::string text = file.readLine().toStdString();
            ++line;
            if (!text.empty() && text.back() == '\n')
                text.pop_back();
            if (text.rfind("defaults:", 0) == 0)
                defaults = text;
            else if (text.rfind("args:", 0) == 0)
                cases.push_back({line, text.size() > 6 ? text.substr(6) : std::string{}, {}});
            else if (text.rfind("=> ", 0) == 0 && !cases.empty())
                cases.back().expected = text.substr(3);
        }
        return cases;
    }

    static void record(const std::vector<Case>& cases)
    {
        QFile file(QString::fromUtf8(kFixture));
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        std::string text = describeDefaults() + "\n";
        for (const Case& c : cases)
            text += "args: " + c.args + "\n=> " + describe(accelnav::cli::parseArguments(splitArguments(c.args))) + "\n";
        file.write(text.data(), static_cast<qint64>(text.size()));
    }

private slots:
    void everyRecordedCommandLineParsesAsBefore()
    {
        std::string defaults;
        const std::vector<Case> cases = readFixture(defaults);
        QVERIFY2(cases.size() >= 500, kFixture);
        if (qEnvironmentVariableIsSet("ACCELNAV_RECORD_CLI_OPTIONS")) {
            record(cases);
            QSKIP("fixture rewritten");
        }
        QCOMPARE(describeDefaults(), defaults);
        int differences = 0;
        for (const Case& c : cases) {
            const std::string now = describe(accelnav::cli::parseArguments(splitArguments(c.args)));
            if (now != c.expected && ++differences <= 20)
                qWarning("line %d: args %s\n  recorded %s\n  now      %s", c.line, c.args.c_str(), c.expected.c_str(),
                         now.c_str());
        }
        QCOMPARE(differences, 0);
    }

    void argumentsSurviveTheFixtureEscaping()
    {
        const std::vector<std::string> args = {"", "a b", "\\x41", "\"", "\x01\xff", "--preset=thesis"};
        std::string line;
        for (const std::string& a : args)
            line += (line.empty() ? "" : " ") + escape(a, true);
        QCOMPARE(splitArguments(line), args);
    }
};

QTEST_APPLESS_MAIN(TestCliOptions)
#include "tst_cli_options.moc"
