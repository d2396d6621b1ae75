#pragma once

// Stroke segmentation (seed §3.5, §5.5; docs/pipeline.md §5). The streaming segmenter cuts a
// continuous recording into stroke windows (rest, stroke, rest) so that memory stays
// bounded however long a session is; `refineMotionBounds` then finds the motion
// inside a window from the data.

#include "dsp/enum_names.h"
#include "dsp/types.h"

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace accelnav::dsp {

enum class SegmentationMode {
    Button,   ///< t1/t2 are the button edges (seed §3.5)
    Refined,  ///< button window corrected from the data
    Auto,     ///< no button: motion found from the data alone
};

/// The segmentations' names (docs/cli.md's --segmentation), in the order they are offered.
inline constexpr EnumNames<SegmentationMode, 3> kSegmentationNames = {{
    {SegmentationMode::Button, "button"},
    {SegmentationMode::Refined, "refined"},
    {SegmentationMode::Auto, "auto"},
}};
constexpr const auto& enumNames(SegmentationMode) { return kSegmentationNames; }

[[nodiscard]] inline const char* toString(SegmentationMode mode) { return enumName(mode); }
[[nodiscard]] inline bool parseSegmentationMode(const std::string& text, SegmentationMode& out)
{
    return parseEnum(text, out);
}

/// One stroke and the rest around it, in calibrated g.
struct StrokeWindow {
    std::vector<Sample> samples;
    std::size_t pressIndex = 0;     ///< first sample of the nominal stroke (button down)
    std::size_t releaseIndex = 0;   ///< first sample after it (button up)
    double sampleRateHz = 120.0;
    std::size_t droppedSamples = 0; ///< gaps in time larger than 1.5 periods, in samples
    bool endOfData = false;         ///< the recording ended before the rest after was complete
    double resolutionG = 0.0;       ///< smallest step of the calibrated readings (0: unknown, take the settings')
    bool startsAtPreviousRelease = false;   ///< the first sample is the release of the stroke before
    bool endsAtNextPress = false;           ///< the window was closed by the press of the next stroke
};

/// Cuts a stream of calibrated samples into StrokeWindow values. Allocation is
/// bounded by the longest stroke plus the two rest windows.
class StrokeSegmenter {
public:
    struct Settings {
        SegmentationMode mode = SegmentationMode::Refined;
        double sampleRateHz = 120.0;
        double restBeforeS = 1.5;     ///< history kept before the press
        double restAfterS = 1.0;      ///< wait after the release before the window closes
        double minStrokeS = 0.05;     ///< shorter button presses are ignored as bounces
        double maxStrokeS = 20.0;     ///< a press held longer is dropped and counted (Diagnostics::strokesTooLong)
        double bounceGapS = 0.1;      ///< a short press this close to another contact is a bounce; farther, a press too short (button modes)
        // Auto mode only:
        double autoThresholdSigma = 4.0;  ///< motion when the deviation exceeds this many rest σ
        double autoMinThresholdG = 0.0156;///< floor of that threshold: one count of a 64 counts/g sensor
        double autoSmoothingS = 0.1;  ///< moving average the detection works on
        double autoHoldS = 0.3;       ///< still this long ends a motion
        double autoLearnS = 0.5;      ///< rest needed before the first motion can be found
    };

    struct Diagnostics {
        std::size_t windowsEmitted = 0;
        std::size_t strokesTooShort = 0;   ///< presses shorter than minStrokeS, bounces included
        std::size_t strokesTooLong = 0;
        /// Presses shorter than minStrokeS with no other contact within bounceGapS: a
        /// stroke the hand meant but the pipeline cannot measure (finding press-too-short).
        std::size_t pressesTooShort = 0;
        std::vector<double> pressTooShortS;   ///< their press times, s (the first kMaxPressTimes)
    };
    static constexpr std::size_t kMaxPressTimes = 100;

    StrokeSegmenter();
    explicit StrokeSegmenter(const Settings& settings);

    void reset();
    /// Feed one sample; returns true when a window is complete (see takeWindow).
    bool update(const Sample& sample);
    /// End of data: closes a stroke in progress with whatever rest follows it.
    bool finish();
    [[nodiscard]] StrokeWindow takeWindow();

    /// True while a stroke is in progress (button held, or motion in auto mode).
    [[nodiscard]] bool inStroke() const { return m_inStroke; }
    /// True after a release while the rest after the stroke is still being collected.
    [[nodiscard]] bool awaitingRestAfter() const { return m_waitingAfter; }
    /// The samples of the stroke in progress, for a provisional estimate.
    [[nodiscard]] StrokeWindow currentWindow() const;

    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diagnostics; }

private:
    /// Whether this sample belongs to a stroke: the button, or motion in auto mode.
    [[nodiscard]] bool strokeHeld(const Sample& sample);
    /// Closes the window [0, windowEnd) of the buffer; returns how many samples it
    /// dropped from the front of the buffer.
    std::size_t emitWindow(bool endOfData, std::size_t windowEnd);
    /// Follows the button's edges to tell a press too short from a bounce (button modes).
    void watchShortPresses(const Sample& sample);
    void reportShortPress();

    Settings m_settings;
    Diagnostics m_diagnostics;
    std::deque<Sample> m_buffer;       ///< rest before + stroke + rest after
    std::size_t m_pressIndex = 0;
    std::size_t m_releaseIndex = 0;
    std::size_t m_maxBefore = 0;
    std::size_t m_maxAfter = 0;
    bool m_inStroke = false;
    bool m_waitingAfter = false;
    std::optional<std::size_t> m_pendingPress;   ///< a press during the rest after, not yet minStrokeS long
    std::optional<StrokeWindow> m_ready;
    // Auto-mode state: running estimate of the still gravity vector and its noise.
    Vec3 m_restMeanG = Vec3::Zero();
    Vec3 m_restVarG2 = Vec3::Zero();
    std::size_t m_restCount = 0;
    std::size_t m_stillRun = 0;
    Vec3 m_plateauG = Vec3::Zero();    ///< level of the current still run during a motion
    std::deque<Vec3> m_recent;         ///< the last autoSmoothingS of readings
    bool m_startsAtRelease = false;    ///< the buffer begins at the last stroke's release
    // Short-press watch (button modes): the button's last edges and a press waiting to be judged.
    bool m_buttonDown = false;
    double m_riseS = 0.0;
    std::size_t m_downSamples = 0;
    std::optional<double> m_lastFallS;
    std::optional<double> m_shortPressS;    ///< a short isolated press, reported once bounceGapS passes without contact
    double m_shortPressEndS = 0.0;
};

