#pragma once

// The simulated pointer (SPEC §6, §8): the core's stroke simulator as a live source, so the
// console does something real on a machine with no hardware. A stroke every few seconds
// (rest, minimum-jerk motion, rest), the button included, paced by a timer against the
// steady clock; the samples carry the simulator's time.

#include "acquisition/paced_source.h"
#include "dsp/simulator.h"

#include <optional>

namespace accelnav::acquisition {

/// Simulated-pointer source; the default source when no port is configured.
class SimulatedSource final : public PacedSource {
    Q_OBJECT
public:
    struct Settings {
        dsp::SimulatorSettings simulator = {.strokes = 0};   ///< strokes = 0: forever (a live pointer)
        Pacing pacing;
    };

    /// The settings a SourceConfig stands for (seed, stroke count, pacing, rate).
    [[nodiscard]] static Settings settingsFrom(const SourceConfig& config);

    explicit SimulatedSource(const Settings& settings, QObject* parent = nullptr);
    ~SimulatedSource() override;

    void start() override;
    void stop() override;

    [[nodiscard]] QString name() const override { return QStringLiteral("simulated pointer"); }
    [[nodiscard]] double nominalRateHz() const override { return m_settings.simulator.sampleRateHz; }
    [[nodiscard]] io::SessionMetadata sessionMetadata() const override;

private:
    [[nodiscard]] bool produce(dsp::Sample& out) override;
    void producedAll() override;

    Settings m_settings;
    std::optional<dsp::PointerSimulator> m_simulator;
};

} // namespace accelnav::acquisition
