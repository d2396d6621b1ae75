#include "dsp/segmentation.h"

#include "dsp/rest_levels.h"
#include "dsp/statistics.h"

#include <algorithm>
#include <cmath>

namespace accelnav::dsp {

namespace {

std::size_t samplesFor(double seconds, double rateHz)
{
    // Saturates, so an absurd rate cannot make the conversion undefined.
    constexpr double kMaxSamples = 1e12;
    const double n = std::round(seconds * rateHz);
    return static_cast<std::size_t>(std::isfinite(n) ? std::clamp(n, 0.0, kMaxSamples) : 0.0);
}

} // namespace

StrokeSegmenter::StrokeSegmenter()
    : StrokeSegmenter(Settings{})
{
}

StrokeSegmenter::StrokeSegmenter(const Settings& settings)
    : m_settings(settings)
    , m_maxBefore(samplesFor(settings.restBeforeS, settings.sampleRateHz))
    , m_maxAfter(samplesFor(settings.restAfterS, settings.sampleRateHz))
{
}

void StrokeSegmenter::reset()
{
    m_buffer.clear();
    m_inStroke = false;
    m_waitingAfter = false;
    m_pendingPress.reset();
    m_ready.reset();
    m_restCount = 0;
    m_stillRun = 0;
    m_recent.clear();
    m_startsAtRelease = false;
    m_buttonDown = false;
    m_downSamples = 0;
    m_lastFallS.reset();
    m_shortPressS.reset();
    m_diagnostics = {};
}

void StrokeSegmenter::reportShortPress()
{
    ++m_diagnostics.pressesTooShort;
    if (m_diagnostics.pressTooShortS.size() < kMaxPressTimes)
        m_diagnostics.pressTooShortS.push_back(*m_shortPressS);
    m_shortPressS.reset();
}

void StrokeSegmenter::watchShortPresses(const Sample& sample)
{
    // The same test as the segmentation's (fewer pressed samples than minStrokeS), on the
    // button alone; a press with another contact within bounceGapS before or after it is
    // the switch bouncing beside a stroke, not a stroke of its own.
    if (m_settings.mode == SegmentationMode::Auto)
        return;
    const double t = sample.tS;
    if (sample.button && !m_buttonDown) {
        m_buttonDown = true;
        m_riseS = t;
        m_downSamples = 0;
        if (m_shortPressS && t - m_shortPressEndS < m_settings.bounceGapS)
            m_shortPressS.reset();
    }
    if (m_buttonDown && sample.button)
        ++m_downSamples;
    if (!sample.button && m_buttonDown) {
        m_buttonDown = false;
        const bool tooShort = static_cast<double>(m_downSamples) < m_settings.minStrokeS * m_settings.sampleRateHz;
        const bool afterContact = m_lastFallS && m_riseS - *m_lastFallS < m_settings.bounceGapS;
        if (m_shortPressS)
            reportShortPress();
        if (tooShort && !afterContact) {
            m_shortPressS = m_riseS;
            m_shortPressEndS = t;
        }
        m_lastFallS = t;
    }
    if (m_shortPressS && !m_buttonDown && t - m_shortPressEndS >= m_settings.bounceGapS)
        reportShortPress();
}

bool StrokeSegmenter::strokeHeld(const Sample& sample)
{
    if (m_settings.mode != SegmentationMode::Auto)
        return sample.button;

    // Auto mode works on a short moving average, which cancels the flicker of a
    // quantised reading between two counts. A motion starts when the average leaves
    // the running still gravity vector by more than a threshold learnt from the rest;
    // it ends when the average has stayed on one plateau for autoHoldS, whatever the
    // new tilt.
    const std::size_t shortN = std::max<std::size_t>(2, samplesFor(m_settings.autoSmoothingS, m_settings.sampleRateHz));
    const std::size_t holdN = std::max<std::size_t>(2, samplesFor(m_settings.autoHoldS, m_settings.sampleRateHz));
    const std::size_t learnN = samplesFor(m_settings.autoLearnS, m_settings.sampleRateHz);
    m_recent.push_back(sample.accelG);
    while (m_recent.size() > shortN)
        m_recent.pop_front();
    Vec3 shortMean = Vec3::Zero();
    for (const Vec3& a : m_recent)
        shortMean += a;
    shortMean /= static_cast<double>(m_recent.size());
    const double threshold = std::max(m_settings.autoThresholdSigma * std::sqrt(m_restVarG2.sum()),
                                      m_settings.autoMinThresholdG);

    if (!m_inStroke) {
        if (m_restCount == 0)
            m_restMeanG = shortMean;
        const Vec3 deviation = shortMean - m_restMeanG;
        const bool moving = m_restCount >= learnN && deviation.norm() > threshold;
        // Learn only from what is clearly rest, or the slow start of a motion would
        // teach the detector to ignore it.
        if (deviation.norm() < 0.5 * threshold || m_restCount < learnN) {
            // A running mean while learning, then an exponential one that follows slow drift.
            const double alpha = 1.0 / static_cast<double>(std::min(m_restCount + 1, std::max<std::size_t>(learnN, 1)));
            m_restMeanG += alpha * deviation;
            m_restVarG2 = (1.0 - alpha) * m_restVarG2 + alpha * deviation.cwiseAbs2();
            ++m_restCount;
        }
        m_plateauG = shortMean;
        m_stillRun = 0;
        return moving;
    }
    if ((shortMean - m_plateauG).norm() <= threshold) {
        ++m_stillRun;
    } else {
        m_plateauG = shortMean;
        m_stillRun = 0;
    }
    if (m_stillRun < holdN)
        return true;
    // Relearn the rest at its new tilt before looking for the next motion: the plateau
    // level may sit up to a threshold away from it.
    m_restMeanG = m_plateauG;
    m_restCount = 1;
    return false;
}

bool StrokeSegmenter::update(const Sample& sample)
{
    watchShortPresses(sample);
    const bool pressed = strokeHeld(sample);
    m_buffer.push_back(sample);
    const std::size_t last = m_buffer.size() - 1;
    const double minStroke = m_settings.minStrokeS * m_settings.sampleRateHz;

    if (m_waitingAfter) {
        // A press during the rest after the last stroke is either a bounce of the switch
        // (shorter than minStrokeS: ignored) or the next stroke, which closes the last
        // window at the press with whatever rest came before it.
        if (pressed) {
            if (!m_pendingPress)
                m_pendingPress = last;
            if (static_cast<double>(last + 1 - *m_pendingPress) >= minStroke) {
                const std::size_t press = *m_pendingPress;
                m_pendingPress.reset();
                const std::size_t erased = emitWindow(false, press);
                m_pressIndex = press - erased;
                m_inStroke = true;
            }
        } else if (m_pendingPress) {
            ++m_diagnostics.strokesTooShort;
            m_pendingPress.reset();
        }
        if (m_waitingAfter && !m_pendingPress && m_buffer.size() - m_releaseIndex >= m_maxAfter)
            emitWindow(false, m_buffer.size());
        return m_ready.has_value();
    }

    if (!m_inStroke) {
        if (pressed) {
            m_inStroke = true;
            std::size_t back = 0;
            if (m_settings.mode == SegmentationMode::Auto)   // the moving average lags by half its width
                back = std::min(last, samplesFor(m_settings.autoSmoothingS / 2.0, m_settings.sampleRateHz));
            m_pressIndex = last - back;
        } else {
            while (m_buffer.size() > m_maxBefore) {
                m_buffer.pop_front();
                m_startsAtRelease = false;
            }
        }
        return false;
    }

    if (!pressed) {
        std::size_t release = last;
        if (m_settings.mode == SegmentationMode::Auto)
            release = last + 1 - std::min(last - m_pressIndex, m_stillRun);
        m_inStroke = false;
        if (static_cast<double>(release - m_pressIndex) < minStroke) {
            ++m_diagnostics.strokesTooShort;   // a bounce of the switch, not a stroke
        } else {
            m_releaseIndex = release;
            m_waitingAfter = true;
        }
    } else if (static_cast<double>(last - m_pressIndex) > m_settings.maxStrokeS * m_settings.sampleRateHz) {
        ++m_diagnostics.strokesTooLong;
        m_inStroke = false;
        m_buffer.clear();
    }
    return false;
}

bool StrokeSegmenter::finish()
{
    if (m_shortPressS)
        reportShortPress();
    if (m_inStroke) {
        m_releaseIndex = m_buffer.size();
        m_inStroke = false;
        m_waitingAfter = true;
    }
    m_pendingPress.reset();
    if (m_waitingAfter)
        emitWindow(true, m_buffer.size());
    return m_ready.has_value();
}

std::size_t StrokeSegmenter::emitWindow(bool endOfData, std::size_t windowEnd)
{
    StrokeWindow w;
    w.samples.assign(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(windowEnd));
    w.pressIndex = m_pressIndex;
    w.releaseIndex = std::min(m_releaseIndex, w.samples.size());
    w.sampleRateHz = m_settings.sampleRateHz;
    w.endOfData = endOfData;
    w.startsAtPreviousRelease = m_startsAtRelease;
    w.endsAtNextPress = windowEnd < m_buffer.size();
    const double period = 1.0 / m_settings.sampleRateHz;
    for (std::size_t k = 1; k < w.samples.size(); ++k) {
        const double step = w.samples[k].tS - w.samples[k - 1].tS;
        if (step > 1.5 * period)
            w.droppedSamples += static_cast<std::size_t>(std::lround(step / period)) - 1;
    }
    m_ready = std::move(w);
    ++m_diagnostics.windowsEmitted;
    m_waitingAfter = false;
    // What followed the release is the rest before whatever comes next, at most
    // m_maxBefore samples of it before windowEnd.
    const std::size_t keepFrom = std::max(std::min(m_releaseIndex, m_buffer.size()),
                                          windowEnd > m_maxBefore ? windowEnd - m_maxBefore : 0);
    m_startsAtRelease = keepFrom == std::min(m_releaseIndex, m_buffer.size());
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(keepFrom));
    return keepFrom;
}

