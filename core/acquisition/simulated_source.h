#pragma once

// The simulated pointer (docs/architecture.md §4.1, docs/simulator.md §2, §5): the core's stroke simulator as a live source, so the
// console does something real on a machine with no hardware. A stroke every few seconds
// (rest, minimum-jerk motion, rest), the button included, paced by a timer against the
// steady clock; the samples carry the simulator's time. In its calibration mode the same
// device holds the calibration poses instead, one after the other, with a little hand
// tremor, so the calibration wizard can be tried without hardware; in its pivoting mode it
// pivots about its still tip again and again (the wizard's pivot step).
//
// Two devices: the accelerometer-only pointer of simulator.h (the default, its output
// unchanged), and the 6-axis pointer of simulator_imu.h (accelerometer, gyroscope and a tip
// offset), whose readings are given at the session file's resolution (docs/formats.md §2.5)
// so that a recording of it replays to the very samples the live run had.

#include "acquisition/paced_source.h"
#include "dsp/calibration.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace accelnav::acquisition {

/// The 6-axis pointer as a live source draws it: ImuPointerSettings{} with strokes forever.
[[nodiscard]] dsp::ImuPointerSettings liveImuPointerSettings();

/// Simulated-pointer source; the default source when no port is configured.
class SimulatedSource final : public PacedSource {
    Q_OBJECT
public:
    struct Settings {
        dsp::SimulatorSettings simulator = {.strokes = 0};   ///< accelerometer only; strokes = 0: forever (a live pointer)
        bool sixAxis = false;      ///< the 6-axis pointer of `imu` instead of `simulator`'s
        dsp::ImuPointerSettings imu = liveImuPointerSettings();   ///< sixAxis: seed, strokes and rate in imu.base
        double poseHoldS = 0.0;    ///< > 0: calibration mode, each pose held still this long, s
        double poseTurnS = 1.5;    ///< calibration mode: the turn from one pose to the next, s
        bool pivoting = false;     ///< pivot recordings about the still tip, one after the other (before poseHoldS)
        Pacing pacing;
    };

    /// The settings a SourceConfig stands for (seed, stroke count, pacing, rate, device, mode).
    /// The 6-axis pointer runs at its own 200 Hz unless config.sampleRateHz was changed from
    /// SourceConfig's default (120 Hz, the rate the accelerometer-only pointer keeps).
    [[nodiscard]] static Settings settingsFrom(const SourceConfig& config);
    /// The simulated device's own calibration, as its factory would have measured it: the
    /// exact inverse of the device errors the simulator draws for this seed; for the 6-axis
    /// pointer also its gyro's turn-on bias and its tip offset.
    [[nodiscard]] static dsp::Calibration factoryCalibration(const Settings& settings);
    /// The factory calibration a live run on `config` applies when the user chose `chosen`:
    /// the simulated pointer's own when no calibration was chosen (identity), none (the
    /// chosen one applies) otherwise or for any other source. The console and
    /// `accelnav-cli live` both ask here, so they measure the same pointer the same way.
    [[nodiscard]] static std::optional<dsp::Calibration> factoryCalibrationFor(const SourceConfig& config,
                                                                               const dsp::Calibration& chosen);
    /// The device name the simulated pointer gives in its sessions and its calibration.
    [[nodiscard]] static const char* deviceName() { return "accelnav simulated pointer"; }
    [[nodiscard]] static const char* sixAxisDeviceName() { return "accelnav simulated 6-axis pointer"; }

    explicit SimulatedSource(const Settings& settings, QObject* parent = nullptr);
    ~SimulatedSource() override;

    void start() override;
    void stop() override;

    [[nodiscard]] QString name() const override { return QStringLiteral("simulated pointer"); }
    [[nodiscard]] double nominalRateHz() const override { return rateHz(); }
    [[nodiscard]] io::SessionMetadata sessionMetadata() const override;

private:
    [[nodiscard]] bool produce(dsp::Sample& out) override;
    void producedAll() override;
    [[nodiscard]] double rateHz() const;
    [[nodiscard]] std::uint64_t seed() const;
    /// Calibration and pivoting modes: the next sample of the current round.
    [[nodiscard]] bool produceRound(dsp::Sample& out);
    /// The next round (poses or a pivot recording), starting where the last one ended.
    void planRound();
    [[nodiscard]] std::vector<dsp::Sample> poseRound() const;
    [[nodiscard]] std::vector<dsp::Sample> pivotRound() const;

    Settings m_settings;
    std::optional<dsp::PointerSimulator> m_simulator;
    std::optional<dsp::ImuPointerSimulator> m_imuSimulator;
    std::vector<dsp::Sample> m_roundSamples;   ///< calibration or pivoting mode: the current round
    std::size_t m_nextRoundSample = 0;
    int m_round = 0;
    double m_roundStartS = 0.0;
};

} // namespace accelnav::acquisition
