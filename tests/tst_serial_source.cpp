// SerialSource against a pseudo-terminal: the ZSTAR3 stand-in stick (handshake, burst
// frames of simulated strokes, unplug/replug behind a symbolic link) and a hand-driven
// pseudo-terminal speaking the line protocol.

#include "acquisition/serial_source.h"
#include "acquisition_test_support.h"
#include "fake_zstar3_stick.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

using namespace accelnav;
using accelnav::acquisition::LinkHealth;
using accelnav::acquisition::SerialSource;
using accelnav::acquisition::SourceConfig;
using accelnav::testing::FakeZstar3Stick;

namespace {

/// What a source emitted, on the test's thread (the source runs there too).
struct SourceLog {
    std::vector<dsp::Sample> samples;
    std::vector<std::pair<LinkHealth::State, QString>> states;
    std::vector<std::pair<double, double>> gaps;
    QByteArray raw;

    void attach(acquisition::SampleSource& source)
    {
        QObject::connect(&source, &acquisition::SampleSource::samplesCaptured, &source,
                         [this](const std::vector<dsp::Sample>& s, acquisition::SteadyTime) { samples.insert(samples.end(), s.begin(), s.end()); });
        QObject::connect(&source, &acquisition::SampleSource::stateChanged, &source,
                         [this](LinkHealth::State state, const QString& message) { states.emplace_back(state, message); });
        QObject::connect(&source, &acquisition::SampleSource::gapDetected, &source,
                         [this](double from, double to) { gaps.emplace_back(from, to); });
        QObject::connect(&source, &acquisition::SampleSource::rawBytesReceived, &source,
                         [this](const QByteArray& bytes) { raw.append(bytes); });
    }
    [[nodiscard]] int count(LinkHealth::State state) const
    {
        int n = 0;
        for (const auto& [s, m] : states)
            n += s == state ? 1 : 0;
        return n;
    }
    [[nodiscard]] LinkHealth::State last() const { return states.empty() ? LinkHealth::State::Stopped : states.back().first; }
};

[[nodiscard]] SerialSource::Settings zstar3Settings(const std::string& path)
{
    SourceConfig config;
    config.kind = SourceConfig::Kind::Serial;
    config.portName = QString::fromStdString(path);
    config.reconnectIntervalMs = 200;
    SerialSource::Settings s = SerialSource::settingsFrom(config);
    s.session.replyTimeoutMs = 150;
    return s;
}

/// A bare pseudo-terminal with a link to its slave, written by the test (line protocol).
struct LinePty {
    int master = -1;
    int slave = -1;
    bool open(const std::string& link)
    {
        char name[128] = {};
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
            return false;
        termios raw{};
        ::tcgetattr(slave, &raw);
        ::cfmakeraw(&raw);
        ::tcsetattr(slave, TCSANOW, &raw);
        ::unlink(link.c_str());
        return ::symlink(name, link.c_str()) == 0;
    }
    void write(const std::string& text) const { QCOMPARE_GE(::write(master, text.data(), text.size()), 0); }
    ~LinePty()
    {
        if (master >= 0)
            ::close(master);
        if (slave >= 0)
            ::close(slave);
    }
};

} // namespace