StrokeWindow StrokeSegmenter::takeWindow()
{
    StrokeWindow w = m_ready.value_or(StrokeWindow{});
    m_ready.reset();
    return w;
}

StrokeWindow StrokeSegmenter::currentWindow() const
{
    StrokeWindow w;
    w.samples.assign(m_buffer.begin(), m_buffer.end());
    w.pressIndex = std::min(m_pressIndex, w.samples.size());
    w.releaseIndex = m_inStroke ? w.samples.size() : std::min(m_releaseIndex, w.samples.size());
    w.sampleRateHz = m_settings.sampleRateHz;
    return w;
}

MotionBounds buttonMotionBounds(std::size_t windowSize, std::size_t pressIndex, std::size_t releaseIndex)
{
    MotionBounds b;
    const std::size_t press = std::min(pressIndex, windowSize);
    const std::size_t release = std::clamp(releaseIndex, press, windowSize);
    b.restBefore = {0, press};
    b.motion = {press, release};
    b.found = b.motion;
    b.restAfter = {release, windowSize};
    return b;
}

namespace {

/// Centred moving average of the departure from a still reading model, as a norm: the
/// detection signal of a motion. Averaging over a fraction of a stroke cancels the
/// flicker of a quantised reading between two counts while keeping the slow swing of a
/// hand-drawn stroke.
template <typename StillAt>
void departureSignal(const std::vector<Vec3>& a, StillAt stillAt, std::size_t halfWidth, std::vector<double>& out)
{
    const std::size_t n = a.size();
    std::vector<Vec3> d(n);
    for (std::size_t k = 0; k < n; ++k)
        d[k] = a[k] - stillAt(k);
    out.assign(n, 0.0);
    Vec3 sum = Vec3::Zero();
    std::size_t lo = 0;
    std::size_t hi = 0;   // the running sum covers [lo, hi)
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t wantLo = k > halfWidth ? k - halfWidth : 0;
        const std::size_t wantHi = std::min(n, k + halfWidth + 1);
        while (hi < wantHi)
            sum += d[hi++];
        while (lo < wantLo)
            sum -= d[lo++];
        out[k] = (sum / static_cast<double>(hi - lo)).norm();
    }
}

