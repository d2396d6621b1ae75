#pragma once

// Simulator of the seed's experiment (docs/simulator.md §2, seed §3.10), deterministic for a seed:
// minimum-jerk strokes with rest windows, slow tilt drift, per-device bias/scale/cross-axis
// error, white noise, quantisation with clipping, and a button lagging the motion.
// Random numbers come from std::mt19937_64 through the simulator's own uniform and
// Gaussian transforms (the std distributions differ between standard libraries), so a
// seed gives the same session on every platform.

#include "dsp/calibration.h"
#include "dsp/tilt.h"
#include "dsp/types.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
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
    Vec3 displacementCm = Vec3::Zero();   ///< navigation frame, exactly lengthCm × direction
    double lengthCm = 0.0;
    double directionDeg = 0.0;            ///< in the horizontal plane, from nav x towards nav y
    double peakAccelG = 0.0;              ///< 10/√3 · length / T², in standard g
    Tilt tiltAtStart;                     ///< true roll/pitch at motionStartS
    Tilt tiltAtEnd;                       ///< true roll/pitch at motionEndS
    // A 6-axis pointer (simulator_imu.h, docs/simulator.md §5), in the navigation frame of
    // the reference: z up, x the horizontal direction of the body x axis at the session's
    // start, y = z × x, origin the tip at the start.
    std::optional<Vec3> tipEndCm;                       ///< the tip at motionEndS
    std::optional<double> headingEndDeg;                ///< yaw of the body at motionEndS, (−180, 180]
    std::optional<Eigen::Quaterniond> orientationEnd;   ///< body to navigation at motionEndS
};

/// What the simulator knows about the sample it has just produced.
struct SampleTruth {
    Tilt tilt;                              ///< true roll/pitch, yaw 0
    Vec3 positionNavM = Vec3::Zero();       ///< pointer tip, navigation frame
    Vec3 accelNavMs2 = Vec3::Zero();        ///< motion acceleration a_n, navigation frame
    Vec3 specificForceBodyG = Vec3::Zero(); ///< f_b before device errors, noise and quantisation
    int strokeIndex = 0;                    ///< stroke whose cycle (rest, motion, rest) holds the sample
    bool moving = false;                    ///< inside [motionStartS, motionEndS)
};

/// How a quantity drawn afresh for each stroke varies.
enum class Spread {
    Normal,   ///< mean ± sd, clamped to the bounds (the seed's experiment)
    Uniform,  ///< uniform between the bounds, as a varied hand would be
};

/// Settings of the stroke simulator; the defaults reproduce the seed's experiment.
/// Everything beyond it (uniform spreads, turns while moving, tremor, jitter) is off by
/// default and drawn from its own random stream, so the seed's sessions stay as they were.
struct SimulatorSettings {
    std::uint64_t seed = 1;
    int strokes = 150;                    ///< 0: unbounded (live simulated pointer)
    double sampleRateHz = 120.0;
    double lengthCm = 3.0;
    double lengthSdCm = 0.0;
    double directionDeg = 90.0;           ///< in the horizontal plane, 90° = along y (seed §3.10)
    double directionSdDeg = 0.0;
    bool alternateDirection = false;      ///< every other stroke goes back (direction + 180°)
    std::vector<double> directionCycleDeg{}; ///< when not empty, stroke k goes along entry k mod size instead of directionDeg
    double durationMeanS = 0.5735;        ///< seed Table 4.2
    double durationSdS = 0.12;
    double durationMinS = 0.25;
    double durationMaxS = 1.2;
    double restBeforeS = 1.0;
    double restAfterS = 1.0;              ///< never shorter than lagMaxS, so the button is released in it
    double restJitterS = 0.3;             ///< rests vary uniformly by ± this
    double tiltStartDeg = 3.0;            ///< initial roll/pitch spread, uniform ± this
    double tiltDriftDegPerS = 0.5;        ///< slow random drift of roll/pitch, rate uniform ± this per stroke
    double tiltReversionS = 30.0;         ///< time constant pulling the drift back to the initial tilt
    double gravityG = 1.0;                ///< local gravity in standard g (9.80665 m/s²)
    double biasMaxG = 0.05;               ///< device bias, uniform ± this per axis
    double scaleErrorMax = 0.05;          ///< device scale, 1 ± this
    double crossAxisMax = 0.03;           ///< device cross-axis coupling, ± this
    double noiseMg = 4.0;                 ///< white noise, 1σ per axis per sample
    double countsPerG = 64.0;             ///< quantisation step 1/countsPerG g; 0 disables
    double rangeG = 2.0;                  ///< clipping at ± this (see quantiseReading); 0 disables
    double pressLagMeanS = 0.10;          ///< button press after the motion starts
    double pressLagSdS = 0.05;
    double releaseLagMeanS = 0.10;        ///< button release after the motion ends
    double releaseLagSdS = 0.05;
    double lagMaxS = 0.25;                ///< both lags are clamped to [0, lagMaxS]

