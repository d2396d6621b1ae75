// Tests of io::SessionWriter: the exact docs/formats.md §2 text it writes, the round trip through
// SessionReader to the printed precision, gap markers, refused samples, and every
// operating-system failure (disk full, missing directory, permission) as a FileError.

#include "io/session_reader.h"
#include "io/session_writer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <unistd.h>

#include <cmath>
#include <random>
#include <string>

using accelnav::dsp::Sample;
using accelnav::dsp::Vec3;
using accelnav::io::FileErrorKind;
using accelnav::io::SessionMetadata;
using accelnav::io::SessionReader;
using accelnav::io::SessionWriter;

namespace {

std::string fileText(const std::string& path)
{
    QFile file(QString::fromStdString(path));
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

QString text(const std::string& value)
{
    return QString::fromStdString(value);
}

SessionMetadata specMetadata()
{
    SessionMetadata metadata;
    metadata.sampleRateHz = 120.0;
    metadata.device = "ZSTAR3 MMA7456L";
    metadata.rangeG = 2.0;
    return metadata;
}

Sample makeGyroSample(double tS, const Vec3& accelG, const Vec3& gyroDps, bool button)
{
    Sample sample;
    sample.tS = tS;
    sample.accelG = accelG;
    sample.gyroDps = gyroDps;
    sample.hasGyro = true;
    sample.button = button;
    return sample;
}

Sample makeSample(double tS, double x, double y, double z, bool button, int sensor = 0)
{
    Sample sample;
    sample.tS = tS;
    sample.accelG = Vec3(x, y, z);
    sample.button = button;
    sample.sensor = static_cast<std::uint8_t>(sensor);
    return sample;
}

/// |value − written| is at most half a unit of the last printed decimal (plus the
/// rounding of the decimal itself to binary).
bool withinPrintedPrecision(double written, double read, int decimals)
{
    const double half = 0.5 * std::pow(10.0, -decimals);
    return std::abs(written - read) <= half * (1.0 + 1e-9) + 1e-15 * std::abs(written);
}

} // namespace

class TestSessionWriter final : public QObject {
    Q_OBJECT

private slots:
    void writesTheSpecHeaderAndRows();
    void writesExtraMetadataAndTheSensorColumnWhenAsked();
    void roundTripIsExactToThePrintedPrecision();
    void valuesOnTheSixDecimalGridComeBackBitExact();
    void gapMarkerIsACommentTheReaderSkips();
    void referenceMarkerIsReadBackAsAReferenceTime();
    void refusesSamplesTheReaderWouldRefuseAndStaysUsable();
    void refusesMetadataThatWouldBreakTheHeader();
    void diskFullIsReportedNotThrown();
    void missingDirectoryIsAnOpenError();
    void readOnlyDirectoryIsAnOpenError();
    void useAfterCloseIsNotOpen();
    void writesTheGyroColumnsAndRangeWhenAsked();
    void gyroRoundTripIsExactToThePrintedPrecision();
    void firstSampleDecidesTheGyroColumns();
    void refusesASampleWhoseGyroDoesNotMatchTheColumns();
    void refusesABadGyroRange();
};

void TestSessionWriter::writesTheSpecHeaderAndRows()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/spec.csv").toStdString();
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    QVERIFY(!writer.write(makeSample(0.0, 0.015625, -0.03125, 1.0, false)));
    QVERIFY(!writer.write(makeSample(1.0 / 120.0, 1.0 / 3.0, -2.0 / 3.0, 0.984375, true)));
    QVERIFY(!writer.close());
    QCOMPARE(writer.samplesWritten(), std::int64_t{2});
    // docs/formats.md §2's example, byte for byte; 1/120 s prints as 0.008333, 1/3 g as 0.333333.
    QCOMPARE(text(fileText(path)), QStringLiteral("# accelnav-session: 1\n"
                                                  "# sample_rate_hz: 120\n"
                                                  "# device: ZSTAR3 MMA7456L\n"
                                                  "# range_g: 2\n"
                                                  "t_s,ax_g,ay_g,az_g,button\n"
                                                  "0.000000,0.015625,-0.031250,1.000000,0\n"
                                                  "0.008333,0.333333,-0.666667,0.984375,1\n"));
}

