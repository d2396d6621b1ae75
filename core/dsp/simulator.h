#pragma once

// Simulator of the seed's experiment (SPEC §8), deterministic for a seed: minimum-jerk
// strokes with rest windows, slow tilt drift, per-device bias/scale/cross-axis error,
// white noise, quantisation with clipping, and a button lagging the motion.

#include "dsp/calibration.h"
#include "dsp/types.h"

#include <cstdint>
#include <random>
#include <vector>

namespace accelnav::dsp {

/// The sensor errors of one simulated device: raw = sensorMatrix · f_true + biasG.
struct DeviceErrors {
    Vec3 biasG = Vec3::Zero();
    Mat3 sensorMatrix = Mat3::Identity();   ///< diagonal = scale, off-diagonal = cross-axis

    /// The exact inverse model as a full calibration (what a perfect fit would give).
    [[nodiscard]] Calibration trueCalibration() const;
};

/// Ground truth of one simulated stroke.
struct GroundTruthStroke {
    int index = 0;
    double motionStartS = 0.0;
    double motionEndS = 0.0;
    double pressS = 0.0;
    double releaseS = 0.0;
    Vec3 displacementCm = Vec3::Zero();   ///< navigation frame
    double lengthCm = 0.0;
    double peakAccelG = 0.0;
};

struct SimulatorSettings {
    std::uint64_t seed = 1;
    int strokes = 150;                    ///< 0: unbounded (live simulated pointer)
    double sampleRateHz = 120.0;
    double lengthCm = 3.0;
    double lengthSdCm = 0.0;
    double directionDeg = 90.0;           ///< in the horizontal plane, 90° = along y (seed §3.10)
    double directionSdDeg = 0.0;
    double durationMeanS = 0.5735;        ///< seed Table 4.2
    double durationSdS = 0.12;
    double durationMinS = 0.25;
    double durationMaxS = 1.2;
    double restBeforeS = 1.0;
    double restAfterS = 1.0;
    double restJitterS = 0.3;
    double tiltStartDeg = 3.0;            ///< initial roll/pitch spread, uniform ± this
    double tiltDriftDegPerS = 0.5;        ///< slow random drift of roll/pitch
    double biasMaxG = 0.05;               ///< device bias, uniform ± this per axis
    double scaleErrorMax = 0.05;          ///< device scale, 1 ± this
    double crossAxisMax = 0.03;           ///< device cross-axis coupling, ± this
    double noiseMg = 4.0;                 ///< white noise, 1σ per axis per sample
    double countsPerG = 64.0;             ///< quantisation step 1/countsPerG g; 0 disables
    double rangeG = 2.0;                  ///< clipping at ± this
    double pressLagMeanS = 0.10;          ///< button press after the motion starts
    double pressLagSdS = 0.05;
    double releaseLagMeanS = 0.10;        ///< button release after the motion ends
    double releaseLagSdS = 0.05;
    double lagMaxS = 0.25;
};

/// Generates one sample at a time, so sessions of any length use constant memory and
/// the live simulated pointer can run forever.
class PointerSimulator {
public:
    explicit PointerSimulator(const SimulatorSettings& settings = {});

    /// The next raw sample (accelG uncalibrated, in g); false when all strokes are done.
    bool next(Sample& out);

    [[nodiscard]] const DeviceErrors& device() const { return m_device; }
    /// Strokes whose motion has started so far (all of them once next() returned false).
    [[nodiscard]] const std::vector<GroundTruthStroke>& strokes() const { return m_strokes; }
    [[nodiscard]] const SimulatorSettings& settings() const { return m_settings; }

private:
    struct PlannedStroke;
    void planNextStroke();

    SimulatorSettings m_settings;
    std::mt19937_64 m_rng;
    DeviceErrors m_device;
    std::vector<GroundTruthStroke> m_strokes;
    // generation state
    std::int64_t m_sampleIndex = 0;
    double m_strokeStartS = 0.0;
    double m_strokeEndS = 0.0;
    double m_segmentEndS = 0.0;
    double m_durationS = 0.0;
    Vec3 m_strokeOriginM = Vec3::Zero();
    Vec3 m_strokeDeltaM = Vec3::Zero();
    double m_rollRad = 0.0;
    double m_pitchRad = 0.0;
    double m_rollRateRad = 0.0;
    double m_pitchRateRad = 0.0;
    bool m_finished = false;
};

/// A calibration recording: the pointer held still in each pose for holdS, with
/// hand-held transitions between. Poses are gravity directions in the body frame.
struct CalibrationRecordingSettings {
    std::uint64_t seed = 1;
    double sampleRateHz = 120.0;
    double holdS = 3.0;
    double transitionS = 1.5;
    double handTremorDeg = 1.0;           ///< poses are held within this of the ideal
    double noiseMg = 4.0;
    double countsPerG = 64.0;
    double rangeG = 2.0;
    double gravityG = 1.0;
    std::vector<Vec3> poseDirections;     ///< empty: the six axis poses x+ x− y+ y− z+ z−
};

/// Simulates a calibration recording of the given device into samples.
[[nodiscard]] std::vector<Sample> simulateCalibrationRecording(const DeviceErrors& device,
                                                               const CalibrationRecordingSettings& settings);

/// A random device within the simulator's error bounds.
[[nodiscard]] DeviceErrors randomDevice(std::mt19937_64& rng, double biasMaxG, double scaleErrorMax,
                                        double crossAxisMax);

/// Minimum-jerk position profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ and its second derivative.
[[nodiscard]] double minimumJerkPosition(double tau);
[[nodiscard]] double minimumJerkAcceleration(double tau);

} // namespace accelnav::dsp
