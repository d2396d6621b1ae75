// Unit tests of stroke segmentation (seed §3.5, §5.5; docs/pipeline.md §5): the streaming
// StrokeSegmenter on synthetic sessions with button presses (and without, in auto
// mode), and refineMotionBounds on a synthetic minimum-jerk stroke behind a lagging button.

#include "dsp/fir_filter.h"
#include "dsp/pipeline_settings.h"
#include "dsp/segmentation.h"

#include "dsp_test_signals.h"

#include <QTest>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

using accelnav::dsp::IndexRange;
using accelnav::dsp::MotionBounds;
using accelnav::dsp::RefineSettings;
using accelnav::dsp::Sample;
using accelnav::dsp::SegmentationMode;
using accelnav::dsp::StrokeSegmenter;
using accelnav::dsp::StrokeWindow;
using accelnav::dsp::Tilt;
using accelnav::dsp::Vec3;

namespace {

constexpr double kRateHz = 120.0;
constexpr double kT = 1.0 / kRateHz;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::size_t kRestBefore = 180;   // default restBeforeS 1.5 s
constexpr std::size_t kRestAfter = 120;    // default restAfterS 1.0 s

/// A button held over [press, release) in sample indices.
struct Press {
    std::size_t press = 0;
    std::size_t release = 0;
};

/// A still, flat session of n samples with the button held during the given presses.
std::vector<Sample> buttonSession(std::size_t n, const std::vector<Press>& presses)
{
    std::vector<Sample> s(n);
    for (std::size_t k = 0; k < n; ++k) {
        s[k].tS = static_cast<double>(k) * kT;
        s[k].accelG = Vec3(0.0, 0.0, 1.0);
        for (const Press& p : presses)
            s[k].button = s[k].button || (k >= p.press && k < p.release);
    }
    return s;
}

/// A window the segmenter emitted and the index of the sample whose update emitted it.
struct Emitted {
    StrokeWindow window;
    std::size_t atSample = 0;
};

std::vector<Emitted> segment(const std::vector<Sample>& session, StrokeSegmenter& segmenter, bool callFinish = true)
{
    std::vector<Emitted> out;
    for (std::size_t k = 0; k < session.size(); ++k)
        if (segmenter.update(session[k]))
            out.push_back({segmenter.takeWindow(), k});
    if (callFinish && segmenter.finish())
        out.push_back({segmenter.takeWindow(), session.size()});
    return out;
}

std::vector<Emitted> segment(const std::vector<Sample>& session, SegmentationMode mode = SegmentationMode::Button)
{
    StrokeSegmenter::Settings s;
    s.mode = mode;
    StrokeSegmenter segmenter(s);
    return segment(session, segmenter);
}

/// The global sample index of a window's sample, from its time stamp.
std::size_t globalIndex(const StrokeWindow& w, std::size_t local)
{
    return static_cast<std::size_t>(std::lround(w.samples[local].tS / kT));
}

} // namespace

class TestSegmentation final : public QObject {
    Q_OBJECT

private slots:
    void emitsOneWindowPerPressWithItsRests();
    void firstStrokeKeepsTheHistoryThereIs();
    void ignoresBouncesShorterThanMinStroke_data();
    void ignoresBouncesShorterThanMinStroke();
    void releaseBounceDoesNotCutTheRestAfter();
    void isolatedShortPressIsReportedAndABounceIsNot_data();
    void isolatedShortPressIsReportedAndABounceIsNot();
    void strokesCloserThanTheRestWindowsShareTheirRest();
    void finishClosesAnOpenStroke();
    void finishClosesAStrokeWaitingForItsRest();
    void countsDroppedSamplesFromTimeGaps();
    void autoModeFindsMotionsWithoutAButton_data();
    void autoModeFindsMotionsWithoutAButton();
    void autoModeStaysQuietAroundStrokesInNoise();
    void refineFindsTheTrueMotionBehindALaggingButton_data();
    void refineFindsTheTrueMotionBehindALaggingButton();
    void refineDefaultsStayOnTheMotionUnderNoise();
    void refineFallsBackToTheButtonOnAStillWindow();
    void modeNamesRoundTrip();
};

