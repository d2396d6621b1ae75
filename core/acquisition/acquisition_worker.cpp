#include "acquisition/acquisition_worker.h"

#include "acquisition/file_replay_source.h"
#include "acquisition/sample_source.h"
#include "acquisition/serial_source.h"
#include "acquisition/simulated_source.h"
#include "dsp/tilt.h"
#include "io/zstar3_protocol.h"

#include <QDateTime>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace accelnav::acquisition {

AcquisitionWorker::AcquisitionWorker()
    : AcquisitionWorker(Settings{})
{
}

AcquisitionWorker::AcquisitionWorker(const Settings& settings)
    : QObject(nullptr)
    , m_settings(settings)
    , m_pipelineSettings(dsp::presetSettings(dsp::Preset::Improved))
{
    using std::chrono::milliseconds;
    m_settings.minBlockInterval = std::max(milliseconds{1}, m_settings.minBlockInterval);
    m_settings.maxBlockInterval = std::max(m_settings.minBlockInterval, m_settings.maxBlockInterval);
    m_settings.flushInterval = std::max(milliseconds{1}, m_settings.flushInterval);
    m_settings.healthInterval = std::max(milliseconds{1}, m_settings.healthInterval);
    m_settings.maxBlockSamples = std::max<std::size_t>(16, m_settings.maxBlockSamples);
    // Children move with the worker to its thread; they are only started there.
    m_tickTimer = new QTimer(this);
    m_tickTimer->setTimerType(Qt::PreciseTimer);
    connect(m_tickTimer, &QTimer::timeout, this, &AcquisitionWorker::onTick);
    m_blockTimer = new QTimer(this);
    m_blockTimer->setSingleShot(true);
    m_blockTimer->setTimerType(Qt::PreciseTimer);
    connect(m_blockTimer, &QTimer::timeout, this, &AcquisitionWorker::emitBlock);
}

AcquisitionWorker::~AcquisitionWorker()
{
    if (m_source) {
        m_source->stop();
        disconnect(m_source, nullptr, this, nullptr);
    }
    m_recorder.close();
}

SampleSource* AcquisitionWorker::createSource(const SourceConfig& config, QObject* parent)
{
    switch (config.kind) {
    case SourceConfig::Kind::Serial:
        if (!config.portName.isEmpty())
            return new SerialSource(SerialSource::settingsFrom(config), parent);
        break;   // no port configured: the simulated pointer (docs/architecture.md §4.1)
    case SourceConfig::Kind::Replay: {
        FileReplaySource::Settings s;
        s.path = config.replayPath;
        s.pacing.realTime = config.replayRealTime;
        return new FileReplaySource(s, parent);
    }
    case SourceConfig::Kind::Simulated:
        break;
    }
    return new SimulatedSource(SimulatedSource::settingsFrom(config), parent);
}

void AcquisitionWorker::start(const SourceConfig& config)
{
    if (m_source)
        stopSource(LinkHealth::State::Stopped, false);
    m_config = config;
    m_config.pipelineSensor = std::clamp(config.pipelineSensor, 0, 15);
    m_source = createSource(m_config, this);
    connect(m_source, &SampleSource::samplesCaptured, this, &AcquisitionWorker::onSamples);
    connect(m_source, &SampleSource::rawBytesReceived, this, &AcquisitionWorker::onRawBytes);
    connect(m_source, &SampleSource::gapDetected, this, &AcquisitionWorker::onGap);
    connect(m_source, &SampleSource::stateChanged, this, &AcquisitionWorker::onSourceState);

    const SteadyTime now = SteadyClock::now();
    m_health = LinkHealth{};
    m_health.sourceName = m_source->name();
    m_health.state = LinkHealth::State::Connecting;
    m_sourceState = LinkHealth::State::Connecting;
    m_block = LiveBlock{};
    m_lastSample = now;
    m_lastBlock = now;
    m_lastFlush = now;
    m_rateWindowStart = now;
    m_rateWindowSamples = 0;
    m_finishing = false;
    m_tickTimer->start(std::max(std::chrono::milliseconds{1}, m_settings.maxBlockInterval / 2));
    emit linkHealthChanged(m_health);

    // The source opens its device or file here; nothing arrives before the event loop runs
    // again, so the pipeline and the recording below see the first sample.
    m_source->start();
    rebuildPipeline();
    m_pressesTooShortBefore = 0;   // the last source's presses are not this one's
    if (m_recordingRequested && !m_source->failed())
        openRecording();
}

