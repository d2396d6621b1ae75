// Unit tests of the windowed-sinc low-pass (seed §3.3.2; docs/pipeline.md §4): order 20, 10 Hz
// at 120 Hz, Hamming window.

#include "dsp/fir_filter.h"

#include <QTest>

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>
#include <vector>

using accelnav::dsp::FirFilter;
using accelnav::dsp::FirWindow;
using accelnav::dsp::Vec3;

namespace {

constexpr double kRateHz = 120.0;

double decibels(double gain)
{
    return 20.0 * std::log10(gain);
}

/// H(e^{jω}) straight from the taps, independent of FirFilter::magnitudeAt.
std::complex<double> response(const std::vector<double>& taps, double frequencyHz)
{
    const double w = 2.0 * std::numbers::pi * frequencyHz / kRateHz;
    std::complex<double> h = 0.0;
    for (std::size_t n = 0; n < taps.size(); ++n)
        h += taps[n] * std::polar(1.0, -w * static_cast<double>(n));
    return h;
}

} // namespace

class TestFirFilter final : public QObject {
    Q_OBJECT

private slots:
    void stopBandIsBelowMinus45DbFrom20HzToNyquist();
    void dcGainIsExactlyOne_data();
    void dcGainIsExactlyOne();
    void passBandIsFlatAtStrokeFrequencies_data();
    void passBandIsFlatAtStrokeFrequencies();
    void cutOffIsAtHalfAmplitude();
    void tapsAreSymmetric();
    void phaseIsLinearWithTenSamplesOfDelay();
    void zeroDelayFilteringKeepsASlowSinusoidInPhase();
    void streamingDelaysAStepByTheGroupDelay();
    void constantInputPassesUnchanged();
    void resetPrimesTheHistoryAgain();
    void badDesignsAreRefusedWithoutThrowing_data();
    void badDesignsAreRefusedWithoutThrowing();
};

void TestFirFilter::stopBandIsBelowMinus45DbFrom20HzToNyquist()
{
    const FirFilter filter;
    double worstDb = -1000.0;
    double worstHz = 0.0;
    // 1 mHz steps: the lobes of a 21-tap filter are ≈ 6 Hz wide.
    for (int i = 0; i <= 40000; ++i) {
        const double f = 20.0 + 0.001 * i;
        const double db = decibels(std::max(filter.magnitudeAt(f), 1e-300));
        if (db > worstDb) {
            worstDb = db;
            worstHz = f;
        }
    }
    qInfo("worst stop-band attenuation: %.2f dB at %.3f Hz", worstDb, worstHz);
    QVERIFY2(worstDb < -45.0, qPrintable(QStringLiteral("%1 dB at %2 Hz").arg(worstDb).arg(worstHz)));
    // magnitudeAt agrees with the response computed here from the taps.
    for (double f : {0.0, 3.0, 10.0, 20.0, 37.5, 60.0})
        QVERIFY(std::abs(filter.magnitudeAt(f) - std::abs(response(filter.taps(), f))) < 1e-14);
}

void TestFirFilter::dcGainIsExactlyOne_data()
{
    QTest::addColumn<int>("window");
    QTest::addColumn<int>("order");
    QTest::newRow("hamming 20") << static_cast<int>(FirWindow::Hamming) << 20;
    QTest::newRow("hann 20") << static_cast<int>(FirWindow::Hann) << 20;
    QTest::newRow("blackman 30") << static_cast<int>(FirWindow::Blackman) << 30;
    QTest::newRow("rectangular 8") << static_cast<int>(FirWindow::Rectangular) << 8;
}

void TestFirFilter::dcGainIsExactlyOne()
{
    QFETCH(int, window);
    QFETCH(int, order);
    FirFilter::Settings s;
    s.window = static_cast<FirWindow>(window);
    s.order = order;
    const FirFilter filter(s);
    QCOMPARE(filter.taps().size(), static_cast<std::size_t>(order + 1));
    double sum = 0.0;
    for (double t : filter.taps())
        sum += t;
    QVERIFY(std::abs(sum - 1.0) < 1e-12);
    QVERIFY(std::abs(filter.magnitudeAt(0.0) - 1.0) < 1e-12);
}

// A 0.57 s minimum-jerk stroke carries its energy below ≈ 3 Hz; it must pass within
// a few per cent. Nothing passes with gain above 1 (no ringing overshoot in the band).
void TestFirFilter::passBandIsFlatAtStrokeFrequencies_data()
{
    QTest::addColumn<double>("frequencyHz");
    QTest::addColumn<double>("maxLossDb");
    QTest::newRow("0.5 Hz") << 0.5 << 0.02;
    QTest::newRow("1 Hz") << 1.0 << 0.05;
    QTest::newRow("2 Hz") << 2.0 << 0.2;
    QTest::newRow("3 Hz") << 3.0 << 0.4;
}

