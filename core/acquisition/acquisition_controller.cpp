#include "acquisition/acquisition_controller.h"

#include <QThread>

namespace accelnav::acquisition {

AcquisitionController::AcquisitionController(QObject* parent)
    : AcquisitionController(AcquisitionWorker::Settings{}, parent)
{
}

AcquisitionController::AcquisitionController(const AcquisitionWorker::Settings& workerSettings, QObject* parent)
    : QObject(parent)
    , m_thread(new QThread(this))
    , m_worker(new AcquisitionWorker(workerSettings))
{
    registerLiveTypes();
    m_thread->setObjectName(QStringLiteral("accelnav-acquisition"));
    m_worker->moveToThread(m_thread);
    // The worker is deleted on its own thread, as the thread ends.
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    // Worker → controller crosses threads: queued, so the slots of the receivers run here.
    connect(m_worker, &AcquisitionWorker::blockReady, this, &AcquisitionController::blockReady);
    connect(m_worker, &AcquisitionWorker::strokeFinished, this, &AcquisitionController::strokeFinished);
    connect(m_worker, &AcquisitionWorker::linkHealthChanged, this, &AcquisitionController::linkHealthChanged);
    connect(m_worker, &AcquisitionWorker::recorderStatusChanged, this, &AcquisitionController::recorderStatusChanged);
    connect(m_worker, &AcquisitionWorker::stopped, this, &AcquisitionController::stopped);
    m_thread->start();
}

AcquisitionController::~AcquisitionController()
{
    disconnect(m_worker, nullptr, this, nullptr);
    // The worker's stop is bounded (a serial source waits at most its stop timeout).
    QMetaObject::invokeMethod(m_worker, [worker = m_worker] { worker->stop(); }, Qt::BlockingQueuedConnection);
    m_thread->quit();
    if (!m_thread->wait(kThreadStopTimeoutMs))
        qWarning("accelnav: the acquisition thread did not stop within %d ms", kThreadStopTimeoutMs);
}

void AcquisitionController::start(const SourceConfig& config)
{
    QMetaObject::invokeMethod(m_worker, [worker = m_worker, config] { worker->start(config); }, Qt::QueuedConnection);
}

void AcquisitionController::stop()
{
    QMetaObject::invokeMethod(m_worker, [worker = m_worker] { worker->stop(); }, Qt::QueuedConnection);
}

void AcquisitionController::startRecording(const QString& path, bool recordRawBytes)
{
    QMetaObject::invokeMethod(
        m_worker, [worker = m_worker, path, recordRawBytes] { worker->startRecording(path, recordRawBytes); },
        Qt::QueuedConnection);
}

void AcquisitionController::stopRecording()
{
    QMetaObject::invokeMethod(m_worker, [worker = m_worker] { worker->stopRecording(); }, Qt::QueuedConnection);
}

void AcquisitionController::setCalibration(const dsp::Calibration& calibration)
{
    QMetaObject::invokeMethod(
        m_worker, [worker = m_worker, calibration] { worker->setCalibration(calibration); }, Qt::QueuedConnection);
}

void AcquisitionController::setPipelineSettings(const dsp::PipelineSettings& settings)
{
    QMetaObject::invokeMethod(
        m_worker, [worker = m_worker, settings] { worker->setPipelineSettings(settings); }, Qt::QueuedConnection);
}

} // namespace accelnav::acquisition
