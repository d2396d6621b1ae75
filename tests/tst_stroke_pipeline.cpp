// End to end: the seed's experiment simulated (docs/simulator.md §2), through the streaming
// pipeline, against ground truth. These are the accuracy claims of the README.

#include "dsp/accuracy.h"
#include "dsp/pipeline_settings.h"
#include "dsp/simulator.h"
#include "dsp/simulator_scenarios.h"
#include "dsp/stroke_pipeline.h"

#include <QTest>

#include <algorithm>

using namespace accelnav::dsp;

class TestStrokePipeline final : public QObject {
    Q_OBJECT

private:
    struct Run {
        std::vector<GroundTruthStroke> truth;
        std::vector<StrokeResult> improved;
        std::vector<StrokeResult> thesis;
    };

    static std::vector<StrokeResult> runPipeline(const PipelineSettings& settings, const Calibration& calibration,
                                                 const std::vector<Sample>& samples)
    {
        StrokePipeline pipeline(settings, calibration);
        std::vector<StrokeResult> results;
        for (const Sample& s : samples)
            if (auto r = pipeline.push(s))
                results.push_back(std::move(*r));
        if (auto r = pipeline.finish())
            results.push_back(std::move(*r));
        return results;
    }

    static std::vector<Sample> allSamples(PointerSimulator& simulator)
    {
        std::vector<Sample> samples;
        Sample s;
        while (simulator.next(s))
            samples.push_back(s);
        return samples;
    }

    static Run simulate(std::uint64_t seed, double noiseMg)
    {
        SimulatorSettings sim;
        sim.seed = seed;
        sim.noiseMg = noiseMg;
        sim.strokes = 150;
        PointerSimulator simulator(sim);
        const std::vector<Sample> samples = allSamples(simulator);
        // The calibration a user would have: fitted from a simulated recording of the
        // same device would do too; the exact inverse keeps this test about the pipeline.
        const Calibration calibration = simulator.device().trueCalibration();
        Run run;
        run.truth = simulator.strokes();
        run.improved = runPipeline(presetSettings(Preset::Improved), calibration, samples);
        run.thesis = runPipeline(presetSettings(Preset::Thesis), calibration, samples);
        return run;
    }

private slots:
    void improvedMeetsTheAccuracyTargets_data()
    {
        QTest::addColumn<quint64>("seed");
        QTest::addColumn<double>("noiseMg");
        QTest::newRow("seed 11, 4 mg") << quint64(11) << 4.0;
        QTest::newRow("seed 12, 2 mg") << quint64(12) << 2.0;
        QTest::newRow("seed 13, 3 mg") << quint64(13) << 3.0;
    }

    void improvedMeetsTheAccuracyTargets()
    {
        QFETCH(quint64, seed);
        QFETCH(double, noiseMg);
        const Run run = simulate(seed, noiseMg);
        QCOMPARE(run.truth.size(), std::size_t(150));

        const std::vector<StrokeMatch> improved = matchStrokes(run.truth, run.improved);
        const std::vector<StrokeMatch> thesis = matchStrokes(run.truth, run.thesis);
        QCOMPARE(improved.size(), std::size_t(150));   // every stroke found once
        QCOMPARE(thesis.size(), std::size_t(150));

        const AccuracySummary fast = summarise(improved, run.truth.size(), run.improved.size(), 1.0);
        const AccuracySummary all = summarise(improved, run.truth.size(), run.improved.size());
        const AccuracySummary seedLike = summarise(thesis, run.truth.size(), run.thesis.size());
        qInfo("improved: RMS %.3f cm (≤ 1 s: %.3f over %zu), median %.3f; thesis: RMS %.3f, mean estimate %.3f cm",
              all.rmsErrorCm, fast.rmsErrorCm, fast.strokes, all.medianErrorCm, seedLike.rmsErrorCm,
              seedLike.meanEstimatedCm);
        // The project's targets (README): RMS ≤ 0.25 cm on strokes of at most 1 s, median
        // ≤ 0.15 cm, and at most a quarter of the thesis pipeline's RMS.
        QVERIFY(fast.strokes >= 140);
        QVERIFY2(fast.rmsErrorCm <= 0.25, qPrintable(QString::number(fast.rmsErrorCm)));
        QVERIFY2(all.medianErrorCm <= 0.15, qPrintable(QString::number(all.medianErrorCm)));
        QVERIFY(all.rmsErrorCm <= 0.25 * seedLike.rmsErrorCm);
        // The thesis pipeline underestimates like the seed (Appendix A: 2.59 cm on average).
        QVERIFY(seedLike.meanEstimatedCm < 2.85);
    }

