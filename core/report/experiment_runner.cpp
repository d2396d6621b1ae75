#include "report/experiment_runner.h"

#include "dsp/statistics.h"
#include "dsp/stroke_pipeline.h"
#include "io/ground_truth_file.h"
#include "io/session_reader.h"
#include "report/imu_session_run.h"
#include "report/session_inputs.h"
#include "report/thesis_appendix.h"

#include <QFileInfo>

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

namespace accelnav::report {

namespace {

/// How often (in samples) a long session looks at the cancel flag.
constexpr std::int64_t kCancelCheckSamples = 4096;

/// One estimate as the report keeps it: the result without its per-sample traces, and
/// the Appendix A columns computed from them.
struct Estimate {
    dsp::StrokeResult result;
    double accelMeanCmS2 = 0.0;
    double accelStdCmS2 = 0.0;
};

struct ConfigurationOutcome {
    std::vector<StrokeRow> rows;
    std::vector<Unmatched> unmatched;
    std::size_t truthCount = 0;
    std::size_t resultCount = 0;
};

struct SessionOutcome {
    std::optional<Skipped> skipped;
    std::vector<Skipped> configurationsSkipped;   ///< configurations this session could not run
    SessionSummary summary;
    std::vector<ConfigurationOutcome> configurations;
    bool cancelled = false;
};

/// The seed's Appendix A columns: mean and standard deviation of the navigation-frame
/// acceleration (gravity removed, before ZVC) along the stroke's displacement, over t1…t2.
void motionAcceleration(Estimate& e)
{
    const dsp::StrokeTraces& traces = e.result.traces;
    const double length = e.result.displacementM.norm();
    if (length <= 0.0 || traces.tS.size() != traces.accelNavMs2.size())
        return;
    const dsp::Vec3 direction = e.result.displacementM / length;
    std::vector<double> along;
    for (std::size_t k = 0; k < traces.tS.size(); ++k)
        if (traces.tS[k] >= e.result.startS && traces.tS[k] <= e.result.endS)
            along.push_back(100.0 * traces.accelNavMs2[k].dot(direction));
    const dsp::MeanStd stats = dsp::meanAndStd(along);
    e.accelMeanCmS2 = stats.mean;
    e.accelStdCmS2 = stats.std;
}

Estimate keepEstimate(dsp::StrokeResult&& result)
{
    Estimate e;
    e.result = std::move(result);
    motionAcceleration(e);
    // Moving empties in frees the memory: a long session keeps only its strokes' numbers.
    e.result.traces = dsp::StrokeTraces{};
    std::vector<double>().swap(e.result.trajectoryTS);
    std::vector<dsp::Vec3>().swap(e.result.positionNavM);
    return e;
}

/// The ground truth of a session, or the reason it has none.
std::optional<io::GroundTruth> loadGroundTruth(const std::string& session, const TruthSettings& truth,
                                               SessionOutcome& outcome)
{
    const std::vector<std::string> candidates = groundTruthCandidates(session, truth.groundTruthDirectory);
    const auto found = std::find_if(candidates.begin(), candidates.end(),
                                    [](const std::string& c) { return QFileInfo(QString::fromStdString(c)).isFile(); });
    if (found == candidates.end()) {
        std::string looked;
        for (const std::string& c : candidates)
            looked += (looked.empty() ? "" : ", ") + c;
        outcome.skipped = Skipped{session, session + ": no ground truth (looked for " + looked + ")", {}};
        return std::nullopt;
    }
    io::GroundTruth gt;
    if (const std::optional<io::FileError> error = io::readGroundTruth(*found, gt)) {
        outcome.skipped = Skipped{session, error->toString(), {}};
        return std::nullopt;
    }
    outcome.summary.groundTruth = *found;
    return gt;
}

/// One configuration's pipeline on one session: the accelerometer pipeline, preset imu's
/// (report/imu_session_run.h, as accelnav-cli process runs it) or none when the session
/// cannot feed it.
struct ConfigurationPipeline {
    std::optional<dsp::StrokePipeline> strokes;
    std::optional<ImuSessionRun> imu;
    std::vector<Estimate> estimates;
};

/// Whether the session has what the configuration reads: preset imu needs a gyroscope.
bool canRun(const Configuration& configuration, const io::SessionReader& reader)
{
    return configuration.choice.preset != dsp::Preset::Imu || reader.hasGyroColumns();
}

/// Streams the session once through one pipeline per configuration.
std::vector<std::vector<Estimate>> runPipelines(io::SessionReader& reader, const ExperimentSettings& settings,
                                                const std::atomic<bool>* cancel, SessionOutcome& outcome)
{
    const double rangeG = reader.metadata().rangeG.value_or(0.0);
    std::vector<ConfigurationPipeline> pipelines(settings.configurations.size());
    bool cutByButton = false;   // some configuration's strokes are cut by the button
    for (std::size_t k = 0; k < pipelines.size(); ++k) {
        const Configuration& c = settings.configurations[k];
        if (!canRun(c, reader)) {
            outcome.configurationsSkipped.push_back(
                {outcome.summary.path,
                 outcome.summary.path + ": configuration " + c.name
                     + " needs a gyroscope (columns gx_dps, gy_dps, gz_dps); scored by the other configurations only",
                 c.name});
        } else if (c.choice.preset == dsp::Preset::Imu) {
            pipelines[k].imu.emplace(imuSettingsFor(reader.metadata(), false), settings.calibration,
                                     reader.hasButtonColumn());
            cutByButton = true;
        } else {
            dsp::PipelineSettings s = c.choice.settingsFor(reader.sampleRateHz(), rangeG);
            s.keepTraces = true;   // for the acceleration columns; dropped stroke by stroke
            cutByButton = cutByButton || s.segmentation != dsp::SegmentationMode::Auto;
            pipelines[k].strokes.emplace(s, settings.calibration);
        }
    }
    dsp::Sample sample;
    std::int64_t count = 0;
    bool pressed = false;
    while (reader.next(sample)) {
        pressed = pressed || sample.button;
        if (++count % kCancelCheckSamples == 0 && cancel && cancel->load()) {
            outcome.cancelled = true;
            return {};
        }
        for (ConfigurationPipeline& p : pipelines) {
            if (p.imu)
                p.imu->push(sample, reader.referenceTimesS());
            else if (p.strokes)
                if (std::optional<dsp::StrokeResult> r = p.strokes->push(sample))
                    p.estimates.push_back(keepEstimate(std::move(*r)));
        }
    }
    std::vector<std::vector<Estimate>> estimates;
    for (ConfigurationPipeline& p : pipelines) {
        if (p.imu) {
            p.imu->finish();
            // Preset imu keeps no acceleration traces: its Appendix A acceleration columns stay 0.
            for (dsp::StrokeResult& r : p.imu->strokes())
                p.estimates.push_back(keepEstimate(std::move(r)));
        } else if (p.strokes) {
            if (std::optional<dsp::StrokeResult> r = p.strokes->finish())
                p.estimates.push_back(keepEstimate(std::move(*r)));
        }
        estimates.push_back(std::move(p.estimates));
    }
    outcome.summary.samples = count;
    if (cutByButton)
        if (auto w = neverPressedWarning(reader.hasButtonColumn(), pressed))
            outcome.summary.warnings.push_back(std::move(*w));
    return estimates;
}

std::vector<dsp::StrokeMatch> matchEstimates(const std::vector<dsp::StrokeResult>& results,
                                             const std::optional<io::GroundTruth>& truth, const TruthSettings& settings)
{
    if (!truth)
        return dsp::matchStrokesToLength(results, settings.expectedLengthCm);
    if (settings.match == MatchMode::ByOrder)
        return dsp::matchStrokesByOrder(truth->strokes, results);
    return dsp::matchStrokes(truth->strokes, results);
}

/// The rows of one configuration on one session, and what found no partner.
ConfigurationOutcome scoreConfiguration(const std::string& configuration, const std::string& session,
                                        const std::vector<Estimate>& estimates,
                                        const std::optional<io::GroundTruth>& truth, const TruthSettings& settings)
{
    std::vector<dsp::StrokeResult> results;
    for (const Estimate& e : estimates)
        results.push_back(e.result);
    const std::vector<dsp::StrokeMatch> matches = matchEstimates(results, truth, settings);

    ConfigurationOutcome out;
    out.resultCount = results.size();
    out.truthCount = truth ? truth->strokes.size() : results.size();
    // Matches name strokes by their index fields; a hand-written truth file may number
    // its strokes freely, so positions are looked up, not assumed.
    std::map<int, std::size_t> estimateAt;
    for (std::size_t k = 0; k < results.size(); ++k)
        estimateAt.emplace(results[k].index, k);
    std::map<int, std::size_t> truthAt;
    for (std::size_t k = 0; truth && k < truth->strokes.size(); ++k)
        truthAt.emplace(truth->strokes[k].index, k);
    std::vector<bool> estimateUsed(results.size(), false);
    std::vector<bool> truthUsed(truth ? truth->strokes.size() : 0, false);
    for (const dsp::StrokeMatch& m : matches) {
        const std::size_t at = estimateAt.at(m.resultIndex);
        const Estimate& e = estimates[at];
        out.rows.push_back({session, e.result.startS, e.result.durationS(), e.accelMeanCmS2, e.accelStdCmS2, m});
        estimateUsed[at] = true;
        if (truth)
            truthUsed[truthAt.at(m.truthIndex)] = true;
    }
    if (results.empty() && !truth)
        out.unmatched.push_back({configuration, session, Unmatched::Kind::NoStrokes, -1, 0.0});
    for (std::size_t k = 0; k < results.size(); ++k)
        if (!estimateUsed[k])
            out.unmatched.push_back({configuration, session, Unmatched::Kind::ExtraStroke, results[k].index,
                                     results[k].startS});
    for (std::size_t k = 0; k < truthUsed.size(); ++k)
        if (!truthUsed[k])
            out.unmatched.push_back({configuration, session, Unmatched::Kind::MissedStroke, truth->strokes[k].index,
                                     truth->strokes[k].pressS});
    return out;
}

SessionOutcome scoreSession(const std::string& session, const ExperimentSettings& settings,
                            const std::atomic<bool>* cancel)
{
    SessionOutcome outcome;
    outcome.summary.path = session;
    std::optional<io::GroundTruth> truth;
    if (settings.truth.kind == TruthKind::GroundTruthFiles) {
        truth = loadGroundTruth(session, settings.truth, outcome);
        if (!truth)
            return outcome;
    }
    io::SessionReader reader;
    if (!reader.open(session)) {
        outcome.skipped = Skipped{session, reader.error() ? reader.error()->toString() : session + ": cannot open", {}};
        return outcome;
    }
    outcome.summary.sampleRateHz = reader.sampleRateHz();
    const std::vector<std::vector<Estimate>> estimates = runPipelines(reader, settings, cancel, outcome);
    if (outcome.cancelled)
        return outcome;
    // A session that stops on a bad line is left out whole: half a session would skew
    // the statistics without saying so.
    if (reader.error()) {
        outcome.skipped = Skipped{session, reader.error()->toString(), {}};
        return outcome;
    }
    for (const io::FileWarning& w : reader.warnings())
        outcome.summary.warnings.push_back(w.toString());
    for (std::size_t k = 0; k < settings.configurations.size(); ++k)
        outcome.configurations.push_back(canRun(settings.configurations[k], reader)
                                             ? scoreConfiguration(settings.configurations[k].name, session,
                                                                  estimates[k], truth, settings.truth)
                                             : ConfigurationOutcome{});
    return outcome;
}

/// Runs task(0 … count−1) on `jobs` threads, each index once, in no particular order.
template <typename Task>
void runTasks(std::size_t count, int jobs, const Task& task)
{
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < count; i = next++)
            task(i);
    };
    std::vector<std::jthread> threads;
    const auto extra = static_cast<std::size_t>(std::max(jobs, 1) - 1);
    for (std::size_t k = 0; k < std::min(extra, count); ++k)
        threads.emplace_back(worker);
    worker();
}