void AcquisitionWorker::stop()
{
    stopSource(LinkHealth::State::Stopped, true);
}

void AcquisitionWorker::stopSource(LinkHealth::State finalState, bool emitStopped)
{
    m_finishing = false;
    if (!m_source) {
        if (emitStopped)
            emit stopped();
        return;
    }
    SampleSource* source = m_source;
    source->stop();   // a ZSTAR3 burst-off may still deliver frames to onSamples
    refreshHealth(SteadyClock::now());
    m_health.sourceFailed = source->failed();
    disconnect(source, nullptr, this, nullptr);
    m_source = nullptr;
    delete source;

    if (m_pipeline)
        emitStrokes(m_pipeline->finish());
    emitBlock();
    closeRecording();
    m_tickTimer->stop();
    m_blockTimer->stop();
    m_health.state = finalState;
    m_sourceState = finalState;
    m_health.measuredRateHz = 0.0;
    emit linkHealthChanged(m_health);
    if (emitStopped)
        emit stopped();
}

void AcquisitionWorker::rebuildPipeline()
{
    dsp::PipelineSettings s = m_pipelineSettings;
    const double rateHz = m_source ? m_source->nominalRateHz() : s.sampleRateHz;
    if (rateHz > 0.0 && rateHz != s.sampleRateHz) {
        s.sampleRateHz = rateHz;
        s.lowPass.sampleRateHz = rateHz;
    }
    LivePipeline::SourceTraits traits;
    if (m_source) {
        const io::SessionMetadata metadata = m_source->sessionMetadata();
        if (metadata.rangeG && *metadata.rangeG > 0.0)
            s.rangeG = *metadata.rangeG;
        traits.gyroRangeDps = metadata.gyroRangeDps.value_or(0.0);
        traits.accelRangeG = metadata.rangeG.value_or(0.0);
        traits.levelGround = metadata.groundIsLevel();
        traits.hasButton = m_source->hasButton();
    }
    // A new pipeline (new settings or calibration) counts afresh; the source's total goes on.
    if (m_pipeline)
        m_pressesTooShortBefore += m_pipeline->pressesTooShort();
    m_pipeline.emplace(s, m_calibration, traits);
    m_displayFilter = dsp::FirFilter(s.lowPass);
    m_block.filterDelayS = m_displayFilter.diagnostics().groupDelayS;
}

void AcquisitionWorker::setCalibration(const dsp::Calibration& calibration)
{
    m_calibration = calibration;
    if (m_source)
        rebuildPipeline();
}

void AcquisitionWorker::setPipelineSettings(const dsp::PipelineSettings& settings)
{
    // A slot must not throw, and a pipeline whose filter cannot be built must not run:
    // refused settings are said through the link health and the previous ones stay.
    if (const std::optional<dsp::Finding> refusal = dsp::FirFilter::check(dsp::FirFilter::fitToRate(settings.lowPass))) {
        m_health.message = QStringLiteral("pipeline settings refused, the previous ones stay: %1")
                               .arg(QString::fromStdString(refusal->message));
        refreshHealth(SteadyClock::now());
        emit linkHealthChanged(m_health);
        return;
    }
    m_pipelineSettings = settings;
    if (m_source)
        rebuildPipeline();
}

void AcquisitionWorker::markReference(double tS)
{
    m_recorder.markReference(tS);
    if (m_pipeline)
        m_pipeline->setReference(tS);
}

void AcquisitionWorker::startRecording(const QString& path, bool recordRawBytes)
{
    m_recordingRequested = true;
    m_recordingPath = path;
    m_recordRawBytes = recordRawBytes;
    if (m_source && !m_source->failed())
        openRecording();
}

void AcquisitionWorker::stopRecording()
{
    m_recordingRequested = false;
    closeRecording();
}