void TestSessionWriter::writesExtraMetadataAndTheSensorColumnWhenAsked()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/extra.csv").toStdString();
    SessionWriter::Settings settings;
    settings.sensorColumn = true;
    settings.accelDecimals = 8;
    SessionWriter writer(settings);
    SessionMetadata metadata = specMetadata();
    metadata.set("operator", "bench 3");
    metadata.set("sample_rate_hz", "999");   // typed field wins over a stray entry
    QVERIFY(!writer.open(path, metadata));
    QVERIFY(!writer.write(makeSample(2.5, 0.00006103515625, 0.0, 1.0, false, 15)));
    QVERIFY(!writer.close());
    QCOMPARE(text(fileText(path)), QStringLiteral("# accelnav-session: 1\n"
                                                  "# sample_rate_hz: 120\n"
                                                  "# device: ZSTAR3 MMA7456L\n"
                                                  "# range_g: 2\n"
                                                  "# operator: bench 3\n"
                                                  "t_s,ax_g,ay_g,az_g,button,sensor\n"
                                                  "2.500000,0.00006104,0.00000000,1.00000000,0,15\n"));
    SessionReader reader;
    QVERIFY(reader.open(path));
    const std::string* operatorName = reader.metadata().find("operator");
    QCOMPARE(text(operatorName != nullptr ? *operatorName : std::string()), QStringLiteral("bench 3"));
    Sample sample;
    QVERIFY(reader.next(sample));
    QCOMPARE(sample.sensor, std::uint8_t{15});
}

void TestSessionWriter::roundTripIsExactToThePrintedPrecision()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/random.csv").toStdString();
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> accel(-2.0, 2.0);
    std::uniform_real_distribution<double> step(0.0, 0.02);
    std::vector<Sample> written;
    double tS = 100.0;
    for (int i = 0; i < 5000; ++i) {
        tS += step(rng);
        written.push_back(makeSample(tS, accel(rng), accel(rng), accel(rng), rng() % 2 == 0,
                                     static_cast<int>(rng() % 16)));
    }
    SessionWriter::Settings settings;
    settings.sensorColumn = true;
    SessionWriter writer(settings);
    QVERIFY(!writer.open(path, specMetadata()));
    for (const Sample& sample : written)
        QVERIFY(!writer.write(sample));
    QVERIFY(!writer.close());

    const accelnav::io::SessionData data = accelnav::io::readSession(path);
    QVERIFY(!data.error);
    QCOMPARE(data.samples.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
        const Sample& a = written[i];
        const Sample& b = data.samples[i];
        QVERIFY(withinPrintedPrecision(a.tS, b.tS, 6));
        for (Eigen::Index axis = 0; axis < 3; ++axis)
            QVERIFY(withinPrintedPrecision(a.accelG[axis], b.accelG[axis], 6));
        QCOMPARE(b.button, a.button);
        QCOMPARE(b.sensor, a.sensor);
        // What was read is a 6-decimal number: writing it again gives the same bits back.
        QCOMPARE(std::round(b.tS * 1e6) / 1e6, b.tS);
    }
}

void TestSessionWriter::valuesOnTheSixDecimalGridComeBackBitExact()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/grid.csv").toStdString();
    // ZSTAR3 8-bit readings are multiples of 1/64 g, exact in 6 decimals and in binary.
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    for (int count = -128; count < 128; ++count)
        QVERIFY(!writer.write(makeSample((count + 128) * 0.125, count / 64.0, -count / 64.0, 1.0 + count / 64.0, false)));
    QVERIFY(!writer.close());
    const accelnav::io::SessionData data = accelnav::io::readSession(path);
    QVERIFY(!data.error);
    QCOMPARE(data.samples.size(), std::size_t{256});
    for (int i = 0; i < 256; ++i) {
        const int count = i - 128;
        const Sample& sample = data.samples[static_cast<std::size_t>(i)];
        QVERIFY(sample.tS == i * 0.125);
        QVERIFY(sample.accelG.x() == count / 64.0);
        QVERIFY(sample.accelG.y() == -count / 64.0);
        QVERIFY(sample.accelG.z() == 1.0 + count / 64.0);
    }
}