/// Puts the sessions' outcomes together in the order the sessions were given.
void assemble(const ExperimentSettings& settings, std::vector<SessionOutcome>& outcomes, ExperimentReport& report)
{
    std::vector<std::size_t> truthCount(settings.configurations.size(), 0);
    std::vector<std::size_t> resultCount(settings.configurations.size(), 0);
    for (const Configuration& c : settings.configurations) {
        ConfigurationReport r;
        r.name = c.name;
        r.choice = c.choice;
        report.configurations.push_back(std::move(r));
    }
    for (SessionOutcome& o : outcomes) {
        report.cancelled = report.cancelled || o.cancelled;
        if (o.skipped) {
            report.skipped.push_back(*o.skipped);
            continue;
        }
        if (o.cancelled || o.configurations.size() != settings.configurations.size())
            continue;
        report.sessions.push_back(o.summary);
        report.skipped.insert(report.skipped.end(), o.configurationsSkipped.begin(), o.configurationsSkipped.end());
        for (std::size_t k = 0; k < o.configurations.size(); ++k) {
            ConfigurationOutcome& c = o.configurations[k];
            std::vector<StrokeRow>& rows = report.configurations[k].strokes;
            rows.insert(rows.end(), c.rows.begin(), c.rows.end());
            report.unmatched.insert(report.unmatched.end(), c.unmatched.begin(), c.unmatched.end());
            truthCount[k] += c.truthCount;
            resultCount[k] += c.resultCount;
        }
    }
    for (std::size_t k = 0; k < report.configurations.size(); ++k)
        computeStatistics(report.configurations[k], truthCount[k], resultCount[k]);
}

} // namespace

