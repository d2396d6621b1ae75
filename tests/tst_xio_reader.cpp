// Tests of io::SessionReader on x-io Technologies' CSV layouts (docs/formats.md §2.6): the two
// real NGIMU walks of data/xio-gait read whole (counts, rate, repeated stamps, first and last
// rows, column sums computed independently with Python), the x-IMU3 layout with its
// microsecond stamps, columns found by name, and broken x-io files as file:line: reason.

#include "io/session_reader.h"

#include <QTest>

#include <cmath>
#include <string>
#include <vector>

using accelnav::dsp::Sample;
using accelnav::dsp::Vec3;
using accelnav::io::FileErrorKind;
using accelnav::io::SessionLayout;
using accelnav::io::SessionReader;

Q_DECLARE_METATYPE(accelnav::io::FileErrorKind)

namespace {

std::string walk(const char* name)
{
    return std::string(ACCELNAV_DATA_DIR) + "/xio-gait/" + name;
}

QString text(const std::string& value)
{
    return QString::fromStdString(value);
}

/// What a whole read gives, the samples summed as they stream by.
struct WalkRead {
    bool opened = false;
    std::int64_t samples = 0;
    Sample first;
    Sample last;
    std::vector<double> sums = std::vector<double>(7, 0.0);   // t, gx, gy, gz, ax, ay, az
    bool allHaveGyro = true;
    bool anyButton = false;
};

WalkRead readWalk(SessionReader& reader, const std::string& path)
{
    WalkRead read;
    read.opened = reader.open(path);
    Sample sample;
    while (read.opened && reader.next(sample)) {
        if (read.samples == 0)
            read.first = sample;
        read.last = sample;
        ++read.samples;
        read.sums[0] += sample.tS;
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            read.sums[1 + static_cast<std::size_t>(axis)] += sample.gyroDps[axis];
            read.sums[4 + static_cast<std::size_t>(axis)] += sample.accelG[axis];
        }
        read.allHaveGyro = read.allHaveGyro && sample.hasGyro;
        read.anyButton = read.anyButton || sample.button;
    }
    return read;
}

} // namespace

class TestXioReader final : public QObject {
    Q_OBJECT

private slots:
    void readsTheRealWalksWhole_data();
    void readsTheRealWalksWhole();
    void readsTheFirstRowsExactly();
    void readsXimu3TimeInMicroseconds();
    void findsColumnsByNameInAnyOrderAndIgnoresOthers();
    void refusesBrokenXioFilesWithFileLineAndReason_data();
    void refusesBrokenXioFilesWithFileLineAndReason();
};

void TestXioReader::readsTheRealWalksWhole_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<qint64>("samples");
    QTest::addColumn<qint64>("repeated");
    QTest::addColumn<double>("probeRateHz");
    QTest::addColumn<double>("wholeFileRateHz");
    QTest::addColumn<double>("lastTimeS");
    QTest::addColumn<QList<double>>("sums");

    // Independent values, from Python's csv module on the same files: the row count; the rows
    // whose time equals the previous row's; the rate the reader's rule gives on the first 256
    // samples (the mean of the positive steps within 10 % of their median); (rows − 1) over the
    // duration, repeats and 5–18 ms steps included; the last stamp; math.fsum of each column.
    QTest::newRow("short walk") << "short_walk.csv" << qint64{16539} << qint64{205} << 398.3157924653388
                                << 397.37585279562967 << 41.61802959
                                << QList<double>{344267.373193813, 306.8611329479996, 20509.784848628,
                                                 65764.171863913, -11042.315087897, 5682.847363243,
                                                 14159.920959406};
    QTest::newRow("long walk") << "long_walk.csv" << qint64{28132} << qint64{252} << 398.5061297561933
                               << 397.7120237323161 << 70.73208332
                               << QList<double>{994865.481894976, 44204.945777666, -11936.207717419,
                                                -23188.180781276, -16557.652900115, 14308.222815884,
                                                25402.732353868};
}