void AcquisitionWorker::openRecording()
{
    m_recordingRequested = false;
    if (m_recorder.isOpen())
        m_recorder.close();
    SessionRecorder::Settings s;
    s.sensorColumn = m_source->hasSeveralSensors();
    s.recordRawBytes = m_recordRawBytes && m_source->hasRawBytes();
    // A ZSTAR3 frame reaches back (samples − 1) periods before its receive time, so boards'
    // samples can interleave by that much; one period more of margin.
    if (s.sensorColumn)
        s.reorderWindowS = static_cast<double>(io::kZstar3MaxSamplesPerFrame + 1) / m_source->nominalRateHz();
    io::SessionMetadata metadata = m_source->sessionMetadata();
    metadata.set("recorded_utc", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString());
    static_cast<void>(m_recorder.open(m_recordingPath, metadata, s));
    m_lastFlush = SteadyClock::now();
    emitRecorderStatus();
}

void AcquisitionWorker::closeRecording()
{
    if (!m_recorder.isOpen())
        return;
    m_recorder.close();
    emitRecorderStatus();
}

void AcquisitionWorker::emitRecorderStatus()
{
    emit recorderStatusChanged(m_recorder.status());
}

void AcquisitionWorker::onSamples(const std::vector<dsp::Sample>& samples, SteadyTime capturedAt)
{
    if (!m_pipeline || samples.empty())
        return;
    const bool recording = m_recorder.isWriting();
    const auto sensor = static_cast<std::uint8_t>(m_config.pipelineSensor);
    for (const dsp::Sample& sample : samples) {
        if (recording)
            m_recorder.write(sample);
        if (sample.sensor != sensor)
            continue;
        ++m_rateWindowSamples;
        const std::vector<LiveStroke> finished = m_pipeline->push(sample);
        const dsp::Vec3 filteredG = m_displayFilter.update(m_pipeline->lastCalibratedG());
        m_block.tS.push_back(sample.tS);
        m_block.rawG.push_back(sample.accelG);
        if (sample.hasGyro)
            m_block.rateDps.push_back(sample.gyroDps);
        m_block.filteredG.push_back(filteredG);
        m_block.tilt.push_back(dsp::tiltFromGravity(filteredG));
        m_block.button.push_back(sample.button);
        if (!finished.empty())
            emitStrokes(finished);
        // A full block goes out at once: a fast replay does not grow one without limit, and
        // the wizard's poses and pivot sweep, fed from the blocks, miss no sample.
        if (m_block.tS.size() >= m_settings.maxBlockSamples) {
            m_lastSample = capturedAt;
            emitBlock();
        }
    }
    m_lastSample = capturedAt;
    if (m_health.state == LinkHealth::State::Stale && m_sourceState == LinkHealth::State::Connected) {
        m_health.message = QStringLiteral("%1: data again").arg(m_health.sourceName);
        setState(LinkHealth::State::Connected);
    }
    if (recording && !m_recorder.isWriting())
        emitRecorderStatus();   // the write failed: say so at once
    scheduleBlock(SteadyClock::now());
}

void AcquisitionWorker::emitStrokes(const std::vector<LiveStroke>& strokes)
{
    if (strokes.empty())
        return;
    for (const LiveStroke& stroke : strokes)
        emit strokeFinished(stroke);
    // A finished stroke is the moment a user would least like to lose.
    if (m_recorder.isWriting()) {
        m_recorder.flush();
        m_lastFlush = SteadyClock::now();
        if (!m_recorder.isWriting())
            emitRecorderStatus();
    }
}

void AcquisitionWorker::finishEndedStroke()
{
    // Only a released stroke: one still held may go on when data returns, as `process` on
    // the recording would see it. The estimator warns when the rest received is short.
    if (!m_pipeline || !m_pipeline->awaitingRestAfter())
        return;
    emitStrokes(m_pipeline->finish());
}

void AcquisitionWorker::onRawBytes(const QByteArray& bytes)
{
    m_recorder.writeRaw(bytes);
}

void AcquisitionWorker::onGap(double fromS, double toS)
{
    m_recorder.markGap(fromS, toS);
}

