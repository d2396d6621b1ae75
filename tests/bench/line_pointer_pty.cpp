#include "line_pointer_pty.h"

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>

namespace accelnav::testing {

namespace {

using SteadyClock = std::chrono::steady_clock;

void appendFixed(std::string& out, double value, int decimals)
{
    std::array<char, 48> text{};
    const std::to_chars_result r = std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::fixed, decimals);
    out.append(text.data(), r.ptr);
}

} // namespace

LinePointerPty::LinePointerPty(std::string linkPath, const Settings& settings)
    : m_linkPath(std::move(linkPath))
    , m_settings(settings)
{
}

LinePointerPty::~LinePointerPty()
{
    stopStreaming();
    if (m_master >= 0)
        ::close(m_master);
    if (m_slave >= 0)
        ::close(m_slave);
    ::unlink(m_linkPath.c_str());
}

bool LinePointerPty::open()
{
    std::array<char, 128> name{};
    if (::openpty(&m_master, &m_slave, name.data(), nullptr, nullptr) != 0) {
        m_error = std::string("openpty: ") + std::strerror(errno);
        return false;
    }
    // Raw, so that the line discipline neither echoes nor rewrites the text.
    termios raw{};
    ::tcgetattr(m_slave, &raw);
    ::cfmakeraw(&raw);
    ::tcsetattr(m_slave, TCSANOW, &raw);
    ::unlink(m_linkPath.c_str());
    if (::symlink(name.data(), m_linkPath.c_str()) != 0) {
        m_error = m_linkPath + ": symlink: " + std::strerror(errno);
        return false;
    }
    return true;
}

void LinePointerPty::startStreaming()
{
    if (m_running.exchange(true))
        return;
    m_thread = std::thread([this] { run(); });
}

void LinePointerPty::stopStreaming()
{
    m_running = false;
    if (m_thread.joinable())
        m_thread.join();
}

bool LinePointerPty::writeAll(const std::string& text)
{
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(m_master, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

void LinePointerPty::formatLine(const dsp::Sample& s, std::string& out) const
{
    // docs/protocols.md §7: t_ms,ax,ay,az,gx,gy,gz,button
    appendFixed(out, s.tS * 1000.0, 3);
    for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        appendFixed(out, s.accelG[axis], m_settings.accelDecimals);
    }
    for (int axis = 0; axis < 3; ++axis) {
        out += ',';
        appendFixed(out, s.gyroDps[axis], m_settings.gyroDecimals);
    }
    out += s.button ? ",1\n" : ",0\n";
}

void LinePointerPty::run()
{
    dsp::ImuPointerSimulator simulator(m_settings.pointer);
    const double rateHz = m_settings.pointer.base.sampleRateHz;
    const SteadyClock::time_point start = SteadyClock::now();
    std::string lines = "\n";
    std::uint64_t next = 0;
    dsp::Sample sample;
    while (m_running.load()) {
        const SteadyClock::time_point now = SteadyClock::now();
        const double elapsedS = std::chrono::duration<double>(now - start).count();
        std::uint64_t batch = 0;
        // Every sample due by now, in one write (the boards of a real pointer keep sampling too).
        while (static_cast<double>(next) / rateHz <= elapsedS && simulator.next(sample)) {
            formatLine(sample, lines);
            ++next;
            ++batch;
        }
        if (batch > 0) {
            const auto dueNs = static_cast<std::int64_t>(static_cast<double>(next - batch) / rateHz * 1e9);
            const std::int64_t latenessNs = std::chrono::duration_cast<std::chrono::nanoseconds>(now - start).count() - dueNs;
            if (latenessNs > m_worstLatenessNs.load())
                m_worstLatenessNs = latenessNs;
        }
        if (!lines.empty()) {
            if (!writeAll(lines))
                return;
            m_written += batch;
            lines.clear();
        }
        std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
}

} // namespace accelnav::testing
