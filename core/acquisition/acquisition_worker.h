#pragma once

// The acquisition worker: lives on its own thread (AcquisitionController owns it), creates
// the source there, and runs every sample through the recorder, a display filter and the
// streaming pipeline: StrokePipeline for an accelerometer, ImuPipeline for samples with a gyro
// (LivePipeline decides at the first sample, docs/architecture.md §3). The GUI side gets blocks at 20–50 Hz, never a signal per sample:
// a block goes out as soon as samples arrive unless one went out less than
// minBlockInterval ago, and an empty one at least every maxBlockInterval to carry the
// link health. A finished stroke goes out at once, and the recording is flushed with it.
//
// Link health: the source reports Connecting/Connected/Disconnected/Finished; the worker adds
// Stale when a connected source has sent nothing for staleAfterS (the watchdog), the measured
// rate over the last second, the counters and the age of the last sample.

#include "acquisition/live_pipeline.h"
#include "acquisition/live_types.h"
#include "acquisition/session_recorder.h"
#include "acquisition/steady_time.h"
#include "dsp/calibration.h"
#include "dsp/fir_filter.h"
#include "dsp/pipeline_settings.h"

#include <QObject>
#include <QString>

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

class QTimer;

namespace accelnav::acquisition {

class SampleSource;

/// Runs one source through the pipeline and the recorder on the thread it lives on.
class AcquisitionWorker final : public QObject {
    Q_OBJECT
public:
    struct Settings {
        std::chrono::milliseconds minBlockInterval{20};    ///< blocks at most 50 Hz
        std::chrono::milliseconds maxBlockInterval{50};    ///< and at least 20 Hz while running (empty ones carry the health)
        std::chrono::milliseconds flushInterval{200};      ///< the recording reaches the OS at least this often (docs/architecture.md §5: at most 250 ms)
        std::chrono::milliseconds healthInterval{1000};    ///< measured-rate window and linkHealthChanged/recorderStatusChanged period
        std::size_t maxBlockSamples = 8192;  ///< a block this full goes out at once (fast replay)
    };

    /// Created without a parent, then moved to its thread.
    AcquisitionWorker();
    explicit AcquisitionWorker(const Settings& settings);
    ~AcquisitionWorker() override;

    /// The source built for a configuration (the QSerialPort of a serial one is created by its start()).
    [[nodiscard]] static SampleSource* createSource(const SourceConfig& config, QObject* parent);

    [[nodiscard]] bool isRunning() const { return m_source != nullptr; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }

public slots:
    /// Stops any running source (ending its recording), builds the new one and starts it, and
    /// opens a recording requested before.
    void start(const accelnav::acquisition::SourceConfig& config);
    /// Stops the source, closes the last stroke and the recording, then emits stopped().
    void stop();
    /// Records every sample from now on (a pending request if nothing runs yet: it opens at start()).
    void startRecording(const QString& path, bool recordRawBytes = false);
    void stopRecording();
    /// Applies from the next sample; a stroke in progress is dropped.
    void setCalibration(const accelnav::dsp::Calibration& calibration);
    /// Applies from the next sample (the rate follows the source); a stroke in progress is dropped.
    /// Settings whose low-pass cannot be designed are refused: linkHealthChanged says why.
    void setPipelineSettings(const accelnav::dsp::PipelineSettings& settings);
    /// Records "# reference: tS" in the session being recorded (docs/pipeline.md §11); preset imu:
    /// the filter's frame is re-origined at the rest at tS (docs/pipeline.md §14.1).
    void markReference(double tS);

signals:
    void blockReady(const accelnav::acquisition::LiveBlock& block);
    /// A stroke ended; preset imu: with its place from the filter (LiveStroke::chained).
    void strokeFinished(const accelnav::acquisition::LiveStroke& result);
    void linkHealthChanged(const accelnav::acquisition::LinkHealth& health);
    void recorderStatusChanged(const accelnav::acquisition::RecorderStatus& status);
    /// The source stopped (asked, or the end of a replay/simulation); everything is closed.
    void stopped();

private:
    void onSamples(const std::vector<dsp::Sample>& samples, SteadyTime capturedAt);
    void onRawBytes(const QByteArray& bytes);
    void onGap(double fromS, double toS);
    void onSourceState(LinkHealth::State state, const QString& message);
    void onTick();
    void stopSource(LinkHealth::State finalState, bool emitStopped);
    void rebuildPipeline();
    void openRecording();
    void closeRecording();
    void emitBlock();
    void scheduleBlock(SteadyTime now);
    void emitStrokes(const std::vector<LiveStroke>& strokes);
    /// The data stopped (link lost, stale): a stroke already released is finished from the rest received.
    void finishEndedStroke();
    void setState(LinkHealth::State state);
    void refreshHealth(SteadyTime now);
    void emitRecorderStatus();

    Settings m_settings;
    SourceConfig m_config;
    SampleSource* m_source = nullptr;
    QTimer* m_tickTimer = nullptr;
    QTimer* m_blockTimer = nullptr;

    dsp::Calibration m_calibration;
    dsp::PipelineSettings m_pipelineSettings;
    std::optional<LivePipeline> m_pipeline;
    std::size_t m_pressesTooShortBefore = 0;   ///< counted by this source's earlier pipelines (rebuilt on new settings)
    dsp::FirFilter m_displayFilter;

    LiveBlock m_block;
    LinkHealth m_health;
    LinkHealth::State m_sourceState = LinkHealth::State::Stopped;
    SteadyTime m_lastBlock;
    SteadyTime m_lastSample;   ///< capture time of the newest sample, or of the connection before any
    SteadyTime m_lastFlush;
    SteadyTime m_rateWindowStart;
    quint64 m_rateWindowSamples = 0;
    bool m_finishing = false;

    SessionRecorder m_recorder;
    bool m_recordingRequested = false;
    QString m_recordingPath;
    bool m_recordRawBytes = false;
};

} // namespace accelnav::acquisition
