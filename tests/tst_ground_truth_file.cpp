// Tests of the simulator's ground-truth file (docs/formats.md §4): a bit-exact round trip of the
// device errors, strokes and settings, seeds beyond the int64 range, the truth of a
// real simulator run, and the refusals with their exact "file: reason".

#include "io/ground_truth_file.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <random>

using accelnav::dsp::GroundTruthStroke;
using accelnav::dsp::Mat3;
using accelnav::dsp::Vec3;
using accelnav::io::FileErrorKind;
using accelnav::io::GroundTruth;

Q_DECLARE_METATYPE(accelnav::io::FileErrorKind)

namespace {

GroundTruth randomTruth(std::uint64_t seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    GroundTruth truth;
    truth.seed = seed;
    truth.sampleRateHz = 120.0;
    truth.device.biasG = Vec3(0.05 * unit(rng), 0.05 * unit(rng), 0.05 * unit(rng));
    Mat3 matrix = Mat3::Identity();
    for (Eigen::Index r = 0; r < 3; ++r)
        for (Eigen::Index c = 0; c < 3; ++c)
            matrix(r, c) += 0.03 * unit(rng);
    truth.device.sensorMatrix = matrix;
    double tS = 1.0;
    for (int i = 0; i < 40; ++i) {
        GroundTruthStroke stroke;
        stroke.index = i;
        stroke.motionStartS = tS + 0.3 * unit(rng);
        stroke.motionEndS = stroke.motionStartS + 0.5735 + 0.1 * unit(rng);
        stroke.pressS = stroke.motionStartS + 0.1 + 0.05 * unit(rng);
        stroke.releaseS = stroke.motionEndS + 0.1 + 0.05 * unit(rng);
        stroke.displacementCm = Vec3(0.2 * unit(rng), 3.0 + 0.1 * unit(rng), 0.01 * unit(rng));
        stroke.lengthCm = stroke.displacementCm.norm();
        stroke.peakAccelG = 0.05 + 0.01 * unit(rng);
        truth.strokes.push_back(stroke);
        tS += 2.6;
    }
    return truth;
}

void compareTruths(const GroundTruth& a, const GroundTruth& b)
{
    QCOMPARE(b.seed, a.seed);
    QCOMPARE(b.sampleRateHz, a.sampleRateHz);
    QVERIFY(b.device.biasG == a.device.biasG);
    QVERIFY(b.device.sensorMatrix == a.device.sensorMatrix);
    QCOMPARE(b.strokes.size(), a.strokes.size());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
        QCOMPARE(b.strokes[i].index, a.strokes[i].index);
        // Bit-exact: the file prints each double in its shortest exact form.
        QVERIFY(b.strokes[i].motionStartS == a.strokes[i].motionStartS);
        QVERIFY(b.strokes[i].motionEndS == a.strokes[i].motionEndS);
        QVERIFY(b.strokes[i].pressS == a.strokes[i].pressS);
        QVERIFY(b.strokes[i].releaseS == a.strokes[i].releaseS);
        QVERIFY(b.strokes[i].displacementCm == a.strokes[i].displacementCm);
        QVERIFY(b.strokes[i].lengthCm == a.strokes[i].lengthCm);
        QVERIFY(b.strokes[i].peakAccelG == a.strokes[i].peakAccelG);
    }
}

const char* const kMinimal = R"({"format": "accelnav-ground-truth", "version": 1, "seed": 5, "sample_rate_hz": 120,
 "device": {"bias_g": [0.01, 0, 0], "sensor_matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]},
 "strokes": [{"index": 0, "motion_start_s": 1, "motion_end_s": 1.5, "press_s": 1.1, "release_s": 1.6,
              "displacement_cm": [0, 3, 0], "length_cm": 3, "peak_accel_g": 0.05}]})";

} // namespace

