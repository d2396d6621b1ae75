// Tests of the ZSTAR3 burst-frame decoder (docs/protocols.md §6): the manual's real frame, both
// widths, resynchronisation on every kind of damage, the 24-bit time counter, dropped
// frames and bounded memory. Frames are written by encodeZstar3Frame, whose output for
// the manual's frame is checked byte for byte against the manual first.

#include "io/zstar3_decoder.h"

#include <QFile>
#include <QTest>

#include <algorithm>
#include <random>

using namespace accelnav;
using namespace accelnav::io;

namespace {

constexpr double kExact = 1e-12;            // values that are exact binary fractions
constexpr double kTimeTolS = 1e-9;          // sums of a few dozen doubles of seconds
constexpr std::uint32_t kFramePeriodTicks = 8333;  // 4 samples at 120 Hz = 33.33 ms in 4 µs ticks

[[nodiscard]] std::span<const char> bytesOf(const QByteArray& bytes)
{
    return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

[[nodiscard]] QByteArray manualFrame()
{
    QFile file(QStringLiteral(ACCELNAV_TEST_FIXTURES "/zstar3/manual_frame.txt"));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().trimmed();
}

/// A 16-bit, 4-sample frame whose counts encode the frame number, so decoding can be checked.
[[nodiscard]] Zstar3Frame numberedFrame(int index, std::uint32_t ticks, std::uint8_t sensor = 0)
{
    Zstar3Frame frame;
    frame.receiveTicks = ticks & (kZstar3TickModulus - 1);
    frame.manage = static_cast<std::uint8_t>(0xA0 | sensor);
    frame.width = Zstar3SampleWidth::Bits16;
    frame.sampleCount = 4;
    for (int k = 0; k < 4; ++k) {
        frame.samples[static_cast<std::size_t>(k)].x = static_cast<std::int16_t>(index * 4 + k);
        frame.samples[static_cast<std::size_t>(k)].y = static_cast<std::int16_t>(-index);
        frame.samples[static_cast<std::size_t>(k)].z = static_cast<std::int16_t>(16384);
    }
    return frame;
}

[[nodiscard]] int countKind(const std::vector<DecoderWarning>& warnings, DecoderWarningKind kind)
{
    return static_cast<int>(std::count_if(warnings.begin(), warnings.end(),
                                          [kind](const DecoderWarning& w) { return w.kind == kind; }));
}

[[nodiscard]] bool sameSamples(const std::vector<dsp::Sample>& a, const std::vector<dsp::Sample>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].tS != b[i].tS || a[i].accelG != b[i].accelG || a[i].button != b[i].button
            || a[i].sensor != b[i].sensor)
            return false;
    }
    return true;
}

[[nodiscard]] bool sameDiagnostics(const Zstar3Decoder::Diagnostics& a, const Zstar3Decoder::Diagnostics& b)
{
    return a.bytesReceived == b.bytesReceived && a.framesOk == b.framesOk && a.badFrames == b.badFrames
        && a.bytesDiscarded == b.bytesDiscarded && a.bytesIgnored == b.bytesIgnored
        && a.samplesDecoded == b.samplesDecoded && a.droppedFrames == b.droppedFrames
        && a.droppedSamples == b.droppedSamples && a.timeStepsBack == b.timeStepsBack
        && a.samplesTimeClamped == b.samplesTimeClamped;
}

/// Bad-frame and timing warnings (garbage-run warnings depend on how reads are cut).
[[nodiscard]] std::vector<std::pair<DecoderWarningKind, std::uint64_t>> frameWarnings(const std::vector<DecoderWarning>& warnings)
{
    std::vector<std::pair<DecoderWarningKind, std::uint64_t>> out;
    for (const DecoderWarning& w : warnings)
        if (w.kind != DecoderWarningKind::GarbageBytes)
            out.emplace_back(w.kind, w.byteOffset);
    return out;
}

} // namespace

class TestZstar3Decoder final : public QObject {
    Q_OBJECT

private slots:
    void manualFrameDecodesToTheListedValues();
    void manualFrameIsWhatTheEncoderWrites();
    void gRangeScalesCountsPerG_data();
    void gRangeScalesCountsPerG();
    void eightBitFramesDecode_data();
    void eightBitFramesDecode();
    void severalFramesInOneReadAreSpacedByTheCounter();
    void receiveTimeStampsTheLastSample();
    void splittingAtAnyByteGivesTheSameResult();
    void garbageBetweenFramesIsDiscardedAndCounted();
    void badFrameIsCountedAndTheNextFrameDecodes_data();
    void badFrameIsCountedAndTheNextFrameDecodes();
    void counterWrapGivesMonotonicTime_data();
    void counterWrapGivesMonotonicTime();
    void longStreamAcrossSeveralWrapsKeepsExactTime();
    void droppedFramesAreCountedFromTheCounter_data();
    void droppedFramesAreCountedFromTheCounter();
    void droppedFramesAreTrackedPerBoard();
    void counterSteppingBackReanchorsTime();
    void earlyFrameKeepsBoardTimeNonDecreasing();
    void buttonFollowsTheStatusMask_data();
    void buttonFollowsTheStatusMask();
    void sensorIndexIsTheManageLowNibble_data();
    void sensorIndexIsTheManageLowNibble();
    void boardsOutsideTheAcceptedMaskAreDropped();
    void forcedWidthRejectsTheOtherWidth();
    void megabyteOfRandomGarbageKeepsTheBufferBounded();
    void tenPercentGarbageLosesNoIntactFrame();
    void randomFramesRoundTripThroughEncoderAndDecoder();
    void countsFromGRoundAndSaturate_data();
    void countsFromGRoundAndSaturate();
    void restartTimeBeginsANewTimeLine();
};

