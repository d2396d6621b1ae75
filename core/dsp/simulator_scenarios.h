#pragma once

// Named families of simulated sessions (issue 9): the seed's experiment and the ways a
// real hand departs from it. An estimator is chosen on all of them together, never on
// one: each family stresses a different assumption (when the tilt changes, how late
// the button is, how long and faint a stroke is, how fine the sensor's resolution is).

#include "dsp/calibration.h"
#include "dsp/simulator.h"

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

} // namespace accelnav::dsp
