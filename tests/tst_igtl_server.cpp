// IgtlServer (docs/protocols.md §9) against clients that unpack with libOpenIGTLink: STATUS on connect,
// TRANSFORM values and rate, STRING JSON, version-2 and unknown messages skipped without
// losing framing, several clients, a client that vanishes or stalls, loopback by default,
// the port reusable at once, and errors that name the address.

#include "dsp/rotation.h"
#include "igtl/igtl_server.h"
#include "igtl/transform_pacer.h"
#include "igtl_test_client.h"

#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QNetworkInterface>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTest>
#include <QTimer>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <memory>

using namespace accelnav;
using accelnav::testing::IgtlTestClient;

namespace {

[[nodiscard]] acquisition::TipPose poseAt(const dsp::Vec3& positionM, double rollRad, double pitchRad)
{
    acquisition::TipPose pose;
    pose.positionM = positionM;
    pose.tilt = dsp::Tilt{rollRad, pitchRad};
    pose.capturedAt = acquisition::SteadyClock::now();
    return pose;
}

/// Largest difference between a received matrix and the expected rotation and translation (mm).
[[nodiscard]] double matrixError(const testing::ReceivedTransform& t, const dsp::Mat3& rotation, const dsp::Vec3& mm,
                                 double& translationErrorMm)
{
    double rotationError = 0.0;
    translationErrorMm = 0.0;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            rotationError = std::max(rotationError, std::abs(static_cast<double>(t.matrix[r][c]) - rotation(r, c)));
        translationErrorMm = std::max(translationErrorMm, std::abs(static_cast<double>(t.matrix[r][3]) - mm[r]));
    }
    return rotationError;
}

/// A server on a free loopback port, acquiring.
[[nodiscard]] std::unique_ptr<openigtlink::IgtlServer> startedServer(openigtlink::IgtlServer::Settings settings = {})
{
    settings.port = 0;
    auto server = std::make_unique<openigtlink::IgtlServer>(settings);
    if (!server->start())
        qFatal("%s", qPrintable(server->errorString()));
    server->setAcquiring(true);
    return server;
}

[[nodiscard]] dsp::StrokeResult strokeOf(double distanceCm, std::size_t warningBytes = 0)
{
    dsp::StrokeResult stroke;
    stroke.index = 4;
    stroke.startS = 1.0;
    stroke.endS = 1.6;
    stroke.displacementM = dsp::Vec3(0.0, distanceCm / 100.0, 0.0);
    stroke.uncertaintyCm = 0.2;
    // Each "moved-during-rest", entry of the JSON's warnings is 20 bytes.
    for (std::size_t bytes = 0; bytes < warningBytes; bytes += 20)
        stroke.warnings.push_back({dsp::FindingCode::MovedDuringRest, {}, {}});
    return stroke;
}