void TestZstar3Decoder::manualFrameDecodesToTheListedValues()
{
    const QByteArray text = manualFrame();
    QCOMPARE(text, QByteArray("[BBBCDCA0D0001400400000D6002C00410000D9002D003D0000E1002F003D000020]"));

    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(text, &frames);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(frames.size(), std::size_t{1});
    const Zstar3Frame& frame = frames.front();
    QCOMPARE(frame.receiveTicks, 0xBBBCDCu);
    QCOMPARE(frame.manage, std::uint8_t{0xA0});
    QCOMPARE(frame.sensorIndex(), std::uint8_t{0});
    QCOMPARE(frame.rateModeCode(), std::uint8_t{0xA});
    QCOMPARE(frame.frameStatus, std::uint8_t{0x20});
    QCOMPARE(frame.width, Zstar3SampleWidth::Bits16);
    QCOMPARE(frame.sampleCount, std::uint8_t{4});
    QCOMPARE(frame.byteOffset, std::uint64_t{0});

    // The manual's listed counts (docs/protocols.md §4) and their g at 16384 counts per g.
    const std::array<std::array<std::uint16_t, 3>, 4> rawHex = {{
        {0xD000, 0x1400, 0x4000}, {0xD600, 0x2C00, 0x4100}, {0xD900, 0x2D00, 0x3D00}, {0xE100, 0x2F00, 0x3D00}}};
    const std::array<std::array<double, 3>, 4> expectedG = {{
        {-0.75, 0.3125, 1.0}, {-0.65625, 0.6875, 1.015625}, {-0.609375, 0.703125, 0.953125}, {-0.484375, 0.734375, 0.953125}}};
    QCOMPARE(batch.samples.size(), std::size_t{4});
    for (std::size_t k = 0; k < 4; ++k) {
        const Zstar3RawSample& raw = frame.samples[k];
        QCOMPARE(static_cast<std::uint16_t>(raw.x), rawHex[k][0]);
        QCOMPARE(static_cast<std::uint16_t>(raw.y), rawHex[k][1]);
        QCOMPARE(static_cast<std::uint16_t>(raw.z), rawHex[k][2]);
        QCOMPARE(raw.dataStatus, std::uint8_t{0});
        const dsp::Sample& sample = batch.samples[k];
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY2(std::abs(sample.accelG[axis] - expectedG[k][static_cast<std::size_t>(axis)]) < kExact,
                     qPrintable(QStringLiteral("sample %1 axis %2: %3").arg(k).arg(axis).arg(sample.accelG[axis])));
        // The first sample is the stream origin; the others follow at 1/120 s.
        QVERIFY(std::abs(sample.tS - static_cast<double>(k) / 120.0) < kTimeTolS);
        QCOMPARE(sample.button, false);  // status 0x20 has bit 0 clear
        QCOMPARE(sample.sensor, std::uint8_t{0});
    }
    // The receive time stamps the last sample.
    QVERIFY(std::abs(frame.receiveTimeS - 3.0 / 120.0) < kTimeTolS);

    const Zstar3Decoder::Diagnostics& d = decoder.diagnostics();
    QCOMPARE(d.framesOk, std::uint64_t{1});
    QCOMPARE(d.badFrames, std::uint64_t{0});
    QCOMPARE(d.bytesDiscarded, std::uint64_t{0});
    QCOMPARE(d.samplesDecoded, std::uint64_t{4});
    QCOMPARE(d.bytesReceived, std::uint64_t{68});
}

void TestZstar3Decoder::manualFrameIsWhatTheEncoderWrites()
{
    Zstar3Frame frame;
    frame.receiveTicks = 0xBBBCDC;
    frame.manage = 0xA0;
    frame.frameStatus = 0x20;
    frame.width = Zstar3SampleWidth::Bits16;
    frame.sampleCount = 4;
    const std::array<std::array<std::uint16_t, 3>, 4> rawHex = {{
        {0xD000, 0x1400, 0x4000}, {0xD600, 0x2C00, 0x4100}, {0xD900, 0x2D00, 0x3D00}, {0xE100, 0x2F00, 0x3D00}}};
    for (std::size_t k = 0; k < 4; ++k) {
        frame.samples[k].x = static_cast<std::int16_t>(rawHex[k][0]);
        frame.samples[k].y = static_cast<std::int16_t>(rawHex[k][1]);
        frame.samples[k].z = static_cast<std::int16_t>(rawHex[k][2]);
    }
    QCOMPARE(encodeZstar3Frame(frame), manualFrame());
}

void TestZstar3Decoder::gRangeScalesCountsPerG_data()
{
    QTest::addColumn<int>("gRangeG");
    QTest::addColumn<double>("zOfManualSample1G");  // 0x4000 counts
    QTest::newRow("2 g: 16384 counts/g") << 2 << 1.0;
    QTest::newRow("4 g: 8192 counts/g") << 4 << 2.0;
    QTest::newRow("8 g: 4096 counts/g") << 8 << 4.0;
}

void TestZstar3Decoder::gRangeScalesCountsPerG()
{
    QFETCH(int, gRangeG);
    QFETCH(double, zOfManualSample1G);
    Zstar3Decoder::Settings settings;
    settings.format.gRangeG = gRangeG;
    Zstar3Decoder decoder(settings);
    const DecodedBatch batch = decoder.feed(manualFrame());
    QCOMPARE(batch.samples.size(), std::size_t{4});
    QVERIFY(std::abs(batch.samples[0].accelG.z() - zOfManualSample1G) < kExact);
    // 0xD000 = −12288 counts: −0.75 g at ±2 g, doubling with the range.
    QVERIFY(std::abs(batch.samples[0].accelG.x() - (-0.75 * gRangeG / 2.0)) < kExact);
}

void TestZstar3Decoder::eightBitFramesDecode_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<int>("sensor");
    QTest::addColumn<bool>("button");
    QTest::addColumn<QList<double>>("xyzG");  // x, y, z of each sample at 64 counts per g

    // [tttttt mm (xx yy zz dd)×n ss]
    QTest::newRow("1 sample, 30 Hz") << QByteArray("[000100" "13" "40C07F00" "01]") << 3 << true
                                     << QList<double>{1.0, -1.0, 127.0 / 64.0};
    QTest::newRow("2 samples, 60 Hz") << QByteArray("[0001002F" "80000100" "FF20E000" "00]") << 15 << false
                                      << QList<double>{-2.0, 0.0, 1.0 / 64.0, -1.0 / 64.0, 0.5, -0.5};
    QTest::newRow("3 samples") << QByteArray("[ABCDEF00" "01020300" "04050600" "07080900" "00]") << 0 << false
                               << QList<double>{1 / 64.0, 2 / 64.0, 3 / 64.0, 4 / 64.0, 5 / 64.0, 6 / 64.0,
                                                7 / 64.0, 8 / 64.0, 9 / 64.0};
    QTest::newRow("4 samples, lower-case hex") << QByteArray("[fffffe91" "c0c0c000" "40404000" "00004000" "7f80ff11" "ff]")
                                               << 1 << true
                                               << QList<double>{-1, -1, -1, 1, 1, 1, 0, 0, 1, 127 / 64.0, -2, -1 / 64.0};
}