void AcquisitionWorker::onSourceState(LinkHealth::State state, const QString& message)
{
    m_sourceState = state;
    m_health.message = message;
    if (state == LinkHealth::State::Finished) {
        // Not from inside the source's own call: stop it once control is back in the loop.
        m_finishing = true;
        QTimer::singleShot(0, this, [this] {
            if (m_finishing)
                stopSource(LinkHealth::State::Finished, true);
        });
        return;
    }
    if (state == LinkHealth::State::Connected)
        m_lastSample = SteadyClock::now();   // the watchdog counts from the connection
    if (state == LinkHealth::State::Disconnected)
        finishEndedStroke();
    m_health.state = state;
    refreshHealth(SteadyClock::now());
    emit linkHealthChanged(m_health);
}

void AcquisitionWorker::setState(LinkHealth::State state)
{
    if (m_health.state == state)
        return;
    m_health.state = state;
    refreshHealth(SteadyClock::now());
    emit linkHealthChanged(m_health);
}

void AcquisitionWorker::refreshHealth(SteadyTime now)
{
    if (m_source) {
        const SampleSource::Counters& c = m_source->counters();
        m_health.samples = c.samples;
        m_health.badFrames = c.badFrames;
        m_health.droppedSamples = c.droppedSamples;
        m_health.reconnects = c.reconnects;
    }
    m_health.lastSampleAgeS = std::max(0.0, secondsOf(now - m_lastSample));
    m_health.pressesTooShort = m_pressesTooShortBefore + (m_pipeline ? m_pipeline->pressesTooShort() : 0);
}

void AcquisitionWorker::scheduleBlock(SteadyTime now)
{
    const auto since = std::chrono::duration_cast<std::chrono::milliseconds>(now - m_lastBlock);
    if (since >= m_settings.minBlockInterval) {
        emitBlock();
        return;
    }
    if (!m_blockTimer->isActive())
        m_blockTimer->start(m_settings.minBlockInterval - since);
}

void AcquisitionWorker::emitBlock()
{
    const SteadyTime now = SteadyClock::now();
    m_blockTimer->stop();
    refreshHealth(now);
    m_block.health = m_health;
    m_block.inStroke = m_pipeline && m_pipeline->inStroke();
    m_block.awaitingRestAfter = m_pipeline && m_pipeline->awaitingRestAfter();
    m_block.provisional = m_pipeline ? m_pipeline->provisional() : std::nullopt;
    m_block.filterPose = m_pipeline ? m_pipeline->filterPose() : std::nullopt;
    m_block.newestCapture = m_block.tS.empty() ? std::nullopt : std::optional<SteadyTime>(m_lastSample);
    emit blockReady(m_block);
    m_block.tS.clear();
    m_block.rawG.clear();
    m_block.rateDps.clear();
    m_block.filteredG.clear();
    m_block.tilt.clear();
    m_block.button.clear();
    m_block.provisional.reset();
    m_block.filterPose.reset();
    m_lastBlock = now;
}

void AcquisitionWorker::onTick()
{
    if (!m_source)
        return;
    const SteadyTime now = SteadyClock::now();
    refreshHealth(now);

    // The stale-data watchdog: connected, but nothing for staleAfterS.
    if (m_config.staleAfterS > 0.0 && m_sourceState == LinkHealth::State::Connected
        && m_health.state == LinkHealth::State::Connected && m_health.lastSampleAgeS > m_config.staleAfterS) {
        m_health.message = QStringLiteral("%1: no data for %2 s").arg(m_health.sourceName).arg(m_health.lastSampleAgeS, 0, 'f', 1);
        setState(LinkHealth::State::Stale);
        finishEndedStroke();
    }

    if (now - m_lastBlock >= m_settings.maxBlockInterval)
        emitBlock();

    if (m_recorder.isWriting() && now - m_lastFlush >= m_settings.flushInterval) {
        m_recorder.flush();
        m_lastFlush = now;
        if (!m_recorder.isWriting())
            emitRecorderStatus();
    }

    const SteadyClock::duration window = now - m_rateWindowStart;
    if (window >= m_settings.healthInterval) {
        m_health.measuredRateHz = static_cast<double>(m_rateWindowSamples) / secondsOf(window);
        m_rateWindowSamples = 0;
        m_rateWindowStart = now;
        emit linkHealthChanged(m_health);
        if (m_recorder.isOpen())
            emitRecorderStatus();
    }
}

} // namespace accelnav::acquisition
