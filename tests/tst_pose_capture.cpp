// The wizard's live pose recognition (ui/calibration/pose_capture.h): poses of a simulated
// recording are captured with the device's true mean reading, only after the hold time, in
// any order; moving, drifting, duplicate and tilted poses are refused with their reason.

#include "dsp/simulator.h"
#include "ui/calibration/pose_capture.h"
#include "console_test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace accelnav;
using accelnav::ui::PoseCapture;
using accelnav::ui::PoseCaptureSettings;
using accelnav::ui::PoseEvent;
using accelnav::ui::PoseRefusal;

namespace {

const dsp::Vec3 kX = dsp::Vec3::UnitX();
const dsp::Vec3 kY = dsp::Vec3::UnitY();
const dsp::Vec3 kZ = dsp::Vec3::UnitZ();

/// Feeds samples in blocks of four, as the worker's 30 Hz frames would bring them.
std::vector<PoseEvent> feed(PoseCapture& capture, const std::vector<dsp::Sample>& samples)
{
    std::vector<PoseEvent> events;
    for (std::size_t k = 0; k < samples.size(); k += 4) {
        const std::size_t n = std::min<std::size_t>(4, samples.size() - k);
        capture.push(std::span<const dsp::Sample>(samples.data() + k, n));
        for (PoseEvent& e : capture.takeEvents())
            events.push_back(std::move(e));
    }
    return events;
}

int countEvents(const std::vector<PoseEvent>& events, PoseEvent::Kind kind)
{
    return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const PoseEvent& e) { return e.kind == kind; }));
}

const PoseEvent* firstRefusal(const std::vector<PoseEvent>& events)
{
    for (const PoseEvent& e : events)
        if (e.kind == PoseEvent::Kind::Refused)
            return &e;
    return nullptr;
}

} // namespace

class TestPoseCapture final : public QObject {
    Q_OBJECT

private slots:
    void capturesEachAxisPoseOfASimulatedRecording_data()
    {
        QTest::addColumn<quint64>("seed");
        QTest::newRow("device 11") << quint64(11);
        QTest::newRow("device 12") << quint64(12);
        QTest::newRow("device 13") << quint64(13);
    }

    void capturesEachAxisPoseOfASimulatedRecording()
    {
        QFETCH(quint64, seed);
        const dsp::DeviceErrors device = test::randomTestDevice(seed);
        dsp::CalibrationRecordingSettings rs;
        rs.seed = seed;
        const dsp::CalibrationRecording rec = dsp::simulateCalibrationSession(device, rs);

        PoseCapture capture;
        feed(capture, rec.samples);
        capture.finish();
        QCOMPARE(capture.poses().size(), std::size_t(6));
        const std::vector<std::string> expected{"x+", "x-", "y+", "y-", "z+", "z-"};
        for (std::size_t i = 0; i < 6; ++i) {
            const dsp::CalibrationPose& p = capture.poses()[i];
            QCOMPARE(p.label, expected[i]);
            // The true mean reading of the still window: raw = M·f + b. The plain mean of
            // 64 counts/g readings under 4 mg noise is biased by at most
            // step/π·exp(−2π²σ²/step²) = 1.4 mg, and its noise is 4 mg/√300 = 0.23 mg.
            const dsp::Vec3 truth = device.sensorMatrix * rec.poses[i].meanForceBodyG + device.biasG;
            const double errorMg = (p.meanRawG - truth).cwiseAbs().maxCoeff() * 1000.0;
            QVERIFY2(errorMg < 2.2, qPrintable(QStringLiteral("%1: %2 mg").arg(QString::fromStdString(p.label)).arg(errorMg)));
            // Held 3 s; the stillness test also takes the slow first and last 0.1–0.2 s of the
            // minimum-jerk turns around it (under 2°), as the command line's detector does.
            QVERIFY2(p.durationS > 2.6 && p.durationS < 3.45, qPrintable(QString::number(p.durationS)));
            QVERIFY2(p.stdMg > 1.0 && p.stdMg < 12.0, qPrintable(QString::number(p.stdMg)));
        }
    }

