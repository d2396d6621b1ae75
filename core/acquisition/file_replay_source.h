#pragma once

// Replay of a recorded session (docs/formats.md §2, docs/architecture.md §3) through the same worker as live input: at the
// recorded speed, or as fast as possible. The file is read sample by sample, so a session of
// any length replays in constant memory; a row that does not parse ends the replay with its
// "file:line: reason".

#include "acquisition/drop_counter.h"
#include "acquisition/paced_source.h"
#include "io/session_reader.h"

namespace accelnav::acquisition {

/// Session-file source.
class FileReplaySource final : public PacedSource {
    Q_OBJECT
public:
    struct Settings {
        QString path;
        Pacing pacing;   ///< realTime = recorded speed
    };

    explicit FileReplaySource(const Settings& settings, QObject* parent = nullptr);
    ~FileReplaySource() override;

    /// Opens the file (its metadata is known from here on) and starts the replay.
    void start() override;
    void stop() override;

    [[nodiscard]] QString name() const override { return m_settings.path; }
    /// The file's sample_rate_hz (estimated from its time stamps when missing); 120 before start().
    [[nodiscard]] double nominalRateHz() const override;
    [[nodiscard]] io::SessionMetadata sessionMetadata() const override;
    [[nodiscard]] bool hasSeveralSensors() const override { return m_open && m_reader.hasSensorColumn(); }
    [[nodiscard]] bool hasButton() const override { return !m_open || m_reader.hasButtonColumn(); }

private:
    [[nodiscard]] bool produce(dsp::Sample& out) override;
    void producedAll() override;

    Settings m_settings;
    io::SessionReader m_reader;
    DropCounter m_drops;
    bool m_open = false;
};

} // namespace accelnav::acquisition