void TestZstar3Decoder::eightBitFramesDecode()
{
    QFETCH(QByteArray, text);
    QFETCH(int, sensor);
    QFETCH(bool, button);
    QFETCH(QList<double>, xyzG);

    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(text, &frames);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(frames.size(), std::size_t{1});
    QCOMPARE(frames[0].width, Zstar3SampleWidth::Bits8);
    QCOMPARE(batch.samples.size() * 3, static_cast<std::size_t>(xyzG.size()));
    for (std::size_t k = 0; k < batch.samples.size(); ++k) {
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::abs(batch.samples[k].accelG[axis] - xyzG[static_cast<qsizetype>(k * 3) + axis]) < kExact);
        QCOMPARE(int(batch.samples[k].sensor), sensor);
        QCOMPARE(batch.samples[k].button, button);
        QVERIFY(std::abs(batch.samples[k].tS - static_cast<double>(k) / 120.0) < kTimeTolS);
    }
}

void TestZstar3Decoder::severalFramesInOneReadAreSpacedByTheCounter()
{
    QByteArray stream;
    const std::uint32_t firstTicks = 0x123456;
    for (int f = 0; f < 5; ++f)
        stream += encodeZstar3Frame(numberedFrame(f, firstTicks + static_cast<std::uint32_t>(f) * kFramePeriodTicks));

    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(stream);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{20});
    for (std::size_t i = 0; i < batch.samples.size(); ++i) {
        const double f = static_cast<double>(i / 4);
        const double k = static_cast<double>(i % 4);
        // First sample of frame f at f·Δticks·4 µs, then 1/120 s steps (the receive time stamps the last).
        const double expectedS = f * kFramePeriodTicks * 4e-6 + k / 120.0;
        QVERIFY2(std::abs(batch.samples[i].tS - expectedS) < kTimeTolS, qPrintable(QString::number(i)));
        QCOMPARE(batch.samples[i].accelG.x(), static_cast<double>(i) / 16384.0);
    }
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{5});
    QCOMPARE(decoder.diagnostics().droppedFrames, std::uint64_t{0});
}

void TestZstar3Decoder::receiveTimeStampsTheLastSample()
{
    // A 1-sample frame, then a 4-sample frame 8333 ticks later: the counter dates the
    // second frame's LAST sample, its first three are 3, 2, 1 sample periods earlier.
    const std::array<dsp::Vec3, 4> g = {dsp::Vec3(0, 0, 1), dsp::Vec3(0, 0, 1), dsp::Vec3(0, 0, 1), dsp::Vec3(0, 0, 1)};
    const QByteArray stream = encodeZstar3Frame(makeZstar3Frame(0x1000, 0, std::span(g).first(1), false, Zstar3SampleWidth::Bits16))
        + encodeZstar3Frame(makeZstar3Frame(0x1000 + kFramePeriodTicks, 0, g, false, Zstar3SampleWidth::Bits16));
    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(stream, &frames);
    QCOMPARE(batch.samples.size(), std::size_t{5});
    const double frameS = kFramePeriodTicks * 4e-6;
    QVERIFY(std::abs(batch.samples[0].tS) < kTimeTolS);
    for (std::size_t k = 0; k < 4; ++k)
        QVERIFY(std::abs(batch.samples[1 + k].tS - (frameS - static_cast<double>(3 - k) / 120.0)) < kTimeTolS);
    QVERIFY(std::abs(frames[1].receiveTimeS - frameS) < kTimeTolS);
}

void TestZstar3Decoder::splittingAtAnyByteGivesTheSameResult()
{
    QByteArray stream = "junk\r\n";
    std::uint32_t ticks = 0xFFC000;  // crosses the counter wrap on the way
    for (int f = 0; f < 6; ++f) {
        stream += encodeZstar3Frame(numberedFrame(f, ticks));
        ticks += kFramePeriodTicks;
        if (f == 1)
            stream += "]xx[12";          // unmatched end, garbage, truncated frame
        if (f == 3)
            ticks += 2 * kFramePeriodTicks;  // two frames lost
        if (f == 4)
            stream += "[00G1]\n";
    }
    stream += "[0011";  // left pending at the end

    Zstar3Decoder whole;
    const DecodedBatch reference = whole.feed(stream);
    QCOMPARE(reference.samples.size(), std::size_t{24});
    QCOMPARE(whole.diagnostics().badFrames, std::uint64_t{3});
    QCOMPARE(whole.diagnostics().droppedFrames, std::uint64_t{2});
    QCOMPARE(whole.bufferedBytes(), std::size_t{4});
    // Every byte is in a good frame, discarded, ignored or pending.
    const std::uint64_t goodFrameBytes = 6 * 68;
    const Zstar3Decoder::Diagnostics& d = whole.diagnostics();
    QCOMPARE(d.bytesReceived, goodFrameBytes + d.bytesDiscarded + d.bytesIgnored + whole.bufferedBytes() + 1);

    for (qsizetype cut = 0; cut <= stream.size(); ++cut) {
        Zstar3Decoder split;
        DecodedBatch batch;
        split.feed(bytesOf(stream.left(cut)), batch);
        split.feed(bytesOf(stream.mid(cut)), batch);
        QVERIFY2(sameSamples(batch.samples, reference.samples), qPrintable(QStringLiteral("cut at %1").arg(cut)));
        QVERIFY2(sameDiagnostics(split.diagnostics(), whole.diagnostics()), qPrintable(QStringLiteral("cut at %1").arg(cut)));
        QVERIFY(frameWarnings(batch.warnings) == frameWarnings(reference.warnings));
    }

    Zstar3Decoder byteByByte;
    DecodedBatch batch;
    for (char c : stream)
        byteByByte.feed(std::span<const char>(&c, 1), batch);
    QVERIFY(sameSamples(batch.samples, reference.samples));
    QVERIFY(sameDiagnostics(byteByByte.diagnostics(), whole.diagnostics()));
    QVERIFY(frameWarnings(batch.warnings) == frameWarnings(reference.warnings));
}