/// A plain POSIX client that connects and never reads (a stalled navigation display).
class StalledClient final {
public:
    explicit StalledClient(quint16 port)
    {
        m_fd = ::socket(AF_INET, SOCK_STREAM, 0);
        int small = 4096;
        ::setsockopt(m_fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(port);
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        m_connected = ::connect(m_fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
    }
    ~StalledClient()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    StalledClient(const StalledClient&) = delete;
    StalledClient& operator=(const StalledClient&) = delete;
    [[nodiscard]] bool connected() const { return m_connected; }

private:
    int m_fd = -1;
    bool m_connected = false;
};

/// An IPv4 address of this machine that is not loopback, or a null address.
[[nodiscard]] QHostAddress nonLoopbackAddress()
{
    for (const QHostAddress& a : QNetworkInterface::allAddresses())
        if (a.protocol() == QAbstractSocket::IPv4Protocol && !a.isLoopback())
            return a;
    return {};
}

} // namespace

class TestIgtlServer final : public QObject {
    Q_OBJECT

private slots:
    void pacerSendsDataAsItComesButNeverFasterThanTheRate()
    {
        using std::chrono::milliseconds;
        using std::chrono::nanoseconds;
        // Times on the pacer's clock, counted from its epoch.
        const auto ms = [](std::int64_t count) { return openigtlink::TransformPacer::Time{} + milliseconds(count); };
        const auto ns = [](std::int64_t count) { return openigtlink::TransformPacer::Time{} + nanoseconds(count); };
        openigtlink::TransformPacer pacer(40.0);   // 25 ms per message
        QCOMPARE(pacer.period(), nanoseconds(milliseconds(25)));
        pacer.reset(ms(0));
        // Data at the rate, with jitter: every update goes out when it comes.
        for (std::int64_t t : {0LL, 24LL, 51LL, 74LL, 100LL, 124LL, 150LL})
            QVERIFY2(pacer.poseUpdated(ms(t)), qPrintable(QString::number(t)));
        // Data far faster: the credit (two messages) runs out, then one per period.
        int sent = 0;
        for (std::int64_t t = 151; t < 400; ++t) {
            if (pacer.poseUpdated(ms(t)))
                ++sent;
            if (ms(t) >= pacer.nextWake() && pacer.wake(ms(t)))
                ++sent;
        }
        // 249 ms at 40 Hz: about 10, plus what was left of the credit.
        QVERIFY2(sent >= 9 && sent <= 12, qPrintable(QString::number(sent)));
        // A waiting pose is due when a whole message of credit is back, not later.
        openigtlink::TransformPacer burst(40.0);
        burst.reset(ms(0));
        QVERIFY(burst.poseUpdated(ms(0)));
        QVERIFY(burst.poseUpdated(ms(1)));
        QVERIFY(!burst.poseUpdated(ms(2)));   // credit 0.08 of a message
        // 0.92 of a period at 1.05 times the rate: 21.8 ms later.
        const openigtlink::TransformPacer::Time due = burst.nextWake();
        QVERIFY2(due > ms(23) && due <= ms(24), qPrintable(QString::number(due.time_since_epoch().count())));
        QVERIFY(!burst.wake(due - milliseconds(1)));
        QVERIFY(burst.wake(due));
        // Data stops: after a period and a quarter the latest pose is repeated, then once a period.
        openigtlink::TransformPacer quiet(40.0);
        quiet.reset(ms(0));
        QVERIFY(quiet.poseUpdated(ms(0)));
        QVERIFY(quiet.nextWake() == ns(31'250'000));
        QVERIFY(!quiet.wake(ms(31)));
        QVERIFY(quiet.wake(ns(31'250'000)));
        QVERIFY(quiet.nextWake() == ns(56'250'000));
        QVERIFY(quiet.wake(ns(56'250'000)));
        // A frame a little late is not a stall: data at the rate with ±3 ms of jitter never triggers a repeat.
        openigtlink::TransformPacer steady(40.0);
        steady.reset(ms(0));
        int repeats = 0;
        for (std::int64_t k = 0; k < 200; ++k) {
            const openigtlink::TransformPacer::Time frame = ms(k * 25 + (k % 2 == 0 ? 3 : -3) + 5);
            while (steady.nextWake() <= frame)
                repeats += steady.wake(steady.nextWake()) ? 1 : 0;
            QVERIFY2(steady.poseUpdated(frame), qPrintable(QString::number(k)));
        }
        QCOMPARE(repeats, 0);
        // A stroke's end goes out of band: extra, it supersedes a waiting pose and takes no
        // credit, so frames at the rate after it still go out as they come.
        openigtlink::TransformPacer ends(40.0);
        ends.reset(ms(0));
        QVERIFY(ends.poseUpdated(ms(0)));
        QVERIFY(ends.poseUpdated(ms(1)));
        QVERIFY(!ends.poseUpdated(ms(2)));
        ends.sentOutOfBand(ms(3));
        QVERIFY(ends.nextWake() >= ms(28));   // nothing waits any more
        for (std::int64_t k = 1; k <= 20; ++k)
            QVERIFY2(ends.poseUpdated(ms(3 + 25 * k)), qPrintable(QString::number(k)));
    }

