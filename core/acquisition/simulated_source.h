#pragma once

// The simulated pointer (docs/architecture.md §4.1, docs/simulator.md §2): the core's stroke simulator as a live source, so the
// console does something real on a machine with no hardware. A stroke every few seconds
// (rest, minimum-jerk motion, rest), the button included, paced by a timer against the
// steady clock; the samples carry the simulator's time. In its calibration mode the same
// device holds the calibration poses instead, one after the other, with a little hand
// tremor, so the calibration wizard can be tried without hardware.

#include "acquisition/paced_source.h"
#include "dsp/calibration.h"
#include "dsp/simulator.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace accelnav::acquisition {

/// Simulated-pointer source; the default source when no port is configured.
class SimulatedSource final : public PacedSource {
    Q_OBJECT
public:
    struct Settings {
        dsp::SimulatorSettings simulator = {.strokes = 0};   ///< strokes = 0: forever (a live pointer)
        double poseHoldS = 0.0;    ///< > 0: calibration mode, each pose held still this long, s
        double poseTurnS = 1.5;    ///< calibration mode: the turn from one pose to the next, s
        Pacing pacing;
    };

    /// The settings a SourceConfig stands for (seed, stroke count, pacing, rate, calibration mode).
    [[nodiscard]] static Settings settingsFrom(const SourceConfig& config);
    /// The simulated device's own calibration, as its factory would have measured it: the
    /// exact inverse of the device errors the simulator draws for this seed.
    [[nodiscard]] static dsp::Calibration factoryCalibration(const Settings& settings);
    /// The factory calibration a live run on `config` applies when the user chose `chosen`:
    /// the simulated pointer's own when no calibration was chosen (identity), none (the
    /// chosen one applies) otherwise or for any other source. The console and
    /// `accelnav-cli live` both ask here, so they measure the same pointer the same way.
    [[nodiscard]] static std::optional<dsp::Calibration> factoryCalibrationFor(const SourceConfig& config,
                                                                               const dsp::Calibration& chosen);
    /// The device name the simulated pointer gives in its sessions and its calibration.
    [[nodiscard]] static const char* deviceName() { return "accelnav simulated pointer"; }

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
    [[nodiscard]] bool producePose(dsp::Sample& out);
    /// The next round of poses, starting where the last one ended.
    void planPoseRound();

    Settings m_settings;
    std::optional<dsp::PointerSimulator> m_simulator;
    std::vector<dsp::Sample> m_poseSamples;   ///< calibration mode: the current round of poses
    std::size_t m_nextPoseSample = 0;
    int m_poseRound = 0;
    double m_poseRoundStartS = 0.0;
};

} // namespace accelnav::acquisition