class TestGroundTruthFile final : public QObject {
    Q_OBJECT

private slots:
    void roundTripIsBitExact();
    void settingsRoundTripWhenPresent();
    void seedsBeyondInt64AreKeptExactly();
    void documentHasTheFormatFields();
    void simulatorRunIsWrittenAsItsTruth();
    void minimalFileIsAccepted();
    void refusesBadFiles_data();
    void refusesBadFiles();
    void imuFieldsRoundTripBitExactly();
    void imuSimulatorRunIsWrittenAsItsTruth();
    void accelerometerOnlyFilesHaveNoImuFields();
};

void TestGroundTruthFile::minimalFileIsAccepted()
{
    GroundTruth read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseGroundTruth(kMinimal, "gt.json", read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    QCOMPARE(read.seed, std::uint64_t{5});
    QCOMPARE(read.strokes.size(), std::size_t{1});
    QCOMPARE(read.strokes[0].releaseS, 1.6);
    QCOMPARE(read.device.biasG.x(), 0.01);
}

void TestGroundTruthFile::roundTripIsBitExact()
{
    const GroundTruth truth = randomTruth(42);
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/ground_truth.json").toStdString();
    QVERIFY(!accelnav::io::writeGroundTruth(path, truth));
    GroundTruth read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::readGroundTruth(path, read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    compareTruths(truth, read);
    QVERIFY(!read.settings);
}

void TestGroundTruthFile::settingsRoundTripWhenPresent()
{
    GroundTruth truth = randomTruth(3);
    accelnav::dsp::SimulatorSettings settings;
    settings.seed = 3;
    settings.strokes = 40;
    settings.lengthCm = 2.5;
    settings.noiseMg = 3.3;
    settings.directionDeg = 37.5;
    settings.releaseLagSdS = 0.0123;
    truth.settings = settings;
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    GroundTruth read;
    QVERIFY(!accelnav::io::parseGroundTruth(json, "gt.json", read));
    QVERIFY(read.settings);
    QCOMPARE(read.settings->seed, std::uint64_t{3});
    QCOMPARE(read.settings->strokes, 40);
    QCOMPARE(read.settings->lengthCm, 2.5);
    QCOMPARE(read.settings->noiseMg, 3.3);
    QCOMPARE(read.settings->directionDeg, 37.5);
    QCOMPARE(read.settings->releaseLagSdS, 0.0123);
    QCOMPARE(read.settings->durationMeanS, settings.durationMeanS);
    QCOMPARE(read.settings->countsPerG, settings.countsPerG);
}

void TestGroundTruthFile::seedsBeyondInt64AreKeptExactly()
{
    GroundTruth truth = randomTruth(1);
    truth.seed = std::numeric_limits<std::uint64_t>::max() - 12;
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    QVERIFY(json.contains("\"seed\": \"18446744073709551603\""));
    GroundTruth read;
    QVERIFY(!accelnav::io::parseGroundTruth(json, "gt.json", read));
    QCOMPARE(read.seed, truth.seed);

    truth.seed = (std::uint64_t{1} << 53) + 1;   // not exact as a double, exact as an integer
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    QVERIFY(json.contains("\"seed\": 9007199254740993,"));
    QVERIFY(!accelnav::io::parseGroundTruth(json, "gt.json", read));
    QCOMPARE(read.seed, truth.seed);
}

void TestGroundTruthFile::documentHasTheFormatFields()
{
    const GroundTruth truth = randomTruth(9);
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    const QJsonObject root = QJsonDocument::fromJson(json).object();
    QCOMPARE(root.value("format").toString(), QStringLiteral("accelnav-ground-truth"));
    QCOMPARE(root.value("version").toInt(), 1);
    QCOMPARE(root.value("seed").toInteger(), 9);
    QCOMPARE(root.value("sample_rate_hz").toDouble(), 120.0);
    const QJsonObject device = root.value("device").toObject();
    QCOMPARE(device.value("bias_g").toArray().size(), 3);
    QCOMPARE(device.value("sensor_matrix").toArray().at(1).toArray().at(2).toDouble(), truth.device.sensorMatrix(1, 2));
    const QJsonArray strokes = root.value("strokes").toArray();
    QCOMPARE(strokes.size(), 40);
    const QJsonObject stroke = strokes.at(5).toObject();
    QCOMPARE(stroke.size(), 8);
    QCOMPARE(stroke.value("index").toInt(), 5);
    QCOMPARE(stroke.value("motion_start_s").toDouble(), truth.strokes[5].motionStartS);
    QCOMPARE(stroke.value("motion_end_s").toDouble(), truth.strokes[5].motionEndS);
    QCOMPARE(stroke.value("press_s").toDouble(), truth.strokes[5].pressS);
    QCOMPARE(stroke.value("release_s").toDouble(), truth.strokes[5].releaseS);
    QCOMPARE(stroke.value("displacement_cm").toArray().at(1).toDouble(), truth.strokes[5].displacementCm.y());
    QCOMPARE(stroke.value("length_cm").toDouble(), truth.strokes[5].lengthCm);
    QCOMPARE(stroke.value("peak_accel_g").toDouble(), truth.strokes[5].peakAccelG);
}

void TestGroundTruthFile::simulatorRunIsWrittenAsItsTruth()
{
    accelnav::dsp::SimulatorSettings settings;
    settings.seed = 11;
    settings.strokes = 3;
    accelnav::dsp::PointerSimulator simulator(settings);
    accelnav::dsp::Sample sample;
    int samples = 0;
    while (simulator.next(sample) && samples < 1000000)
        ++samples;
    const GroundTruth truth = accelnav::io::groundTruthOf(simulator);
    QCOMPARE(truth.seed, std::uint64_t{11});
    QCOMPARE(truth.strokes.size(), std::size_t{3});
    QVERIFY(truth.settings);
    QVERIFY(truth.device.sensorMatrix == simulator.device().sensorMatrix);
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    GroundTruth read;
    QVERIFY(!accelnav::io::parseGroundTruth(json, "sim.json", read));
    compareTruths(truth, read);
    for (const GroundTruthStroke& stroke : read.strokes) {
        QVERIFY(stroke.motionEndS > stroke.motionStartS);
        QVERIFY(std::abs(stroke.lengthCm - 3.0) < 1e-9);   // lengthSdCm = 0 by default
    }
}

void TestGroundTruthFile::refusesBadFiles_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("message");
    const QByteArray minimal(kMinimal);
    const auto with = [&minimal](const char* from, const char* to) {
        QByteArray changed = minimal;
        return changed.replace(from, to);
    };
    QTest::newRow("calibration instead") << with("accelnav-ground-truth", "accelnav-calibration")
                                         << FileErrorKind::WrongFormat
                                         << "gt.json: format must be \"accelnav-ground-truth\", found \"accelnav-calibration\"";
    QTest::newRow("version 3") << with("\"version\": 1", "\"version\": 3") << FileErrorKind::UnsupportedVersion
                               << "gt.json: unsupported version 3 (this build reads 1)";
    QTest::newRow("missing seed") << with("\"seed\": 5, ", "") << FileErrorKind::MissingField
                                  << "gt.json: missing field \"seed\"";
    QTest::newRow("negative seed") << with("\"seed\": 5", "\"seed\": -5") << FileErrorKind::InvalidValue
                                   << "gt.json: \"seed\" must be from 0 to 9223372036854775807, found -5";
    QTest::newRow("seed text not a number") << with("\"seed\": 5", "\"seed\": \"five\"") << FileErrorKind::WrongType
                                            << "gt.json: \"seed\" must be a non-negative integer";
    QTest::newRow("zero sample rate") << with("\"sample_rate_hz\": 120", "\"sample_rate_hz\": 0")
                                      << FileErrorKind::InvalidValue
                                      << "gt.json: \"sample_rate_hz\" must be positive, found 0";
    QTest::newRow("missing device") << with("\"device\"", "\"devices\"") << FileErrorKind::MissingField
                                    << "gt.json: missing field \"device\"";
    QTest::newRow("matrix of two rows") << with("[[1, 0, 0], [0, 1, 0], [0, 0, 1]]", "[[1, 0, 0], [0, 1, 0]]")
                                        << FileErrorKind::WrongArrayLength
                                        << "gt.json: \"device.sensor_matrix\" must have 3 rows, found 2";
    QTest::newRow("missing strokes") << with("\"strokes\"", "\"stroke\"") << FileErrorKind::MissingField
                                     << "gt.json: missing field \"strokes\"";
    QTest::newRow("stroke not an object") << with("[{\"index\"", "[7, {\"index\"") << FileErrorKind::WrongType
                                          << "gt.json: \"strokes[0]\" must be an object";
    QTest::newRow("stroke without length") << with("\"length_cm\": 3, ", "") << FileErrorKind::MissingField
                                           << "gt.json: missing field \"strokes[0].length_cm\"";
    QTest::newRow("negative length") << with("\"length_cm\": 3", "\"length_cm\": -3") << FileErrorKind::InvalidValue
                                     << "gt.json: \"strokes[0].length_cm\" must be zero or positive, found -3";
    QTest::newRow("displacement text") << with("[0, 3, 0]", "\"3 cm\"") << FileErrorKind::WrongType
                                       << "gt.json: \"strokes[0].displacement_cm\" must be an array of 3 numbers";
    QTest::newRow("bad settings field") << with("\"strokes\": [", "\"settings\": {\"noise_mg\": \"4\"}, \"strokes\": [")
                                        << FileErrorKind::WrongType << "gt.json: \"settings.noise_mg\" must be a number";
    QTest::newRow("orientation of three numbers")
        << with("\"peak_accel_g\": 0.05}", "\"peak_accel_g\": 0.05, \"orientation_end\": [1, 0, 0]}")
        << FileErrorKind::WrongType << "gt.json: \"strokes[0].orientation_end\" must be 4 numbers [w, x, y, z]";
    QTest::newRow("orientation not unit")
        << with("\"peak_accel_g\": 0.05}", "\"peak_accel_g\": 0.05, \"orientation_end\": [1, 0, 0, 0.1]}")
        << FileErrorKind::InvalidValue << "gt.json: \"strokes[0].orientation_end\" must be a unit quaternion";
    QTest::newRow("heading text")
        << with("\"peak_accel_g\": 0.05}", "\"peak_accel_g\": 0.05, \"heading_end_deg\": \"north\"}")
        << FileErrorKind::WrongType << "gt.json: \"strokes[0].heading_end_deg\" must be a number";
    QTest::newRow("imu without tip offset")
        << with("\"strokes\": [", "\"imu\": {\"gyro_bias_dps\": [1, 2, 3], \"gyro_scale_matrix\": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "
                                 "\"orientation_start\": [1, 0, 0, 0]}, \"strokes\": [")
        << FileErrorKind::MissingField << "gt.json: missing field \"imu.tip_offset_cm\"";
    QTest::newRow("syntax error on line 3") << with("\"press_s\": 1.1,", "\"press_s\" 1.1,") << FileErrorKind::InvalidJson
                                            << "gt.json:3: invalid JSON: missing ':' after a name";
}

void TestGroundTruthFile::refusesBadFiles()
{
    QFETCH(QByteArray, json);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, message);
    GroundTruth out;
    out.seed = 77;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseGroundTruth(json, "gt.json", out);
    QVERIFY(failure);
    QCOMPARE(QString::fromStdString(failure->toString()), message);
    QCOMPARE(failure->kind, kind);
    QCOMPARE(out.seed, std::uint64_t{77});
}

