#pragma once

// A simulated 6-axis pointer (docs/simulator.md §5): the accelerometer of simulator.h and a
// MEMS gyroscope on a pointer whose tip is a lever arm r away from the sensor. The strokes
// are the tip's (minimum-jerk, as the accelerometer-only simulator draws them); the body
// turns while drawing and about the still tip between strokes. Its own class, so the
// accelerometer-only simulator and its families give exactly the sessions they gave.
//
// Kinematics (docs/pipeline.md §1 conventions, C = C_b^n body to navigation, r in the body):
//   sensor position  p_s = p_tip − C r
//   sensor accel     a_s = a_tip − C (α × r + ω × (ω × r))        ω, α: body rate and its derivative, body frame
//   accelerometer    f_b = Cᵀ (a_s + [0, 0, g])
//   gyroscope        the body rate ω
// Every orientation change is a turn about one body-fixed axis with a minimum-jerk angle
// profile, so ω, α and C are exact at every instant (no numerical differentiation).

#include "dsp/simulator.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <random>
#include <vector>

namespace accelnav::dsp {

/// The errors of one simulated gyroscope: raw = scaleMatrix · ω + bias(t) + noise, in deg/s.
struct GyroErrors {
    Vec3 biasDps = Vec3::Zero();            ///< the bias when a recording starts (it then walks)
    Mat3 scaleMatrix = Mat3::Identity();    ///< diagonal = scale, off-diagonal = cross-axis
};

/// A MEMS gyroscope of the MPU-6500 / ICM-20948 / BMI270 class.
struct GyroSettings {
    double biasMaxDps = 2.0;              ///< turn-on bias, uniform ± this per axis
    double biasWalkDpsPerSqrtS = 0.003;   ///< bias instability as a random walk: 1σ change over 1 s
    double noiseDps = 0.07;               ///< white noise, 1σ per axis per sample (0.01 °/s/√Hz at 50 Hz bandwidth)
    double scaleErrorMax = 0.01;          ///< scale 1 ± this
    double crossAxisMax = 0.002;          ///< cross-axis coupling ± this
    double rangeDps = 2000.0;             ///< clipping at ± this (±250 … ±2000); 0 disables
    double countsPerDps = 16.4;           ///< quantisation step 1/countsPerDps (16.4 LSB/°/s at ±2000); 0 disables
};

/// A random gyroscope within the settings' bounds; always draws the same number of values.
[[nodiscard]] GyroErrors randomGyro(std::mt19937_64& rng, const GyroSettings& settings);

/// The accelerometer-side defaults of the 6-axis pointer: a hand (the uniform spreads of
/// docs/simulator.md §3) at 200 Hz, a 16-bit-class accelerometer (±4 g, 8192 counts/g, 2 mg).
[[nodiscard]] SimulatorSettings imuPointerBaseSettings();

/// Settings of the 6-axis pointer. Of `base` it reads: seed, strokes, sampleRateHz, the
/// durations, lengths and directions with their spreads (directionCycleDeg included), the
/// rests, the button lags with their spread, gravityG, tiltStartDeg and the accelerometer's
/// errors, noise and resolution. The tilt drift, the roll/pitch-only turns, tremor and
/// sampling jitter of the accelerometer-only simulator are not used: its turns are below.
struct ImuPointerSettings {
    SimulatorSettings base = imuPointerBaseSettings();
    GyroSettings gyro;
    double tipOffsetMinCm = 8.0;          ///< |r|, sensor to tip, uniform in this range per device
    double tipOffsetMaxCm = 15.0;
    double tipOffsetTiltMaxDeg = 30.0;    ///< r points from the body's −z by up to this, any azimuth
    double drawTurnMinDeg = 0.0;          ///< turn while drawing: angle uniform in this range…
    double drawTurnMaxDeg = 30.0;         ///< …about an axis uniform on the sphere, within the motion
    double maxTiltDeg = 45.0;             ///< a drawing turn that would tilt the body z further turns the other way
    double tipTurnMinDeg = 0.0;           ///< after every stroke but the last, a turn about the vertical
    double tipTurnMaxDeg = 180.0;         ///< through the still tip, either sense, angle uniform in this range
    double tipTurnMinS = 1.0;             ///< its duration, uniform in this range
    double tipTurnMaxS = 2.0;
    double tipTurnRestS = 0.4;            ///< still between the release's latest time and the turn's start
    double firstRestS = 2.0;              ///< the session starts with at least this long still
};

/// What the 6-axis simulator knows about the sample it has just produced (reference frame).
struct ImuSampleTruth {
    Eigen::Quaterniond qBodyToNav = Eigen::Quaterniond::Identity();
    Vec3 tipPositionNavM = Vec3::Zero();
    Vec3 sensorPositionNavM = Vec3::Zero();
    Vec3 tipAccelNavMs2 = Vec3::Zero();
    Vec3 sensorAccelNavMs2 = Vec3::Zero();
    Vec3 rateBodyRadS = Vec3::Zero();             ///< ω, body frame
    Vec3 angularAccelBodyRadS2 = Vec3::Zero();    ///< α = dω/dt, body frame
    Vec3 specificForceBodyG = Vec3::Zero();       ///< f_b before device errors, noise and quantisation
    Vec3 gyroBiasDps = Vec3::Zero();              ///< the gyro's bias at this sample
    int strokeIndex = 0;
    bool moving = false;                          ///< the tip moves: inside [motionStartS, motionEndS)
    bool turningAboutTip = false;                 ///< inside a turn about the still tip
};

/// f_b in g of a sensor at r (body, m) from a tip accelerating at tipAccelNavMs2, the body
/// turning at ω with α (body frame, rad/s, rad/s²) and oriented by C (body to navigation).
[[nodiscard]] Vec3 leverArmSpecificForceG(const Mat3& bodyToNav, const Vec3& rateBodyRadS,
                                          const Vec3& angularAccelBodyRadS2, const Vec3& tipAccelNavMs2,
                                          const Vec3& tipOffsetBodyM, double gravityG);

/// Reads a device's accelerometer and gyroscope: errors, white noise, the gyro's bias walk,
/// quantisation and clipping. Each noise has its own stream, seeded from one seed.
class ImuReadout final {
public:
    ImuReadout(std::uint64_t seed, const DeviceErrors& accel, const GyroErrors& gyro, double sampleRateHz,
               double noiseMg, double countsPerG, double rangeG, const GyroSettings& gyroSettings);

