#pragma once

// OpenIGTLink messages as accelnav sends and reads them (docs/protocols.md §9): built with Debian's
// libOpenIGTLink 1.11, which writes header version 1 (the 58-byte big-endian header with the
// CRC-64 of the body) that 3D Slicer's OpenIGTLinkIF and PLUS read. Incoming headers are
// parsed here by hand, whatever their version, because only the body size is needed to
// skip a message, and the library refuses to unpack the version-2 headers Slicer sends.

#include "acquisition/steady_time.h"
#include "dsp/types.h"

#include <QByteArray>

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

namespace accelnav::openigtlink {

inline constexpr int kDefaultPort = 18944;                       ///< the OpenIGTLink default
inline constexpr const char* kTransformName = "StylusTipToReference";   ///< PLUS's name for a stylus tip
inline constexpr const char* kStrokeResultName = "StrokeResult";
inline constexpr const char* kStatusName = "accelnav";
inline constexpr std::size_t kHeaderSize = 58;
/// IANA MIBenum of UTF-8, the STRING message's encoding field.
inline constexpr std::uint16_t kUtf8Encoding = 106;

/// A time on the wall clock: what a message header's time stamp carries.
using WallTime = std::chrono::system_clock::time_point;

/// A message header as it arrived (any version).
struct MessageHeader {
    std::uint16_t version = 0;
    std::string type;          ///< e.g. "TRANSFORM", "STATUS"
    std::string deviceName;
    std::uint64_t timestamp = 0;   ///< 32.32 fixed-point seconds since the epoch
    std::uint64_t bodySize = 0;
    std::uint64_t crc = 0;
};

/// Reads the 58 bytes at `bytes` (the caller guarantees them).
[[nodiscard]] MessageHeader parseHeader(const char* bytes);

/// The wall-clock time of a steady-clock time (the acquisition's clock), as of now.
[[nodiscard]] WallTime wallTimeOf(acquisition::SteadyTime steady);
/// The header's 32.32 fixed-point time stamp as a wall-clock time.
[[nodiscard]] WallTime timestampToWallTime(std::uint64_t timestamp);

/// TRANSFORM: the 3×3 rotation (body to reference) and the translation in millimetres.
[[nodiscard]] QByteArray transformMessage(const char* deviceName, const dsp::Mat3& rotation,
                                          const dsp::Vec3& translationMm, WallTime wall);
/// STRING in UTF-8.
[[nodiscard]] QByteArray stringMessage(const char* deviceName, const std::string& utf8, WallTime wall);
/// STATUS with code 1 (OK) and a status text.
[[nodiscard]] QByteArray statusMessage(const char* deviceName, const std::string& statusText, WallTime wall);

} // namespace accelnav::openigtlink
