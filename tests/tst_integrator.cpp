// Unit tests of the digital integrators (seed §2.2.5, §3.8; docs/pipeline.md §7). Every expected
// value is what the recursion gives from rest (x and y zero before k = 0), derived by
// hand in the comments.

#include "dsp/integrator.h"

#include <QList>
#include <QTest>

#include <cmath>
#include <functional>
#include <vector>

using accelnav::dsp::Integrator;
using accelnav::dsp::IntegratorKind;
using accelnav::dsp::Vec3;

Q_DECLARE_METATYPE(accelnav::dsp::IntegratorKind)

namespace {

constexpr double kRateHz = 120.0;
constexpr double kT = 1.0 / kRateHz;

const std::vector<IntegratorKind> kAllKinds = {
    IntegratorKind::RunningSum, IntegratorKind::Trapezoid,        IntegratorKind::Simpson13,
    IntegratorKind::Simpson38,  IntegratorKind::Simpson13Printed, IntegratorKind::Simpson38Printed,
};

/// Integrates x(t_k) for k = 0..count−1 on the x axis, from rest.
std::vector<double> integrateScalar(IntegratorKind kind, double rateHz, std::size_t count,
                                    const std::function<double(double)>& x)
{
    Integrator integrator({kind, rateHz});
    std::vector<double> y(count);
    for (std::size_t k = 0; k < count; ++k)
        y[k] = integrator.update(Vec3(x(static_cast<double>(k) / rateHz), 0.0, 0.0)).x();
    return y;
}

} // namespace

class TestIntegrator final : public QObject {
    Q_OBJECT

private slots:
    void responseFromRestFollowsTheRecursion_data();
    void responseFromRestFollowsTheRecursion();
    void simpsonRulesAreExactOnCubicsAtTheirPanelEnds_data();
    void simpsonRulesAreExactOnCubicsAtTheirPanelEnds();
    void simpsonRulesMissQuarticsByTheirErrorTerm_data();
    void simpsonRulesMissQuarticsByTheirErrorTerm();
    void printedSimpson13LosesFivePercentPerIntegration();
    void printedSimpson38IsTrapezoidFollowedByTwoSampleMean();
    void dcGainMatchesTheLongRunSlope_data();
    void dcGainMatchesTheLongRunSlope();
    void axesAreIndependentAndIntegrateStartsFromRest();
    void kindNamesRoundTrip();
    void unknownKindNamesAreRejected();
};

