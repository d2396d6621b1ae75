#pragma once

// What accelnav promises about every input that comes from outside (docs/formats.md, docs/protocols.md and docs/cli.md, issue 6),
// written as checks that run on arbitrary bytes: the libFuzzer targets call them, and
// tst_fuzz_regressions feeds them the inputs that once broke a promise, so a fuzzer finding
// and its regression test exercise exactly the same code.
//
// A check never trusts the code under test to report its own failure: it compares the
// outcome against what must hold whatever the bytes (bounded buffers, monotonic time,
// finite values, typed errors that name their place, identical results however the bytes
// are split into reads) and lists every promise it saw broken.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace accelnav::fuzz {

/// What one input did to one entry point.
struct FuzzVerdict {
    std::vector<std::string> violations;   ///< promises the code broke on this input; empty = handled correctly
    std::optional<std::string> report;     ///< the first typed error or warning the input drew, as printed
    std::size_t accepted = 0;              ///< samples, frames or fields the input gave (for statistics)

    /// Records a broken promise (the fuzzer aborts on any; tests print them).
    void violate(std::string what) { violations.push_back(std::move(what)); }
    /// Records a broken promise when `holds` is false.
    void expect(bool holds, std::string_view what)
    {
        if (!holds)
            violations.emplace_back(what);
    }
};

/// One entry point: a name (the fuzzer's and the corpus directory's) and its check.
struct FuzzTarget {
    const char* name;
    FuzzVerdict (*check)(std::span<const std::uint8_t> input);
};

/// ZSTAR3 burst-frame decoder: the same bytes whole and in random read splits, default and random settings.
[[nodiscard]] FuzzVerdict checkZstar3Decoder(std::span<const std::uint8_t> input);
/// Line-protocol decoder: the same bytes whole and in random read splits, default and random settings.
[[nodiscard]] FuzzVerdict checkLineDecoder(std::span<const std::uint8_t> input);
/// Session CSV reader: openBytes + next under both bad-line policies and with the smallest buffer.
[[nodiscard]] FuzzVerdict checkSessionReader(std::span<const std::uint8_t> input);
/// Calibration JSON reader: parseCalibration, and a write/read round trip of what it accepts.
[[nodiscard]] FuzzVerdict checkCalibrationFile(std::span<const std::uint8_t> input);
/// Ground-truth JSON reader: parseGroundTruth, and a write/read round trip of what it accepts.
[[nodiscard]] FuzzVerdict checkGroundTruthFile(std::span<const std::uint8_t> input);
/// accelnav-cli's argument parser: the input split on NUL bytes into argv.
[[nodiscard]] FuzzVerdict checkCliOptions(std::span<const std::uint8_t> input);

/// Every target, in the order run_fuzzers.sh runs them.
[[nodiscard]] std::span<const FuzzTarget> fuzzTargets();
/// The target of this name, or nullptr.
[[nodiscard]] const FuzzTarget* findFuzzTarget(std::string_view name);

} // namespace accelnav::fuzz