// Three presses 3 s apart. Each window: 180 samples of rest before (1.5 s), the stroke,
// and 120 samples from the release on (1.0 s); it is emitted by the update of sample
// release + 119, the last one of its rest.
void TestSegmentation::emitsOneWindowPerPressWithItsRests()
{
    const std::vector<Press> presses = {{300, 372}, {730, 790}, {1150, 1250}};
    const std::vector<Emitted> windows = segment(buttonSession(1600, presses));
    QCOMPARE(windows.size(), presses.size());
    for (std::size_t i = 0; i < presses.size(); ++i) {
        const StrokeWindow& w = windows[i].window;
        const Press& p = presses[i];
        QCOMPARE(windows[i].atSample, p.release + kRestAfter - 1);
        QCOMPARE(w.pressIndex, kRestBefore);
        QCOMPARE(w.releaseIndex, kRestBefore + (p.release - p.press));
        QCOMPARE(w.samples.size(), kRestBefore + (p.release - p.press) + kRestAfter);
        QCOMPARE(globalIndex(w, w.pressIndex), p.press);
        QCOMPARE(globalIndex(w, w.releaseIndex), p.release);
        QCOMPARE(globalIndex(w, 0), p.press - kRestBefore);
        QVERIFY(w.samples[w.pressIndex].button && !w.samples[w.pressIndex - 1].button);
        QVERIFY(!w.samples[w.releaseIndex].button && w.samples[w.releaseIndex - 1].button);
        QCOMPARE(w.droppedSamples, std::size_t{0});
        QVERIFY(!w.endOfData);
        QCOMPARE(w.sampleRateHz, kRateHz);
    }
}

void TestSegmentation::firstStrokeKeepsTheHistoryThereIs()
{
    const std::vector<Emitted> windows = segment(buttonSession(500, {{100, 160}}));
    QCOMPARE(windows.size(), std::size_t{1});
    QCOMPARE(windows[0].window.pressIndex, std::size_t{100});
    QCOMPARE(globalIndex(windows[0].window, 0), std::size_t{0});
}

// minStrokeS = 0.05 s: presses of fewer than 6 samples are switch bounces.
void TestSegmentation::ignoresBouncesShorterThanMinStroke_data()
{
    QTest::addColumn<int>("bounceSamples");
    QTest::addColumn<int>("windows");
    QTest::newRow("1 sample") << 1 << 0;
    QTest::newRow("5 samples") << 5 << 0;
    QTest::newRow("6 samples: a stroke") << 6 << 1;
}

void TestSegmentation::ignoresBouncesShorterThanMinStroke()
{
    QFETCH(int, bounceSamples);
    QFETCH(int, windows);
    StrokeSegmenter segmenter;
    const std::size_t b = static_cast<std::size_t>(bounceSamples);
    const std::vector<Emitted> out = segment(buttonSession(700, {{300, 300 + b}}), segmenter);
    QCOMPARE(out.size(), static_cast<std::size_t>(windows));
    QCOMPARE(segmenter.diagnostics().strokesTooShort, static_cast<std::size_t>(windows == 0 ? 1 : 0));

    if (windows != 0)
        return;
    // The same bounce followed, two samples later, by the real press: the bounce is
    // dropped and the stroke starts at the second contact.
    StrokeSegmenter bounced;
    const std::vector<Emitted> held = segment(buttonSession(700, {{300, 300 + b}, {302 + b, 380}}), bounced);
    QCOMPARE(held.size(), std::size_t{1});
    QCOMPARE(bounced.diagnostics().strokesTooShort, std::size_t{1});
    const StrokeWindow& w = held.back().window;
    QCOMPARE(globalIndex(w, w.pressIndex), 302 + b);
    QCOMPARE(globalIndex(w, w.releaseIndex), std::size_t{380});
}

// A release bounce (up, one sample down again, up) is as common as a press bounce. The
// stroke's window should still get its full second of rest after.
void TestSegmentation::releaseBounceDoesNotCutTheRestAfter()
{
    StrokeSegmenter segmenter;
    const std::vector<Emitted> out = segment(buttonSession(800, {{300, 370}, {371, 372}}), segmenter);
    QVERIFY(!out.empty());
    const StrokeWindow& w = out[0].window;
    QCOMPARE(globalIndex(w, w.pressIndex), std::size_t{300});
    QCOMPARE(globalIndex(w, w.releaseIndex), std::size_t{370});
    const bool intact = out.size() == 1 && segmenter.diagnostics().strokesTooShort == 1
        && segmenter.diagnostics().strokesTooLong == 0 && w.samples.size() - w.releaseIndex == kRestAfter;
    QVERIFY2(intact, qPrintable(QStringLiteral("%1 windows, rest after %2 samples, %3 too short, %4 too long")
                                    .arg(out.size()).arg(w.samples.size() - w.releaseIndex)
                                    .arg(segmenter.diagnostics().strokesTooShort).arg(segmenter.diagnostics().strokesTooLong)));
}

