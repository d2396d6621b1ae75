// Tests of the still-pose detector (seed §3.3.1; docs/pipeline.md §3): still windows found from
// the recording's own noise, classified by the axis that points up, in any order and
// in any raw unit, with transitions, short holds and slow turns rejected; and the real
// imucal recording, whose poses are found without its label column.

#include "dsp/still_pose_detector.h"

#include "calibration_test_data.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace accelnav::dsp;
using namespace accelnav::test;

Q_DECLARE_METATYPE(std::vector<int>)
Q_DECLARE_METATYPE(accelnav::dsp::Vec3)

namespace {

const std::vector<std::string> kSixLabels = {"x+", "x-", "y+", "y-", "z+", "z-"};

std::vector<SyntheticPose> axisPosesInOrder(const std::vector<int>& order)
{
    const std::vector<SyntheticPose> six = sixAxisPoses();
    std::vector<SyntheticPose> out;
    for (int k : order)
        out.push_back(six[static_cast<std::size_t>(k)]);
    return out;
}

SyntheticDevice mildDevice()
{
    SyntheticDevice d;
    d.biasG = Vec3(0.03, -0.02, 0.04);
    d.sensor << 1.03, 0.01, -0.02, 0.015, 0.97, 0.01, -0.01, 0.02, 1.02;
    return d;
}

bool contains(IndexRange outer, IndexRange inner)
{
    return inner.begin >= outer.begin && inner.end <= outer.end && !inner.empty();
}

} // namespace

class TestStillPoseDetector final : public QObject {
    Q_OBJECT

private slots:
    void findsTheSixAxisPosesInAnyOrder_data();
    void findsTheSixAxisPosesInAnyOrder();
    void thresholdsFollowTheRecordingsOwnUnit();
    void restNoiseIsTheSensorNoise();
    void holdsShorterThanTheHoldTimeAreOnlyReported();
    void aSlowTurnIsNotAStillPose();
    void hysteresisKeepsAPoseThroughNoiseBetweenTheThresholds();
    void repeatedPoseKeepsTheBestDeterminedWindow();
    void repeatedPoseCanBeMerged();
    void freeOrientationsAreNamedAndKeepTheirNearestAxis();
    void axisLabelsFollowTheSignOfGravity_data();
    void axisLabelsFollowTheSignOfGravity();
    void imucalRecordingYieldsItsSixPosesWithoutLabels();
    void unquantisedMeansAreCloserToTheTruth_data();
    void unquantisedMeansAreCloserToTheTruth();
    void degenerateInputGivesNoPoseAndAWarning();
};

void TestStillPoseDetector::findsTheSixAxisPosesInAnyOrder_data()
{
    QTest::addColumn<std::vector<int>>("order");
    QTest::addColumn<double>("rateHz");
    QTest::addColumn<double>("noiseMg");
    QTest::addColumn<double>("countsPerG");
    QTest::newRow("thesis order, ZSTAR3 120 Hz") << std::vector<int>{0, 1, 2, 3, 4, 5} << 120.0 << 4.0 << 64.0;
    QTest::newRow("shuffled, 60 Hz") << std::vector<int>{4, 1, 3, 0, 5, 2} << 60.0 << 4.0 << 64.0;
    QTest::newRow("reversed, 30 Hz") << std::vector<int>{5, 4, 3, 2, 1, 0} << 30.0 << 4.0 << 64.0;
    QTest::newRow("noisy analog 200 Hz") << std::vector<int>{2, 5, 0, 3, 1, 4} << 200.0 << 12.0 << 0.0;
    QTest::newRow("quiet, 10-bit") << std::vector<int>{1, 0, 3, 2, 5, 4} << 120.0 << 1.0 << 256.0;
}

