#pragma once

// Windowed-sinc FIR low-pass (seed §3.3.2; docs/pipeline.md §4): order 20, 10 Hz at 120 Hz.

#include "dsp/enum_names.h"
#include "dsp/finding.h"
#include "dsp/types.h"

#include <optional>
#include <vector>

namespace accelnav::dsp {

enum class FirWindow { Hamming, Hann, Blackman, Rectangular };

/// Linear-phase low-pass FIR for three axes. Streaming (`update`) delays by
/// groupDelaySamples(); `filterZeroDelay` compensates that delay offline.
class FirFilter {
public:
    struct Settings {
        int order = 20;                 ///< taps − 1; even so the delay is whole samples
        double cutoffHz = 10.0;
        double sampleRateHz = 120.0;
        FirWindow window = FirWindow::Hamming;
    };

    struct Diagnostics {
        int groupDelaySamples = 0;
        double groupDelayS = 0.0;
        double cutoffHz = 0.0;      ///< the cut-off in use (see fitToRate)
    };

    FirFilter();
    explicit FirFilter(const Settings& settings);

    /// The settings with the cut-off lowered to 0.4 × the sample rate when it is not below
    /// the Nyquist frequency: a recording that slow has nothing above it to remove, and
    /// a session's rate comes from its file. The constructor applies it.
    [[nodiscard]] static Settings fitToRate(Settings settings);

    /// Why a design cannot be built (FirDesignRefused), nothing when it can. Callers that
    /// take settings from outside check them first: nothing here throws.
    [[nodiscard]] static std::optional<Finding> check(const Settings& settings);

    /// Taps of the design, normalised to unit DC gain; the single tap 1 (the input passes
    /// unchanged) for a design check() refuses, so an unchecked filter still runs.
    [[nodiscard]] static std::vector<double> design(const Settings& settings);

    /// Magnitude response at a frequency, linear.
    [[nodiscard]] double magnitudeAt(double frequencyHz) const;

    void reset();
    /// One streaming step; the output lags the input by the group delay. The history
    /// starts filled with the first input, so a constant input passes unchanged.
    [[nodiscard]] Vec3 update(const Vec3& x);

    /// Offline: filter a whole block and shift it back by the group delay, holding
    /// the first and last values beyond the ends, so the output lines up with the input.
    void filterZeroDelay(const std::vector<Vec3>& in, std::vector<Vec3>& out) const;

    [[nodiscard]] const std::vector<double>& taps() const { return m_taps; }
    [[nodiscard]] Diagnostics diagnostics() const;

private:
    Settings m_settings;
    std::vector<double> m_taps;
    std::vector<Vec3> m_history;    ///< ring buffer of the last taps().size() inputs
    std::size_t m_head = 0;
    bool m_primed = false;
};

/// The windows' names, as settings and diagnostics spell them.
inline constexpr EnumNames<FirWindow, 4> kFirWindowNames = {{
    {FirWindow::Hamming, "hamming"},
    {FirWindow::Hann, "hann"},
    {FirWindow::Blackman, "blackman"},
    {FirWindow::Rectangular, "rectangular"},
}};
constexpr const auto& enumNames(FirWindow) { return kFirWindowNames; }

[[nodiscard]] inline const char* toString(FirWindow window) { return enumName(window); }

} // namespace accelnav::dsp