    // Beyond the seed's experiment (the scenario families of simulator_scenarios.h).
    Spread durationSpread = Spread::Normal;   ///< Uniform: durationMinS…durationMaxS
    Spread lengthSpread = Spread::Normal;     ///< Uniform: lengthMinCm…lengthMaxCm
    double lengthMinCm = 1.0;
    double lengthMaxCm = 6.0;
    Spread directionSpread = Spread::Normal;  ///< Uniform: any horizontal direction
    Spread buttonSpread = Spread::Normal;     ///< Uniform: the lag bounds below (negative = before)
    double pressLagMinS = -0.15;              ///< press from this after the motion starts…
    double pressLagMaxS = 0.35;               ///< …to this
    double releaseLagMinS = -0.15;            ///< release from this after the motion ends…
    double releaseLagMaxS = 0.35;             ///< …to this
    double motionTurnMinDeg = 0.0;            ///< the hand turns the pointer while it moves: total
    double motionTurnMaxDeg = 0.0;            ///< angle uniform in this range, random (roll, pitch) direction
    double motionTurnProgressShare = 0.0;     ///< share of strokes whose turn follows the motion's progress (the rest: linear in time)
    double tremorMg = 0.0;                    ///< physiological tremor in the rests, acceleration amplitude
    double tremorMinHz = 8.0;                 ///< its frequency, uniform per rest in this band
    double tremorMaxHz = 12.0;
    double sampleJitterS = 0.0;               ///< sampling instants uniform within ± this of the grid
};

/// Generates one sample at a time, so sessions of any length use constant memory and
/// the live simulated pointer can run forever.
class PointerSimulator final {
public:
    explicit PointerSimulator(const SimulatorSettings& settings = {});

    /// The next raw sample (accelG uncalibrated, in g); false when all strokes are done.
    bool next(Sample& out);
    /// As next(out), also giving what the simulator knows about the sample.
    bool next(Sample& out, SampleTruth& truth);

    [[nodiscard]] const DeviceErrors& device() const { return m_device; }
    /// Strokes whose motion has started so far (all of them once next() returned false).
    [[nodiscard]] const std::vector<GroundTruthStroke>& strokes() const { return m_strokes; }
    [[nodiscard]] const SimulatorSettings& settings() const { return m_settings; }

private:
    /// One cycle: rest before, minimum-jerk motion, rest after; the tilt drifts linearly
    /// and, while the pointer moves, may turn by `turn` along one of two paths.
    struct Cycle {
        double startS = 0.0;
        double endS = 0.0;
        double rollStartRad = 0.0;
        double pitchStartRad = 0.0;
        double rollRateRadPerS = 0.0;
        double pitchRateRadPerS = 0.0;
        Tilt turn;                     ///< total extra roll/pitch over the motion
        bool turnFollowsProgress = false;   ///< false: linear in time over the motion
        Vec3 tremorDirection = Vec3::UnitX();
        double tremorHz = 0.0;
        double tremorPhaseRad = 0.0;
        Vec3 originM = Vec3::Zero();
        GroundTruthStroke stroke;
    };

    void planNextCycle();
    /// The draws beyond the seed's experiment, from their own stream.
    void planHandBehaviour(Cycle& next, double& durationS, double& lengthCm, double& directionDeg,
                           double& pressLagS, double& releaseLagS);
    [[nodiscard]] Tilt tiltAt(double tS) const;
    [[nodiscard]] Vec3 tremorAt(double tS) const;

    SimulatorSettings m_settings;
    std::mt19937_64 m_planRng;     ///< device, strokes, tilt: independent of the noise setting
    std::mt19937_64 m_handRng;     ///< uniform spreads, turns, tremor
    std::mt19937_64 m_jitterRng;   ///< sampling instants
    std::mt19937_64 m_noiseRng;
    double m_spareNormal = 0.0;
    bool m_hasSpareNormal = false;
    DeviceErrors m_device;
    std::vector<GroundTruthStroke> m_strokes;
    Cycle m_cycle;
    Tilt m_tiltCentre;
    std::int64_t m_sampleIndex = 0;
    int m_plannedStrokes = 0;
    bool m_strokeRecorded = false;
    bool m_finished = false;
};

