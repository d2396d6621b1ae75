// Tests of the result files (docs/formats.md §5): every field of a hand-made StrokeResult in the
// JSON document, the one-line stroke object, the CSV, and ResultWriter streaming the
// same text incrementally and reporting write failures.

#include "io/result_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

using accelnav::dsp::FindingCode;
using accelnav::dsp::StrokeResult;
using accelnav::dsp::Vec3;
using accelnav::io::FileErrorKind;
using accelnav::io::ResultFormat;
using accelnav::io::ResultOptions;
using accelnav::io::ResultWriter;

Q_DECLARE_METATYPE(accelnav::io::ResultFormat)

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::string fileText(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll().toStdString();
}

/// A stroke with a distinct, non-round value in every field.
StrokeResult handMadeStroke()
{
    StrokeResult stroke;
    stroke.index = 7;
    stroke.startS = 12.3456789;
    stroke.endS = 12.9876543;
    stroke.buttonStartS = 12.4;
    stroke.buttonEndS = 13.05;
    stroke.displacementM = Vec3(0.00123456, 0.0297, -0.00049);
    stroke.pathLengthM = 0.0312345;
    stroke.uncertaintyCm = 0.234567;
    stroke.uncertainty.noiseCm = 0.011111;
    stroke.uncertainty.tiltCm = 0.122222;
    stroke.uncertainty.biasCm = 0.033333;
    stroke.uncertainty.segmentationCm = 0.188888;
    stroke.uncertainty.resolutionCm = 0.0015625;
    stroke.uncertainty.quantisationCm = 0.0444444;
    stroke.tiltStart.rollRad = 0.05;
    stroke.tiltStart.pitchRad = -0.0312;
    stroke.tiltEnd.rollRad = 0.0523;
    stroke.tiltEnd.pitchRad = -0.029;
    stroke.tiltChangeDeg = 0.1567891;
    stroke.peakAccelMs2 = 0.987654321;
    stroke.warnings = {{FindingCode::MovedDuringRest, "moved 40 mg", {}}, {FindingCode::Saturated, "at 2 g", {}}};
    for (int i = 0; i <= 4; ++i) {
        stroke.trajectoryTS.push_back(stroke.startS + i * 0.125);
        stroke.positionNavM.push_back(stroke.displacementM * (i / 4.0));
    }
    return stroke;
}

/// Printed with `decimals` digits after the point: off by at most half the last digit.
bool printedAs(const QJsonValue& value, double exact, int decimals)
{
    if (!value.isDouble())
        return false;
    return std::abs(value.toDouble() - exact) <= 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
}

} // namespace

class TestResultFile final : public QObject {
    Q_OBJECT

private slots:
    void strokeObjectHoldsEveryFieldWithItsValue();
    void strokeObjectIsOneCompactLine();
    void chainedPositionIsAddedOnlyWhenGiven();
    void trajectoryIsWrittenOnlyWhenAsked();
    void documentHasTheSpecEnvelope();
    void nonFiniteNumbersBecomeNullInJsonAndNanInCsv();
    void csvHasAHeaderAndOneRowPerStroke();
    void writerStreamsTheSameDocumentIncrementally_data();
    void writerStreamsTheSameDocumentIncrementally();
    void writerReportsAFullDisk();
    void writerReportsAMissingDirectory();
};

