#pragma once

// The acquisition path's one clock (docs/architecture.md §3, step 1: the source stamps
// at capture): every batch is stamped with a steady-clock time point at capture, and the
// worker's watchdog, rate window and block pacing measure std::chrono durations against
// it. Nothing here counts integer nanoseconds by hand.

#include <chrono>

namespace accelnav::acquisition {

using SteadyClock = std::chrono::steady_clock;
/// A capture or wake-up time on the steady clock.
using SteadyTime = SteadyClock::time_point;
/// A duration in seconds as a double, for ages and rates.
using SecondsF = std::chrono::duration<double>;

/// The duration as seconds (for ages shown to people and rates in Hz).
[[nodiscard]] constexpr double secondsOf(SteadyClock::duration d)
{
    return std::chrono::duration_cast<SecondsF>(d).count();
}

} // namespace accelnav::acquisition
