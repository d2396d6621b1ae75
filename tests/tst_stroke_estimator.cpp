// Unit tests of the stroke estimator (docs/pipeline.md §9) on synthetic windows built from physics:
// a 3 cm minimum-jerk stroke along nav y, f_b = (C_b^n)^T ([0, a_y, 0] + [0, 0, g]) with
// C_b^n from Eigen's elementary rotations at a fixed tilt, inside rests, behind a
// button that lags the motion as the seed's operator did (§5.5).

#include "dsp/fir_filter.h"
#include "dsp/integrator.h"
#include "dsp/pipeline_settings.h"
#include "dsp/segmentation.h"
#include "dsp/stroke_estimator.h"
#include "dsp/tilt.h"

#include "dsp_test_signals.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using accelnav::dsp::Finding;
using accelnav::dsp::FindingCode;
using accelnav::dsp::PipelineSettings;
using accelnav::dsp::Preset;
using accelnav::dsp::Sample;
using accelnav::dsp::StrokeEstimator;
using accelnav::dsp::StrokeResult;
using accelnav::dsp::StrokeWindow;
using accelnav::dsp::Tilt;
using accelnav::dsp::Vec3;

Q_DECLARE_METATYPE(accelnav::dsp::Preset)

namespace {

constexpr double kRateHz = 120.0;
constexpr double kT = 1.0 / kRateHz;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The synthetic stroke: rest [0, 180), motion [180, 248) (0.5667 s), rest [248, 368).
struct StrokeSpec {
    Tilt tilt{2.0 * kDeg, -3.0 * kDeg};
    double lengthM = 0.03;
    std::size_t startIndex = 180;
    std::size_t durationSamples = 68;
    std::size_t restAfterSamples = 120;
    std::size_t pressLagSamples = 18;     // 150 ms
    std::size_t releaseLagSamples = 18;
    double clipG = 0.0;                   // > 0: the reading saturates at ±clipG (upper: clipG − 1/64)

    [[nodiscard]] std::size_t endIndex() const { return startIndex + durationSamples; }
    [[nodiscard]] accelnav::test::MinimumJerkStroke stroke() const
    {
        return {static_cast<double>(startIndex) * kT, static_cast<double>(durationSamples) * kT, lengthM};
    }
};

std::vector<Sample> strokeSamples(const StrokeSpec& spec)
{
    const accelnav::test::MinimumJerkStroke stroke = spec.stroke();
    const std::size_t n = spec.endIndex() + spec.restAfterSamples;
    const std::size_t press = spec.startIndex + spec.pressLagSamples;
    const std::size_t release = spec.endIndex() + spec.releaseLagSamples;
    std::vector<Sample> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        Sample& s = samples[k];
        s.tS = static_cast<double>(k) * kT;
        s.accelG = accelnav::test::bodyReadingG(spec.tilt, Vec3(0.0, stroke.accelMs2(s.tS), 0.0));
        if (spec.clipG > 0.0)
            s.accelG = s.accelG.cwiseMax(-spec.clipG).cwiseMin(spec.clipG - 1.0 / 64.0);
        s.button = k >= press && k < release;
    }
    return samples;
}

StrokeWindow strokeWindow(const StrokeSpec& spec)
{
    StrokeWindow w;
    w.samples = strokeSamples(spec);
    w.pressIndex = spec.startIndex + spec.pressLagSamples;
    w.releaseIndex = spec.endIndex() + spec.releaseLagSamples;
    w.sampleRateHz = kRateHz;
    return w;
}

bool hasWarning(const StrokeResult& r, FindingCode code)
{
    return hasFinding(r.warnings, code);
}

QString warningList(const StrokeResult& r)
{
    QStringList list;
    for (const Finding& w : r.warnings)
        list << QString::fromLatin1(toString(w.code)) + QStringLiteral(" (") + QString::fromStdString(w.message) + u')';
    return list.join(QLatin1Char(','));
}

} // namespace

