#include "dsp/fir_filter.h"

#include <cmath>
#include <numbers>

namespace accelnav::dsp {

namespace {

double windowValue(FirWindow window, int n, int order)
{
    const double x = 2.0 * std::numbers::pi * n / order;
    switch (window) {
    case FirWindow::Hamming: return 0.54 - 0.46 * std::cos(x);
    case FirWindow::Hann: return 0.5 - 0.5 * std::cos(x);
    case FirWindow::Blackman: return 0.42 - 0.5 * std::cos(x) + 0.08 * std::cos(2.0 * x);
    case FirWindow::Rectangular: return 1.0;
    }
    return 1.0;
}

} // namespace

FirFilter::FirFilter()
    : FirFilter(Settings{})
{
}

FirFilter::FirFilter(const Settings& settings)
    : m_settings(fitToRate(settings))
    , m_taps(design(m_settings))
    , m_history(m_taps.size(), Vec3::Zero())
{
}

FirFilter::Settings FirFilter::fitToRate(Settings settings)
{
    if (settings.sampleRateHz > 0.0 && !(settings.cutoffHz < settings.sampleRateHz / 2.0))
        settings.cutoffHz = 0.4 * settings.sampleRateHz;
    return settings;
}

std::optional<Finding> FirFilter::check(const Settings& settings)
{
    if (settings.order < 2 || settings.order % 2 != 0)
        return Finding{FindingCode::FirDesignRefused,
                       "FIR order must be even and at least 2 (" + std::to_string(settings.order) + " given)", {}};
    if (!(settings.cutoffHz > 0.0) || !(settings.cutoffHz < settings.sampleRateHz / 2.0))
        return Finding{FindingCode::FirDesignRefused,
                       "FIR cut-off must lie between 0 and the Nyquist frequency (" + fixedText(settings.cutoffHz, 2)
                           + " Hz at " + fixedText(settings.sampleRateHz, 2) + " Hz given)",
                       {}};
    return std::nullopt;
}

std::vector<double> FirFilter::design(const Settings& settings)
{
    if (check(settings))
        return {1.0};

    const int order = settings.order;
    const double fc = settings.cutoffHz / settings.sampleRateHz;  // cycles per sample
    std::vector<double> taps(static_cast<std::size_t>(order + 1));
    double sum = 0.0;
    for (int n = 0; n <= order; ++n) {
        const double m = n - order / 2.0;
        const double sinc = m == 0.0 ? 2.0 * fc : std::sin(2.0 * std::numbers::pi * fc * m) / (std::numbers::pi * m);
        taps[static_cast<std::size_t>(n)] = sinc * windowValue(settings.window, n, order);
        sum += taps[static_cast<std::size_t>(n)];
    }
    for (double& t : taps)
        t /= sum;   // unit DC gain: a still sensor keeps reading exactly 1 g
    return taps;
}

double FirFilter::magnitudeAt(double frequencyHz) const
{
    const double w = 2.0 * std::numbers::pi * frequencyHz / m_settings.sampleRateHz;
    double re = 0.0;
    double im = 0.0;
    for (std::size_t n = 0; n < m_taps.size(); ++n) {
        re += m_taps[n] * std::cos(w * static_cast<double>(n));
        im -= m_taps[n] * std::sin(w * static_cast<double>(n));
    }
    return std::hypot(re, im);
}

void FirFilter::reset()
{
    std::fill(m_history.begin(), m_history.end(), Vec3::Zero());
    m_head = 0;
    m_primed = false;
}

Vec3 FirFilter::update(const Vec3& x)
{
    if (!m_primed) {
        std::fill(m_history.begin(), m_history.end(), x);
        m_primed = true;
    }
    m_history[m_head] = x;
    // m_history[m_head] is the newest input, older ones follow backwards in the ring.
    Vec3 y = Vec3::Zero();
    std::size_t idx = m_head;
    for (double tap : m_taps) {
        y += tap * m_history[idx];
        idx = idx == 0 ? m_history.size() - 1 : idx - 1;
    }
    m_head = (m_head + 1) % m_history.size();
    return y;
}

void FirFilter::filterZeroDelay(const std::vector<Vec3>& in, std::vector<Vec3>& out) const
{
    out.resize(in.size());
    if (in.empty())
        return;
    const auto half = static_cast<std::ptrdiff_t>(m_taps.size() / 2);
    const auto n = static_cast<std::ptrdiff_t>(in.size());
    // Symmetric taps: y[k] = Σ h[j]·x[k + half − j], the delay-compensated output.
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        Vec3 y = Vec3::Zero();
        for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t>(m_taps.size()); ++j) {
            std::ptrdiff_t src = k + half - j;
            src = src < 0 ? 0 : (src >= n ? n - 1 : src);
            y += m_taps[static_cast<std::size_t>(j)] * in[static_cast<std::size_t>(src)];
        }
        out[static_cast<std::size_t>(k)] = y;
    }
}

FirFilter::Diagnostics FirFilter::diagnostics() const
{
    Diagnostics d;
    d.groupDelaySamples = static_cast<int>(m_taps.size() / 2);   // 0 for the pass-through of a refused design
    d.groupDelayS = d.groupDelaySamples / m_settings.sampleRateHz;
    d.cutoffHz = m_settings.cutoffHz;
    return d;
}

} // namespace accelnav::dsp
