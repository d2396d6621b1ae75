#include "fake_zstar3_stick.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace accelnav::testing {

namespace {

constexpr std::size_t kSamplesPerFrame = io::kZstar3MaxSamplesPerFrame;
/// Beyond this many unwritten bytes (a host that stopped reading) new frames are lost.
constexpr std::size_t kMaxUnwrittenBytes = 64 * 1024;
/// As fast as possible: produce frames while fewer than this many bytes wait.
constexpr std::size_t kFastModeLowWater = 2048;
constexpr std::string_view kGarbageAlphabet = "GHIJKLMNOPQRSTUVWYghijklmnopqrstuvwy!#$%&*+-=?@^_|~";

[[nodiscard]] std::int64_t steadyNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

[[nodiscard]] std::uint64_t nextRandom(std::uint64_t& state)
{
    // xorshift64*: deterministic garbage, independent of the standard library.
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 2685821657736338717ULL;
}

} // namespace

FakeZstar3Stick::FakeZstar3Stick(std::string linkPath, const Settings& settings)
    : m_linkPath(std::move(linkPath))
    , m_settings(settings)
    , m_garbageState(settings.garbageSeed | 1u)
{
    for (std::uint8_t i = 0; i < 16; ++i) {
        if ((m_settings.boardMask & (1u << i)) == 0)
            continue;
        Board board;
        board.index = i;
        dsp::SimulatorSettings s = m_settings.simulator;
        s.seed += i;
        board.simulator.emplace(s);
        m_boards.push_back(std::move(board));
    }
    if (::pipe2(m_wakeFds, O_CLOEXEC | O_NONBLOCK) != 0) {
        m_error = std::string("pipe2: ") + std::strerror(errno);
        return;
    }
    m_thread = std::thread([this] { run(); });
}

FakeZstar3Stick::~FakeZstar3Stick()
{
    if (m_thread.joinable()) {
        {
            std::unique_lock lock(m_mutex);
            m_request = Request::Quit;
        }
        const char byte = 1;
        static_cast<void>(::write(m_wakeFds[1], &byte, 1));
        m_thread.join();
    }
    doUnplug();
    for (int& fd : m_wakeFds) {
        if (fd >= 0)
            ::close(fd);
        fd = -1;
    }
}

bool FakeZstar3Stick::plug()
{
    std::unique_lock lock(m_mutex);
    if (!m_thread.joinable())
        return false;
    m_request = Request::Plug;
    m_requestDone = false;
    const char byte = 1;
    static_cast<void>(::write(m_wakeFds[1], &byte, 1));
    m_cv.wait(lock, [this] { return m_requestDone; });
    return m_master >= 0;
}

void FakeZstar3Stick::unplug()
{
    std::unique_lock lock(m_mutex);
    if (!m_thread.joinable())
        return;
    m_request = Request::Unplug;
    m_requestDone = false;
    const char byte = 1;
    static_cast<void>(::write(m_wakeFds[1], &byte, 1));
    m_cv.wait(lock, [this] { return m_requestDone; });
}

void FakeZstar3Stick::setStalled(bool stalled)
{
    std::unique_lock lock(m_mutex);
    m_stalled = stalled;
    const char byte = 1;
    static_cast<void>(::write(m_wakeFds[1], &byte, 1));
}

std::string FakeZstar3Stick::error() const
{
    std::unique_lock lock(m_mutex);
    return m_error;
}

bool FakeZstar3Stick::isPlugged() const
{
    std::unique_lock lock(m_mutex);
    return m_master >= 0;
}

bool FakeZstar3Stick::isBursting() const
{
    std::unique_lock lock(m_mutex);
    return m_bursting;
}

int FakeZstar3Stick::burstStarts() const
{
    std::unique_lock lock(m_mutex);
    return m_burstStarts;
}

int FakeZstar3Stick::burstStops() const
{
    std::unique_lock lock(m_mutex);
    return m_burstStops;
}

std::string FakeZstar3Stick::bytesFromHost() const
{
    std::unique_lock lock(m_mutex);
    return m_fromHost;
}

