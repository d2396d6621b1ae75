// The ZSTAR3 decoder's promises on any byte stream (core/io/zstar3_decoder.h, docs/protocols.md §6):
// at most one frame body buffered, every byte accounted for (a good frame, discarded,
// ignored whitespace or the frame still open), per-board time that never goes back, finite
// samples within the g-range, and the same samples and counts however the reads are split.

#include "fuzz_checks.h"
#include "fuzz_support.h"

#include "io/zstar3_decoder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace accelnav::fuzz {

namespace {

using io::DecodedBatch;
using io::DecoderWarningKind;
using io::Zstar3Decoder;
using io::Zstar3Frame;

struct Decode {
    DecodedBatch batch;
    std::vector<Zstar3Frame> frames;
    Zstar3Decoder::Diagnostics diagnostics;
};

/// Feeds the input in the given read sizes, checking what must hold after every read.
Decode decode(std::span<const char> bytes, const Zstar3Decoder::Settings& settings,
              const std::vector<std::size_t>& splits, FuzzVerdict& verdict, const char* run)
{
    Zstar3Decoder decoder(settings);
    Decode result;
    std::array<double, 16> lastTimeS{};
    std::array<bool, 16> seen{};
    std::size_t offset = 0;
    std::size_t checkedSamples = 0;
    for (const std::size_t size : splits) {
        decoder.feed(bytes.subspan(offset, size), result.batch, &result.frames);
        offset += size;
        if (decoder.bufferedBytes() > Zstar3Decoder::kMaxBufferedBytes)
            verdict.violate(std::string(run) + ": " + std::to_string(decoder.bufferedBytes())
                            + " bytes buffered, above kMaxBufferedBytes");
        if (decoder.streamOffset() != offset)
            verdict.violate(std::string(run) + ": streamOffset " + std::to_string(decoder.streamOffset())
                            + " after " + std::to_string(offset) + " bytes");
        for (; checkedSamples < result.batch.samples.size(); ++checkedSamples) {
            const dsp::Sample& s = result.batch.samples[checkedSamples];
            if (s.sensor > 15) {
                verdict.violate(std::string(run) + ": sensor index " + std::to_string(s.sensor));
                continue;
            }
            if (!std::isfinite(s.tS) || !s.accelG.allFinite())
                verdict.violate(std::string(run) + ": non-finite sample " + std::to_string(checkedSamples));
            if (seen[s.sensor] && s.tS < lastTimeS[s.sensor])
                verdict.violate(std::string(run) + ": board " + std::to_string(s.sensor) + " time went back at sample "
                                + std::to_string(checkedSamples));
            seen[s.sensor] = true;
            lastTimeS[s.sensor] = s.tS;
            if ((settings.acceptedSensorMask & (1u << s.sensor)) == 0)
                verdict.violate(std::string(run) + ": a sample of board " + std::to_string(s.sensor)
                                + ", outside the accepted mask");
        }
    }
    result.diagnostics = decoder.diagnostics();
    return result;
}

/// Promises about one whole decode: accounting, limits, warnings that locate their bytes.
void checkDecode(const Decode& d, std::size_t totalBytes, std::size_t bufferedAtEnd,
                 const Zstar3Decoder::Settings& settings, FuzzVerdict& verdict, const char* run)
{
    const std::string prefix = std::string(run) + ": ";
    const Zstar3Decoder::Diagnostics& diag = d.diagnostics;
    verdict.expect(diag.bytesReceived == totalBytes, prefix + "bytesReceived differs from the bytes fed");

    // Every byte is in a good frame, discarded, ignored, or part of the frame still open
    // (its '[' and the digits buffered so far).
    std::uint64_t frameBytes = 0;
    std::uint64_t frameSamples = 0;
    for (const Zstar3Frame& frame : d.frames) {
        frameBytes += io::zstar3FrameHexDigits(frame.width, frame.sampleCount) + 2;
        frameSamples += frame.sampleCount;
        if (frame.sampleCount < 1 || frame.sampleCount > io::kZstar3MaxSamplesPerFrame)
            verdict.violate(prefix + "a frame of " + std::to_string(frame.sampleCount) + " samples");
    }
    const std::uint64_t explained = frameBytes + diag.bytesDiscarded + diag.bytesIgnored;
    if (explained > totalBytes) {
        verdict.violate(prefix + "more bytes accounted for (" + std::to_string(explained) + ") than fed ("
                        + std::to_string(totalBytes) + ")");
    } else if (settings.acceptedSensorMask == 0xFFFF) {
        // (Frames of boards outside the mask are good but not handed out, so their bytes are unknown here.)
        const std::uint64_t open = totalBytes - explained;
        if (open != 0 && open != bufferedAtEnd + 1)
            verdict.violate(prefix + std::to_string(open) + " bytes unaccounted for with "
                            + std::to_string(bufferedAtEnd) + " buffered");
    }
    if (settings.acceptedSensorMask == 0xFFFF) {
        verdict.expect(diag.framesOk == d.frames.size(), prefix + "framesOk differs from the frames handed out");
        verdict.expect(diag.samplesDecoded == frameSamples, prefix + "samplesDecoded differs from the frames' samples");
    }
    verdict.expect(d.batch.samples.size() == frameSamples, prefix + "samples differ from the frames' samples");

    // Largest count of a field over its counts per g: the g-range (±2 g at the default 2).
    const double limitG = 32768.0 / settings.format.countsPerG(io::Zstar3SampleWidth::Bits16);
    const double limit8G = 128.0 / settings.format.countsPerG(io::Zstar3SampleWidth::Bits8);
    for (const dsp::Sample& s : d.batch.samples) {
        if (s.accelG.cwiseAbs().maxCoeff() > std::max(limitG, limit8G)) {
            verdict.violate(prefix + "a sample beyond the g-range");
            break;
        }
    }

    std::uint64_t badFrames = 0;
    std::uint64_t dropped = 0;
    for (const io::DecoderWarning& w : d.batch.warnings) {
        if (io::isBadFrame(w.kind))
            ++badFrames;
        if (w.kind == DecoderWarningKind::DroppedFrames)
            dropped += w.count;
        if (io::isBadLine(w.kind))
            verdict.violate(prefix + "a line-protocol warning from the ZSTAR3 decoder");
        if (w.byteOffset >= totalBytes || w.byteOffset + w.byteCount > totalBytes)
            verdict.violate(prefix + "warning '" + w.toString().toStdString() + "' points past the stream");
        if (w.reason.isEmpty())
            verdict.violate(prefix + "a warning without a reason");
    }
    verdict.expect(badFrames == diag.badFrames, prefix + "badFrames differs from the bad-frame warnings");
    verdict.expect(dropped == diag.droppedFrames, prefix + "droppedFrames differs from the dropped-frames warnings");
    // With every board accepted, the first frame's first sample is the origin (0 after reset()).
    if (settings.acceptedSensorMask == 0xFFFF && !d.batch.samples.empty() && d.batch.samples.front().tS != 0.0)
        verdict.violate(prefix + "the first sample is not at the time origin");
}

/// Two decodes of the same bytes must agree on everything but how garbage runs are cut.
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
        if (!sameBits(a[i].tS, b[i].tS) || a[i].accelG != b[i].accelG || a[i].button != b[i].button
            || a[i].sensor != b[i].sensor) {
            verdict.violate("split reads changed sample " + std::to_string(i));
            return;
        }
    }
    const Zstar3Decoder::Diagnostics& x = whole.diagnostics;
    const Zstar3Decoder::Diagnostics& y = split.diagnostics;
    const bool sameCounts = x.bytesReceived == y.bytesReceived && x.framesOk == y.framesOk
        && x.badFrames == y.badFrames && x.bytesDiscarded == y.bytesDiscarded && x.bytesIgnored == y.bytesIgnored
        && x.samplesDecoded == y.samplesDecoded && x.framesOtherSensor == y.framesOtherSensor
        && x.droppedFrames == y.droppedFrames && x.droppedSamples == y.droppedSamples
        && x.timeStepsBack == y.timeStepsBack && x.samplesTimeClamped == y.samplesTimeClamped;
    verdict.expect(sameCounts, "split reads changed the decoder's diagnostics");

    // Garbage runs are reported at the end of each read, so only their total must agree.
    const auto framingWarnings = [](const DecodedBatch& batch, std::uint64_t& garbageBytes) {
        std::vector<const io::DecoderWarning*> kept;
        garbageBytes = 0;
        for (const io::DecoderWarning& w : batch.warnings) {
            if (w.kind == DecoderWarningKind::GarbageBytes)
                garbageBytes += w.byteCount;
            else
                kept.push_back(&w);
        }
        return kept;
    };
    std::uint64_t garbageWhole = 0;
    std::uint64_t garbageSplit = 0;
    const auto kw = framingWarnings(whole.batch, garbageWhole);
    const auto ks = framingWarnings(split.batch, garbageSplit);
    verdict.expect(garbageWhole == garbageSplit, "split reads changed the garbage byte count");
    if (kw.size() != ks.size()) {
        verdict.violate("split reads changed the number of framing warnings");
        return;
    }
    for (std::size_t i = 0; i < kw.size(); ++i) {
        if (kw[i]->kind != ks[i]->kind || kw[i]->byteOffset != ks[i]->byteOffset
            || kw[i]->byteCount != ks[i]->byteCount || kw[i]->count != ks[i]->count) {
            verdict.violate("split reads changed warning " + std::to_string(i) + " ("
                            + kw[i]->toString().toStdString() + " vs " + ks[i]->toString().toStdString() + ")");
            return;
        }
    }
}

} // namespace

