#pragma once

// Streaming decoder of the line protocol of home-built pointers (docs/protocols.md §7): one sample per
// line, `t_ms,ax,ay,az[,button]` or, from a 6-axis pointer, `t_ms,ax,ay,az,gx,gy,gz[,button]`
// (4, 5, 7 or 8 fields), ended by "\n" or "\r\n". Accelerations are in g and angular rates
// in deg/s, or raw counts converted with a configured scale. Malformed lines are skipped with a typed warning
// giving the line's byte offset; a line cut across reads is kept until its newline; a
// line longer than maxLineBytes is discarded up to the next newline, so the buffer never
// exceeds maxLineBytes.
//
// Fields may carry blanks around them and a leading '+'; numbers use '.' as decimal
// separator (std::from_chars, locale-independent); the button is 0 or 1 (1.0 accepted).
// Blank lines are skipped without a warning.
//
// Time: t_ms is the device's clock. The first accepted line is at timeOriginS (0 after
// reset()), the others at timeOriginS + (t_ms − first t_ms) / 1000. Equal times are
// accepted (session files are non-decreasing), decreasing ones are not.

#include "io/decoder_warning.h"

#include <QByteArrayView>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace accelnav::io {

/// Line-protocol decoder: Settings / feed / Diagnostics.
class LineDecoder final {
public:
    /// What the three acceleration fields hold.
    enum class Units : std::uint8_t {
        G,       ///< g, as docs/protocols.md §5 specifies by default
        Counts,  ///< raw counts: g = (counts − zeroGCounts) / countsPerG, deg/s = counts / gyroCountsPerDps
    };

    struct Settings {
        Units units = Units::G;
        double countsPerG = 64.0;        ///< counts per g when units is Counts (MMA7456L 8-bit at ±2 g)
        double zeroGCounts = 0.0;        ///< counts at 0 g when units is Counts (e.g. 512 for an analog sensor on a 10-bit ADC)
        double gyroCountsPerDps = 131.0; ///< gyro counts per deg/s when units is Counts (MPU-6050 at ±250 deg/s)
        std::size_t maxLineBytes = 256;  ///< bytes before the '\n' (a '\r' included) beyond which a line is discarded
        std::uint8_t sensor = 0;         ///< board index given to every sample
        bool startsMidLine = false;      ///< discard up to the first '\n' (a port opened while the device streams)
    };

    /// Running totals since reset(); restartTime() keeps them.
    struct Diagnostics {
        std::uint64_t bytesReceived = 0;
        std::uint64_t linesOk = 0;
        std::uint64_t gyroLines = 0;         ///< good lines with the three angular rates (7 or 8 fields)
        std::uint64_t badLines = 0;          ///< one per bad-line warning (isBadLine)
        std::uint64_t emptyLines = 0;        ///< blank lines, skipped without a warning
        std::uint64_t bytesDiscarded = 0;    ///< bytes of bad lines and of a skipped first partial line
    };

    LineDecoder();
    explicit LineDecoder(const Settings& settings);

    /// Forgets everything: partial line, time line (origin back to 0), statistics, offsets.
    void reset();
    /// After a reconnect: drops any partial line (its bytes count as discarded), forgets the
    /// device clock and puts the next accepted line at `timeOriginS`; statistics and offsets
    /// continue. startsMidLine applies again.
    void restartTime(double timeOriginS);

    /// Decodes `bytes`, appending samples and warnings to `out` (not cleared).
    void feed(std::span<const char> bytes, DecodedBatch& out);
    /// Convenience: decodes `bytes` into a fresh batch.
    [[nodiscard]] DecodedBatch feed(QByteArrayView bytes);

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }
    [[nodiscard]] const Settings& settings() const { return m_settings; }
    /// Bytes of a partial line held for the next call (never above maxLineBytes).
    [[nodiscard]] std::size_t bufferedBytes() const { return m_line.size(); }
    /// Offset of the next byte to be fed, counted since reset().
    [[nodiscard]] std::uint64_t streamOffset() const { return m_offset; }

private:
    enum class Phase : std::uint8_t { InLine, DiscardingToNewline };

    void endLine(DecodedBatch& out);
    /// False if the line was bad (and a warning was added).
    static constexpr std::size_t kMaxLineFields = 8;
    /// One line cut at its commas; count may exceed the fields kept (a line that is refused).
    struct LineFields {
        std::array<std::string_view, kMaxLineFields> text{};
        std::array<double, kMaxLineFields> values{};
        std::size_t count = 0;
        std::uint64_t bytes = 0;   ///< the line with its newline, for warnings
        [[nodiscard]] bool hasButton() const { return count == 5 || count == 8; }
    };

    [[nodiscard]] bool parseLine(std::string_view line, DecodedBatch& out);
    [[nodiscard]] static LineFields splitFields(std::string_view line);
    /// The fields as numbers (a field count of a known layout, finite values, a 0/1 button).
    [[nodiscard]] bool parseNumbers(LineFields& fields, DecodedBatch& out);
    /// The line's stream time, s; nothing (a warning) when t_ms goes back or overflows.
    [[nodiscard]] std::optional<double> streamTime(const LineFields& fields, DecodedBatch& out);
    [[nodiscard]] dsp::Sample sampleOf(const LineFields& fields, double tS);
    void badLine(DecoderWarningKind kind, std::uint64_t byteCount, const QString& reason, DecodedBatch& out);

    Settings m_settings;
    Diagnostics m_diagnostics;
    Phase m_phase = Phase::InLine;
    std::vector<char> m_line;          ///< reserved to maxLineBytes once; never grows beyond
    std::uint64_t m_offset = 0;
    std::uint64_t m_lineStart = 0;
    std::uint64_t m_lineNumber = 1;
    bool m_timeStarted = false;
    double m_timeOriginS = 0.0;
    double m_firstTimeMs = 0.0;
    double m_lastTimeMs = 0.0;
};

} // namespace accelnav::io
