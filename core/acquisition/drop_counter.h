#pragma once

// Samples missing from a time line, for the sources whose decoder does not count them (the
// line protocol, file replay): a step above 1.5 sample periods on a board stands for
// round(step · rate) − 1 lost samples, as the ZSTAR3 decoder counts its frames.

#include "dsp/types.h"

#include <array>
#include <cstdint>

namespace accelnav::acquisition {

/// Counts the samples missing before each sample, per board.
class DropCounter final {
public:
    explicit DropCounter(double sampleRateHz = 120.0);

    /// Forgets the last times (a new time line after a reconnect).
    void reset();
    /// Samples missing before `sample` on its board.
    [[nodiscard]] std::uint64_t update(const dsp::Sample& sample);

private:
    double m_sampleRateHz;
    std::array<double, 16> m_lastTimeS{};
    std::array<bool, 16> m_seen{};
};

} // namespace accelnav::acquisition