void TestZstar3Decoder::garbageBetweenFramesIsDiscardedAndCounted()
{
    const QByteArray f1 = encodeZstar3Frame(numberedFrame(0, 0x000100));
    const QByteArray f2 = encodeZstar3Frame(numberedFrame(1, 0x000100 + kFramePeriodTicks));
    const QByteArray f3 = encodeZstar3Frame(numberedFrame(2, 0x000100 + 2 * kFramePeriodTicks));
    const QByteArray f4 = encodeZstar3Frame(numberedFrame(3, 0x000100 + 3 * kFramePeriodTicks));
    const QByteArray stream = "hello" + f1 + "\r\n" + "xx]" + f2 + "[12" + f3 + "[GG]" + f4;

    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(stream);
    QCOMPARE(batch.samples.size(), std::size_t{16});
    const Zstar3Decoder::Diagnostics& d = decoder.diagnostics();
    QCOMPARE(d.framesOk, std::uint64_t{4});
    QCOMPARE(d.badFrames, std::uint64_t{3});
    QCOMPARE(d.bytesDiscarded, std::uint64_t{5 + 2 + 1 + 3 + 4});
    QCOMPARE(d.bytesIgnored, std::uint64_t{2});

    QCOMPARE(batch.warnings.size(), std::size_t{5});
    const auto at = [&](const char* needle) { return static_cast<std::uint64_t>(stream.indexOf(needle)); };
    QCOMPARE(batch.warnings[0].kind, DecoderWarningKind::GarbageBytes);
    QCOMPARE(batch.warnings[0].byteOffset, std::uint64_t{0});
    QCOMPARE(batch.warnings[0].byteCount, std::uint64_t{5});
    QCOMPARE(batch.warnings[1].kind, DecoderWarningKind::GarbageBytes);
    QCOMPARE(batch.warnings[1].byteOffset, at("xx]"));
    QCOMPARE(batch.warnings[1].byteCount, std::uint64_t{2});
    QCOMPARE(batch.warnings[2].kind, DecoderWarningKind::UnmatchedFrameEnd);
    QCOMPARE(batch.warnings[2].byteOffset, at("xx]") + 2);
    QCOMPARE(batch.warnings[3].kind, DecoderWarningKind::TruncatedFrame);
    QCOMPARE(batch.warnings[3].byteOffset, at("[12"));
    QCOMPARE(batch.warnings[4].kind, DecoderWarningKind::NonHexCharacter);
    QCOMPARE(batch.warnings[4].byteOffset, at("[GG]"));
    QVERIFY(batch.warnings[4].toString().startsWith(QStringLiteral("byte %1: 'G' (0x47)").arg(at("[GG]"))));
    for (const DecoderWarning& w : batch.warnings)
        QCOMPARE(isBadFrame(w.kind), w.kind != DecoderWarningKind::GarbageBytes);
}

void TestZstar3Decoder::badFrameIsCountedAndTheNextFrameDecodes_data()
{
    QTest::addColumn<QByteArray>("damage");
    QTest::addColumn<DecoderWarningKind>("kind");
    QTest::addColumn<int>("discardedBytes");

    QTest::newRow("']' alone") << QByteArray("]") << DecoderWarningKind::UnmatchedFrameEnd << 1;
    QTest::newRow("no ']' before the next '['") << QByteArray("[0011") << DecoderWarningKind::TruncatedFrame << 5;
    QTest::newRow("non-hex digit") << QByteArray("[00G1]") << DecoderWarningKind::NonHexCharacter << 6;
    QTest::newRow("space inside") << QByteArray("[00 11]") << DecoderWarningKind::NonHexCharacter << 7;
    QTest::newRow("NUL inside") << QByteArray("[00\0" "11]", 7) << DecoderWarningKind::NonHexCharacter << 7;
    QTest::newRow("10 digits") << QByteArray("[0011223344]") << DecoderWarningKind::BadFrameLength << 12;
    QTest::newRow("20 digits, between layouts")
        << QByteArray("[" + QByteArray(20, '0') + "]") << DecoderWarningKind::BadFrameLength << 22;
    QTest::newRow("67 digits, one past the longest")
        << QByteArray("[" + QByteArray(67, 'A') + "]") << DecoderWarningKind::FrameTooLong << 69;
    QTest::newRow("300 digits") << QByteArray("[" + QByteArray(300, '7') + "]") << DecoderWarningKind::FrameTooLong << 302;
    QTest::newRow("empty frame") << QByteArray("[]") << DecoderWarningKind::BadFrameLength << 2;
}

void TestZstar3Decoder::badFrameIsCountedAndTheNextFrameDecodes()
{
    QFETCH(QByteArray, damage);
    QFETCH(DecoderWarningKind, kind);
    QFETCH(int, discardedBytes);

    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(damage + manualFrame());
    QCOMPARE(batch.warnings.size(), std::size_t{1});
    QCOMPARE(batch.warnings[0].kind, kind);
    QCOMPARE(batch.warnings[0].byteOffset, std::uint64_t{0});
    QCOMPARE(decoder.diagnostics().badFrames, std::uint64_t{1});
    QCOMPARE(decoder.diagnostics().bytesDiscarded, static_cast<std::uint64_t>(discardedBytes));
    QCOMPARE(batch.samples.size(), std::size_t{4});
    QVERIFY(std::abs(batch.samples[0].accelG.x() - (-0.75)) < kExact);
    QVERIFY(decoder.bufferedBytes() <= Zstar3Decoder::kMaxBufferedBytes);
}

void TestZstar3Decoder::counterWrapGivesMonotonicTime_data()
{
    QTest::addColumn<int>("samplesPerFrame");
    QTest::addColumn<QList<quint32>>("ticks");

    QTest::newRow("1-sample frames 0xFFFFF0 -> 0x000010") << 1 << QList<quint32>{0xFFFFF0, 0x000010};
    QTest::newRow("1-sample frames, wrap to zero") << 1 << QList<quint32>{0xFFFFFF, 0x000000, 0x000001};
    QTest::newRow("4-sample frames across the wrap")
        << 4 << QList<quint32>{0xFFFFF0 - kFramePeriodTicks, 0xFFFFF0, (0xFFFFF0 + kFramePeriodTicks) & 0xFFFFFF,
                               (0xFFFFF0 + 2 * kFramePeriodTicks) & 0xFFFFFF};
}