void TestResultFile::strokeObjectHoldsEveryFieldWithItsValue()
{
    const StrokeResult stroke = handMadeStroke();
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::strokeToJson(stroke)), &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QJsonObject o = document.object();

    QCOMPARE(o.value("index").toInt(), 7);
    QVERIFY(printedAs(o.value("start_s"), 12.3456789, 6));
    QCOMPARE(o.value("start_s").toDouble(), 12.345679);
    QVERIFY(printedAs(o.value("end_s"), 12.9876543, 6));
    QVERIFY(printedAs(o.value("duration_s"), 12.9876543 - 12.3456789, 6));
    const double distanceCm = std::sqrt(0.123456 * 0.123456 + 2.97 * 2.97 + 0.049 * 0.049);
    QVERIFY(printedAs(o.value("distance_cm"), distanceCm, 4));
    QCOMPARE(o.value("distance_cm").toDouble(), 2.9730);
    const QJsonArray displacement = o.value("displacement_cm").toArray();
    QCOMPARE(displacement.size(), 3);
    QCOMPARE(displacement.at(0).toDouble(), 0.1235);
    QCOMPARE(displacement.at(1).toDouble(), 2.97);
    QCOMPARE(displacement.at(2).toDouble(), -0.049);
    QVERIFY(printedAs(o.value("path_length_cm"), 3.12345, 4));
    QVERIFY(printedAs(o.value("uncertainty_cm"), 0.234567, 4));
    QVERIFY(printedAs(o.value("tilt_change_deg"), 0.1567891, 4));
    const QJsonArray warnings = o.value("warnings").toArray();
    QCOMPARE(warnings.size(), 2);
    QCOMPARE(warnings.at(0).toString(), QStringLiteral("moved-during-rest"));
    QCOMPARE(warnings.at(1).toString(), QStringLiteral("saturation"));
    QVERIFY(printedAs(o.value("button_start_s"), 12.4, 6));
    QVERIFY(printedAs(o.value("button_end_s"), 13.05, 6));
    QVERIFY(printedAs(o.value("peak_accel_ms2"), 0.987654321, 4));
    QVERIFY(printedAs(o.value("roll_start_deg"), 0.05 * kDegPerRad, 4));
    QCOMPARE(o.value("roll_start_deg").toDouble(), 2.8648);
    QVERIFY(printedAs(o.value("pitch_start_deg"), -0.0312 * kDegPerRad, 4));
    QVERIFY(printedAs(o.value("roll_end_deg"), 0.0523 * kDegPerRad, 4));
    QVERIFY(printedAs(o.value("pitch_end_deg"), -0.029 * kDegPerRad, 4));
    const QJsonObject terms = o.value("uncertainty_terms_cm").toObject();
    QCOMPARE(terms.size(), 6);
    QVERIFY(printedAs(terms.value("noise"), 0.011111, 4));
    QVERIFY(printedAs(terms.value("tilt"), 0.122222, 4));
    QVERIFY(printedAs(terms.value("bias"), 0.033333, 4));
    QVERIFY(printedAs(terms.value("segmentation"), 0.188888, 4));
    QVERIFY(printedAs(terms.value("resolution"), 0.0015625, 4));
    QVERIFY(printedAs(terms.value("quantisation"), 0.0444444, 4));
    QVERIFY(!o.contains("trajectory"));
    QCOMPARE(o.size(), 18);
}

void TestResultFile::strokeObjectIsOneCompactLine()
{
    StrokeResult stroke;
    stroke.index = 0;
    stroke.startS = 1.02;
    stroke.endS = 1.61;
    stroke.buttonStartS = 1.1;
    stroke.buttonEndS = 1.7;
    stroke.displacementM = Vec3(0.001, 0.0297, 0.0);
    stroke.pathLengthM = 0.0301;
    stroke.uncertaintyCm = 0.2;
    stroke.tiltChangeDeg = 0.8;
    // The docs/formats.md §5 example stroke, then the extra fields, with trailing zeros dropped.
    QCOMPARE(QString::fromStdString(accelnav::io::strokeToJson(stroke)),
             QStringLiteral("{\"index\":0,\"start_s\":1.02,\"end_s\":1.61,\"duration_s\":0.59,\"distance_cm\":2.9717,"
                            "\"displacement_cm\":[0.1,2.97,0],\"path_length_cm\":3.01,\"uncertainty_cm\":0.2,"
                            "\"tilt_change_deg\":0.8,\"warnings\":[],\"button_start_s\":1.1,\"button_end_s\":1.7,"
                            "\"peak_accel_ms2\":0,\"roll_start_deg\":0,\"pitch_start_deg\":0,\"roll_end_deg\":0,"
                            "\"pitch_end_deg\":0,\"uncertainty_terms_cm\":{\"noise\":0,\"tilt\":0,\"bias\":0,"
                            "\"segmentation\":0,\"resolution\":0,\"quantisation\":0}}"));
    const std::string withTrajectory = accelnav::io::strokeToJson(handMadeStroke(), true);
    QVERIFY(withTrajectory.find('\n') == std::string::npos);
}