/// Median of the values over two ranges: a robust noise level, which a quantised
/// reading flipping once between two counts does not inflate as an RMS would.
double medianOf(const std::vector<double>& before, IndexRange a, const std::vector<double>& after, IndexRange b)
{
    std::vector<double> values;
    values.reserve(a.size() + b.size());
    for (std::size_t k = a.begin; k < a.end; ++k)
        values.push_back(before[k]);
    for (std::size_t k = b.begin; k < b.end; ++k)
        values.push_back(after[k]);
    return median(std::move(values));
}

/// Where a motion departs from the rest before and returns to the rest after.
struct MotionSpan {
    bool found = false;
    std::size_t first = 0;
    std::size_t last = 0;    ///< inclusive
    double thresholdG = 0.0;
    double noiseG = 0.0;
};

MotionSpan findSpan(const std::vector<Vec3>& a, const std::vector<double>& tS, const RestLevels& still,
                    IndexRange useBefore, IndexRange useAfter, std::size_t searchBegin, std::size_t searchEnd,
                    std::size_t halfWidth, double floorG, const RefineSettings& settings)
{
    std::vector<double> departureBefore;
    std::vector<double> departureAfter;
    departureSignal(a, [&](std::size_t k) { return still.beforeAt(tS[k]); }, halfWidth, departureBefore);
    departureSignal(a, [&](std::size_t k) { return still.afterAt(tS[k]); }, halfWidth, departureAfter);
    MotionSpan span;
    span.noiseG = medianOf(departureBefore, useBefore, departureAfter, useAfter);
    span.thresholdG = std::max(settings.thresholdSigma * span.noiseG, floorG);

    // The motion spans from the first departure from the rest before to the last from
    // the rest after; a stroke's acceleration passes through zero mid-way, so the span
    // is not required to stay above.
    std::size_t first = searchEnd;
    for (std::size_t k = searchBegin; k < searchEnd && first == searchEnd; ++k)
        if (departureBefore[k] > span.thresholdG)
            first = k;
    std::size_t last = searchBegin;
    bool foundLast = false;
    for (std::size_t k = searchEnd; k > searchBegin && !foundLast; --k)
        if (departureAfter[k - 1] > span.thresholdG) {
            last = k - 1;
            foundLast = true;
        }
    if (first >= searchEnd || !foundLast || last < first)
        return span;
    // Walk outwards to where the signal is back within the noise: the edges of a
    // smooth motion rise slowly.
    const double low = settings.edgeFraction * span.thresholdG;
    while (first > searchBegin && departureBefore[first - 1] > low)
        --first;
    while (last + 1 < searchEnd && departureAfter[last + 1] > low)
        ++last;
    span.found = true;
    span.first = first;
    span.last = last;
    return span;
}

} // namespace