void TestSessionWriter::gapMarkerIsACommentTheReaderSkips()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/gap.csv").toStdString();
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    QVERIFY(!writer.write(makeSample(1.0, 0.0, 0.0, 1.0, false)));
    QVERIFY(!writer.writeGap(1.0, 1.5));
    QVERIFY(!writer.write(makeSample(1.5, 0.0, 0.0, 1.0, false)));
    QVERIFY(!writer.close());
    const std::string written = fileText(path);
    QVERIFY(written.find("\n# gap: 1.000000 1.500000\n") != std::string::npos);

    SessionReader reader;
    QVERIFY(reader.open(path));
    Sample sample;
    int count = 0;
    while (reader.next(sample))
        ++count;
    QVERIFY(!reader.error());
    QCOMPARE(count, 2);
    QCOMPARE(reader.diagnostics().gapMarkers, std::int64_t{1});
}

void TestSessionWriter::referenceMarkerIsReadBackAsAReferenceTime()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/reference.csv").toStdString();
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    QVERIFY(!writer.write(makeSample(1.0, 0.0, 0.0, 1.0, false)));
    QVERIFY(!writer.writeReference(1.0416667));
    QVERIFY(writer.writeReference(std::nan("")).has_value());   // refused, the file stays usable
    QVERIFY(!writer.write(makeSample(1.5, 0.0, 0.0, 1.0, false)));
    QVERIFY(!writer.close());
    QVERIFY(fileText(path).find("\n# reference: 1.041667\n") != std::string::npos);

    const accelnav::io::SessionData data = accelnav::io::readSession(path);
    QVERIFY(!data.error);
    QCOMPARE(data.samples.size(), std::size_t{2});
    QCOMPARE(data.referenceTimesS, std::vector<double>{1.041667});
}

void TestSessionWriter::refusesSamplesTheReaderWouldRefuseAndStaysUsable()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/refuse.csv").toStdString();
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    QVERIFY(!writer.write(makeSample(1.0, 0.0, 0.0, 1.0, false)));

    const std::optional<accelnav::io::FileError> nan = writer.write(makeSample(1.1, std::nan(""), 0.0, 1.0, false));
    QVERIFY(nan);
    QCOMPARE(nan->kind, FileErrorKind::InvalidValue);
    QCOMPARE(text(nan->toString()), text(path) + ": sample 2 not written: not finite");

    const std::optional<accelnav::io::FileError> back = writer.write(makeSample(0.5, 0.0, 0.0, 1.0, false));
    QVERIFY(back);
    QCOMPARE(text(back->toString()), text(path) + ": sample 2 not written: time goes backwards (0.5 s after 1 s)");

    const std::optional<accelnav::io::FileError> sensor = writer.write(makeSample(1.2, 0.0, 0.0, 1.0, false, 16));
    QVERIFY(sensor);
    QCOMPARE(text(sensor->reason), QStringLiteral("sample 2 not written: sensor 16 is above 15"));

    QVERIFY(!writer.error());
    QVERIFY(!writer.write(makeSample(1.3, 0.0, 0.0, 1.0, true)));
    QVERIFY(!writer.close());
    const accelnav::io::SessionData data = accelnav::io::readSession(path);
    QVERIFY(!data.error);
    QCOMPARE(data.samples.size(), std::size_t{2});
    QCOMPARE(data.samples[1].tS, 1.3);
}