    void clientGetsStatusThenTransformsWithThePoseInMillimetres()
    {
        auto server = startedServer();
        QSignalSpy counts(server.get(), &openigtlink::IgtlServer::clientCountChanged);
        IgtlTestClient client;
        client.connectTo(server->serverPort());
        QVERIFY(client.waitConnected());
        QTRY_COMPARE_WITH_TIMEOUT(server->clientCount(), 1, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(!client.statuses.empty(), 10000);
        QCOMPARE(client.statuses.front().messageIndex, std::size_t{0});   // the first thing a client gets
        QCOMPARE(client.statuses.front().code, 1);
        QVERIFY(!counts.isEmpty());

        // A client joining while acquiring gets the current pose at once, after the STATUS.
        QTRY_VERIFY_WITH_TIMEOUT(!client.transforms.empty(), 10000);
        QCOMPARE(client.transforms.front().messageIndex, std::size_t{1});
        const std::size_t before = client.transforms.size();
        const dsp::Vec3 positionM(0.0123, -0.0456, 0.00789);
        server->setPose(poseAt(positionM, 0.1, -0.2));
        QTRY_VERIFY_WITH_TIMEOUT(client.transforms.size() > before, 10000);
        const testing::ReceivedTransform& t = client.transforms.back();
        QCOMPARE(t.deviceName, std::string(openigtlink::kTransformName));
        double translationErrorMm = 0.0;
        const double rotationError = matrixError(t, dsp::bodyToNav(dsp::Tilt{0.1, -0.2}), positionM * 1000.0, translationErrorMm);
        // float32 on the wire: 1e-6 relative.
        QVERIFY2(rotationError < 1e-6, qPrintable(QString::number(rotationError)));
        QVERIFY2(translationErrorMm < 1e-5, qPrintable(QString::number(translationErrorMm)));
        QCOMPARE(t.matrix[3][3], 1.0F);
        QCOMPARE(client.crcFailures, std::size_t{0});
        // The time stamp is the wall time of the pose's sample, within the time this took.
        const openigtlink::WallTime stamped{std::chrono::duration_cast<std::chrono::system_clock::duration>(
            std::chrono::nanoseconds(t.timestampNs))};
        const openigtlink::WallTime nowWall = openigtlink::wallTimeOf(acquisition::SteadyClock::now());
        QVERIFY(std::chrono::abs(nowWall - stamped) < std::chrono::seconds(10));
    }

    void transformsFlowAtTheConfiguredRateWhileAcquiring()
    {
        openigtlink::IgtlServer::Settings settings;
        settings.rateHz = 40.0;
        auto server = startedServer(settings);
        IgtlTestClient client;
        client.connectTo(server->serverPort());
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(!client.statuses.empty(), 10000);
        // Poses at 120 Hz (faster than the rate) for 2 s.
        QTimer feeder;
        feeder.setTimerType(Qt::PreciseTimer);
        int fed = 0;
        connect(&feeder, &QTimer::timeout, this, [&] { server->setPose(poseAt(dsp::Vec3(0.001 * ++fed, 0, 0), 0, 0)); });
        feeder.start(8);
        const std::size_t before = client.transforms.size();
        QElapsedTimer clock;
        clock.start();
        QTest::qWait(2000);
        const double seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
        const double rateHz = static_cast<double>(client.transforms.size() - before) / seconds;
        feeder.stop();
        qInfo("TRANSFORM rate %.1f Hz for 40 Hz, %d poses fed", rateHz, fed);
        // Never faster than configured (one per slot, ±1 slot at the window edges); a loaded machine may run slower.
        QVERIFY2(rateHz <= 40.0 * 1.1 + 1.0 / seconds, qPrintable(QString::number(rateHz)));
        QVERIFY2(rateHz >= 40.0 * 0.6, qPrintable(QString::number(rateHz)));

        // No data at all: the pose is repeated at the rate.
        const std::size_t idleBefore = client.transforms.size();
        QTest::qWait(1000);
        const std::size_t idle = client.transforms.size() - idleBefore;
        QVERIFY2(idle >= 24 && idle <= 45, qPrintable(QString::number(idle)));

        // Not acquiring: nothing.
        server->setAcquiring(false);
        QTest::qWait(100);
        const std::size_t stoppedAt = client.transforms.size();
        QTest::qWait(500);
        QCOMPARE(client.transforms.size(), stoppedAt);
    }

    void strokeEndSendsTheCompensatedTransformThenTheStrokeJson()
    {
        auto server = startedServer();
        IgtlTestClient client;
        client.connectTo(server->serverPort());
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(!client.statuses.empty(), 10000);

        dsp::PositionTracker tracker;
        tracker.add(strokeOf(2.0));
        const dsp::StrokeResult stroke = strokeOf(3.0);
        const dsp::ChainedStroke chained = tracker.add(stroke);
        acquisition::TipPose end = poseAt(chained.positionM, 0.05, 0.02);
        server->publishStroke(stroke, chained, end);
        QTRY_COMPARE_WITH_TIMEOUT(client.strings.size(), std::size_t{1}, 10000);
        const testing::ReceivedString& s = client.strings.front();
        QCOMPARE(s.deviceName, std::string(openigtlink::kStrokeResultName));
        QCOMPARE(s.encoding, 106);
        QJsonParseError error{};
        const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(s.text), &error).object();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(o.value(QStringLiteral("index")).toInt(), 4);
        QCOMPARE(o.value(QStringLiteral("distance_cm")).toDouble(), 3.0);
        QCOMPARE(o.value(QStringLiteral("stroke_number")).toInt(), 2);
        const QJsonArray position = o.value(QStringLiteral("position_cm")).toArray();
        QCOMPARE(position.size(), 3);
        QCOMPARE(position[1].toDouble(), 5.0);
        // The message just before the STRING is the compensated end position.
        QVERIFY(!client.transforms.empty());
        const testing::ReceivedTransform& t = client.transforms.back();
        QCOMPARE(t.messageIndex + 1, s.messageIndex);
        double translationErrorMm = 0.0;
        static_cast<void>(matrixError(t, dsp::bodyToNav(end.tilt), chained.positionM * 1000.0, translationErrorMm));
        QVERIFY2(translationErrorMm < 1e-4, qPrintable(QString::number(translationErrorMm)));
        QVERIFY(std::abs(static_cast<double>(t.matrix[1][3]) - position[1].toDouble() * 10.0) < 0.01);
    }