void TestGroundTruthFile::imuFieldsRoundTripBitExactly()
{
    GroundTruth truth = randomTruth(9);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (GroundTruthStroke& stroke : truth.strokes) {
        stroke.tipEndCm = Vec3(5.0 * unit(rng), 5.0 * unit(rng), 0.0);
        stroke.headingEndDeg = 180.0 * unit(rng);
        stroke.orientationEnd = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
    }
    accelnav::io::GroundTruthImu imu;
    imu.gyro.biasDps = Vec3(1.5, -0.25, 0.125 * unit(rng));
    imu.gyro.scaleMatrix(0, 1) = 0.001 * unit(rng);
    imu.tipOffsetCm = Vec3(1.0, -2.0, -11.0 + unit(rng));
    imu.orientationStart = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Vec3(1.0, 2.0, 0.5).normalized()));
    truth.imu = imu;
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    GroundTruth read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseGroundTruth(json, "gt.json", read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    compareTruths(truth, read);
    for (std::size_t i = 0; i < truth.strokes.size(); ++i) {
        QVERIFY(read.strokes[i].tipEndCm && *read.strokes[i].tipEndCm == *truth.strokes[i].tipEndCm);
        QVERIFY(read.strokes[i].headingEndDeg && *read.strokes[i].headingEndDeg == *truth.strokes[i].headingEndDeg);
        QVERIFY(read.strokes[i].orientationEnd
                && read.strokes[i].orientationEnd->coeffs() == truth.strokes[i].orientationEnd->coeffs());
    }
    QVERIFY(read.imu);
    QVERIFY(read.imu->gyro.biasDps == imu.gyro.biasDps);
    QVERIFY(read.imu->gyro.scaleMatrix == imu.gyro.scaleMatrix);
    QVERIFY(read.imu->tipOffsetCm == imu.tipOffsetCm);
    QVERIFY(read.imu->orientationStart.coeffs() == imu.orientationStart.coeffs());
}

