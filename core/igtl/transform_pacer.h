#pragma once

// When to send the tip's TRANSFORM: at a configured rate, but as soon as new data allows. A
// token bucket: credit accrues at the rate up to two messages; a pose update goes out at once
// when there is a whole message of credit and otherwise when there is; when updates stop for a
// period and a quarter (a frame a little late is not a stop), the latest pose is repeated once
// a period, from surplus credit only. So the long-run rate stays within 5 % of the configured
// one (a stroke's end adds one message, sent at once), a client sees that rate whether data
// flows or stalls, and a frame stream at the rate (a ZSTAR3 at 30 frames per
// second for a 30 Hz server) goes out frame by frame as it arrives, jitter and all, instead of
// waiting for a fixed tick whose phase drifts against the frames.

#include "acquisition/steady_time.h"

#include <chrono>

namespace accelnav::openigtlink {

/// The scheduling alone, on times the caller gives, so it can be tested step by step.
class TransformPacer final {
public:
    using Time = acquisition::SteadyTime;

    explicit TransformPacer(double rateHz = 30.0);

    /// A new pose is ready at `now`; true: send it now.
    [[nodiscard]] bool poseUpdated(Time now);
    /// A message went out outside the schedule (a stroke's end): extra, it takes no credit, and a
    /// waiting pose is superseded by it.
    void sentOutOfBand(Time now);
    /// When wake() has something to do: a waiting pose's credit, or the repeat of a quiet period.
    [[nodiscard]] Time nextWake() const;
    /// Time has come (at or after nextWake()); true: send the latest pose now.
    [[nodiscard]] bool wake(Time now);
    /// Forgets everything: full credit, nothing waiting, the quiet period counts from `now`.
    void reset(Time now);

    [[nodiscard]] std::chrono::nanoseconds period() const { return m_period; }

private:
    static constexpr double kCapacity = 2.0;   ///< messages of credit at most
    static constexpr double kStallPeriods = 1.25;   ///< no update this long: the data has stopped
    /// Credit accrues this much faster than the rate: frames that come exactly at the rate would
    /// otherwise never pay back a late frame's repeat, and each would wait for credit for good.
    static constexpr double kRefillMargin = 1.05;

    void refill(Time now);
    [[nodiscard]] Time stallAt() const;
    void spend(Time now);

    std::chrono::nanoseconds m_period;
    double m_credit = kCapacity;
    Time m_creditAt;
    Time m_lastSend;
    Time m_lastUpdate;
    bool m_pending = false;
};

} // namespace accelnav::openigtlink