class TestStrokeEstimator final : public QObject {
    Q_OBJECT

private slots:
    void improvedPresetRecoversTheStrokeLength_data();
    void improvedPresetRecoversTheStrokeLength();
    void thesisPresetUnderestimatesTheStroke_data();
    void thesisPresetUnderestimatesTheStroke();
    void thesisPresetLosesTheDoubleDcGainOfThePrintedSimpson();
    void trajectoryRunsAlongPlusY();
    void cleanStrokeCarriesNoWarning_data();
    void cleanStrokeCarriesNoWarning();
    void saturationIsFlagged();
    void droppedSamplesAreFlagged();
    void movementDuringARestIsFlagged_data();
    void movementDuringARestIsFlagged();
    void stillWindowFailsRefinement();
    void keepTracesFillsConsistentTraces();
    void tracesStayEmptyByDefault();
};

void TestStrokeEstimator::improvedPresetRecoversTheStrokeLength_data()
{
    QTest::addColumn<double>("rollDeg");
    QTest::addColumn<double>("pitchDeg");
    QTest::addColumn<int>("pressLag");
    QTest::addColumn<int>("releaseLag");
    QTest::newRow("flat, lag 150/150 ms") << 0.0 << 0.0 << 18 << 18;
    QTest::newRow("2°/-3°, lag 150/150 ms") << 2.0 << -3.0 << 18 << 18;
    QTest::newRow("2°/-3°, lag 100/200 ms") << 2.0 << -3.0 << 12 << 24;
    QTest::newRow("2°/-3°, lag 200/100 ms") << 2.0 << -3.0 << 24 << 12;
    QTest::newRow("-8°/6°, lag 150/150 ms") << -8.0 << 6.0 << 18 << 18;
}

// Noise-free, the improved pipeline must return the 3 cm within 0.02 cm.
void TestStrokeEstimator::improvedPresetRecoversTheStrokeLength()
{
    QFETCH(double, rollDeg);
    QFETCH(double, pitchDeg);
    QFETCH(int, pressLag);
    QFETCH(int, releaseLag);
    StrokeSpec spec;
    spec.tilt = {rollDeg * kDeg, pitchDeg * kDeg};
    spec.pressLagSamples = static_cast<std::size_t>(pressLag);
    spec.releaseLagSamples = static_cast<std::size_t>(releaseLag);
    StrokeEstimator estimator(accelnav::dsp::presetSettings(Preset::Improved));
    const StrokeResult r = estimator.estimate(strokeWindow(spec), 0);
    qInfo("improved: %.4f cm, path %.4f cm, ±%.3f cm, peak %.4f m/s², motion %.3f–%.3f s, tilt error %.2e/%.2e rad, change %.2e°", r.distanceCm(),
          r.pathLengthCm(), r.uncertaintyCm, r.peakAccelMs2, r.startS, r.endS, r.tiltStart.rollRad - spec.tilt.rollRad,
          r.tiltEnd.pitchRad - spec.tilt.pitchRad, r.tiltChangeDeg);
    QVERIFY2(std::abs(r.distanceCm() - 3.0) < 0.02, qPrintable(QString::number(r.distanceCm(), 'g', 8)));
    // A straight stroke: the path is the distance.
    QVERIFY(std::abs(r.pathLengthCm() - r.distanceCm()) < 0.01);
    // The estimated motion holds the true one (t1 ≤ start, t2 ≥ end) and no more than
    // the refinement's padding (50 ms) plus 4 samples on either side.
    const double trueStartS = spec.stroke().startS;
    const double trueEndS = trueStartS + spec.stroke().durationS;
    QVERIFY2(r.startS <= trueStartS + 1e-9 && r.startS >= trueStartS - 0.05 - 4 * kT, qPrintable(QString::number(r.startS)));
    QVERIFY2(r.endS >= trueEndS - 1e-9 && r.endS <= trueEndS + 0.05 + 4 * kT, qPrintable(QString::number(r.endS)));
    QVERIFY(std::abs(r.buttonStartS - static_cast<double>(spec.startIndex + spec.pressLagSamples) * kT) < 1e-12);
    // Tilt is constant: both ends read the true pose. The low-pass leaks the stroke's
    // faint edges (taps 7–10 samples out) into the rests next to it: 4e-6 rad measured,
    // 2e-5 rad (0.001°) allowed.
    QVERIFY(std::abs(r.tiltStart.rollRad - spec.tilt.rollRad) < 2e-5 && std::abs(r.tiltStart.pitchRad - spec.tilt.pitchRad) < 2e-5);
    QVERIFY(std::abs(r.tiltEnd.rollRad - spec.tilt.rollRad) < 2e-5 && std::abs(r.tiltEnd.pitchRad - spec.tilt.pitchRad) < 2e-5);
    QVERIFY(r.tiltChangeDeg < 2e-5 / kDeg);
    // The low-pass (−0.14 dB at 2 Hz) trims the peak of the 0.57 s stroke by a few per cent only.
    const double peak = spec.stroke().peakAccelMs2();
    QVERIFY2(r.peakAccelMs2 < peak * 1.01 && r.peakAccelMs2 > peak * 0.95, qPrintable(QString::number(r.peakAccelMs2 / peak)));
    QVERIFY(std::isfinite(r.uncertaintyCm) && r.uncertaintyCm > 0.0);
}

