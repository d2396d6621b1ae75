// The session reader's promises on any file (core/io/session_reader.h, docs/formats.md §2): it ends,
// it hands out only finite samples in non-decreasing time with valid button and sensor
// values and a gyro reading exactly when the header has gyro columns, a refusal is a typed
// error naming the file and the line (or byte offset) unless the problem has no line (an
// empty file, a file ending before its header), the warning list stays bounded, and the
// size of the read buffer changes nothing for lines that fit it. What it hands out goes on
// through the 6-axis sample clock (docs/pipeline.md §14.1): every row placed at a finite time
// no earlier than the one before, or counted as a repeat, and a sensor's stamps kept.

#include "fuzz_checks.h"
#include "fuzz_support.h"

#include "dsp/inertial/sample_clock.h"
#include "io/session_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace accelnav::fuzz {

namespace {

using io::FileError;
using io::FileErrorKind;
using io::SessionReader;

constexpr const char* kName = "fuzz.csv";

struct Read {
    bool opened = false;
    std::vector<dsp::Sample> samples;
    std::optional<FileError> error;
    std::vector<io::FileWarning> warnings;
    double sampleRateHz = 0.0;
};

/// The problems that have no line: the file as a whole is wrong.
[[nodiscard]] bool hasNoLine(FileErrorKind kind)
{
    return kind == FileErrorKind::EmptyFile || kind == FileErrorKind::MissingHeader
        || kind == FileErrorKind::NoSamples || kind == FileErrorKind::SampleRateEstimated
        || kind == FileErrorKind::RepeatedTimeStamps;
}

void checkProblem(const FileError& problem, std::int64_t lines, std::size_t bytes, FuzzVerdict& verdict,
                  const std::string& prefix)
{
    const std::string text = problem.toString();
    if (problem.file != kName)
        verdict.violate(prefix + "'" + text + "' does not name the file");
    if (problem.reason.empty())
        verdict.violate(prefix + "a problem without a reason");
    if (problem.line < 0 || problem.line > lines)
        verdict.violate(prefix + "'" + text + "' names line " + std::to_string(problem.line) + " of "
                        + std::to_string(lines));
    if (problem.line == 0 && !hasNoLine(problem.kind))
        verdict.violate(prefix + "'" + text + "' (" + io::toString(problem.kind) + ") names no line");
    if (problem.byteOffset >= static_cast<std::int64_t>(bytes) && bytes > 0)
        verdict.violate(prefix + "'" + text + "' points past the file");
}

Read read(const std::string& bytes, const SessionReader::Settings& settings, FuzzVerdict& verdict, const char* run)
{
    const std::string prefix = std::string(run) + ": ";
    SessionReader reader(settings);
    Read result;
    result.opened = reader.openBytes(bytes, kName);
    if (!result.opened && !reader.error())
        verdict.violate(prefix + "openBytes failed without an error");
    const auto newlines = static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
    dsp::Sample sample;
    // Each call reads at least one line, so more samples than lines means it does not end.
    while (reader.next(sample)) {
        result.samples.push_back(sample);
        if (result.samples.size() > newlines + 1) {
            verdict.violate(prefix + "more samples than lines");
            break;
        }
    }
    if (reader.next(sample))
        verdict.violate(prefix + "next() gave a sample after it had returned false");
    result.error = reader.error();
    result.warnings = reader.warnings();
    result.sampleRateHz = reader.sampleRateHz();

    double lastTimeS = 0.0;
    for (std::size_t i = 0; i < result.samples.size(); ++i) {
        const dsp::Sample& s = result.samples[i];
        if (!std::isfinite(s.tS) || !s.accelG.allFinite() || !s.gyroDps.allFinite())
            verdict.violate(prefix + "non-finite sample " + std::to_string(i));
        if (s.hasGyro != reader.hasGyroColumns())
            verdict.violate(prefix + "sample " + std::to_string(i) + " has a gyro unlike the header says");
        if (!s.hasGyro && s.gyroDps != dsp::Vec3::Zero())
            verdict.violate(prefix + "sample " + std::to_string(i) + " has gyro values without a gyro");
        if (i > 0 && s.tS < lastTimeS)
            verdict.violate(prefix + "time went back at sample " + std::to_string(i));
        if (s.sensor > 15)
            verdict.violate(prefix + "sensor " + std::to_string(s.sensor));
        lastTimeS = s.tS;
    }
    if (!std::isfinite(result.sampleRateHz) || result.sampleRateHz < 0.0)
        verdict.violate(prefix + "sample rate " + std::to_string(result.sampleRateHz) + " Hz");
    if (result.opened && reader.sampleRateEstimated() && result.sampleRateHz <= 0.0)
        verdict.violate(prefix + "a sample rate marked estimated but not positive");

    const SessionReader::Diagnostics& diag = reader.diagnostics();
    verdict.expect(diag.samples == static_cast<std::int64_t>(result.samples.size()),
                   prefix + "diagnostics count other samples than were handed out");
    verdict.expect(result.warnings.size() <= settings.maxKeptWarnings, prefix + "more warnings kept than allowed");
    verdict.expect(diag.warnings >= static_cast<std::int64_t>(result.warnings.size()),
                   prefix + "fewer warnings counted than kept");
    if (settings.badLines == io::BadLinePolicy::Stop)
        verdict.expect(diag.skippedLines == 0, prefix + "lines skipped under the Stop policy");
    if (result.error) {
        if (result.error->isWarning())
            verdict.violate(prefix + "the error is marked as a warning");
        checkProblem(*result.error, diag.lines, bytes.size(), verdict, prefix);
    }
    for (const io::FileWarning& w : result.warnings) {
        if (!w.isWarning())
            verdict.violate(prefix + "a warning marked as an error");
        checkProblem(w, diag.lines, bytes.size(), verdict, prefix + "warning: ");
    }
    return result;
}

[[nodiscard]] bool sameProblem(const std::optional<FileError>& a, const std::optional<FileError>& b)
{
    if (a.has_value() != b.has_value())
        return false;
    return !a
        || (a->kind == b->kind && a->line == b->line && a->byteOffset == b->byteOffset && a->reason == b->reason);
}

void compareReads(const Read& a, const Read& b, FuzzVerdict& verdict, const std::string& what)
{
    if (a.opened != b.opened || a.samples.size() != b.samples.size()) {
        verdict.violate(what + ": " + std::to_string(b.samples.size()) + " samples instead of "
                        + std::to_string(a.samples.size()));
        return;
    }
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        const dsp::Sample& x = a.samples[i];
        const dsp::Sample& y = b.samples[i];
        if (!sameBits(x.tS, y.tS) || x.accelG != y.accelG || x.gyroDps != y.gyroDps || x.hasGyro != y.hasGyro
            || x.button != y.button || x.sensor != y.sensor) {
            verdict.violate(what + ": sample " + std::to_string(i) + " differs");
            return;
        }
    }
    if (!sameProblem(a.error, b.error))
        verdict.violate(what + ": the error differs ('" + (a.error ? a.error->toString() : std::string("none"))
                        + "' vs '" + (b.error ? b.error->toString() : std::string("none")) + "')");
    verdict.expect(sameBits(a.sampleRateHz, b.sampleRateHz), what + ": the sample rate differs");
}

