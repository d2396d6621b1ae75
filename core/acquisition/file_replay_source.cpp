#include "acquisition/file_replay_source.h"

namespace accelnav::acquisition {

FileReplaySource::FileReplaySource(const Settings& settings, QObject* parent)
    : PacedSource(settings.pacing, parent)
    , m_settings(settings)
{
}

FileReplaySource::~FileReplaySource() = default;

double FileReplaySource::nominalRateHz() const
{
    return m_open && m_reader.sampleRateHz() > 0.0 ? m_reader.sampleRateHz() : 120.0;
}

io::SessionMetadata FileReplaySource::sessionMetadata() const
{
    io::SessionMetadata m = m_reader.metadata();
    m.formatVersion = io::kSessionFormatVersion;
    m.sampleRateHz = nominalRateHz();
    m.set("replayed_from", m_settings.path.toStdString());
    return m;
}

void FileReplaySource::start()
{
    m_counters = {};
    m_failed = false;
    m_open = m_reader.open(m_settings.path.toStdString());
    if (!m_open) {
        m_failed = true;
        const QString reason = m_reader.error() ? QString::fromStdString(m_reader.error()->toString())
                                                : m_settings.path + QStringLiteral(": cannot open");
        emit stateChanged(LinkHealth::State::Finished, reason);
        return;
    }
    m_drops = DropCounter(nominalRateHz());
    emit stateChanged(LinkHealth::State::Connected,
                      QStringLiteral("replaying %1 %2").arg(m_settings.path,
                                                            pacing().realTime ? QStringLiteral("at recorded speed")
                                                                              : QStringLiteral("as fast as possible")));
    startPacing();
}

void FileReplaySource::stop()
{
    stopPacing();
    m_reader.close();
}

bool FileReplaySource::produce(dsp::Sample& out)
{
    if (!m_open || !m_reader.next(out))
        return false;
    m_counters.droppedSamples += m_drops.update(out);
    return true;
}

void FileReplaySource::producedAll()
{
    if (m_reader.error()) {
        m_failed = true;
        emit stateChanged(LinkHealth::State::Finished, QString::fromStdString(m_reader.error()->toString()));
        return;
    }
    emit stateChanged(LinkHealth::State::Finished, QStringLiteral("end of %1").arg(m_settings.path));
}

} // namespace accelnav::acquisition