void TestZstar3Decoder::counterWrapGivesMonotonicTime()
{
    QFETCH(int, samplesPerFrame);
    QFETCH(QList<quint32>, ticks);

    QByteArray stream;
    for (quint32 t : ticks) {
        const std::vector<dsp::Vec3> accel(static_cast<std::size_t>(samplesPerFrame), dsp::Vec3(0.0, 0.0, 1.0));
        stream += encodeZstar3Frame(makeZstar3Frame(t, 0, accel, false, Zstar3SampleWidth::Bits16));
    }
    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(stream, &frames);
    QCOMPARE(frames.size(), static_cast<std::size_t>(ticks.size()));
    QCOMPARE(decoder.diagnostics().droppedFrames, std::uint64_t{0});
    QCOMPARE(decoder.diagnostics().timeStepsBack, std::uint64_t{0});
    for (std::size_t f = 1; f < frames.size(); ++f) {
        const std::uint32_t step = (ticks[static_cast<qsizetype>(f)] - ticks[static_cast<qsizetype>(f - 1)]) & 0xFFFFFF;
        QVERIFY(std::abs(frames[f].receiveTimeS - frames[f - 1].receiveTimeS - step * 4e-6) < kTimeTolS);
        QVERIFY(frames[f].receiveTimeS > frames[f - 1].receiveTimeS);
    }
    for (std::size_t i = 1; i < batch.samples.size(); ++i)
        QVERIFY(batch.samples[i].tS > batch.samples[i - 1].tS);
}

void TestZstar3Decoder::longStreamAcrossSeveralWrapsKeepsExactTime()
{
    // 10 000 frames of 33.33 ms = 333 s: the 67.1 s counter wraps four times.
    constexpr int kFrames = 10000;
    Zstar3Decoder decoder;
    DecodedBatch batch;
    std::uint32_t ticks = 0xABCDEF;
    for (int f = 0; f < kFrames; ++f) {
        const QByteArray text = encodeZstar3Frame(numberedFrame(f % 1000, ticks));
        decoder.feed(bytesOf(text), batch);
        ticks = (ticks + kFramePeriodTicks) & 0xFFFFFF;
    }
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{4 * kFrames});
    double worstErrorS = 0.0;
    for (std::size_t i = 0; i < batch.samples.size(); ++i) {
        const double expectedS = static_cast<double>(i / 4) * kFramePeriodTicks * 4e-6 + static_cast<double>(i % 4) / 120.0;
        worstErrorS = std::max(worstErrorS, std::abs(batch.samples[i].tS - expectedS));
        if (i > 0)
            QVERIFY(batch.samples[i].tS > batch.samples[i - 1].tS);
    }
    QVERIFY2(worstErrorS < kTimeTolS, qPrintable(QString::number(worstErrorS)));
    QVERIFY(batch.samples.back().tS > 4 * 67.108864);
}

void TestZstar3Decoder::droppedFramesAreCountedFromTheCounter_data()
{
    QTest::addColumn<double>("gapInFramePeriods");
    QTest::addColumn<int>("expectedDropped");

    QTest::newRow("on time") << 1.0 << 0;
    QTest::newRow("late by 0.4 period (jitter)") << 1.4 << 0;
    QTest::newRow("1.6 periods") << 1.6 << 1;
    QTest::newRow("1 frame missing") << 2.0 << 1;
    QTest::newRow("2 frames missing") << 3.0 << 2;
    QTest::newRow("5 frames missing, jittered") << 6.2 << 5;
    QTest::newRow("60 frames missing (2 s)") << 61.0 << 60;
}

void TestZstar3Decoder::droppedFramesAreCountedFromTheCounter()
{
    QFETCH(double, gapInFramePeriods);
    QFETCH(int, expectedDropped);

    const std::uint32_t t0 = 0x400000;
    const auto gapTicks = static_cast<std::uint32_t>(std::lround(gapInFramePeriods * kFramePeriodTicks));
    const QByteArray first = encodeZstar3Frame(numberedFrame(0, t0)) + encodeZstar3Frame(numberedFrame(1, t0 + kFramePeriodTicks));
    const QByteArray afterGap = encodeZstar3Frame(numberedFrame(2, t0 + kFramePeriodTicks + gapTicks));

    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(first + afterGap);
    QCOMPARE(batch.samples.size(), std::size_t{12});
    QCOMPARE(decoder.diagnostics().droppedFrames, static_cast<std::uint64_t>(expectedDropped));
    QCOMPARE(decoder.diagnostics().droppedSamples, static_cast<std::uint64_t>(4 * expectedDropped));
    QCOMPARE(countKind(batch.warnings, DecoderWarningKind::DroppedFrames), expectedDropped > 0 ? 1 : 0);
    if (expectedDropped > 0) {
        QCOMPARE(batch.warnings[0].count, static_cast<std::uint64_t>(expectedDropped));
        QCOMPARE(batch.warnings[0].byteOffset, static_cast<std::uint64_t>(first.size()));
    }
    // The samples after the gap sit where the counter says, not where a sample count would.
    const double expectedS = (kFramePeriodTicks + gapTicks) * 4e-6;
    QVERIFY(std::abs(batch.samples[8].tS - expectedS) < kTimeTolS);
}

void TestZstar3Decoder::droppedFramesAreTrackedPerBoard()
{
    // Boards 0 and 5 each send a frame every 33.33 ms, board 5 about 2 ms after board 0.
    QByteArray stream;
    for (int f = 0; f < 10; ++f) {
        const std::uint32_t t = 0x010000 + static_cast<std::uint32_t>(f) * kFramePeriodTicks;
        stream += encodeZstar3Frame(numberedFrame(f, t, 0));
        if (f != 6)  // board 5 loses one frame
            stream += encodeZstar3Frame(numberedFrame(f, t + 500, 5));
    }
    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(stream);
    QCOMPARE(decoder.diagnostics().droppedFrames, std::uint64_t{1});
    QCOMPARE(decoder.diagnostics().droppedSamples, std::uint64_t{4});
    QCOMPARE(countKind(batch.warnings, DecoderWarningKind::DroppedFrames), 1);
    QVERIFY(batch.warnings[0].reason.startsWith(QStringLiteral("board 5:")));
    QCOMPARE(batch.samples.size(), std::size_t{4 * 19});
    // Each board's own time line is increasing.
    for (std::uint8_t board : {std::uint8_t{0}, std::uint8_t{5}}) {
        double last = -1.0;
        int n = 0;
        for (const dsp::Sample& s : batch.samples) {
            if (s.sensor != board)
                continue;
            QVERIFY(s.tS > last);
            last = s.tS;
            ++n;
        }
        QCOMPARE(n, board == 0 ? 40 : 36);
    }
}