void TestStrokeEstimator::thesisPresetUnderestimatesTheStroke_data()
{
    QTest::addColumn<int>("pressLag");
    QTest::addColumn<int>("releaseLag");
    QTest::newRow("lag 100/100 ms") << 12 << 12;
    QTest::newRow("lag 150/150 ms") << 18 << 18;
    QTest::newRow("lag 200/200 ms") << 24 << 24;
}

// The thesis pipeline integrates with the printed Simpson 1/3 (DC gain 0.95, so 0.9025
// for position) over the button window, which starts after the motion: below 3 cm.
void TestStrokeEstimator::thesisPresetUnderestimatesTheStroke()
{
    QFETCH(int, pressLag);
    QFETCH(int, releaseLag);
    StrokeSpec spec;
    spec.pressLagSamples = static_cast<std::size_t>(pressLag);
    spec.releaseLagSamples = static_cast<std::size_t>(releaseLag);
    StrokeEstimator estimator(accelnav::dsp::presetSettings(Preset::Thesis));
    const StrokeResult r = estimator.estimate(strokeWindow(spec), 0);
    qInfo("thesis: %.4f cm (button %.3f–%.3f s)", r.distanceCm(), r.buttonStartS, r.buttonEndS);
    QVERIFY2(r.distanceCm() < 3.0, qPrintable(QString::number(r.distanceCm())));
    QVERIFY(r.distanceCm() > 0.0);
    QVERIFY(std::abs(r.startS - r.buttonStartS) < 1e-12);   // button segmentation: t1 is the press
}

// With the button exactly on the motion, swapping the printed Simpson 1/3 for the true
// one isolates its loss: position scales by its DC gain twice, 0.95² = 0.9025 (within
// 0.002). What both still miss (≈ 1.4 %) is the low-pass spreading the stroke's edges
// beyond the button window, which the thesis does not integrate: within 0.05 cm of 3 cm.
void TestStrokeEstimator::thesisPresetLosesTheDoubleDcGainOfThePrintedSimpson()
{
    StrokeSpec spec;
    spec.pressLagSamples = 0;
    spec.releaseLagSamples = 0;
    PipelineSettings thesis = accelnav::dsp::presetSettings(Preset::Thesis);
    QCOMPARE(thesis.integrator, accelnav::dsp::IntegratorKind::Simpson13Printed);
    const StrokeResult printed = StrokeEstimator(thesis).estimate(strokeWindow(spec), 0);
    thesis.integrator = accelnav::dsp::IntegratorKind::Simpson13;
    const StrokeResult exact = StrokeEstimator(thesis).estimate(strokeWindow(spec), 0);
    qInfo("thesis with the button on the motion: printed Simpson %.4f cm, true Simpson %.4f cm, ratio %.5f",
          printed.distanceCm(), exact.distanceCm(), printed.distanceCm() / exact.distanceCm());
    QVERIFY2(std::abs(printed.distanceCm() / exact.distanceCm() - 0.9025) < 0.002,
             qPrintable(QString::number(printed.distanceCm() / exact.distanceCm())));
    QVERIFY2(std::abs(exact.distanceCm() - 3.0) < 0.05, qPrintable(QString::number(exact.distanceCm())));
    QVERIFY(printed.distanceCm() < 3.0 * 0.95);
}

