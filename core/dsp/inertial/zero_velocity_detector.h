#pragma once

// The zero-velocity detector of a foot-mounted IMU, and the one that finds a pointer's first
// rest to level on (docs/pipeline.md §14.4): the stance hypothesis test of Skog, Händel, Nilsson and Rantakokko, "Zero-velocity detection —
// an algorithm evaluation", IEEE TBME 57(11), 2010 (SHOE, eq. 12):
//
//   T_k = 1/W Σ_{j∈window} ( |f_j − g·f̄/|f̄||² / σ_a² + |ω_j|² / σ_ω² ),   still when T_k < γ,
//
// over a window of W readings centred on k, then still runs shorter than minStillS are taken
// as motion (a foot passes through zero velocity without resting).

#include "dsp/inertial/strapdown.h"

#include <deque>
#include <optional>

namespace accelnav::dsp::inertial {

class ZeroVelocityDetector final {
public:
    /// Defaults in docs/pipeline.md §14.4 (σ's of Skog et al.'s evaluation, scaled to the window).
    struct Settings {
        int windowSamples = 5;            ///< W, odd
        double accelSigmaMs2 = 0.01;      ///< σ_a
        double gyroSigmaDps = 0.1;        ///< σ_ω
        double threshold = 3.0e4;         ///< γ
        double gravityMs2 = kStandardGravityMs2;
    };

    /// One reading's verdict, windowSamples/2 readings after it came in.
    struct Verdict {
        ImuReading reading;
        double statistic = 0.0;
        bool still = false;
    };

    ZeroVelocityDetector();
    explicit ZeroVelocityDetector(const Settings& settings);

    void reset();
    /// Feeds one reading; returns the verdict of the reading at the window's centre once it is full.
    [[nodiscard]] std::optional<Verdict> push(const ImuReading& reading);
    /// End of data: the verdicts of the readings still in the window (shorter windows).
    [[nodiscard]] std::vector<Verdict> finish();

    /// Off: verdicts carry their reading only. A pointer's rests come from its button or its
    /// tip's stillness, and SHOE only finds the first rest to level on.
    void setJudging(bool judging) { m_judging = judging; }

    [[nodiscard]] const Settings& settings() const { return m_settings; }

private:
    [[nodiscard]] Verdict judge(std::size_t centre, std::size_t begin, std::size_t end) const;

    Settings m_settings;
    std::deque<ImuReading> m_window;
    bool m_judging = true;
    std::size_t m_judged = 0;   ///< readings of m_window already given a verdict (at its front)
};

} // namespace accelnav::dsp::inertial