void TestResultFile::chainedPositionIsAddedOnlyWhenGiven()
{
    const StrokeResult stroke = handMadeStroke();
    accelnav::dsp::ChainedStroke chained;
    chained.number = 3;
    chained.positionM = accelnav::dsp::Vec3(0.0123456, -0.05, 0.001);
    chained.positionSigmaM = accelnav::dsp::Vec3(0.002, 0.002, 0.002);
    chained.distanceFromReferenceM = chained.positionM.norm();
    chained.distanceSigmaM = 0.002;
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::strokeToJson(stroke, false, &chained))).object();
    QCOMPARE(o.value("stroke_number").toInt(), 3);
    const QJsonArray position = o.value("position_cm").toArray();
    QCOMPARE(position.size(), 3);
    QVERIFY(printedAs(position[0], 1.23456, 4));
    QVERIFY(printedAs(position[1], -5.0, 4));
    QVERIFY(printedAs(position[2], 0.1, 4));
    const QJsonArray sigma = o.value("position_uncertainty_cm").toArray();
    QCOMPARE(sigma.size(), 3);
    QVERIFY(printedAs(sigma[1], 0.2, 4));
    QVERIFY(printedAs(o.value("distance_from_reference_cm"), chained.distanceFromReferenceM * 100.0, 4));
    QVERIFY(printedAs(o.value("distance_from_reference_uncertainty_cm"), 0.2, 4));
    // Without it, the object is the one it always was.
    const QJsonObject plain = QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::strokeToJson(stroke))).object();
    QVERIFY(!plain.contains("position_cm"));
    QCOMPARE(o.size(), plain.size() + 5);
}

void TestResultFile::trajectoryIsWrittenOnlyWhenAsked()
{
    const StrokeResult stroke = handMadeStroke();
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::strokeToJson(stroke, true))).object();
    const QJsonObject trajectory = o.value("trajectory").toObject();
    QCOMPARE(trajectory.size(), 4);
    const QJsonArray tS = trajectory.value("t_s").toArray();
    const QJsonArray xCm = trajectory.value("x_cm").toArray();
    const QJsonArray yCm = trajectory.value("y_cm").toArray();
    const QJsonArray zCm = trajectory.value("z_cm").toArray();
    QCOMPARE(tS.size(), 5);
    QCOMPARE(xCm.size(), 5);
    QCOMPARE(yCm.size(), 5);
    QCOMPARE(zCm.size(), 5);
    for (int i = 0; i < 5; ++i) {
        QVERIFY(printedAs(tS.at(i), 12.3456789 + i * 0.125, 6));
        QVERIFY(printedAs(xCm.at(i), 0.123456 * i / 4.0, 4));
        QVERIFY(printedAs(yCm.at(i), 2.97 * i / 4.0, 4));
        QVERIFY(printedAs(zCm.at(i), -0.049 * i / 4.0, 4));
    }
    // The last position is the displacement (P_n(t2)).
    QCOMPARE(yCm.at(4).toDouble(), o.value("displacement_cm").toArray().at(1).toDouble());
}