void TestStillPoseDetector::findsTheSixAxisPosesInAnyOrder()
{
    QFETCH(std::vector<int>, order);
    QFETCH(double, rateHz);
    QFETCH(double, noiseMg);
    QFETCH(double, countsPerG);
    SyntheticSettings s;
    s.rateHz = rateHz;
    s.noiseMg = noiseMg;
    s.countsPerG = countsPerG;
    s.seed = 11;
    const SyntheticRecording rec = synthesiseRecording(mildDevice(), axisPosesInOrder(order), s);

    StillPoseDetector detector;
    const std::vector<StillPose> poses = detector.process(rec.samples);
    QCOMPARE(poses.size(), std::size_t(6));
    QVERIFY(std::abs(detector.diagnostics().sampleRateHz - rateHz) < 1e-6 * rateHz);
    for (std::size_t k = 0; k < 6; ++k) {
        // Poses come out in time order, so pose k is the k-th pose held.
        const StillPose& pose = poses[k];
        QCOMPARE(pose.label, kSixLabels[static_cast<std::size_t>(order[k])]);
        // Inside the true hold, give or take the 50 ms at the end of a minimum-jerk turn
        // where the hand's acceleration is still below the noise.
        const auto overhang = static_cast<std::size_t>(std::ceil(0.05 * rateHz));
        const IndexRange widened{rec.holds[k].begin - std::min(rec.holds[k].begin, overhang), rec.holds[k].end + overhang};
        QVERIFY2(contains(widened, pose.range), pose.label.c_str());
        // The hold is 3 s; the detector loses at most the activity window and the guard at each end.
        QVERIFY2(pose.durationS >= 3.0 - 2.0 * (0.1 + 0.1 + 2.0 / rateHz), std::to_string(pose.durationS).c_str());
        QCOMPARE(pose.sampleCount, pose.range.size());
        QVERIFY(std::abs(pose.startS - rec.samples[pose.range.begin].tS) < 1e-12);
        // Its mean is the mean of the true hold to within the noise of a mean (4σ/√n, per axis,
        // plus the quantisation step's share for poorly dithered readings).
        const Vec3 trueMean = meanOver(rec.samples, rec.holds[k]);
        const double stepG = countsPerG > 0.0 ? 1.0 / countsPerG : 0.0;
        const double toleranceG = 4.0 * std::hypot(0.001 * noiseMg, stepG / std::sqrt(12.0))
                / std::sqrt(static_cast<double>(pose.sampleCount)) + 0.5e-3;
        QVERIFY2((pose.meanRaw - trueMean).cwiseAbs().maxCoeff() < toleranceG, pose.label.c_str());
        QVERIFY(pose.axisAngleDeg < 5.0);
    }
}

void TestStillPoseDetector::thresholdsFollowTheRecordingsOwnUnit()
{
    SyntheticSettings s;
    s.seed = 5;
    const SyntheticRecording inG = synthesiseRecording(mildDevice(), sixAxisPoses(), s);
    s.unitsPerG = 2048.0;
    const SyntheticRecording inCounts = synthesiseRecording(mildDevice(), sixAxisPoses(), s);

    StillPoseDetector a;
    StillPoseDetector b;
    const std::vector<StillPose> posesG = a.process(inG.samples);
    const std::vector<StillPose> posesCounts = b.process(inCounts.samples);
    QCOMPARE(posesG.size(), std::size_t(6));
    QCOMPARE(posesCounts.size(), posesG.size());
    // The same recording in another unit: thresholds scale with it, windows do not move.
    QVERIFY(std::abs(b.diagnostics().restNoiseRaw / a.diagnostics().restNoiseRaw - 2048.0) < 1e-6 * 2048.0);
    QVERIFY(std::abs(b.diagnostics().bandWidthRaw / a.diagnostics().bandWidthRaw - 2048.0) < 1e-6 * 2048.0);
    for (std::size_t k = 0; k < posesG.size(); ++k) {
        QCOMPARE(posesCounts[k].label, posesG[k].label);
        QCOMPARE(posesCounts[k].range.begin, posesG[k].range.begin);
        QCOMPARE(posesCounts[k].range.end, posesG[k].range.end);
        QVERIFY((posesCounts[k].meanRaw / 2048.0 - posesG[k].meanRaw).norm() < 1e-9);
    }
}

