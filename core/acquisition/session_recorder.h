#pragma once

// The worker's recording of a session (docs/formats.md §2): every sample is written as it arrives and
// handed to the operating system at least every flush interval and at every stroke end, so
// after a hard kill the file reads back up to the last flush; close() fsyncs. Gaps of a
// reconnect become "# gap:" lines. The raw byte stream may be recorded beside it.
//
// The first sample decides whether the file has the gyro columns (docs/formats.md §2.2): a
// 6-axis stream gets gx_dps,gy_dps,gz_dps; a later sample unlike the first is refused and
// counted, never written into the other kind of file.
//
// A write that fails (disk full, permission, device gone) ends the recording with an error
// naming the file; the caller goes on acquiring. Samples of several boards can arrive out of
// time order (each ZSTAR3 frame spans a few sample periods back from its receive time), so
// with a reorder window they are held that long and written sorted.

#include "acquisition/live_types.h"
#include "acquisition/raw_byte_recorder.h"
#include "dsp/types.h"
#include "io/session_format.h"
#include "io/session_writer.h"

#include <QByteArray>

#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace accelnav::acquisition {

/// A session CSV (and optionally its raw bytes) written sample by sample.
class SessionRecorder final {
public:
    struct Settings {
        bool sensorColumn = false;      ///< several boards: add the sensor column
        bool recordRawBytes = false;    ///< also SESSION.raw beside SESSION.csv
        double reorderWindowS = 0.0;    ///< samples are held this long to be written in time order, s (0: as they come)
    };

    SessionRecorder();
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    /// Creates the file(s) and writes the header; false with status().error set if that fails.
    [[nodiscard]] bool open(const QString& path, const io::SessionMetadata& metadata, const Settings& settings);
    /// Records one sample (held for the reorder window if there is one).
    void write(const dsp::Sample& sample);
    /// Records bytes of the raw stream (ignored unless recordRawBytes).
    void writeRaw(const QByteArray& bytes);
    /// Marks samples lost between fromS and toS; everything held is written first.
    void markGap(double fromS, double toS);
    /// Marks "# reference: tS" (the chained position's reference was set then); everything held is written first.
    void markReference(double tS);
    /// Hands the written rows (and raw bytes) to the operating system.
    void flush();
    /// Writes what is held, flushes, fsyncs and closes.
    void close();

    [[nodiscard]] bool isOpen() const { return m_status.recording; }
    /// True while samples are being written (open and no write error yet).
    [[nodiscard]] bool isWriting() const { return m_status.recording && m_status.error.isEmpty(); }
    [[nodiscard]] const RecorderStatus& status() const;
    /// Samples the writer refused (time going back beyond the reorder window, non-finite values,
    /// a gyro reading present or absent unlike in the first sample).
    [[nodiscard]] quint64 samplesRefused() const { return m_status.samplesRefused; }
    /// True once the first sample has put the gyro columns in the file.
    [[nodiscard]] bool hasGyroColumns() const { return m_writer && m_writer->hasGyroColumns(); }

private:
    void writeNow(const dsp::Sample& sample);
    /// Writes what is held, then a marker line; true if the marker was written.
    bool writeMarker(const std::function<std::optional<io::FileError>()>& write);
    void drain();
    void failSession(const io::FileError& error);
    void failRaw(const io::FileError& error);

    Settings m_settings;
    std::unique_ptr<io::SessionWriter> m_writer;
    RawByteRecorder m_raw;
    bool m_rawActive = false;
    std::deque<dsp::Sample> m_held;
    double m_newestS = 0.0;
    mutable RecorderStatus m_status;
};

} // namespace accelnav::acquisition
