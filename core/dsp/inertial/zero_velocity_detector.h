#pragma once

// The zero-velocity detector of a foot-mounted IMU, and the one that finds a pointer's first
// rest to level on (docs/pipeline.md §14.4): the stance hypothesis test of Skog, Händel, Nilsson and Rantakokko, "Zero-velocity detection —
// an algorithm evaluation", IEEE TBME 57(11), 2010 (SHOE, eq. 12):
//
//   T_k = 1/W Σ_{j∈window} ( |f_j − g·f̄/|f̄||² / σ_a² + |ω_j|² / σ_ω² ),   still when T_k < γ,
//
// over a window of W readings centred on k, then still runs shorter than minStillS are taken
// as motion (a foot passes through zero velocity without resting).
//
// γ is a walking foot's. A runner's foot never gets that still in its stance, so when γ has
// found no rest for adaptiveWindowS (after a first one) γ follows the gait (docs/pipeline.md
// §14.4): it is raised to adaptiveFactor times the quietest statistic of that window, but never
// above 1/adaptiveContrast of the window's median (a stance is a deep valley in a stride; a
// slow continuous motion has none) nor above maxThreshold. A rest that holds the gait's γ back
// is still under γ for a whole window, W readings in a row: a runner's stance dips under it for
// fewer.

#include "dsp/inertial/strapdown.h"

#include <array>
#include <cstdint>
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
        double adaptiveWindowS = 1.5;     ///< a stride or more, at a walk or a run
        double adaptiveFactor = 10.0;     ///< the stance's band above its quietest reading (0: γ fixed)
        double adaptiveContrast = 10.0;   ///< how far below the window's median a stance lies
        double maxThreshold = 1.0e6;      ///< about 10 m/s² or 100 deg/s alone
        double gravityMs2 = kStandardGravityMs2;
    };

    /// One reading's verdict, windowSamples/2 readings after it came in.
    struct Verdict {
        ImuReading reading;
        double statistic = 0.0;
        double threshold = 0.0;   ///< the γ it was judged against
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
    /// The statistics of the last adaptiveWindowS: their minimum (a monotone queue) and their
    /// median (a histogram of log10 T in eighths of a decade: the contrast test needs no more).
    class RecentStatistics {
    public:
        void add(double tS, double statistic, double windowS);
        void clear();
        [[nodiscard]] double minimum() const { return m_minima.front().statistic; }
        [[nodiscard]] double median() const;

    private:
        static constexpr int kBinsPerDecade = 8;
        static constexpr int kBins = 12 * kBinsPerDecade;   ///< 10⁰ … 10¹²
        [[nodiscard]] static int binOf(double statistic);
        struct Entry {
            std::uint64_t index = 0;
            double tS = 0.0;
            double statistic = 0.0;
        };
        std::deque<Entry> m_window;   ///< oldest first
        std::deque<Entry> m_minima;   ///< increasing T: the window's minimum first
        std::array<int, kBins> m_counts{};
        std::uint64_t m_added = 0;
    };

    [[nodiscard]] Verdict judge(std::size_t centre, std::size_t begin, std::size_t end) const;
    /// γ for this verdict: the fixed one, or the gait's when the fixed one has found no rest a
    /// window long for adaptiveWindowS (above).
    Verdict withGaitThreshold(Verdict verdict);

    Settings m_settings;
    std::deque<ImuReading> m_window;
    RecentStatistics m_recent;
    bool m_judging = true;
    std::optional<double> m_lastRestS;   ///< the last reading of a rest under the fixed γ (a window long)
    int m_stillInARow = 0;               ///< readings still under the fixed γ up to this one
    std::size_t m_judged = 0;   ///< readings of m_window already given a verdict (at its front)
};

} // namespace accelnav::dsp::inertial