void TestStillPoseDetector::restNoiseIsTheSensorNoise()
{
    // Unquantised white noise of σ per axis: the rest noise is the local standard
    // deviation of the noisiest axis in a still stretch, σ up to the spread of a
    // 25-sample estimate and the max over three axes (≈ +10 %), minus the low percentile.
    for (double noiseMg : {2.0, 5.0, 10.0}) {
        SyntheticSettings s;
        s.noiseMg = noiseMg;
        s.countsPerG = 0.0;
        s.tremorAccelMg = 0.0;
        s.wobbleDeg = 0.0;
        s.seed = 3;
        const SyntheticRecording rec = synthesiseRecording(mildDevice(), sixAxisPoses(), s);
        StillPoseDetector detector;
        const std::vector<StillPose> poses = detector.process(rec.samples);
        QCOMPARE(poses.size(), std::size_t(6));
        const double ratio = detector.diagnostics().restNoiseRaw / (0.001 * noiseMg);
        QVERIFY2(ratio > 0.85 && ratio < 1.25, std::to_string(ratio).c_str());
        for (const StillPose& pose : poses) {
            // Each axis's std over a pose is the noise (sensor matrix ≈ 1, no tremor).
            QVERIFY(pose.maxStdRaw() < 1.25 * 0.001 * noiseMg);
            QVERIFY(pose.stdRaw.minCoeff() > 0.8 * 0.001 * noiseMg);
        }
    }
}

void TestStillPoseDetector::holdsShorterThanTheHoldTimeAreOnlyReported()
{
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses[2].holdS = 1.0;    // y+ held 1.0 s: too short for the 1.5 s hold time
    poses[4].holdS = 1.6;    // z+ held 1.6 s: long enough
    SyntheticSettings s;
    s.seed = 21;
    const SyntheticRecording rec = synthesiseRecording(mildDevice(), poses, s);
    StillPoseDetector detector;
    const std::vector<StillPose> found = detector.process(rec.samples);
    QCOMPARE(found.size(), std::size_t(5));
    for (const StillPose& pose : found)
        QVERIFY(pose.label != "y+");
    // The still time counts the edges kept out of the mean (activity window and guard,
    // 0.2 s at each end) and the gentle ends of the minimum-jerk turns, which are still
    // within the noise: the true hold, less 0.1 s, plus 0.25 s at most.
    const auto z = std::find_if(found.begin(), found.end(), [](const StillPose& p) { return p.label == "z+"; });
    QVERIFY(z != found.end());
    QVERIFY2(z->stillS >= 1.5 && z->stillS <= 1.6 + 0.25, std::to_string(z->stillS).c_str());
    QVERIFY(z->durationS < z->stillS - 0.3);
    for (const StillPose& pose : found) {
        if (pose.label != "z+")
            QVERIFY2(pose.stillS > 3.0 - 0.1 && pose.stillS < 3.0 + 0.25, std::to_string(pose.stillS).c_str());
    }
    const auto& shortWindows = detector.diagnostics().shortWindows;
    const auto y = std::find_if(shortWindows.begin(), shortWindows.end(),
                                [](const StillPoseDetector::ShortWindow& w) { return w.nearestAxis == "y+"; });
    QVERIFY(y != shortWindows.end());
    QVERIFY2(y->durationS > 1.0 - 0.1 && y->durationS < 1.0 + 0.25, std::to_string(y->durationS).c_str());

    // A shorter hold time accepts it.
    StillPoseDetector::Settings relaxed;
    relaxed.holdS = 0.8;
    StillPoseDetector lenient(relaxed);
    QCOMPARE(lenient.process(rec.samples).size(), std::size_t(6));
}