    void slowStrokesSayTheyAreBelowResolution()
    {
        // A 3 cm stroke over 1.5–2.5 s peaks below one count of a 64 counts/g sensor.
        SimulatorSettings sim;
        sim.seed = 21;
        sim.strokes = 40;
        sim.durationMeanS = 2.0;
        sim.durationSdS = 0.2;
        sim.durationMinS = 1.5;
        sim.durationMaxS = 2.5;
        PointerSimulator simulator(sim);
        const std::vector<StrokeResult> results =
            runPipeline(presetSettings(Preset::Improved), simulator.device().trueCalibration(), allSamples(simulator));
        const std::vector<StrokeMatch> matches = matchStrokes(simulator.strokes(), results);
        QCOMPARE(matches.size(), std::size_t(40));
        for (const StrokeMatch& m : matches) {
            QVERIFY2(m.belowResolution, qPrintable(QStringLiteral("stroke %1").arg(m.truthIndex)));
            QVERIFY2(m.errorCm <= m.uncertaintyCm,
                     qPrintable(QStringLiteral("stroke %1: error %2 cm, uncertainty %3 cm")
                                    .arg(m.truthIndex).arg(m.errorCm).arg(m.uncertaintyCm)));
        }
    }

    void strokesCloserThanTheRestWindowsAreAllMeasured()
    {
        // An operator working fast: the next press comes well before the segmenter's
        // rest-after window is complete, so each window is closed early.
        SimulatorSettings sim;
        sim.seed = 31;
        sim.strokes = 20;
        sim.restBeforeS = 0.5;
        sim.restAfterS = 0.5;
        sim.restJitterS = 0.0;
        PointerSimulator simulator(sim);
        const std::vector<StrokeResult> results =
            runPipeline(presetSettings(Preset::Improved), simulator.device().trueCalibration(), allSamples(simulator));
        const std::vector<StrokeMatch> matches = matchStrokes(simulator.strokes(), results);
        QCOMPARE(results.size(), std::size_t(20));
        QCOMPARE(matches.size(), std::size_t(20));
        for (const StrokeMatch& m : matches)
            QVERIFY2(m.errorCm < 0.6, qPrintable(QStringLiteral("stroke %1: %2 cm").arg(m.truthIndex).arg(m.estimatedCm)));
    }

private:
    /// What one family gives on seeds bench_accuracy does not use: every session
    /// calibrated from its own simulated recording, six-position and full in turn.
    struct FamilyRun {
        std::vector<StrokeMatch> improved;
        std::vector<StrokeMatch> oneLine;   ///< the previous default's gravity line
        std::vector<StrokeMatch> thesis;
        std::size_t truth = 0;
    };

    static FamilyRun runFamily(const QString& family, std::uint64_t seedBase, int sessions, int strokes)
    {
        FamilyRun run;
        PipelineSettings oneLine = presetSettings(Preset::Improved);
        oneLine.gravity = GravityReference::ObservedTrend;
        oneLine.zvc = ZvcMode::LinearDrift;
        for (int i = 0; i < sessions; ++i) {
            const std::uint64_t seed = seedBase + static_cast<std::uint64_t>(i);
            const std::optional<SimulatorSettings> settings = scenarioSettings(family.toStdString(), seed, strokes);
            if (!settings)
                return run;
            const SimulatedSession session =
                simulateSession(*settings, i % 2 ? CalibrationModel::Full : CalibrationModel::SixPosition);
            auto append = [&](std::vector<StrokeMatch>& to, const PipelineSettings& p) {
                const std::vector<StrokeMatch> m = matchStrokes(session.truth, runPipeline(p, session.calibration, session.samples));
                to.insert(to.end(), m.begin(), m.end());
            };
            append(run.improved, presetSettings(Preset::Improved));
            append(run.oneLine, oneLine);
            append(run.thesis, presetSettings(Preset::Thesis));
            run.truth += session.truth.size();
        }
        return run;
    }

private slots:
    void everyFamilyKeepsItsFigures_data()
    {
        // Limits: the figures bench_accuracy prints for each family (README), with a
        // margin for other seeds. Strokes of at most 1 s.
        QTest::addColumn<QString>("family");
        QTest::addColumn<double>("maxRmsCm");
        QTest::addColumn<double>("maxMedianCm");
        QTest::addColumn<int>("maxOver1Cm");
        QTest::addColumn<double>("oneLineOverImproved");   // the old gravity line's RMS is at least this × ours
        QTest::newRow("seed") << QStringLiteral("seed") << 0.15 << 0.10 << 0 << 0.8;
        QTest::newRow("thesis-hand") << QStringLiteral("thesis-hand") << 0.32 << 0.13 << 1 << 1.5;
        // The hand families reach strokes of 1–6 cm over up to 1 s, and some of those
        // peak below one count of the 8-bit format: a few such strokes are off by more
        // than 1 cm (and say so, below).
        QTest::newRow("drift") << QStringLiteral("drift") << 0.40 << 0.15 << 4 << 0.7;
        QTest::newRow("turn-linear") << QStringLiteral("turn-linear") << 0.70 << 0.20 << 5 << 1.2;
        QTest::newRow("turn-progress") << QStringLiteral("turn-progress") << 0.50 << 0.20 << 4 << 1.5;
        QTest::newRow("drift-turn") << QStringLiteral("drift-turn") << 0.80 << 0.20 << 9 << 1.2;
        QTest::newRow("tremor") << QStringLiteral("tremor") << 0.55 << 0.28 << 6 << 1.4;
        QTest::newRow("sixteen-bit") << QStringLiteral("sixteen-bit") << 0.40 << 0.15 << 4 << 2.0;
    }