/// Settings of the data-driven search for the true motion around the button window.
struct RefineSettings {
    double searchBeforeS = 0.6;       ///< how far before the press the motion may start
    double searchAfterS = 0.3;        ///< how far after the release it may end
    double thresholdSigma = 3.0;      ///< departure from still gravity, in rest noise (median) of the detection signal
    double minThresholdG = 0.015625;  ///< floor of the threshold: one count of a 64 counts/g sensor (presets set it from countsPerG)
    double smoothingS = 0.1;          ///< width of the moving average of the detection signal
    double edgeFraction = 0.9;        ///< the edges are where the signal falls below this × threshold
    double paddingS = 0.05;           ///< margin kept on both sides of the found motion
    double minRestS = 0.15;           ///< shortest usable rest window
    double restUseS = 0.4;            ///< length of rest next to the motion used for gravity and tilt
    double minMotionG = 0.0;          ///< a floor of the threshold whatever the resolution: slower than this is not a hand's stroke
    double faintSmoothingS = 0.0;     ///< a second, longer average for a stroke not found on the first (0: none)
    double faintFloorShare = 0.5;     ///< its floor, as a share of minThresholdG
    double minButtonShare = 0.0;      ///< a motion found shorter than this share of the button window is doubtful
    double fallbackLeadS = 0.0;       ///< not refined: the button window widened by this before the press…
    double fallbackLagS = 0.0;        ///< …and this after the release
};

/// Result of the refinement: the three ranges of a window.
struct MotionBounds {
    IndexRange restBefore;
    IndexRange motion;          ///< [t1, t2), padding included
    IndexRange restAfter;
    IndexRange stillTail;       ///< the padding at the end of motion, where the pointer is still
    IndexRange found;           ///< the motion as detected, before padding (the motion range when not refined)
    double thresholdG = 0.0;
    double restNoiseG = 0.0;
    bool refined = false;       ///< false: fell back to the button edges
};

/// Finds where the acceleration leaves and returns to the still gravity vector near
/// the button edges, with a threshold from the noise of the rest (docs/pipeline.md §5).
[[nodiscard]] MotionBounds refineMotionBounds(const std::vector<Vec3>& accelFilteredG,
                                              std::size_t pressIndex, std::size_t releaseIndex,
                                              double sampleRateHz, const RefineSettings& settings);

/// The button window widened by RefineSettings::fallbackLeadS / fallbackLagS: where a
/// motion that could not be found must lie.
[[nodiscard]] MotionBounds widenedButtonBounds(std::size_t windowSize, std::size_t pressIndex,
                                               std::size_t releaseIndex, double sampleRateHz,
                                               const RefineSettings& settings);

/// The button edges as bounds, with rests of all the window before and after.
[[nodiscard]] MotionBounds buttonMotionBounds(std::size_t windowSize, std::size_t pressIndex,
                                              std::size_t releaseIndex);

} // namespace accelnav::dsp
