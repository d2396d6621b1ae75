// Tests of the calibration file (docs/formats.md §3): the JSON fields written for both models,
// a bit-exact round trip, and every refusal with its exact "file: reason".

#include "io/calibration_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <sys/stat.h>

#include <cmath>
#include <random>
#include <string>
#include <thread>

using accelnav::dsp::Calibration;
using accelnav::dsp::CalibrationModel;
using accelnav::dsp::CalibrationPose;
using accelnav::dsp::Mat3;
using accelnav::dsp::Vec3;
using accelnav::io::FileErrorKind;

Q_DECLARE_METATYPE(accelnav::io::FileErrorKind)

namespace {

QString text(const std::string& value)
{
    return QString::fromStdString(value);
}

/// The seed's six-position calibration (Table 4.1) with the facts a fit would add.
Calibration seedCalibration()
{
    Calibration calibration = Calibration::fromSeedTable41();
    calibration.residualMg = 1.9;
    calibration.misalignmentDeg = Vec3(0.12, -0.3, 0.05);
    calibration.created = "2026-12-13T10:00:00Z";
    calibration.rangeG = 2.0;
    calibration.sensorIndex = 3;
    const char* labels[] = {"x+", "x-", "y+", "y-", "z+", "z-"};
    for (int i = 0; i < 6; ++i) {
        CalibrationPose pose;
        pose.label = labels[i];
        pose.meanRawG = Vec3::Zero();
        pose.meanRawG[i / 2] = i % 2 == 0 ? 1.0 + 0.01 * i : -1.0 + 0.003 * i;
        pose.stdMg = 3.5 + i;
        pose.startS = 4.5 * i + 0.1;
        pose.durationS = 3.0;
        pose.sampleCount = 360;
        pose.residualMg = 0.25 * (i - 3);
        calibration.poses.push_back(pose);
    }
    return calibration;
}

Calibration fullCalibration()
{
    Calibration calibration;
    calibration.model = CalibrationModel::Full;
    calibration.biasG = Vec3(0.0123456789, -0.02, 0.031);
    Mat3 matrix;
    matrix << 0.98, 0.012, -0.0071, 0.0049, 1.021, 0.013, -0.002, 0.0088, 0.9912345678901234;
    calibration.matrix = matrix;
    calibration.scale = Vec3(1.0 / 0.98, 1.0 / 1.021, 1.0 / 0.9912345678901234);
    calibration.gravityG = 0.99987;
    calibration.residualMg = 0.73;
    calibration.device = "ZSTAR3 MMA7456L \"bench\" board";
    calibration.resolutionMode = "10-bit";
    calibration.rangeG = 8.0;
    calibration.created = "2026-12-13T11:22:33Z";
    return calibration;
}

QByteArray toJson(const Calibration& calibration)
{
    QByteArray json;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::calibrationToJson(calibration, json);
    return failure ? QByteArray() : json;
}

/// A minimal valid six-position file; rows replace one part of it.
const char* const kMinimal = R"({"format": "accelnav-calibration", "version": 1, "model": "six-position",
 "bias_g": [0.04, 0.004, 0.027], "scale": [1.05, 1.01, 1.007]})";

void compareCalibrations(const Calibration& a, const Calibration& b)
{
    QCOMPARE(a.model, b.model);
    QVERIFY(a.biasG == b.biasG);
    QVERIFY(a.scale == b.scale);
    if (a.model == CalibrationModel::Full)
        QVERIFY(a.matrix == b.matrix);
    QVERIFY(a.misalignmentDeg == b.misalignmentDeg);
    QCOMPARE(a.gravityG, b.gravityG);
    QCOMPARE(a.residualMg, b.residualMg);
    QCOMPARE(a.created, b.created);
    QCOMPARE(a.device, b.device);
    QCOMPARE(a.rangeG, b.rangeG);
    QCOMPARE(a.resolutionMode, b.resolutionMode);
    QCOMPARE(a.sensorIndex, b.sensorIndex);
    QCOMPARE(a.poses.size(), b.poses.size());
    for (std::size_t i = 0; i < a.poses.size(); ++i) {
        QCOMPARE(a.poses[i].label, b.poses[i].label);
        QVERIFY(a.poses[i].meanRawG == b.poses[i].meanRawG);
        QCOMPARE(a.poses[i].stdMg, b.poses[i].stdMg);
        QCOMPARE(a.poses[i].startS, b.poses[i].startS);
        QCOMPARE(a.poses[i].durationS, b.poses[i].durationS);
        QCOMPARE(a.poses[i].sampleCount, b.poses[i].sampleCount);
        QCOMPARE(a.poses[i].residualMg, b.poses[i].residualMg);
    }
}

} // namespace

