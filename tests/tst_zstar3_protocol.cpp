// Tests of the ZSTAR3 command bytes and the session start/stop state machine (docs/protocols.md §2, §3;
// manual Tables 5-4, 5-7, 5-8). The session is driven with scripted stick replies and a
// fake millisecond clock; no port is involved. The boot-loader byte 'Z' must never leave
// the API, which is checked exhaustively for the commands and by a randomised session run.

#include "io/zstar3_decoder.h"
#include "io/zstar3_session.h"

#include <QTest>

#include <bit>
#include <random>

using namespace accelnav;
using namespace accelnav::io;
using State = Zstar3Session::State;

namespace {

[[nodiscard]] std::span<const char> bytesOf(const QByteArray& bytes)
{
    return {bytes.constData(), static_cast<std::size_t>(bytes.size())};
}

const QByteArray kManualFrame("[BBBCDCA0D0001400400000D6002C00410000D9002D003D0000E1002F003D000020]");

/// A session brought to Streaming through the full handshake; returns what the stick was sent.
QByteArray bringToStreaming(Zstar3Session& session)
{
    QByteArray sent = session.start(0).toDevice;
    sent += session.receive(bytesOf("X"), 10).toDevice;
    sent += session.receive(bytesOf("z"), 20).toDevice;
    sent += session.receive(bytesOf(QByteArray("x\x00\x01", 3)), 30).toDevice;
    return sent;
}

} // namespace

class TestZstar3Protocol final : public QObject {
    Q_OBJECT

private slots:
    void commandsHaveTheManualsBytes_data();
    void commandsHaveTheManualsBytes();
    void argumentsThatWouldBeZAreRefused();
    void noBurstMaskCanProduceZ();
    void sixteenBitHandshakeStartsBurst();
    void eightBitHandshakeUsesRAndN();
    void initialStopCanBeSkipped();
    void unansweredInitialStopIsNotAnError();
    void unansweredModeIsRetriedThenFails();
    void framesLeftFromAnEarlierBurstAreNotDecoded();
    void firstFrameCountsAsBurstAck();
    void aBareBurstAckDoesNotSwallowTheFirstFrame();
    void connectedMaskIsReadInTheConfiguredByteOrder_data();
    void connectedMaskIsReadInTheConfiguredByteOrder();
    void stopForwardsFramesUntilTheReply();
    void unansweredStopEndsStoppedUnconfirmed();
    void maskWithTheBootLoaderByteIsWidened();
    void randomisedSessionsNeverSendZ();
    void sessionOutputDecodesToTheManualSamples();
};

void TestZstar3Protocol::commandsHaveTheManualsBytes_data()
{
    using namespace zstar3;
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QByteArray>("expected");
    QTest::newRow("8-bit mode") << selectMode(Zstar3SampleWidth::Bits8) << QByteArray("R");
    QTest::newRow("16-bit mode") << selectMode(Zstar3SampleWidth::Bits16) << QByteArray("r");
    QTest::newRow("8-bit reply") << QByteArray(1, selectModeReply(Zstar3SampleWidth::Bits8)) << QByteArray("N");
    QTest::newRow("16-bit reply") << QByteArray(1, selectModeReply(Zstar3SampleWidth::Bits16)) << QByteArray("z");
    QTest::newRow("read sample") << readSample() << QByteArray("V");
    QTest::newRow("read extended sample") << readExtendedSample() << QByteArray("v");
    QTest::newRow("read g-range") << readGRange() << QByteArray("G");
    QTest::newRow("write g-range") << writeGRange(2).value_or(QByteArray()) << QByteArray("g\x02");
    QTest::newRow("read data rate") << readDataRate() << QByteArray("m");
    QTest::newRow("write data rate") << writeDataRate(3).value_or(QByteArray()) << QByteArray("M\x03");
    QTest::newRow("focus board 5") << focusSensor(5).value_or(QByteArray()) << QByteArray("N\x05");
    QTest::newRow("focus board 0") << focusSensor(0).value_or(QByteArray()) << QByteArray("N\x00", 2);
    QTest::newRow("read focus and mask") << readFocusAndMask() << QByteArray("n");
    QTest::newRow("signal strength") << readSignalStrength() << QByteArray("S");
    QTest::newRow("board info") << readBoardInfo() << QByteArray("W");
    QTest::newRow("burst on, high byte first")
        << startBurst(0x0103, MaskByteOrder::HighByteFirst).value_or(QByteArray()) << QByteArray("X\x01\x03");
    QTest::newRow("burst on, low byte first")
        << startBurst(0x0103, MaskByteOrder::LowByteFirst).value_or(QByteArray()) << QByteArray("X\x03\x01");
    QTest::newRow("burst off") << stopBurst() << QByteArray("x");
}