    void versionTwoHeadersAndUnknownTypesAreSkippedWithoutLosingFraming()
    {
        auto server = startedServer();
        QStringList log;
        connect(server.get(), &openigtlink::IgtlServer::logMessage, this, [&log](const QString& line) { log << line; });
        IgtlTestClient client;
        client.connectTo(server->serverPort());
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(!client.statuses.empty(), 10000);

        // Slicer's v2 STATUS, an unknown type with a body holding a whole fake header, an
        // empty-bodied GET_STATUS, all in one stream cut at awkward places.
        const QByteArray fakeInside = testing::rawIgtlMessage(1, "TRANSFORM", "Fake", QByteArray(48, '\x7f'));
        const QByteArray stream = testing::slicerLikeV2Status()
            + testing::rawIgtlMessage(1, "PLUS_REQUEST", "Plus", fakeInside + QByteArray(1000, '['))
            + testing::rawIgtlMessage(1, "GET_STATUS", "", {});
        for (qsizetype at = 0; at < stream.size(); at += 37) {
            client.send(stream.mid(at, 37));
            QTest::qWait(1);
        }
        QTRY_COMPARE_WITH_TIMEOUT(server->diagnostics().messagesSkipped, quint64{3}, 10000);
        QTRY_COMPARE_WITH_TIMEOUT(client.statuses.size(), std::size_t{2}, 10000);   // GET_STATUS answered
        QCOMPARE(server->clientCount(), 1);
        QVERIFY(client.isConnected());
        QVERIFY2(log.filter(QStringLiteral("header version 2")).size() == 1, qPrintable(log.join('\n')));
        QVERIFY(log.filter(QStringLiteral("PLUS_REQUEST")).size() == 1);

        // Framing held: the next pose arrives exact.
        const dsp::Vec3 positionM(0.1, 0.2, 0.3);
        const std::size_t before = client.transforms.size();
        server->setPose(poseAt(positionM, 0.0, 0.0));
        QTRY_VERIFY_WITH_TIMEOUT(client.transforms.size() > before, 10000);
        double translationErrorMm = 0.0;
        static_cast<void>(matrixError(client.transforms.back(), dsp::Mat3::Identity(), positionM * 1000.0, translationErrorMm));
        QVERIFY2(translationErrorMm < 1e-4, qPrintable(QString::number(translationErrorMm)));
        QCOMPARE(client.crcFailures, std::size_t{0});
    }