class TestCalibrationFile final : public QObject {
    Q_OBJECT

private slots:
    void sixPositionJsonHoldsTheSeedTable41Values();
    void fullModelJsonHoldsTheMatrix();
    void roundTripIsBitExact_data();
    void roundTripIsBitExact();
    void refusesBadFilesNamingTheField_data();
    void refusesBadFilesNamingTheField();
    void writerRefusesWhatTheReaderWouldRefuse();
    void fileErrorsNameThePath();
    void mutatedJsonNeverCrashes();
    void pointerFieldsRoundTrip();
    void filesWithoutPointerFieldsAreWrittenAsBefore();
    void tipOnlyCalibrationIsAnIdentityWithATip();
    void refusesBadPointerFieldsNamingTheLine_data();
    void refusesBadPointerFieldsNamingTheLine();
    void aPipeIsWrittenIntoNotReplaced();
};

void TestCalibrationFile::sixPositionJsonHoldsTheSeedTable41Values()
{
    const QJsonDocument document = QJsonDocument::fromJson(toJson(seedCalibration()));
    QVERIFY(document.isObject());
    const QJsonObject root = document.object();
    QCOMPARE(root.value("format").toString(), QStringLiteral("accelnav-calibration"));
    QCOMPARE(root.value("version").toInt(), 1);
    QCOMPARE(root.value("model").toString(), QStringLiteral("six-position"));
    QVERIFY(!root.contains("matrix"));   // docs/formats.md §3: full model only
    // seed Table 4.1 through eqs. 2.5 and 2.6, computed here from the printed readings.
    const double plus[3] = {1.095238095, 1.015079365, 1.034126984};
    const double minus[3] = {-1.014578032, -1.007142857, -0.98015873};
    const QJsonArray bias = root.value("bias_g").toArray();
    const QJsonArray scale = root.value("scale").toArray();
    QCOMPARE(bias.size(), 3);
    QCOMPARE(scale.size(), 3);
    for (int axis = 0; axis < 3; ++axis) {
        QVERIFY(std::abs(bias.at(axis).toDouble() - (plus[axis] + minus[axis]) / 2.0) < 1e-15);
        QVERIFY(std::abs(scale.at(axis).toDouble() - (plus[axis] - minus[axis]) / 2.0) < 1e-15);
    }
    QVERIFY(std::abs(bias.at(0).toDouble() - 0.0403300315) < 1e-12);
    QCOMPARE(root.value("residual_mg").toDouble(), 1.9);
    QCOMPARE(root.value("device").toString(), QStringLiteral("ZSTAR3 MMA7456L"));
    QCOMPARE(root.value("range_g").toDouble(), 2.0);
    QCOMPARE(root.value("resolution_mode").toString(), QStringLiteral("8-bit"));
    QCOMPARE(root.value("sensor_index").toInt(), 3);
    QCOMPARE(root.value("gravity_g").toDouble(), 1.0);
    QCOMPARE(root.value("created").toString(), QStringLiteral("2026-12-13T10:00:00Z"));
    QCOMPARE(root.value("misalignment_deg").toArray().at(1).toDouble(), -0.3);
    const QJsonArray poses = root.value("poses").toArray();
    QCOMPARE(poses.size(), 6);
    const QJsonObject pose = poses.at(2).toObject();
    QCOMPARE(pose.value("label").toString(), QStringLiteral("y+"));
    QCOMPARE(pose.value("mean_raw_g").toArray().at(1).toDouble(), 1.02);
    QCOMPARE(pose.value("std_mg").toDouble(), 5.5);
    QCOMPARE(pose.value("start_s").toDouble(), 9.1);
    QCOMPARE(pose.value("duration_s").toDouble(), 3.0);
    QCOMPARE(pose.value("samples").toInt(), 360);
    QCOMPARE(pose.value("residual_mg").toDouble(), -0.25);
    // "format" comes first so a person (or `head`) sees what the file is.
    QVERIFY(toJson(seedCalibration()).startsWith("{\n  \"format\": \"accelnav-calibration\",\n  \"version\": 1,"));
}