void TestZstar3Protocol::commandsHaveTheManualsBytes()
{
    QFETCH(QByteArray, bytes);
    QFETCH(QByteArray, expected);
    QCOMPARE(bytes, expected);
}

void TestZstar3Protocol::argumentsThatWouldBeZAreRefused()
{
    int refused = 0;
    for (int code = 0; code < 256; ++code) {
        const auto byte = static_cast<std::uint8_t>(code);
        for (const std::optional<QByteArray>& command : {zstar3::writeGRange(byte), zstar3::writeDataRate(byte),
                                                         zstar3::focusSensor(byte)}) {
            if (command)
                QVERIFY2(!zstar3::containsBootLoaderByte(*command), qPrintable(QString::number(code)));
            else
                ++refused;
        }
    }
    // 'Z' refused for g-range and data rate; focus accepts only boards 0–15.
    QCOMPARE(refused, 1 + 1 + 240);
    QVERIFY(!zstar3::writeGRange('Z').has_value());
    QVERIFY(!zstar3::writeDataRate('Z').has_value());
    QVERIFY(zstar3::containsBootLoaderByte("abZ"));
    QVERIFY(!zstar3::containsBootLoaderByte("rRxXz"));
}

void TestZstar3Protocol::noBurstMaskCanProduceZ()
{
    int widened = 0;
    for (std::uint32_t m = 0; m <= 0xFFFF; ++m) {
        const auto mask = static_cast<std::uint16_t>(m);
        const std::uint16_t safe = zstar3::bootLoaderSafeMask(mask);
        QVERIFY((safe & mask) == mask);                      // a superset of the requested boards
        QVERIFY(std::popcount(static_cast<unsigned>(safe ^ mask)) <= 2);  // at most one extra board per byte
        if (safe != mask)
            ++widened;
        for (auto order : {zstar3::MaskByteOrder::HighByteFirst, zstar3::MaskByteOrder::LowByteFirst}) {
            const std::optional<QByteArray> command = zstar3::startBurst(safe, order);
            QVERIFY(command.has_value());
            QVERIFY(!zstar3::containsBootLoaderByte(*command));
            // The raw mask is refused exactly when one of its bytes is 'Z'.
            const bool hasZByte = (mask >> 8) == 0x5A || (mask & 0xFF) == 0x5A;
            QCOMPARE(zstar3::startBurst(mask, order).has_value(), !hasZByte);
        }
    }
    // Masks with a 0x5A byte: 256 + 256 − 1 (0x5A5A counted once).
    QCOMPARE(widened, 511);
}

void TestZstar3Protocol::sixteenBitHandshakeStartsBurst()
{
    Zstar3Session::Settings settings;
    settings.sensorMask = 0x0003;
    Zstar3Session session(settings);
    QCOMPARE(session.state(), State::Idle);

    Zstar3Session::Output out = session.start(1000);
    QCOMPARE(out.toDevice, QByteArray("x"));  // stop a burst an earlier run may have left on
    QCOMPARE(session.state(), State::StoppingPrevious);
    QCOMPARE(session.nextDeadlineMs().value_or(-1), std::int64_t{1300});

    out = session.receive(bytesOf("X"), 1010);
    QCOMPARE(out.toDevice, QByteArray("r"));
    QCOMPARE(session.state(), State::AwaitingMode);
    QVERIFY(session.diagnostics().previousBurstStopped);

    out = session.receive(bytesOf("z"), 1020);
    QCOMPARE(out.toDevice, QByteArray("X\x00\x03", 3));
    QCOMPARE(session.state(), State::AwaitingBurstAck);

    // The ack 'x' + connected mask, split across reads, then the first frame in the same read.
    out = session.receive(bytesOf(QByteArray("x\x00", 2)), 1030);
    QVERIFY(out.toDevice.isEmpty());
    QCOMPARE(session.state(), State::AwaitingBurstAck);
    out = session.receive(bytesOf(QByteArray("\x07", 1) + kManualFrame.left(20)), 1031);
    QCOMPARE(session.state(), State::Streaming);
    QCOMPARE(session.diagnostics().connectedMask.value_or(0), std::uint16_t{0x0007});
    QCOMPARE(out.toDecoder, kManualFrame.left(20));
    QVERIFY(!session.nextDeadlineMs().has_value());

    out = session.receive(bytesOf(kManualFrame.mid(20)), 1040);
    QCOMPARE(out.toDecoder, kManualFrame.mid(20));
    QCOMPARE(session.diagnostics().commandsSent, 3);
    QCOMPARE(session.diagnostics().retries, 0);
    QCOMPARE(session.diagnostics().handshakeBytesIgnored, std::uint64_t{0});
}