MotionBounds widenedButtonBounds(std::size_t windowSize, std::size_t pressIndex, std::size_t releaseIndex,
                                 double sampleRateHz, const RefineSettings& settings)
{
    // Where no motion is found, the button window widened by the operator's lead and
    // lag holds the motion wherever it was, with rests next to it as long as the
    // refined ones would be.
    const std::size_t n = windowSize;
    MotionBounds b = buttonMotionBounds(n, pressIndex, releaseIndex);
    const std::size_t press = b.motion.begin;
    const std::size_t release = b.motion.end;
    const std::size_t minRest = std::max<std::size_t>(2, samplesFor(settings.minRestS, sampleRateHz));
    const std::size_t restUse = samplesFor(settings.restUseS, sampleRateHz);
    const std::size_t begin = press - std::min(press, samplesFor(settings.fallbackLeadS, sampleRateHz));
    const std::size_t end = std::min(n, release + samplesFor(settings.fallbackLagS, sampleRateHz));
    const std::size_t t1 = std::min(press, std::max(begin, std::min(minRest, press)));
    const std::size_t t2 = std::max(release, std::min(end, n - std::min(minRest, n - release)));
    b.motion = {t1, t2};
    // The button is still the best guess of when the hand moved (and turned).
    b.found = {press, std::max(release, press + 1)};
    b.restBefore = {t1 - std::min(t1, restUse), t1};
    b.restAfter = {t2, std::min(n, t2 + restUse)};
    return b;
}