int effectiveJobs(int jobs)
{
    if (jobs > 0)
        return jobs;
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ExperimentReport runExperiment(const ExperimentSettings& settings, const ProgressCallback& progress,
                               const std::atomic<bool>* cancel)
{
    ExperimentReport report;
    report.truth = settings.truth;
    report.calibrationPath = settings.calibrationPath;
    report.calibration = settings.calibration;

    SessionInputs inputs = expandSessionInputs(settings.sessions);
    std::vector<SessionOutcome> outcomes(inputs.files.size());
    std::mutex progressMutex;
    std::size_t done = 0;
    runTasks(inputs.files.size(), effectiveJobs(settings.jobs), [&](std::size_t i) {
        if (cancel && cancel->load()) {
            outcomes[i].cancelled = true;
            return;
        }
        try {
            outcomes[i] = scoreSession(inputs.files[i], settings, cancel);
        } catch (const std::exception& e) {
            // Out of memory on one huge session should not lose the others.
            outcomes[i] = SessionOutcome{};
            outcomes[i].skipped = Skipped{inputs.files[i], inputs.files[i] + ": " + e.what(), {}};
        }
        const std::lock_guard lock(progressMutex);
        ++done;
        if (progress)
            progress(done, inputs.files.size());
    });
    report.skipped = std::move(inputs.skipped);
    assemble(settings, outcomes, report);
    if (settings.withThesisAppendix)
        report.configurations.push_back(thesisAppendix());
    return report;
}

} // namespace accelnav::report