void TestStillPoseDetector::aSlowTurnIsNotAStillPose()
{
    // z- "held" while turning 20° over its 3 s: the local std stays low (a slow turn), but
    // the local mean crosses the band (2·sin 2° ≈ 70 mg) within about a second.
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses[5].movingDeg = 20.0;
    SyntheticSettings s;
    s.seed = 8;
    const SyntheticRecording rec = synthesiseRecording(mildDevice(), poses, s);
    StillPoseDetector detector;
    const std::vector<StillPose> found = detector.process(rec.samples);
    QCOMPARE(found.size(), std::size_t(5));
    for (const StillPose& pose : found)
        QVERIFY(pose.label != "z-");
    const auto& shortWindows = detector.diagnostics().shortWindows;
    QVERIFY(std::any_of(shortWindows.begin(), shortWindows.end(),
                        [](const StillPoseDetector::ShortWindow& w) { return w.nearestAxis == "z-" && w.durationS < 1.5; }));

    // Turning 3° is the sway of a hand: kept.
    poses[5].movingDeg = 3.0;
    const SyntheticRecording swaying = synthesiseRecording(mildDevice(), poses, s);
    QCOMPARE(detector.process(swaying.samples).size(), std::size_t(6));
}

void TestStillPoseDetector::hysteresisKeepsAPoseThroughNoiseBetweenTheThresholds()
{
    // x+ held 4 s, whose second half is 3× noisier than the rest of the recording: that
    // noise lies between the enter (2.5×) and exit (4×) thresholds, so a window that
    // started in the quiet half runs on to the end; without hysteresis it stops halfway.
    SyntheticSettings s;
    s.countsPerG = 0.0;
    s.noiseMg = 3.0;
    s.tremorAccelMg = 0.0;
    s.seed = 4;
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses[0].holdS = 4.0;
    SyntheticRecording rec = synthesiseRecording(SyntheticDevice{}, poses, s);
    std::mt19937_64 rng(99);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const IndexRange hold = rec.holds[0];
    const std::size_t middle = hold.begin + hold.size() / 2;
    for (std::size_t i = middle; i < hold.end; ++i) {
        for (int axis = 0; axis < 3; ++axis)
            rec.samples[i].accelG[axis] += std::sqrt(8.0) * 0.003 * gauss(rng);   // total σ = 3 × 3 mg
    }

    StillPoseDetector withHysteresis;
    const std::vector<StillPose> kept = withHysteresis.process(rec.samples);
    QCOMPARE(kept.front().label, std::string("x+"));
    QVERIFY2(kept.front().durationS > 3.4, std::to_string(kept.front().durationS).c_str());

    StillPoseDetector::Settings noHysteresis;
    noHysteresis.exitFactor = noHysteresis.enterFactor;
    StillPoseDetector without(noHysteresis);
    const std::vector<StillPose> cut = without.process(rec.samples);
    QCOMPARE(cut.front().label, std::string("x+"));
    QVERIFY2(cut.front().durationS < 2.2, std::to_string(cut.front().durationS).c_str());
}

void TestStillPoseDetector::repeatedPoseKeepsTheBestDeterminedWindow()
{
    std::vector<SyntheticPose> poses = sixAxisPoses();
    SyntheticPose again = poses[0];
    poses[0].holdS = 2.0;
    again.holdS = 5.0;
    poses.push_back(again);   // x+ again at the end, longer
    SyntheticSettings s;
    s.seed = 31;
    s.tremorDeg = 0.5;
    const SyntheticRecording rec = synthesiseRecording(mildDevice(), poses, s);
    StillPoseDetector detector;
    const std::vector<StillPose> found = detector.process(rec.samples);
    QCOMPARE(found.size(), std::size_t(6));
    QCOMPARE(detector.diagnostics().stillWindows, std::size_t(7));
    QCOMPARE(detector.diagnostics().repeatsDiscarded, std::size_t(1));
    const auto x = std::find_if(found.begin(), found.end(), [](const StillPose& p) { return p.label == "x+"; });
    QVERIFY(x != found.end());
    QVERIFY(contains(rec.holds[6], x->range));    // the 5 s window, not the 2 s one
    QCOMPARE(x->windowCount, std::size_t(1));
}

