#pragma once

// The common shape of the acquisition sources (serial port, file replay, simulated
// pointer): a QObject living on the worker thread that owns its device, stamps every
// sample at capture and hands samples over in batches as they arrive. The worker is
// connected to a source directly (same thread), so a batch costs no copy and no queue.

#include "acquisition/live_types.h"
#include "acquisition/steady_time.h"
#include "dsp/types.h"
#include "io/session_format.h"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <cstdint>
#include <vector>

namespace accelnav::acquisition {

/// A place samples come from; created, started and stopped on the worker thread.
class SampleSource : public QObject {
    Q_OBJECT
public:
    /// Running totals since start(), read by the worker after each batch.
    struct Counters {
        quint64 samples = 0;
        quint64 badFrames = 0;        ///< bad ZSTAR3 frames or malformed protocol lines
        quint64 droppedSamples = 0;
        quint64 bytesReceived = 0;
        int reconnects = 0;
    };

    explicit SampleSource(QObject* parent = nullptr);
    ~SampleSource() override;

    /// Opens the device or file; samples and state changes follow from the event loop.
    virtual void start() = 0;
    /// Ends the session with the device and releases it; returns within a bounded time.
    virtual void stop() = 0;

    /// Port path, file name or "simulated pointer", for the status bar.
    [[nodiscard]] virtual QString name() const = 0;
    /// Nominal sample rate of the stream, Hz.
    [[nodiscard]] virtual double nominalRateHz() const = 0;
    /// The session header a recording of this source starts with.
    [[nodiscard]] virtual io::SessionMetadata sessionMetadata() const = 0;
    /// True if the source emits rawBytesReceived (a serial device).
    [[nodiscard]] virtual bool hasRawBytes() const { return false; }
    /// True if samples of several boards interleave (a recording then needs the sensor column).
    [[nodiscard]] virtual bool hasSeveralSensors() const { return false; }
    /// True if the samples' button is the pointer's (false: a file without a button column;
    /// the imu preset then cuts strokes at the rests its detector finds, docs/pipeline.md §14).
    [[nodiscard]] virtual bool hasButton() const { return true; }

    [[nodiscard]] const Counters& counters() const { return m_counters; }
    /// True once the source ended on an error (stateChanged's message said why).
    [[nodiscard]] bool failed() const { return m_failed; }

signals:
    /// Samples captured at steady time `capturedAt`, in stream order.
    void samplesCaptured(const std::vector<accelnav::dsp::Sample>& samples, accelnav::acquisition::SteadyTime capturedAt);
    /// The bytes handed to the decoder, exactly as read (handshake replies excluded).
    void rawBytesReceived(const QByteArray& bytes);
    /// Samples were lost between fromS and toS (a reconnect); emitted before the samples at toS.
    void gapDetected(double fromS, double toS);
    /// Connecting, Connected, Disconnected or Finished, with a human-readable note.
    void stateChanged(accelnav::acquisition::LinkHealth::State state, const QString& message);

protected:
    Counters m_counters;
    bool m_failed = false;
};

} // namespace accelnav::acquisition