void TestCalibrationFile::fullModelJsonHoldsTheMatrix()
{
    const QJsonObject root = QJsonDocument::fromJson(toJson(fullCalibration())).object();
    QCOMPARE(root.value("model").toString(), QStringLiteral("full"));
    const QJsonArray matrix = root.value("matrix").toArray();
    QCOMPARE(matrix.size(), 3);
    QCOMPARE(matrix.at(0).toArray().at(1).toDouble(), 0.012);
    QCOMPARE(matrix.at(2).toArray().at(2).toDouble(), 0.9912345678901234);
    QCOMPARE(root.value("gravity_g").toDouble(), 0.99987);
    QCOMPARE(root.value("device").toString(), QStringLiteral("ZSTAR3 MMA7456L \"bench\" board"));
}

void TestCalibrationFile::roundTripIsBitExact_data()
{
    QTest::addColumn<bool>("full");
    QTest::newRow("six-position, seed Table 4.1") << false;
    QTest::newRow("full, cross-axis matrix") << true;
}

void TestCalibrationFile::roundTripIsBitExact()
{
    QFETCH(bool, full);
    const Calibration original = full ? fullCalibration() : seedCalibration();
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/cal.json").toStdString();
    QVERIFY(!accelnav::io::writeCalibration(path, original));
    Calibration read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::readCalibration(path, read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    compareCalibrations(original, read);
    QVERIFY(!read.gyroBiasDps && !read.tipOffsetCm && !read.pivotResidualMm);
    // The read calibration corrects a reading exactly as the original does.
    const Vec3 raw(0.3, -0.7, 0.61);
    QVERIFY(read.apply(raw) == original.apply(raw));
}

void TestCalibrationFile::refusesBadFilesNamingTheField_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("message");

    const QByteArray minimal(kMinimal);
    const auto with = [&minimal](const char* from, const char* to) {
        QByteArray changed = minimal;
        return changed.replace(from, to);
    };
    QTest::newRow("wrong format tag") << with("accelnav-calibration", "accelnav-result") << FileErrorKind::WrongFormat
                                      << "cal.json: format must be \"accelnav-calibration\", found \"accelnav-result\"";
    QTest::newRow("missing format") << with("\"format\": \"accelnav-calibration\", ", "")
                                    << FileErrorKind::MissingField << "cal.json: missing field \"format\"";
    QTest::newRow("version 2") << with("\"version\": 1", "\"version\": 2") << FileErrorKind::UnsupportedVersion
                               << "cal.json: unsupported version 2 (this build reads 1)";
    QTest::newRow("version as text") << with("\"version\": 1", "\"version\": \"1\"") << FileErrorKind::WrongType
                                     << "cal.json: \"version\" must be an integer";
    QTest::newRow("identity model") << with("six-position", "identity") << FileErrorKind::InvalidValue
                                    << "cal.json: model \"identity\" is not a calibration (expected \"six-position\" or "
                                       "\"full\")";
    QTest::newRow("unknown model") << with("six-position", "magic") << FileErrorKind::InvalidValue
                                   << "cal.json: model must be \"six-position\" or \"full\", found \"magic\"";
    QTest::newRow("missing bias") << with("\"bias_g\"", "\"bias\"") << FileErrorKind::MissingField
                                  << "cal.json: missing field \"bias_g\"";
    QTest::newRow("six-position without scale")
        << with("\"scale\"", "\"scales\"") << FileErrorKind::MissingField << "cal.json: missing field \"scale\"";
    QTest::newRow("full without matrix") << with("six-position", "full") << FileErrorKind::MissingField
                                         << "cal.json: missing field \"matrix\"";
    QTest::newRow("bias of two numbers") << with("[0.04, 0.004, 0.027]", "[0.04, 0.004]")
                                         << FileErrorKind::WrongArrayLength
                                         << "cal.json: \"bias_g\" must have 3 elements, found 2";
    QTest::newRow("bias not an array") << with("[0.04, 0.004, 0.027]", "0.04") << FileErrorKind::WrongType
                                       << "cal.json: \"bias_g\" must be an array of 3 numbers";
    QTest::newRow("bias element text") << with("0.004", "\"0.004\"") << FileErrorKind::WrongType
                                       << "cal.json: \"bias_g[1]\" must be a number";
    QTest::newRow("null where NaN was written") << with("1.007", "null") << FileErrorKind::WrongType
                                                << "cal.json: \"scale[2]\" must be a number";
    QTest::newRow("zero scale") << with("1.01,", "0,") << FileErrorKind::InvalidValue
                                << "cal.json: \"scale[1]\" must be positive, found 0";
    QTest::newRow("negative scale") << with("[1.05,", "[-1.05,") << FileErrorKind::InvalidValue
                                    << "cal.json: \"scale[0]\" must be positive, found -1.05";
    QTest::newRow("singular matrix")
        << with("\"six-position\"", "\"full\", \"matrix\": [[1, 2, 3], [2, 4, 6], [0, 0, 1]]")
        << FileErrorKind::SingularMatrix << "cal.json: \"matrix\" is singular (determinant 0)";
    QTest::newRow("matrix of two rows") << with("\"six-position\"", "\"full\", \"matrix\": [[1, 0, 0], [0, 1, 0]]")
                                        << FileErrorKind::WrongArrayLength
                                        << "cal.json: \"matrix\" must have 3 rows, found 2";
    QTest::newRow("matrix row of two") << with("\"six-position\"", "\"full\", \"matrix\": [[1, 0, 0], [0, 1], [0, 0, 1]]")
                                       << FileErrorKind::WrongArrayLength
                                       << "cal.json: \"matrix[1]\" must have 3 elements, found 2";
    QTest::newRow("gravity zero") << with("\"model\"", "\"gravity_g\": 0, \"model\"") << FileErrorKind::InvalidValue
                                  << "cal.json: \"gravity_g\" must be positive, found 0";
    QTest::newRow("negative residual") << with("\"model\"", "\"residual_mg\": -1, \"model\"")
                                       << FileErrorKind::InvalidValue
                                       << "cal.json: \"residual_mg\" must be zero or positive, found -1";
    QTest::newRow("sensor index 16") << with("\"model\"", "\"sensor_index\": 16, \"model\"")
                                     << FileErrorKind::InvalidValue
                                     << "cal.json: \"sensor_index\" must be from 0 to 15, found 16";
    QTest::newRow("sensor index fraction") << with("\"model\"", "\"sensor_index\": 1.5, \"model\"")
                                           << FileErrorKind::WrongType << "cal.json: \"sensor_index\" must be an integer";
    QTest::newRow("poses not an array") << with("\"model\"", "\"poses\": {}, \"model\"") << FileErrorKind::WrongType
                                        << "cal.json: \"poses\" must be an array";
    QTest::newRow("pose without mean") << with("\"model\"", "\"poses\": [{\"label\": \"x+\"}], \"model\"")
                                       << FileErrorKind::MissingField
                                       << "cal.json: missing field \"poses[0].mean_raw_g\"";
    QTest::newRow("pose with negative std")
        << with("\"model\"", "\"poses\": [{\"label\": \"x+\", \"mean_raw_g\": [1, 0, 0]}, {\"label\": \"x-\", "
                             "\"mean_raw_g\": [-1, 0, 0], \"std_mg\": -2}], \"model\"")
        << FileErrorKind::InvalidValue << "cal.json: \"poses[1].std_mg\" must be zero or positive, found -2";
    QTest::newRow("pose with negative samples")
        << with("\"model\"", "\"poses\": [{\"label\": \"x+\", \"mean_raw_g\": [1, 0, 0], \"samples\": -5}], \"model\"")
        << FileErrorKind::InvalidValue
        << "cal.json: \"poses[0].samples\" must be from 0 to 9223372036854775807, found -5";
    QTest::newRow("number beyond double range, line 2")
        << with("1.01", "1e400") << FileErrorKind::InvalidJson
        << "cal.json:2: invalid JSON: illegal number (JSON has no NaN or infinity and no number beyond double range)";
    QTest::newRow("missing comma, line 2") << with("1.01,", "1.01") << FileErrorKind::InvalidJson
                                           << "cal.json:2: invalid JSON: missing ',' between values";
    QTest::newRow("cut inside a string") << minimal.left(60) << FileErrorKind::InvalidJson
                                         << "cal.json:1: invalid JSON: unterminated string";
    QTest::newRow("cut after a value") << minimal.left(minimal.indexOf("\"bias_g\"")) << FileErrorKind::InvalidJson
                                       << "cal.json:2: invalid JSON: unterminated object";
    QTest::newRow("empty") << QByteArray() << FileErrorKind::EmptyFile << "cal.json: empty file";
    QTest::newRow("blank") << QByteArray(" \n\t\n") << FileErrorKind::EmptyFile << "cal.json: empty file";
    QTest::newRow("NUL bytes") << QByteArray("{\n\"format\0\0", 11) << FileErrorKind::BinaryData
                               << "cal.json:2: binary data: NUL byte, not a JSON text file";
    QTest::newRow("top-level array") << QByteArray("[1, 2, 3]") << FileErrorKind::WrongFormat
                                     << "cal.json: top level must be a JSON object";
}