// Stroke 2 pressed 50 samples after stroke 1's release, before its 120-sample rest is
// complete: window 1 closes at that press with 50 samples of rest after, and those
// same 50 samples are window 2's rest before.
void TestSegmentation::strokesCloserThanTheRestWindowsShareTheirRest()
{
    StrokeSegmenter segmenter;
    const std::vector<Emitted> out = segment(buttonSession(900, {{300, 360}, {410, 480}}), segmenter);
    QVERIFY(!out.empty());
    const StrokeWindow& first = out[0].window;
    // The first window closes once the second press has lasted minStrokeS (6 samples),
    // so that a bounce of the switch cannot cut its rest short.
    QCOMPARE(out[0].atSample, std::size_t{415});
    QCOMPARE(globalIndex(first, first.pressIndex), std::size_t{300});
    QCOMPARE(globalIndex(first, first.releaseIndex), std::size_t{360});
    QCOMPARE(first.samples.size() - first.releaseIndex, std::size_t{50});
    QCOMPARE(globalIndex(first, first.samples.size() - 1), std::size_t{409});

    const bool two = out.size() == 2;
    const StrokeWindow second = two ? out[1].window : StrokeWindow{};
    const bool secondIntact = two && second.pressIndex == 50 && globalIndex(second, 0) == 360
        && globalIndex(second, second.pressIndex) == 410 && globalIndex(second, second.releaseIndex) == 480
        && second.samples.size() - second.releaseIndex == kRestAfter && segmenter.diagnostics().strokesTooLong == 0;
    QVERIFY2(secondIntact, qPrintable(QStringLiteral("%1 windows; second: press %2 (want 50), %3 too long")
                                          .arg(out.size()).arg(second.pressIndex).arg(segmenter.diagnostics().strokesTooLong)));
}

void TestSegmentation::finishClosesAnOpenStroke()
{
    StrokeSegmenter segmenter;
    const std::vector<Sample> session = buttonSession(400, {{300, 400}});
    const std::vector<Emitted> none = segment(session, segmenter, false);
    QVERIFY(none.empty());
    QVERIFY(segmenter.inStroke());
    QVERIFY(segmenter.finish());
    const StrokeWindow w = segmenter.takeWindow();
    QVERIFY(w.endOfData);
    QCOMPARE(w.pressIndex, kRestBefore);
    QCOMPARE(w.releaseIndex, w.samples.size());
    QCOMPARE(globalIndex(w, w.pressIndex), std::size_t{300});
    QCOMPARE(globalIndex(w, w.samples.size() - 1), std::size_t{399});
    QVERIFY(!segmenter.inStroke());
    QVERIFY(!segmenter.finish());   // nothing left
}

void TestSegmentation::finishClosesAStrokeWaitingForItsRest()
{
    StrokeSegmenter segmenter;
    const std::vector<Emitted> out = segment(buttonSession(400, {{300, 360}}), segmenter);
    QCOMPARE(out.size(), std::size_t{1});
    const StrokeWindow& w = out[0].window;
    QVERIFY(w.endOfData);
    QCOMPARE(globalIndex(w, w.releaseIndex), std::size_t{360});
    QCOMPARE(w.samples.size() - w.releaseIndex, std::size_t{40});
}

// A gap of 4 periods in the rest before means 3 samples were lost.
void TestSegmentation::countsDroppedSamplesFromTimeGaps()
{
    std::vector<Sample> session = buttonSession(700, {{300, 360}});
    std::vector<Sample> gapped;
    for (std::size_t k = 0; k < session.size(); ++k)
        if (k < 250 || k > 252)
            gapped.push_back(session[k]);
    const std::vector<Emitted> out = segment(gapped);
    QCOMPARE(out.size(), std::size_t{1});
    QCOMPARE(out[0].window.droppedSamples, std::size_t{3});
    QCOMPARE(globalIndex(out[0].window, out[0].window.pressIndex), std::size_t{300});
}

