#pragma once

// GUI-side owner of the acquisition thread (STYLE: the controller owns the QThread,
// the worker is created without a parent and moved to it, commands go queued).

#include "acquisition/acquisition_worker.h"
#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_settings.h"

#include <QObject>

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

public slots:
    void start(const accelnav::acquisition::SourceConfig& config);
    void stop();
    void startRecording(const QString& path, bool recordRawBytes = false);
    void stopRecording();
    void setCalibration(const accelnav::dsp::Calibration& calibration);
    void setPipelineSettings(const accelnav::dsp::PipelineSettings& settings);

signals:
    void blockReady(const accelnav::acquisition::LiveBlock& block);
    void strokeFinished(const accelnav::dsp::StrokeResult& result);
    void linkHealthChanged(const accelnav::acquisition::LinkHealth& health);
    void recorderStatusChanged(const accelnav::acquisition::RecorderStatus& status);
    void stopped();

private:
    QThread* m_thread = nullptr;
    AcquisitionWorker* m_worker = nullptr;
};

} // namespace accelnav::acquisition