void TestZstar3Decoder::counterSteppingBackReanchorsTime()
{
    const std::uint32_t t0 = 0x200000;
    const QByteArray stream = encodeZstar3Frame(numberedFrame(0, t0)) + encodeZstar3Frame(numberedFrame(1, t0 + kFramePeriodTicks))
        + encodeZstar3Frame(numberedFrame(2, t0 + 100))  // back by 8233 ticks
        + encodeZstar3Frame(numberedFrame(3, t0 + 100 + kFramePeriodTicks));
    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(stream, &frames);
    QCOMPARE(decoder.diagnostics().timeStepsBack, std::uint64_t{1});
    QCOMPARE(countKind(batch.warnings, DecoderWarningKind::TimeSteppedBack), 1);
    QCOMPARE(decoder.diagnostics().droppedFrames, std::uint64_t{0});
    QCOMPARE(frames.size(), std::size_t{4});
    // Re-anchored one frame period (round(4/120 s / 4 µs) = 8333 ticks) after the previous frame.
    const double periodS = kFramePeriodTicks * 4e-6;
    QVERIFY(std::abs(frames[2].receiveTimeS - frames[1].receiveTimeS - periodS) < kTimeTolS);
    QVERIFY(std::abs(frames[3].receiveTimeS - frames[2].receiveTimeS - periodS) < kTimeTolS);
    for (std::size_t i = 1; i < batch.samples.size(); ++i)
        QVERIFY(batch.samples[i].tS > batch.samples[i - 1].tS);
}

void TestZstar3Decoder::earlyFrameKeepsBoardTimeNonDecreasing()
{
    // The second frame arrives 10 ms after the first: its back-dated samples would precede
    // the first frame's last sample, so they are held at that time.
    const QByteArray stream = encodeZstar3Frame(numberedFrame(0, 0x100000)) + encodeZstar3Frame(numberedFrame(1, 0x100000 + 2500));
    Zstar3Decoder decoder;
    const DecodedBatch batch = decoder.feed(stream);
    QCOMPARE(batch.samples.size(), std::size_t{8});
    for (std::size_t i = 1; i < batch.samples.size(); ++i)
        QVERIFY(batch.samples[i].tS >= batch.samples[i - 1].tS);
    // Frame 1's samples would be at 10 ms − 25, −16.7, −8.3, 0 ms relative to 25 ms: the first two are held at 25 ms.
    QCOMPARE(decoder.diagnostics().samplesTimeClamped, std::uint64_t{2});
    QVERIFY(std::abs(batch.samples[7].tS - (2500 * 4e-6 + 3.0 / 120.0)) < kTimeTolS);
}

void TestZstar3Decoder::buttonFollowsTheStatusMask_data()
{
    QTest::addColumn<int>("status");
    QTest::addColumn<int>("mask");
    QTest::addColumn<bool>("held");
    QTest::newRow("bit 0 set, default mask") << 0x01 << 0x01 << true;
    QTest::newRow("manual's 0x20, default mask") << 0x20 << 0x01 << false;
    QTest::newRow("0x21, default mask") << 0x21 << 0x01 << true;
    QTest::newRow("0x20 with mask 0x20") << 0x20 << 0x20 << true;
    QTest::newRow("0x01 with mask 0x02") << 0x01 << 0x02 << false;
    QTest::newRow("any of two buttons") << 0x04 << 0x06 << true;
}

void TestZstar3Decoder::buttonFollowsTheStatusMask()
{
    QFETCH(int, status);
    QFETCH(int, mask);
    QFETCH(bool, held);
    Zstar3Frame frame = numberedFrame(0, 0x10);
    frame.frameStatus = static_cast<std::uint8_t>(status);
    Zstar3Decoder::Settings settings;
    settings.format.buttonMask = static_cast<std::uint8_t>(mask);
    Zstar3Decoder decoder(settings);
    const DecodedBatch batch = decoder.feed(encodeZstar3Frame(frame));
    QCOMPARE(batch.samples.size(), std::size_t{4});
    for (const dsp::Sample& s : batch.samples)
        QCOMPARE(s.button, held);
}

void TestZstar3Decoder::sensorIndexIsTheManageLowNibble_data()
{
    QTest::addColumn<int>("manage");
    QTest::addColumn<int>("sensor");
    QTest::addColumn<int>("rateMode");
    QTest::newRow("0xA0") << 0xA0 << 0 << 0xA;
    QTest::newRow("0xA5") << 0xA5 << 5 << 0xA;
    QTest::newRow("0x3F") << 0x3F << 15 << 0x3;
    QTest::newRow("0x09") << 0x09 << 9 << 0x0;
}

void TestZstar3Decoder::sensorIndexIsTheManageLowNibble()
{
    QFETCH(int, manage);
    QFETCH(int, sensor);
    QFETCH(int, rateMode);
    Zstar3Frame frame = numberedFrame(0, 0x10);
    frame.manage = static_cast<std::uint8_t>(manage);
    Zstar3Decoder decoder;
    std::vector<Zstar3Frame> frames;
    const DecodedBatch batch = decoder.feed(encodeZstar3Frame(frame), &frames);
    QCOMPARE(frames.size(), std::size_t{1});
    QCOMPARE(int(frames[0].sensorIndex()), sensor);
    QCOMPARE(int(frames[0].rateModeCode()), rateMode);
    QCOMPARE(batch.samples.size(), std::size_t{4});
    for (const dsp::Sample& s : batch.samples)
        QCOMPARE(int(s.sensor), sensor);
}

void TestZstar3Decoder::boardsOutsideTheAcceptedMaskAreDropped()
{
    QByteArray stream;
    for (std::uint8_t board = 0; board < 16; ++board)
        stream += encodeZstar3Frame(numberedFrame(board, 0x1000 + board * 300u, board));
    Zstar3Decoder::Settings settings;
    settings.acceptedSensorMask = 0x005A | 0x8000;  // boards 1, 3, 4, 6, 15
    Zstar3Decoder decoder(settings);
    const DecodedBatch batch = decoder.feed(stream);
    QCOMPARE(batch.samples.size(), std::size_t{5 * 4});
    for (const dsp::Sample& s : batch.samples)
        QVERIFY((settings.acceptedSensorMask >> s.sensor) & 1u);
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{16});
    QCOMPARE(decoder.diagnostics().framesOtherSensor, std::uint64_t{11});
}