namespace {

/// What the ZSTAR3 reports: rounded to 1/countsPerG g (0: no rounding).
Vec3 quantise(const Vec3& g, double countsPerG)
{
    return countsPerG > 0.0 ? Vec3((g * countsPerG).array().round().matrix() / countsPerG) : g;
}

const Tilt kTilt{2.0 * kDeg, -3.0 * kDeg};

/// Two 3 cm minimum-jerk strokes along nav y, at 2.0 s and 4.5 s, in 7.5 s of session.
const std::vector<accelnav::test::MinimumJerkStroke> kAutoStrokes = {{2.0, 0.57, 0.03}, {4.5, 0.6, 0.03}};

std::vector<Sample> autoSession(double noiseMg, double countsPerG, std::uint64_t seed)
{
    accelnav::test::WhiteNoise noise(seed);
    std::vector<Sample> session(900);
    for (std::size_t k = 0; k < session.size(); ++k) {
        const double tS = static_cast<double>(k) * kT;
        double a = 0.0;
        for (const auto& s : kAutoStrokes)
            a += s.accelMs2(tS);
        session[k].tS = tS;
        session[k].accelG = quantise(accelnav::test::bodyReadingG(kTilt, Vec3(0.0, a, 0.0)) + noise.gaussianVec(noiseMg * 1e-3), countsPerG);
    }
    return session;
}

/// One 3 cm, 0.5667 s stroke (samples 180–248) in 1.5 s of rest before and 1.0 s after,
/// low-passed as the pipeline does.
constexpr std::size_t kRefineStart = 180;
constexpr std::size_t kRefineEnd = 248;   // first sample at rest again

std::vector<Vec3> refineWindowG(double noiseMg, double countsPerG, std::uint64_t seed)
{
    const accelnav::test::MinimumJerkStroke stroke{static_cast<double>(kRefineStart) * kT,
                                                   static_cast<double>(kRefineEnd - kRefineStart) * kT, 0.03};
    accelnav::test::WhiteNoise noise(seed);
    std::vector<Vec3> raw(kRefineEnd + 120);
    for (std::size_t k = 0; k < raw.size(); ++k)
        raw[k] = quantise(accelnav::test::bodyReadingG(kTilt, Vec3(0.0, stroke.accelMs2(static_cast<double>(k) * kT), 0.0))
                              + noise.gaussianVec(noiseMg * 1e-3), countsPerG);
    std::vector<Vec3> filtered;
    accelnav::dsp::FirFilter().filterZeroDelay(raw, filtered);
    return filtered;
}

/// Edge errors of the refined motion (without its padding) in samples.
struct EdgeErrors {
    long start = 0;
    long end = 0;
};

EdgeErrors edgeErrors(const MotionBounds& b, const RefineSettings& settings)
{
    const auto pad = static_cast<std::size_t>(std::lround(settings.paddingS * kRateHz));
    return {static_cast<long>(b.motion.begin + pad) - static_cast<long>(kRefineStart),
            static_cast<long>(b.stillTail.begin) - static_cast<long>(kRefineEnd)};
}

} // namespace

// No button: the two strokes of autoSession, noise-free, with or without the ZSTAR3's
// quantisation (64 counts/g). The auto segmenter works on a 0.1 s moving average, so
// its edges must lie within that width (12 samples) of the true ones; the refinement
// corrects them afterwards.
void TestSegmentation::autoModeFindsMotionsWithoutAButton_data()
{
    QTest::addColumn<double>("countsPerG");
    QTest::newRow("noise-free") << 0.0;
    QTest::newRow("noise-free, 64 counts/g") << 64.0;
}