void TestStillPoseDetector::repeatedPoseCanBeMerged()
{
    std::vector<SyntheticPose> poses = sixAxisPoses();
    poses.push_back(poses[0]);
    SyntheticSettings s;
    s.seed = 32;
    s.tremorDeg = 0.5;
    const SyntheticRecording rec = synthesiseRecording(mildDevice(), poses, s);
    StillPoseDetector::Settings settings;
    settings.repeated = RepeatedPosePolicy::Merge;
    StillPoseDetector merging(settings);
    const std::vector<StillPose> merged = merging.process(rec.samples);
    StillPoseDetector::Settings keepBest;
    StillPoseDetector keeping(keepBest);
    const std::vector<StillPose> kept = keeping.process(rec.samples);
    QCOMPARE(merged.size(), std::size_t(6));
    const auto x = std::find_if(merged.begin(), merged.end(), [](const StillPose& p) { return p.label == "x+"; });
    QVERIFY(x != merged.end());
    QCOMPARE(x->windowCount, std::size_t(2));
    // Pooled: the sample-weighted mean of the two windows and the sum of their samples.
    std::vector<StillPose> windows;
    for (const StillPose& p : kept) {
        if (p.label == "x+")
            windows.push_back(p);
    }
    QCOMPARE(windows.size(), std::size_t(1));
    QVERIFY(x->sampleCount > windows.front().sampleCount);
    QVERIFY(x->sampleCount <= rec.holds[0].size() + rec.holds[6].size());
    QVERIFY(x->durationS > 5.0);
    const Vec3 weighted = (meanOver(rec.samples, rec.holds[0]) * static_cast<double>(rec.holds[0].size())
                           + meanOver(rec.samples, rec.holds[6]) * static_cast<double>(rec.holds[6].size()))
        / static_cast<double>(rec.holds[0].size() + rec.holds[6].size());
    QVERIFY((x->meanRaw - weighted).cwiseAbs().maxCoeff() < 2e-3);
    QVERIFY(x->startS < 3.0);
}

void TestStillPoseDetector::freeOrientationsAreNamedAndKeepTheirNearestAxis()
{
    SyntheticSettings s;
    s.seed = 41;
    s.tremorDeg = 0.0;
    s.wobbleDeg = 0.0;
    std::vector<SyntheticPose> poses;
    for (const Vec3& d : {Vec3(1, 1, 0), Vec3(0, 0, 1), Vec3(-1, 1, 1), Vec3(std::cos(0.2), 0, -std::sin(0.2))}) {
        SyntheticPose p;
        p.upBody = d.normalized();
        poses.push_back(p);
    }
    const SyntheticRecording rec = synthesiseRecording(SyntheticDevice{}, poses, s);
    const std::vector<StillPose> found = StillPoseDetector().process(rec.samples);
    QCOMPARE(found.size(), std::size_t(4));
    QCOMPARE(found[0].label, std::string("pose 1"));
    QVERIFY(found[0].nearestAxis == "x+" || found[0].nearestAxis == "y+");
    QVERIFY(std::abs(found[0].axisAngleDeg - 45.0) < 1.0);
    QCOMPARE(found[1].label, std::string("z+"));
    QVERIFY(found[1].axisAngleDeg < 1.0);
    QCOMPARE(found[2].label, std::string("pose 2"));
    QVERIFY(std::abs(found[2].axisAngleDeg - std::acos(1.0 / std::sqrt(3.0)) * 180.0 / std::numbers::pi) < 1.0);
    // 0.2 rad = 11.5° from x: within 20° of its axis, so still "x+".
    QCOMPARE(found[3].label, std::string("x+"));
    QVERIFY(std::abs(found[3].axisAngleDeg - 0.2 * 180.0 / std::numbers::pi) < 1.0);
}

