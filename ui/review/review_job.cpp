#include "ui/review/review_job.h"

#include "dsp/stroke_pipeline.h"
#include "io/session_reader.h"
#include "report/imu_session_run.h"
#include "report/session_inputs.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QStringList>
#include <QThread>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace accelnav::ui {

namespace {

constexpr std::size_t kCheckEvery = 4096;   ///< samples between looks at the cancel flag

/// Why a run was stopped early.
struct Cancelled {};

} // namespace

QString ReviewChoice::label() const
{
    QStringList parts{QString::fromLatin1(dsp::toString(preset))};
    if (integrator)
        parts.append(QString::fromLatin1(dsp::toString(*integrator)));
    if (segmentation)
        parts.append(QString::fromLatin1(dsp::toString(*segmentation)));
    if (zvc)
        parts.append(QStringLiteral("zvc ") + QString::fromLatin1(dsp::toString(*zvc)));
    return parts.join(QStringLiteral(" · "));
}

ReviewChoice ReviewChoice::forSession(const ReviewSession& session) const
{
    if (session.hasGyro) {
        ReviewChoice imu;
        imu.preset = dsp::Preset::Imu;
        return imu;
    }
    ReviewChoice c = *this;
    if (c.preset == dsp::Preset::Imu)
        c.preset = dsp::Preset::Improved;
    return c;
}

std::vector<dsp::Vec3> ReviewRun::chainedPathM(std::size_t stroke) const
{
    std::vector<dsp::Vec3> path;
    if (stroke >= strokes.size() || stroke >= chained.size())
        return path;
    const std::size_t first = stroke + 1 - std::min(stroke + 1, static_cast<std::size_t>(std::max(1, chained[stroke].number)));
    for (std::size_t k = first; k <= stroke; ++k) {
        if (strokes[k].positionNavM.empty())
            path.push_back(chained[k].startPositionM);
        for (const dsp::Vec3& p : strokes[k].positionNavM)
            path.push_back(chained[k].startPositionM + p);
        path.push_back(chained[k].positionM);
    }
    return path;
}

std::optional<dsp::StrokeResult> ReviewRun::strokeWithTraces(const ReviewSession& session, std::size_t stroke) const
{
    if (choice.preset == dsp::Preset::Imu || stroke >= strokes.size() || stroke >= spans.size() || !spans[stroke].valid)
        return std::nullopt;
    const StrokeSpan& span = spans[stroke];
    if (span.first + span.count > session.samples.size())
        return std::nullopt;
    // The window as the segmenter cut it: the same calibrated samples and edges, so the
    // estimate is the listed one, now with its traces.
    const dsp::StrokePipeline pipeline(settings, calibration);
    dsp::StrokeWindow window;
    window.samples.reserve(span.count);
    for (std::size_t k = 0; k < span.count; ++k) {
        dsp::Sample s = session.samples[span.first + k];
        s.accelG = pipeline.calibration().apply(s.accelG);
        window.samples.push_back(s);
    }
    window.pressIndex = span.pressIndex;
    window.releaseIndex = span.releaseIndex;
    window.sampleRateHz = settings.sampleRateHz;
    window.endOfData = span.endOfData;
    const double period = 1.0 / settings.sampleRateHz;
    for (std::size_t k = 1; k < window.samples.size(); ++k) {
        const double step = window.samples[k].tS - window.samples[k - 1].tS;
        if (step > 1.5 * period)
            window.droppedSamples += static_cast<std::size_t>(std::lround(step / period)) - 1;
    }
    dsp::PipelineSettings withTraces = settings;
    withTraces.keepTraces = true;
    dsp::StrokeEstimator estimator(withTraces);
    return estimator.estimate(window, strokes[stroke].index);
}

/// State shared with the worker thread.
struct ReviewJob::Shared {
    // Inputs
    QString path;
    std::shared_ptr<const ReviewSession> session;   ///< null: read `path` first
    ReviewChoice choice;
    dsp::Calibration calibration;
    // Progress and control
    std::atomic<bool> cancel{false};
    std::atomic<int> stage{0};          ///< 0 reading, 1 processing
    std::atomic<double> fraction{0.0};
    // Outputs (written by the worker, read after it finished)
    std::shared_ptr<ReviewSession> loadedSession;
    std::shared_ptr<ReviewRun> run;
    QString error;
    bool wasCancelled = false;
};

