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

#include <cstdint>
#include <optional>

namespace accelnav::openigtlink {

/// The scheduling alone, on a clock the caller gives (ns), so it can be tested step by step.
class TransformPacer final {
public:
    explicit TransformPacer(double rateHz = 30.0);

    /// A new pose is ready at nowNs; true: send it now.
    [[nodiscard]] bool poseUpdated(std::int64_t nowNs);
    /// A message went out outside the schedule (a stroke's end): extra, it takes no credit, and a
    /// waiting pose is superseded by it.
    void sentOutOfBand(std::int64_t nowNs);
    /// When wake() has something to do: a waiting pose's credit, or the repeat of a quiet period.
    [[nodiscard]] std::int64_t nextWakeNs() const;
    /// Time has come (at or after nextWakeNs()); true: send the latest pose now.
    [[nodiscard]] bool wake(std::int64_t nowNs);
    /// Forgets everything: full credit, nothing waiting, the quiet period counts from nowNs.
    void reset(std::int64_t nowNs);

    [[nodiscard]] std::int64_t periodNs() const { return m_periodNs; }

private:
    static constexpr double kCapacity = 2.0;   ///< messages of credit at most
    static constexpr double kStallPeriods = 1.25;   ///< no update this long: the data has stopped
    /// Credit accrues this much faster than the rate: frames that come exactly at the rate would
    /// otherwise never pay back a late frame's repeat, and each would wait for credit for good.
    static constexpr double kRefillMargin = 1.05;

    void refill(std::int64_t nowNs);
    [[nodiscard]] std::int64_t stallAtNs() const;
    void spend(std::int64_t nowNs);

    std::int64_t m_periodNs;
    double m_credit = kCapacity;
    std::int64_t m_creditAtNs = 0;
    std::int64_t m_lastSendNs = 0;
    std::int64_t m_lastUpdateNs = 0;
    bool m_pending = false;
};

} // namespace accelnav::openigtlink
