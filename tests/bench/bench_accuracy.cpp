// Accuracy of every preset and variant on every simulated family (simulator_scenarios.h),
// and on all families pooled, beside the seed's Table 4.3 and Appendix A. Each family
// is several sessions, each with its own device, noise and calibration fitted from a
// simulated calibration recording (six-position and full in turn), as a user would
// have them. A benchmark that prints figures, not a timed test.
//
//   bench_accuracy [--sessions K] [--strokes M] [--seed S] [--family NAME] [--markdown]
//                  [--worst N] [--first-seed F]
//
// --markdown prints the README's table (default preset, strokes of at most 1 s).
//
// Then the 6-axis families (imu-…, docs/simulator.md §5): per estimator (imuEstimators(),
// the accelerometer-only `improved` on the same accelerations beside the 6-axis ones) the
// per-stroke length error and the polygon's closure, the distance of the chained end of the
// last stroke from the true end (the start, for a closed polygon), median over sessions.
//   --laps L   polygons per 6-axis session (default 1)

#include "dsp/accuracy.h"
#include "dsp/inertial/imu_pipeline.h"
#include "dsp/inertial/pivot_calibration.h"
#include "dsp/pipeline_settings.h"
#include "dsp/position_tracker.h"
#include "dsp/statistics.h"
#include "dsp/simulator_scenarios.h"
#include "dsp/stroke_pipeline.h"
#include "bench_variants.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace accelnav::dsp;