void TestStrokeEstimator::trajectoryRunsAlongPlusY()
{
    StrokeSpec spec;
    StrokeEstimator estimator(accelnav::dsp::presetSettings(Preset::Improved));
    const StrokeResult r = estimator.estimate(strokeWindow(spec), 7);
    QCOMPARE(r.index, 7);
    QVERIFY(r.positionNavM.size() >= spec.durationSamples);
    QCOMPARE(r.trajectoryTS.size(), r.positionNavM.size());
    QCOMPARE(r.trajectoryTS.front(), r.startS);
    QCOMPARE(r.trajectoryTS.back(), r.endS);
    for (std::size_t k = 1; k < r.trajectoryTS.size(); ++k)
        QVERIFY(std::abs(r.trajectoryTS[k] - r.trajectoryTS[k - 1] - kT) < 1e-12);
    // Along +y: y rises monotonically (a minimum-jerk velocity never changes sign) to
    // 3 cm, x and z stay within 0.01 cm of zero; the end is the displacement.
    for (std::size_t k = 0; k < r.positionNavM.size(); ++k) {
        const Vec3& p = r.positionNavM[k];
        QVERIFY2(std::abs(p.x()) < 1e-4 && std::abs(p.z()) < 1e-4, qPrintable(QString::number(k)));
        if (k > 0)
            QVERIFY2(p.y() >= r.positionNavM[k - 1].y() - 1e-6, qPrintable(QString::number(k)));
    }
    QVERIFY(std::abs(r.positionNavM.back().y() - 0.03) < 2e-4);
    QCOMPARE(r.positionNavM.back(), r.displacementM);
    QVERIFY(std::abs(r.positionNavM.front().y()) < 1e-5);
}

void TestStrokeEstimator::cleanStrokeCarriesNoWarning_data()
{
    QTest::addColumn<Preset>("preset");
    QTest::newRow("improved") << Preset::Improved;
    QTest::newRow("thesis") << Preset::Thesis;
}

// The thesis preset integrates the button window and takes everything outside it as
// rest, so its window is clean only with the button on the motion; the improved preset
// finds the motion itself behind the lagging button.
void TestStrokeEstimator::cleanStrokeCarriesNoWarning()
{
    QFETCH(Preset, preset);
    StrokeSpec spec;
    if (preset == Preset::Thesis) {
        spec.pressLagSamples = 0;
        spec.releaseLagSamples = 0;
    }
    const StrokeResult r = StrokeEstimator(accelnav::dsp::presetSettings(preset)).estimate(strokeWindow(spec), 0);
    QVERIFY2(r.warnings.empty(), qPrintable(warningList(r)));
}

// A 20 cm stroke in 0.2 s peaks at 10/√3·0.2/0.04 = 28.9 m/s² (2.9 g) along y: the ±2 g
// sensor clips, and the result says so.
void TestStrokeEstimator::saturationIsFlagged()
{
    StrokeSpec spec;
    spec.lengthM = 0.2;
    spec.durationSamples = 24;
    spec.clipG = 2.0;
    const StrokeResult r = StrokeEstimator(accelnav::dsp::presetSettings(Preset::Improved)).estimate(strokeWindow(spec), 0);
    QVERIFY2(hasWarning(r, FindingCode::Saturated), qPrintable(warningList(r)));
    // The same stroke unclipped (a ±8 g range) is not flagged.
    spec.clipG = 8.0;
    PipelineSettings wide = accelnav::dsp::presetSettings(Preset::Improved);
    wide.rangeG = 8.0;
    const StrokeResult unclipped = StrokeEstimator(wide).estimate(strokeWindow(spec), 0);
    QVERIFY2(!hasWarning(unclipped, FindingCode::Saturated), qPrintable(warningList(unclipped)));
}