    void twoClientsBothReceiveAndOneLeavingChangesNothingForTheOther()
    {
        auto server = startedServer();
        IgtlTestClient first;
        IgtlTestClient second;
        first.connectTo(server->serverPort());
        second.connectTo(server->serverPort());
        QVERIFY(first.waitConnected());
        QVERIFY(second.waitConnected());
        QTRY_COMPARE_WITH_TIMEOUT(server->clientCount(), 2, 10000);
        QTimer feeder;
        int fed = 0;
        connect(&feeder, &QTimer::timeout, this, [&] { server->setPose(poseAt(dsp::Vec3(0.001 * ++fed, 0, 0), 0, 0)); });
        feeder.start(10);
        QTRY_VERIFY_WITH_TIMEOUT(first.transforms.size() >= 10 && second.transforms.size() >= 10, 10000);

        // The first vanishes mid-stream (a reset, as from a killed process).
        first.abort();
        QTRY_COMPARE_WITH_TIMEOUT(server->clientCount(), 1, 10000);
        const std::size_t before = second.transforms.size();
        QTest::qWait(500);
        feeder.stop();
        QVERIFY2(second.transforms.size() >= before + 8, qPrintable(QString::number(second.transforms.size() - before)));
        QCOMPARE(second.crcFailures, std::size_t{0});
        // Its poses went on increasing: every one it got was the newest at the time.
        for (std::size_t i = 1; i < second.transforms.size(); ++i)
            QVERIFY(second.transforms[i].matrix[0][3] >= second.transforms[i - 1].matrix[0][3]);
    }

    void aStalledClientIsDroppedWithALogLineAndTheOthersGoOn()
    {
        openigtlink::IgtlServer::Settings settings;
        settings.maxQueuedBytes = 64 * 1024;
        auto server = startedServer(settings);
        QStringList log;
        connect(server.get(), &openigtlink::IgtlServer::logMessage, this, [&log](const QString& line) { log << line; });
        StalledClient stalled(server->serverPort());
        QVERIFY(stalled.connected());
        IgtlTestClient reader;
        reader.connectTo(server->serverPort());
        QVERIFY(reader.waitConnected());
        QTRY_COMPARE_WITH_TIMEOUT(server->clientCount(), 2, 10000);

        // 40 KB strings until the stalled client's queue is full; the kernel buffers go first.
        dsp::PositionTracker tracker;
        QElapsedTimer clock;
        clock.start();
        int published = 0;
        while (server->diagnostics().clientsDropped == 0 && clock.elapsed() < 20000) {
            const dsp::StrokeResult stroke = strokeOf(1.0, 40000);
            server->publishStroke(stroke, tracker.add(stroke), poseAt(tracker.positionM(), 0, 0));
            ++published;
            QTest::qWait(1);   // the reader keeps up
        }
        QCOMPARE(server->diagnostics().clientsDropped, quint64{1});
        QTRY_COMPARE_WITH_TIMEOUT(server->clientCount(), 1, 10000);
        QVERIFY2(log.filter(QStringLiteral("dropped")).size() == 1, qPrintable(log.join('\n')));
        qInfo("stalled client dropped after %d strings of 40 KB in %lld ms", published, static_cast<long long>(clock.elapsed()));
        QTRY_COMPARE_WITH_TIMEOUT(reader.strings.size(), static_cast<std::size_t>(published), 20000);
        QVERIFY(reader.isConnected());
        QCOMPARE(reader.crcFailures, std::size_t{0});
    }