namespace {

struct BenchOptions {
    int sessions = 8;
    int strokes = 25;
    std::uint64_t seed = 1;
    std::string family;   ///< empty: all
    bool markdown = false;
    int worst = 0;        ///< print this many worst strokes of the default preset per family
    std::uint64_t firstSeed = 0;   ///< non-zero: the sessions' seeds are firstSeed + i (as a test's)
    int laps = 1;                  ///< polygons per 6-axis session
};

BenchOptions parseOptions(int argc, char** argv)
{
    BenchOptions o;
    for (int i = 1; i < argc; ++i) {
        const bool hasValue = i + 1 < argc;
        if (!std::strcmp(argv[i], "--sessions") && hasValue)
            o.sessions = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--strokes") && hasValue)
            o.strokes = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--seed") && hasValue)
            o.seed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--family") && hasValue)
            o.family = argv[++i];
        else if (!std::strcmp(argv[i], "--first-seed") && hasValue)
            o.firstSeed = std::strtoull(argv[++i], nullptr, 10);
        else if (!std::strcmp(argv[i], "--worst") && hasValue)
            o.worst = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--laps") && hasValue)
            o.laps = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--markdown"))
            o.markdown = true;
    }
    return o;
}

std::vector<StrokeResult> runPipeline(const PipelineSettings& settings, const std::vector<Sample>& samples,
                                      double sampleRateHz, const Calibration& calibration)
{
    PipelineSettings s = settings;
    s.sampleRateHz = sampleRateHz;
    s.lowPass.sampleRateHz = sampleRateHz;
    StrokePipeline pipeline(s, calibration);
    std::vector<StrokeResult> results;
    for (const Sample& sample : samples)
        if (auto r = pipeline.push(sample))
            results.push_back(std::move(*r));
    if (auto r = pipeline.finish())
        results.push_back(std::move(*r));
    return results;
}

std::vector<StrokeResult> runPipeline(const PipelineSettings& settings, const SimulatedSession& session)
{
    return runPipeline(settings, session.samples, session.settings.sampleRateHz, session.calibration);
}

// --- the 6-axis families -----------------------------------------------------------------

/// What an estimator makes of a 6-axis session: its strokes and where it puts the tip at
/// the end of the last one, in the frame of the reference (the session's start).
struct ImuEstimate {
    std::vector<StrokeResult> strokes;
    Vec3 endPositionM = Vec3::Zero();
};

/// An estimator compared on the 6-axis families, given the session with the calibration a
/// user would have (SimulatedImuSession::calibration: the fitted accelerometer, the gyro
/// bias of the calibration recording's still poses, the tip offset).
struct ImuEstimator {
    std::string name;
    std::function<ImuEstimate(const SimulatedImuSession&)> run;
};

/// The accelerometer-only default on the same accelerations (the gyro columns unused); its
/// chained position from dsp::chainStrokes, with the reference at the start.
ImuEstimate accelerometerOnly(const SimulatedImuSession& session)
{
    ImuEstimate out;
    out.strokes = runPipeline(presetSettings(Preset::Improved), session.samples, session.settings.base.sampleRateHz,
                              session.calibration);
    const std::vector<ChainedStroke> chain = chainStrokes(out.strokes, {});
    if (!chain.empty())
        out.endPositionM = chain.back().positionM;
    return out;
}

/// Preset imu (docs/pipeline.md §14) with a calibration; its end is the last stroke's chained position.
ImuEstimate imuWithCalibration(const SimulatedImuSession& session, const Calibration& calibration)
{
    inertial::ImuPipeline pipeline({}, calibration, true);
    ImuEstimate out;
    auto keep = [&](std::vector<inertial::ImuStroke>&& done) {
        for (inertial::ImuStroke& d : done) {
            out.endPositionM = d.chained.positionM;
            out.strokes.push_back(std::move(d.stroke));
        }
    };
    for (const Sample& sample : session.samples)
        keep(pipeline.push(sample));
    keep(pipeline.finish());
    return out;
}

/// Preset imu with what the device's own pivot recording gives (docs/pipeline.md §15): the tip
/// offset, the gyro's scale errors and the accelerometer's rotation from the gyro.
ImuEstimate imuPreset(const SimulatedImuSession& session)
{
    const PivotCalibrationResult pivot = fitPivotCalibration(session.pivotRecording, session.calibration);
    Calibration calibration = session.calibration;
    if (pivot.accepted)
        calibration = withPivotResult(calibration, pivot);
    else
        calibration.tipOffsetCm.reset();
    return imuWithCalibration(session, calibration);
}

/// The same with the device's true tip offset: what the pivot fit costs.
ImuEstimate imuTrueTip(const SimulatedImuSession& session)
{
    return imuWithCalibration(session, session.calibration);
}

/// The same with the device's exact accelerometer inverse, its turn-on gyro bias, its gyro's
/// scale errors (the diagonal of its scale matrix) and its tip: what the calibration fits cost.
ImuEstimate imuExactDevice(const SimulatedImuSession& session)
{
    Calibration calibration = session.device.trueCalibration();
    calibration.gyroBiasDps = session.gyro.biasDps;
    calibration.gyroScaleError = Vec3(session.gyro.scaleMatrix.diagonal() - Vec3::Ones());
    calibration.tipOffsetCm = session.tipOffsetCm;
    return imuWithCalibration(session, calibration);
}

/// The estimators of the 6-axis rows, in print order.
std::vector<ImuEstimator> imuEstimators()
{
    return {
        {"imu (exact device)", imuExactDevice},
        {"imu (pivot-fitted tip)", imuPreset},
        {"imu (true tip)", imuTrueTip},
        {"improved (accelerometer only)", accelerometerOnly},
    };
}

/// One estimator over one 6-axis family.
struct ImuPooled {
    std::vector<StrokeMatch> matches;
    std::size_t truth = 0;
    std::size_t results = 0;
    std::vector<double> closureCm;   ///< per session
};

void printImuHeader()
{
    std::printf("  %-31s %5s %7s %7s %7s %7s %6s | %8s %8s\n", "estimator (all strokes)", "n", "RMS cm", "median", "max cm",
                ">0.5cm", "1sigma", "closure", "max");
    std::printf("  %-31s %5s %7s %7s %7s %7s %6s | %8s %8s\n", "", "", "length", "", "", "", "", "median cm", "cm");
}

void printImuRow(const std::string& name, const ImuPooled& p)
{
    const AccuracySummary s = summarise(p.matches, p.truth, p.results);
    std::size_t over = 0;
    for (const StrokeMatch& m : p.matches)
        over += m.errorCm > 0.5 ? 1 : 0;
    const double closureMax = p.closureCm.empty() ? 0.0 : *std::max_element(p.closureCm.begin(), p.closureCm.end());
    std::printf("  %-31s %5zu %7.3f %7.3f %7.3f %7zu %5.0f%% | %8.3f %8.3f\n", name.c_str(), s.strokes, s.rmsErrorCm,
                s.medianErrorCm, s.maxErrorCm, over, 100.0 * s.coveredAt1Sigma,
                p.closureCm.empty() ? 0.0 : median(p.closureCm), closureMax);
}

void runImuFamilies(const BenchOptions& options)
{
    const std::vector<ImuEstimator> estimators = imuEstimators();
    std::vector<ImuPooled> pooled(estimators.size());
    bool any = false;
    for (std::size_t f = 0; f < imuScenarios().size(); ++f) {
        const ImuScenario& scenario = imuScenarios()[f];
        if (!options.family.empty() && scenario.name != options.family)
            continue;
        if (!any)
            std::printf("\n6-axis pointers (docs/simulator.md §5): %d sessions x %d polygon(s) per family\n\n",
                        options.sessions, options.laps);
        any = true;
        std::vector<ImuPooled> family(estimators.size());
        for (int i = 0; i < options.sessions; ++i) {
            const std::uint64_t seed = options.firstSeed > 0 ? options.firstSeed + static_cast<std::uint64_t>(i)
                                                             : options.seed * 2000003ULL + 1000ULL * f + static_cast<std::uint64_t>(i);
            const ImuPointerSettings settings = *imuScenarioSettings(scenario.name, seed, scenario.sides * options.laps);
            const CalibrationModel model = i % 2 == 0 ? CalibrationModel::SixPosition : CalibrationModel::Full;
            const SimulatedImuSession session = simulateImuSession(settings, model);
            const Vec3 trueEndM = session.truth.empty() || !session.truth.back().tipEndCm
                ? Vec3::Zero()
                : Vec3(*session.truth.back().tipEndCm / 100.0);
            for (std::size_t e = 0; e < estimators.size(); ++e) {
                const ImuEstimate estimate = estimators[e].run(session);
                const std::vector<StrokeMatch> matches = matchStrokes(session.truth, estimate.strokes);
                family[e].matches.insert(family[e].matches.end(), matches.begin(), matches.end());
                family[e].truth += session.truth.size();
                family[e].results += estimate.strokes.size();
                family[e].closureCm.push_back(100.0 * (estimate.endPositionM - trueEndM).norm());
            }
        }
        std::printf("%.*s: %.*s\n", static_cast<int>(scenario.name.size()), scenario.name.data(),
                    static_cast<int>(scenario.models.size()), scenario.models.data());
        printImuHeader();
        for (std::size_t e = 0; e < estimators.size(); ++e) {
            printImuRow(estimators[e].name, family[e]);
            pooled[e].matches.insert(pooled[e].matches.end(), family[e].matches.begin(), family[e].matches.end());
            pooled[e].truth += family[e].truth;
            pooled[e].results += family[e].results;
            pooled[e].closureCm.insert(pooled[e].closureCm.end(), family[e].closureCm.begin(), family[e].closureCm.end());
        }
        std::printf("\n");
    }
    if (!any)
        return;
    std::printf("6-axis families pooled:\n");
    printImuHeader();
    for (std::size_t e = 0; e < estimators.size(); ++e)
        printImuRow(estimators[e].name, pooled[e]);
}

/// All matches of one variant over a family's sessions, and the counts behind them.
struct Pooled {
    std::vector<StrokeMatch> matches;
    std::size_t truth = 0;
    std::size_t results = 0;