void TestXioReader::readsTheRealWalksWhole()
{
    QFETCH(QString, file);
    QFETCH(qint64, samples);
    QFETCH(qint64, repeated);
    QFETCH(double, probeRateHz);
    QFETCH(double, wholeFileRateHz);
    QFETCH(double, lastTimeS);
    QFETCH(QList<double>, sums);

    const std::string path = walk(file.toUtf8().constData());
    SessionReader reader;
    const WalkRead read = readWalk(reader, path);
    QVERIFY(read.opened);
    QVERIFY2(!reader.error(), reader.error() ? reader.error()->toString().c_str() : "");
    QCOMPARE(reader.layout(), SessionLayout::XioNgimu);
    QVERIFY(reader.hasGyroColumns());
    QVERIFY(!reader.hasButtonColumn());
    QVERIFY(!reader.hasSensorColumn());
    QVERIFY(read.allHaveGyro);
    QVERIFY(!read.anyButton);
    QCOMPARE(read.samples, samples);
    QCOMPARE(reader.diagnostics().samples, samples);
    QCOMPARE(reader.diagnostics().repeatedTimeStamps, repeated);
    QCOMPARE(reader.diagnostics().lines, samples + 1);
    QCOMPARE(read.last.tS, lastTimeS);

    // The rate: no metadata, so estimated from the stamps. The typical step is 2.51 ms; the
    // whole file's average (~397.5 Hz, what the walks' README states) is lower by the repeats
    // and the long steps, within 1 Hz.
    QVERIFY(reader.sampleRateEstimated());
    QVERIFY2(std::abs(reader.sampleRateHz() - probeRateHz) < 1e-6, qPrintable(QString::number(reader.sampleRateHz(), 'g', 12)));
    QVERIFY(std::abs(reader.sampleRateHz() - wholeFileRateHz) < 1.0);
    QVERIFY(std::abs(reader.sampleRateHz() - 400.0) < 2.0);   // the NGIMU's nominal rate

    // Every value of every row: the streamed sums against Python's exact sums (a double sum
    // of ~30,000 terms of 7 significant digits errs by far less than 1e-6).
    for (std::size_t column = 0; column < 7; ++column)
        QVERIFY2(std::abs(read.sums[column] - sums[static_cast<qsizetype>(column)]) < 1e-6,
                 qPrintable(QStringLiteral("column %1: %2 vs %3")
                                .arg(column)
                                .arg(read.sums[column], 0, 'g', 17)
                                .arg(sums[static_cast<qsizetype>(column)], 0, 'g', 17)));

    // The repeats are delivered and summed up in one warning, after the rate estimate's.
    QCOMPARE(reader.warnings().size(), std::size_t{2});
    QCOMPARE(reader.warnings()[0].kind, FileErrorKind::SampleRateEstimated);
    QCOMPARE(reader.warnings()[1].kind, FileErrorKind::RepeatedTimeStamps);
    QCOMPARE(text(reader.warnings()[1].toString()),
             text(path) + QStringLiteral(": %1 rows repeat the previous time stamp (kept as they are)").arg(repeated));
}

void TestXioReader::readsTheFirstRowsExactly()
{
    const accelnav::io::SessionData data = accelnav::io::readSession(walk("short_walk.csv"));
    QVERIFY(!data.error);
    QVERIFY(data.hasGyro);
    QVERIFY(!data.hasButtonColumn);
    QCOMPARE(data.layout, SessionLayout::XioNgimu);
    QCOMPARE(data.repeatedTimeStamps, std::int64_t{205});
    QCOMPARE(data.samples.size(), std::size_t{16539});
    // Rows 1–3 of the file, as std::from_chars reads the decimals; row 3 repeats row 2.
    const Sample& row1 = data.samples[0];
    QCOMPARE(row1.tS, 0.0);
    QVERIFY(row1.gyroDps == Vec3(-0.1428319, -0.7708032, -0.2320606));
    QVERIFY(row1.accelG == Vec3(-0.4937814, 0.2420433, 0.8312204));
    const Sample& row2 = data.samples[1];
    QCOMPARE(row2.tS, 0.007531643);
    QVERIFY(row2.gyroDps == Vec3(0.04228127, -0.7108852, -0.1710764));
    QVERIFY(row2.accelG == Vec3(-0.4918555, 0.2376524, 0.8331317));
    const Sample& row3 = data.samples[2];
    QCOMPARE(row3.tS, row2.tS);
    QVERIFY(row3.gyroDps == row2.gyroDps);
    QVERIFY(row3.accelG == row2.accelG);
    QCOMPARE(data.samples[3].tS, 0.010042191);

    const accelnav::io::SessionData longWalk = accelnav::io::readSession(walk("long_walk.csv"));
    QVERIFY(!longWalk.error);
    QCOMPARE(longWalk.samples[0].tS, 0.0);
    QCOMPARE(longWalk.samples[1].tS, 0.0);   // the long walk repeats its very first stamp
    QVERIFY(longWalk.samples[0].gyroDps == Vec3(0.2509459, -0.2747676, 0.2215545));
    QVERIFY(longWalk.samples[0].accelG == Vec3(-0.3716461, 0.3461154, 0.8569804));
}