void TestSegmentation::autoModeFindsMotionsWithoutAButton()
{
    QFETCH(double, countsPerG);
    StrokeSegmenter::Settings settings;
    settings.mode = SegmentationMode::Auto;
    StrokeSegmenter segmenter(settings);
    const std::vector<Emitted> out = segment(autoSession(0.0, countsPerG, 1), segmenter);
    QCOMPARE(out.size(), kAutoStrokes.size());
    QCOMPARE(segmenter.diagnostics().strokesTooShort, std::size_t{0});
    QCOMPARE(segmenter.diagnostics().strokesTooLong, std::size_t{0});
    for (std::size_t i = 0; i < kAutoStrokes.size(); ++i) {
        const StrokeWindow& w = out[i].window;
        const double pressS = w.samples[w.pressIndex].tS;
        const double releaseS = w.samples[w.releaseIndex].tS;
        const double endS = kAutoStrokes[i].startS + kAutoStrokes[i].durationS;
        qInfo("stroke %zu: found %.3f–%.3f s, true %.3f–%.3f s", i, pressS, releaseS, kAutoStrokes[i].startS, endS);
        QVERIFY2(std::abs(pressS - kAutoStrokes[i].startS) <= 0.1 + 1e-9, qPrintable(QString::number(pressS)));
        QVERIFY2(std::abs(releaseS - endS) <= 0.1 + 1e-9, qPrintable(QString::number(releaseS)));
        QCOMPARE(w.samples.size() - w.releaseIndex, kRestAfter);
    }
}

// The same two strokes with the simulator's default sensor (4 mg white noise, 64 counts/g)
// over 40 seeds: every session should give exactly the two windows, each with its full
// rest after, and no phantom strokes (too short or too long).
void TestSegmentation::autoModeStaysQuietAroundStrokesInNoise()
{
    StrokeSegmenter::Settings settings;
    settings.mode = SegmentationMode::Auto;
    int clean = 0;
    constexpr int kSeeds = 40;
    for (int seed = 1; seed <= kSeeds; ++seed) {
        StrokeSegmenter segmenter(settings);
        const std::vector<Emitted> out = segment(autoSession(4.0, 64.0, static_cast<std::uint64_t>(seed)), segmenter);
        bool ok = out.size() == kAutoStrokes.size() && segmenter.diagnostics().strokesTooShort == 0
            && segmenter.diagnostics().strokesTooLong == 0;
        for (const Emitted& e : out)
            ok = ok && e.window.samples.size() - e.window.releaseIndex == kRestAfter;
        clean += ok ? 1 : 0;
    }
    qInfo("auto mode, 4 mg noise, 64 counts/g: %d of %d sessions segmented cleanly", clean, kSeeds);
    QCOMPARE(clean, kSeeds);
}

// refineMotionBounds with the improved preset's settings (threshold floor one count),
// behind a button pressed and released 100–200 ms late, noise-free or with 4–8 mg of
// white noise, with or without quantisation. The refined motion (without its padding)
// must start and end within 4 samples (33 ms) of the truth — 900 trials per noise level
// gave at most 3 — and the padded range must hold the whole stroke.
void TestSegmentation::refineFindsTheTrueMotionBehindALaggingButton_data()
{
    QTest::addColumn<double>("pressLagS");
    QTest::addColumn<double>("releaseLagS");
    QTest::addColumn<double>("noiseMg");
    QTest::addColumn<double>("countsPerG");
    QTest::addColumn<quint64>("seed");
    for (auto [noiseMg, countsPerG] : {std::pair{0.0, 0.0}, std::pair{0.0, 64.0}, std::pair{4.0, 0.0}, std::pair{4.0, 64.0}, std::pair{8.0, 64.0}}) {
        for (auto [press, release] : {std::pair{0.1, 0.1}, std::pair{0.2, 0.1}, std::pair{0.1, 0.2}, std::pair{0.2, 0.2}, std::pair{0.15, 0.125}}) {
            for (quint64 seed : {quint64{1}, quint64{2}, quint64{3}}) {
                if (noiseMg == 0.0 && seed > 1)
                    continue;
                QTest::addRow("lag %.3f/%.3f s, %g mg, %g counts/g, seed %llu", press, release, noiseMg, countsPerG,
                              static_cast<unsigned long long>(seed))
                    << press << release << noiseMg << countsPerG << seed;
            }
        }
    }
}