bool FakeZstar3Stick::sawBootLoaderByte() const
{
    std::unique_lock lock(m_mutex);
    return m_sawBootLoader;
}

bool FakeZstar3Stick::streamEnded() const
{
    std::unique_lock lock(m_mutex);
    return !m_boards.empty() && m_boards.front().ended && m_pending.empty();
}

std::vector<dsp::Sample> FakeZstar3Stick::sentSamples() const
{
    std::unique_lock lock(m_mutex);
    return m_sent;
}

std::size_t FakeZstar3Stick::sentSampleCount() const
{
    std::unique_lock lock(m_mutex);
    return m_sent.size();
}

std::size_t FakeZstar3Stick::lostSampleCount() const
{
    std::unique_lock lock(m_mutex);
    return m_lost;
}

std::size_t FakeZstar3Stick::garbageBytesSent() const
{
    std::unique_lock lock(m_mutex);
    return m_garbage;
}

std::vector<FakeZstar3Stick::SentFrame> FakeZstar3Stick::sentFrames() const
{
    std::unique_lock lock(m_mutex);
    return m_sentFrames;
}

std::vector<dsp::GroundTruthStroke> FakeZstar3Stick::groundTruth() const
{
    std::unique_lock lock(m_mutex);
    return m_boards.empty() ? std::vector<dsp::GroundTruthStroke>{} : m_boards.front().simulator->strokes();
}

dsp::DeviceErrors FakeZstar3Stick::device() const
{
    std::unique_lock lock(m_mutex);
    return m_boards.empty() ? dsp::DeviceErrors{} : m_boards.front().simulator->device();
}

void FakeZstar3Stick::setFrameWrittenHook(std::function<void(const SentFrame&)> hook)
{
    std::unique_lock lock(m_mutex);
    m_hook = std::move(hook);
}

double FakeZstar3Stick::framePeriodS() const
{
    return static_cast<double>(kSamplesPerFrame) / m_settings.format.sampleRateHz;
}

std::int64_t FakeZstar3Stick::nextFrameDueNs() const
{
    if (m_settings.speedFactor <= 0.0)
        return m_clockStartNs;
    const double dueS = static_cast<double>(m_framesProduced + 1) * framePeriodS() / m_settings.speedFactor;
    return m_clockStartNs + static_cast<std::int64_t>(dueS * 1e9);
}