FuzzVerdict checkZstar3Decoder(std::span<const std::uint8_t> input)
{
    FuzzVerdict verdict;
    const std::span<const char> bytes(reinterpret_cast<const char*>(input.data()), input.size());
    SplitMix rng(inputHash(input));

    // Default settings, one read and many reads.
    const Zstar3Decoder::Settings defaults;
    const std::vector<std::size_t> oneRead = bytes.empty() ? std::vector<std::size_t>{} : std::vector<std::size_t>{bytes.size()};
    const std::vector<std::size_t> splits = readSplits(bytes.size(), rng, 97);
    const Decode whole = decode(bytes, defaults, oneRead, verdict, "one read");
    const Decode split = decode(bytes, defaults, splits, verdict, "split reads");
    {
        Zstar3Decoder probe(defaults);
        DecodedBatch ignored;
        probe.feed(bytes, ignored);
        checkDecode(whole, bytes.size(), probe.bufferedBytes(), defaults, verdict, "one read");
        checkDecode(split, bytes.size(), probe.bufferedBytes(), defaults, verdict, "split reads");
    }
    compareDecodes(whole, split, verdict);

    // Random settings: forced widths, a sensor mask, whitespace as garbage, other rates and ranges.
    Zstar3Decoder::Settings other;
    const std::size_t width = rng.between(0, 2);
    other.widthChoice = width == 0 ? io::Zstar3WidthChoice::FromLength
        : width == 1               ? io::Zstar3WidthChoice::Only8Bit
                                   : io::Zstar3WidthChoice::Only16Bit;
    other.acceptedSensorMask = rng.chance(50) ? std::uint16_t{0xFFFF} : static_cast<std::uint16_t>(rng.next());
    other.ignoreWhitespaceBetweenFrames = rng.chance(50);
    other.dropThresholdFrames = rng.uniform(1.01, 4.0);
    constexpr std::array<double, 3> kRatesHz = {30.0, 60.0, 120.0};
    constexpr std::array<int, 3> kRangesG = {2, 4, 8};
    other.format.sampleRateHz = kRatesHz[rng.between(0, 2)];
    other.format.gRangeG = kRangesG[rng.between(0, 2)];
    other.format.buttonMask = static_cast<std::uint8_t>(rng.next());
    const Decode varied = decode(bytes, other, readSplits(bytes.size(), rng, 200), verdict, "random settings");
    {
        Zstar3Decoder probe(other);
        DecodedBatch ignored;
        probe.feed(bytes, ignored);
        checkDecode(varied, bytes.size(), probe.bufferedBytes(), other, verdict, "random settings");
    }

    verdict.accepted = whole.batch.samples.size();
    if (!whole.batch.warnings.empty())
        verdict.report = whole.batch.warnings.front().toString().toStdString();
    return verdict;
}

} // namespace accelnav::fuzz