void TestSegmentation::refineFindsTheTrueMotionBehindALaggingButton()
{
    QFETCH(double, pressLagS);
    QFETCH(double, releaseLagS);
    QFETCH(double, noiseMg);
    QFETCH(double, countsPerG);
    QFETCH(quint64, seed);
    const std::vector<Vec3> filtered = refineWindowG(noiseMg, countsPerG, seed);
    const auto press = kRefineStart + static_cast<std::size_t>(std::lround(pressLagS * kRateHz));
    const auto release = kRefineEnd + static_cast<std::size_t>(std::lround(releaseLagS * kRateHz));
    const RefineSettings settings = accelnav::dsp::presetSettings(accelnav::dsp::Preset::Improved).refine;
    const MotionBounds b = accelnav::dsp::refineMotionBounds(filtered, press, release, kRateHz, settings);
    QVERIFY(b.refined);
    const EdgeErrors e = edgeErrors(b, settings);
    qInfo("found motion starts %+ld and ends %+ld samples from the truth (threshold %.2f mg)", e.start, e.end, b.thresholdG * 1e3);
    QVERIFY2(std::abs(e.start) <= 4, qPrintable(QString::number(e.start)));
    QVERIFY2(std::abs(e.end) <= 4, qPrintable(QString::number(e.end)));
    QVERIFY(b.motion.begin <= kRefineStart && b.motion.end >= kRefineEnd);
    QCOMPARE(b.stillTail.end, b.motion.end);
    // The rests sit right against the motion and are long enough to estimate tilt from.
    QCOMPARE(b.restBefore.end, b.motion.begin);
    QCOMPARE(b.restAfter.begin, b.motion.end);
    QVERIFY(static_cast<double>(b.restBefore.size()) >= settings.minRestS * kRateHz);
    QVERIFY(static_cast<double>(b.restAfter.size()) >= settings.minRestS * kRateHz);
}

// RefineSettings{} as a caller gets it: noise-free it is as good as the preset, but
// with 4 mg of white noise its floor (3 mg) lets noise bumps in the search range pass
// for the motion. Over 3 lags × 40 seeds, 99 % of the edges should stay within 6 samples.
void TestSegmentation::refineDefaultsStayOnTheMotionUnderNoise()
{
    const RefineSettings settings;
    {
        const MotionBounds b = accelnav::dsp::refineMotionBounds(refineWindowG(0.0, 0.0, 1), kRefineStart + 18, kRefineEnd + 18, kRateHz, settings);
        const EdgeErrors e = edgeErrors(b, settings);
        QVERIFY2(b.refined && std::abs(e.start) <= 4 && std::abs(e.end) <= 4, qPrintable(QStringLiteral("%1 %2").arg(e.start).arg(e.end)));
    }
    int good = 0;
    int trials = 0;
    for (int seed = 1; seed <= 40; ++seed) {
        const std::vector<Vec3> filtered = refineWindowG(4.0, 0.0, static_cast<std::uint64_t>(seed));
        for (std::size_t lag : {12, 18, 24}) {
            const MotionBounds b = accelnav::dsp::refineMotionBounds(filtered, kRefineStart + lag, kRefineEnd + lag, kRateHz, settings);
            const EdgeErrors e = edgeErrors(b, settings);
            good += b.refined && std::abs(e.start) <= 6 && std::abs(e.end) <= 6 ? 1 : 0;
            ++trials;
        }
    }
    qInfo("RefineSettings{} at 4 mg: %d of %d windows within 6 samples", good, trials);
    QVERIFY2(good >= (99 * trials) / 100, qPrintable(QStringLiteral("%1 of %2").arg(good).arg(trials)));
}

void TestSegmentation::refineFallsBackToTheButtonOnAStillWindow()
{
    const std::vector<Vec3> still(400, accelnav::test::bodyReadingG({0.01, 0.02}, Vec3::Zero()));
    const RefineSettings settings;
    const MotionBounds b = accelnav::dsp::refineMotionBounds(still, 180, 250, kRateHz, settings);
    QVERIFY(!b.refined);
    QCOMPARE(b.motion.begin, std::size_t{180});
    QCOMPARE(b.motion.end, std::size_t{250});
    // Rests as long as a refined stroke's next to it: restUseS each side.
    const auto restUse = static_cast<std::size_t>(std::lround(settings.restUseS * kRateHz));
    QCOMPARE(b.restBefore.begin, 180 - restUse);
    QCOMPARE(b.restAfter.end, 250 + restUse);

    // Widened by the operator's lead and lag, the linear share keeps to the button.
    RefineSettings widened = settings;
    widened.fallbackLeadS = 0.4;
    widened.fallbackLagS = 0.2;
    const MotionBounds w = accelnav::dsp::refineMotionBounds(still, 180, 250, kRateHz, widened);
    QVERIFY(!w.refined);
    QCOMPARE(w.motion.begin, std::size_t{180 - 48});
    QCOMPARE(w.motion.end, std::size_t{250 + 24});
    QCOMPARE(w.found.begin, std::size_t{180});
    QCOMPARE(w.found.end, std::size_t{250});
    QCOMPARE(w.restBefore.end, w.motion.begin);
    QCOMPARE(w.restAfter.begin, w.motion.end);
    // Near the window's edges 0.15 s of rest is kept.
    const MotionBounds e = accelnav::dsp::refineMotionBounds(still, 30, 380, kRateHz, widened);
    QCOMPARE(e.motion.begin, std::size_t{18});
    QCOMPARE(e.motion.end, std::size_t{400 - 18});
}

