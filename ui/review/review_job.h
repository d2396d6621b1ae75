#pragma once

// The session review's work off the GUI thread: reading a session file and running it
// through the streaming pipeline, exactly as `accelnav-cli process` does, with progress
// and cancellation for long files. One stroke's per-sample traces (the seed's figures
// 4.1–4.9) are recomputed on demand, so a long session keeps only its strokes' results.

#include "dsp/calibration.h"
#include "dsp/pipeline_choice.h"
#include "dsp/pipeline_settings.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_estimator.h"
#include "io/file_error.h"
#include "io/session_format.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class QThread;
class QTimer;

namespace accelnav::ui {

/// A session file in memory, as the review needs it.
struct ReviewSession {
    QString path;
    io::SessionMetadata metadata;
    double sampleRateHz = 0.0;
    bool sampleRateEstimated = false;
    std::vector<dsp::Sample> samples;      ///< raw readings
    std::vector<io::FileWarning> warnings;
    std::int64_t warningCount = 0;         ///< all warnings, kept or not
    std::vector<double> referenceTimesS;   ///< its "# reference:" lines (docs/pipeline.md §11), replayed by every run
    bool hasGyro = false;                  ///< gyro columns (a 6-axis session or an x-io CSV): preset imu can run
    bool hasButton = false;                ///< a button column; without one preset imu cuts at the rests it finds
};

/// The pipeline choices of a run: a preset and what is changed from it (docs/cli.md §2 options).
struct ReviewChoice : dsp::PipelineChoice {
    /// "improved", or "thesis · simpson38 · auto" when something was changed.
    [[nodiscard]] QString label() const;
    /// The choice a newly opened session starts with, as accelnav-cli process chooses
    /// (docs/pipeline.md §14): preset imu for a session with a gyro, and an accelerometer
    /// preset (improved, for imu) for one without.
    [[nodiscard]] ReviewChoice forSession(const ReviewSession& session) const;
};

/// Where one stroke's window lies in the session, to recompute its traces.
struct StrokeSpan {
    bool valid = false;
    std::size_t first = 0;          ///< index of the window's first sample in the session
    std::size_t count = 0;
    std::size_t pressIndex = 0;     ///< within the window
    std::size_t releaseIndex = 0;
    bool endOfData = false;
};

/// One run of the pipeline over a session.
struct ReviewRun {
    ReviewChoice choice;
    dsp::PipelineSettings settings;
    dsp::Calibration calibration;          ///< as given; the pipeline may reduce it (thesis)
    std::vector<dsp::StrokeResult> strokes;   ///< without traces, trajectories kept
    std::vector<StrokeSpan> spans;            ///< per stroke
    std::vector<dsp::ChainedStroke> chained;  ///< per stroke: placed from the session's references, as live
                                              ///< (preset imu: the tip in the filter's frame, as process --json)
    std::vector<std::string> warnings;        ///< of the run, as accelnav-cli reports them
    double elapsedS = 0.0;

    /// The stroke with its per-sample traces, recomputed from the session (figures 4.1–4.9);
    /// none for preset imu, whose strokes keep their tip path only.
    [[nodiscard]] std::optional<dsp::StrokeResult> strokeWithTraces(const ReviewSession& session, std::size_t stroke) const;
    /// Preset imu: the tip's path in the reference's frame from the first stroke of the
    /// chain `stroke` belongs to up to the end of `stroke`, m (docs/pipeline.md §14.1).
    [[nodiscard]] std::vector<dsp::Vec3> chainedPathM(std::size_t stroke) const;
};

/// Runs one load or pipeline run at a time on a worker thread.
class ReviewJob final : public QObject {
    Q_OBJECT
public:
    explicit ReviewJob(QObject* parent = nullptr);
    ~ReviewJob() override;   ///< cancels and waits for the worker

    /// Reads the file, then runs the pipeline on it.
    void load(const QString& path, const ReviewChoice& choice, const dsp::Calibration& calibration);
    /// Runs the pipeline on a session already read.
    void run(std::shared_ptr<const ReviewSession> session, const ReviewChoice& choice,
             const dsp::Calibration& calibration);
    void cancel();

    [[nodiscard]] bool busy() const { return m_thread != nullptr; }

    /// The whole run of a session, synchronously (tests, the CLI comparison).
    [[nodiscard]] static ReviewRun runNow(const ReviewSession& session, const ReviewChoice& choice,
                                          const dsp::Calibration& calibration);

signals:
    /// fraction 0 … 1 of the current stage ("reading" or "processing").
    void progressChanged(double fraction, const QString& stage);
    void loaded(std::shared_ptr<const accelnav::ui::ReviewSession> session);
    void finished(std::shared_ptr<const accelnav::ui::ReviewRun> run);
    void failed(const QString& message);
    void cancelled();

private:
    struct Shared;
    void start(std::shared_ptr<Shared> shared);
    /// The worker of job `generation` has ended (its QThread::finished, queued).
    void workerDone(std::uint64_t generation);
    void poll();

    std::shared_ptr<Shared> m_shared;
    QThread* m_thread = nullptr;
    std::uint64_t m_generation = 0;   ///< counts the jobs started, so that an earlier worker's end is told apart
    QTimer* m_poll;
};

} // namespace accelnav::ui
