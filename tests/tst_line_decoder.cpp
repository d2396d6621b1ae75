// Tests of the line-protocol decoder (docs/protocols.md §7): `t_ms,ax,ay,az[,button]` or
// `t_ms,ax,ay,az,gx,gy,gz[,button]` per line, LF or CRLF, partial lines across reads, every kind of malformed line counted with its byte
// offset, and a buffer that stays bounded however long a line or a burst of noise is.

#include "io/line_decoder.h"

#include <QTest>

#include <random>

using namespace accelnav;
using namespace accelnav::io;

namespace {

constexpr double kTol = 1e-12;

[[nodiscard]] std::span<const char> bytesOf(const QByteArray& bytes)
{
    return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

struct WarningKey {
    DecoderWarningKind kind;
    std::uint64_t offset;
    std::uint64_t line;
    friend bool operator==(const WarningKey&, const WarningKey&) = default;
};

[[nodiscard]] std::vector<WarningKey> keys(const std::vector<DecoderWarning>& warnings)
{
    std::vector<WarningKey> out;
    for (const DecoderWarning& w : warnings)
        out.push_back({w.kind, w.byteOffset, w.lineNumber});
    return out;
}

[[nodiscard]] bool sameSamples(const std::vector<dsp::Sample>& a, const std::vector<dsp::Sample>& b)
{
    if (a.size() != b.size())
        return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].tS != b[i].tS || a[i].accelG != b[i].accelG || a[i].gyroDps != b[i].gyroDps
            || a[i].hasGyro != b[i].hasGyro || a[i].button != b[i].button)
            return false;
    return true;
}

} // namespace

class TestLineDecoder final : public QObject {
    Q_OBJECT

private slots:
    void wellFormedLinesDecode_data();
    void wellFormedLinesDecode();
    void rawCountsAreScaled_data();
    void rawCountsAreScaled();
    void splittingAtAnyByteGivesTheSameResult();
    void malformedLineIsCountedAtItsByteOffset_data();
    void malformedLineIsCountedAtItsByteOffset();
    void overlongLineIsDiscardedUpToTheNextNewline();
    void megabyteOfRandomBytesKeepsTheBufferBounded();
    void blankLinesAreSkippedSilently();
    void equalTimesAreAccepted();
    void startsMidLineDiscardsTheFirstPartialLine();
    void restartTimeForgetsTheDeviceClock();
    void sixAxisLinesCarryTheAngularRate();
    void rawGyroCountsAreScaled();
    void wrongFieldCountNamesBothLineShapes();
};

void TestLineDecoder::wellFormedLinesDecode_data()
{
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<QList<double>>("tS");
    QTest::addColumn<QList<double>>("xyzG");
    QTest::addColumn<QList<bool>>("button");

    QTest::newRow("LF with button") << QByteArray("0,0.0,0.0,1.0,0\n10,0.015625,-0.03125,1,1\n")
                                    << QList<double>{0.0, 0.010} << QList<double>{0, 0, 1, 0.015625, -0.03125, 1}
                                    << QList<bool>{false, true};
    QTest::newRow("CRLF with button") << QByteArray("0,0.0,0.0,1.0,0\r\n10,0.015625,-0.03125,1,1\r\n")
                                      << QList<double>{0.0, 0.010} << QList<double>{0, 0, 1, 0.015625, -0.03125, 1}
                                      << QList<bool>{false, true};
    QTest::newRow("no button field") << QByteArray("100,0.5,0.25,-1\n108.5,1,2,3\n")
                                     << QList<double>{0.0, 0.0085} << QList<double>{0.5, 0.25, -1, 1, 2, 3}
                                     << QList<bool>{false, false};
    QTest::newRow("blanks, plus signs, exponents") << QByteArray(" 5 , +0.5 ,-2.5e-1,\t1E0 , 1 \r\n")
                                                   << QList<double>{0.0} << QList<double>{0.5, -0.25, 1.0}
                                                   << QList<bool>{true};
    QTest::newRow("button written 1.0") << QByteArray("0,0,0,1,1.0\n") << QList<double>{0.0}
                                        << QList<double>{0, 0, 1} << QList<bool>{true};
    QTest::newRow("time relative to the first line") << QByteArray("123456,0,0,1\n124456,0,0,1\n")
                                                     << QList<double>{0.0, 1.0} << QList<double>{0, 0, 1, 0, 0, 1}
                                                     << QList<bool>{false, false};
}

