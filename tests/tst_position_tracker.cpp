// PositionTracker (docs/pipeline.md §11): the chaining arithmetic exactly, then simulated multi-stroke
// sessions with a known path through the improved pipeline, against ground truth.

#include "dsp/pipeline_settings.h"
#include "dsp/position_tracker.h"
#include "dsp/simulator.h"
#include "dsp/stroke_pipeline.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace accelnav::dsp;

namespace {

StrokeResult strokeWith(int index, double startS, const Vec3& displacementM, double uncertaintyCm)
{
    StrokeResult r;
    r.index = index;
    r.startS = startS;
    r.endS = startS + 0.5;
    r.displacementM = displacementM;
    r.uncertaintyCm = uncertaintyCm;
    r.tiltStart = Tilt{0.01 * index, -0.02 * index};
    return r;
}

/// What one simulated session gives: the tracker's end state and the true end position.
struct PathRun {
    Vec3 estimatedM = Vec3::Zero();
    Vec3 trueM = Vec3::Zero();
    Vec3 sigmaM = Vec3::Zero();
    double distanceSigmaM = 0.0;
    int strokesTrue = 0;
    int strokesChained = 0;
};

PathRun runPath(std::uint64_t seed, const std::vector<double>& directionsDeg, int strokes)
{
    SimulatorSettings sim;
    sim.seed = seed;
    sim.strokes = strokes;
    sim.directionCycleDeg = directionsDeg;
    PointerSimulator simulator(sim);
    StrokePipeline pipeline(presetSettings(Preset::Improved), simulator.device().trueCalibration());
    PositionTracker tracker;
    tracker.setReference(0.0);
    PathRun run;
    Sample s;
    SampleTruth truth;
    while (simulator.next(s, truth)) {
        run.trueM = truth.positionNavM;
        if (std::optional<StrokeResult> r = pipeline.push(s)) {
            tracker.add(*r);
            ++run.strokesChained;
        }
    }
    if (std::optional<StrokeResult> r = pipeline.finish()) {
        tracker.add(*r);
        ++run.strokesChained;
    }
    run.estimatedM = tracker.positionM();
    run.sigmaM = tracker.positionSigmaM();
    run.distanceSigmaM = tracker.distanceSigmaM();
    run.strokesTrue = static_cast<int>(simulator.strokes().size());
    return run;
}

} // namespace

class TestPositionTracker final : public QObject {
    Q_OBJECT

private slots:
    void displacementsAddEndToEndAndVariancesAddPerAxis()
    {
        PositionTracker tracker;
        tracker.setReference(0.0);
        const ChainedStroke a = tracker.add(strokeWith(0, 1.0, Vec3(0.03, 0.0, 0.0), 0.3));
        const ChainedStroke b = tracker.add(strokeWith(1, 3.0, Vec3(0.0, 0.04, 0.0), 0.4));
        QCOMPARE(a.number, 1);
        QCOMPARE(b.number, 2);
        QCOMPARE(b.index, 1);
        QVERIFY((a.positionM - Vec3(0.03, 0.0, 0.0)).norm() < 1e-15);
        QVERIFY((b.startPositionM - a.positionM).norm() < 1e-15);
        QVERIFY((b.positionM - Vec3(0.03, 0.04, 0.0)).norm() < 1e-15);
        // 0.3 cm and 0.4 cm in quadrature: 0.5 cm on every axis.
        for (int i = 0; i < 3; ++i)
            QVERIFY(std::abs(b.positionSigmaM[i] - 0.005) < 1e-12);
        QVERIFY(std::abs(b.distanceFromReferenceM - 0.05) < 1e-15);
        // Isotropic covariance: the distance σ equals the axis σ whatever the direction.
        QVERIFY(std::abs(b.distanceSigmaM - 0.005) < 1e-12);
        QVERIFY(std::abs(b.tiltStart.rollRad - 0.01) < 1e-15);
        QVERIFY(std::abs(b.tiltStart.pitchRad + 0.02) < 1e-15);
        QVERIFY(!b.chainedBeforeReference);
    }

    void distanceSigmaFollowsTheDirectionOfAnAnisotropicCovariance()
    {
        PositionTracker::Chain chain;
        chain.positionM = Vec3(0.0, 0.1, 0.0);
        chain.covarianceM2 = Vec3(4e-6, 1e-6, 9e-6).asDiagonal();
        QVERIFY(std::abs(PositionTracker::distanceSigma(chain) - 1e-3) < 1e-12);   // along y only
        chain.positionM = Vec3::Zero();
        QVERIFY(std::abs(PositionTracker::distanceSigma(chain) - 3e-3) < 1e-12);   // the largest axis
    }

    void aReferenceStartsANewChainAtTheOrigin()
    {
        PositionTracker tracker;
        tracker.add(strokeWith(0, 1.0, Vec3(0.03, 0.0, 0.0), 0.3));
        tracker.setReference(2.0);
        QCOMPARE(tracker.positionM(), Vec3::Zero());
        QCOMPARE(tracker.positionSigmaM(), Vec3::Zero());
        QCOMPARE(tracker.strokesSinceReference(), 0);
        QCOMPARE(tracker.referenceS(), 2.0);
        const ChainedStroke c = tracker.add(strokeWith(1, 3.0, Vec3(0.0, 0.0, -0.02), 0.2));
        QCOMPARE(c.number, 1);
        QVERIFY((c.positionM - Vec3(0.0, 0.0, -0.02)).norm() < 1e-15);
        QVERIFY(std::abs(c.positionSigmaM[2] - 0.002) < 1e-12);
    }