void TestStillPoseDetector::axisLabelsFollowTheSignOfGravity_data()
{
    QTest::addColumn<Vec3>("reading");
    QTest::addColumn<QString>("label");
    QTest::newRow("x up") << Vec3(0.98, 0.02, -0.05) << "x+";
    QTest::newRow("x down") << Vec3(-1.01, 0.1, 0.0) << "x-";
    QTest::newRow("y up, counts") << Vec3(20.0, 2040.0, -300.0) << "y+";
    QTest::newRow("y down") << Vec3(0.3, -0.9, 0.2) << "y-";
    QTest::newRow("z up (lying face up)") << Vec3(0.0, 0.0, 1.0) << "z+";
    QTest::newRow("z down") << Vec3(0.1, 0.1, -0.99) << "z-";
}

void TestStillPoseDetector::axisLabelsFollowTheSignOfGravity()
{
    QFETCH(Vec3, reading);
    QFETCH(QString, label);
    QCOMPARE(QString::fromStdString(nearestAxisLabel(reading)), label);
    Vec3 axis;
    QVERIFY(axisFromLabel(label.toStdString(), axis));
    QVERIFY(std::abs(std::acos(reading.normalized().dot(axis)) * 180.0 / std::numbers::pi - angleToNearestAxisDeg(reading))
            < 1e-9);
    QVERIFY(!axisFromLabel("pose 3", axis));
    QVERIFY(!axisFromLabel("w+", axis));
}

void TestStillPoseDetector::imucalRecordingYieldsItsSixPosesWithoutLabels()
{
    const ImucalSession session = readImucalSession(std::string(ACCELNAV_DATA_DIR) + "/imucal/annotated_session.csv");
    QVERIFY2(session.error.empty(), session.error.c_str());
    QCOMPARE(session.samples.size(), std::size_t(9414));

    // Only the acceleration (and time) reach the detector; the labels are for checking.
    StillPoseDetector detector;
    const std::vector<StillPose> poses = detector.process(session.samples);
    QVERIFY(std::abs(detector.diagnostics().sampleRateHz - kImucalRateHz) < 1e-6);
    // Rest noise of this IMU is about 7 counts (of ≈ 2050 per g) on its noisiest axis.
    QVERIFY2(detector.diagnostics().restNoiseRaw > 5.0 && detector.diagnostics().restNoiseRaw < 9.0,
             std::to_string(detector.diagnostics().restNoiseRaw).c_str());
    QCOMPARE(poses.size(), std::size_t(6));

    const std::map<std::string, std::string> imucalName = {{"x+", "x_p"}, {"x-", "x_a"}, {"y+", "y_p"},
                                                           {"y-", "y_a"}, {"z+", "z_p"}, {"z-", "z_a"}};
    std::map<std::string, std::size_t> labelledCount;
    for (const std::string& l : session.labels)
        ++labelledCount[l];
    for (const StillPose& pose : poses) {
        const auto name = imucalName.find(pose.label);
        QVERIFY2(name != imucalName.end(), pose.label.c_str());
        for (std::size_t i = pose.range.begin; i < pose.range.end; ++i)
            QCOMPARE(session.labels[i], name->second);
        // It covers most of its labelled window (the transitions are cut out of this file,
        // so only the activity window and the guard are lost at each end).
        QVERIFY2(static_cast<double>(pose.sampleCount) > 0.85 * static_cast<double>(labelledCount[name->second]),
                 pose.label.c_str());
        QVERIFY(pose.axisAngleDeg < 4.0);
    }
    // The rotation sections (x_rot, y_rot, z_rot) hold no 1.5 s of stillness.
    for (const StillPoseDetector::ShortWindow& w : detector.diagnostics().shortWindows)
        QVERIFY(w.durationS < 1.5);
}

void TestStillPoseDetector::unquantisedMeansAreCloserToTheTruth_data()
{
    QTest::addColumn<double>("noiseMg");
    QTest::addColumn<double>("countsPerG");
    QTest::addColumn<double>("gain");
    // Noise below the ZSTAR3's 15.6 mg step: the plain mean is biased by the quantiser.
    QTest::newRow("2.5 mg, 64 counts/g") << 2.5 << 64.0 << 0.6;
    QTest::newRow("4 mg, 64 counts/g") << 4.0 << 64.0 << 0.75;
    // Noise about a step (1/256 g = 3.9 mg): the quantiser's bias is ≈ step·e^(−2π²)/π,
    // nothing to correct, and the two means agree.
    QTest::newRow("4 mg, 256 counts/g") << 4.0 << 256.0 << 1.0;
}