void TestLineDecoder::wellFormedLinesDecode()
{
    QFETCH(QByteArray, text);
    QFETCH(QList<double>, tS);
    QFETCH(QList<double>, xyzG);
    QFETCH(QList<bool>, button);

    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed(text);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), static_cast<std::size_t>(tS.size()));
    for (qsizetype i = 0; i < tS.size(); ++i) {
        const dsp::Sample& s = batch.samples[static_cast<std::size_t>(i)];
        QVERIFY(std::abs(s.tS - tS[i]) < kTol);
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::abs(s.accelG[axis] - xyzG[i * 3 + axis]) < kTol);
        QCOMPARE(s.button, button[i]);
        QCOMPARE(s.sensor, std::uint8_t{0});
    }
    QCOMPARE(decoder.diagnostics().linesOk, static_cast<std::uint64_t>(tS.size()));
    QCOMPARE(decoder.diagnostics().bytesReceived, static_cast<std::uint64_t>(text.size()));
    QCOMPARE(decoder.bufferedBytes(), std::size_t{0});
}

void TestLineDecoder::rawCountsAreScaled_data()
{
    QTest::addColumn<double>("countsPerG");
    QTest::addColumn<double>("zeroGCounts");
    QTest::addColumn<QByteArray>("line");
    QTest::addColumn<QList<double>>("xyzG");
    QTest::newRow("MMA7456L 8-bit, 64 counts/g") << 64.0 << 0.0 << QByteArray("0,64,-32,0\n")
                                                 << QList<double>{1.0, -0.5, 0.0};
    // Analog MMA7361L at 800 mV/g on a 3.3 V 10-bit ADC: 248.24 counts/g around mid-scale 512.
    QTest::newRow("analog sensor on a 10-bit ADC") << 248.24 << 512.0 << QByteArray("0,512,760.24,263.76\n")
                                                   << QList<double>{0.0, 1.0, -1.0};
}

void TestLineDecoder::rawCountsAreScaled()
{
    QFETCH(double, countsPerG);
    QFETCH(double, zeroGCounts);
    QFETCH(QByteArray, line);
    QFETCH(QList<double>, xyzG);
    LineDecoder::Settings settings;
    settings.units = LineDecoder::Units::Counts;
    settings.countsPerG = countsPerG;
    settings.zeroGCounts = zeroGCounts;
    LineDecoder decoder(settings);
    const DecodedBatch batch = decoder.feed(line);
    QCOMPARE(batch.samples.size(), std::size_t{1});
    for (int axis = 0; axis < 3; ++axis)
        QVERIFY2(std::abs(batch.samples[0].accelG[axis] - xyzG[axis]) < 1e-9,
                 qPrintable(QString::number(batch.samples[0].accelG[axis], 'g', 17)));
}

void TestLineDecoder::splittingAtAnyByteGivesTheSameResult()
{
    const QByteArray stream = "0,0,0,1,0\r\n"
                              "8,0.1,0.2,0.9,1\r\n"
                              "bogus line\r\n"
                              "\r\n"
                              "16,0.1,nan,0.9,1\n"
                              "5,0,0,1\n"           // before the last accepted line (8 ms)
                              "25,-0.5,0.5,1.0,0\n"
                              "33,1,2";             // pending
    LineDecoder whole;
    const DecodedBatch reference = whole.feed(stream);
    QCOMPARE(reference.samples.size(), std::size_t{3});
    QCOMPARE(whole.diagnostics().badLines, std::uint64_t{3});
    QCOMPARE(whole.diagnostics().emptyLines, std::uint64_t{1});
    QCOMPARE(whole.bufferedBytes(), std::size_t{6});

    for (qsizetype cut = 0; cut <= stream.size(); ++cut) {
        LineDecoder split;
        DecodedBatch batch;
        split.feed(bytesOf(stream.left(cut)), batch);
        split.feed(bytesOf(stream.mid(cut)), batch);
        QVERIFY2(sameSamples(batch.samples, reference.samples), qPrintable(QString::number(cut)));
        QVERIFY2(keys(batch.warnings) == keys(reference.warnings), qPrintable(QString::number(cut)));
        QCOMPARE(split.diagnostics().bytesDiscarded, whole.diagnostics().bytesDiscarded);
    }
    LineDecoder byteByByte;
    DecodedBatch batch;
    for (char c : stream)
        byteByByte.feed(std::span<const char>(&c, 1), batch);
    QVERIFY(sameSamples(batch.samples, reference.samples));
    QVERIFY(keys(batch.warnings) == keys(reference.warnings));
}

