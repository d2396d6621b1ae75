#pragma once

// A ZSTAR3 USB stick stand-in on a pseudo-terminal, for the acquisition tests and the
// latency benchmark. It answers the session handshake of docs/protocols.md §3 ('x'→'X', 'r'→'z',
// 'R'→'N', 'X'+mask→'x'+mask) and, once burst mode is on, streams burst frames of strokes
// from the core simulator: 4 samples per frame at 120 Hz, stamped by a 24-bit receive-time
// counter in 4 µs steps that starts close to its wrap. The host reaches it through a
// symbolic link; "unplug" closes the pseudo-terminal and removes the link, "replug" opens a
// new one behind the same link path, as a USB stick that comes back would.
//
// The stick's own clock runs from the first burst-on, at speedFactor times real time; the
// frames due while it is unplugged or stalled are lost (their samples are drawn and
// dropped), as the boards keep sampling while the receiver is away. Everything runs on one
// thread of its own; the observers lock a mutex.

#include "dsp/simulator.h"
#include "dsp/types.h"
#include "io/zstar3_protocol.h"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace accelnav::testing {

/// A pseudo-terminal that behaves like a ZSTAR3 stick in burst mode.
class FakeZstar3Stick final {
public:
    struct Settings {
        dsp::SimulatorSettings simulator;        ///< board 0's strokes (board i uses seed + i); strokes > 0 ends the stream
        std::uint16_t boardMask = 0x0001;        ///< boards that stream (and the connected mask the stick reports)
        io::Zstar3Format format;                 ///< counts per g, button bit, rate, tick
        double speedFactor = 1.0;                ///< 1: real time; 8: eight times faster; 0: as fast as the reader takes it
        std::uint32_t firstTicks = 0xFFF000;     ///< receive counter of the first frame (wraps after ~16 ms at 1×)
        double garbageFraction = 0.0;            ///< garbage bytes between frames, as a share of all bytes sent
        std::uint64_t garbageSeed = 7;
        bool burstAckHasMask = true;             ///< false: 'X'+mask is answered with a bare 'x' (a stick that omits the mask)
    };

    /// One frame fully written to the pseudo-terminal.
    struct SentFrame {
        std::int64_t writtenNs = 0;              ///< steady clock when its last byte was written
        std::uint8_t board = 0;
        double lastSampleS = 0.0;                ///< simulator time of its last sample
    };

    FakeZstar3Stick(std::string linkPath, const Settings& settings);
    ~FakeZstar3Stick();
    FakeZstar3Stick(const FakeZstar3Stick&) = delete;
    FakeZstar3Stick& operator=(const FakeZstar3Stick&) = delete;

    /// Opens a new pseudo-terminal and points the link at it; false with error() set if that fails.
    [[nodiscard]] bool plug();
    /// Closes the pseudo-terminal (the host sees a hang-up) and removes the link; burst mode ends.
    void unplug();
    /// A stalled stick sends nothing and answers nothing, with the port still open.
    void setStalled(bool stalled);

    [[nodiscard]] const std::string& linkPath() const { return m_linkPath; }
    [[nodiscard]] std::string error() const;
    [[nodiscard]] bool isPlugged() const;
    [[nodiscard]] bool isBursting() const;
    [[nodiscard]] int burstStarts() const;
    [[nodiscard]] int burstStops() const;
    /// Every byte the host sent, in order, over all plugs.
    [[nodiscard]] std::string bytesFromHost() const;
    [[nodiscard]] bool sawBootLoaderByte() const;
    /// True once board 0's simulator has run out of strokes and its last frame went out.
    [[nodiscard]] bool streamEnded() const;
    /// Board 0's samples whose frames were written in full, in order (simulator time and g).
    [[nodiscard]] std::vector<dsp::Sample> sentSamples() const;
    [[nodiscard]] std::size_t sentSampleCount() const;
    /// Board 0's samples drawn while the stick was unplugged or stalled (lost).
    [[nodiscard]] std::size_t lostSampleCount() const;
    [[nodiscard]] std::size_t garbageBytesSent() const;
    /// Every frame written, all boards.
    [[nodiscard]] std::vector<SentFrame> sentFrames() const;
    /// Board 0's strokes so far (all of them once streamEnded()).
    [[nodiscard]] std::vector<dsp::GroundTruthStroke> groundTruth() const;
    /// Board 0's device errors (for its true calibration).
    [[nodiscard]] dsp::DeviceErrors device() const;
    /// Called on the stick's thread after each frame is fully written (the latency benchmark).
    void setFrameWrittenHook(std::function<void(const SentFrame&)> hook);

private:
    struct Board {
        std::uint8_t index = 0;
        std::optional<dsp::PointerSimulator> simulator;
        bool ended = false;
    };
    struct PendingFrame {
        std::uint64_t endOffset = 0;   ///< stream offset just past its ']'
        SentFrame frame;
        std::vector<dsp::Sample> samples;  ///< board 0 only
    };
    enum class Request { None, Plug, Unplug, Quit };

    void run();
    void handleRequest(Request request);
    void doPlug();
    void doUnplug();
    void readFromHost();
    void handleCommandByte(char c);
    void reply(std::string_view bytes);
    void produceDueFrames(std::int64_t nowNs);
    void produceFrame(Board& board, bool keep, std::int64_t nowNs);
    void writePending(std::int64_t nowNs);
    [[nodiscard]] std::int64_t nextFrameDueNs() const;
    [[nodiscard]] double framePeriodS() const;

    std::string m_linkPath;
    Settings m_settings;

    mutable std::mutex m_mutex;
    std::condition_variable m_cv;
    Request m_request = Request::None;
    bool m_requestDone = false;
    std::thread m_thread;
    int m_wakeFds[2] = {-1, -1};

    // Owned by the stick thread; read by observers under m_mutex.
    int m_master = -1;
    int m_slave = -1;
    std::string m_slaveName;
    std::string m_error;
    bool m_stalled = false;
    bool m_bursting = false;
    int m_burstStarts = 0;
    int m_burstStops = 0;
    int m_maskBytesPending = 0;
    io::Zstar3SampleWidth m_width = io::Zstar3SampleWidth::Bits16;
    std::string m_fromHost;
    bool m_sawBootLoader = false;
    std::vector<Board> m_boards;
    bool m_clockStarted = false;
    std::int64_t m_clockStartNs = 0;
    std::uint64_t m_framesProduced = 0;        ///< frame periods elapsed on the stick's clock
    std::string m_out;                          ///< bytes not yet written
    std::uint64_t m_outOffset = 0;              ///< stream offset of m_out[0]
    std::deque<PendingFrame> m_pending;
    std::vector<dsp::Sample> m_sent;
    std::size_t m_lost = 0;
    std::size_t m_garbage = 0;
    std::vector<SentFrame> m_sentFrames;
    std::uint64_t m_garbageState = 0;
    std::function<void(const SentFrame&)> m_hook;
};

} // namespace accelnav::testing