void TestZstar3Protocol::eightBitHandshakeUsesRAndN()
{
    Zstar3Session::Settings settings;
    settings.width = Zstar3SampleWidth::Bits8;
    settings.stopBurstFirst = false;
    Zstar3Session session(settings);
    QCOMPARE(session.start(0).toDevice, QByteArray("R"));
    // 'z' is not the 8-bit reply.
    QVERIFY(session.receive(bytesOf("z"), 5).toDevice.isEmpty());
    QCOMPARE(session.state(), State::AwaitingMode);
    QCOMPARE(session.receive(bytesOf("N"), 6).toDevice, QByteArray("X\x00\x01", 3));
    QCOMPARE(session.diagnostics().handshakeBytesIgnored, std::uint64_t{1});
}

void TestZstar3Protocol::initialStopCanBeSkipped()
{
    Zstar3Session::Settings settings;
    settings.stopBurstFirst = false;
    Zstar3Session session(settings);
    QCOMPARE(session.start(0).toDevice, QByteArray("r"));
    QCOMPARE(session.state(), State::AwaitingMode);
}

void TestZstar3Protocol::unansweredInitialStopIsNotAnError()
{
    Zstar3Session session;
    QCOMPARE(session.start(0).toDevice, QByteArray("x"));
    QVERIFY(session.poll(299).toDevice.isEmpty());
    QCOMPARE(session.poll(300).toDevice, QByteArray("r"));
    QCOMPARE(session.state(), State::AwaitingMode);
    QVERIFY(!session.diagnostics().previousBurstStopped);
}

void TestZstar3Protocol::unansweredModeIsRetriedThenFails()
{
    Zstar3Session::Settings settings;
    settings.stopBurstFirst = false;
    settings.replyTimeoutMs = 200;
    settings.attempts = 3;
    Zstar3Session session(settings);
    QCOMPARE(session.start(0).toDevice, QByteArray("r"));
    QVERIFY(session.poll(199).toDevice.isEmpty());
    QCOMPARE(session.poll(200).toDevice, QByteArray("r"));
    // Bytes that are not the reply do not count as one, and timeouts are checked on receive too.
    QCOMPARE(session.receive(bytesOf("??"), 400).toDevice, QByteArray("r"));
    QCOMPARE(session.state(), State::AwaitingMode);
    QVERIFY(session.poll(600).toDevice.isEmpty());
    QCOMPARE(session.state(), State::Failed);
    QVERIFY2(session.failureReason().contains(QStringLiteral("no 'z' reply to 'r' after 3 attempts")),
             qPrintable(session.failureReason()));
    QCOMPARE(session.diagnostics().commandsSent, 3);
    QCOMPARE(session.diagnostics().retries, 2);
    // Closing after a failure still turns burst off, harmlessly.
    QCOMPARE(session.stop(700).toDevice, QByteArray("x"));
}

void TestZstar3Protocol::framesLeftFromAnEarlierBurstAreNotDecoded()
{
    Zstar3Session session;
    QCOMPARE(session.start(0).toDevice, QByteArray("x"));
    // The stick is still streaming (in an unknown mode) when the 'x' arrives.
    Zstar3Session::Output out = session.receive(bytesOf(kManualFrame + "X" + kManualFrame.left(10)), 5);
    QCOMPARE(out.toDevice, QByteArray("r"));
    QVERIFY(out.toDecoder.isEmpty());
    out = session.receive(bytesOf(kManualFrame.mid(10) + "z"), 10);
    QCOMPARE(out.toDevice, QByteArray("X\x00\x01", 3));
    QVERIFY(out.toDecoder.isEmpty());
    QCOMPARE(session.diagnostics().handshakeBytesIgnored, std::uint64_t(2 * kManualFrame.size()));
}

void TestZstar3Protocol::firstFrameCountsAsBurstAck()
{
    Zstar3Session other;
    (void)other.start(0);
    (void)other.receive(bytesOf("Xz"), 1);
    QCOMPARE(other.state(), State::AwaitingBurstAck);
    const Zstar3Session::Output out = other.receive(bytesOf("\r\n" + kManualFrame), 2);
    QCOMPARE(other.state(), State::Streaming);
    QCOMPARE(out.toDecoder, kManualFrame);
    QVERIFY(!other.diagnostics().connectedMask.has_value());

    Zstar3Session::Settings strict;
    strict.frameCountsAsBurstAck = false;
    Zstar3Session needsAck(strict);
    (void)needsAck.start(0);
    (void)needsAck.receive(bytesOf("Xz"), 1);
    QVERIFY(needsAck.receive(bytesOf(kManualFrame), 2).toDecoder.isEmpty());
    QCOMPARE(needsAck.state(), State::AwaitingBurstAck);
}

