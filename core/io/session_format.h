#pragma once

// The session file format of docs/formats.md §2, shared by SessionReader and SessionWriter: the
// metadata keys, the column names and the metadata block itself.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace accelnav::io {

/// The session format version this build reads and writes ("# accelnav-session: 1").
inline constexpr int kSessionFormatVersion = 1;

namespace session_key {
inline constexpr std::string_view kFormat = "accelnav-session";
inline constexpr std::string_view kSampleRateHz = "sample_rate_hz";
inline constexpr std::string_view kDevice = "device";
inline constexpr std::string_view kRangeG = "range_g";
inline constexpr std::string_view kGyroRangeDps = "gyro_range_dps";   ///< gyroscope full scale, deg/s
inline constexpr std::string_view kGap = "gap";   ///< "# gap: <from_s> <to_s>" after the header
/// "# reference: <t_s>": the user set the chained position's reference at that stream time
/// (docs/pipeline.md §11); anywhere in the file, as often as it was set.
inline constexpr std::string_view kReference = "reference";
/// "# ground: level | sloped": what a foot walked on (docs/pipeline.md §14.4). Level, the
/// default, lets a stride that lands near the floor it left land on it; sloped (ramps, hills)
/// does not.
inline constexpr std::string_view kGround = "ground";
inline constexpr std::string_view kGroundLevel = "level";
inline constexpr std::string_view kGroundSloped = "sloped";
} // namespace session_key

namespace session_column {
inline constexpr std::string_view kTimeS = "t_s";
inline constexpr std::string_view kAxG = "ax_g";
inline constexpr std::string_view kAyG = "ay_g";
inline constexpr std::string_view kAzG = "az_g";
/// Angular rate about the accelerometer's body axes, deg/s, right-hand rule; all three or none.
inline constexpr std::string_view kGxDps = "gx_dps";
inline constexpr std::string_view kGyDps = "gy_dps";
inline constexpr std::string_view kGzDps = "gz_dps";
inline constexpr std::string_view kButton = "button";
inline constexpr std::string_view kSensor = "sensor";
} // namespace session_column

/// The column names of x-io Technologies' CSV exports (docs/formats.md §2.6), read as sessions.
namespace xio_column {
inline constexpr std::string_view kNgimuTimeS = "Time (s)";           ///< NGIMU sensors.csv
inline constexpr std::string_view kXimu3TimeUs = "Timestamp (us)";    ///< x-IMU3 Inertial.csv, microseconds
inline constexpr std::string_view kGyroX = "Gyroscope X (deg/s)";
inline constexpr std::string_view kGyroY = "Gyroscope Y (deg/s)";
inline constexpr std::string_view kGyroZ = "Gyroscope Z (deg/s)";
inline constexpr std::string_view kAccelX = "Accelerometer X (g)";
inline constexpr std::string_view kAccelY = "Accelerometer Y (g)";
inline constexpr std::string_view kAccelZ = "Accelerometer Z (g)";
} // namespace xio_column

/// Which of the readable layouts a session file has (docs/formats.md §2.6).
enum class SessionLayout : std::uint8_t {
    Accelnav,   ///< accelnav's own: metadata, t_s,ax_g,ay_g,az_g[,gx_dps,gy_dps,gz_dps][,button][,sensor]
    XioNgimu,   ///< x-io NGIMU: Time (s), Gyroscope X (deg/s)…, Accelerometer X (g)…
    Ximu3,      ///< x-io x-IMU3: Timestamp (us), then the NGIMU's gyroscope and accelerometer names
};

/// Stable lowercase name of a layout ("xio-ngimu"), for messages and JSON.
[[nodiscard]] inline const char* toString(SessionLayout layout)
{
    switch (layout) {
    case SessionLayout::Accelnav: return "accelnav";
    case SessionLayout::XioNgimu: return "xio-ngimu";
    case SessionLayout::Ximu3: return "ximu3";
    }
    return "unknown";
}

/// The leading "# key: value" lines of a session. Every key is kept in file order; the
/// ones the pipeline needs are also parsed into typed fields.
struct SessionMetadata {
    std::optional<int> formatVersion;    ///< accelnav-session
    std::optional<double> sampleRateHz;  ///< sample_rate_hz
    std::string device;                  ///< device
    std::optional<double> rangeG;        ///< range_g, full scale in g
    std::optional<double> gyroRangeDps;  ///< gyro_range_dps, gyroscope full scale in deg/s
    /// All keys as read, in order, including the five above. The writer writes the
    /// typed fields and then every entry whose key is not one of them.
    std::vector<std::pair<std::string, std::string>> entries;

    /// The value of the last entry with this key, or nullptr.
    [[nodiscard]] const std::string* find(std::string_view key) const
    {
        for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
            if (it->first == key)
                return &it->second;
        }
        return nullptr;
    }

    /// Replaces the value of key (or appends it); the typed fields are left alone.
    void set(std::string_view key, std::string value)
    {
        for (auto& entry : entries) {
            if (entry.first == key) {
                entry.second = std::move(value);
                return;
            }
        }
        entries.emplace_back(std::string(key), std::move(value));
    }

    /// A foot walked on level floors (and stairs) unless the file says "# ground: sloped".
    [[nodiscard]] bool groundIsLevel() const
    {
        const std::string* ground = find(session_key::kGround);
        return ground == nullptr || *ground != session_key::kGroundSloped;
    }

    /// True for the keys that have a typed field (written from it, not from entries).
    [[nodiscard]] static bool isTypedKey(std::string_view key)
    {
        return key == session_key::kFormat || key == session_key::kSampleRateHz || key == session_key::kDevice
            || key == session_key::kRangeG || key == session_key::kGyroRangeDps;
    }
};

} // namespace accelnav::io