void TestXioReader::readsXimu3TimeInMicroseconds()
{
    // x-IMU3's Inertial.csv: the stamp in µs, 400 Hz.
    const std::string bytes = "Timestamp (us),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                              "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\r\n"
                              "1000000,0.5,-0.25,1.75,0.0625,-0.125,0.984375\r\n"
                              "1002500,0.5,-0.25,1.75,0.0625,-0.125,0.984375\r\n"
                              "1002500,0.5,-0.25,1.75,0.0625,-0.125,0.984375\r\n"
                              "1005000,1,2,3,0,0,1\r\n"
                              "1007500,1,2,3,0,0,1\r\n";
    SessionReader reader;
    QVERIFY(reader.openBytes(bytes, "Inertial.csv"));
    QCOMPARE(reader.layout(), SessionLayout::Ximu3);
    QVERIFY(reader.hasGyroColumns());
    std::vector<Sample> samples;
    Sample sample;
    while (reader.next(sample))
        samples.push_back(sample);
    QVERIFY(!reader.error());
    QCOMPARE(samples.size(), std::size_t{5});
    QCOMPARE(samples[0].tS, 1.0);
    QCOMPARE(samples[1].tS, 1002500 * 1e-6);
    QCOMPARE(samples[4].tS, 1007500 * 1e-6);
    QVERIFY(samples[0].gyroDps == Vec3(0.5, -0.25, 1.75));
    QVERIFY(samples[0].accelG == Vec3(0.0625, -0.125, 0.984375));
    QVERIFY(samples[3].gyroDps == Vec3(1.0, 2.0, 3.0));
    QCOMPARE(reader.diagnostics().repeatedTimeStamps, std::int64_t{1});
    // Steps of 2500 µs: 400 Hz, to the rounding of the µs-to-s product.
    QVERIFY(std::abs(reader.sampleRateHz() - 400.0) < 1e-6);
    // So short a file ends inside the rate probe: the repeats' warning comes first here.
    QCOMPARE(reader.warnings().size(), std::size_t{2});
    QCOMPARE(text(reader.warnings()[0].toString()),
             QStringLiteral("Inertial.csv: 1 row repeats the previous time stamp (kept as they are)"));
    QCOMPARE(reader.warnings()[1].kind, FileErrorKind::SampleRateEstimated);
}

void TestXioReader::findsColumnsByNameInAnyOrderAndIgnoresOthers()
{
    // An NGIMU sensors.csv has magnetometer and barometer columns; a quaternion file has others.
    const std::string bytes = "Accelerometer Z (g),Magnetometer X (uT),Time (s),Gyroscope Z (deg/s),"
                              "Accelerometer X (g),Gyroscope X (deg/s),Barometer (hPa),Accelerometer Y (g),"
                              "Gyroscope Y (deg/s)\n"
                              "1.0,12.5,0.25,-3,0.5,1,1013.2,-0.5,2\n";
    SessionReader reader;
    QVERIFY(reader.openBytes(bytes, "sensors.csv"));
    QCOMPARE(reader.layout(), SessionLayout::XioNgimu);
    Sample sample;
    QVERIFY(reader.next(sample));
    QCOMPARE(sample.tS, 0.25);
    QVERIFY(sample.hasGyro);
    QVERIFY(sample.gyroDps == Vec3(1.0, 2.0, -3.0));
    QVERIFY(sample.accelG == Vec3(0.5, -0.5, 1.0));
    QVERIFY(!reader.next(sample));
    QVERIFY(!reader.error());
}

