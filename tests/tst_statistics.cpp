// Unit tests of the one set of small statistics (dsp/statistics.h): the median's
// definition for even counts, the percentile's interpolation between ranks, the per-axis
// mean and sample standard deviation of readings, and the median sample period.

#include "dsp/statistics.h"

#include <QTest>

#include <cmath>
#include <span>
#include <vector>

using accelnav::dsp::Sample;
using accelnav::dsp::Vec3;

class TestStatistics final : public QObject {
    Q_OBJECT

private slots:
    void medianOfAnEvenCountIsTheMeanOfTheTwoMiddles();
    void percentileInterpolatesBetweenRanks_data();
    void percentileInterpolatesBetweenRanks();
    void percentileFiftyIsTheMedian();
    void readingsGiveThePerAxisSampleStandardDeviation();
    void medianSamplePeriodSkipsStepsThatDoNotGoForward();
    void thePeriodOfRoundedStepsIsTheirMeanWithoutTheLostRows();
};

void TestStatistics::medianOfAnEvenCountIsTheMeanOfTheTwoMiddles()
{
    QCOMPARE(accelnav::dsp::median({4.0, 1.0, 3.0, 2.0}), 2.5);
    QCOMPARE(accelnav::dsp::median({5.0, 1.0, 3.0}), 3.0);
    QCOMPARE(accelnav::dsp::median({}), 0.0);
}

void TestStatistics::percentileInterpolatesBetweenRanks_data()
{
    QTest::addColumn<double>("percent");
    QTest::addColumn<double>("expected");
    // Values 10, 20, 30, 40, 50: rank = percent / 100 · 4, as numpy.percentile's default.
    QTest::newRow("0 %") << 0.0 << 10.0;
    QTest::newRow("20 %") << 20.0 << 18.0;
    QTest::newRow("62.5 %") << 62.5 << 35.0;
    QTest::newRow("100 %") << 100.0 << 50.0;
    QTest::newRow("below 0 is clamped") << -5.0 << 10.0;
    QTest::newRow("above 100 is clamped") << 150.0 << 50.0;
}

void TestStatistics::percentileInterpolatesBetweenRanks()
{
    QFETCH(double, percent);
    QFETCH(double, expected);
    QVERIFY(qAbs(accelnav::dsp::percentile({50.0, 20.0, 40.0, 10.0, 30.0}, percent) - expected) < 1e-12);
}

void TestStatistics::percentileFiftyIsTheMedian()
{
    const std::vector<double> values = {7.0, 1.0, 9.0, 4.0, 2.0, 8.0};
    QVERIFY(qAbs(accelnav::dsp::percentile(values, 50.0) - accelnav::dsp::median(values)) < 1e-12);
    QCOMPARE(accelnav::dsp::median(values), 5.5);
}

void TestStatistics::readingsGiveThePerAxisSampleStandardDeviation()
{
    std::vector<Sample> samples(4);
    const double x[] = {1.0, 2.0, 3.0, 4.0};
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i].accelG = Vec3(x[i], -2.0 * x[i], 5.0);
    const accelnav::dsp::MeanStd3 s = accelnav::dsp::meanAndStd(samples);
    // Σ(x − 2.5)² = 5, over n − 1 = 3.
    const double stdX = std::sqrt(5.0 / 3.0);
    QVERIFY((s.mean - Vec3(2.5, -5.0, 5.0)).norm() < 1e-12);
    QVERIFY((s.std - Vec3(stdX, 2.0 * stdX, 0.0)).norm() < 1e-12);
    QCOMPARE(accelnav::dsp::meanAndStd(std::span<const Sample>(samples.data(), 1)).std, Vec3(Vec3::Zero()));
}

void TestStatistics::medianSamplePeriodSkipsStepsThatDoNotGoForward()
{
    std::vector<Sample> samples(6);
    const double t[] = {0.0, 0.01, 0.01, 0.03, 0.02, 0.05};   // steps 0.01, 0, 0.02, −0.01, 0.03
    for (std::size_t i = 0; i < samples.size(); ++i)
        samples[i].tS = t[i];
    QVERIFY(qAbs(accelnav::dsp::medianSamplePeriodS(samples) - 0.02) < 1e-12);
    QCOMPARE(accelnav::dsp::medianSamplePeriodS(std::span<const Sample>(samples.data(), 1)), 0.0);
}

void TestStatistics::thePeriodOfRoundedStepsIsTheirMeanWithoutTheLostRows()
{
    // 1 ms stamps of a 400 Hz sensor step 3, 2, 3, 2 … ms; a lost row steps 5 ms, two lost
    // 7.5 ms. The median is 3 ms, the period the mean of the rest, 2.5 ms.
    const std::vector<double> stepsS = {0.003, 0.002, 0.003, 0.005, 0.002, 0.003, 0.002, 0.0075};
    QVERIFY(qAbs(accelnav::dsp::median(stepsS) - 0.003) < 1e-15);
    QVERIFY(qAbs(accelnav::dsp::periodOfStepsS(stepsS) - 0.0025) < 1e-15);
    // A clean sensor's steps: the mean of them all.
    QVERIFY(qAbs(accelnav::dsp::periodOfStepsS(std::vector<double>{0.008333, 0.008334, 0.008333}) - 0.0250000 / 3.0)
            < 1e-15);
    QCOMPARE(accelnav::dsp::periodOfStepsS(std::vector<double>{}), 0.0);
}

QTEST_APPLESS_MAIN(TestStatistics)
#include "tst_statistics.moc"
