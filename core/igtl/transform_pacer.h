#pragma once

// When to send the tip's TRANSFORM: at a fixed rate, but as soon as new data allows. Time is
// cut into slots of one period (a timer ticks at each slot boundary); each slot carries one
// message: the first pose update in a slot goes out at once, later ones in the same slot wait
// for the next boundary, and a slot without any update ends with the latest pose again, so a
// client sees the configured rate whether the data comes faster, slower or not at all. With
// data at the rate (a 30 Hz ZSTAR3 frame stream at 30 Hz), every frame goes out when it arrives.

namespace accelnav::openigtlink {

/// The slot logic alone (no clock, no timer), so it can be tested step by step.
class TransformPacer final {
public:
    /// A new pose is ready; true: send it now.
    [[nodiscard]] bool poseUpdated();
    /// A message was sent outside the schedule (a stroke's end): it uses the current slot.
    void sentOutOfBand();
    /// The timer reached a slot boundary; true: send the latest pose now.
    [[nodiscard]] bool slotEnded();
    /// Forgets the state (acquisition restarted).
    void reset();

private:
    bool m_slotUsed = false;
    bool m_pending = false;
};

} // namespace accelnav::openigtlink