void TestXioReader::refusesBrokenXioFilesWithFileLineAndReason_data()
{
    QTest::addColumn<QString>("bytes");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("where");   // what follows the name in toString()
    QTest::addColumn<int>("samplesBefore");

    const QString ngimu = QStringLiteral("Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),"
                                         "Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n");
    const QString row = QStringLiteral("0,0.1,0.2,0.3,0,0,1\n");
    QTest::newRow("no accelerometer z")
        << "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
           "Accelerometer Y (g)\n0,0,0,0,0,0\n"
        << FileErrorKind::MissingColumn << ":1: missing required column 'Accelerometer Z (g)'" << 0;
    QTest::newRow("one gyro axis")
        << "Time (s),Gyroscope X (deg/s),Accelerometer X (g),Accelerometer Y (g),Accelerometer Z (g)\n"
        << FileErrorKind::MissingColumn
        << ":1: incomplete gyroscope columns: 'Gyroscope Y (deg/s)', 'Gyroscope Z (deg/s)' missing (a gyroscope "
           "needs all three axes or none)"
        << 0;
    QTest::newRow("duplicate column") << "Time (s),Accelerometer X (g),Accelerometer X (g)\n"
                                      << FileErrorKind::DuplicateColumn << ":1: duplicate column 'Accelerometer X (g)'"
                                      << 0;
    QTest::newRow("gyro not a number") << ngimu + row + "0.0025,0.1,--2,0.3,0,0,1\n" << FileErrorKind::NonNumeric
                                       << ":3: field 3 (Gyroscope Y (deg/s)) is not a number: '--2'" << 1;
    QTest::newRow("accel not finite") << ngimu + row + "0.0025,0.1,0.2,0.3,inf,0,1\n" << FileErrorKind::NonFinite
                                      << ":3: field 5 (Accelerometer X (g)) is not finite: 'inf'" << 1;
    QTest::newRow("short row") << ngimu + row + "0.0025,0.1,0.2,0.3,0,0\n" << FileErrorKind::WrongFieldCount
                               << ":3: expected 7 fields, found 6" << 1;
    QTest::newRow("time going back") << ngimu + row + "0.005,0.1,0.2,0.3,0,0,1\n0.0025,0.1,0.2,0.3,0,0,1\n"
                                     << FileErrorKind::DecreasingTime
                                     << ":4: time goes backwards: Time (s) 0.0025 after 0.005" << 2;
    QTest::newRow("x-IMU3 time going back")
        << "Timestamp (us),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
           "Accelerometer Y (g),Accelerometer Z (g)\n5000,0,0,0,0,0,1\n2500,0,0,0,0,0,1\n"
        << FileErrorKind::DecreasingTime << ":3: time goes backwards: Timestamp (us) 2500 after 5000" << 1;
    QTest::newRow("neither layout") << "Time (ms),Accelerometer X (g)\n0,1\n" << FileErrorKind::MissingColumn
                                    << ":1: missing required column 't_s': x-io's sensor columns without its time, "
                                       "'Time (s)' or 'Timestamp (us)' (an x-IMU's 'Packet number' counts packets, "
                                       "not time)"
                                    << 0;
    QTest::newRow("an x-IMU's packet numbers")
        << "Packet number,Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
           "Accelerometer Y (g),Accelerometer Z (g),Magnetometer X (G),Magnetometer Y (G),Magnetometer Z (G)\n"
           "3,-0.0625,-0.25,-0.0625,-0.01513672,0.03076172,0.9711914,0.02685547,0.02587891,-0.3237305\n"
        << FileErrorKind::MissingColumn
        << ":1: missing required column 't_s': x-io's sensor columns without its time, 'Time (s)' or "
           "'Timestamp (us)' (an x-IMU's 'Packet number' counts packets, not time)"
        << 0;
    QTest::newRow("not x-io's either") << "Time (ms),ax\n0,1\n" << FileErrorKind::MissingColumn
                                       << ":1: missing required column 't_s'" << 0;
}

void TestXioReader::refusesBrokenXioFilesWithFileLineAndReason()
{
    QFETCH(QString, bytes);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, where);
    QFETCH(int, samplesBefore);
    SessionReader reader;
    int samples = 0;
    if (reader.openBytes(bytes.toStdString(), "walk.csv")) {
        Sample sample;
        while (reader.next(sample))
            ++samples;
    }
    QVERIFY(reader.error());
    QCOMPARE(reader.error()->kind, kind);
    QCOMPARE(text(reader.error()->toString()), QStringLiteral("walk.csv") + where);
    QCOMPARE(samples, samplesBefore);
}

QTEST_APPLESS_MAIN(TestXioReader)
#include "tst_xio_reader.moc"