void TestCalibrationFile::refusesBadFilesNamingTheField()
{
    QFETCH(QByteArray, json);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, message);
    Calibration out = Calibration::fromSeedTable41();
    const Calibration before = out;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseCalibration(json, "cal.json", out);
    QVERIFY(failure);
    QCOMPARE(text(failure->toString()), message);
    QCOMPARE(failure->kind, kind);
    // A refused file leaves the caller's calibration as it was.
    QVERIFY(out.biasG == before.biasG);
    QVERIFY(out.scale == before.scale);
}

void TestCalibrationFile::writerRefusesWhatTheReaderWouldRefuse()
{
    QByteArray json = "untouched";
    const std::optional<accelnav::io::FileError> identity = accelnav::io::calibrationToJson(Calibration{}, json, "c.json");
    QVERIFY(identity);
    QCOMPARE(identity->kind, FileErrorKind::InvalidValue);
    QCOMPARE(json, QByteArray("untouched"));

    Calibration notFinite = seedCalibration();
    notFinite.biasG.y() = std::nan("");
    const std::optional<accelnav::io::FileError> nan = accelnav::io::calibrationToJson(notFinite, json, "c.json");
    QVERIFY(nan);
    QCOMPARE(text(nan->toString()), QStringLiteral("c.json: \"bias_g\" is not finite"));

    Calibration singular = fullCalibration();
    singular.matrix.row(2) = singular.matrix.row(0);
    const std::optional<accelnav::io::FileError> flat = accelnav::io::calibrationToJson(singular, json, "c.json");
    QVERIFY(flat);
    QCOMPARE(flat->kind, FileErrorKind::SingularMatrix);

    Calibration zeroScale = seedCalibration();
    zeroScale.scale.z() = 0.0;
    const std::optional<accelnav::io::FileError> zero = accelnav::io::calibrationToJson(zeroScale, json, "c.json");
    QVERIFY(zero);
    QCOMPARE(text(zero->reason), QStringLiteral("\"scale[2]\" must be positive, found 0"));
}