void TestZstar3Decoder::forcedWidthRejectsTheOtherWidth()
{
    const QByteArray eightBit("[000100" "13" "40C07F00" "01]");
    Zstar3Decoder::Settings settings;
    settings.widthChoice = Zstar3WidthChoice::Only16Bit;
    Zstar3Decoder decoder(settings);
    const DecodedBatch batch = decoder.feed(eightBit + manualFrame());
    QCOMPARE(batch.samples.size(), std::size_t{4});
    QCOMPARE(batch.warnings.size(), std::size_t{1});
    QCOMPARE(batch.warnings[0].kind, DecoderWarningKind::UnexpectedSampleWidth);
    QVERIFY(batch.warnings[0].reason.startsWith(QStringLiteral("8-bit frame")));

    settings.widthChoice = Zstar3WidthChoice::Only8Bit;
    Zstar3Decoder eightOnly(settings);
    const DecodedBatch other = eightOnly.feed(eightBit + manualFrame());
    QCOMPARE(other.samples.size(), std::size_t{1});
    QCOMPARE(eightOnly.diagnostics().badFrames, std::uint64_t{1});
}

void TestZstar3Decoder::megabyteOfRandomGarbageKeepsTheBufferBounded()
{
    std::mt19937 rng(20261213);
    std::uniform_int_distribution<int> byte(0, 255);
    QByteArray garbage(1 << 20, '\0');
    for (char& c : garbage)
        c = static_cast<char>(byte(rng));
    // Uniform bytes rarely hold long hex runs, so plant 16 opened frames of 67–400 hex
    // digits, one every 64 KiB, each longer than any frame.
    std::uniform_int_distribution<int> runLength(67, 400);
    for (qsizetype pos = 1000; pos < garbage.size() - 500; pos += 1 << 16) {
        garbage[pos] = '[';
        const int n = runLength(rng);
        for (int i = 1; i <= n; ++i)
            garbage[pos + i] = "0123456789ABCDEF"[byte(rng) % 16];
    }

    Zstar3Decoder decoder;
    DecodedBatch batch;
    std::size_t mostBuffered = 0;
    // The first 64 KiB one byte per read, so the buffer is watched after every byte.
    constexpr qsizetype kByteWise = 1 << 16;
    for (qsizetype pos = 0; pos < kByteWise; ++pos) {
        decoder.feed(std::span<const char>(garbage.constData() + pos, 1), batch);
        mostBuffered = std::max(mostBuffered, decoder.bufferedBytes());
    }
    QCOMPARE(mostBuffered, Zstar3Decoder::kMaxBufferedBytes);  // reached by the planted run, never passed
    constexpr qsizetype kChunk = 4096;
    for (qsizetype pos = kByteWise; pos < garbage.size(); pos += kChunk) {
        decoder.feed(bytesOf(garbage.mid(pos, kChunk)), batch);
        mostBuffered = std::max(mostBuffered, decoder.bufferedBytes());
        QVERIFY(decoder.bufferedBytes() <= Zstar3Decoder::kMaxBufferedBytes);
    }
    // About one random byte in 128 is a bracket, so thousands of bad frames, all counted.
    QVERIFY2(decoder.diagnostics().badFrames > 4000, qPrintable(QString::number(decoder.diagnostics().badFrames)));
    QCOMPARE(static_cast<std::uint64_t>(std::count_if(batch.warnings.begin(), batch.warnings.end(),
                                                      [](const DecoderWarning& w) { return isBadFrame(w.kind); })),
             decoder.diagnostics().badFrames);
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{0});
    QVERIFY(countKind(batch.warnings, DecoderWarningKind::FrameTooLong) >= 16);

    batch.clear();
    decoder.feed(bytesOf(manualFrame()), batch);
    QCOMPARE(batch.samples.size(), std::size_t{4});
    QVERIFY(std::abs(batch.samples[3].accelG.x() - (-0.484375)) < kExact);
    // Every byte is accounted for.
    const Zstar3Decoder::Diagnostics& d = decoder.diagnostics();
    QCOMPARE(d.bytesReceived, std::uint64_t{(1 << 20) + 68});
    QCOMPARE(d.bytesDiscarded + d.bytesIgnored, std::uint64_t{1 << 20});
}

void TestZstar3Decoder::tenPercentGarbageLosesNoIntactFrame()
{
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> garbageLength(0, 14);  // mean 7 bytes per 68-byte frame ≈ 9 %
    std::uniform_real_distribution<double> accel(-2.0, 2.0);

    constexpr int kFrames = 3000;
    QByteArray stream;
    std::vector<Zstar3Frame> sent;
    std::uint64_t garbageBytes = 0;
    std::uint32_t ticks = 0xF00000;
    for (int f = 0; f < kFrames; ++f) {
        const std::array<dsp::Vec3, 4> samples = {dsp::Vec3(accel(rng), accel(rng), accel(rng)),
                                                  dsp::Vec3(accel(rng), accel(rng), accel(rng)),
                                                  dsp::Vec3(accel(rng), accel(rng), accel(rng)),
                                                  dsp::Vec3(accel(rng), accel(rng), accel(rng))};
        sent.push_back(makeZstar3Frame(ticks, 2, samples, f % 50 < 20, Zstar3SampleWidth::Bits16));
        stream += encodeZstar3Frame(sent.back());
        ticks = (ticks + kFramePeriodTicks) & 0xFFFFFF;
        const int n = garbageLength(rng);
        for (int i = 0; i < n; ++i)
            stream += static_cast<char>(byte(rng));
        garbageBytes += static_cast<std::uint64_t>(n);
    }
    const double garbageShare = static_cast<double>(garbageBytes) / static_cast<double>(stream.size());
    QVERIFY2(garbageShare > 0.08 && garbageShare < 0.12, qPrintable(QString::number(garbageShare)));
    stream += manualFrame();  // closes any frame the last garbage opened

    // Fed in uneven reads, as a serial port delivers.
    Zstar3Decoder decoder;
    DecodedBatch batch;
    std::vector<Zstar3Frame> received;
    std::uniform_int_distribution<qsizetype> readSize(1, 200);
    for (qsizetype pos = 0; pos < stream.size();) {
        const qsizetype n = readSize(rng);
        decoder.feed(bytesOf(stream.mid(pos, n)), batch, &received);
        pos += n;
    }
    QCOMPARE(received.size(), sent.size() + 1);
    for (std::size_t i = 0; i < sent.size(); ++i)
        QVERIFY2(received[i].sameWireContent(sent[i]), qPrintable(QString::number(i)));
    QCOMPARE(decoder.diagnostics().droppedFrames, std::uint64_t{0});
    QCOMPARE(decoder.diagnostics().bytesDiscarded + decoder.diagnostics().bytesIgnored, garbageBytes);
}

