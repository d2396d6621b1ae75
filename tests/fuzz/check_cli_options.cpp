// The argument parser's promises on any argv (core/cli/options.h, docs/cli.md §1): it gives either
// options or a one-line usage error (exit code 2), never both and never neither; what it
// accepts is within the ranges the commands rely on and has what each command needs.

#include "fuzz_checks.h"
#include "fuzz_support.h"

#include "cli/options.h"

#include <cmath>
#include <string>

namespace accelnav::fuzz {

namespace {

using cli::Command;

/// argv from NUL-separated words; at most 64, so a long input stays a fast input.
[[nodiscard]] std::vector<std::string> splitArguments(std::span<const std::uint8_t> input)
{
    constexpr std::size_t kMaxArguments = 64;
    std::vector<std::string> args;
    std::string current;
    for (const std::uint8_t byte : input) {
        if (byte == 0) {
            args.push_back(current);
            current.clear();
            if (args.size() == kMaxArguments)
                return args;
        } else {
            current.push_back(static_cast<char>(byte));
        }
    }
    if (!current.empty() || (!input.empty() && input.back() != 0))
        args.push_back(current);
    return args;
}

[[nodiscard]] bool within(double value, double low, double high)
{
    return std::isfinite(value) && value >= low && value <= high;
}

/// Whether a value is one its name table lists (not some other number cast to the enum).
template <typename Enum>
[[nodiscard]] bool named(Enum value)
{
    for (const dsp::EnumName<Enum>& entry : enumNames(value))
        if (entry.value == value)
            return true;
    return false;
}

} // namespace

FuzzVerdict checkCliOptions(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::vector<std::string> args = splitArguments(input);
    const cli::ParseResult parsed = cli::parseArguments(args);
    if (!parsed.options) {
        verdict.report = parsed.error;
        verdict.expect(!parsed.error.empty(), "refused without a message");
        return verdict;
    }
    verdict.accepted = args.size();
    verdict.expect(parsed.error.empty(), "options and an error at once");
    const cli::Options& o = *parsed.options;

    verdict.expect(named(o.pipeline.preset), "a preset outside its table");
    verdict.expect(o.model == dsp::CalibrationModel::SixPosition || o.model == dsp::CalibrationModel::Full,
                   std::string("model '") + dsp::toString(o.model) + "' accepted");
    verdict.expect(named(o.protocol), "a protocol outside its table");
    verdict.expect(o.strokes >= 1 && o.strokes <= 100000, "strokes out of range");
    verdict.expect(within(o.lengthCm, 0.01, 100.0), "length out of range");
    verdict.expect(within(o.rateHz, 10.0, 2000.0), "rate out of range");
    verdict.expect(within(o.gravityG, 0.5, 1.5), "gravity out of range");
    verdict.expect(within(o.durationS, 0.0, 7.0 * 24 * 3600), "duration out of range");
    verdict.expect(o.baud == 0 || (o.baud >= 300 && o.baud <= 4000000), "baud out of range");
    verdict.expect(o.seed <= (1ULL << 62), "seed out of range");
    if (o.noiseMg)
        verdict.expect(within(*o.noiseMg, 0.0, 500.0), "noise out of range");
    verdict.expect(!o.pipeline.integrator || named(*o.pipeline.integrator), "an integrator outside its table");
    verdict.expect(!o.pipeline.segmentation || named(*o.pipeline.segmentation), "a segmentation outside its table");
    verdict.expect(!o.pipeline.zvc || named(*o.pipeline.zvc), "a ZVC mode outside its table");

    switch (o.command) {
    case Command::Process:
    case Command::Calibrate:
        verdict.expect(args.size() >= 2, "a file command accepted without its file");
        if (o.command == Command::Calibrate)
            verdict.expect(!o.output.empty(), "calibrate accepted without -o");
        break;
    case Command::Pivot:
        verdict.expect(args.size() >= 2 && !o.input.empty(), "pivot accepted without its recording");
        verdict.expect(!o.output.empty(), "pivot accepted without -o");
        break;
    case Command::ClosedWalk:
        verdict.expect(args.size() >= 2 && !o.input.empty(), "closed-walk accepted without its walk");
        verdict.expect(!o.output.empty(), "closed-walk accepted without -o");
        break;
    case Command::Simulate:
        verdict.expect(!o.output.empty(), "simulate accepted without -o");
        break;
    case Command::Record:
        verdict.expect(!o.output.empty() && !o.port.empty(), "record accepted without -o or --port");
        break;
    case Command::Live:
        verdict.expect(o.source != cli::LiveSource::None, "live accepted without a source");
        if (o.source == cli::LiveSource::Port)
            verdict.expect(args.size() >= 3, "live --port accepted without a device");
        break;
    case Command::Report:
        verdict.expect(!o.inputs.empty(), "report accepted without a session");
        verdict.expect(o.expectedLengthCm.has_value() != !o.groundTruth.empty(),
                       "report accepted without exactly one kind of truth");
        if (o.expectedLengthCm)
            verdict.expect(within(*o.expectedLengthCm, 0.01, 100.0), "expected length out of range");
        verdict.expect(o.jobs >= 0 && o.jobs <= 1024, "jobs out of range");
        verdict.expect(named(o.match), "a match mode outside its table");
        break;
    case Command::Help:
        verdict.expect(!cli::usageText(o.helpTopic).empty(), "an empty usage text");
        break;
    case Command::Version:
        break;
    }
    return verdict;
}

} // namespace accelnav::fuzz
