#pragma once

// The sensor's sampling clock behind a 6-axis session's time stamps (docs/pipeline.md §14.1).
// A strapdown integrates every reading over its step, so a stamp's error is an error of the
// step. A sensor's own stamps (x-io's files, a device's t_ms, the simulators) are its instants,
// with the odd row lost or written twice: they are kept as they are. A host's stamps, taken as
// the bytes arrive, jitter by a large part of a period or come in bursts (a 16 ms USB poll
// gives three 200 Hz readings one stamp) while the sensor sampled evenly: there each row is
// placed one period after the one before, the period learnt from the stamps (a least-squares
// line at first, then an α–β tracker), and the clock follows the stamps only slowly.
//
// Which stamps a session has is learnt from its first steps: a sensor's are whole periods
// within a tenth of one. A row with readings of its own under the stamp before it says at
// once that the stamps are a host's. A row that repeats the one before it, stamp and readings,
// is the logger's double and not a reading, unless the stamps come in bursts: there it is a
// still sensor's next reading.

#include "dsp/types.h"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace accelnav::dsp::inertial {

class SampleClock final {
public:
    /// Defaults in docs/pipeline.md §14.1.
    struct Settings {
        std::size_t learningSteps = 64;      ///< steps the stamps are judged on
        double wholePeriodTolerance = 0.1;   ///< a sensor's step is a whole number of periods within this share of one …
        double wholePeriodShare = 0.9;       ///< … at this share of the steps
        std::size_t clockLearningRows = 256; ///< a host's stamps: rows the clock fits a line to (at least until two stamps differ), then …
        double followGain = 0.002;           ///< … how much of a stamp's lead it takes …
        double periodGain = 1e-6;            ///< … and its period (a crystal's rate hardly changes)
        double gapScatters = 3.0;            ///< a row later than this many scatters of the stamps …
        double minGapPeriods = 0.5;          ///< … and than this share of a period is a gap
    };

    SampleClock();
    explicit SampleClock(const Settings& settings);

    /// The time `sample` was taken at on the sensor's clock; nullopt for a repeated row. The
    /// stamps never go back (the readers refuse a file or line whose time does).
    [[nodiscard]] std::optional<double> place(const Sample& sample);

    /// Whether the stamps are a host's (the rows are placed on the clock), so far.
    [[nodiscard]] bool hostStamps() const { return m_mode == Mode::Clock; }
    /// The period, s: the smallest step while the stamps are judged, then their steps' period
    /// (periodOfStepsS) or the clock's (0 before the second row).
    [[nodiscard]] double periodS() const { return m_periodS; }
    /// How far a host's stamps scatter about the clock, s (RMS).
    [[nodiscard]] double scatterS() const;
    /// Rows that repeated the one before them.
    [[nodiscard]] std::size_t repeats() const { return m_repeats; }

private:
    enum class Mode { Learning, SensorStamps, Clock };

    /// Running sums of a least-squares line y = intercept + slope·x.
    struct LineFit {
        struct Line {
            double intercept = 0.0;
            double slope = 0.0;
            double residualVariance = 0.0;
        };
        std::size_t n = 0;
        double sumX = 0.0, sumY = 0.0, sumXX = 0.0, sumXY = 0.0, sumYY = 0.0;
        void add(double x, double y);
        [[nodiscard]] std::optional<Line> fit() const;
    };

    [[nodiscard]] bool repeatsPrevious(const Sample& sample) const;
    void judgeStamps();
    void startClock();
    [[nodiscard]] double onClock(double stampS);
    /// The periods a row stands for that comes lateS after the time one period would give it.
    [[nodiscard]] double periodsSince(double lateS, double periodS, double scatterS) const;
    /// The same while the clock still fits its line.
    [[nodiscard]] double periodsInLine(double sinceStartS) const;

    Settings m_settings;
    Mode m_mode = Mode::Learning;
    Sample m_previous;
    bool m_havePrevious = false;
    bool m_bursts = false;               ///< a row with readings of its own has come under the stamp before
    std::vector<double> m_learningStepsS;
    double m_placedS = 0.0;              ///< the time of the last row placed
    double m_periodS = 0.0;
    double m_scatterSquaredS2 = 0.0;
    double m_clockStartS = 0.0;          ///< the stamp of the clock's first row
    double m_clockPeriods = 0.0;         ///< the periods the clock's rows span (rows lost between included)
    double m_lastStampSinceStartS = 0.0;
    double m_learntPeriodS = 0.0;        ///< the median step of the first steps
    double m_linePeriodS = 0.0;          ///< the line's, which the tracker stays within a factor 2 of
    bool m_scatterKnown = false;         ///< whether m_scatterSquaredS2 is the stamps' yet
    LineFit m_line;                      ///< one point per row the clock has placed
    std::size_t m_repeats = 0;
};

/// What a whole recording does with the rows that repeat the one before.
enum class RepeatedRows {
    Drop,          ///< they are not readings
    KeepInPlace,   ///< at their original's time, so that index ranges into the recording hold
};

/// A whole recording on its sample clock, every row at its placed time (the pivot and
/// gyro-alignment fits, which see the recording at once).
[[nodiscard]] std::vector<Sample> onSampleClock(std::span<const Sample> samples, RepeatedRows repeated,
                                                const SampleClock::Settings& settings = {});

} // namespace accelnav::dsp::inertial