MotionBounds refineMotionBounds(const std::vector<Vec3>& accelFilteredG, std::size_t pressIndex,
                                std::size_t releaseIndex, double sampleRateHz, const RefineSettings& settings)
{
    const std::size_t n = accelFilteredG.size();
    const MotionBounds button = buttonMotionBounds(n, pressIndex, releaseIndex);
    const std::size_t press = button.motion.begin;
    const std::size_t release = button.motion.end;
    const std::size_t minRest = std::max<std::size_t>(2, samplesFor(settings.minRestS, sampleRateHz));
    const std::size_t restUse = samplesFor(settings.restUseS, sampleRateHz);
    MotionBounds fallback = widenedButtonBounds(n, pressIndex, releaseIndex, sampleRateHz, settings);
    // The search range: where the motion may begin and end given the operator's lag.
    std::size_t searchBegin = press - std::min(press, samplesFor(settings.searchBeforeS, sampleRateHz));
    std::size_t searchEnd = std::min(n, release + samplesFor(settings.searchAfterS, sampleRateHz));
    // Keep at least minRest of reference rest at both ends when the window allows it.
    searchBegin = std::max(searchBegin, std::min(minRest, press));
    searchEnd = std::min(searchEnd, n - std::min(minRest, n - release));

    const IndexRange refBefore{searchBegin - std::min(searchBegin, restUse), searchBegin};
    const IndexRange refAfter{searchEnd, std::min(n, searchEnd + restUse)};
    if (refBefore.size() < minRest && refAfter.size() < minRest)
        return fallback;
    const IndexRange useBefore = refBefore.size() >= minRest ? refBefore : IndexRange{};
    const IndexRange useAfter = refAfter.size() >= minRest ? refAfter : IndexRange{};

    // Each side is compared with its own still reading (its level and the drift both
    // rests share, rest_levels.h), so a tilt that changes only while the pointer moves
    // does not look like motion in the rest next to it.
    std::vector<double> tS(n);
    for (std::size_t k = 0; k < n; ++k)
        tS[k] = static_cast<double>(k) / sampleRateHz;
    // Each side's own level where the data ask for two (rest_levels.h): a single line
    // through both would carry a turn into the rests and make them look as if they moved.
    const RestLevels still = fitRestLevels(tS, accelFilteredG, useBefore, useAfter, tS[searchBegin],
                                           tS[std::max(searchEnd, searchBegin + 1) - 1]);
    // A clear stroke is found on a short average; a slow, faint one only on a longer
    // one that lifts it out of the noise, with a lower floor (the rest model has
    // sub-count levels, so a long average of a flickering reading is not a motion).
    const MotionSpan clear = findSpan(accelFilteredG, tS, still, useBefore, useAfter, searchBegin, searchEnd,
                                      samplesFor(settings.smoothingS / 2.0, sampleRateHz), settings.minThresholdG,
                                      settings);
    fallback.thresholdG = clear.thresholdG;
    fallback.restNoiseG = clear.noiseG;
    // A hand holds the button for about as long as it moves; a motion found much
    // shorter is a glimpse of a stroke too faint to see whole.
    const auto plausible = [&](const MotionSpan& span) {
        return span.found
            && static_cast<double>(span.last + 1 - span.first) >= settings.minButtonShare * static_cast<double>(release - press);
    };
    MotionSpan span = clear;
    if (!plausible(span) && settings.faintSmoothingS > 0.0) {
        span = findSpan(accelFilteredG, tS, still, useBefore, useAfter, searchBegin, searchEnd,
                        samplesFor(settings.faintSmoothingS / 2.0, sampleRateHz),
                        settings.faintFloorShare * settings.minThresholdG, settings);
    }
    if (!plausible(span))
        return fallback;
    const std::size_t first = span.first;
    const std::size_t last = span.last;
    const double threshold = span.thresholdG;
    const double noise = span.noiseG;

    const std::size_t pad = samplesFor(settings.paddingS, sampleRateHz);
    MotionBounds b;
    b.refined = true;
    b.thresholdG = threshold;
    b.restNoiseG = noise;
    const std::size_t t1 = first - std::min(first, pad);
    const std::size_t t2 = std::min(n, last + 1 + pad);
    b.motion = {t1, t2};
    b.stillTail = {last + 1, t2};
    b.found = {first, last + 1};
    b.restBefore = {t1 - std::min(t1, restUse), t1};
    b.restAfter = {t2, std::min(n, t2 + restUse)};
    return b;
}

} // namespace accelnav::dsp
