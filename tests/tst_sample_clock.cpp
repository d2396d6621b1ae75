// The sample clock of a 6-axis session (docs/pipeline.md §14.1): the times a strapdown steps
// over are the sensor's, whether its stamps are the sensor's own, jittered by a host, sent in
// bursts of one stamp, or broken by lost and repeated rows.

#include "dsp/inertial/sample_clock.h"

#include <QtTest>

#include <cmath>
#include <numeric>
#include <random>
#include <vector>

using namespace accelnav::dsp;
using accelnav::dsp::inertial::RepeatedRows;
using accelnav::dsp::inertial::SampleClock;

namespace {

constexpr double kPeriodS = 0.005;   // 200 Hz

/// Row k taken at k periods (plus a start), its readings distinct from every other row's.
Sample rowAt(int k, double stampS)
{
    Sample s;
    s.tS = stampS;
    s.accelG = Vec3(0.001 * k, 0.0, 1.0);
    s.gyroDps = Vec3(0.0, 0.01 * k, 0.0);
    s.hasGyro = true;
    return s;
}

double rms(const std::vector<double>& v)
{
    double sum = 0.0;
    for (double x : v)
        sum += x * x;
    return std::sqrt(sum / static_cast<double>(v.size()));
}

} // namespace

class TestSampleClock : public QObject {
    Q_OBJECT
private slots:
    void theSensorsOwnStampsAreKeptExactly();
    void jitteredStampsFallOnAnEvenClock();
    void burstsOfOneStampAreSpreadOverTheirRows();
    void lostRowsAreAGapAmongJitteredStamps();
    void stampsRoundedCoarserThanATenthOfAPeriodKeepTheirLostRows();
    void aRowRepeatedWholeIsNotAReading();
};

void TestSampleClock::theSensorsOwnStampsAreKeptExactly()
{
    // x-io's files and the simulators: stamps at the sensor's instants, or within 4 % of a
    // period of them, rows lost here and there (one, then four). The stamps are kept, bit for bit.
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> jitter(-0.0002, 0.0002);
    for (const double jitterScale : {0.0, 1.0}) {
        std::vector<Sample> rows;
        for (int k = 0; k < 4000; ++k)
            if (k != 1000 && (k < 2500 || k > 2503))
                rows.push_back(rowAt(k, 1.25 + k * kPeriodS + jitterScale * jitter(rng)));
        SampleClock clock;
        for (const Sample& row : rows) {
            const std::optional<double> placedS = clock.place(row);
            QVERIFY(placedS);
            QCOMPARE(*placedS, row.tS);
        }
        QVERIFY(!clock.hostStamps());
    }
}

void TestSampleClock::jitteredStampsFallOnAnEvenClock()
{
    // Stamps taken by a host, ±1.5 ms about the sensor's instants (30 % of a period, 0.87 ms
    // RMS). After a second of learning the clock is within a sixth of that, its steps, what a
    // strapdown integrates over, within 2 % of a period of the sensor's (the stamps' steps
    // scatter by 25 %), and its period within 0.1 % of the sensor's.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> jitter(-0.0015, 0.0015);
    SampleClock clock;
    std::vector<double> stampError;
    std::vector<double> placedError;
    std::vector<double> stepError;
    double previousS = 0.0;
    for (int k = 0; k < 12000; ++k) {
        const double trueS = 0.3 + k * kPeriodS;
        const Sample row = rowAt(k, trueS + jitter(rng));
        const std::optional<double> placedS = clock.place(row);
        QVERIFY(placedS);
        if (k >= 200) {
            stampError.push_back(row.tS - trueS);
            placedError.push_back(*placedS - trueS);
            stepError.push_back(*placedS - previousS - kPeriodS);
        }
        previousS = *placedS;
    }
    qInfo("stamps %.3f ms RMS off the sensor's instants, the clock %.3f ms; its steps %.4f ms RMS off a period",
          rms(stampError) * 1e3, rms(placedError) * 1e3, rms(stepError) * 1e3);
    QVERIFY2(rms(stampError) > 0.8e-3, qPrintable(QString::number(rms(stampError))));
    QVERIFY2(rms(placedError) < 0.15e-3, qPrintable(QString::number(rms(placedError))));
    QVERIFY2(rms(stepError) < 0.02 * kPeriodS, qPrintable(QString::number(rms(stepError))));
    QVERIFY2(std::abs(clock.periodS() / kPeriodS - 1.0) < 1e-3, qPrintable(QString::number(clock.periodS(), 'g', 8)));
}

void TestSampleClock::burstsOfOneStampAreSpreadOverTheirRows()
{
    // A host that reads the port every 16 ms stamps three or four 200 Hz rows alike. Each row
    // is a period on from the one before; the clock trails the sensor's by a constant (the
    // poll's mean lag), which no step feels.
    SampleClock clock;
    std::vector<double> offset;
    double previousS = 0.0;
    for (int k = 0; k < 12000; ++k) {
        const double trueS = k * kPeriodS;
        const std::optional<double> placedS = clock.place(rowAt(k, std::floor(trueS / 0.016) * 0.016));
        QVERIFY(placedS);
        if (k >= 400) {
            QVERIFY2(std::abs((*placedS - previousS) / kPeriodS - 1.0) < 0.05,
                     qPrintable(QStringLiteral("row %1: step %2 ms").arg(k).arg((*placedS - previousS) * 1000.0)));
            offset.push_back(*placedS - trueS);
        }
        previousS = *placedS;
    }
    QCOMPARE(clock.repeats(), std::size_t{0});
    const double mean = std::accumulate(offset.begin(), offset.end(), 0.0) / static_cast<double>(offset.size());
    std::vector<double> spread;
    for (double o : offset)
        spread.push_back(o - mean);
    qInfo("the clock trails by %.2f ms, %.3f ms RMS about that", -mean * 1e3, rms(spread) * 1e3);
    QVERIFY2(std::abs(mean + 0.008) < 0.002, qPrintable(QString::number(mean)));   // the poll's mean lag, 8 ms
    QVERIFY2(rms(spread) < 0.3e-3, qPrintable(QString::number(rms(spread))));
}