void TestResultFile::documentHasTheSpecEnvelope()
{
    ResultOptions options;
    options.preset = "thesis";
    options.sampleRateHz = 120.0;
    StrokeResult second = handMadeStroke();
    second.index = 8;
    const std::string json = accelnav::io::resultToJson({handMadeStroke(), second}, options,
                                                        {"s.csv:9: truncated last line"});
    QJsonParseError error;
    const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    QCOMPARE(root.value("format").toString(), QStringLiteral("accelnav-result"));
    QCOMPARE(root.value("version").toInt(), 1);
    QCOMPARE(root.value("preset").toString(), QStringLiteral("thesis"));
    QCOMPARE(root.value("sample_rate_hz").toDouble(), 120.0);
    const QJsonArray strokes = root.value("strokes").toArray();
    QCOMPARE(strokes.size(), 2);
    QCOMPARE(strokes.at(1).toObject().value("index").toInt(), 8);
    QCOMPARE(root.value("warnings").toArray().size(), 1);
    QCOMPARE(root.value("warnings").toArray().at(0).toString(), QStringLiteral("s.csv:9: truncated last line"));
    QVERIFY(json.rfind("{\n  \"format\": \"accelnav-result\",\n  \"version\": 1,", 0) == 0);

    const QJsonObject empty =
        QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::resultToJson({}, options))).object();
    QCOMPARE(empty.value("strokes").toArray().size(), 0);
    QVERIFY(empty.value("warnings").isArray());
}

void TestResultFile::nonFiniteNumbersBecomeNullInJsonAndNanInCsv()
{
    StrokeResult stroke = handMadeStroke();
    stroke.uncertaintyCm = std::nan("");
    stroke.peakAccelMs2 = std::numeric_limits<double>::infinity();
    const std::string json = accelnav::io::strokeToJson(stroke);
    QVERIFY(json.find("\"uncertainty_cm\":null") != std::string::npos);
    QVERIFY(json.find("\"peak_accel_ms2\":null") != std::string::npos);
    QJsonParseError error;
    QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QStringList row = QString::fromStdString(accelnav::io::strokeToCsvRow(stroke)).trimmed().split(',');
    QCOMPARE(row.at(9), QStringLiteral("nan"));
    QCOMPARE(row.at(13), QStringLiteral("nan"));
}

void TestResultFile::csvHasAHeaderAndOneRowPerStroke()
{
    const QStringList header = QString::fromStdString(accelnav::io::resultCsvHeader()).trimmed().split(',');
    QCOMPARE(header.size(), 24);
    QCOMPARE(header.first(), QStringLiteral("index"));
    QCOMPARE(header.last(), QStringLiteral("warnings"));
    QVERIFY(accelnav::io::resultCsvHeader().back() == '\n');

    const StrokeResult stroke = handMadeStroke();
    const std::string rowText = accelnav::io::strokeToCsvRow(stroke);
    QVERIFY(rowText.back() == '\n');
    const QStringList row = QString::fromStdString(rowText).trimmed().split(',');
    QCOMPARE(row.size(), header.size());
    const QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(accelnav::io::strokeToJson(stroke))).object();
    const QJsonObject terms = o.value("uncertainty_terms_cm").toObject();
    const QJsonArray displacement = o.value("displacement_cm").toArray();
    // Every scalar column holds the same printed number as the JSON field of that name.
    for (qsizetype column = 0; column + 1 < header.size(); ++column) {
        const QString name = header.at(column);
        QJsonValue expected = o.value(name);
        if (name.startsWith("displacement_"))
            expected = displacement.at(name == "displacement_x_cm" ? 0 : name == "displacement_y_cm" ? 1 : 2);
        if (name.startsWith("uncertainty_") && name != "uncertainty_cm")
            expected = terms.value(name.mid(12).chopped(3));
        QVERIFY2(expected.isDouble(), qPrintable(name));
        QCOMPARE(row.at(column).toDouble(), expected.toDouble());
    }
    QCOMPARE(row.last(), QStringLiteral("moved-during-rest;saturation"));
}