void TestSessionWriter::refusesMetadataThatWouldBreakTheHeader()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/meta.csv").toStdString();
    SessionWriter writer;
    SessionMetadata metadata = specMetadata();
    metadata.set("note", "two\nlines");
    const std::optional<accelnav::io::FileError> lineBreak = writer.open(path, metadata);
    QVERIFY(lineBreak);
    QCOMPARE(text(lineBreak->toString()), text(path) + ": metadata value of 'note' holds a line break");
    QVERIFY(!writer.isOpen());
    QVERIFY(!QFile::exists(QString::fromStdString(path)));

    SessionMetadata colon = specMetadata();
    colon.set("a:b", "c");
    const std::optional<accelnav::io::FileError> badKey = writer.open(path, colon);
    QVERIFY(badKey);
    QCOMPARE(text(badKey->reason), QStringLiteral("metadata key 'a:b' is empty or holds ':' or a line break"));
}

void TestSessionWriter::diskFullIsReportedNotThrown()
{
    if (!QFile::exists(QStringLiteral("/dev/full")))
        QSKIP("no /dev/full on this system");
    // /dev/full accepts the open and fails every write with ENOSPC, as a full disk does.
    SessionWriter::Settings settings;
    settings.bufferBytes = 4096;
    SessionWriter writer(settings);
    QVERIFY(!writer.open("/dev/full", specMetadata()));
    std::optional<accelnav::io::FileError> failure;
    for (int i = 0; i < 1000 && !failure; ++i)
        failure = writer.write(makeSample(i / 120.0, 0.0, 0.0, 1.0, false));
    QVERIFY(failure);
    QCOMPARE(failure->kind, FileErrorKind::WriteFailed);
    QCOMPARE(text(failure->toString()), QStringLiteral("/dev/full: cannot write: No space left on device"));
    // The first failure sticks: later calls report it instead of writing.
    const std::optional<accelnav::io::FileError> again = writer.write(makeSample(100.0, 0.0, 0.0, 1.0, false));
    QVERIFY(again);
    QCOMPARE(again->kind, FileErrorKind::WriteFailed);
    const std::optional<accelnav::io::FileError> closed = writer.close();
    QVERIFY(closed);
    QCOMPARE(closed->kind, FileErrorKind::WriteFailed);

    SessionWriter flushed;
    QVERIFY(!flushed.open("/dev/full", specMetadata()));
    const std::optional<accelnav::io::FileError> flushFailure = flushed.flush();
    QVERIFY(flushFailure);
    QCOMPARE(text(flushFailure->reason), QStringLiteral("cannot write: No space left on device"));
}

void TestSessionWriter::missingDirectoryIsAnOpenError()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/no/such/dir/s.csv").toStdString();
    SessionWriter writer;
    const std::optional<accelnav::io::FileError> failure = writer.open(path, specMetadata());
    QVERIFY(failure);
    QCOMPARE(failure->kind, FileErrorKind::OpenFailed);
    QCOMPARE(text(failure->toString()), text(path) + ": cannot create: No such file or directory");
    const std::optional<accelnav::io::FileError> write = writer.write(makeSample(0.0, 0.0, 0.0, 1.0, false));
    QVERIFY(write);
    QCOMPARE(write->kind, FileErrorKind::NotOpen);
}

void TestSessionWriter::readOnlyDirectoryIsAnOpenError()
{
    if (::geteuid() == 0)
        QSKIP("root ignores directory permissions");
    QTemporaryDir dir;
    QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
    const std::string path = (dir.path() + "/s.csv").toStdString();
    SessionWriter writer;
    const std::optional<accelnav::io::FileError> failure = writer.open(path, specMetadata());
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QVERIFY(failure);
    QCOMPARE(text(failure->toString()), text(path) + ": cannot create: Permission denied");
}

void TestSessionWriter::useAfterCloseIsNotOpen()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/closed.csv").toStdString();
    SessionWriter writer;
    QVERIFY(!writer.open(path, specMetadata()));
    QVERIFY(!writer.sync());
    QVERIFY(!writer.close());
    QVERIFY(!writer.isOpen());
    const std::optional<accelnav::io::FileError> late = writer.write(makeSample(0.0, 0.0, 0.0, 1.0, false));
    QVERIFY(late);
    QCOMPARE(text(late->toString()), text(path) + ": the session file is not open");
    QVERIFY(!writer.close());   // closing twice is harmless
}