// Samples lost on the link show as a time gap; the segmenter counts them into the window
// and the estimator warns. Gaps in the rest before and inside the stroke.
void TestStrokeEstimator::droppedSamplesAreFlagged()
{
    for (std::size_t gapAt : {std::size_t{100}, std::size_t{210}}) {
        const std::vector<Sample> session = strokeSamples(StrokeSpec{});
        std::vector<Sample> gapped;
        for (std::size_t k = 0; k < session.size(); ++k)
            if (k < gapAt || k >= gapAt + 3)
                gapped.push_back(session[k]);
        accelnav::dsp::StrokeSegmenter::Settings segSettings;
        segSettings.mode = accelnav::dsp::SegmentationMode::Refined;
        accelnav::dsp::StrokeSegmenter segmenter(segSettings);
        for (const Sample& s : gapped)
            (void)segmenter.update(s);
        QVERIFY(segmenter.finish());
        const StrokeWindow w = segmenter.takeWindow();
        QCOMPARE(w.droppedSamples, std::size_t{3});
        const StrokeResult r = StrokeEstimator(accelnav::dsp::presetSettings(Preset::Improved)).estimate(w, 0);
        QVERIFY2(hasWarning(r, FindingCode::DroppedSamples), qPrintable(warningList(r)));
    }
    const StrokeResult clean = StrokeEstimator(accelnav::dsp::presetSettings(Preset::Improved)).estimate(strokeWindow(StrokeSpec{}), 0);
    QVERIFY(!hasWarning(clean, FindingCode::DroppedSamples));
}

// A knock of 0.1 g along x for 0.1 s, 0.9 s before the stroke, inside the rest before.
// The button-window rest (thesis preset, or the improved preset on button segmentation)
// spans it, and the result warns. (With refinement the rest used is only the 0.4 s next
// to the motion, and a knock inside the search range becomes part of the motion.)
// The button is on the motion here; a button pressed 150 ms late leaves 0.05 g of the
// stroke itself in the rest before, which is flagged too: the seed's δt0 made visible.
void TestStrokeEstimator::movementDuringARestIsFlagged_data()
{
    QTest::addColumn<Preset>("preset");
    QTest::newRow("thesis") << Preset::Thesis;
    QTest::newRow("improved on button segmentation") << Preset::Improved;
}

void TestStrokeEstimator::movementDuringARestIsFlagged()
{
    QFETCH(Preset, preset);
    PipelineSettings settings = accelnav::dsp::presetSettings(preset);
    settings.segmentation = accelnav::dsp::SegmentationMode::Button;
    StrokeSpec onTime;
    onTime.pressLagSamples = 0;
    onTime.releaseLagSamples = 0;
    const StrokeResult still = StrokeEstimator(settings).estimate(strokeWindow(onTime), 0);
    QVERIFY2(!hasWarning(still, FindingCode::MovedDuringRest), qPrintable(warningList(still)));

    StrokeWindow knocked = strokeWindow(onTime);
    for (std::size_t k = 60; k < 72; ++k)
        knocked.samples[k].accelG += Vec3(0.1, 0.0, 0.0);
    const StrokeResult r = StrokeEstimator(settings).estimate(knocked, 0);
    QVERIFY2(hasWarning(r, FindingCode::MovedDuringRest), qPrintable(warningList(r)));

    const StrokeResult late = StrokeEstimator(settings).estimate(strokeWindow(StrokeSpec{}), 0);
    QVERIFY2(hasWarning(late, FindingCode::MovedDuringRest), qPrintable(warningList(late)));
}