void TestCalibrationFile::fileErrorsNameThePath()
{
    QTemporaryDir dir;
    const std::string missing = (dir.path() + "/missing.json").toStdString();
    Calibration out;
    const std::optional<accelnav::io::FileError> notThere = accelnav::io::readCalibration(missing, out);
    QVERIFY(notThere);
    QCOMPARE(notThere->kind, FileErrorKind::OpenFailed);
    QCOMPARE(text(notThere->toString()), text(missing) + ": cannot open: No such file or directory");

    const std::string nowhere = (dir.path() + "/no/dir/cal.json").toStdString();
    const std::optional<accelnav::io::FileError> cannotWrite = accelnav::io::writeCalibration(nowhere, seedCalibration());
    QVERIFY(cannotWrite);
    QCOMPARE(cannotWrite->kind, FileErrorKind::OpenFailed);
    QVERIFY(cannotWrite->toString().rfind(nowhere + ": cannot create: ", 0) == 0);

    const std::string big = (dir.path() + "/big.json").toStdString();
    QFile file(QString::fromStdString(big));
    QVERIFY(file.open(QIODevice::WriteOnly));
    QVERIFY(file.write(QByteArray(accelnav::io::kCalibrationMaxBytes + 1, ' ')) > 0);
    file.close();
    const std::optional<accelnav::io::FileError> tooLarge = accelnav::io::readCalibration(big, out);
    QVERIFY(tooLarge);
    QCOMPARE(text(tooLarge->toString()), text(big) + ": file too large (over 4194304 bytes)");
}

