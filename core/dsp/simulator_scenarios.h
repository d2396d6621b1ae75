#pragma once

// Named families of simulated sessions (issue 9): the seed's experiment and the ways a
// real hand departs from it. An estimator is chosen on all of them together, never on
// one: each family stresses a different assumption (when the tilt changes, how late
// the button is, how long and faint a stroke is, how fine the sensor's resolution is).

#include "dsp/calibration.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace accelnav::dsp {

struct SimulatorScenario {
    std::string_view name;
    std::string_view models;   ///< one line: what the family models and why
};

/// Every family, in the order the benchmark prints them.
[[nodiscard]] const std::vector<SimulatorScenario>& simulatorScenarios();

/// The settings of one session of a family. Values that belong to a session rather than
/// a stroke (the noise of the device, the tremor of the hand) are drawn from the seed,
/// so sessions of one family with different seeds cover its whole range.
/// Empty when the name is not a family's.
[[nodiscard]] std::optional<SimulatorSettings> scenarioSettings(std::string_view name, std::uint64_t seed,
                                                                int strokes);

/// The six axis poses and the eight corners of the cube: enough orientations for the
/// full model with redundancy (docs/pipeline.md §3).
[[nodiscard]] std::vector<Vec3> fullCalibrationPoseDirections();

/// A simulated session as a user would have it: the samples, and the calibration
/// fitted from a simulated calibration recording of the same device.
struct SimulatedSession {
    SimulatorSettings settings;
    std::vector<Sample> samples;
    std::vector<GroundTruthStroke> truth;
    DeviceErrors device;
    Calibration calibration;
    bool calibrationFitted = false;   ///< false: the fit was refused, the device's true inverse is used
};

/// Runs a simulator to its end and calibrates its device with `model` (six axis poses
/// for six-position, the fourteen of fullCalibrationPoseDirections for full).
[[nodiscard]] SimulatedSession simulateSession(const SimulatorSettings& settings, CalibrationModel model);

// --- the 6-axis pointer (docs/simulator.md §5) -------------------------------------------

/// A family of 6-axis sessions: closed regular polygons of the tip.
struct ImuScenario {
    std::string_view name;
    std::string_view models;   ///< one line: what the family models
    int sides = 4;             ///< strokes per polygon
};

/// Every 6-axis family, in the order the benchmark prints them (names start with `imu-`).
[[nodiscard]] const std::vector<ImuScenario>& imuScenarios();
[[nodiscard]] const ImuScenario* findImuScenario(std::string_view name);

/// The settings of one session of a 6-axis family: a regular polygon of side 2–5 cm
/// (per session), its first side in any direction, either sense; `strokes` strokes along
/// its sides in turn (a multiple of the sides closes it). Empty when not a family's name.
[[nodiscard]] std::optional<ImuPointerSettings> imuScenarioSettings(std::string_view name, std::uint64_t seed,
                                                                    int strokes);

/// A simulated 6-axis session as a user would have it, with the recordings of its device.
struct SimulatedImuSession {
    ImuPointerSettings settings;
    std::vector<Sample> samples;
    std::vector<GroundTruthStroke> truth;
    DeviceErrors device;
    GyroErrors gyro;
    Vec3 tipOffsetCm = Vec3::Zero();
    Eigen::Quaterniond orientationAtStart = Eigen::Quaterniond::Identity();
    CalibrationRecording calibrationRecording;   ///< six axis poses (or fourteen for full), with the gyro
    std::vector<Sample> pivotRecording;
    /// The accelerometer fitted from calibrationRecording (the device's true inverse when the
    /// fit is refused); gyroBiasDps the mean gyro reading over the recording's still poses
    /// and tipOffsetCm the true offset, standing in for calibrate's and pivot's fits.
    Calibration calibration;
    bool calibrationFitted = false;
};

/// The settings of the 6-axis calibration recording of a session's device.
[[nodiscard]] CalibrationRecordingSettings imuCalibrationRecordingSettings(const ImuPointerSettings& settings,
                                                                           CalibrationModel model);
/// The settings of the pivot recording of a session's device.
[[nodiscard]] PivotRecordingSettings imuPivotRecordingSettings(const ImuPointerSettings& settings);

/// Runs a 6-axis simulator to its end, simulates its device's calibration and pivot
/// recordings and calibrates the accelerometer with `model`.
[[nodiscard]] SimulatedImuSession simulateImuSession(const ImuPointerSettings& settings, CalibrationModel model);

/// Mean gyro reading over a recording's still poses, deg/s (zero when none is still).
[[nodiscard]] Vec3 meanGyroOverStillPoses(const CalibrationRecording& recording);

} // namespace accelnav::dsp