void TestGroundTruthFile::imuSimulatorRunIsWrittenAsItsTruth()
{
    accelnav::dsp::ImuPointerSettings settings;
    settings.base.seed = 21;
    settings.base.strokes = 3;
    accelnav::dsp::ImuPointerSimulator simulator(settings);
    accelnav::dsp::Sample sample;
    while (simulator.next(sample)) {
    }
    const GroundTruth truth = accelnav::io::groundTruthOf(simulator);
    QCOMPARE(truth.strokes.size(), std::size_t{3});
    QCOMPARE(truth.sampleRateHz, 200.0);
    QVERIFY(truth.imu);
    QVERIFY(truth.imu->tipOffsetCm == simulator.tipOffsetCm());
    QVERIFY(truth.imu->gyro.biasDps == simulator.gyro().biasDps);
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    QVERIFY(json.contains("\"tip_end_cm\""));
    QVERIFY(json.contains("\"orientation_end\""));
    GroundTruth read;
    QVERIFY(!accelnav::io::parseGroundTruth(json, "gt.json", read));
    // The tip's end is the sum of the strokes' displacements from the start.
    Vec3 sumCm = Vec3::Zero();
    for (const GroundTruthStroke& stroke : read.strokes) {
        sumCm += stroke.displacementCm;
        QVERIFY((*stroke.tipEndCm - sumCm).norm() < 1e-12);
    }
}

void TestGroundTruthFile::accelerometerOnlyFilesHaveNoImuFields()
{
    const GroundTruth truth = randomTruth(5);
    QByteArray json;
    QVERIFY(!accelnav::io::groundTruthToJson(truth, json));
    QVERIFY(!json.contains("imu"));
    QVERIFY(!json.contains("tip_end_cm"));
    QVERIFY(!json.contains("heading_end_deg"));
    QVERIFY(!json.contains("orientation_end"));
    GroundTruth read;
    QVERIFY(!accelnav::io::parseGroundTruth(kMinimal, "gt.json", read));
    QVERIFY(!read.imu);
    QVERIFY(!read.strokes[0].tipEndCm && !read.strokes[0].headingEndDeg && !read.strokes[0].orientationEnd);
}

QTEST_APPLESS_MAIN(TestGroundTruthFile)
#include "tst_ground_truth_file.moc"