void TestZstar3Protocol::aBareBurstAckDoesNotSwallowTheFirstFrame()
{
    // A stick that answers 'X'+mask with 'x' alone and streams at once, in one read and split.
    for (const qsizetype split : {qsizetype(0), qsizetype(1), qsizetype(2)}) {
        Zstar3Session session;
        (void)session.start(0);
        (void)session.receive(bytesOf("Xz"), 1);
        QCOMPARE(session.state(), State::AwaitingBurstAck);
        const QByteArray stream = "x" + kManualFrame + kManualFrame;
        Zstar3Session::Output out = session.receive(bytesOf(stream.left(split == 0 ? stream.size() : split)), 2);
        if (split > 0)
            out.toDecoder += session.receive(bytesOf(stream.mid(split)), 3).toDecoder;
        QCOMPARE(session.state(), State::Streaming);
        QCOMPARE(out.toDecoder, kManualFrame + kManualFrame);
        QVERIFY(!session.diagnostics().connectedMask.has_value());
    }
}

void TestZstar3Protocol::connectedMaskIsReadInTheConfiguredByteOrder_data()
{
    QTest::addColumn<bool>("highFirst");
    QTest::addColumn<QByteArray>("sentCommand");
    QTest::addColumn<int>("connected");
    QTest::newRow("high byte first") << true << QByteArray("X\x80\x01", 3) << 0x1234;
    QTest::newRow("low byte first") << false << QByteArray("X\x01\x80", 3) << 0x3412;
}

void TestZstar3Protocol::connectedMaskIsReadInTheConfiguredByteOrder()
{
    QFETCH(bool, highFirst);
    QFETCH(QByteArray, sentCommand);
    QFETCH(int, connected);
    Zstar3Session::Settings settings;
    settings.sensorMask = 0x8001;
    settings.maskByteOrder = highFirst ? zstar3::MaskByteOrder::HighByteFirst : zstar3::MaskByteOrder::LowByteFirst;
    Zstar3Session session(settings);
    (void)session.start(0);
    (void)session.receive(bytesOf("X"), 1);
    QCOMPARE(session.receive(bytesOf("z"), 2).toDevice, sentCommand);
    (void)session.receive(bytesOf(QByteArray("x\x12\x34", 3)), 3);
    QCOMPARE(session.state(), State::Streaming);
    QCOMPARE(int(session.diagnostics().connectedMask.value_or(0)), connected);
}

void TestZstar3Protocol::stopForwardsFramesUntilTheReply()
{
    Zstar3Session session;
    bringToStreaming(session);
    QCOMPARE(session.state(), State::Streaming);
    QCOMPARE(session.stop(100).toDevice, QByteArray("x"));
    QCOMPARE(session.state(), State::Stopping);
    // Frames already on their way before the stick saw 'x' still belong to the recording.
    const Zstar3Session::Output out = session.receive(bytesOf(kManualFrame + "X" + kManualFrame), 110);
    QCOMPARE(out.toDecoder, kManualFrame);
    QCOMPARE(session.state(), State::Stopped);
    QVERIFY(session.diagnostics().stopConfirmed);
    QVERIFY(session.stop(120).toDevice.isEmpty());
}

void TestZstar3Protocol::unansweredStopEndsStoppedUnconfirmed()
{
    Zstar3Session::Settings settings;
    settings.attempts = 2;
    settings.replyTimeoutMs = 50;
    Zstar3Session session(settings);
    bringToStreaming(session);
    QCOMPARE(session.stop(100).toDevice, QByteArray("x"));
    QCOMPARE(session.poll(150).toDevice, QByteArray("x"));
    QVERIFY(session.poll(200).toDevice.isEmpty());
    QCOMPARE(session.state(), State::Stopped);
    QVERIFY(!session.diagnostics().stopConfirmed);
}

