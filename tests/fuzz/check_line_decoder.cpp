// The line-protocol decoder's promises on any byte stream (core/io/line_decoder.h, docs/protocols.md §7):
// never more than maxLineBytes buffered, finite samples whose time never goes back and
// starts at the origin, one located warning per bad line, and exactly the same samples,
// warnings and counts however the reads are split.

#include "fuzz_checks.h"
#include "fuzz_support.h"

#include "io/line_decoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace accelnav::fuzz {

namespace {

using io::DecodedBatch;
using io::LineDecoder;

struct Decode {
    DecodedBatch batch;
    LineDecoder::Diagnostics diagnostics;
    std::uint64_t lines = 0;   ///< newlines in the input
};

Decode decode(std::span<const char> bytes, const LineDecoder::Settings& settings,
              const std::vector<std::size_t>& splits, FuzzVerdict& verdict, const char* run)
{
    const std::string prefix = std::string(run) + ": ";
    LineDecoder decoder(settings);
    Decode result;
    std::size_t offset = 0;
    std::size_t checked = 0;
    double lastTimeS = 0.0;
    const std::size_t limit = std::max<std::size_t>(1, settings.maxLineBytes);
    for (const std::size_t size : splits) {
        decoder.feed(bytes.subspan(offset, size), result.batch);
        offset += size;
        if (decoder.bufferedBytes() > limit)
            verdict.violate(prefix + std::to_string(decoder.bufferedBytes()) + " bytes buffered, above maxLineBytes "
                            + std::to_string(limit));
        if (decoder.streamOffset() != offset)
            verdict.violate(prefix + "streamOffset differs from the bytes fed");
        for (; checked < result.batch.samples.size(); ++checked) {
            const dsp::Sample& s = result.batch.samples[checked];
            if (!std::isfinite(s.tS) || !s.accelG.allFinite() || !s.gyroDps.allFinite()) {
                verdict.violate(prefix + "non-finite sample " + std::to_string(checked) + " (t "
                                + std::to_string(s.tS) + " s)");
            }
            if (checked == 0 && s.tS != 0.0)
                verdict.violate(prefix + "the first sample is not at the time origin");
            if (checked > 0 && s.tS < lastTimeS)
                verdict.violate(prefix + "time went back at sample " + std::to_string(checked));
            lastTimeS = s.tS;
            if (!s.hasGyro && s.gyroDps != dsp::Vec3::Zero())
                verdict.violate(prefix + "gyro values on sample " + std::to_string(checked) + " without a gyro");
            if (s.sensor != settings.sensor)
                verdict.violate(prefix + "a sample of another sensor than the configured one");
        }
    }
    for (const char c : bytes)
        result.lines += c == '\n' ? 1 : 0;
    result.diagnostics = decoder.diagnostics();

    const LineDecoder::Diagnostics& diag = result.diagnostics;
    verdict.expect(diag.bytesReceived == bytes.size(), prefix + "bytesReceived differs from the bytes fed");
    verdict.expect(diag.linesOk == result.batch.samples.size(), prefix + "linesOk differs from the samples");
    verdict.expect(diag.badLines == result.batch.warnings.size(), prefix + "badLines differs from the warnings");
    verdict.expect(diag.bytesDiscarded <= bytes.size(), prefix + "more bytes discarded than fed");
    // A line ends at its newline; a line too long is reported once, before its newline.
    verdict.expect(diag.linesOk + diag.emptyLines + diag.badLines <= result.lines + 1,
                   prefix + "more lines reported than the input holds");
    for (const io::DecoderWarning& w : result.batch.warnings) {
        if (!io::isBadLine(w.kind))
            verdict.violate(prefix + "a ZSTAR3 warning from the line decoder");
        if (w.lineNumber < 1 || w.lineNumber > result.lines + 1)
            verdict.violate(prefix + "warning '" + w.toString().toStdString() + "' names a line the input lacks");
        if (w.byteOffset >= bytes.size() || w.byteOffset + w.byteCount > bytes.size())
            verdict.violate(prefix + "warning '" + w.toString().toStdString() + "' points past the stream");
        if (w.reason.isEmpty())
            verdict.violate(prefix + "a warning without a reason");
    }
    return result;
}

void compareDecodes(const Decode& whole, const Decode& split, FuzzVerdict& verdict)
{
    const std::vector<dsp::Sample>& a = whole.batch.samples;
    const std::vector<dsp::Sample>& b = split.batch.samples;
    if (a.size() != b.size()) {
        verdict.violate("split reads gave " + std::to_string(b.size()) + " samples, one read "
                        + std::to_string(a.size()));
        return;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!sameBits(a[i].tS, b[i].tS) || a[i].accelG != b[i].accelG || a[i].gyroDps != b[i].gyroDps
            || a[i].hasGyro != b[i].hasGyro || a[i].button != b[i].button) {
            verdict.violate("split reads changed sample " + std::to_string(i));
            return;
        }
    }
    const std::vector<io::DecoderWarning>& wa = whole.batch.warnings;
    const std::vector<io::DecoderWarning>& wb = split.batch.warnings;
    if (wa.size() != wb.size()) {
        verdict.violate("split reads changed the number of warnings");
        return;
    }
    for (std::size_t i = 0; i < wa.size(); ++i) {
        if (wa[i].kind != wb[i].kind || wa[i].byteOffset != wb[i].byteOffset || wa[i].byteCount != wb[i].byteCount
            || wa[i].lineNumber != wb[i].lineNumber || wa[i].reason != wb[i].reason) {
            verdict.violate("split reads changed warning " + std::to_string(i) + " ("
                            + wa[i].toString().toStdString() + " vs " + wb[i].toString().toStdString() + ")");
            return;
        }
    }
    const LineDecoder::Diagnostics& x = whole.diagnostics;
    const LineDecoder::Diagnostics& y = split.diagnostics;
    verdict.expect(x.linesOk == y.linesOk && x.badLines == y.badLines && x.emptyLines == y.emptyLines
                       && x.bytesDiscarded == y.bytesDiscarded,
                   "split reads changed the decoder's diagnostics");
}

} // namespace