void TestResultFile::writerStreamsTheSameDocumentIncrementally_data()
{
    QTest::addColumn<ResultFormat>("format");
    QTest::newRow("json") << ResultFormat::Json;
    QTest::newRow("json lines") << ResultFormat::JsonLines;
    QTest::newRow("csv") << ResultFormat::Csv;
}

void TestResultFile::writerStreamsTheSameDocumentIncrementally()
{
    QFETCH(ResultFormat, format);
    QTemporaryDir dir;
    const QString path = dir.path() + "/result.out";
    ResultOptions options;
    options.trajectory = true;
    std::vector<StrokeResult> strokes;
    for (int i = 0; i < 3; ++i) {
        StrokeResult stroke = handMadeStroke();
        stroke.index = i;
        stroke.startS += 10.0 * i;
        strokes.push_back(stroke);
    }
    const std::vector<std::string> warnings = {"w.csv:3: something"};
    ResultWriter writer(format, options);
    QVERIFY(!writer.open(path.toStdString()));
    for (const StrokeResult& stroke : strokes)
        QVERIFY(!writer.writeStroke(stroke));
    QVERIFY(!writer.finish(warnings));
    QCOMPARE(writer.strokesWritten(), 3);

    std::string expected;
    switch (format) {
    case ResultFormat::Json:
        expected = accelnav::io::resultToJson(strokes, options, warnings);
        break;
    case ResultFormat::JsonLines:
        for (const StrokeResult& stroke : strokes)
            expected += accelnav::io::strokeToJson(stroke, true) + "\n";
        break;
    case ResultFormat::Csv:
        expected = accelnav::io::resultCsvHeader();
        for (const StrokeResult& stroke : strokes)
            expected += accelnav::io::strokeToCsvRow(stroke);
        break;
    }
    QCOMPARE(QString::fromStdString(fileText(path)), QString::fromStdString(expected));
    if (format == ResultFormat::Json) {
        QJsonParseError error;
        const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(expected), &error).object();
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(root.value("strokes").toArray().size(), 3);
    }
}

void TestResultFile::writerReportsAFullDisk()
{
    if (!QFile::exists(QStringLiteral("/dev/full")))
        QSKIP("no /dev/full on this system");
    ResultWriter writer(ResultFormat::Json, ResultOptions{});
    std::optional<accelnav::io::FileError> failure = writer.open("/dev/full");
    for (int i = 0; i < 200 && !failure; ++i)
        failure = writer.writeStroke(handMadeStroke());
    if (!failure)
        failure = writer.finish();
    QVERIFY(failure);
    QCOMPARE(failure->kind, FileErrorKind::WriteFailed);
    QCOMPARE(QString::fromStdString(failure->toString()), QStringLiteral("/dev/full: cannot write: No space left on device"));

    ResultWriter lines(ResultFormat::JsonLines, ResultOptions{});
    QVERIFY(!lines.open("/dev/full"));
    // JSON lines are flushed per stroke, so the first stroke already reports the failure.
    const std::optional<accelnav::io::FileError> first = lines.writeStroke(handMadeStroke());
    QVERIFY(first);
    QCOMPARE(first->kind, FileErrorKind::WriteFailed);
    QCOMPARE(lines.strokesWritten(), 0);
}

void TestResultFile::writerReportsAMissingDirectory()
{
    QTemporaryDir dir;
    const std::string path = (dir.path() + "/none/result.json").toStdString();
    ResultWriter writer(ResultFormat::Csv, ResultOptions{});
    const std::optional<accelnav::io::FileError> failure = writer.open(path);
    QVERIFY(failure);
    QCOMPARE(failure->kind, FileErrorKind::OpenFailed);
    QCOMPARE(QString::fromStdString(failure->toString()),
             QString::fromStdString(path) + ": cannot create: No such file or directory");
    const std::optional<accelnav::io::FileError> write = writer.writeStroke(handMadeStroke());
    QVERIFY(write);
}

QTEST_APPLESS_MAIN(TestResultFile)
#include "tst_result_file.moc"