/// A calibration recording: the pointer held still in each pose for holdS, with
/// hand-held transitions between. Poses are gravity directions in the body frame.
struct CalibrationRecordingSettings {
    std::uint64_t seed = 1;
    double sampleRateHz = 120.0;
    double holdS = 3.0;                   ///< each pose is held still this long
    double transitionS = 1.5;             ///< smooth turn between poses, clearly moving
    double handTremorDeg = 1.0;           ///< poses are held within this of the ideal
    double noiseMg = 4.0;                 ///< white noise, 1σ per axis per sample
    double countsPerG = 64.0;             ///< quantisation step 1/countsPerG g; 0 disables
    double rangeG = 2.0;                  ///< clipping at ± this; 0 disables
    double gravityG = 1.0;                ///< local gravity in standard g
    std::vector<Vec3> poseDirections;     ///< empty: the six axis poses x+ x− y+ y− z+ z−
};

/// Ground truth of one pose of a simulated calibration recording.
struct SimulatedPose {
    Vec3 directionBody = Vec3::Zero();    ///< requested gravity direction (unit), body frame
    Vec3 meanForceBodyG = Vec3::Zero();   ///< mean true specific force over the still window
    double stillStartS = 0.0;             ///< still window [stillStartS, stillEndS)
    double stillEndS = 0.0;
};

/// A simulated calibration recording and its ground truth.
struct CalibrationRecording {
    std::vector<Sample> samples;          ///< raw readings of the device, in g
    std::vector<SimulatedPose> poses;
};

/// How a simulated calibration recording moves (the same for a seed whatever the device):
/// each pose as a hand holds it (an offset from the ideal and a slow wobble) and the
/// smooth turns between poses. The 6-axis recording reads its body rates off it.
class CalibrationPath final {
public:
    explicit CalibrationPath(const CalibrationRecordingSettings& settings);

    /// No poses, or a schedule of zero length.
    [[nodiscard]] bool empty() const { return !m_plan; }
    [[nodiscard]] double durationS() const;
    /// The poses with their still windows (meanForceBodyG zero: the recording sums it).
    [[nodiscard]] const std::vector<SimulatedPose>& poses() const;
    /// Index of the pose held at tS, or −1 in a turn between poses.
    [[nodiscard]] int heldPoseAt(double tS) const;
    /// Unit direction of gravity in the body at tS.
    [[nodiscard]] Vec3 gravityDirectionBody(double tS) const;

private:
    struct Plan;
    std::shared_ptr<const Plan> m_plan;
};

/// Simulates a calibration recording of the given device, with its ground truth.
[[nodiscard]] CalibrationRecording simulateCalibrationSession(const DeviceErrors& device,
                                                              const CalibrationRecordingSettings& settings);

/// Simulates a calibration recording of the given device into samples.
[[nodiscard]] std::vector<Sample> simulateCalibrationRecording(const DeviceErrors& device,
                                                               const CalibrationRecordingSettings& settings);

/// A random device within the simulator's error bounds (bias uniform ± biasMaxG, scale
/// 1 ± scaleErrorMax, cross-axis ± crossAxisMax). Always draws the same number of values.
[[nodiscard]] DeviceErrors randomDevice(std::mt19937_64& rng, double biasMaxG, double scaleErrorMax,
                                        double crossAxisMax);

/// The ZSTAR3 reading of a specific force: rounded to 1/countsPerG g and clipped to the
/// two's-complement range [−rangeG, rangeG − 1/countsPerG] (8-bit ±2 g: −128…127 counts).
/// countsPerG ≤ 0 skips the rounding (then clipping is ±rangeG); rangeG ≤ 0 skips clipping.
[[nodiscard]] Vec3 quantiseReading(const Vec3& rawG, double countsPerG, double rangeG);

/// Uniform in [0, 1) from the top 53 bits of one draw: the same on every standard library.
[[nodiscard]] double uniformDraw(std::mt19937_64& rng);
/// Standard normal by Box–Muller from two uniform draws (the second value is discarded).
[[nodiscard]] double normalDraw(std::mt19937_64& rng);

/// Minimum-jerk position profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ and its second derivative;
/// s is 0 before τ = 0 and 1 after τ = 1, the acceleration 0 outside [0, 1].
[[nodiscard]] double minimumJerkPosition(double tau);
[[nodiscard]] double minimumJerkAcceleration(double tau);
/// Its first derivative s'(τ) = 30τ² − 60τ³ + 30τ⁴, 0 outside [0, 1].
[[nodiscard]] double minimumJerkVelocity(double tau);
/// Largest |s''(τ)| = 10/√3, at τ = (3 ∓ √3)/6.
inline constexpr double kMinimumJerkPeakAcceleration = 5.773502691896258;

/// A stroke's tip on its minimum-jerk path at tS, starting from originM (navigation frame).
struct StrokeKinematics {
    Vec3 positionM = Vec3::Zero();
    Vec3 accelMs2 = Vec3::Zero();
    bool moving = false;   ///< within [motionStartS, motionEndS)
};
[[nodiscard]] StrokeKinematics strokeKinematicsAt(const GroundTruthStroke& stroke, const Vec3& originM, double tS);

} // namespace accelnav::dsp