void TestSessionWriter::writesTheGyroColumnsAndRangeWhenAsked()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/gyro.csv").toStdString();
    SessionWriter::Settings settings;
    settings.gyroColumns = SessionWriter::GyroColumns::Present;
    SessionWriter writer(settings);
    SessionMetadata metadata = specMetadata();
    metadata.device = "MPU-6050";
    metadata.rangeG = 4.0;
    metadata.gyroRangeDps = 500.0;
    metadata.set("gyro_range_dps", "1");   // typed field wins over a stray entry
    QVERIFY(!writer.open(path, metadata));
    QVERIFY(!writer.write(makeGyroSample(0.0, Vec3(0.015625, -0.03125, 1.0), Vec3(0.5, -1.25, 90.0), false)));
    QVERIFY(!writer.write(makeGyroSample(1.0 / 120.0, Vec3(0.0, 0.0, 1.0), Vec3(1.0 / 3.0, -250.0, 0.0), true)));
    QVERIFY(!writer.close());
    QVERIFY(writer.hasGyroColumns());
    // docs/formats.md §2.2's 6-axis example, byte for byte.
    QCOMPARE(text(fileText(path)), QStringLiteral("# accelnav-session: 1\n"
                                                  "# sample_rate_hz: 120\n"
                                                  "# device: MPU-6050\n"
                                                  "# range_g: 4\n"
                                                  "# gyro_range_dps: 500\n"
                                                  "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps,button\n"
                                                  "0.000000,0.015625,-0.031250,1.000000,0.500000,-1.250000,90.000000,0\n"
                                                  "0.008333,0.000000,0.000000,1.000000,0.333333,-250.000000,0.000000,1\n"));
    SessionReader reader;
    QVERIFY(reader.open(path));
    QVERIFY(reader.hasGyroColumns());
    QCOMPARE(reader.metadata().gyroRangeDps.value_or(0.0), 500.0);
}

void TestSessionWriter::gyroRoundTripIsExactToThePrintedPrecision()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/gyro_random.csv").toStdString();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> accel(-8.0, 8.0);
    std::uniform_real_distribution<double> rate(-2000.0, 2000.0);
    std::vector<Sample> written;
    for (int i = 0; i < 3000; ++i)
        written.push_back(makeGyroSample(i / 200.0, Vec3(accel(rng), accel(rng), accel(rng)),
                                         Vec3(rate(rng), rate(rng), rate(rng)), rng() % 2 == 0));
    SessionWriter::Settings settings;
    settings.gyroColumns = SessionWriter::GyroColumns::Present;
    settings.sensorColumn = true;
    SessionWriter writer(settings);
    QVERIFY(!writer.open(path, specMetadata()));
    for (const Sample& sample : written)
        QVERIFY(!writer.write(sample));
    QVERIFY(!writer.close());

    const accelnav::io::SessionData data = accelnav::io::readSession(path);
    QVERIFY(!data.error);
    QVERIFY(data.hasGyro);
    QVERIFY(data.hasSensorColumn);
    QCOMPARE(data.samples.size(), written.size());
    for (std::size_t i = 0; i < written.size(); ++i) {
        const Sample& a = written[i];
        const Sample& b = data.samples[i];
        QVERIFY(b.hasGyro);
        QVERIFY(withinPrintedPrecision(a.tS, b.tS, 6));
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            QVERIFY(withinPrintedPrecision(a.accelG[axis], b.accelG[axis], 6));
            QVERIFY(withinPrintedPrecision(a.gyroDps[axis], b.gyroDps[axis], 6));
        }
        QCOMPARE(b.button, a.button);
    }
}

