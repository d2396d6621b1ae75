// End to end: the seed's experiment simulated (SPEC §8), through the streaming
// pipeline, against ground truth. These are the accuracy claims of the README.

#include "dsp/accuracy.h"
#include "dsp/pipeline_settings.h"
#include "dsp/simulator.h"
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