namespace {

/// Finds a window's first sample by its time, from a hint (windows come in time order).
std::optional<std::size_t> findWindowStart(const std::vector<dsp::Sample>& samples, double tS, std::size_t hint)
{
    auto from = samples.begin() + static_cast<std::ptrdiff_t>(std::min(hint, samples.size()));
    if (from != samples.begin() && (from == samples.end() || from->tS > tS))
        from = samples.begin();
    auto it = std::lower_bound(from, samples.end(), tS, [](const dsp::Sample& s, double t) { return s.tS < t; });
    if (it == samples.end() || it->tS != tS)
        return std::nullopt;
    return static_cast<std::size_t>(it - samples.begin());
}

std::size_t indexOfTime(const std::vector<double>& tS, double t, std::size_t fallback)
{
    const auto it = std::find(tS.begin(), tS.end(), t);
    return it == tS.end() ? fallback : static_cast<std::size_t>(it - tS.begin());
}

/// The run's warnings about the calibration and the file, worded as accelnav-cli words them.
void addInputWarnings(const ReviewSession& session, const dsp::Calibration& calibration, ReviewRun& run)
{
    if (calibration.model == dsp::CalibrationModel::Identity)
        run.warnings.emplace_back("no calibration given: raw readings are taken as calibrated");
    for (const io::FileWarning& w : session.warnings)
        run.warnings.push_back(w.toString());
}

/// Feeds every sample of the session to `push`, looking at the cancel flag and reporting the
/// fraction done every kCheckEvery samples.
template <typename Push>
void forEachSample(const ReviewSession& session, const std::atomic<bool>* cancel, std::atomic<double>* fraction,
                   Push&& push)
{
    const std::size_t n = session.samples.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (i % kCheckEvery == 0) {
            if (cancel != nullptr && cancel->load())
                throw Cancelled{};
            if (fraction != nullptr)
                fraction->store(static_cast<double>(i) / static_cast<double>(n));
        }
        push(session.samples[i]);
    }
}

/// A button column never pressed cuts no stroke (unless the run cuts without it).
void addNeverPressedWarning(const ReviewSession& session, ReviewRun& run)
{
    const bool pressed = std::any_of(session.samples.begin(), session.samples.end(),
                                     [](const dsp::Sample& s) { return s.button; });
    if (auto w = report::neverPressedWarning(session.hasButton, pressed))
        run.warnings.push_back(std::move(*w));
}

/// Preset imu over the session, through the loop accelnav-cli process runs
/// (report/imu_session_run.h), so the review lists the strokes process --json writes.
ReviewRun runImuPipeline(const ReviewSession& session, const ReviewChoice& choice, const dsp::Calibration& calibration,
                         const std::atomic<bool>* cancel, std::atomic<double>* fraction)
{
    QElapsedTimer clock;
    clock.start();
    ReviewRun run;
    run.choice = choice;
    run.calibration = calibration;
    run.settings = dsp::presetSettings(dsp::Preset::Imu, session.sampleRateHz);
    addInputWarnings(session, calibration, run);
    if (!session.hasGyro) {
        run.warnings.emplace_back("preset imu needs a gyroscope (columns gx_dps, gy_dps, gz_dps); use preset improved");
        return run;
    }
    report::ImuSessionRun imu(report::imuSettingsFor(session.metadata, true), calibration, session.hasButton);
    forEachSample(session, cancel, fraction,
                  [&](const dsp::Sample& sample) { imu.push(sample, session.referenceTimesS); });
    imu.finish();
    run.strokes = std::move(imu.strokes());
    run.chained = imu.chained();
    run.spans.assign(run.strokes.size(), StrokeSpan{});
    for (std::string& w : imu.warnings())
        run.warnings.push_back(std::move(w));
    addNeverPressedWarning(session, run);
    run.elapsedS = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    return run;
}