void checkSampleClock(const std::vector<dsp::Sample>& samples, FuzzVerdict& verdict)
{
    dsp::inertial::SampleClock clock;
    double lastS = -std::numeric_limits<double>::infinity();
    std::size_t placed = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::optional<double> tS = clock.place(samples[i]);
        if (!tS)
            continue;
        ++placed;
        if (!std::isfinite(*tS) || *tS < lastS) {
            verdict.violate("sample clock: row " + std::to_string(i) + " placed at " + std::to_string(*tS) + " after "
                            + std::to_string(lastS));
            return;
        }
        if (!clock.hostStamps() && !sameBits(*tS, samples[i].tS)) {
            verdict.violate("sample clock: the sensor's stamp of row " + std::to_string(i) + " was moved");
            return;
        }
        lastS = *tS;
    }
    verdict.expect(placed + clock.repeats() == samples.size(), "sample clock: rows neither placed nor repeats");
}

} // namespace

FuzzVerdict checkSessionReader(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::string bytes = asString(input);
    SplitMix rng(inputHash(input));

    SessionReader::Settings stop;
    const Read strict = read(bytes, stop, verdict, "stop");

    // The smallest buffer (64 bytes) with the same policy: where every line fits it, the
    // result must be the same as with the default 256 KiB buffer.
    SessionReader::Settings small = stop;
    small.bufferBytes = rng.between(0, 96);
    const Read tight = read(bytes, small, verdict, "small buffer");
    std::size_t longestLine = 0;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i <= bytes.size(); ++i) {
        if (i == bytes.size() || bytes[i] == '\n') {
            longestLine = std::max(longestLine, i - lineStart + 1);
            lineStart = i + 1;
        }
    }
    if (longestLine + 3 <= std::max<std::size_t>(small.bufferBytes, 64))
        compareReads(strict, tight, verdict, "small buffer");

    // Skipping bad rows, with few kept warnings and a short rate probe.
    SessionReader::Settings skip;
    skip.badLines = io::BadLinePolicy::Skip;
    skip.maxKeptWarnings = rng.between(0, 4);
    skip.rateProbeSamples = rng.between(0, 8);
    skip.bufferBytes = rng.chance(50) ? skip.bufferBytes : rng.between(64, 512);
    const Read lenient = read(bytes, skip, verdict, "skip");
    // Skipping can only add samples after the point where the strict read stopped.
    if (lenient.samples.size() < strict.samples.size() && lenient.opened && longestLine + 3 <= 64)
        verdict.violate("the skip policy gave fewer samples than the stop policy");

    checkSampleClock(strict.samples, verdict);

    verdict.accepted = strict.samples.size();
    if (strict.error)
        verdict.report = strict.error->toString();
    else if (!strict.warnings.empty())
        verdict.report = strict.warnings.front().toString();
    return verdict;
}

} // namespace accelnav::fuzz