    void theDefaultBindIsLoopbackOnly()
    {
        openigtlink::IgtlServer::Settings defaults;
        QCOMPARE(defaults.address, QStringLiteral("127.0.0.1"));
        QCOMPARE(defaults.port, quint16{18944});
        const QHostAddress outside = nonLoopbackAddress();
        if (outside.isNull())
            QSKIP("this machine has no non-loopback IPv4 address to try");

        auto server = startedServer();
        QVERIFY(server->endpoint().startsWith(QStringLiteral("127.0.0.1:")));
        IgtlTestClient fromOutside;
        fromOutside.connectTo(server->serverPort(), outside);
        QVERIFY2(!fromOutside.waitConnected(3000), qPrintable(outside.toString()));

        // The same test passes the other way when every interface is asked for.
        openigtlink::IgtlServer::Settings everywhere;
        everywhere.address = QStringLiteral("0.0.0.0");
        QStringList log;
        everywhere.port = 0;
        openigtlink::IgtlServer open(everywhere);
        connect(&open, &openigtlink::IgtlServer::logMessage, this, [&log](const QString& line) { log << line; });
        QVERIFY(open.start());
        QVERIFY2(log.filter(QStringLiteral("reachable from other machines")).size() == 1, qPrintable(log.join('\n')));
        IgtlTestClient allowed;
        allowed.connectTo(open.serverPort(), outside);
        QVERIFY(allowed.waitConnected(5000));
    }

    void thePortCanBeTakenAgainAtOnceAfterAStop()
    {
        auto first = startedServer();
        const quint16 port = first->serverPort();
        IgtlTestClient client;
        client.connectTo(port);
        QVERIFY(client.waitConnected());
        QTRY_VERIFY_WITH_TIMEOUT(!client.statuses.empty(), 10000);
        first->stop();   // the server closes first: its side of the connection is in TIME_WAIT
        openigtlink::IgtlServer::Settings settings;
        settings.port = port;
        openigtlink::IgtlServer second(settings);
        QVERIFY2(second.start(), qPrintable(second.errorString()));
        QCOMPARE(second.serverPort(), port);
    }

    void listenErrorsNameTheAddressAndTheReason()
    {
        openigtlink::IgtlServer::Settings bad;
        bad.address = QStringLiteral("not-an-address");
        openigtlink::IgtlServer server(bad);
        QVERIFY(!server.start());
        QVERIFY2(server.errorString().contains(QStringLiteral("not-an-address:18944")), qPrintable(server.errorString()));
        QVERIFY(server.errorString().contains(QStringLiteral("not an IP address")));

        auto taken = startedServer();
        openigtlink::IgtlServer::Settings same;
        same.port = taken->serverPort();
        openigtlink::IgtlServer second(same);
        QVERIFY(!second.start());
        QVERIFY2(second.errorString().contains(QStringLiteral("127.0.0.1:%1").arg(same.port)), qPrintable(second.errorString()));
        QVERIFY(second.errorString().contains(QStringLiteral("in use"), Qt::CaseInsensitive));
    }
};

QTEST_GUILESS_MAIN(TestIgtlServer)
#include "tst_igtl_server.moc"