class TestSerialSource final : public QObject {
    Q_OBJECT

private slots:
    void handshakeStartsBurstModeWithTheMaskAndStopSendsBurstOff()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY2(fake.plug(), fake.error().c_str());

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= 40, 10000);
        QCOMPARE(source.baud(), SerialSource::kZstar3DefaultBaud);
        QCOMPARE(log.count(LinkHealth::State::Connecting), 1);
        QCOMPARE(log.count(LinkHealth::State::Connected), 1);

        // docs/protocols.md §3: 'x' (a burst left running), 'r' (16-bit mode), 'X' + mask 0x0001 high byte first.
        const std::string expectedStart = std::string("xrX") + '\x00' + '\x01';
        QCOMPARE(fake.bytesFromHost().substr(0, 5), expectedStart);
        QCOMPARE(fake.burstStarts(), 1);
        QVERIFY(fake.isBursting());

        source.stop();
        QCOMPARE(fake.bytesFromHost().back(), 'x');
        QCOMPARE(fake.burstStops(), 1);
        QVERIFY(!fake.isBursting());
        QVERIFY(source.sessionDiagnostics().stopConfirmed);
        QVERIFY(!fake.sawBootLoaderByte());
        QVERIFY(fake.bytesFromHost().find('Z') == std::string::npos);
    }

    void decodedSamplesEqualTheSentOnesThroughGarbage_data()
    {
        QTest::addColumn<double>("garbageFraction");
        QTest::newRow("clean stream") << 0.0;
        QTest::newRow("10 % garbage between frames") << 0.10;
    }

    void decodedSamplesEqualTheSentOnesThroughGarbage()
    {
        QFETCH(double, garbageFraction);
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(1);
        stick.speedFactor = 0.0;   // as fast as the port is read
        stick.garbageFraction = garbageFraction;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(fake.streamEnded(), 20000);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        QTRY_COMPARE_WITH_TIMEOUT(log.samples.size(), sent.size(), 10000);
        source.stop();

        // Every intact frame is decoded: the same samples, in g exactly (16-bit fields hold the
        // simulator's 1/64 g steps exactly) and in time within the 4 µs counter step.
        QVERIFY(sent.size() > 200);
        for (std::size_t i = 0; i < sent.size(); ++i) {
            QVERIFY2(std::abs(log.samples[i].tS - sent[i].tS) <= 4e-6, qPrintable(QString::number(i)));
            QCOMPARE(log.samples[i].accelG, sent[i].accelG);
            QCOMPARE(log.samples[i].button, sent[i].button);
        }
        QCOMPARE(source.counters().badFrames, quint64{0});
        QCOMPARE(source.counters().droppedSamples, quint64{0});
        QCOMPARE(source.zstar3Diagnostics().bytesDiscarded, quint64{fake.garbageBytesSent()});
        if (garbageFraction > 0.0) {
            const double share = static_cast<double>(fake.garbageBytesSent()) / static_cast<double>(source.counters().bytesReceived);
            QVERIFY2(share > 0.07 && share < 0.13, qPrintable(QString::number(share)));
        }
        // The raw stream is what the decoder was fed: the handshake replies are not in it.
        QVERIFY(log.raw.startsWith('[') || garbageFraction > 0.0);
        QVERIFY(!log.raw.contains("xz") && !log.raw.startsWith('X'));
    }

    void theFirstFrameAfterTheHandshakeIsKeptAtConnectAndReconnect_data()
    {
        QTest::addColumn<bool>("ackHasMask");
        QTest::newRow("ack 'x' + mask") << true;
        QTest::newRow("bare 'x' ack") << false;
    }

    void theFirstFrameAfterTheHandshakeIsKeptAtConnectAndReconnect()
    {
        QFETCH(bool, ackHasMask);
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        stick.burstAckHasMask = ackHasMask;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        QVERIFY(fake.plug());

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        // Connect, then stop (burst off: everything sent is read): not one frame missing.
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= 40, 10000);
        source.stop();
        QCOMPARE(log.samples.size(), fake.sentSampleCount());
        QCOMPARE(source.counters().badFrames, quint64{0});

        // Connect again, as the console's Connect does, then lose the link and get it back.
        const std::size_t firstRun = log.samples.size();
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= firstRun + 40, 10000);
        fake.unplug();
        QTRY_VERIFY_WITH_TIMEOUT(log.last() == LinkHealth::State::Disconnected, 5000);
        const std::size_t decodedBefore = log.samples.size();
        // Frames still in the pseudo-terminal when it closed are lost with it; from the replug on
        // (no burst before the handshake) every frame must arrive.
        QVERIFY(fake.plug());
        const std::size_t sentAtReplug = fake.sentSampleCount();
        QTRY_VERIFY_WITH_TIMEOUT(log.count(LinkHealth::State::Connected) == 3, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= decodedBefore + 40, 10000);
        source.stop();

        QCOMPARE(log.samples.size() - decodedBefore, fake.sentSampleCount() - sentAtReplug);
        const std::vector<dsp::Sample> sent = fake.sentSamples();
        QCOMPARE(log.samples[decodedBefore].accelG, sent[sentAtReplug].accelG);
        QCOMPARE(source.counters().badFrames, quint64{0});
        QCOMPARE(source.counters().reconnects, 1);
    }

    void unplugReportsDisconnectedAndReplugResumesOnTheSameLink()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "zstar3"), stick);
        // Another stick on another path: a reconnect must never pick it up.
        FakeZstar3Stick other(testing::linkPathIn(dir, "other"), stick);
        QVERIFY(fake.plug());
        QVERIFY(other.plug());

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= 40, 10000);

        fake.unplug();
        QTRY_VERIFY_WITH_TIMEOUT(log.last() == LinkHealth::State::Disconnected, 5000);
        QVERIFY2(log.states.back().second.contains(QString::fromStdString(fake.linkPath())),
                 qPrintable(log.states.back().second));
        QVERIFY(log.states.back().second.contains(QStringLiteral("link lost")));
        const std::size_t before = log.samples.size();
        const double lastBeforeS = log.samples.back().tS;

        QVERIFY(fake.plug());
        QTRY_VERIFY_WITH_TIMEOUT(log.count(LinkHealth::State::Connected) == 2, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= before + 40, 10000);
        source.stop();

        QCOMPARE(source.counters().reconnects, 1);
        QCOMPARE(fake.burstStarts(), 2);   // the handshake ran again
        QCOMPARE(log.gaps.size(), std::size_t{1});
        QCOMPARE(log.gaps.front().first, lastBeforeS);
        QCOMPARE(log.gaps.front().second, log.samples[before].tS);
        QVERIFY(log.gaps.front().second > log.gaps.front().first);
        for (std::size_t i = 1; i < log.samples.size(); ++i)
            QVERIFY(log.samples[i].tS > log.samples[i - 1].tS);
        QVERIFY(other.bytesFromHost().empty());
    }

    void aPathThatDoesNotExistYetIsRetriedUntilItAppears()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        stick.speedFactor = 4.0;
        FakeZstar3Stick fake(testing::linkPathIn(dir, "late"), stick);

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        source.start();
        ACCELNAV_COMPARE_STATE(log.last(), LinkHealth::State::Disconnected);
        QVERIFY(log.states.back().second.contains(QString::fromStdString(fake.linkPath())));
        QVERIFY(log.states.back().second.contains(QStringLiteral("cannot open")));
        QTest::qWait(500);
        QCOMPARE(log.count(LinkHealth::State::Disconnected), 1);   // reported once, not once per retry

        QVERIFY(fake.plug());
        QTRY_VERIFY_WITH_TIMEOUT(log.samples.size() >= 8, 10000);
        QCOMPARE(source.counters().reconnects, 0);
        source.stop();
    }

    void aStickThatNeverAnswersFailsTheHandshake()
    {
        QTemporaryDir dir;
        FakeZstar3Stick::Settings stick;
        stick.simulator = testing::shortSimulation(0);
        FakeZstar3Stick fake(testing::linkPathIn(dir, "mute"), stick);
        QVERIFY(fake.plug());
        fake.setStalled(true);

        SerialSource source(zstar3Settings(fake.linkPath()));
        SourceLog log;
        log.attach(source);
        source.start();
        QTRY_VERIFY_WITH_TIMEOUT(log.last() == LinkHealth::State::Disconnected, 10000);
        QVERIFY2(log.states.back().second.contains(QStringLiteral("no 'z' reply")), qPrintable(log.states.back().second));
        // 'x' (not answered, fine), then 'r' three times (150 ms each).
        QTRY_VERIFY_WITH_TIMEOUT(fake.bytesFromHost().substr(0, 4) == "xrrr", 5000);
        source.stop();
        QCOMPARE(log.count(LinkHealth::State::Connected), 0);
    }

    void lineProtocolSamplesArriveThroughThePort()
    {
        QTemporaryDir dir;
        const std::string link = testing::linkPathIn(dir, "line");
        LinePty pty;
        QVERIFY(pty.open(link));

        SourceConfig config;
        config.kind = SourceConfig::Kind::Serial;
        config.protocol = SourceConfig::Protocol::Line;
        config.portName = QString::fromStdString(link);
        SerialSource source(SerialSource::settingsFrom(config));
        SourceLog log;
        log.attach(source);
        source.start();
        QCOMPARE(source.baud(), SerialSource::kLineDefaultBaud);
        ACCELNAV_COMPARE_STATE(log.last(), LinkHealth::State::Connected);

        // The first line may be cut (the port opened mid-stream), so it is skipped; then 4 good
        // lines, 1 malformed, and a line whose time jumps by 3 periods (2 samples dropped).
        pty.write("5,0.1,0.2,0.9,0\n");
        pty.write("1000,0.015625,-0.03125,1.0,0\n1008.333,0.0,0.0,1.0,1\n10");
        pty.write("16.667,0.5,-0.5,0.75,1\nnot,a,line\n1025,0,0,1\n1050,0,0,1,0\n");
        QTRY_COMPARE_WITH_TIMEOUT(log.samples.size(), std::size_t{5}, 5000);
        source.stop();

        QCOMPARE(log.samples[0].tS, 0.0);
        QCOMPARE(log.samples[0].accelG, dsp::Vec3(0.015625, -0.03125, 1.0));
        QVERIFY(std::abs(log.samples[1].tS - 0.008333) < 1e-9);
        QVERIFY(log.samples[1].button);
        QCOMPARE(log.samples[2].accelG, dsp::Vec3(0.5, -0.5, 0.75));
        QVERIFY(std::abs(log.samples[4].tS - 0.050) < 1e-12);
        QCOMPARE(source.counters().badFrames, quint64{1});
        QCOMPARE(source.counters().droppedSamples, quint64{2});   // 25 → 50 ms at 120 Hz: 3 periods
    }
};

QTEST_GUILESS_MAIN(TestSerialSource)
#include "tst_serial_source.moc"