void TestSegmentation::modeNamesRoundTrip()
{
    for (SegmentationMode m : {SegmentationMode::Button, SegmentationMode::Refined, SegmentationMode::Auto}) {
        SegmentationMode parsed = SegmentationMode::Button;
        QVERIFY(accelnav::dsp::parseSegmentationMode(accelnav::dsp::toString(m), parsed));
        QCOMPARE(parsed, m);
    }
    SegmentationMode parsed = SegmentationMode::Auto;
    QVERIFY(!accelnav::dsp::parseSegmentationMode("automatic", parsed));
    QCOMPARE(parsed, SegmentationMode::Auto);
}

QTEST_APPLESS_MAIN(TestSegmentation)
// Issue: a 3 cm stroke whose button was held for 33 ms (4 samples at 120 Hz) gave no
// stroke and no warning. A press shorter than minStrokeS with no other contact within
// bounceGapS (0.1 s = 12 samples) is reported as press-too-short; a bounce beside a
// stroke is not, and the windows are those of before either way.
void TestSegmentation::isolatedShortPressIsReportedAndABounceIsNot_data()
{
    QTest::addColumn<QList<int>>("edges");   // press, release, press, release, …
    QTest::addColumn<int>("windows");
    QTest::addColumn<int>("reported");
    QTest::addColumn<int>("tooShort");
    using Presses = QList<int>;
    QTest::newRow("33 ms alone") << Presses{300, 304} << 0 << 1 << 1;
    QTest::newRow("one sample alone") << Presses{300, 301} << 0 << 1 << 1;
    QTest::newRow("6 samples: a stroke") << Presses{300, 306} << 1 << 0 << 0;
    QTest::newRow("press bounce, 2 samples before the stroke") << Presses{300, 303, 305, 380} << 1 << 0 << 1;
    QTest::newRow("release bounce, 1 sample after") << Presses{300, 370, 371, 372} << 1 << 0 << 1;
    QTest::newRow("33 ms, 0.5 s after a stroke") << Presses{300, 370, 430, 434} << 1 << 1 << 1;
    QTest::newRow("two short presses 0.5 s apart") << Presses{200, 204, 260, 263} << 0 << 2 << 2;
    QTest::newRow("33 ms at the very end") << Presses{690, 694} << 0 << 1 << 1;
}

void TestSegmentation::isolatedShortPressIsReportedAndABounceIsNot()
{
    QFETCH(QList<int>, edges);
    std::vector<Press> presses;
    for (qsizetype i = 0; i + 1 < edges.size(); i += 2)
        presses.push_back({static_cast<std::size_t>(edges[i]), static_cast<std::size_t>(edges[i + 1])});
    QFETCH(int, windows);
    QFETCH(int, reported);
    QFETCH(int, tooShort);
    StrokeSegmenter segmenter;
    const std::vector<Emitted> out = segment(buttonSession(700, presses), segmenter);
    QCOMPARE(static_cast<int>(out.size()), windows);
    QCOMPARE(static_cast<int>(segmenter.diagnostics().pressesTooShort), reported);
    QCOMPARE(static_cast<int>(segmenter.diagnostics().strokesTooShort), tooShort);
    QCOMPARE(static_cast<int>(segmenter.diagnostics().pressTooShortS.size()), reported);
    if (reported > 0) {
        // The time of the (last) short press is its first pressed sample.
        const double expected = static_cast<double>(presses.back().press) / kRateHz;
        QVERIFY(std::abs(segmenter.diagnostics().pressTooShortS.back() - expected) < 1e-9);
    }
}

#include "tst_segmentation.moc"
