#pragma once

// GUI-side owner of the acquisition thread (STYLE: the controller owns the QThread,
// the worker is created without a parent and moved to it, commands go queued).
//
// Both directions go through one mailbox guarded by a std::mutex: a command or a result is
// put in it, then a queued, argument-free signal wakes the other side, which takes out
// everything waiting, in order. So the values never cross the thread inside a Qt event, the
// hand-over is visible to ThreadSanitizer even with a Qt that is not instrumented, and a
// burst of results costs one wake-up.

#include "acquisition/acquisition_worker.h"
#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_settings.h"

#include <QObject>

#include <memory>

class QThread;

namespace accelnav::acquisition {

/// Starts and stops acquisition on a worker thread and relays its results as
/// signals on the thread that created the controller.
class AcquisitionController final : public QObject {
    Q_OBJECT
public:
    /// Bounded wait for the worker thread at destruction, ms.
    static constexpr int kThreadStopTimeoutMs = 5000;

    explicit AcquisitionController(QObject* parent = nullptr);
    explicit AcquisitionController(const AcquisitionWorker::Settings& workerSettings, QObject* parent = nullptr);
    ~AcquisitionController() override;   ///< stops the worker: stop, quit, bounded wait, delete

    // A deliberate mirror of AcquisitionWorker's slots and signals (acquisition_worker.h):
    // each slot here posts the same command to the worker's thread, each signal forwards
    // the worker's result on the GUI thread; the worker's header documents them.
public slots:
    void start(const accelnav::acquisition::SourceConfig& config);
    /// start, then startRecording in the same command: the worker runs no event in between, so
    /// the recording has the source's first sample even when it streams as fast as it can.
    void startRecordingFromTheFirstSample(const accelnav::acquisition::SourceConfig& config, const QString& path);
    void stop();
    void startRecording(const QString& path, bool recordRawBytes = false);
    void stopRecording();
    void setCalibration(const accelnav::dsp::Calibration& calibration);
    void setPipelineSettings(const accelnav::dsp::PipelineSettings& settings);
    /// Records "# reference: tS" in the session being recorded.
    void markReference(double tS);

signals:
    void blockReady(const accelnav::acquisition::LiveBlock& block);
    void strokeFinished(const accelnav::acquisition::LiveStroke& result);
    void linkHealthChanged(const accelnav::acquisition::LinkHealth& health);
    void recorderStatusChanged(const accelnav::acquisition::RecorderStatus& status);
    void stopped();

    /// Wake-ups across the thread (no arguments; the values wait in the mailbox).
    void commandsPosted(QPrivateSignal);
    void resultsPosted(QPrivateSignal);

private:
    struct Mailbox;

    void post(std::function<void(AcquisitionWorker&)> command);
    void deliverResults();

    QThread* m_thread = nullptr;
    AcquisitionWorker* m_worker = nullptr;
    std::shared_ptr<Mailbox> m_mailbox;
};

} // namespace accelnav::acquisition