    void aStrokeStartedBeforeTheReferenceGoesOnTheChainItEnded()
    {
        // Live, a result comes about a second after its stroke: a reference taken meanwhile
        // is where that stroke left the tip, so the new chain must stay at the origin.
        PositionTracker tracker;
        tracker.setReference(0.0);
        tracker.add(strokeWith(0, 1.0, Vec3(0.03, 0.0, 0.0), 0.3));
        tracker.setReference(3.6);
        const ChainedStroke late = tracker.add(strokeWith(1, 3.0, Vec3(0.0, 0.04, 0.0), 0.4));
        QVERIFY(late.chainedBeforeReference);
        QCOMPARE(late.number, 2);
        QVERIFY((late.positionM - Vec3(0.03, 0.04, 0.0)).norm() < 1e-15);
        QCOMPARE(tracker.positionM(), Vec3::Zero());
        QCOMPARE(tracker.strokesSinceReference(), 0);
        const ChainedStroke next = tracker.add(strokeWith(2, 5.0, Vec3(0.01, 0.0, 0.0), 0.1));
        QVERIFY(!next.chainedBeforeReference);
        QVERIFY((next.positionM - Vec3(0.01, 0.0, 0.0)).norm() < 1e-15);
    }

    void provisionalPositionIsTheChainPlusTheStrokeSoFar()
    {
        PositionTracker tracker;
        tracker.add(strokeWith(0, 1.0, Vec3(0.03, 0.0, 0.0), 0.3));
        const Vec3 p = tracker.provisionalPositionM(strokeWith(1, 3.0, Vec3(0.0, 0.01, 0.0), 0.1));
        QVERIFY((p - Vec3(0.03, 0.01, 0.0)).norm() < 1e-15);
        QVERIFY((tracker.positionM() - Vec3(0.03, 0.0, 0.0)).norm() < 1e-15);   // unchanged
    }

    void simulatedPathsEndWithinTwoSigmaInNineOfTenSeeds_data()
    {
        QTest::addColumn<std::vector<double>>("directionsDeg");
        QTest::addColumn<int>("strokes");
        QTest::addColumn<double>("trueEndCm");
        // A 3 cm square walked twice: back at the start.
        QTest::newRow("square") << std::vector<double>{0.0, 90.0, 180.0, 270.0} << 8 << 0.0;
        // Zig-zag: 45° and −45° in turn, 3 cm each; 8 strokes end 8·3·cos 45° = 16.97 cm along x.
        QTest::newRow("zig-zag") << std::vector<double>{45.0, -45.0} << 8 << 8.0 * 3.0 * std::cos(M_PI / 4.0);
    }

    void simulatedPathsEndWithinTwoSigmaInNineOfTenSeeds()
    {
        QFETCH(std::vector<double>, directionsDeg);
        QFETCH(int, strokes);
        QFETCH(double, trueEndCm);
        constexpr int kSeeds = 30;
        int axesCovered = 0;
        int distanceCovered = 0;
        double worstErrorCm = 0.0;
        double meanSigmaCm = 0.0;
        for (int seed = 1; seed <= kSeeds; ++seed) {
            const PathRun run = runPath(static_cast<std::uint64_t>(1000 + seed), directionsDeg, strokes);
            QCOMPARE(run.strokesTrue, strokes);
            QCOMPARE(run.strokesChained, strokes);
            // The simulator's own tip is the path the test means.
            QVERIFY2(std::abs(run.trueM.norm() * 100.0 - trueEndCm) < 1e-9, qPrintable(QString::number(run.trueM.norm())));
            const Vec3 errorM = run.estimatedM - run.trueM;
            bool axes = true;
            for (int i = 0; i < 3; ++i)
                axes = axes && std::abs(errorM[i]) <= 2.0 * run.sigmaM[i];
            axesCovered += axes ? 1 : 0;
            const double distanceErrorM = std::abs(run.estimatedM.norm() - run.trueM.norm());
            distanceCovered += distanceErrorM <= 2.0 * run.distanceSigmaM ? 1 : 0;
            worstErrorCm = std::max(worstErrorCm, errorM.norm() * 100.0);
            meanSigmaCm += run.distanceSigmaM * 100.0 / kSeeds;
        }
        qInfo("%s: every axis within 2σ in %d/%d seeds, distance within 2σ in %d/%d; worst 3D error %.3f cm, "
              "mean distance σ %.3f cm",
              QTest::currentDataTag(), axesCovered, kSeeds, distanceCovered, kSeeds, worstErrorCm, meanSigmaCm);
        QVERIFY2(axesCovered >= 27, qPrintable(QString::number(axesCovered)));
        QVERIFY2(distanceCovered >= 27, qPrintable(QString::number(distanceCovered)));
        // And the uncertainty is not covering by being huge: 8 strokes of 0.1–0.3 cm σ each.
        QVERIFY2(meanSigmaCm < 1.5, qPrintable(QString::number(meanSigmaCm)));
    }
};

QTEST_APPLESS_MAIN(TestPositionTracker)
#include "tst_position_tracker.moc"