    void everyFamilyKeepsItsFigures()
    {
        QFETCH(QString, family);
        QFETCH(double, maxRmsCm);
        QFETCH(double, maxMedianCm);
        QFETCH(int, maxOver1Cm);
        QFETCH(double, oneLineOverImproved);
        // Seeds far from bench_accuracy's (seed × 1000003 + 1000 × family + session).
        const FamilyRun run = runFamily(family, 5000000ULL + 1000ULL * static_cast<std::uint64_t>(QTest::currentDataTag()[0]), 8, 25);
        QVERIFY2(run.truth == 200, "unknown family");
        QVERIFY(run.improved.size() >= 196);   // every stroke found once, but a rare faint one

        const AccuracySummary fast = summarise(run.improved, run.truth, run.improved.size(), 1.0);
        const AccuracySummary oneLine = summarise(run.oneLine, run.truth, run.oneLine.size(), 1.0);
        const AccuracySummary thesis = summarise(run.thesis, run.truth, run.thesis.size(), 1.0);
        qInfo("%s: improved RMS %.3f cm over %zu strokes <= 1 s, median %.3f, max %.3f, %zu over 1 cm, "
              "within 1σ %.0f %%, 2σ %.0f %%; one gravity line RMS %.3f; thesis RMS %.3f",
              qPrintable(family), fast.rmsErrorCm, fast.strokes, fast.medianErrorCm, fast.maxErrorCm, fast.over1Cm,
              100.0 * fast.coveredAt1Sigma, 100.0 * fast.coveredByUncertainty, oneLine.rmsErrorCm, thesis.rmsErrorCm);
        QVERIFY(fast.strokes >= 80);
        QVERIFY2(fast.rmsErrorCm <= maxRmsCm, qPrintable(QString::number(fast.rmsErrorCm)));
        QVERIFY2(fast.medianErrorCm <= maxMedianCm, qPrintable(QString::number(fast.medianErrorCm)));
        QVERIFY2(fast.over1Cm <= static_cast<std::size_t>(maxOver1Cm), qPrintable(QString::number(fast.over1Cm)));
        // The uncertainty is a standard uncertainty: about two thirds within 1σ, nearly
        // all within 2σ.
        QVERIFY2(fast.coveredAt1Sigma >= 0.55 && fast.coveredAt1Sigma <= 0.95,
                 qPrintable(QString::number(fast.coveredAt1Sigma)));
        QVERIFY2(fast.coveredByUncertainty >= 0.90, qPrintable(QString::number(fast.coveredByUncertainty)));
        // Where the hand turns the pointer while moving, one line through both rests
        // cannot follow it; the rest levels do.
        QVERIFY2(oneLine.rmsErrorCm >= oneLineOverImproved * fast.rmsErrorCm, qPrintable(QString::number(oneLine.rmsErrorCm)));
        QVERIFY(fast.rmsErrorCm <= 0.35 * thesis.rmsErrorCm);
        // A stroke off by more than 1 cm nearly always says it may be: its 2σ reaches at
        // least half the error. The exception (README, known limits) is a turn while
        // moving that cancels the stroke's deceleration, so that its end goes unseen.
        std::size_t confidentMisses = 0;
        for (const StrokeMatch& m : run.improved)
            if (m.trueDurationS <= 1.0 && m.errorCm > 1.0 && 2.0 * m.uncertaintyCm < 0.5 * m.errorCm)
                ++confidentMisses;
        QVERIFY2(confidentMisses <= 1, qPrintable(QString::number(confidentMisses)));
    }

    void provisionalEstimateFollowsTheStrokeInProgress()
    {
        SimulatorSettings sim;
        sim.seed = 5;
        sim.strokes = 1;
        PointerSimulator simulator(sim);
        StrokePipeline pipeline(presetSettings(Preset::Improved), simulator.device().trueCalibration());
        Sample s;
        int provisionals = 0;
        std::optional<StrokeResult> final;
        while (simulator.next(s)) {
            if (auto r = pipeline.push(s))
                final = std::move(r);
            if (pipeline.inStroke() && pipeline.provisional())
                ++provisionals;
        }
        if (auto r = pipeline.finish())
            final = std::move(r);
        QVERIFY(provisionals > 10);
        QVERIFY(final.has_value());
        QVERIFY(std::abs(final->distanceCm() - simulator.strokes().front().lengthCm) < 0.5);
    }
};

QTEST_APPLESS_MAIN(TestStrokePipeline)
#include "tst_stroke_pipeline.moc"