void FakeZstar3Stick::run()
{
    std::unique_lock lock(m_mutex);
    for (;;) {
        if (m_request != Request::None) {
            const Request request = m_request;
            m_request = Request::None;
            if (request == Request::Quit)
                return;
            handleRequest(request);
            m_requestDone = true;
            m_cv.notify_all();
        }
        const std::int64_t nowNs = steadyNs();
        produceDueFrames(nowNs);
        writePending(nowNs);

        int timeoutMs = -1;
        if (m_clockStarted && std::any_of(m_boards.begin(), m_boards.end(), [](const Board& b) { return !b.ended; })) {
            const bool fast = m_settings.speedFactor <= 0.0;
            const std::int64_t waitNs = fast ? 0 : nextFrameDueNs() - steadyNs();
            timeoutMs = fast ? (m_out.size() < kFastModeLowWater ? 0 : 50)
                             : static_cast<int>(std::clamp<std::int64_t>((waitNs + 999'999) / 1'000'000, 0, 1000));
        }
        std::array<pollfd, 2> fds{};
        fds[0] = {m_wakeFds[0], POLLIN, 0};
        nfds_t count = 1;
        if (m_master >= 0) {
            fds[1] = {m_master, static_cast<short>(POLLIN | (m_out.empty() ? 0 : POLLOUT)), 0};
            count = 2;
        }
        lock.unlock();
        const int ready = ::poll(fds.data(), count, timeoutMs);
        lock.lock();
        if (ready <= 0)
            continue;
        if (fds[0].revents & POLLIN) {
            std::array<char, 64> drain{};
            while (::read(m_wakeFds[0], drain.data(), drain.size()) > 0) {
            }
        }
        if (count == 2 && m_master == fds[1].fd && (fds[1].revents & POLLIN))
            readFromHost();
    }
}

void FakeZstar3Stick::handleRequest(Request request)
{
    if (request == Request::Plug)
        doPlug();
    else if (request == Request::Unplug)
        doUnplug();
}

void FakeZstar3Stick::doPlug()
{
    if (m_master >= 0)
        doUnplug();
    std::array<char, 128> name{};
    int master = -1;
    int slave = -1;
    if (::openpty(&master, &slave, name.data(), nullptr, nullptr) != 0) {
        m_error = std::string("openpty: ") + std::strerror(errno);
        return;
    }
    // Raw before the host opens it: no echo of what the stick writes, no line editing.
    termios raw{};
    ::tcgetattr(slave, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(slave, TCSANOW, &raw);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    ::fcntl(master, F_SETFD, FD_CLOEXEC);
    ::fcntl(slave, F_SETFD, FD_CLOEXEC);
    // Swap the link atomically: the host never sees a half-made link.
    const std::string temporary = m_linkPath + ".new";
    ::unlink(temporary.c_str());
    if (::symlink(name.data(), temporary.c_str()) != 0 || ::rename(temporary.c_str(), m_linkPath.c_str()) != 0) {
        m_error = "symlink " + m_linkPath + ": " + std::strerror(errno);
        ::close(master);
        ::close(slave);
        return;
    }
    m_master = master;
    m_slave = slave;
    m_slaveName = name.data();
    m_bursting = false;
    m_maskBytesPending = 0;
}

void FakeZstar3Stick::doUnplug()
{
    if (m_master < 0)
        return;
    ::unlink(m_linkPath.c_str());
    ::close(m_master);
    ::close(m_slave);
    m_master = -1;
    m_slave = -1;
    m_bursting = false;   // the stick loses power: burst mode is off when it comes back
    m_maskBytesPending = 0;
    for (const PendingFrame& p : m_pending)
        m_lost += p.samples.size();
    m_pending.clear();
    m_outOffset += m_out.size();
    m_out.clear();
}

void FakeZstar3Stick::readFromHost()
{
    std::array<char, 256> buffer{};
    for (;;) {
        const ssize_t n = ::read(m_master, buffer.data(), buffer.size());
        if (n <= 0)
            return;
        for (ssize_t i = 0; i < n; ++i) {
            const char c = buffer[static_cast<std::size_t>(i)];
            m_fromHost.push_back(c);
            if (!m_stalled)
                handleCommandByte(c);
        }
    }
}

void FakeZstar3Stick::reply(std::string_view bytes)
{
    m_out.append(bytes);
}

void FakeZstar3Stick::handleCommandByte(char c)
{
    if (m_maskBytesPending > 0) {
        // The mask bytes are binary: whatever they hold, they are not commands.
        if (--m_maskBytesPending == 0) {
            const std::array<char, 3> ack = {io::zstar3::kReplyBurstOn, static_cast<char>(m_settings.boardMask >> 8),
                                             static_cast<char>(m_settings.boardMask & 0xFF)};
            reply(std::string_view(ack.data(), m_settings.burstAckHasMask ? ack.size() : 1));
            m_bursting = true;
            ++m_burstStarts;
            if (!m_clockStarted) {
                m_clockStarted = true;
                m_clockStartNs = steadyNs();
            }
        }
        return;
    }
    switch (c) {
    case 'x':
        if (m_bursting)
            ++m_burstStops;
        m_bursting = false;
        reply("X");
        break;
    case 'r':
        m_width = io::Zstar3SampleWidth::Bits16;
        reply("z");
        break;
    case 'R':
        m_width = io::Zstar3SampleWidth::Bits8;
        reply("N");
        break;
    case 'X':
        m_maskBytesPending = 2;
        break;
    case io::zstar3::kBootLoaderByte:
        m_sawBootLoader = true;
        break;
    default:
        break;
    }
}

void FakeZstar3Stick::produceDueFrames(std::int64_t nowNs)
{
    if (!m_clockStarted)
        return;
    const bool fast = m_settings.speedFactor <= 0.0;
    // Bounded per turn; after a long unplug the backlog of lost frames goes in a few turns.
    for (int turn = 0; turn < 4096; ++turn) {
        if (std::all_of(m_boards.begin(), m_boards.end(), [](const Board& b) { return b.ended; }))
            return;
        if (fast ? m_out.size() >= kFastModeLowWater : nextFrameDueNs() > nowNs)
            return;
        const bool keep = m_master >= 0 && m_bursting && !m_stalled && m_out.size() < kMaxUnwrittenBytes;
        for (Board& board : m_boards)
            produceFrame(board, keep, nowNs);
        ++m_framesProduced;
        if (fast && !keep)
            return;   // as fast as possible means as fast as the host reads
    }
}

void FakeZstar3Stick::produceFrame(Board& board, bool keep, std::int64_t nowNs)
{
    if (board.ended)
        return;
    std::array<dsp::Vec3, kSamplesPerFrame> accelG;
    std::vector<dsp::Sample> drawn;
    drawn.reserve(kSamplesPerFrame);
    dsp::Sample s;
    while (drawn.size() < kSamplesPerFrame && board.simulator->next(s))
        drawn.push_back(s);
    if (drawn.size() < kSamplesPerFrame)
        board.ended = true;
    if (drawn.empty())
        return;
    if (!keep) {
        if (board.index == m_boards.front().index)
            m_lost += drawn.size();
        return;
    }
    for (std::size_t k = 0; k < drawn.size(); ++k)
        accelG[k] = drawn[k].accelG;
    const double lastS = drawn.back().tS;
    const auto ticks = static_cast<std::uint32_t>(
        (static_cast<std::uint64_t>(m_settings.firstTicks) + static_cast<std::uint64_t>(std::llround(lastS / m_settings.format.tickS)))
        % io::kZstar3TickModulus);
    const io::Zstar3Frame frame = io::makeZstar3Frame(ticks, board.index,
                                                      std::span<const dsp::Vec3>(accelG.data(), drawn.size()),
                                                      drawn.back().button, m_width, m_settings.format);
    const QByteArray text = io::encodeZstar3Frame(frame);

    if (m_settings.garbageFraction > 0.0 && m_settings.garbageFraction < 1.0) {
        const double expected = static_cast<double>(text.size()) * m_settings.garbageFraction / (1.0 - m_settings.garbageFraction);
        const double u = static_cast<double>(nextRandom(m_garbageState) >> 11) * 0x1.0p-53;
        const auto garbage = static_cast<std::size_t>(std::floor(expected * 2.0 * u + 0.5));
        for (std::size_t i = 0; i < garbage; ++i)
            m_out.push_back(kGarbageAlphabet[nextRandom(m_garbageState) % kGarbageAlphabet.size()]);
        m_garbage += garbage;
    }
    m_out.append(text.constData(), static_cast<std::size_t>(text.size()));

    PendingFrame pending;
    pending.endOffset = m_outOffset + m_out.size();
    pending.frame.board = board.index;
    pending.frame.lastSampleS = lastS;
    pending.frame.writtenNs = nowNs;
    if (board.index == m_boards.front().index) {
        for (dsp::Sample& d : drawn)
            d.button = drawn.back().button;   // the frame carries one button state for its samples
        pending.samples = std::move(drawn);
    }
    m_pending.push_back(std::move(pending));
}

void FakeZstar3Stick::writePending(std::int64_t nowNs)
{
    if (m_master < 0 || m_out.empty() || m_stalled)
        return;
    const ssize_t n = ::write(m_master, m_out.data(), m_out.size());
    if (n <= 0)
        return;   // EAGAIN: the host is not reading; poll waits for POLLOUT
    m_outOffset += static_cast<std::uint64_t>(n);
    m_out.erase(0, static_cast<std::size_t>(n));
    const std::int64_t writtenNs = steadyNs();
    static_cast<void>(nowNs);
    while (!m_pending.empty() && m_pending.front().endOffset <= m_outOffset) {
        PendingFrame& p = m_pending.front();
        p.frame.writtenNs = writtenNs;
        m_sent.insert(m_sent.end(), p.samples.begin(), p.samples.end());
        m_sentFrames.push_back(p.frame);
        if (m_hook)
            m_hook(p.frame);
        m_pending.pop_front();
    }
}

} // namespace accelnav::testing