void TestZstar3Decoder::randomFramesRoundTripThroughEncoderAndDecoder()
{
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> count(1, 4);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> value16(-32768, 32767);
    std::uniform_int_distribution<int> value8(-128, 127);
    std::uniform_int_distribution<std::uint32_t> ticks(0, 0xFFFFFF);

    Zstar3Decoder decoder;
    for (int trial = 0; trial < 2000; ++trial) {
        Zstar3Frame frame;
        frame.width = trial % 2 == 0 ? Zstar3SampleWidth::Bits8 : Zstar3SampleWidth::Bits16;
        frame.sampleCount = static_cast<std::uint8_t>(count(rng));
        frame.receiveTicks = ticks(rng);
        frame.manage = static_cast<std::uint8_t>(byte(rng));
        frame.frameStatus = static_cast<std::uint8_t>(byte(rng));
        for (std::size_t k = 0; k < frame.sampleCount; ++k) {
            auto& value = frame.width == Zstar3SampleWidth::Bits8 ? value8 : value16;
            frame.samples[k] = {static_cast<std::int16_t>(value(rng)), static_cast<std::int16_t>(value(rng)),
                                static_cast<std::int16_t>(value(rng)), static_cast<std::uint8_t>(byte(rng))};
        }
        const QByteArray text = encodeZstar3Frame(frame);
        QCOMPARE(static_cast<std::size_t>(text.size()), zstar3FrameHexDigits(frame.width, frame.sampleCount) + 2);
        std::vector<Zstar3Frame> decoded;
        const DecodedBatch batch = decoder.feed(text, &decoded);
        QCOMPARE(decoded.size(), std::size_t{1});
        QVERIFY2(decoded[0].sameWireContent(frame), text.constData());
        QCOMPARE(batch.samples.size(), std::size_t{frame.sampleCount});
        const double countsPerG = frame.width == Zstar3SampleWidth::Bits8 ? 64.0 : 16384.0;
        QCOMPARE(batch.samples[0].accelG.y(), frame.samples[0].y / countsPerG);
        QCOMPARE(batch.samples[0].button, (frame.frameStatus & 0x01) != 0);
    }
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{2000});
    QCOMPARE(decoder.diagnostics().badFrames, std::uint64_t{0});
}

void TestZstar3Decoder::countsFromGRoundAndSaturate_data()
{
    QTest::addColumn<double>("accelG");
    QTest::addColumn<bool>("sixteenBit");
    QTest::addColumn<int>("gRangeG");
    QTest::addColumn<int>("counts");
    QTest::newRow("1 g, 16-bit") << 1.0 << true << 2 << 16384;
    QTest::newRow("-0.75 g, 16-bit") << -0.75 << true << 2 << -12288;
    QTest::newRow("1 g at 8 g range, 16-bit") << 1.0 << true << 8 << 4096;
    QTest::newRow("3 g saturates at +32767") << 3.0 << true << 2 << 32767;
    QTest::newRow("-3 g saturates at -32768") << -3.0 << true << 2 << -32768;
    QTest::newRow("1 g, 8-bit") << 1.0 << false << 2 << 64;
    QTest::newRow("1.5 counts rounds away from zero") << 1.5 / 64.0 << false << 2 << 2;
    QTest::newRow("-1.4 counts rounds to -1") << -1.4 / 64.0 << false << 2 << -1;
    QTest::newRow("2.5 g saturates at +127") << 2.5 << false << 2 << 127;
    QTest::newRow("-2 g is -128 exactly") << -2.0 << false << 2 << -128;
    QTest::newRow("NaN gives 0") << std::nan("") << false << 2 << 0;
}

void TestZstar3Decoder::countsFromGRoundAndSaturate()
{
    QFETCH(double, accelG);
    QFETCH(bool, sixteenBit);
    QFETCH(int, gRangeG);
    QFETCH(int, counts);
    Zstar3Format format;
    format.gRangeG = gRangeG;
    QCOMPARE(int(zstar3CountsFromG(accelG, sixteenBit ? Zstar3SampleWidth::Bits16 : Zstar3SampleWidth::Bits8, format)), counts);
}

void TestZstar3Decoder::restartTimeBeginsANewTimeLine()
{
    Zstar3Decoder decoder;
    DecodedBatch batch;
    decoder.feed(bytesOf(encodeZstar3Frame(numberedFrame(0, 0x100000))), batch);
    const QByteArray partial = encodeZstar3Frame(numberedFrame(1, 0x100000 + kFramePeriodTicks)).left(30);
    decoder.feed(bytesOf(partial), batch);
    QCOMPARE(decoder.bufferedBytes(), std::size_t{29});

    // A reconnect 3 s later: the stick's counter is wherever it is, the time line continues at 3.0 s.
    decoder.restartTime(3.0);
    QCOMPARE(decoder.bufferedBytes(), std::size_t{0});
    QCOMPARE(decoder.diagnostics().bytesDiscarded, std::uint64_t{30});
    decoder.feed(bytesOf(encodeZstar3Frame(numberedFrame(2, 0x000123))), batch);
    QCOMPARE(batch.samples.size(), std::size_t{8});
    QVERIFY(std::abs(batch.samples[4].tS - 3.0) < kTimeTolS);
    QVERIFY(std::abs(batch.samples[7].tS - (3.0 + 3.0 / 120.0)) < kTimeTolS);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{2});
    QCOMPARE(decoder.streamOffset(), std::uint64_t{68 + 30 + 68});

    decoder.reset();
    QCOMPARE(decoder.diagnostics().framesOk, std::uint64_t{0});
    QCOMPARE(decoder.streamOffset(), std::uint64_t{0});
    const DecodedBatch fresh = decoder.feed(manualFrame());
    QVERIFY(std::abs(fresh.samples[0].tS) < kTimeTolS);
}

QTEST_APPLESS_MAIN(TestZstar3Decoder)
#include "tst_zstar3_decoder.moc"