    void captureWaitsForTheHoldTime_data()
    {
        QTest::addColumn<double>("holdS");
        QTest::newRow("1 s") << 1.0;
        QTest::newRow("2 s") << 2.0;
        QTest::newRow("3.5 s") << 3.5;
    }

    void captureWaitsForTheHoldTime()
    {
        QFETCH(double, holdS);
        PoseCaptureSettings settings;
        settings.holdS = holdS;
        PoseCapture capture(settings);
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.hold(samples, kZ, holdS - 0.05);
        std::vector<PoseEvent> events = feed(capture, samples);
        QCOMPARE(countEvents(events, PoseEvent::Kind::Captured), 0);
        QVERIFY(capture.status().holdProgress > 0.9 && capture.status().holdProgress < 1.0);
        samples.clear();
        signal.hold(samples, kZ, 0.1);
        events = feed(capture, samples);
        QCOMPARE(countEvents(events, PoseEvent::Kind::Captured), 1);
        QVERIFY(capture.hasPose("z+"));
        QVERIFY(capture.refining());
    }

    void posesAreTakenInAnyOrder()
    {
        PoseCapture capture;
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        const std::vector<dsp::Vec3> order{-kY, kZ, kX, -kZ, kY, -kX};
        for (std::size_t i = 0; i < order.size(); ++i) {
            signal.hold(samples, order[i], 2.5);
            if (i + 1 < order.size())
                signal.turn(samples, order[i], order[i + 1], 1.2);
        }
        feed(capture, samples);
        capture.finish();
        QCOMPARE(capture.poses().size(), std::size_t(6));
        QCOMPARE(capture.poses().front().label, std::string("y-"));
        QCOMPARE(capture.poses().back().label, std::string("x-"));
    }

    void movingPoseIsRefused()
    {
        // x+ held by a shaking hand: ±4° at 3 Hz moves the other axes by ±70 mg.
        PoseCapture capture;
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.add(samples, 4.0, [](double t) {
            const double wobbleDeg = 4.0 * std::sin(2.0 * 3.14159265358979 * 3.0 * t);
            return test::tilted(kX, kY, wobbleDeg);
        });
        const std::vector<PoseEvent> events = feed(capture, samples);
        QVERIFY(!capture.hasPose("x+"));
        const PoseEvent* refusal = firstRefusal(events);
        QVERIFY(refusal != nullptr);
        QCOMPARE(refusal->refusal, PoseRefusal::Moving);
        QCOMPARE(refusal->label, std::string("x+"));
        // The wobble's standard deviation along y: 70 mg/√2 ≈ 49 mg, over 0.25 s windows a little less.
        QVERIFY2(refusal->valueMg > 30.0 && refusal->valueMg < 60.0, qPrintable(QString::number(refusal->valueMg)));
        QCOMPARE(countEvents(events, PoseEvent::Kind::Refused), 1);

        // Then held still, the same pose is taken.
        std::vector<dsp::Sample> still;
        signal.hold(still, kX, 2.5);
        const std::vector<PoseEvent> later = feed(capture, still);
        QCOMPARE(countEvents(later, PoseEvent::Kind::Captured), 1);
        QVERIFY(capture.hasPose("x+"));
    }

    void slowlyTurningPoseIsRefusedAsDrifting()
    {
        // 1.5°/s: still from moment to moment (0.4° per window), but not one orientation.
        PoseCapture capture;
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.add(samples, 6.0, [](double t) { return test::tilted(kZ, kX, 1.5 * t); });
        const std::vector<PoseEvent> events = feed(capture, samples);
        QVERIFY(!capture.hasPose("z+"));
        const PoseEvent* refusal = firstRefusal(events);
        QVERIFY(refusal != nullptr);
        QCOMPARE(refusal->refusal, PoseRefusal::Drifting);
        QCOMPARE(refusal->label, std::string("z+"));
        QVERIFY(refusal->valueDeg > capture.settings().driftDeg && refusal->valueDeg < 3.0);
    }