void TestFirFilter::passBandIsFlatAtStrokeFrequencies()
{
    QFETCH(double, frequencyHz);
    QFETCH(double, maxLossDb);
    const FirFilter filter;
    const double db = decibels(filter.magnitudeAt(frequencyHz));
    QVERIFY2(db > -maxLossDb && db <= 1e-12, qPrintable(QString::number(db)));
}

// A windowed sinc with unit DC gain crosses half amplitude (−6.02 dB) at its cut-off;
// the window's smoothing moves that by a fraction of a dB.
void TestFirFilter::cutOffIsAtHalfAmplitude()
{
    const FirFilter filter;
    QVERIFY(std::abs(decibels(filter.magnitudeAt(10.0)) - decibels(0.5)) < 0.3);
}

void TestFirFilter::tapsAreSymmetric()
{
    const FirFilter filter;
    const std::vector<double>& h = filter.taps();
    QCOMPARE(h.size(), std::size_t{21});
    for (std::size_t n = 0; n < h.size(); ++n)
        QVERIFY(std::abs(h[n] - h[h.size() - 1 - n]) < 1e-15);
    // The centre tap is the largest: a low-pass, not a band-pass.
    for (std::size_t n = 0; n < h.size(); ++n)
        QVERIFY(h[n] <= h[10]);
}

// Symmetric taps make H(e^{jω})·e^{jω·10} real: the phase is exactly −10ω, 10 samples.
void TestFirFilter::phaseIsLinearWithTenSamplesOfDelay()
{
    const FirFilter filter;
    QCOMPARE(filter.diagnostics().groupDelaySamples, 10);
    QVERIFY(std::abs(filter.diagnostics().groupDelayS - 10.0 / kRateHz) < 1e-15);
    for (double f = 0.25; f < 60.0; f += 0.25) {
        const double w = 2.0 * std::numbers::pi * f / kRateHz;
        const std::complex<double> zeroPhase = response(filter.taps(), f) * std::polar(1.0, 10.0 * w);
        QVERIFY2(std::abs(zeroPhase.imag()) < 1e-14, qPrintable(QString::number(f)));
    }
}

// Offline, the compensated output of a 1 Hz sinusoid is the input times the (real)
// zero-phase gain A(1 Hz): no phase shift at all, away from the 10 held edge samples.
void TestFirFilter::zeroDelayFilteringKeepsASlowSinusoidInPhase()
{
    const FirFilter filter;
    const double w = 2.0 * std::numbers::pi * 1.0 / kRateHz;
    const double gain = (response(filter.taps(), 1.0) * std::polar(1.0, 10.0 * w)).real();
    std::vector<Vec3> in(480);
    for (std::size_t k = 0; k < in.size(); ++k) {
        const double phase = w * static_cast<double>(k);
        in[k] = Vec3(std::sin(phase), std::cos(phase), 1.0 + 0.2 * std::sin(phase + 0.4));
    }
    std::vector<Vec3> out;
    filter.filterZeroDelay(in, out);
    QCOMPARE(out.size(), in.size());
    for (std::size_t k = 10; k + 10 < in.size(); ++k) {
        const Vec3 expected(gain * in[k].x(), gain * in[k].y(), 1.0 + gain * (in[k].z() - 1.0));
        QVERIFY2((out[k] - expected).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(k)));
    }
    // The phase of the output fitted against sin(ωk) over three whole periods (k = 60…419).
    double sumSin = 0.0;
    double sumCos = 0.0;
    for (std::size_t k = 60; k < 420; ++k) {
        const double phase = w * static_cast<double>(k);
        sumSin += out[k].x() * std::sin(phase);
        sumCos += out[k].x() * std::cos(phase);
    }
    QVERIFY(std::abs(std::atan2(sumCos, sumSin)) < 1e-12);
    QVERIFY(gain > 0.99 && gain < 1.0);
}