void TestLineDecoder::malformedLineIsCountedAtItsByteOffset_data()
{
    QTest::addColumn<QByteArray>("badLine");
    QTest::addColumn<DecoderWarningKind>("kind");

    QTest::newRow("word in a field") << QByteArray("10,abc,0,1\n") << DecoderWarningKind::NonNumericField;
    QTest::newRow("empty field") << QByteArray("10,,0,1\n") << DecoderWarningKind::NonNumericField;
    QTest::newRow("trailing junk in a number") << QByteArray("10,1.0x,0,1\n") << DecoderWarningKind::NonNumericField;
    QTest::newRow("semicolons, comma decimals") << QByteArray("10;0,5;0;1\r\n") << DecoderWarningKind::WrongFieldCount;
    QTest::newRow("hex float") << QByteArray("10,0x1p0,0,1\n") << DecoderWarningKind::NonNumericField;
    QTest::newRow("3 fields") << QByteArray("10,0,1\n") << DecoderWarningKind::WrongFieldCount;
    QTest::newRow("6 fields") << QByteArray("10,0,0,1,0,7\n") << DecoderWarningKind::WrongFieldCount;
    QTest::newRow("9 fields") << QByteArray("10,0,0,1,0,0,0,1,0\n") << DecoderWarningKind::WrongFieldCount;
    QTest::newRow("word in a gyro field") << QByteArray("10,0,0,1,0,x,0\n") << DecoderWarningKind::NonNumericField;
    QTest::newRow("NaN gyro") << QByteArray("10,0,0,1,0,0,nan,1\n") << DecoderWarningKind::NonFiniteValue;
    QTest::newRow("6-axis button 2") << QByteArray("10,0,0,1,0,0,0,2\n") << DecoderWarningKind::BadButtonField;
    QTest::newRow("no comma") << QByteArray("hello\r\n") << DecoderWarningKind::WrongFieldCount;
    QTest::newRow("NaN") << QByteArray("10,nan,0,1\n") << DecoderWarningKind::NonFiniteValue;
    QTest::newRow("infinity") << QByteArray("10,0,-inf,1\n") << DecoderWarningKind::NonFiniteValue;
    QTest::newRow("overflowing exponent") << QByteArray("10,1e999,0,1\n") << DecoderWarningKind::NonFiniteValue;
    QTest::newRow("NaN time") << QByteArray("NaN,0,0,1\n") << DecoderWarningKind::NonFiniteValue;
    QTest::newRow("button 2") << QByteArray("10,0,0,1,2\n") << DecoderWarningKind::BadButtonField;
    QTest::newRow("button 0.5") << QByteArray("10,0,0,1,0.5\n") << DecoderWarningKind::BadButtonField;
    QTest::newRow("time before the previous line") << QByteArray("-5,0,0,1\n") << DecoderWarningKind::DecreasingTime;
    QTest::newRow("257 bytes, no newline in time") << QByteArray(QByteArray(257, '1') + "\n") << DecoderWarningKind::LineTooLong;
    QTest::newRow("1000 bytes") << QByteArray(QByteArray(1000, ',') + "\r\n") << DecoderWarningKind::LineTooLong;
}

void TestLineDecoder::malformedLineIsCountedAtItsByteOffset()
{
    QFETCH(QByteArray, badLine);
    QFETCH(DecoderWarningKind, kind);

    const QByteArray goodFirst("0,0,0,1\n");  // 8 bytes: the bad line starts at offset 8, line 2
    const QByteArray goodAfter("20,0.5,0,1,1\n");
    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed(goodFirst + badLine + goodAfter);
    QCOMPARE(batch.warnings.size(), std::size_t{1});
    const DecoderWarning& w = batch.warnings[0];
    QCOMPARE(w.kind, kind);
    QVERIFY(isBadLine(w.kind));
    QCOMPARE(w.byteOffset, std::uint64_t{8});
    QCOMPARE(w.lineNumber, std::uint64_t{2});
    QVERIFY2(w.toString().startsWith(QStringLiteral("byte 8 (line 2): ")), qPrintable(w.toString()));
    QCOMPARE(decoder.diagnostics().badLines, std::uint64_t{1});
    QCOMPARE(decoder.diagnostics().bytesDiscarded, static_cast<std::uint64_t>(badLine.size()));
    // The lines around it are intact.
    QCOMPARE(batch.samples.size(), std::size_t{2});
    QVERIFY(std::abs(batch.samples[1].tS - 0.020) < kTol);
    QVERIFY(std::abs(batch.samples[1].accelG.x() - 0.5) < kTol);
    QVERIFY(batch.samples[1].button);
}

