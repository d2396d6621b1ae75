#include "acquisition/session_recorder.h"

#include <algorithm>

namespace accelnav::acquisition {

SessionRecorder::SessionRecorder() = default;

SessionRecorder::~SessionRecorder()
{
    if (isOpen())
        close();
}

bool SessionRecorder::open(const QString& path, const io::SessionMetadata& metadata, const Settings& settings)
{
    if (isOpen())
        close();
    m_settings = settings;
    m_settings.reorderWindowS = std::max(0.0, settings.reorderWindowS);
    m_status = RecorderStatus{};
    m_status.path = path;
    m_held.clear();
    m_newestS = 0.0;
    m_rawActive = false;

    io::SessionWriter::Settings writerSettings;
    writerSettings.sensorColumn = settings.sensorColumn;
    writerSettings.gyroColumns = io::SessionWriter::GyroColumns::FromFirstSample;
    m_writer = std::make_unique<io::SessionWriter>(writerSettings);
    if (const std::optional<io::FileError> problem = m_writer->open(path.toStdString(), metadata)) {
        m_status.error = QStringLiteral("recording not started: %1").arg(QString::fromStdString(problem->toString()));
        m_writer.reset();
        return false;
    }
    m_status.recording = true;
    if (settings.recordRawBytes) {
        const std::string rawPath = RawByteRecorder::rawPathFor(path.toStdString());
        m_status.rawPath = QString::fromStdString(rawPath);
        if (const std::optional<io::FileError> problem = m_raw.open(rawPath))
            failRaw(*problem);
        else
            m_rawActive = true;
    }
    return true;
}

void SessionRecorder::failSession(const io::FileError& error)
{
    if (m_status.error.isEmpty())
        m_status.error = QStringLiteral("recording stopped: %1").arg(QString::fromStdString(error.toString()));
    m_held.clear();
}

void SessionRecorder::failRaw(const io::FileError& error)
{
    m_rawActive = false;
    if (m_status.error.isEmpty())
        m_status.error = QStringLiteral("raw byte recording stopped: %1").arg(QString::fromStdString(error.toString()));
}

void SessionRecorder::writeNow(const dsp::Sample& sample)
{
    if (!m_writer || m_writer->error())
        return;
    if (const std::optional<io::FileError> problem = m_writer->write(sample)) {
        if (problem->kind == io::FileErrorKind::InvalidValue) {
            // This sample only; the file stays usable.
            if (m_status.samplesRefused++ == 0)
                m_status.firstRefusal = QString::fromStdString(problem->toString());
        } else {
            failSession(*problem);
        }
    }
}

void SessionRecorder::write(const dsp::Sample& sample)
{
    if (!isWriting() || !m_writer || m_writer->error())
        return;
    if (m_settings.reorderWindowS <= 0.0) {
        writeNow(sample);
        return;
    }
    // Nearly always an append: only the boards' frames interleave.
    const auto at = std::upper_bound(m_held.begin(), m_held.end(), sample.tS,
                                     [](double t, const dsp::Sample& s) { return t < s.tS; });
    m_held.insert(at, sample);
    m_newestS = std::max(m_newestS, sample.tS);
    while (!m_held.empty() && m_held.front().tS <= m_newestS - m_settings.reorderWindowS) {
        writeNow(m_held.front());
        m_held.pop_front();
    }
}

void SessionRecorder::writeRaw(const QByteArray& bytes)
{
    if (!m_rawActive)
        return;
    if (const std::optional<io::FileError> problem =
            m_raw.append(std::span<const char>(bytes.constData(), static_cast<std::size_t>(bytes.size()))))
        failRaw(*problem);
}

void SessionRecorder::drain()
{
    while (!m_held.empty()) {
        writeNow(m_held.front());
        m_held.pop_front();
    }
}

bool SessionRecorder::writeMarker(const std::function<std::optional<io::FileError>()>& write)
{
    if (!isWriting() || !m_writer)
        return false;
    drain();
    if (m_writer->error())
        return false;
    if (const std::optional<io::FileError> problem = write()) {
        if (problem->kind != io::FileErrorKind::InvalidValue)
            failSession(*problem);
        return false;
    }
    return true;
}

void SessionRecorder::markGap(double fromS, double toS)
{
    if (writeMarker([&] { return m_writer->writeGap(fromS, toS); }))
        ++m_status.gapsMarked;
}

void SessionRecorder::markReference(double tS)
{
    static_cast<void>(writeMarker([&] { return m_writer->writeReference(tS); }));
}

void SessionRecorder::flush()
{
    if (!isOpen())
        return;
    if (m_writer && !m_writer->error()) {
        if (const std::optional<io::FileError> problem = m_writer->flush())
            failSession(*problem);
    }
    if (m_rawActive) {
        if (const std::optional<io::FileError> problem = m_raw.flush())
            failRaw(*problem);
    }
}

void SessionRecorder::close()
{
    if (!isOpen())
        return;
    if (m_writer) {
        if (!m_writer->error())
            drain();
        const bool hadError = m_writer->error().has_value();
        const std::optional<io::FileError> problem = m_writer->close();
        if (problem && !hadError)
            failSession(*problem);
        m_status.samplesWritten = static_cast<quint64>(m_writer->samplesWritten());
        m_writer.reset();
    }
    if (m_raw.isOpen()) {
        const bool wasActive = m_rawActive;
        const std::optional<io::FileError> problem = m_raw.close();
        if (problem && wasActive)
            failRaw(*problem);
    }
    m_rawActive = false;
    m_held.clear();
    m_status.recording = false;
}

const RecorderStatus& SessionRecorder::status() const
{
    if (m_writer)
        m_status.samplesWritten = static_cast<quint64>(m_writer->samplesWritten());
    return m_status;
}

} // namespace accelnav::acquisition