void TestCalibrationFile::mutatedJsonNeverCrashes()
{
    const QByteArray original = toJson(fullCalibration()) + toJson(seedCalibration()).mid(1, 400);
    std::mt19937 rng(99);
    const char symbols[] = "{}[]\",:0123456789.-+eE \n\\u\0nulltruefalse";
    int accepted = 0;
    for (int round = 0; round < 3000; ++round) {
        QByteArray bytes = toJson(round % 2 == 0 ? fullCalibration() : seedCalibration());
        if (round % 7 == 0)
            bytes = original;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !bytes.isEmpty(); ++e) {
            const auto at = static_cast<qsizetype>(rng() % static_cast<unsigned>(bytes.size()));
            const char symbol = symbols[rng() % (sizeof symbols - 1)];
            switch (rng() % 3) {
            case 0: bytes[at] = symbol; break;
            case 1: bytes.remove(at, 1 + static_cast<qsizetype>(rng() % 6)); break;
            case 2: bytes.insert(at, symbol); break;
            }
        }
        Calibration out;
        const std::optional<accelnav::io::FileError> failure = accelnav::io::parseCalibration(bytes, "m.json", out);
        if (failure) {
            QVERIFY(failure->toString().rfind("m.json", 0) == 0);
        } else {
            // Whatever is accepted must be a calibration the pipeline can apply.
            ++accepted;
            QVERIFY(!accelnav::io::validateCalibration(out, "m.json"));
            QVERIFY(out.apply(Vec3(0.1, 0.2, 0.9)).allFinite());
        }
    }
    // Edits inside numbers or strings keep many files valid; both paths must be exercised.
    QVERIFY(accepted > 100);
    QVERIFY(accepted < 2900);
}