ReviewRun runPipeline(const ReviewSession& session, const ReviewChoice& choice, const dsp::Calibration& calibration,
                      const std::atomic<bool>* cancel, std::atomic<double>* fraction)
{
    if (choice.preset == dsp::Preset::Imu)
        return runImuPipeline(session, choice, calibration, cancel, fraction);
    QElapsedTimer clock;
    clock.start();
    ReviewRun run;
    run.choice = choice;
    run.calibration = calibration;
    run.settings = choice.settingsFor(session.sampleRateHz, session.metadata.rangeG.value_or(0.0));
    dsp::PipelineSettings settings = run.settings;
    settings.keepTraces = true;   // only the window's time line is kept, to find it again
    dsp::StrokePipeline pipeline(settings, calibration);
    std::size_t hint = 0;

    auto keep = [&](dsp::StrokeResult&& r, bool endOfData) {
        StrokeSpan span;
        const std::vector<double>& t = r.traces.tS;
        if (!t.empty()) {
            if (const auto first = findWindowStart(session.samples, t.front(), hint)) {
                span.first = *first;
                span.count = t.size();
                span.valid = span.first + span.count <= session.samples.size()
                    && session.samples[span.first + span.count - 1].tS == t.back();
                span.pressIndex = indexOfTime(t, r.buttonStartS, 0);
                span.releaseIndex = indexOfTime(t, r.buttonEndS, t.size() - 1) + 1;
                span.endOfData = endOfData;
                hint = span.first;
            }
        }
        r.traces = {};
        run.strokes.push_back(std::move(r));
        run.spans.push_back(span);
    };

    forEachSample(session, cancel, fraction, [&](const dsp::Sample& sample) {
        if (auto r = pipeline.push(sample))
            keep(std::move(*r), false);
    });
    if (auto r = pipeline.finish())
        keep(std::move(*r), true);

    run.chained = dsp::chainStrokes(run.strokes, session.referenceTimesS);

    // The run's warnings, worded as accelnav-cli words them.
    addInputWarnings(session, calibration, run);
    if (pipeline.diagnostics().timeGaps > 0)
        run.warnings.push_back(std::to_string(pipeline.diagnostics().timeGaps) + " gaps in the time stamps");
    if (settings.segmentation != dsp::SegmentationMode::Auto)
        addNeverPressedWarning(session, run);
    run.elapsedS = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    return run;
}

/// Bytes per line near the start of a file, to turn lines read into a fraction.
double bytesPerLine(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return 40.0;
    const QByteArray head = file.read(64 * 1024);
    const qsizetype lines = head.count('\n');
    return lines > 0 ? static_cast<double>(head.size()) / static_cast<double>(lines) : 40.0;
}

} // namespace

ReviewRun ReviewJob::runNow(const ReviewSession& session, const ReviewChoice& choice, const dsp::Calibration& calibration)
{
    return runPipeline(session, choice, calibration, nullptr, nullptr);
}

ReviewJob::ReviewJob(QObject* parent)
    : QObject(parent)
    , m_poll(new QTimer(this))
{
    m_poll->setInterval(50);
    connect(m_poll, &QTimer::timeout, this, &ReviewJob::poll);
}