void TestSessionWriter::firstSampleDecidesTheGyroColumns()
{
    QTemporaryDir dir;
    SessionWriter::Settings settings;
    settings.gyroColumns = SessionWriter::GyroColumns::FromFirstSample;
    for (const bool gyro : {true, false}) {
        const std::string path = (dir.path() + (gyro ? "/first_gyro.csv" : "/first_accel.csv")).toStdString();
        SessionWriter writer(settings);
        QVERIFY(!writer.open(path, specMetadata()));
        QVERIFY(!writer.hasGyroColumns());
        Sample sample = makeGyroSample(0.5, Vec3(0.0, 0.0, 1.0), Vec3(1.0, 2.0, 3.0), false);
        sample.hasGyro = gyro;
        QVERIFY(!writer.write(sample));
        QCOMPARE(writer.hasGyroColumns(), gyro);
        QVERIFY(!writer.close());
        const std::string columns = gyro ? "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps,button\n0.500000,0.000000,0.000000,"
                                           "1.000000,1.000000,2.000000,3.000000,0\n"
                                         : "t_s,ax_g,ay_g,az_g,button\n0.500000,0.000000,0.000000,1.000000,0\n";
        QVERIFY(fileText(path).ends_with("# range_g: 2\n" + columns));
    }
    // No sample at all: the file still has its (accelerometer-only) column names.
    const std::string empty = (dir.path() + "/first_none.csv").toStdString();
    SessionWriter writer(settings);
    QVERIFY(!writer.open(empty, specMetadata()));
    QVERIFY(!writer.close());
    QVERIFY(fileText(empty).ends_with("# range_g: 2\nt_s,ax_g,ay_g,az_g,button\n"));
}

void TestSessionWriter::refusesASampleWhoseGyroDoesNotMatchTheColumns()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/mixed.csv").toStdString();
    SessionWriter::Settings settings;
    settings.gyroColumns = SessionWriter::GyroColumns::Present;
    SessionWriter writer(settings);
    QVERIFY(!writer.open(path, specMetadata()));
    const std::optional<accelnav::io::FileError> noGyro = writer.write(makeSample(0.0, 0.0, 0.0, 1.0, false));
    QVERIFY(noGyro);
    QCOMPARE(noGyro->kind, FileErrorKind::InvalidValue);
    QCOMPARE(text(noGyro->toString()),
             text(path) + ": sample 1 not written: no gyroscope reading in a session with gyro columns");
    Sample nanRate = makeGyroSample(0.0, Vec3(0.0, 0.0, 1.0), Vec3(0.0, NAN, 0.0), false);
    QVERIFY(writer.write(nanRate));
    QVERIFY(!writer.write(makeGyroSample(0.0, Vec3(0.0, 0.0, 1.0), Vec3(0.0, 1.0, 0.0), false)));
    QVERIFY(!writer.close());
    QCOMPARE(writer.samplesWritten(), std::int64_t{1});

    // The other way: an accelerometer-only writer does not drop a gyro reading silently.
    SessionWriter accelOnly;
    QVERIFY(!accelOnly.open((dir.path() + "/accel.csv").toStdString(), specMetadata()));
    const std::optional<accelnav::io::FileError> gyro =
        accelOnly.write(makeGyroSample(0.0, Vec3(0.0, 0.0, 1.0), Vec3(0.0, 1.0, 0.0), false));
    QVERIFY(gyro);
    QVERIFY(gyro->reason.ends_with("a gyroscope reading in a session without gyro columns"));
    QVERIFY(!accelOnly.close());
}

void TestSessionWriter::refusesABadGyroRange()
{
    QTemporaryDir dir;
    SessionMetadata metadata = specMetadata();
    metadata.gyroRangeDps = -250.0;
    SessionWriter writer;
    const std::optional<accelnav::io::FileError> problem = writer.open((dir.path() + "/range.csv").toStdString(), metadata);
    QVERIFY(problem);
    QCOMPARE(problem->kind, FileErrorKind::InvalidValue);
    QVERIFY(problem->reason.ends_with("gyro_range_dps must be a positive number"));
}

QTEST_APPLESS_MAIN(TestSessionWriter)
#include "tst_session_writer.moc"