    void add(const Pooled& other)
    {
        matches.insert(matches.end(), other.matches.begin(), other.matches.end());
        truth += other.truth;
        results += other.results;
    }
    [[nodiscard]] AccuracySummary summary(double maxDurationS = 1e9) const
    {
        return summarise(matches, truth, results, maxDurationS);
    }
};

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

void printHeader()
{
    std::printf("  %-31s %5s %7s %7s %7s %5s %6s %6s | %7s %5s %8s\n", "pipeline (strokes <= 1 s | all)", "n",
                "RMS cm", "median", "max cm", ">1cm", "1sigma", "2sigma", "RMS cm", "n", "mean est");
}

void printRow(const std::string& name, const AccuracySummary& fast, const AccuracySummary& all, bool hasUncertainty = true)
{
    char one[16] = "-";
    char two[16] = "-";
    if (hasUncertainty) {
        std::snprintf(one, sizeof one, "%.0f%%", 100.0 * fast.coveredAt1Sigma);
        std::snprintf(two, sizeof two, "%.0f%%", 100.0 * fast.coveredByUncertainty);
    }
    std::printf("  %-31s %5zu %7.3f %7.3f %7.3f %5zu %6s %6s | %7.3f %5zu %8.3f\n", name.c_str(), fast.strokes,
                fast.rmsErrorCm, fast.medianErrorCm, fast.maxErrorCm, fast.over1Cm, one, two, all.rmsErrorCm,
                all.strokes, all.meanEstimatedCm);
}

void printMarkdown(const std::vector<std::string>& names, const std::vector<Pooled>& improved, const Pooled& pooled)
{
    std::printf("| family | what it models | strokes ≤ 1 s | RMS cm | median cm | max cm | > 1 cm | within 1σ | within 2σ |\n");
    std::printf("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    auto row = [](const std::string& name, std::string_view models, const AccuracySummary& s) {
        std::printf("| %s | %.*s | %zu | %.3f | %.3f | %.3f | %zu | %.0f %% | %.0f %% |\n", name.c_str(),
                    static_cast<int>(models.size()), models.data(), s.strokes, s.rmsErrorCm, s.medianErrorCm,
                    s.maxErrorCm, s.over1Cm, 100.0 * s.coveredAt1Sigma, 100.0 * s.coveredByUncertainty);
    };
    for (std::size_t f = 0; f < names.size(); ++f) {
        std::string_view models;
        for (const SimulatorScenario& s : simulatorScenarios())
            if (s.name == names[f])
                models = s.models;
        row(names[f], models, improved[f].summary(1.0));
    }
    row("all pooled", "", pooled.summary(1.0));
}

} // namespace

