#include "acquisition/acquisition_controller.h"

#include <QThread>

#include <deque>
#include <functional>
#include <mutex>
#include <utility>
#include <variant>

namespace accelnav::acquisition {

namespace {

struct StoppedResult {};

using Result = std::variant<LiveBlock, LiveStroke, LinkHealth, RecorderStatus, StoppedResult>;

} // namespace

/// Commands to the worker and results from it; each side takes out under the lock.
struct AcquisitionController::Mailbox {
    std::mutex mutex;
    std::deque<std::function<void(AcquisitionWorker&)>> commands;
    std::deque<Result> results;
};

AcquisitionController::AcquisitionController(QObject* parent)
    : AcquisitionController(AcquisitionWorker::Settings{}, parent)
{
}

AcquisitionController::AcquisitionController(const AcquisitionWorker::Settings& workerSettings, QObject* parent)
    : QObject(parent)
    , m_thread(new QThread(this))
    , m_worker(new AcquisitionWorker(workerSettings))
    , m_mailbox(std::make_shared<Mailbox>())
{
    registerLiveTypes();
    m_thread->setObjectName(QStringLiteral("accelnav-acquisition"));
    m_worker->moveToThread(m_thread);
    // The worker is deleted on its own thread, as the thread ends.
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);

    // GUI thread → worker: run every waiting command, in order, on the worker's thread.
    connect(this, &AcquisitionController::commandsPosted, m_worker,
            [mailbox = m_mailbox, worker = m_worker] {
                for (;;) {
                    std::function<void(AcquisitionWorker&)> command;
                    {
                        const std::lock_guard lock(mailbox->mutex);
                        if (mailbox->commands.empty())
                            return;
                        command = std::move(mailbox->commands.front());
                        mailbox->commands.pop_front();
                    }
                    command(*worker);
                }
            },
            Qt::QueuedConnection);

    // Worker → GUI thread: results are queued on the worker's thread (direct connections),
    // and the first one of a batch wakes the controller.
    auto relay = [this, mailbox = m_mailbox](Result result) {
        bool wake = false;
        {
            const std::lock_guard lock(mailbox->mutex);
            wake = mailbox->results.empty();
            mailbox->results.push_back(std::move(result));
        }
        if (wake)
            emit resultsPosted(QPrivateSignal());
    };
    connect(m_worker, &AcquisitionWorker::blockReady, m_worker, [relay](const LiveBlock& b) { relay(b); },
            Qt::DirectConnection);
    connect(m_worker, &AcquisitionWorker::strokeFinished, m_worker, [relay](const LiveStroke& r) { relay(r); },
            Qt::DirectConnection);
    connect(m_worker, &AcquisitionWorker::linkHealthChanged, m_worker, [relay](const LinkHealth& h) { relay(h); },
            Qt::DirectConnection);
    connect(m_worker, &AcquisitionWorker::recorderStatusChanged, m_worker,
            [relay](const RecorderStatus& s) { relay(s); }, Qt::DirectConnection);
    connect(m_worker, &AcquisitionWorker::stopped, m_worker, [relay] { relay(StoppedResult{}); }, Qt::DirectConnection);
    connect(this, &AcquisitionController::resultsPosted, this, &AcquisitionController::deliverResults,
            Qt::QueuedConnection);

    m_thread->start();
}

AcquisitionController::~AcquisitionController()
{
    // The worker's stop is bounded (a serial source waits at most its stop timeout); what it
    // reports on the way is dropped with the mailbox.
    QMetaObject::invokeMethod(m_worker, "stop", Qt::BlockingQueuedConnection);
    m_thread->quit();
    if (!m_thread->wait(kThreadStopTimeoutMs))
        qWarning("accelnav: the acquisition thread did not stop within %d ms", kThreadStopTimeoutMs);
}

void AcquisitionController::post(std::function<void(AcquisitionWorker&)> command)
{
    bool wake = false;
    {
        const std::lock_guard lock(m_mailbox->mutex);
        wake = m_mailbox->commands.empty();
        m_mailbox->commands.push_back(std::move(command));
    }
    if (wake)
        emit commandsPosted(QPrivateSignal());
}

void AcquisitionController::deliverResults()
{
    std::deque<Result> results;
    {
        const std::lock_guard lock(m_mailbox->mutex);
        results.swap(m_mailbox->results);
    }
    for (const Result& result : results) {
        if (const auto* block = std::get_if<LiveBlock>(&result))
            emit blockReady(*block);
        else if (const auto* stroke = std::get_if<LiveStroke>(&result))
            emit strokeFinished(*stroke);
        else if (const auto* health = std::get_if<LinkHealth>(&result))
            emit linkHealthChanged(*health);
        else if (const auto* status = std::get_if<RecorderStatus>(&result))
            emit recorderStatusChanged(*status);
        else
            emit stopped();
    }
}

void AcquisitionController::start(const SourceConfig& config)
{
    post([config](AcquisitionWorker& worker) { worker.start(config); });
}

void AcquisitionController::startRecordingFromTheFirstSample(const SourceConfig& config, const QString& path)
{
    post([config, path](AcquisitionWorker& worker) {
        worker.start(config);
        worker.startRecording(path);
    });
}

void AcquisitionController::stop()
{
    post([](AcquisitionWorker& worker) { worker.stop(); });
}

void AcquisitionController::startRecording(const QString& path, bool recordRawBytes)
{
    post([path, recordRawBytes](AcquisitionWorker& worker) { worker.startRecording(path, recordRawBytes); });
}

void AcquisitionController::stopRecording()
{
    post([](AcquisitionWorker& worker) { worker.stopRecording(); });
}

void AcquisitionController::setCalibration(const dsp::Calibration& calibration)
{
    post([calibration](AcquisitionWorker& worker) { worker.setCalibration(calibration); });
}

void AcquisitionController::setPipelineSettings(const dsp::PipelineSettings& settings)
{
    post([settings](AcquisitionWorker& worker) { worker.setPipelineSettings(settings); });
}

void AcquisitionController::markReference(double tS)
{
    post([tS](AcquisitionWorker& worker) { worker.markReference(tS); });
}

} // namespace accelnav::acquisition
