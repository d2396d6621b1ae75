// Accuracy and speed report (SPEC §8): both presets on the same simulated strokes,
// side by side with the seed's Table 4.3 and Appendix A, and the pipeline's
// throughput. A benchmark that prints figures, not a timed test.
//
//   bench_accuracy [--strokes N] [--seed S] [--noise-mg M] [--length-cm L]

#include "dsp/accuracy.h"
#include "dsp/pipeline_settings.h"
#include "dsp/simulator.h"
#include "dsp/stroke_pipeline.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace accelnav::dsp;

namespace {

struct Run {
    std::vector<StrokeResult> results;
    double seconds = 0.0;
};

Run runPipeline(const PipelineSettings& settings, const Calibration& calibration, const std::vector<Sample>& samples)
{
    Run run;
    const auto start = std::chrono::steady_clock::now();
    StrokePipeline pipeline(settings, calibration);
    for (const Sample& s : samples)
        if (auto r = pipeline.push(s))
            run.results.push_back(std::move(*r));
    if (auto r = pipeline.finish())
        run.results.push_back(std::move(*r));
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

/// The seed's per-stroke Appendix A (data/thesis/appendix_a.csv): every stroke's
/// estimated distance and error against the nominal 3 cm, summarised as ours are.
bool seedAppendixSummary(const std::string& path, AccuracySummary& out)
{
    std::ifstream in(path);
    std::string line;
    std::vector<StrokeMatch> rows;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("stroke,", 0) == 0)
            continue;
        std::stringstream fields(line);
        std::string f;
        std::vector<double> v;
        while (std::getline(fields, f, ','))
            v.push_back(std::atof(f.c_str()));
        if (v.size() < 6)
            return false;
        StrokeMatch m;
        m.trueLengthCm = 3.0;
        m.trueDurationS = v[1];
        m.estimatedCm = v[4];
        m.errorCm = v[5];
        rows.push_back(m);
    }
    out = summarise(rows, rows.size(), rows.size());
    return !rows.empty();
}

void printRow(const char* name, const AccuracySummary& s, bool hasUncertainty = true)
{
    char covered[16] = "-";
    if (hasUncertainty)
        std::snprintf(covered, sizeof covered, "%.0f%%", 100.0 * s.coveredByUncertainty);
    std::printf("%-28s %6zu %8.3f %8.3f %8.3f %8.3f %7.0f%% %9.3f %9s\n", name, s.strokes, s.rmsErrorCm,
                s.meanErrorCm, s.medianErrorCm, s.maxErrorCm, 100.0 * s.shareUnder1Cm, s.meanEstimatedCm, covered);
}

} // namespace

int main(int argc, char** argv)
{
    SimulatorSettings sim;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--strokes"))
            sim.strokes = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--seed"))
            sim.seed = std::strtoull(argv[i + 1], nullptr, 10);
        else if (!std::strcmp(argv[i], "--noise-mg"))
            sim.noiseMg = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--length-cm"))
            sim.lengthCm = std::atof(argv[i + 1]);
    }

    PointerSimulator simulator(sim);
    std::vector<Sample> samples;
    Sample s;
    while (simulator.next(s))
        samples.push_back(s);
    const Calibration calibration = simulator.device().trueCalibration();
    const std::vector<GroundTruthStroke>& truth = simulator.strokes();

    std::printf("accelnav accuracy benchmark: %d simulated strokes of %.1f cm, %.0f Hz, %.0f counts/g, noise %.1f mg, seed %llu\n",
                sim.strokes, sim.lengthCm, sim.sampleRateHz, sim.countsPerG, sim.noiseMg,
                static_cast<unsigned long long>(sim.seed));
    std::printf("%zu samples (%.1f s of recording)\n\n", samples.size(), static_cast<double>(samples.size()) / sim.sampleRateHz);
    std::printf("%-28s %6s %8s %8s %8s %8s %8s %9s %9s\n", "pipeline", "n", "RMS cm", "mean cm", "median", "max cm",
                "<1 cm", "mean est", "covered");
    // seed Table 4.3 (errors) and Table 4.2 (mean distance), and the 62 % of §4.2, as printed.
    std::printf("%-28s %6d %8.3f %8.3f %8s %8.3f %7.0f%% %9.3f %9s\n", "seed Table 4.3 (printed)", 150, 1.2897,
                1.0713, "-", 2.9571, 62.0, 2.5723, "-");
    AccuracySummary appendix;
    if (seedAppendixSummary(std::string(ACCELNAV_DATA_DIR) + "/thesis/appendix_a.csv", appendix))
        printRow("seed Appendix A (per stroke)", appendix, false);

    double throughput = 0.0;
    struct Variant {
        const char* name;
        PipelineSettings settings;
    };
    std::vector<Variant> variants;
    variants.push_back({"thesis", presetSettings(Preset::Thesis, sim.sampleRateHz)});
    variants.push_back({"improved", presetSettings(Preset::Improved, sim.sampleRateHz)});
    {
        PipelineSettings v = presetSettings(Preset::Improved, sim.sampleRateHz);
        v.segmentation = SegmentationMode::Button;
        variants.push_back({"improved, button window", v});
    }
    {
        PipelineSettings v = presetSettings(Preset::Thesis, sim.sampleRateHz);
        v.zvc = ZvcMode::LinearDrift;
        variants.push_back({"thesis, ZVC eq. 5.36", v});
    }
    {
        PipelineSettings v = presetSettings(Preset::Thesis, sim.sampleRateHz);
        v.segmentation = SegmentationMode::Refined;
        variants.push_back({"thesis, refined window", v});
    }
    {
        PipelineSettings v = presetSettings(Preset::Improved, sim.sampleRateHz);
        v.gravity = GravityReference::ObservedMeans;
        variants.push_back({"improved, rest means", v});
    }
    {
        PipelineSettings v = presetSettings(Preset::Improved, sim.sampleRateHz);
        v.zvc = ZvcMode::Constant;
        variants.push_back({"improved, ZVC eq. 3.19", v});
    }
    {
        PipelineSettings v = presetSettings(Preset::Improved, sim.sampleRateHz);
        v.segmentation = SegmentationMode::Auto;
        variants.push_back({"improved, auto (no button)", v});
    }
    std::vector<AccuracySummary> all;
    std::vector<AccuracySummary> fast;
    for (const Variant& v : variants) {
        const Run run = runPipeline(v.settings, calibration, samples);
        const std::vector<StrokeMatch> matches = matchStrokes(truth, run.results);
        all.push_back(summarise(matches, truth.size(), run.results.size()));
        printRow(v.name, all.back());
        fast.push_back(summarise(matches, truth.size(), run.results.size(), 1.0));
        if (std::string(v.name) == "improved")
            throughput = static_cast<double>(samples.size()) / run.seconds;
    }
    std::printf("\nstrokes lasting at most 1 s:\n");
    for (std::size_t i = 0; i < variants.size(); ++i)
        printRow(variants[i].name, fast[i]);
    std::printf("\nimproved RMS / thesis RMS (all strokes): %.3f\n",
                all[0].rmsErrorCm > 0.0 ? all[1].rmsErrorCm / all[0].rmsErrorCm : 0.0);
    std::printf("throughput of the improved pipeline: %.3g samples/s (%.0f× real time at %.0f Hz)\n", throughput,
                throughput / sim.sampleRateHz, sim.sampleRateHz);
    return 0;
}