    /// The raw sample of a true specific force (g) and body rate (rad/s); advances the bias walk.
    [[nodiscard]] Sample read(double tS, const Vec3& specificForceBodyG, const Vec3& rateBodyRadS);
    [[nodiscard]] const Vec3& gyroBiasDps() const { return m_biasDps; }

private:
    DeviceErrors m_accel;
    GyroErrors m_gyro;
    GyroSettings m_gyroSettings;
    double m_noiseG = 0.0;
    double m_countsPerG = 0.0;
    double m_rangeG = 0.0;
    double m_walkStepDps = 0.0;
    Vec3 m_biasDps = Vec3::Zero();
    std::mt19937_64 m_accelNoise;
    std::mt19937_64 m_gyroNoise;
    std::mt19937_64 m_walk;
};

/// The 6-axis pointer, one sample at a time (constant memory, as PointerSimulator).
class ImuPointerSimulator final {
public:
    explicit ImuPointerSimulator(const ImuPointerSettings& settings = {});

    /// The next raw sample (accelG in g and gyroDps in deg/s, uncalibrated, hasGyro set);
    /// false when all strokes are done.
    bool next(Sample& out);
    bool next(Sample& out, ImuSampleTruth& truth);

    [[nodiscard]] const DeviceErrors& device() const { return m_device; }
    [[nodiscard]] const GyroErrors& gyro() const { return m_gyro; }
    /// r, from the sensor to the tip, body frame, cm.
    [[nodiscard]] const Vec3& tipOffsetCm() const { return m_tipOffsetCm; }
    [[nodiscard]] const Eigen::Quaterniond& orientationAtStart() const { return m_qStart; }
    /// Strokes whose motion has started so far, with the 6-axis fields filled.
    [[nodiscard]] const std::vector<GroundTruthStroke>& strokes() const { return m_strokes; }
    [[nodiscard]] const ImuPointerSettings& settings() const { return m_settings; }

private:
    /// A turn about a body-fixed axis over [startS, endS), minimum-jerk in angle.
    struct Turn {
        Vec3 axisBody = Vec3::UnitZ();
        double angleRad = 0.0;
        double startS = 0.0;
        double endS = 0.0;
        [[nodiscard]] double progress(double tS) const;
        [[nodiscard]] double rate(double tS) const;           ///< dθ/dt
        [[nodiscard]] double acceleration(double tS) const;   ///< d²θ/dt²
    };
    /// Rest, the tip's stroke with a turn while drawing, rest, the turn about the tip, [rest].
    struct Cycle {
        double startS = 0.0;
        double endS = 0.0;
        Eigen::Quaterniond qStart = Eigen::Quaterniond::Identity();
        Turn draw;
        Turn aboutTip;
        Vec3 originM = Vec3::Zero();
        GroundTruthStroke stroke;
    };