void TestLineDecoder::overlongLineIsDiscardedUpToTheNextNewline()
{
    LineDecoder decoder;
    DecodedBatch batch;
    const QByteArray chunk(1000, '7');
    for (int i = 0; i < 10; ++i) {
        decoder.feed(bytesOf(chunk), batch);
        QVERIFY(decoder.bufferedBytes() <= decoder.settings().maxLineBytes);
    }
    decoder.feed(bytesOf("\n5,0,0,1\n"), batch);
    QCOMPARE(batch.warnings.size(), std::size_t{1});
    QCOMPARE(batch.warnings[0].kind, DecoderWarningKind::LineTooLong);
    QCOMPARE(batch.warnings[0].byteOffset, std::uint64_t{0});
    QCOMPARE(batch.samples.size(), std::size_t{1});
    QCOMPARE(decoder.diagnostics().bytesDiscarded, std::uint64_t{10001});
    QCOMPARE(decoder.diagnostics().linesOk, std::uint64_t{1});
}

void TestLineDecoder::megabyteOfRandomBytesKeepsTheBufferBounded()
{
    std::mt19937 rng(4242);
    std::uniform_int_distribution<int> byte(0, 255);
    QByteArray noise(1 << 20, '\0');
    for (char& c : noise)
        c = static_cast<char>(byte(rng));

    LineDecoder decoder;
    DecodedBatch batch;
    for (qsizetype pos = 0; pos < noise.size(); pos += 4096) {
        decoder.feed(bytesOf(noise.mid(pos, 4096)), batch);
        QVERIFY(decoder.bufferedBytes() <= decoder.settings().maxLineBytes);
    }
    // One '\n' in 256 bytes: about 4096 lines, nearly all bad, every one counted.
    const LineDecoder::Diagnostics& d = decoder.diagnostics();
    QVERIFY2(d.badLines > 3000, qPrintable(QString::number(d.badLines)));
    QCOMPARE(static_cast<std::uint64_t>(batch.warnings.size()), d.badLines);
    QCOMPARE(d.linesOk, static_cast<std::uint64_t>(batch.samples.size()));

    batch.clear();
    decoder.restartTime(0.0);  // whatever the noise left as the last time
    decoder.feed(bytesOf("\n1000,0,0,1\n1010,0,0,1\n"), batch);
    QCOMPARE(batch.samples.size(), std::size_t{2});
    QVERIFY(std::abs(batch.samples[1].tS - 0.010) < kTol);
}

void TestLineDecoder::blankLinesAreSkippedSilently()
{
    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed("\n\r\n  \t\n0,0,0,1\n\n");
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{1});
    QCOMPARE(decoder.diagnostics().emptyLines, std::uint64_t{4});
    QCOMPARE(decoder.diagnostics().badLines, std::uint64_t{0});
}

void TestLineDecoder::equalTimesAreAccepted()
{
    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed("5,0,0,1\n5,0,0,1\n");
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{2});
    QCOMPARE(batch.samples[0].tS, batch.samples[1].tS);
}

void TestLineDecoder::startsMidLineDiscardsTheFirstPartialLine()
{
    // Opened in the middle of "1023,0.01,0.02,0.98": the tail must not become a sample at t_ms 23.
    LineDecoder::Settings settings;
    settings.startsMidLine = true;
    settings.sensor = 3;
    LineDecoder decoder(settings);
    const DecodedBatch batch = decoder.feed("23,0.01,0.02,0.98\n1031,0,0,1\n1039,0,0,1\n");
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{2});
    QVERIFY(std::abs(batch.samples[1].tS - 0.008) < kTol);
    QCOMPARE(batch.samples[0].sensor, std::uint8_t{3});
    QCOMPARE(decoder.diagnostics().bytesDiscarded, std::uint64_t{18});
}

void TestLineDecoder::restartTimeForgetsTheDeviceClock()
{
    LineDecoder decoder;
    DecodedBatch batch;
    decoder.feed(bytesOf("5000,0,0,1\n5010,0,0,1\n10,0"), batch);
    QCOMPARE(decoder.bufferedBytes(), std::size_t{4});
    // The device rebooted while unplugged; the session continues at 2.5 s.
    decoder.restartTime(2.5);
    QCOMPARE(decoder.bufferedBytes(), std::size_t{0});
    decoder.feed(bytesOf("10,0,0,1\n30,0,0,1\n"), batch);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{4});
    QVERIFY(std::abs(batch.samples[2].tS - 2.5) < kTol);
    QVERIFY(std::abs(batch.samples[3].tS - 2.52) < kTol);
    QCOMPARE(decoder.diagnostics().bytesDiscarded, std::uint64_t{4});
    QCOMPARE(decoder.streamOffset(), std::uint64_t{22 + 4 + 18});
}