QTEST_APPLESS_MAIN(TestCalibrationFile)
// A 6-axis pointer's fields (docs/formats.md §3) come back bit for bit, after sensor_index.
void TestCalibrationFile::pointerFieldsRoundTrip()
{
    Calibration original = fullCalibration();
    original.gyroBiasDps = Vec3(0.61234567890123, -0.4, 0.0251);
    original.tipOffsetCm = Vec3(1.9876543210987, -1.5, 11.8);
    original.pivotResidualMm = 2.3456789;
    original.gyroScaleError = Vec3(0.0123456789, -0.008, 0.0);
    original.accelRotationDeg = Vec3(0.25, -0.5712345678, 0.3);
    original.gyroScaleErrorSigma = Vec3(0.00049, 0.0006, 0.00123456789);
    original.accelRotationSigmaDeg = Vec3(0.031, 0.0276543, 0.04);
    original.biasSigmaMg = Vec3(0.29, 0.2612345, 0.3);
    const QByteArray json = toJson(original);
    QVERIFY(!json.isEmpty());
    QVERIFY(json.indexOf("\"sensor_index\"") < json.indexOf("\"gyro_bias_dps\""));
    QVERIFY(json.indexOf("\"gyro_bias_dps\"") < json.indexOf("\"tip_offset_cm\""));
    QVERIFY(json.indexOf("\"tip_offset_cm\"") < json.indexOf("\"pivot_residual_mm\""));
    Calibration read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseCalibration(json, "cal.json", read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    compareCalibrations(original, read);
    QVERIFY(read.gyroBiasDps && *read.gyroBiasDps == *original.gyroBiasDps);
    QVERIFY(read.tipOffsetCm && *read.tipOffsetCm == *original.tipOffsetCm);
    QVERIFY(read.pivotResidualMm && *read.pivotResidualMm == *original.pivotResidualMm);
    QVERIFY(read.gyroScaleError && *read.gyroScaleError == *original.gyroScaleError);
    QVERIFY(read.accelRotationDeg && *read.accelRotationDeg == *original.accelRotationDeg);
    QVERIFY(read.gyroScaleErrorSigma && *read.gyroScaleErrorSigma == *original.gyroScaleErrorSigma);
    QVERIFY(read.accelRotationSigmaDeg && *read.accelRotationSigmaDeg == *original.accelRotationSigmaDeg);
    QVERIFY(read.biasSigmaMg && *read.biasSigmaMg == *original.biasSigmaMg);
    QVERIFY(json.indexOf("\"gyro_scale_error\"") < json.indexOf("\"gyro_scale_error_sigma\""));
    QVERIFY(json.indexOf("\"accel_rotation_sigma_deg\"") < json.indexOf("\"bias_sigma_mg\""));
    QCOMPARE(toJson(read), json);
}

// A calibration without them writes exactly the bytes it wrote before they existed, and
// adding them only appends their lines.
void TestCalibrationFile::filesWithoutPointerFieldsAreWrittenAsBefore()
{
    const Calibration plain = seedCalibration();
    const QByteArray before = toJson(plain);
    QVERIFY(!before.contains("gyro_bias_dps") && !before.contains("tip_offset_cm") && !before.contains("pivot_"));
    Calibration withGyro = plain;
    withGyro.gyroBiasDps = Vec3(0.5, 0.25, -0.125);
    const QByteArray after = toJson(withGyro);
    const qsizetype end = before.lastIndexOf('\n', before.size() - 2);   // before the closing brace
    QCOMPARE(after.left(end), before.left(end));
    QCOMPARE(after.mid(end), QByteArray(",\n  \"gyro_bias_dps\": [0.5, 0.25, -0.125]\n}\n"));
    // The demo calibration in data/ reads and writes back byte for byte.
    QFile demo(QStringLiteral(ACCELNAV_DATA_DIR "/demo/calibration.json"));
    QVERIFY(demo.open(QIODevice::ReadOnly));
    const QByteArray bytes = demo.readAll();
    Calibration read;
    QVERIFY(!accelnav::io::parseCalibration(bytes, "calibration.json", read));
    QCOMPARE(toJson(read), bytes);
}

// `pivot` without --calibration writes the identity model with the tip: a file that is
// read back, and whose accelerometer correction is none.
void TestCalibrationFile::tipOnlyCalibrationIsAnIdentityWithATip()
{
    Calibration tip;
    tip.tipOffsetCm = Vec3(0.5, -0.25, 12.0);
    tip.pivotResidualMm = 1.5;
    const QByteArray json = toJson(tip);
    QVERIFY(json.contains("\"model\": \"identity\""));
    Calibration read;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseCalibration(json, "tip.json", read);
    QVERIFY2(!failure, failure ? failure->toString().c_str() : "");
    QCOMPARE(read.model, CalibrationModel::Identity);
    QVERIFY(read.tipOffsetCm && *read.tipOffsetCm == *tip.tipOffsetCm);
    const Vec3 raw(0.3, -0.7, 0.61);
    QVERIFY(read.apply(raw) == raw);
}

void TestCalibrationFile::refusesBadPointerFieldsNamingTheLine_data()
{
    QTest::addColumn<QByteArray>("json");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("message");
    const QByteArray minimal(kMinimal);
    const auto with = [&minimal](const char* extra) {
        QByteArray changed = minimal;
        return changed.replace("}", extra);
    };
    QTest::newRow("gyro bias of two numbers") << with(",\n \"gyro_bias_dps\": [0.1, 0.2]}")
                                              << FileErrorKind::WrongArrayLength
                                              << "cal.json:3: \"gyro_bias_dps\" must have 3 elements, found 2";
    QTest::newRow("gyro bias as text") << with(",\n\n \"gyro_bias_dps\": \"0.1 0.2 0.3\"}") << FileErrorKind::WrongType
                                       << "cal.json:4: \"gyro_bias_dps\" must be an array of 3 numbers";
    QTest::newRow("tip element null") << with(",\n \"tip_offset_cm\": [1, null, 12]}") << FileErrorKind::WrongType
                                      << "cal.json:3: \"tip_offset_cm[1]\" must be a number";
    QTest::newRow("negative pivot residual") << with(",\n \"pivot_residual_mm\": -0.5}") << FileErrorKind::InvalidValue
                                             << "cal.json:3: \"pivot_residual_mm\" must be zero or positive, found -0.5";
    QTest::newRow("gyro scale error of 60 %") << with(",\n \"gyro_scale_error\": [0.01, 0.6, 0]}")
                                              << FileErrorKind::InvalidValue
                                              << "cal.json:3: \"gyro_scale_error\" must be finite and within ±0.5";
    QTest::newRow("accelerometer turned 30°") << with(",\n\n \"accel_rotation_deg\": [30, 0, 0]}")
                                              << FileErrorKind::InvalidValue
                                              << "cal.json:4: \"accel_rotation_deg\" must be finite and under 20°";
    QTest::newRow("negative gyro scale 1σ") << with(",\n \"gyro_scale_error_sigma\": [0.001, -0.002, 0.001]}")
                                            << FileErrorKind::InvalidValue
                                            << "cal.json:3: \"gyro_scale_error_sigma\" must be finite and zero or positive";
    QTest::newRow("rotation 1σ of two numbers") << with(",\n\n \"accel_rotation_sigma_deg\": [0.02, 0.03]}")
                                                << FileErrorKind::WrongArrayLength
                                                << "cal.json:4: \"accel_rotation_sigma_deg\" must have 3 elements, found 2";
    QTest::newRow("bias 1σ not a number") << with(",\n \"bias_sigma_mg\": [0.3, \"0.2\", 0.3]}") << FileErrorKind::WrongType
                                          << "cal.json:3: \"bias_sigma_mg[1]\" must be a number";
    QTest::newRow("pivot residual as text") << with(",\n \"pivot_residual_mm\": \"1\"}") << FileErrorKind::WrongType
                                            << "cal.json:3: \"pivot_residual_mm\" must be a number";
    QTest::newRow("identity without a tip") << QByteArray(kMinimal).replace("six-position", "identity")
                                            << FileErrorKind::InvalidValue
                                            << "cal.json: model \"identity\" is not a calibration (expected "
                                               "\"six-position\" or \"full\")";
}

void TestCalibrationFile::refusesBadPointerFieldsNamingTheLine()
{
    QFETCH(QByteArray, json);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, message);
    Calibration out;
    const std::optional<accelnav::io::FileError> failure = accelnav::io::parseCalibration(json, "cal.json", out);
    QVERIFY(failure);
    QCOMPARE(text(failure->toString()), message);
    QCOMPARE(failure->kind, kind);
    QVERIFY(!out.gyroBiasDps && !out.tipOffsetCm);
}

void TestCalibrationFile::aPipeIsWrittenIntoNotReplaced()
{
    // `-o /dev/null` or a FIFO: the document goes through it, and the pipe stays a pipe (an
    // atomic rename over it would leave a regular file where the device or the FIFO was).
    QTemporaryDir dir;
    const std::string fifo = dir.filePath(QStringLiteral("pipe")).toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    QByteArray received;
    std::thread reader([&] {
        QFile in(QString::fromStdString(fifo));
        if (in.open(QIODevice::ReadOnly))
            received = in.readAll();
    });
    const auto error = accelnav::io::writeCalibration(fifo, seedCalibration());
    reader.join();
    QVERIFY2(!error, error ? error->toString().c_str() : "");
    struct stat info {};
    QCOMPARE(::stat(fifo.c_str(), &info), 0);
    QVERIFY(S_ISFIFO(info.st_mode));
    Calibration back;
    const QString copy = dir.filePath(QStringLiteral("copy.json"));
    QFile out(copy);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(received);
    out.close();
    QVERIFY(!accelnav::io::readCalibration(copy.toStdString(), back));
    QCOMPARE(back.biasG, seedCalibration().biasG);
}

#include "tst_calibration_file.moc"