ReviewJob::~ReviewJob()
{
    if (m_thread != nullptr) {
        m_shared->cancel = true;
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
}

void ReviewJob::load(const QString& path, const ReviewChoice& choice, const dsp::Calibration& calibration)
{
    auto shared = std::make_shared<Shared>();
    shared->path = path;
    shared->choice = choice;
    shared->calibration = calibration;
    start(std::move(shared));
}

void ReviewJob::run(std::shared_ptr<const ReviewSession> session, const ReviewChoice& choice,
                    const dsp::Calibration& calibration)
{
    auto shared = std::make_shared<Shared>();
    shared->session = std::move(session);
    shared->choice = choice;
    shared->calibration = calibration;
    shared->stage = 1;
    start(std::move(shared));
}

void ReviewJob::cancel()
{
    if (m_shared)
        m_shared->cancel = true;
}

void ReviewJob::start(std::shared_ptr<Shared> shared)
{
    if (m_thread != nullptr) {
        m_shared->cancel = true;
        m_thread->wait();
        delete m_thread;
        m_thread = nullptr;
    }
    m_shared = shared;
    m_thread = QThread::create([shared] {
        try {
            std::shared_ptr<const ReviewSession> session = shared->session;
            if (!session) {
                auto loaded = std::make_shared<ReviewSession>();
                loaded->path = shared->path;
                io::SessionReader::Settings readerSettings;
                io::SessionReader reader(readerSettings);
                if (!reader.open(shared->path.toStdString())) {
                    shared->error = reader.error() ? QString::fromStdString(reader.error()->toString())
                                                   : shared->path + QStringLiteral(": cannot open");
                    return;
                }
                const double fileBytes = static_cast<double>(std::max<qint64>(1, QFileInfo(shared->path).size()));
                const double lineBytes = bytesPerLine(shared->path);
                dsp::Sample s;
                std::size_t count = 0;
                while (reader.next(s)) {
                    loaded->samples.push_back(s);
                    if (++count % kCheckEvery == 0) {
                        if (shared->cancel.load())
                            throw Cancelled{};
                        shared->fraction = std::min(
                            1.0, static_cast<double>(reader.diagnostics().lines) * lineBytes / fileBytes);
                    }
                }
                if (reader.error()) {
                    shared->error = QString::fromStdString(reader.error()->toString());
                    return;
                }
                loaded->metadata = reader.metadata();
                loaded->sampleRateHz = reader.sampleRateHz();
                loaded->sampleRateEstimated = reader.sampleRateEstimated();
                loaded->warnings = reader.warnings();
                loaded->referenceTimesS = reader.referenceTimesS();
                loaded->warningCount = reader.diagnostics().warnings;
                loaded->hasGyro = reader.hasGyroColumns();
                loaded->hasButton = reader.hasButtonColumn();
                if (!(loaded->sampleRateHz > 0.0)) {
                    shared->error = shared->path + QStringLiteral(": no sample rate in the file and too few samples to estimate it");
                    return;
                }
                shared->loadedSession = loaded;
                session = loaded;
                shared->choice = shared->choice.forSession(*loaded);
                shared->stage = 1;
                shared->fraction = 0.0;
            }
            auto run = std::make_shared<ReviewRun>(
                runPipeline(*session, shared->choice, shared->calibration, &shared->cancel, &shared->fraction));
            shared->run = std::move(run);
        } catch (const Cancelled&) {
            shared->wasCancelled = true;
        } catch (const std::bad_alloc&) {
            shared->error = shared->path + QStringLiteral(": not enough memory for this session");
        }
    });
    // QThread::finished comes from the worker just before it ends, so the thread may not read
    // as finished yet when this runs: workerDone waits for it instead of asking.
    const std::uint64_t generation = ++m_generation;
    connect(m_thread, &QThread::finished, this, [this, generation] { workerDone(generation); });
    m_poll->start();
    m_thread->start();
}

void ReviewJob::poll()
{
    if (!m_shared)
        return;
    const QString stage = m_shared->stage.load() == 0 ? tr("Reading the session") : tr("Running the pipeline");
    emit progressChanged(m_shared->fraction.load(), stage);
}

void ReviewJob::workerDone(std::uint64_t generation)
{
    if (m_thread == nullptr || generation != m_generation)
        return;   // a worker that start() or the destructor has already waited for
    m_poll->stop();
    m_thread->wait();
    delete m_thread;
    m_thread = nullptr;
    const std::shared_ptr<Shared> shared = std::exchange(m_shared, {});
    // A cancel that came after the worker's last look at the flag still wins: whoever asked
    // to stop gets no results.
    if (shared->wasCancelled || shared->cancel.load()) {
        emit cancelled();
        return;
    }
    if (!shared->error.isEmpty()) {
        emit failed(shared->error);
        return;
    }
    if (shared->loadedSession)
        emit loaded(shared->loadedSession);
    if (shared->run)
        emit finished(shared->run);
}

} // namespace accelnav::ui