// Streaming: y_k = Σ h_j x_{k−j}. A step at k = 50 (0 → 1) gives a response that is
// antisymmetric about 59.5 — the step's own midpoint 49.5 moved by exactly 10 samples —
// and the streaming output equals the compensated offline output shifted by 10.
void TestFirFilter::streamingDelaysAStepByTheGroupDelay()
{
    FirFilter filter;
    std::vector<Vec3> in(150, Vec3::Zero());
    for (std::size_t k = 50; k < in.size(); ++k)
        in[k] = Vec3(1.0, -2.0, 0.5);
    std::vector<Vec3> streamed(in.size());
    for (std::size_t k = 0; k < in.size(); ++k)
        streamed[k] = filter.update(in[k]);
    std::vector<Vec3> offline;
    filter.filterZeroDelay(in, offline);

    for (std::size_t k = 0; k < 50; ++k)
        QCOMPARE(streamed[k], Vec3::Zero());
    for (std::size_t m = 0; m <= 10; ++m) {
        const double s = streamed[60 + m].x() + streamed[59 - m].x();
        QVERIFY2(std::abs(s - 1.0) < 1e-12, qPrintable(QString::number(m)));
    }
    for (std::size_t k = 70; k < in.size(); ++k)
        QVERIFY((streamed[k] - in[k]).cwiseAbs().maxCoeff() < 1e-12);
    for (std::size_t k = 10; k < in.size(); ++k)
        QVERIFY2((streamed[k] - offline[k - 10]).cwiseAbs().maxCoeff() < 1e-15, qPrintable(QString::number(k)));
}

void TestFirFilter::constantInputPassesUnchanged()
{
    FirFilter filter;
    const Vec3 still(0.0523, -0.0348, 0.9980);   // a still sensor tilted by a few degrees, g
    for (int k = 0; k < 60; ++k)
        QVERIFY((filter.update(still) - still).cwiseAbs().maxCoeff() < 1e-15);
    std::vector<Vec3> out;
    filter.filterZeroDelay(std::vector<Vec3>(40, still), out);
    QCOMPARE(out.size(), std::size_t{40});
    for (const Vec3& y : out)
        QVERIFY((y - still).cwiseAbs().maxCoeff() < 1e-15);
    filter.filterZeroDelay({}, out);
    QVERIFY(out.empty());
}

void TestFirFilter::resetPrimesTheHistoryAgain()
{
    FirFilter filter;
    for (int k = 0; k < 30; ++k)
        (void)filter.update(Vec3(5.0, 5.0, 5.0));
    filter.reset();
    const Vec3 still(0.0, 0.0, 1.0);
    QVERIFY((filter.update(still) - still).cwiseAbs().maxCoeff() < 1e-15);
}

void TestFirFilter::badDesignsAreRefusedWithoutThrowing_data()
{
    QTest::addColumn<int>("order");
    QTest::addColumn<double>("cutoffHz");
    QTest::addColumn<bool>("fitToRateRescues");   // the constructor lowers the cut-off below Nyquist
    QTest::newRow("odd order") << 21 << 10.0 << false;
    QTest::newRow("order 0") << 0 << 10.0 << false;
    QTest::newRow("negative order") << -4 << 10.0 << false;
    QTest::newRow("cut-off 0") << 20 << 0.0 << false;
    QTest::newRow("cut-off at Nyquist") << 20 << 60.0 << true;
    QTest::newRow("cut-off NaN") << 20 << std::nan("") << true;
}

void TestFirFilter::badDesignsAreRefusedWithoutThrowing()
{
    QFETCH(int, order);
    QFETCH(double, cutoffHz);
    FirFilter::Settings s;
    s.order = order;
    s.cutoffHz = cutoffHz;
    const std::optional<accelnav::dsp::Finding> refusal = FirFilter::check(s);
    QVERIFY(refusal);
    QVERIFY(refusal->code == accelnav::dsp::FindingCode::FirDesignRefused);
    QVERIFY2(refusal->message.rfind("FIR ", 0) == 0, refusal->message.c_str());
    // Nothing throws: the refused design passes its input unchanged, without delay; a filter
    // whose cut-off fitToRate brings below Nyquist is the order-20 design.
    QFETCH(bool, fitToRateRescues);
    QCOMPARE(FirFilter::design(s), std::vector<double>{1.0});
    QCOMPARE(!FirFilter::check(FirFilter::fitToRate(s)), fitToRateRescues);
    FirFilter filter(s);
    QCOMPARE(filter.diagnostics().groupDelaySamples, fitToRateRescues ? 10 : 0);
    if (!fitToRateRescues) {
        const Vec3 x(0.25, -0.5, 1.0);
        QCOMPARE(filter.update(x), x);
        QCOMPARE(filter.update(Vec3(1.0, 2.0, 3.0)), Vec3(1.0, 2.0, 3.0));
    }
    s.order = 20;
    s.cutoffHz = 10.0;
    QVERIFY(!FirFilter::check(s));
}

QTEST_APPLESS_MAIN(TestFirFilter)
#include "tst_fir_filter.moc"