int main(int argc, char** argv)
{
    const BenchOptions options = parseOptions(argc, argv);
    const std::vector<accelnav::bench::Variant> list = accelnav::bench::variants();

    std::printf("accelnav accuracy benchmark: %d sessions x %d strokes per family, seed %llu\n\n", options.sessions,
                options.strokes, static_cast<unsigned long long>(options.seed));
    if (!options.markdown) {
        std::printf("the seed (3 cm strokes, button lag, its own calibration):\n");
        printHeader();
        AccuracySummary appendix;
        if (seedAppendixSummary(std::string(ACCELNAV_DATA_DIR) + "/thesis/appendix_a.csv", appendix))
            printRow("seed Appendix A (per stroke)", appendix, appendix, false);
        std::printf("  seed Table 4.3 as printed: RMS 1.290 cm, mean 1.071, max 2.957, 62 %% under 1 cm, mean estimate 2.572 cm\n\n");
    }

    std::vector<Pooled> pooled(list.size());
    std::vector<std::string> familyNames;
    std::vector<Pooled> improvedPerFamily;
    double pipelineSeconds = 0.0;
    std::size_t pipelineSamples = 0;
    for (std::size_t f = 0; f < simulatorScenarios().size(); ++f) {
        const SimulatorScenario& scenario = simulatorScenarios()[f];
        if (!options.family.empty() && scenario.name != options.family)
            continue;
        std::vector<Pooled> family(list.size());
        struct Detail {
            double errorCm;
            std::string text;
        };
        std::vector<Detail> details;
        int refused = 0;
        for (int i = 0; i < options.sessions; ++i) {
            const std::uint64_t seed = options.firstSeed > 0 ? options.firstSeed + static_cast<std::uint64_t>(i)
                                                             : options.seed * 1000003ULL + 1000ULL * f + static_cast<std::uint64_t>(i);
            const SimulatorSettings settings = *scenarioSettings(scenario.name, seed, options.strokes);
            const CalibrationModel model = i % 2 == 0 ? CalibrationModel::SixPosition : CalibrationModel::Full;
            const SimulatedSession session = simulateSession(settings, model);
            refused += session.calibrationFitted ? 0 : 1;
            for (std::size_t v = 0; v < list.size(); ++v) {
                const auto start = std::chrono::steady_clock::now();
                const std::vector<StrokeResult> results = runPipeline(list[v].settings, session);
                if (v == 0) {
                    pipelineSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                    pipelineSamples += session.samples.size();
                }
                Pooled p;
                p.matches = matchStrokes(session.truth, results);
                if (v == 0 && options.worst > 0) {
                    for (const StrokeMatch& m : p.matches) {
                        const GroundTruthStroke& t = session.truth[static_cast<std::size_t>(m.truthIndex)];
                        const StrokeResult& r = results[static_cast<std::size_t>(m.resultIndex)];
                        char line[512];
                        const std::string warnings = accelnav::dsp::joinedCodes(r.warnings, " ");
                        std::snprintf(line, sizeof line,
                                      "seed %llu stroke %d: true %.2f cm in %.2f s (motion %.3f-%.3f, button %.3f-%.3f), "
                                      "est %.2f ± %.2f cm, window %.3f-%.3f, tilt change %.2f deg, noise %.1f mg %s",
                                      static_cast<unsigned long long>(seed), t.index, t.lengthCm,
                                      t.motionEndS - t.motionStartS, t.motionStartS, t.motionEndS, t.pressS, t.releaseS,
                                      m.estimatedCm, m.uncertaintyCm, r.startS, r.endS, r.tiltChangeDeg,
                                      settings.noiseMg, warnings.c_str());
                        details.push_back({m.errorCm, line});
                    }
                }
                p.truth = session.truth.size();
                p.results = results.size();
                family[v].add(p);
            }
        }
        for (std::size_t v = 0; v < list.size(); ++v)
            pooled[v].add(family[v]);
        familyNames.emplace_back(scenario.name);
        improvedPerFamily.push_back(family[0]);
        if (options.markdown)
            continue;
        std::printf("%.*s: %.*s", static_cast<int>(scenario.name.size()), scenario.name.data(),
                    static_cast<int>(scenario.models.size()), scenario.models.data());
        std::printf("%s\n", refused ? " (some calibrations refused: true inverse used)" : "");
        printHeader();
        for (std::size_t v = 0; v < list.size(); ++v)
            printRow(list[v].name, family[v].summary(1.0), family[v].summary());
        std::sort(details.begin(), details.end(), [](const Detail& a, const Detail& b) { return a.errorCm > b.errorCm; });
        for (std::size_t k = 0; k < details.size() && k < static_cast<std::size_t>(options.worst); ++k)
            std::printf("    worst: %s\n", details[k].text.c_str());
        std::printf("\n");
    }

    if (options.markdown) {
        printMarkdown(familyNames, improvedPerFamily, pooled[0]);
        return 0;
    }
    std::printf("all families pooled:\n");
    printHeader();
    for (std::size_t v = 0; v < list.size(); ++v)
        printRow(list[v].name, pooled[v].summary(1.0), pooled[v].summary());
    if (pipelineSeconds > 0.0)
        std::printf("\nthroughput of the improved pipeline: %.3g samples/s (%.0fx real time at 120 Hz)\n",
                    static_cast<double>(pipelineSamples) / pipelineSeconds,
                    static_cast<double>(pipelineSamples) / pipelineSeconds / 120.0);
    runImuFamilies(options);
    return 0;
}