void TestSampleClock::lostRowsAreAGapAmongJitteredStamps()
{
    // A host's stamps, ±1.5 ms about the sensor's instants; three rows lost after row 3000:
    // that step spans four periods, and the clock keeps to the sensor's instants after it (its
    // own wander, 0.06 ms RMS, aside: a row miscounted would put it 5 ms off).
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.0015, 0.0015);
    SampleClock clock;
    double beforeS = 0.0;
    double offsetBeforeS = 0.0;
    for (int k = 0; k < 6000; ++k) {
        if (k > 3000 && k < 3004)
            continue;
        const double trueS = k * kPeriodS;
        const std::optional<double> placedS = clock.place(rowAt(k, trueS + jitter(rng)));
        QVERIFY(placedS);
        if (k == 3000) {
            beforeS = *placedS;
            offsetBeforeS = *placedS - trueS;
        }
        if (k == 3004)
            QVERIFY2(std::abs(*placedS - beforeS - 4 * kPeriodS) < 0.05e-3,
                     qPrintable(QString::number((*placedS - beforeS) * 1000.0)));
        if (k > 3004)
            QVERIFY2(std::abs(*placedS - trueS - offsetBeforeS) < 0.5e-3, qPrintable(QStringLiteral("row %1").arg(k)));
    }
    QVERIFY(clock.hostStamps());
}

void TestSampleClock::stampsRoundedCoarserThanATenthOfAPeriodKeepTheirLostRows()
{
    // x-io's NGIMU (398.3 Hz) logged with whole milliseconds: its steps are 2 or 3 ms, never
    // its 2.51 ms period (their median is 3 ms), and rows 5 and 12, then every 97th, are lost. The clock
    // learns the period from the steps' mean, so each lost row is a gap of two periods and
    // every row lands within the stamps' rounding (±0.5 ms) of its instant. Taking the median
    // for the period (3 ms), the rounding read as 1 ms of scatter, lost rows hid under it, the
    // clock's period came out 1 % long and its rows up to 1.6 ms off (3 ms on x-io's short walk).
    constexpr double periodS = 1.0 / 398.3;
    SampleClock clock;
    double worstS = 0.0;
    for (int k = 0; k < 16000; ++k) {
        if (k == 5 || k == 12 || k % 97 == 50)
            continue;
        const double trueS = k * periodS;
        const std::optional<double> placedS = clock.place(rowAt(k, std::round(trueS * 1000.0) / 1000.0));
        QVERIFY(placedS);
        if (k >= 256)
            worstS = std::max(worstS, std::abs(*placedS - trueS));
    }
    qInfo("period %.6f ms, worst row %.3f ms off its instant", clock.periodS() * 1e3, worstS * 1e3);
    QVERIFY(clock.hostStamps());
    QVERIFY2(std::abs(clock.periodS() / periodS - 1.0) < 1e-3, qPrintable(QString::number(clock.periodS(), 'g', 8)));
    QVERIFY2(worstS < 0.6e-3, qPrintable(QString::number(worstS)));
}

void TestSampleClock::aRowRepeatedWholeIsNotAReading()
{
    // x-io's logger writes about one row in 80 twice, stamp and readings: that copy is no
    // reading. A row with its own readings under the stamp before it is one.
    std::vector<Sample> rows;
    for (int k = 0; k < 1000; ++k) {
        rows.push_back(rowAt(k, k * kPeriodS));
        if (k % 80 == 40)
            rows.push_back(rows.back());
    }
    Sample sameStamp = rowAt(5000, rows.back().tS);
    rows.push_back(sameStamp);
    const std::vector<Sample> dropped = inertial::onSampleClock(rows, RepeatedRows::Drop);
    QCOMPARE(dropped.size(), std::size_t{1001});
    // It says the stamps are a host's, not the sensor's: the clock learns afresh from them and
    // places it between its stamp and a period after the row before.
    const double stepS = dropped.back().tS - dropped[dropped.size() - 2].tS;
    QVERIFY2(stepS > 0.0 && stepS <= kPeriodS, qPrintable(QString::number(stepS)));
    // Kept in place, a repeat sits at its original's time: index ranges into the rows hold.
    const std::vector<Sample> kept = inertial::onSampleClock(rows, RepeatedRows::KeepInPlace);
    QCOMPARE(kept.size(), rows.size());
    QCOMPARE(kept[41].tS, kept[40].tS);
    QCOMPARE(kept[41].accelG, rows[41].accelG);
}

QTEST_APPLESS_MAIN(TestSampleClock)

#include "tst_sample_clock.moc"
