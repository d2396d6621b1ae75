#pragma once

// The session file format of docs/formats.md §2, shared by SessionReader and SessionWriter: the
// metadata keys, the column names and the metadata block itself.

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
inline constexpr std::string_view kGap = "gap";   ///< "# gap: <from_s> <to_s>" after the header
/// "# reference: <t_s>": the user set the chained position's reference at that stream time
/// (docs/pipeline.md §11); anywhere in the file, as often as it was set.
inline constexpr std::string_view kReference = "reference";
} // namespace session_key

namespace session_column {
inline constexpr std::string_view kTimeS = "t_s";
inline constexpr std::string_view kAxG = "ax_g";
inline constexpr std::string_view kAyG = "ay_g";
inline constexpr std::string_view kAzG = "az_g";
inline constexpr std::string_view kButton = "button";
inline constexpr std::string_view kSensor = "sensor";
} // namespace session_column

/// The leading "# key: value" lines of a session. Every key is kept in file order; the
/// ones the pipeline needs are also parsed into typed fields.
struct SessionMetadata {
    std::optional<int> formatVersion;    ///< accelnav-session
    std::optional<double> sampleRateHz;  ///< sample_rate_hz
    std::string device;                  ///< device
    std::optional<double> rangeG;        ///< range_g, full scale in g
    /// All keys as read, in order, including the four above. The writer writes the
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

    /// True for the keys that have a typed field (written from it, not from entries).
    [[nodiscard]] static bool isTypedKey(std::string_view key)
    {
        return key == session_key::kFormat || key == session_key::kSampleRateHz || key == session_key::kDevice
            || key == session_key::kRangeG;
    }
};

} // namespace accelnav::io
