#pragma once

// Ground truth of a simulated session (docs/formats.md §4): the device's true errors and every
// stroke's true timing and displacement, as "accelnav-ground-truth" JSON, version 1.
// Numbers are written in their shortest exact form, so a read gives back the same bits.

#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "io/file_error.h"
#include "io/session_writer.h"

#include <QByteArray>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace accelnav::io {

inline constexpr const char* kGroundTruthFormat = "accelnav-ground-truth";
inline constexpr int kGroundTruthVersion = 1;
inline constexpr qint64 kGroundTruthMaxBytes = 256 * 1024 * 1024;

/// What only a 6-axis pointer has (docs/formats.md §4): its gyroscope's errors, the tip's
/// offset from the sensor and the orientation the session started in.
struct GroundTruthImu {
    dsp::GyroErrors gyro;
    dsp::Vec3 tipOffsetCm = dsp::Vec3::Zero();                                     ///< body frame, sensor to tip
    Eigen::Quaterniond orientationStart = Eigen::Quaterniond::Identity();  ///< body to navigation
};

/// What the simulator knew while it generated a session.
struct GroundTruth {
    std::uint64_t seed = 0;
    double sampleRateHz = 120.0;
    dsp::DeviceErrors device;
    std::vector<dsp::GroundTruthStroke> strokes;
    /// The settings that generated the session, written when known so a run can be repeated.
    std::optional<dsp::SimulatorSettings> settings;
    /// A 6-axis pointer's own truth; absent for the accelerometer-only simulator.
    std::optional<GroundTruthImu> imu;
};

/// The ground truth of a simulator after (or while) it ran.
[[nodiscard]] GroundTruth groundTruthOf(const dsp::PointerSimulator& simulator);

/// The ground truth of a 6-axis simulator after (or while) it ran; `settings` holds its base.
[[nodiscard]] GroundTruth groundTruthOf(const dsp::ImuPointerSimulator& simulator);

/// Runs a simulator (either pointer) to its end, writing its session to sessionPath and then
/// its ground truth to truthPath (`accelnav-cli simulate`, the tests' simulated sessions).
template <typename Simulator>
[[nodiscard]] std::optional<FileError> writeSessionAndTruth(Simulator& simulator, const std::string& sessionPath,
                                                          const std::string& truthPath, const SessionMetadata& metadata,
                                                          const SessionWriter::Settings& columns = {})
{
    SessionWriter writer(columns);
    std::optional<FileError> failure = writer.open(sessionPath, metadata);
    dsp::Sample sample;
    while (!failure && simulator.next(sample))
        failure = writer.write(sample);
    if (!failure)
        failure = writer.close();
    if (!failure)
        failure = writeGroundTruth(truthPath, groundTruthOf(simulator));
    return failure;
}

/// The JSON text of a ground truth (indented, strokes one per line).
[[nodiscard]] std::optional<FileError> groundTruthToJson(const GroundTruth& truth, QByteArray& json,
                                                         const std::string& name = "ground truth");
/// Writes a ground truth file atomically.
[[nodiscard]] std::optional<FileError> writeGroundTruth(const std::string& path, const GroundTruth& truth);

/// Parses ground truth JSON held in memory; name stands for the file in messages.
[[nodiscard]] std::optional<FileError> parseGroundTruth(const QByteArray& json, const std::string& name,
                                                        GroundTruth& out);
/// Reads a ground truth file; out is changed only on success.
[[nodiscard]] std::optional<FileError> readGroundTruth(const std::string& path, GroundTruth& out);

} // namespace accelnav::io