void TestStillPoseDetector::unquantisedMeansAreCloserToTheTruth()
{
    QFETCH(double, noiseMg);
    QFETCH(double, countsPerG);
    QFETCH(double, gain);
    double plainSquares = 0.0;
    double unquantisedSquares = 0.0;
    int count = 0;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        SyntheticSettings s;
        s.seed = seed;
        s.noiseMg = noiseMg;
        s.countsPerG = countsPerG;
        const SyntheticRecording rec = synthesiseRecording(mildDevice(), twelvePoses(), s);
        // The same motion without noise or quantiser: the truth of each window's mean.
        s.noiseMg = 0.0;
        s.countsPerG = 0.0;
        const SyntheticRecording clean = synthesiseRecording(mildDevice(), twelvePoses(), s);
        StillPoseDetector detector;
        const std::vector<StillPose> poses = detector.process(rec.samples);
        QCOMPARE(poses.size(), std::size_t(12));
        for (const StillPose& pose : poses) {
            const Vec3 truth = meanOver(clean.samples, pose.range);
            plainSquares += (pose.meanRaw - truth).squaredNorm();
            unquantisedSquares += (pose.meanRawUnquantised - truth).squaredNorm();
            count += 3;
        }
    }
    const double plainMg = 1000.0 * std::sqrt(plainSquares / count);
    const double unquantisedMg = 1000.0 * std::sqrt(unquantisedSquares / count);
    qInfo("RMS error of pose means: plain %.3f mg, unquantised %.3f mg", plainMg, unquantisedMg);
    if (gain < 1.0) {
        QVERIFY(plainMg > 0.4);
        QVERIFY2(unquantisedMg < gain * plainMg, std::to_string(unquantisedMg).c_str());
    } else {
        QVERIFY2(std::abs(unquantisedMg - plainMg) < 0.005, std::to_string(unquantisedMg - plainMg).c_str());
    }
}

void TestStillPoseDetector::degenerateInputGivesNoPoseAndAWarning()
{
    StillPoseDetector detector;
    QVERIFY(detector.process(std::vector<Sample>{}).empty());
    QCOMPARE(detector.diagnostics().warnings.size(), std::size_t(1));
    QVERIFY(detector.diagnostics().warnings.front().code == FindingCode::TooFewSamples);
    std::vector<Sample> frozenClock(200);
    for (Sample& s : frozenClock)
        s.accelG = Vec3(0, 0, 1);
    QVERIFY(detector.process(frozenClock).empty());
    QCOMPARE(detector.diagnostics().warnings.size(), std::size_t(1));
    QVERIFY(detector.diagnostics().warnings.front().code == FindingCode::UnknownSampleRate);
    // A noise-free constant recording is one still pose (the noise floor keeps thresholds positive).
    for (std::size_t i = 0; i < frozenClock.size(); ++i)
        frozenClock[i].tS = static_cast<double>(i) / 100.0;
    const std::vector<StillPose> one = detector.process(frozenClock);
    QCOMPARE(one.size(), std::size_t(1));
    QCOMPARE(one.front().label, std::string("z+"));
    QVERIFY(detector.diagnostics().restNoiseRaw > 0.0);
    // A reading that is not a number stops the detector with a warning naming it.
    frozenClock[57].accelG.y() = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(detector.process(frozenClock).empty());
    QCOMPARE(detector.diagnostics().warnings.size(), std::size_t(1));
    QVERIFY(detector.diagnostics().warnings.front().code == FindingCode::NonFiniteSample);
    QVERIFY(detector.diagnostics().warnings.front().message.find("57") != std::string::npos);
}

QTEST_APPLESS_MAIN(TestStillPoseDetector)
#include "tst_still_pose_detector.moc"