    /// The random numbers one cycle is planned from.
    struct CycleDraws {
        std::vector<double> u;   ///< uniforms in [0, 1), by index (docs/simulator.md §5)
        double durationZ = 0.0, lengthZ = 0.0, directionZ = 0.0, pressZ = 0.0, releaseZ = 0.0;   ///< standard normals
    };
    /// The stroke's timing, size and direction, and the rests around it.
    struct StrokePlan {
        double durationS = 0.0;
        double lengthCm = 0.0;
        double directionDeg = 0.0;
        double pressLagS = 0.0;
        double releaseLagS = 0.0;
        double releaseBoundS = 0.0;
        double restBeforeS = 0.0;
        double restAfterS = 0.0;
        bool turnsAfter = false;
    };

    void planNextCycle();
    [[nodiscard]] CycleDraws drawCycle();
    [[nodiscard]] StrokePlan planStroke(const CycleDraws& draws) const;
    void placeStroke(Cycle& next, const StrokePlan& plan, const CycleDraws& draws) const;
    [[nodiscard]] Turn planDrawTurn(const Eigen::Quaterniond& qStart, double motionStartS, double motionEndS,
                                    const std::vector<double>& u) const;
    [[nodiscard]] Eigen::Quaterniond orientationAt(double tS) const;

    ImuPointerSettings m_settings;
    std::mt19937_64 m_planRng;
    DeviceErrors m_device;
    GyroErrors m_gyro;
    Vec3 m_tipOffsetCm = Vec3::Zero();
    Eigen::Quaterniond m_qStart = Eigen::Quaterniond::Identity();
    ImuReadout m_readout;
    std::vector<GroundTruthStroke> m_strokes;
    Cycle m_cycle;
    std::int64_t m_sampleIndex = 0;
    int m_plannedStrokes = 0;
    bool m_strokeRecorded = false;
    bool m_finished = false;
};

/// A six-position (or free-pose) calibration recording of a 6-axis device: the
/// accelerometer exactly as simulateCalibrationSession gives it for the same device and
/// settings, and the gyroscope reading the body rate of the same motion (the minimal
/// rotation that moves gravity along its path, ω = ġ × g for unit g in the body) with its
/// bias starting at gyro.biasDps. The still poses' gyro mean is that bias, to noise and walk.
[[nodiscard]] CalibrationRecording simulateImuCalibrationSession(const DeviceErrors& device, const GyroErrors& gyro,
                                                                 const GyroSettings& gyroSettings,
                                                                 const CalibrationRecordingSettings& settings);

/// A pivot recording: the tip held in a divot, the pointer swept about two horizontal axes
/// through it, with rests at the start and the end.
struct PivotRecordingSettings {
    std::uint64_t seed = 1;
    double sampleRateHz = 200.0;
    double restStartS = 2.0;
    double restEndS = 2.0;
    double sweepS = 15.0;                 ///< the sweep between the rests (10–20 s)
    double rampS = 1.5;                   ///< the sweep's amplitude grows and fades over this
    double sweepMinDeg = 20.0;            ///< amplitude about each axis, uniform in this range
    double sweepMaxDeg = 40.0;
    double sweepMinHz = 0.15;             ///< frequency about each axis, uniform in this range
    double sweepMaxHz = 0.45;
    double tiltStartDeg = 10.0;           ///< the pointer's roll/pitch at rest, uniform ± this
    double noiseMg = 2.0;
    double countsPerG = 8192.0;
    double rangeG = 4.0;
    double gravityG = 1.0;
};

/// A simulated pivot recording of the device with its tip offset (body, cm).
[[nodiscard]] std::vector<Sample> simulatePivotRecording(const DeviceErrors& device, const GyroErrors& gyro,
                                                         const GyroSettings& gyroSettings, const Vec3& tipOffsetCm,
                                                         const PivotRecordingSettings& settings);

/// Yaw of a body-to-navigation rotation: the heading of the body x axis about z, degrees, (−180, 180].
[[nodiscard]] double headingDeg(const Eigen::Quaterniond& qBodyToNav);
/// Roll and pitch of C = Rz(ψ)·Ry(θ)·Rx(φ) (docs/pipeline.md §1).
[[nodiscard]] Tilt tiltOf(const Eigen::Quaterniond& qBodyToNav);

} // namespace accelnav::dsp