void TestLineDecoder::sixAxisLinesCarryTheAngularRate()
{
    // 7 fields (no button) and 8 (with it), among accelerometer-only lines, CRLF and LF.
    const QByteArray stream = "1000,0.015625,-0.03125,1,0.5,-250,1e-3\r\n"
                              "1005,0,0,1, +12.25 ,-0.125,2000,1\n"
                              "1010,0,0,1,1\n";
    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed(stream);
    QVERIFY(batch.warnings.empty());
    QCOMPARE(batch.samples.size(), std::size_t{3});
    const dsp::Sample& seven = batch.samples[0];
    QVERIFY(seven.hasGyro);
    QVERIFY(seven.gyroDps == dsp::Vec3(0.5, -250.0, 0.001));
    QVERIFY(seven.accelG == dsp::Vec3(0.015625, -0.03125, 1.0));
    QVERIFY(!seven.button);
    QCOMPARE(seven.tS, 0.0);
    const dsp::Sample& eight = batch.samples[1];
    QVERIFY(eight.hasGyro);
    QVERIFY(eight.gyroDps == dsp::Vec3(12.25, -0.125, 2000.0));
    QVERIFY(eight.button);
    QVERIFY(std::abs(eight.tS - 0.005) < kTol);
    const dsp::Sample& four = batch.samples[2];
    QVERIFY(!four.hasGyro);
    QVERIFY(four.gyroDps == dsp::Vec3::Zero());
    QVERIFY(four.button);   // the fifth field of a 5-field line is the button, not gx
    QCOMPARE(decoder.diagnostics().linesOk, std::uint64_t{3});
    QCOMPARE(decoder.diagnostics().gyroLines, std::uint64_t{2});
}

void TestLineDecoder::rawGyroCountsAreScaled()
{
    // MPU-6050 at ±250 deg/s: 131 counts per deg/s; accelerometer at ±2 g: 16384 counts per g.
    LineDecoder::Settings settings;
    settings.units = LineDecoder::Units::Counts;
    settings.countsPerG = 16384.0;
    const LineDecoder defaults(settings);
    QCOMPARE(defaults.settings().gyroCountsPerDps, 131.0);
    LineDecoder decoder(settings);
    const DecodedBatch batch = decoder.feed(QByteArray("0,16384,-8192,0,131,-262,32767,1\n"));
    QCOMPARE(batch.samples.size(), std::size_t{1});
    const dsp::Sample& s = batch.samples[0];
    QVERIFY(std::abs(s.accelG.x() - 1.0) < kTol);
    QVERIFY(std::abs(s.accelG.y() + 0.5) < kTol);
    QVERIFY(std::abs(s.gyroDps.x() - 1.0) < kTol);
    QVERIFY(std::abs(s.gyroDps.y() + 2.0) < kTol);
    QVERIFY(std::abs(s.gyroDps.z() - 32767.0 / 131.0) < kTol);
}

void TestLineDecoder::wrongFieldCountNamesBothLineShapes()
{
    LineDecoder decoder;
    const DecodedBatch batch = decoder.feed(QByteArray("0,0,0,1\n10,0,0,1,0,7\n20,0,0,1,0,7,1\n"));
    QCOMPARE(batch.samples.size(), std::size_t{2});
    QCOMPARE(batch.warnings.size(), std::size_t{1});
    QCOMPARE(batch.warnings[0].toString(),
             QStringLiteral("byte 8 (line 2): 6 fields; expected t_ms,ax,ay,az[,button] or t_ms,ax,ay,az,gx,gy,gz[,button]"));
    QCOMPARE(decoder.diagnostics().badLines, std::uint64_t{1});
    const DecodedBatch gyroName = decoder.feed(QByteArray("30,0,0,1,0,0,abc,0\n"));
    QCOMPARE(gyroName.warnings.size(), std::size_t{1});
    QVERIFY2(gyroName.warnings[0].toString().endsWith(QStringLiteral("gz \"abc\" is not a number")),
             qPrintable(gyroName.warnings[0].toString()));
}

QTEST_APPLESS_MAIN(TestLineDecoder)
#include "tst_line_decoder.moc"
