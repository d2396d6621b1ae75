#pragma once

// A 6-axis pointer on the line protocol (docs/protocols.md §7: `t_ms,ax,ay,az,gx,gy,gz,button`,
// 8 fields) behind a pseudo-terminal, for the console latency benchmark: the samples of the
// 6-axis simulator (docs/simulator.md §5) written at its rate against the steady clock, from
// a thread of its own, reached through a symbolic link as a USB serial adapter would be.

#include "dsp/simulator_imu.h"

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

namespace accelnav::testing {

/// Streams ImuPointerSimulator's samples as line-protocol text on a pseudo-terminal.
class LinePointerPty final {
public:
    struct Settings {
        dsp::ImuPointerSettings pointer;   ///< its base.sampleRateHz is the line rate; base.strokes = 0: forever
        int accelDecimals = 5;             ///< g to 1e-5 (a 16-bit accelerometer's count is 1.2e-4 g at ±4 g)
        int gyroDecimals = 3;              ///< deg/s to 1e-3 (a count is 0.061 deg/s at ±2000 deg/s)
    };

    LinePointerPty(std::string linkPath, const Settings& settings);
    ~LinePointerPty();
    LinePointerPty(const LinePointerPty&) = delete;
    LinePointerPty& operator=(const LinePointerPty&) = delete;

    /// Opens the pseudo-terminal and points the link at it; false with error() set if that fails.
    [[nodiscard]] bool open();
    /// Starts writing, sample k at k / rate after this call (a blank line first, so the
    /// host's discard of a partial first line costs no sample).
    void startStreaming();
    /// Stops writing after the line in progress; safe to call twice.
    void stopStreaming();

    [[nodiscard]] const std::string& linkPath() const { return m_linkPath; }
    [[nodiscard]] const std::string& error() const { return m_error; }
    /// Lines written in full so far.
    [[nodiscard]] std::uint64_t samplesWritten() const { return m_written.load(); }
    /// Time the writer was late by at worst (its thread not scheduled, the pseudo-terminal full), s.
    [[nodiscard]] double worstLatenessS() const { return static_cast<double>(m_worstLatenessNs.load()) * 1e-9; }

private:
    void run();
    [[nodiscard]] bool writeAll(const std::string& text);
    void formatLine(const dsp::Sample& s, std::string& out) const;

    std::string m_linkPath;
    Settings m_settings;
    std::string m_error;
    int m_master = -1;
    int m_slave = -1;
    std::thread m_thread;
    std::atomic<bool> m_running{false};
    std::atomic<std::uint64_t> m_written{0};
    std::atomic<std::int64_t> m_worstLatenessNs{0};
};

} // namespace accelnav::testing