void TestStrokeEstimator::stillWindowFailsRefinement()
{
    StrokeSpec spec;
    spec.lengthM = 0.0;
    const StrokeResult r = StrokeEstimator(accelnav::dsp::presetSettings(Preset::Improved)).estimate(strokeWindow(spec), 0);
    QVERIFY2(hasWarning(r, FindingCode::NotRefined), qPrintable(warningList(r)));
    QVERIFY(r.distanceCm() < 1e-6);
}

void TestStrokeEstimator::keepTracesFillsConsistentTraces()
{
    PipelineSettings settings = accelnav::dsp::presetSettings(Preset::Improved);
    settings.keepTraces = true;
    const StrokeWindow w = strokeWindow(StrokeSpec{});
    const StrokeResult r = StrokeEstimator(settings).estimate(w, 0);
    const accelnav::dsp::StrokeTraces& tr = r.traces;
    const std::size_t n = w.samples.size();
    const std::size_t m = r.positionNavM.size();
    QCOMPARE(tr.tS.size(), n);
    QCOMPARE(tr.accelBodyG.size(), n);
    QCOMPARE(tr.accelFilteredG.size(), n);
    QCOMPARE(tr.tiltSample.size(), n);
    QCOMPARE(tr.tiltEstimate.size(), n);
    QCOMPARE(tr.accelNavMs2.size(), n);
    QCOMPARE(tr.velocityRawMps.size(), m);
    QCOMPARE(tr.accelCompensatedMs2.size(), m);
    QCOMPARE(tr.velocityMps.size(), m);
    QCOMPARE(r.trajectoryTS.size(), m);

    std::vector<Vec3> body(n);
    for (std::size_t k = 0; k < n; ++k) {
        QCOMPARE(tr.tS[k], w.samples[k].tS);
        QCOMPARE(tr.accelBodyG[k], w.samples[k].accelG);
        body[k] = w.samples[k].accelG;
    }
    std::vector<Vec3> filtered;
    accelnav::dsp::FirFilter(settings.lowPass).filterZeroDelay(body, filtered);
    for (std::size_t k = 0; k < n; ++k) {
        QVERIFY((tr.accelFilteredG[k] - filtered[k]).cwiseAbs().maxCoeff() < 1e-15);
        const Tilt t = accelnav::dsp::tiltFromGravity(tr.accelFilteredG[k]);
        QVERIFY(t.rollRad == tr.tiltSample[k].rollRad && t.pitchRad == tr.tiltSample[k].pitchRad);
    }
    // The trajectory is the compensated velocity integrated once more with the same rule,
    // and that velocity ends where it started (ZVC).
    std::vector<Vec3> position;
    accelnav::dsp::Integrator integrator({settings.integrator, kRateHz});
    integrator.integrate(tr.velocityMps, position);
    for (std::size_t k = 0; k < m; ++k)
        QVERIFY((position[k] - r.positionNavM[k]).cwiseAbs().maxCoeff() < 1e-15);
    QVERIFY((tr.velocityMps.back() - tr.velocityMps.front()).norm() < 1e-12);
    // The traces' time base lines up with the trajectory's.
    const auto offset = static_cast<std::size_t>(std::lround((r.startS - tr.tS.front()) / kT));
    QCOMPARE(tr.tS[offset], r.trajectoryTS.front());
}

void TestStrokeEstimator::tracesStayEmptyByDefault()
{
    const StrokeResult r = StrokeEstimator(accelnav::dsp::presetSettings(Preset::Improved)).estimate(strokeWindow(StrokeSpec{}), 0);
    QVERIFY(r.traces.tS.empty() && r.traces.accelBodyG.empty() && r.traces.accelNavMs2.empty() && r.traces.velocityMps.empty());
    QVERIFY(!r.positionNavM.empty());
}

QTEST_APPLESS_MAIN(TestStrokeEstimator)
#include "tst_stroke_estimator.moc"