FuzzVerdict checkLineDecoder(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::span<const char> bytes(reinterpret_cast<const char*>(input.data()), input.size());
    SplitMix rng(inputHash(input));

    const LineDecoder::Settings defaults;
    const std::vector<std::size_t> oneRead = bytes.empty() ? std::vector<std::size_t>{} : std::vector<std::size_t>{bytes.size()};
    const Decode whole = decode(bytes, defaults, oneRead, verdict, "one read");
    const Decode split = decode(bytes, defaults, readSplits(bytes.size(), rng, 61), verdict, "split reads");
    compareDecodes(whole, split, verdict);

    // Random settings: raw counts, short line limits, a board index, a port opened mid-line.
    LineDecoder::Settings other;
    if (rng.chance(50)) {
        other.units = LineDecoder::Units::Counts;
        constexpr std::array<double, 4> kCountsPerG = {1.0, 64.0, 256.0, 16384.0};
        constexpr std::array<double, 3> kZeroCounts = {0.0, 512.0, 2048.0};
        other.countsPerG = kCountsPerG[rng.between(0, kCountsPerG.size() - 1)];
        other.zeroGCounts = kZeroCounts[rng.between(0, kZeroCounts.size() - 1)];
    }
    other.maxLineBytes = rng.between(0, 300);
    other.sensor = static_cast<std::uint8_t>(rng.between(0, 15));
    other.startsMidLine = rng.chance(30);
    const std::vector<std::size_t> otherSplits = readSplits(bytes.size(), rng, 200);
    const Decode variedWhole = decode(bytes, other, oneRead, verdict, "random settings, one read");
    const Decode variedSplit = decode(bytes, other, otherSplits, verdict, "random settings");
    compareDecodes(variedWhole, variedSplit, verdict);

    verdict.accepted = whole.batch.samples.size();
    if (!whole.batch.warnings.empty())
        verdict.report = whole.batch.warnings.front().toString().toStdString();
    return verdict;
}

} // namespace accelnav::fuzz