void TestZstar3Protocol::maskWithTheBootLoaderByteIsWidened()
{
    Zstar3Session::Settings settings;
    settings.sensorMask = 0x5A5A;  // boards 1, 3, 4, 6, 9, 11, 12, 14: both bytes are 'Z'
    Zstar3Session session(settings);
    QCOMPARE(session.burstMask(), std::uint16_t{0x5B5B});
    const QByteArray sent = bringToStreaming(session);
    QCOMPARE(sent, QByteArray("xrX\x5B\x5B", 5));
    QVERIFY(!zstar3::containsBootLoaderByte(sent));

    // The decoder, given the requested mask, drops the extra boards 0 and 8.
    Zstar3Decoder::Settings decoderSettings;
    decoderSettings.acceptedSensorMask = settings.sensorMask;
    Zstar3Decoder decoder(decoderSettings);
    const DecodedBatch batch = decoder.feed(kManualFrame);  // board 0
    QVERIFY(batch.samples.empty());
    QCOMPARE(decoder.diagnostics().framesOtherSensor, std::uint64_t{1});
}

void TestZstar3Protocol::randomisedSessionsNeverSendZ()
{
    // Random settings, random stick replies (the real ones included, and 'Z' itself), random
    // timing and stop calls: across all of it the bytes sent must hold no 'Z' and only
    // the letters x, r, R, X (the latter followed by its two mask bytes).
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> byte(0, 255);
    std::uniform_int_distribution<int> action(0, 9);
    const QByteArray replies("XzNx[]Z");
    std::uniform_int_distribution<int> replyIndex(0, static_cast<int>(replies.size()) - 1);
    std::uint64_t bytesSent = 0;
    for (int run = 0; run < 2000; ++run) {
        Zstar3Session::Settings settings;
        settings.width = run % 2 ? Zstar3SampleWidth::Bits8 : Zstar3SampleWidth::Bits16;
        settings.sensorMask = static_cast<std::uint16_t>((byte(rng) << 8) | byte(rng));
        if (run % 7 == 0)
            settings.sensorMask = 0x5A5A;
        settings.maskByteOrder = run % 3 ? zstar3::MaskByteOrder::HighByteFirst : zstar3::MaskByteOrder::LowByteFirst;
        settings.stopBurstFirst = run % 5 != 0;
        Zstar3Session session(settings);
        QByteArray sent = session.start(0).toDevice;
        std::int64_t now = 0;
        for (int step = 0; step < 40; ++step) {
            now += byte(rng) * 3;
            const int a = action(rng);
            if (a < 6) {
                QByteArray incoming;
                for (int i = 0; i < 1 + a; ++i)
                    incoming += a % 2 ? replies[replyIndex(rng)] : static_cast<char>(byte(rng));
                sent += session.receive(bytesOf(incoming), now).toDevice;
            } else if (a < 8) {
                sent += session.poll(now).toDevice;
            } else if (a == 8) {
                sent += session.stop(now).toDevice;
            } else {
                sent += session.start(now).toDevice;
            }
        }
        QVERIFY2(!zstar3::containsBootLoaderByte(sent), qPrintable(QString::number(run)));
        const QByteArray mask = zstar3::startBurst(session.burstMask(), settings.maskByteOrder).value_or(QByteArray()).mid(1);
        for (qsizetype i = 0; i < sent.size(); ++i) {
            if (sent[i] == 'X') {
                QCOMPARE(sent.mid(i + 1, 2), mask);
                i += 2;
            } else {
                QVERIFY2(sent[i] == 'x' || sent[i] == 'r' || sent[i] == 'R', qPrintable(QString::number(run)));
            }
        }
        bytesSent += static_cast<std::uint64_t>(sent.size());
    }
    QVERIFY(bytesSent > 10000);  // the runs did exercise the handshake
}

void TestZstar3Protocol::sessionOutputDecodesToTheManualSamples()
{
    Zstar3Session session;
    Zstar3Decoder decoder;
    DecodedBatch batch;
    (void)session.start(0);
    const QByteArray fromStick = QByteArray("X") + "z" + QByteArray("x\x00\x01", 3) + kManualFrame + kManualFrame;
    for (char c : fromStick) {  // one byte per read, the worst case
        const Zstar3Session::Output out = session.receive(std::span<const char>(&c, 1), 1);
        decoder.feed(bytesOf(out.toDecoder), batch);
    }
    QCOMPARE(batch.samples.size(), std::size_t{8});
    QVERIFY(std::abs(batch.samples[0].accelG.x() - (-0.75)) < 1e-12);
    QVERIFY(std::abs(batch.samples[2].accelG.z() - 0.953125) < 1e-12);
    QCOMPARE(decoder.diagnostics().bytesDiscarded, std::uint64_t{0});
}

QTEST_APPLESS_MAIN(TestZstar3Protocol)
#include "tst_zstar3_protocol.moc"