    void duplicatePoseIsRefused()
    {
        PoseCapture capture;
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.hold(samples, kZ, 3.0);
        signal.turn(samples, kZ, kX, 1.2);
        signal.hold(samples, kX, 3.0);
        signal.turn(samples, kX, kZ, 1.2);
        signal.hold(samples, test::tilted(kZ, kY, 3.0), 3.0);
        const std::vector<PoseEvent> events = feed(capture, samples);
        QCOMPARE(capture.poses().size(), std::size_t(2));
        const PoseEvent* refusal = firstRefusal(events);
        QVERIFY(refusal != nullptr);
        QCOMPARE(refusal->refusal, PoseRefusal::Duplicate);
        QCOMPARE(refusal->label, std::string("z+"));
    }

    void tiltedPoseDependsOnTheModel()
    {
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.hold(samples, test::tilted(kZ, kX, 45.0), 3.0);

        PoseCapture sixPosition;
        const std::vector<PoseEvent> refused = feed(sixPosition, samples);
        QVERIFY(sixPosition.poses().empty());
        const PoseEvent* refusal = firstRefusal(refused);
        QVERIFY(refusal != nullptr);
        QCOMPARE(refusal->refusal, PoseRefusal::NotNearAxis);
        QVERIFY2(std::abs(refusal->valueDeg - 45.0) < 1.5, qPrintable(QString::number(refusal->valueDeg)));

        PoseCaptureSettings full;
        full.freePoses = true;
        full.unquantisedMean = true;
        PoseCapture freePoses(full);
        // With axis poses around it, as a full-model calibration takes them: the quantiser's
        // noise σ is shared by all poses, as the command line's detector shares it.
        std::vector<dsp::Sample> session;
        const std::vector<dsp::Vec3> poses{kZ, kX, test::tilted(kZ, kX, 45.0), kY, -kZ};
        for (std::size_t i = 0; i < poses.size(); ++i) {
            signal.hold(session, poses[i], 3.0);
            if (i + 1 < poses.size())
                signal.turn(session, poses[i], poses[i + 1], 1.2);
        }
        feed(freePoses, session);
        freePoses.finish();
        QCOMPARE(freePoses.poses().size(), std::size_t(5));
        QCOMPARE(freePoses.poses()[2].label, std::string("pose 1"));
        // |mean| = 1 g: the device is ideal here, so each pose's mean is gravity itself;
        // freed of the 64 counts/g quantiser's bias (1.4 mg per axis at 45°) within 1 mg.
        for (const dsp::CalibrationPose& p : freePoses.poses()) {
            const double magnitude = p.meanRawG.norm();
            QVERIFY2(std::abs(magnitude - 1.0) < 1e-3,
                     qPrintable(QStringLiteral("%1: %2").arg(QString::fromStdString(p.label)).arg(magnitude, 0, 'f', 6)));
        }
    }

    void removedPoseCanBeRetaken()
    {
        PoseCapture capture;
        test::RawSignal signal;
        std::vector<dsp::Sample> samples;
        signal.hold(samples, -kY, 3.0);
        signal.turn(samples, -kY, kX, 1.0);
        feed(capture, samples);
        QVERIFY(capture.hasPose("y-"));
        capture.removePose("y-");
        QVERIFY(!capture.hasPose("y-"));
        samples.clear();
        signal.turn(samples, kX, -kY, 1.0);
        signal.hold(samples, -kY, 3.0);
        const std::vector<PoseEvent> events = feed(capture, samples);
        QCOMPARE(countEvents(events, PoseEvent::Kind::Refused), 0);
        QVERIFY(capture.hasPose("y-"));
    }
};

QTEST_APPLESS_MAIN(TestPoseCapture)
#include "tst_pose_capture.moc"