// Normalised response y_k / T^m (m = 1 for the step x = 1, m = 2 for the ramp x = t):
// startUp[k] for the first startUp.size() samples, then q·k²/2 + l·k + periodic[k mod p].
void TestIntegrator::responseFromRestFollowsTheRecursion_data()
{
    QTest::addColumn<IntegratorKind>("kind");
    QTest::addColumn<bool>("ramp");
    QTest::addColumn<double>("q");
    QTest::addColumn<double>("l");
    QTest::addColumn<QList<double>>("periodic");
    QTest::addColumn<QList<double>>("startUp");

    // Step x_k = 1.
    // running sum: y_k = T(k + 1).
    QTest::newRow("running-sum step") << IntegratorKind::RunningSum << false << 0.0 << 1.0 << QList<double>{1.0} << QList<double>{};
    // trapezoid: y_0 = T/2 (x_{−1} = 0), then +T per sample: T(k + ½).
    QTest::newRow("trapezoid step") << IntegratorKind::Trapezoid << false << 0.0 << 1.0 << QList<double>{0.5} << QList<double>{};
    // Simpson 1/3: y_0 = T/3, y_1 = 5T/3, then +2T every two samples: T(k + ⅓) even, T(k + ⅔) odd.
    QTest::newRow("simpson13 step") << IntegratorKind::Simpson13 << false << 0.0 << 1.0
                                    << QList<double>{1.0 / 3.0, 2.0 / 3.0} << QList<double>{};
    // Simpson 3/8: y_0 = 3T/8, y_1 = 12T/8, y_2 = 21T/8, then +3T every three samples.
    QTest::newRow("simpson38 step") << IntegratorKind::Simpson38 << false << 0.0 << 1.0
                                    << QList<double>{3.0 / 8.0, 0.5, 5.0 / 8.0} << QList<double>{};
    // printed 1/3: y_0 = 0.3T, y_1 = 1.6T, then +1.9T every two samples (slope 0.95·T).
    QTest::newRow("simpson13-printed step") << IntegratorKind::Simpson13Printed << false << 0.0 << 0.95
                                            << QList<double>{0.3, 0.65} << QList<double>{};
    // printed 3/8: y_0 = 0.25T, y_1 = T, y_2 = 2T, then +2T every two samples: y_k = kT for k ≥ 1.
    QTest::newRow("simpson38-printed step") << IntegratorKind::Simpson38Printed << false << 0.0 << 1.0
                                            << QList<double>{0.0} << QList<double>{0.25};

    // Ramp x_k = t_k = kT; the true integral is k²T²/2.
    // running sum: T²·Σ j = T²k(k + 1)/2, half a sample early.
    QTest::newRow("running-sum ramp") << IntegratorKind::RunningSum << true << 1.0 << 0.5 << QList<double>{0.0} << QList<double>{};
    // trapezoid: exact on a ramp that starts from zero.
    QTest::newRow("trapezoid ramp") << IntegratorKind::Trapezoid << true << 1.0 << 0.0 << QList<double>{0.0} << QList<double>{};
    // Simpson 1/3: exact at even k; at odd k y_1 = T²/3 instead of T²/2, so −T²/6.
    QTest::newRow("simpson13 ramp") << IntegratorKind::Simpson13 << true << 1.0 << 0.0
                                    << QList<double>{0.0, -1.0 / 6.0} << QList<double>{};
    // Simpson 3/8: exact at k ≡ 0 (mod 3); y_1 = 3T²/8 and y_2 = 15T²/8 carry −T²/8.
    QTest::newRow("simpson38 ramp") << IntegratorKind::Simpson38 << true << 1.0 << 0.0
                                    << QList<double>{0.0, -1.0 / 8.0, -1.0 / 8.0} << QList<double>{};
    // printed 1/3: increments 1.9T²(k − 1) instead of 2T²(k − 1): 0.95·k²T²/2 at even k,
    // y_1 = 0.3T² so 0.95·k²T²/2 − 0.175T² at odd k.
    QTest::newRow("simpson13-printed ramp") << IntegratorKind::Simpson13Printed << true << 0.95 << 0.0
                                            << QList<double>{0.0, -0.175} << QList<double>{};
    // printed 3/8 = mean of two trapezoid outputs: T²(k² + (k − 1)²)/4 for k ≥ 1, y_0 = 0.
    QTest::newRow("simpson38-printed ramp") << IntegratorKind::Simpson38Printed << true << 1.0 << -0.5
                                            << QList<double>{0.25} << QList<double>{0.0};
}

