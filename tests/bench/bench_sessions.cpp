// Accuracy of every preset and variant (bench_variants.h) on a folder of session files
// with their ground truth, such as a set written by independent_sim/simulate_sets.py:
// the check of the estimator away from the project's own simulator.
//
//   bench_sessions DIR [--calibration CAL.json] [--max-duration-s 1]
//
// DIR holds session_*.csv with truth_*.json beside each (docs/formats.md §4 ground truth); the
// calibration defaults to DIR/cal_six.json.

#include "bench_variants.h"
#include "dsp/accuracy.h"
#include "dsp/stroke_pipeline.h"
#include "io/calibration_file.h"
#include "io/ground_truth_file.h"
#include "io/session_reader.h"

#include <QDir>
#include <QStringList>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace accelnav;

namespace {

struct Session {
    std::vector<dsp::Sample> samples;
    double sampleRateHz = 120.0;
    std::vector<dsp::GroundTruthStroke> truth;
};

bool readSession(const std::string& path, const std::string& truthPath, Session& out)
{
    io::SessionReader reader;
    if (!reader.open(path)) {
        std::fprintf(stderr, "%s\n", reader.error() ? reader.error()->toString().c_str() : path.c_str());
        return false;
    }
    out.sampleRateHz = reader.sampleRateHz();
    dsp::Sample s;
    while (reader.next(s))
        out.samples.push_back(s);
    io::GroundTruth truth;
    if (auto e = io::readGroundTruth(truthPath, truth)) {
        std::fprintf(stderr, "%s\n", e->toString().c_str());
        return false;
    }
    out.truth = truth.strokes;
    return true;
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_sessions DIR [--calibration CAL.json] [--max-duration-s 1]\n");
        return 2;
    }
    const std::string dir = argv[1];
    std::string calibrationPath = dir + "/cal_six.json";
    double maxDurationS = 1.0;
    int worst = 0;
    bool oracle = false;   // the button exactly over the true motion, button segmentation
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--oracle-window"))
            oracle = true;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--worst"))
            worst = std::atoi(argv[i + 1]);
        if (!std::strcmp(argv[i], "--calibration"))
            calibrationPath = argv[i + 1];
        else if (!std::strcmp(argv[i], "--max-duration-s"))
            maxDurationS = std::atof(argv[i + 1]);
    }
    dsp::Calibration calibration;
    if (auto e = io::readCalibration(calibrationPath, calibration)) {
        std::fprintf(stderr, "%s\n", e->toString().c_str());
        return 2;
    }
    const QStringList files = QDir(QString::fromStdString(dir)).entryList({"session_*.csv"}, QDir::Files, QDir::Name);
    std::vector<Session> sessions;
    for (const QString& file : files) {
        QString truthName = file;
        truthName.replace("session_", "truth_").replace(".csv", ".json");
        Session s;
        if (!readSession(dir + "/" + file.toStdString(), dir + "/" + truthName.toStdString(), s))
            continue;
        if (oracle)
            for (dsp::Sample& sample : s.samples) {
                sample.button = false;
                for (const dsp::GroundTruthStroke& t : s.truth)
                    sample.button = sample.button || (sample.tS >= t.motionStartS && sample.tS <= t.motionEndS);
            }
        sessions.push_back(std::move(s));
    }
    std::printf("%s: %zu sessions, calibration %s, strokes of at most %.2f s\n", dir.c_str(), sessions.size(),
                calibrationPath.c_str(), maxDurationS);
    std::printf("  %-31s %5s %7s %7s %7s %5s %6s %6s %8s\n", "pipeline", "n", "RMS cm", "median", "max cm", ">1cm",
                "1sigma", "2sigma", "mean est");
    for (const bench::Variant& v : bench::variants()) {
        std::vector<std::pair<double, std::string>> details;
        std::vector<dsp::StrokeMatch> matches;
        std::size_t truthCount = 0;
        std::size_t resultCount = 0;
        for (const Session& session : sessions) {
            dsp::PipelineSettings settings = v.settings;
            if (oracle)
                settings.segmentation = dsp::SegmentationMode::Button;
            settings.sampleRateHz = session.sampleRateHz;
            settings.lowPass.sampleRateHz = session.sampleRateHz;
            dsp::StrokePipeline pipeline(settings, calibration);
            std::vector<dsp::StrokeResult> results;
            for (const dsp::Sample& sample : session.samples)
                if (auto r = pipeline.push(sample))
                    results.push_back(std::move(*r));
            if (auto r = pipeline.finish())
                results.push_back(std::move(*r));
            const std::vector<dsp::StrokeMatch> m = dsp::matchStrokes(session.truth, results);
            for (const dsp::StrokeMatch& match : m) {
                const dsp::GroundTruthStroke& t = session.truth[static_cast<std::size_t>(match.truthIndex)];
                const dsp::StrokeResult& r = results[static_cast<std::size_t>(match.resultIndex)];
                char line[600];
                const std::string warnings = accelnav::dsp::joinedCodes(r.warnings, " ");
                const dsp::UncertaintyBreakdown& u = r.uncertainty;
                std::snprintf(line, sizeof line,
                              "%.2f cm in %.3f s (motion %.3f-%.3f, button %.3f-%.3f): est %.3f ± %.3f "
                              "[noise %.3f tilt %.3f bias %.3f seg %.3f res %.3f quant %.3f], window %.3f-%.3f, "
                              "tilt change %.2f° %s",
                              t.lengthCm, t.motionEndS - t.motionStartS, t.motionStartS, t.motionEndS, t.pressS,
                              t.releaseS, match.estimatedCm, match.uncertaintyCm, u.noiseCm, u.tiltCm, u.biasCm,
                              u.segmentationCm, u.resolutionCm, u.quantisationCm, r.startS, r.endS, r.tiltChangeDeg,
                              warnings.c_str());
                details.emplace_back(match.errorCm, line);
            }
            matches.insert(matches.end(), m.begin(), m.end());
            truthCount += session.truth.size();
            resultCount += results.size();
        }
        const dsp::AccuracySummary s = dsp::summarise(matches, truthCount, resultCount, maxDurationS);
        std::printf("  %-31s %5zu %7.3f %7.3f %7.3f %5zu %5.0f%% %5.0f%% %8.3f\n", v.name.c_str(), s.strokes,
                    s.rmsErrorCm, s.medianErrorCm, s.maxErrorCm, s.over1Cm, 100.0 * s.coveredAt1Sigma,
                    100.0 * s.coveredByUncertainty, s.meanEstimatedCm);
        if (worst > 0 && v.name == "improved") {
            std::sort(details.begin(), details.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
            for (std::size_t k = 0; k < details.size() && k < static_cast<std::size_t>(worst); ++k)
                std::printf("    worst: %s\n", details[k].second.c_str());
        }
    }
    return 0;
}