void TestIntegrator::responseFromRestFollowsTheRecursion()
{
    QFETCH(IntegratorKind, kind);
    QFETCH(bool, ramp);
    QFETCH(double, q);
    QFETCH(double, l);
    QFETCH(QList<double>, periodic);
    QFETCH(QList<double>, startUp);

    constexpr std::size_t kCount = 240;
    const std::vector<double> y = integrateScalar(kind, kRateHz, kCount, [ramp](double tS) { return ramp ? tS : 1.0; });
    const double unit = ramp ? kT * kT : kT;
    for (std::size_t k = 0; k < kCount; ++k) {
        const auto kd = static_cast<double>(k);
        const double expected = k < static_cast<std::size_t>(startUp.size())
            ? startUp[static_cast<qsizetype>(k)]
            : q * kd * kd / 2.0 + l * kd + periodic[static_cast<qsizetype>(k % static_cast<std::size_t>(periodic.size()))];
        // Rounding only: 1e-12 of the largest normalised value (≈ k²/2 ≈ 3e4).
        const double tolerance = 1e-12 * (1.0 + kd * kd);
        if (std::abs(y[k] / unit - expected) > tolerance)
            QFAIL(qPrintable(QStringLiteral("k = %1: y/T^m = %2, expected %3")
                                 .arg(k).arg(y[k] / unit, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    }
}

// For any polynomial p of degree ≤ 3 with antiderivative P (P(0) = 0), each Simpson
// step adds the exact integral over its panel once the panel lies on p, so from rest:
//   1/3: y_k = T/3·p(0) + P(kT) for even k,  T/3·(p(T) + 4p(0)) + P(kT) − P(T) for odd k;
//   3/8: y_k = y_r + P(kT) − P(rT) with r = k mod 3 and the start-up values
//        y_0 = 3T/8·p(0), y_1 = 3T/8·(p(T) + 3p(0)), y_2 = 3T/8·(p(2T) + 3p(T) + 3p(0)).
// With p(0) = 0 the rule is exact, y_k = P(kT), at the panel ends (even k; k ≡ 0 mod 3).
void TestIntegrator::simpsonRulesAreExactOnCubicsAtTheirPanelEnds_data()
{
    QTest::addColumn<IntegratorKind>("kind");
    QTest::addColumn<double>("p0");
    QTest::newRow("simpson13 cubic") << IntegratorKind::Simpson13 << 0.7;
    QTest::newRow("simpson13 cubic through 0") << IntegratorKind::Simpson13 << 0.0;
    QTest::newRow("simpson38 cubic") << IntegratorKind::Simpson38 << 0.7;
    QTest::newRow("simpson38 cubic through 0") << IntegratorKind::Simpson38 << 0.0;
}

void TestIntegrator::simpsonRulesAreExactOnCubicsAtTheirPanelEnds()
{
    QFETCH(IntegratorKind, kind);
    QFETCH(double, p0);

    constexpr double kRate = 10.0;   // T = 0.1 s keeps T⁴ terms visible against rounding
    constexpr double t = 1.0 / kRate;
    const auto p = [p0](double x) { return p0 - 1.3 * x + 2.1 * x * x + 4.0 * x * x * x; };
    const auto bigP = [p0](double x) { return p0 * x - 0.65 * x * x + 0.7 * x * x * x + x * x * x * x; };
    constexpr std::size_t kCount = 61;
    const std::vector<double> y = integrateScalar(kind, kRate, kCount, p);

    const bool third = kind == IntegratorKind::Simpson13;
    const std::size_t period = third ? 2 : 3;
    std::vector<double> start;
    if (third)
        start = {t / 3.0 * p(0.0), t / 3.0 * (p(t) + 4.0 * p(0.0))};
    else
        start = {3.0 * t / 8.0 * p(0.0), 3.0 * t / 8.0 * (p(t) + 3.0 * p(0.0)),
                 3.0 * t / 8.0 * (p(2.0 * t) + 3.0 * p(t) + 3.0 * p(0.0))};
    for (std::size_t k = 0; k < kCount; ++k) {
        const std::size_t r = k % period;
        const double kt = static_cast<double>(k) * t;
        const double expected = start[r] + bigP(kt) - bigP(static_cast<double>(r) * t);
        QVERIFY2(std::abs(y[k] - expected) < 1e-12 * (1.0 + std::abs(expected)),
                 qPrintable(QStringLiteral("k = %1: %2 vs %3").arg(k).arg(y[k], 0, 'g', 17).arg(expected, 0, 'g', 17)));
        if (p0 == 0.0 && r == 0)
            QVERIFY(std::abs(y[k] - bigP(kt)) < 1e-12 * (1.0 + std::abs(bigP(kt))));
    }
}

// x = t⁴ is one degree too many: each 1/3 panel overshoots by h⁵·f''''/90 = 4T⁵/15 and
// each 3/8 panel by 3h⁵·f''''/80 = 9T⁵/10, so at the panel ends y_k − (kT)⁵/5 is
// 2kT⁵/15 (1/3) or 3kT⁵/10 (3/8).
void TestIntegrator::simpsonRulesMissQuarticsByTheirErrorTerm_data()
{
    QTest::addColumn<IntegratorKind>("kind");
    QTest::addColumn<double>("errorPerSampleT5");
    QTest::newRow("simpson13") << IntegratorKind::Simpson13 << 2.0 / 15.0;
    QTest::newRow("simpson38") << IntegratorKind::Simpson38 << 3.0 / 10.0;
}

void TestIntegrator::simpsonRulesMissQuarticsByTheirErrorTerm()
{
    QFETCH(IntegratorKind, kind);
    QFETCH(double, errorPerSampleT5);

    constexpr double kRate = 10.0;
    constexpr double t = 1.0 / kRate;
    constexpr std::size_t kCount = 61;
    const std::vector<double> y = integrateScalar(kind, kRate, kCount, [](double x) { return x * x * x * x; });
    const std::size_t period = kind == IntegratorKind::Simpson13 ? 2 : 3;
    for (std::size_t k = period; k < kCount; k += period) {
        const double kt = static_cast<double>(k) * t;
        const double error = y[k] - std::pow(kt, 5.0) / 5.0;
        const double expected = errorPerSampleT5 * static_cast<double>(k) * std::pow(t, 5.0);
        // y reaches (6 s)⁵/5 ≈ 1.6e3: rounding stays below 1e-9 absolute, the error term is ≥ 1e-6.
        QVERIFY2(std::abs(error - expected) < 1e-9,
                 qPrintable(QStringLiteral("k = %1: error %2, expected %3").arg(k).arg(error).arg(expected)));
    }
}

// seed eq. 2.25 as printed: (0.3 + 1.3 + 0.3)/2 = 0.95 per sample for a constant input,
// so one integration loses 5 % and a double integration 1 − 0.95² = 9.75 %.
void TestIntegrator::printedSimpson13LosesFivePercentPerIntegration()
{
    QCOMPARE(Integrator::dcGain(IntegratorKind::Simpson13Printed), 0.95);

    Integrator velocity({IntegratorKind::Simpson13Printed, kRateHz});
    Integrator position({IntegratorKind::Simpson13Printed, kRateHz});
    constexpr std::size_t kCount = 2400;
    std::vector<double> v(kCount);
    std::vector<double> p(kCount);
    for (std::size_t k = 0; k < kCount; ++k) {
        v[k] = velocity.update(Vec3(1.0, 0.0, 0.0)).x();
        p[k] = position.update(Vec3(v[k], 0.0, 0.0)).x();
    }
    for (std::size_t k = 2; k < kCount; ++k)
        QVERIFY(std::abs((v[k] - v[k - 2]) / (2.0 * kT) - 0.95) < 1e-9);
    // Position: 0.95²·t²/2 plus terms linear in k, so the ratio approaches 0.9025 as 1/k
    // (the offsets are below 1 sample: |ratio − 0.9025| < 2/k ≈ 1e-3 at k = 2399).
    const double tS = static_cast<double>(kCount - 1) * kT;
    const double ratio = p.back() / (tS * tS / 2.0);
    QVERIFY2(std::abs(ratio - 0.95 * 0.95) < 2.0 / static_cast<double>(kCount - 1), qPrintable(QString::number(ratio, 'g', 10)));
}

// seed eq. 2.27 as printed: T(0.25 + 0.75z⁻¹ + 0.75z⁻² + 0.25z⁻³)/(1 − z⁻²)
// = T/4·(1 + z⁻¹)³ / ((1 − z⁻¹)(1 + z⁻¹)) = [T/2·(1 + z⁻¹)/(1 − z⁻¹)]·[(1 + z⁻¹)/2]:
// the trapezoid followed by the mean of two successive outputs, half a sample late.
void TestIntegrator::printedSimpson38IsTrapezoidFollowedByTwoSampleMean()
{
    Integrator printed({IntegratorKind::Simpson38Printed, kRateHz});
    Integrator trapezoid({IntegratorKind::Trapezoid, kRateHz});
    Vec3 previousTrapezoid = Vec3::Zero();
    for (int k = 0; k < 500; ++k) {
        const double tS = k * kT;
        const Vec3 x(std::sin(7.0 * tS) + 0.3 * std::cos(31.0 * tS), std::sin(0.37 * k * k), 1.0 - 0.01 * k);
        const Vec3 yPrinted = printed.update(x);
        const Vec3 yTrapezoid = trapezoid.update(x);
        const Vec3 expected = (yTrapezoid + previousTrapezoid) / 2.0;
        QVERIFY2((yPrinted - expected).cwiseAbs().maxCoeff() < 1e-12, qPrintable(QString::number(k)));
        previousTrapezoid = yTrapezoid;
    }
    QCOMPARE(Integrator::dcGain(IntegratorKind::Simpson38Printed), 1.0);
}

void TestIntegrator::dcGainMatchesTheLongRunSlope_data()
{
    QTest::addColumn<IntegratorKind>("kind");
    for (IntegratorKind kind : kAllKinds)
        QTest::newRow(accelnav::dsp::toString(kind)) << kind;
}

void TestIntegrator::dcGainMatchesTheLongRunSlope()
{
    QFETCH(IntegratorKind, kind);
    const std::vector<double> y = integrateScalar(kind, kRateHz, 120, [](double) { return 1.0; });
    // Six samples span whole periods of both the two- and the three-step recursions.
    for (std::size_t k = 10; k < y.size(); ++k)
        QVERIFY(std::abs((y[k] - y[k - 6]) / (6.0 * kT) - Integrator::dcGain(kind)) < 1e-10);
    const double expected = kind == IntegratorKind::Simpson13Printed ? 0.95 : 1.0;
    QCOMPARE(Integrator::dcGain(kind), expected);
}

void TestIntegrator::axesAreIndependentAndIntegrateStartsFromRest()
{
    std::vector<Vec3> in(100);
    for (std::size_t k = 0; k < in.size(); ++k) {
        const double s = std::sin(0.2 * static_cast<double>(k));
        in[k] = Vec3(s, -2.0 * s, 0.5 * s + 0.0);
    }
    for (IntegratorKind kind : kAllKinds) {
        Integrator integrator({kind, kRateHz});
        std::vector<Vec3> first;
        std::vector<Vec3> second;
        integrator.integrate(in, first);
        integrator.integrate(in, second);   // must reset: the same output again
        QCOMPARE(first.size(), in.size());
        integrator.reset();
        for (std::size_t k = 0; k < in.size(); ++k) {
            const Vec3 y = integrator.update(in[k]);
            QCOMPARE(second[k], first[k]);
            QCOMPARE(y, first[k]);
            QVERIFY(std::abs(first[k].y() + 2.0 * first[k].x()) < 1e-14);
            QVERIFY(std::abs(first[k].z() - 0.5 * first[k].x()) < 1e-14);
        }
    }
}

void TestIntegrator::kindNamesRoundTrip()
{
    const QStringList names = {"running-sum", "trapezoid", "simpson13", "simpson38", "simpson13-printed", "simpson38-printed"};
    for (std::size_t i = 0; i < kAllKinds.size(); ++i) {
        QCOMPARE(QString::fromLatin1(accelnav::dsp::toString(kAllKinds[i])), names[static_cast<qsizetype>(i)]);
        IntegratorKind parsed = IntegratorKind::RunningSum;
        QVERIFY(accelnav::dsp::parseIntegratorKind(accelnav::dsp::toString(kAllKinds[i]), parsed));
        QCOMPARE(parsed, kAllKinds[i]);
    }
}

void TestIntegrator::unknownKindNamesAreRejected()
{
    for (const char* text : {"", "Trapezoid", "simpson", "simpson13 ", "simpson-13", "rk4"}) {
        IntegratorKind parsed = IntegratorKind::Simpson38;
        QVERIFY2(!accelnav::dsp::parseIntegratorKind(text, parsed), text);
        QCOMPARE(parsed, IntegratorKind::Simpson38);   // untouched on failure
    }
}

QTEST_APPLESS_MAIN(TestIntegrator)
#include "tst_integrator.moc"
