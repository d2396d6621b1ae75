// Tests of io::SessionReader: the docs/formats.md §2 session format, every kind of broken file
// with its exact "file:line: reason", the truncated-recording case, the sample-rate
// estimate, and streaming a long session through a small buffer.

#include "io/session_reader.h"
#include "io/session_writer.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

using accelnav::dsp::Sample;
using accelnav::io::BadLinePolicy;
using accelnav::io::FileErrorKind;
using accelnav::io::SessionReader;

Q_DECLARE_METATYPE(accelnav::io::FileErrorKind)
Q_DECLARE_METATYPE(accelnav::io::BadLinePolicy)

namespace {

std::string fixture(const char* name)
{
    return std::string(ACCELNAV_TEST_FIXTURES) + "/sessions/" + name;
}

struct ReadOutcome {
    bool opened = false;
    std::vector<Sample> samples;
    std::optional<accelnav::io::FileError> error;
    std::vector<accelnav::io::FileWarning> warnings;
};

ReadOutcome readAll(SessionReader& reader, const std::string& path)
{
    ReadOutcome outcome;
    outcome.opened = reader.open(path);
    if (outcome.opened) {
        Sample sample;
        while (reader.next(sample))
            outcome.samples.push_back(sample);
    }
    outcome.error = reader.error();
    outcome.warnings = reader.warnings();
    return outcome;
}

ReadOutcome readBytes(SessionReader& reader, const std::string& bytes, const std::string& name)
{
    ReadOutcome outcome;
    outcome.opened = reader.openBytes(bytes, name);
    if (outcome.opened) {
        Sample sample;
        while (reader.next(sample))
            outcome.samples.push_back(sample);
    }
    outcome.error = reader.error();
    outcome.warnings = reader.warnings();
    return outcome;
}

std::string fileBytes(const std::string& path)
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

/// Resident memory of this process in bytes (Linux), or −1.
long long residentBytes()
{
    std::ifstream statm("/proc/self/statm");
    long long sizePages = 0;
    long long residentPages = 0;
    if (!(statm >> sizePages >> residentPages))
        return -1;
    return residentPages * 4096;
}

} // namespace

class TestSessionReader final : public QObject {
    Q_OBJECT

private slots:
    void readsMetadataHeaderAndRows();
    void acceptsCrlfAndByteOrderMark();
    void acceptsAnyColumnOrderAndIgnoresExtraColumns();
    void skipsCommentsBlankLinesAndGapMarkersAfterTheHeader();
    void referenceLinesAreReadInTheMetadataAndAmongTheRows();
    void aReferenceThatIsNotATimeIsRefusedWithItsLine();
    void reportsEachBadFileWithFileLineAndReason_data();
    void reportsEachBadFileWithFileLineAndReason();
    void skipPolicyCountsBadLinesAsWarnings();
    void keptWarningsAreBoundedButAllAreCounted();
    void truncatedLastLineIsAWarningAndEarlierLinesArrive_data();
    void truncatedLastLineIsAWarningAndEarlierLinesArrive();
    void completeLastLineWithoutNewlineIsRead();
    void badSampleRateMetadataIsAWarningUnderSkip();
    void missingSampleRateIsEstimatedFromTheMedianStep();
    void missingSampleRateOfMillisecondStampsIsTheSensors();
    void headerWithoutRowsWarnsThatThereAreNoSamples();
    void missingFileIsAnOpenError();
    void directoryIsAReadError();
    void lineLongerThanTheBufferIsRefusedOrSkipped();
    void tinyBufferGivesTheSameSamplesAsALargeOne();
    void numbersReadAreTheDoublesFromCharsGives();
    void mutatedFilesNeverCrashOrInventData();
    void longSessionStreamsInBoundedMemory();
    void readsGyroColumnsAndTheGyroRange();
    void accelerometerOnlyFileHasNoGyro();
    void refusesBadGyroFilesWithFileLineAndReason_data();
    void refusesBadGyroFilesWithFileLineAndReason();
    void countsRepeatedTimeStampsWithoutAWarningForItsOwnFiles();
};

void TestSessionReader::readsMetadataHeaderAndRows()
{
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, fixture("valid.csv"));
    QVERIFY(outcome.opened);
    QVERIFY(!outcome.error);
    QVERIFY(outcome.warnings.empty());
    QCOMPARE(reader.metadata().formatVersion.value_or(-1), 1);
    QCOMPARE(reader.metadata().sampleRateHz.value_or(0.0), 120.0);
    QCOMPARE(text(reader.metadata().device), QStringLiteral("ZSTAR3 MMA7456L"));
    QCOMPARE(reader.metadata().rangeG.value_or(0.0), 2.0);
    QCOMPARE(reader.metadata().entries.size(), std::size_t{4});
    QCOMPARE(reader.sampleRateHz(), 120.0);
    QVERIFY(!reader.sampleRateEstimated());
    QVERIFY(reader.hasButtonColumn());
    QVERIFY(!reader.hasSensorColumn());

    QCOMPARE(outcome.samples.size(), std::size_t{4});
    // 1/64 g steps are exact in binary, so the parsed values compare exactly.
    QCOMPARE(outcome.samples[0].tS, 0.0);
    QCOMPARE(outcome.samples[0].accelG.x(), 0.015625);
    QCOMPARE(outcome.samples[0].accelG.y(), -0.03125);
    QCOMPARE(outcome.samples[0].accelG.z(), 1.0);
    QCOMPARE(outcome.samples[0].button, false);
    QCOMPARE(outcome.samples[1].tS, 0.008333);
    QCOMPARE(outcome.samples[1].accelG.z(), 0.984375);
    QCOMPARE(outcome.samples[2].button, true);
    QCOMPARE(outcome.samples[3].tS, 0.025);
    QCOMPARE(outcome.samples[3].accelG.z(), 1.015625);
    QCOMPARE(reader.diagnostics().lines, std::int64_t{9});
    QCOMPARE(reader.diagnostics().samples, std::int64_t{4});
}

void TestSessionReader::acceptsCrlfAndByteOrderMark()
{
    SessionReader plainReader;
    const ReadOutcome plain = readAll(plainReader, fixture("valid.csv"));
    SessionReader crlfReader;
    const ReadOutcome crlf = readAll(crlfReader, fixture("valid_crlf_bom.csv"));
    QVERIFY(crlf.opened);
    QVERIFY(!crlf.error);
    QCOMPARE(text(crlfReader.metadata().device), QStringLiteral("ZSTAR3 MMA7456L"));
    QCOMPARE(crlfReader.metadata().formatVersion.value_or(-1), 1);
    QCOMPARE(crlf.samples.size(), plain.samples.size());
    for (std::size_t i = 0; i < plain.samples.size(); ++i) {
        QCOMPARE(crlf.samples[i].tS, plain.samples[i].tS);
        QVERIFY(crlf.samples[i].accelG == plain.samples[i].accelG);
        QCOMPARE(crlf.samples[i].button, plain.samples[i].button);
    }
}

void TestSessionReader::acceptsAnyColumnOrderAndIgnoresExtraColumns()
{
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, fixture("reordered_extra_columns.csv"));
    QVERIFY(!outcome.error);
    QVERIFY(reader.hasSensorColumn());
    QCOMPARE(reader.sampleRateHz(), 60.0);
    const std::string* operatorName = reader.metadata().find("operator");
    QVERIFY(operatorName != nullptr);
    QCOMPARE(text(*operatorName), QStringLiteral("bench 3"));
    QCOMPARE(outcome.samples.size(), std::size_t{2});
    QCOMPARE(outcome.samples[0].sensor, std::uint8_t{3});
    QCOMPARE(outcome.samples[0].accelG.x(), 0.015625);
    QCOMPARE(outcome.samples[0].accelG.y(), -0.03125);
    QCOMPARE(outcome.samples[0].accelG.z(), 1.0);
    QCOMPARE(outcome.samples[1].sensor, std::uint8_t{15});
    QCOMPARE(outcome.samples[1].tS, 0.016667);
    QCOMPARE(outcome.samples[1].button, true);
    QCOMPARE(outcome.samples[1].accelG.x(), 0.03125);
}

void TestSessionReader::skipsCommentsBlankLinesAndGapMarkersAfterTheHeader()
{
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, fixture("comments_and_gaps.csv"));
    QVERIFY(!outcome.error);
    QVERIFY(outcome.warnings.empty());
    QCOMPARE(outcome.samples.size(), std::size_t{3});
    QCOMPARE(outcome.samples[1].tS, 0.016667);
    QCOMPARE(reader.diagnostics().commentLines, std::int64_t{2});
    QCOMPARE(reader.diagnostics().gapMarkers, std::int64_t{1});
}

void TestSessionReader::referenceLinesAreReadInTheMetadataAndAmongTheRows()
{
    const std::string bytes = "# accelnav-session: 1\n# sample_rate_hz: 120\n# reference: 0.25\nt_s,ax_g,ay_g,az_g,button\n"
                              "0.0,0,0,1,0\n# reference: 1.5\n0.5,0,0,1,0\n#reference:2.125\n1.0,0,0,1,0\n";
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, bytes, "refs.csv");
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), std::size_t{3});
    QCOMPARE(reader.referenceTimesS(), (std::vector<double>{0.25, 1.5, 2.125}));
    QCOMPARE(reader.diagnostics().referenceMarkers, std::int64_t{3});
    QCOMPARE(reader.diagnostics().gapMarkers, std::int64_t{0});
}

void TestSessionReader::aReferenceThatIsNotATimeIsRefusedWithItsLine()
{
    const std::string bytes = "# accelnav-session: 1\n# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g\n0.0,0,0,1\n# reference: soon\n0.5,0,0,1\n";
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, bytes, "refs.csv");
    QVERIFY(outcome.error);
    QCOMPARE(text(outcome.error->toString()), QStringLiteral("refs.csv:5: reference must be a time in seconds, found 'soon'"));
    QCOMPARE(outcome.samples.size(), std::size_t{1});

    SessionReader::Settings skip;
    skip.badLines = accelnav::io::BadLinePolicy::Skip;
    SessionReader lenient(skip);
    const ReadOutcome skipped = readBytes(lenient, bytes, "refs.csv");
    QVERIFY(!skipped.error);
    QCOMPARE(skipped.samples.size(), std::size_t{2});
    QVERIFY(lenient.referenceTimesS().empty());
    QCOMPARE(skipped.warnings.size(), std::size_t{1});
}

void TestSessionReader::reportsEachBadFileWithFileLineAndReason_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("where");   // what follows the path in toString()
    QTest::addColumn<int>("samplesBefore");

    QTest::newRow("empty file") << "empty.csv" << FileErrorKind::EmptyFile << ": empty file" << 0;
    QTest::newRow("metadata only") << "metadata_only.csv" << FileErrorKind::MissingHeader
                                   << ": missing header line: the file ends before the column names" << 0;
    QTest::newRow("missing header")
        << "missing_header.csv" << FileErrorKind::MissingHeader
        << ":3: missing header line: found a data row where the column names should be" << 0;
    QTest::newRow("missing column") << "missing_column.csv" << FileErrorKind::MissingColumn
                                    << ":2: missing required column 'ay_g'" << 0;
    QTest::newRow("duplicate column") << "duplicate_column.csv" << FileErrorKind::DuplicateColumn
                                      << ":1: duplicate column 'ax_g'" << 0;
    QTest::newRow("non-numeric") << "non_numeric.csv" << FileErrorKind::NonNumeric
                                 << ":8: field 3 (ay_g) is not a number: 'abc'" << 2;
    QTest::newRow("wrong field count") << "wrong_field_count.csv" << FileErrorKind::WrongFieldCount
                                       << ":7: expected 5 fields, found 4" << 1;
    QTest::newRow("decreasing time") << "decreasing_time.csv" << FileErrorKind::DecreasingTime
                                     << ":9: time goes backwards: t_s 0.01 after 0.016667" << 3;
    QTest::newRow("NaN") << "nan_value.csv" << FileErrorKind::NonFinite << ":7: field 2 (ax_g) is not finite: 'nan'"
                         << 1;
    QTest::newRow("infinity") << "inf_value.csv" << FileErrorKind::NonFinite
                              << ":8: field 4 (az_g) is not finite: '-inf'" << 2;
    QTest::newRow("out of double range") << "out_of_range_value.csv" << FileErrorKind::NonFinite
                                         << ":7: field 2 (ax_g) is out of range: '1e999'" << 1;
    QTest::newRow("button not 0/1") << "bad_button.csv" << FileErrorKind::BadButton
                                    << ":8: button must be 0 or 1, found '2'" << 2;
    QTest::newRow("sensor out of range") << "bad_sensor.csv" << FileErrorKind::BadSensor
                                         << ":3: sensor must be an integer from 0 to 15, found '16'" << 1;
    QTest::newRow("CRLF and BOM keep line numbers")
        << "crlf_bom_bad_button.csv" << FileErrorKind::BadButton << ":8: button must be 0 or 1, found 'yes'" << 2;
    QTest::newRow("NUL bytes") << "binary_nul.csv" << FileErrorKind::BinaryData
                               << ":7: binary data: byte 0x00 at column 13" << 1;
    QTest::newRow("binary file") << "binary_garbage.csv" << FileErrorKind::BinaryData
                                 << ":1: not text: invalid UTF-8 at column 1" << 0;
    QTest::newRow("invalid UTF-8") << "invalid_utf8.csv" << FileErrorKind::BinaryData
                                   << ":1: not text: invalid UTF-8 at column 14" << 0;
    QTest::newRow("CR-only line ends")
        << "cr_only_line_ends.csv" << FileErrorKind::BinaryData
        << ":1: carriage return inside a line at column 22 (lines must end with LF or CRLF)" << 0;
    QTest::newRow("bad sample rate") << "bad_sample_rate.csv" << FileErrorKind::BadMetadata
                                     << ":2: sample_rate_hz must be a positive number, found 'fast'" << 0;
    QTest::newRow("unsupported version")
        << "unsupported_version.csv" << FileErrorKind::UnsupportedVersion
        << ":1: unsupported session format version 2 (this build reads 1)" << 0;
}

void TestSessionReader::reportsEachBadFileWithFileLineAndReason()
{
    QFETCH(QString, file);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, where);
    QFETCH(int, samplesBefore);

    const std::string path = fixture(file.toStdString().c_str());
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, path);
    QVERIFY(outcome.error.has_value());
    QCOMPARE(outcome.error->kind, kind);
    QVERIFY(!outcome.error->isWarning());
    QCOMPARE(text(outcome.error->toString()), text(path) + where);
    QCOMPARE(static_cast<int>(outcome.samples.size()), samplesBefore);
}

void TestSessionReader::skipPolicyCountsBadLinesAsWarnings()
{
    // Four rows, one of each kind of bad data row between good ones.
    const std::string session = "# sample_rate_hz: 100\n"
                                "t_s,ax_g,ay_g,az_g,button\n"
                                "0.00,0,0,1,0\n"
                                "0.01,zero,0,1,0\n"       // line 4
                                "0.02,0,0,1,0\n"
                                "0.03,0,0,1\n"            // line 6
                                "0.04,0,0,1,7\n"          // line 7
                                "0.005,0,0,1,0\n"         // line 8: before 0.02
                                "0.05,0,0,1,1\n";
    SessionReader::Settings settings;
    settings.badLines = BadLinePolicy::Skip;
    SessionReader reader(settings);
    const ReadOutcome outcome = readBytes(reader, session, "skip.csv");
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), std::size_t{3});
    QCOMPARE(outcome.samples[0].tS, 0.0);
    QCOMPARE(outcome.samples[1].tS, 0.02);
    QCOMPARE(outcome.samples[2].tS, 0.05);
    QCOMPARE(reader.diagnostics().skippedLines, std::int64_t{4});
    QCOMPARE(outcome.warnings.size(), std::size_t{4});
    QCOMPARE(text(outcome.warnings[0].toString()), QStringLiteral("skip.csv:4: field 2 (ax_g) is not a number: 'zero'"));
    QCOMPARE(text(outcome.warnings[1].toString()), QStringLiteral("skip.csv:6: expected 5 fields, found 4"));
    QCOMPARE(text(outcome.warnings[2].toString()), QStringLiteral("skip.csv:7: button must be 0 or 1, found '7'"));
    QCOMPARE(text(outcome.warnings[3].toString()),
             QStringLiteral("skip.csv:8: time goes backwards: t_s 0.005 after 0.02"));
    for (const auto& warning : outcome.warnings)
        QVERIFY(warning.isWarning());

    // The same bytes under the default policy stop at line 4 with the first sample delivered.
    SessionReader strict;
    const ReadOutcome stopped = readBytes(strict, session, "skip.csv");
    QVERIFY(stopped.error);
    QCOMPARE(stopped.error->line, std::int64_t{4});
    QCOMPARE(stopped.samples.size(), std::size_t{1});
}

void TestSessionReader::keptWarningsAreBoundedButAllAreCounted()
{
    // An eight-hour recording with a bad line every second must not grow a list of
    // 28,800 warnings; it keeps the first few and counts the rest.
    std::string session = "# sample_rate_hz: 10\nt_s,ax_g,ay_g,az_g\n";
    for (int i = 0; i < 2000; ++i)
        session += std::to_string(i) + (i % 2 == 0 ? ",0,0,1\n" : ",0,x,1\n");
    SessionReader::Settings settings;
    settings.badLines = BadLinePolicy::Skip;
    settings.maxKeptWarnings = 25;
    SessionReader reader(settings);
    const ReadOutcome outcome = readBytes(reader, session, "many.csv");
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), std::size_t{1000});
    QCOMPARE(outcome.warnings.size(), std::size_t{25});
    QCOMPARE(reader.diagnostics().warnings, std::int64_t{1000});
    QCOMPARE(reader.diagnostics().skippedLines, std::int64_t{1000});
    QCOMPARE(outcome.warnings.back().line, std::int64_t{2 + 2 * 25});
}

void TestSessionReader::truncatedLastLineIsAWarningAndEarlierLinesArrive_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<BadLinePolicy>("policy");
    QTest::addColumn<int>("samples");
    QTest::addColumn<QString>("warning");

    const QString cut = QStringLiteral(":9: truncated last line: 2 of 5 fields and no final newline; the line is ignored");
    const QString partial = QStringLiteral(":8: truncated last line: field 4 (az_g) is incomplete ('1.0e') and there is "
                                           "no final newline; the line is ignored");
    QTest::newRow("too few fields, stop") << "truncated_last_line.csv" << BadLinePolicy::Stop << 3 << cut;
    QTest::newRow("too few fields, skip") << "truncated_last_line.csv" << BadLinePolicy::Skip << 3 << cut;
    QTest::newRow("partial number, stop") << "truncated_partial_number.csv" << BadLinePolicy::Stop << 2 << partial;
}

void TestSessionReader::truncatedLastLineIsAWarningAndEarlierLinesArrive()
{
    QFETCH(QString, file);
    QFETCH(BadLinePolicy, policy);
    QFETCH(int, samples);
    QFETCH(QString, warning);

    const std::string path = fixture(file.toStdString().c_str());
    SessionReader::Settings settings;
    settings.badLines = policy;
    SessionReader reader(settings);
    const ReadOutcome outcome = readAll(reader, path);
    QVERIFY2(!outcome.error, outcome.error ? outcome.error->toString().c_str() : "");
    QCOMPARE(static_cast<int>(outcome.samples.size()), samples);
    QCOMPARE(outcome.warnings.size(), std::size_t{1});
    QCOMPARE(outcome.warnings[0].kind, FileErrorKind::TruncatedLastLine);
    QVERIFY(outcome.warnings[0].isWarning());
    QCOMPARE(text(outcome.warnings[0].toString()), text(path) + warning);
    QCOMPARE(reader.diagnostics().skippedLines, std::int64_t{0});
}

void TestSessionReader::completeLastLineWithoutNewlineIsRead()
{
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, fixture("no_final_newline.csv"));
    QVERIFY(!outcome.error);
    QVERIFY(outcome.warnings.empty());
    QCOMPARE(outcome.samples.size(), std::size_t{2});
    QCOMPARE(outcome.samples[1].accelG.z(), 0.984375);
}

void TestSessionReader::badSampleRateMetadataIsAWarningUnderSkip()
{
    SessionReader::Settings settings;
    settings.badLines = BadLinePolicy::Skip;
    SessionReader reader(settings);
    const std::string path = fixture("bad_sample_rate.csv");
    const ReadOutcome outcome = readAll(reader, path);
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), std::size_t{2});
    QVERIFY(!reader.metadata().sampleRateHz);
    QVERIFY(reader.sampleRateEstimated());
    // Two samples 8333 µs apart: the estimate is exactly their reciprocal step.
    QCOMPARE(reader.sampleRateHz(), 1.0 / 0.008333);
    QCOMPARE(outcome.warnings.size(), std::size_t{2});
    QCOMPARE(text(outcome.warnings[0].toString()),
             text(path) + ":2: sample_rate_hz must be a positive number, found 'fast'");
    QCOMPARE(outcome.warnings[1].kind, FileErrorKind::SampleRateEstimated);
}

void TestSessionReader::missingSampleRateOfMillisecondStampsIsTheSensors()
{
    // A 400 Hz 6-axis logger stamping whole milliseconds, one row lost: the steps are 2, 3 or
    // 5 ms and their median one of the first two (500 or 333 Hz). The mean of the steps near
    // it is the period within the rounding over 255 steps (1 ms / 0.64 s, 0.16 %).
    std::ostringstream session;
    session << "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps\n";
    char line[64];
    for (int i = 0; i < 300; ++i) {
        if (i == 120)
            continue;
        std::snprintf(line, sizeof line, "%.3f,0,0,1,0,0,0\n", 10.0 + i * 0.0025);
        session << line;
    }
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, session.str(), "ms_stamps.csv");
    QVERIFY(!outcome.error);
    QVERIFY(reader.sampleRateEstimated());
    QVERIFY2(std::abs(reader.sampleRateHz() / 400.0 - 1.0) < 0.002, std::to_string(reader.sampleRateHz()).c_str());
}

void TestSessionReader::missingSampleRateIsEstimatedFromTheMedianStep()
{
    // 100 Hz stamps printed to 6 decimals, one 0.5 s gap (dropped frames) and one
    // duplicated stamp: the median step ignores both.
    std::ostringstream session;
    session << "t_s,ax_g,ay_g,az_g\n";
    double tS = 0.0;
    char line[64];
    for (int i = 0; i < 300; ++i) {
        if (i == 100)
            tS += 0.5;
        std::snprintf(line, sizeof line, "%.6f,0,0,1\n", tS);
        session << line;
        if (i == 200)
            session << line;
        tS += 1.0 / 120.0;
    }
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, session.str(), "no_rate.csv");
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), std::size_t{301});
    QVERIFY(reader.sampleRateEstimated());
    // Steps alternate 8333/8334 µs; their mean over 255 steps is 1/120 s within 1 µs/255.
    QVERIFY2(std::abs(reader.sampleRateHz() - 120.0) < 0.01, std::to_string(reader.sampleRateHz()).c_str());
    QCOMPARE(outcome.warnings.size(), std::size_t{1});
    QCOMPARE(outcome.warnings[0].kind, FileErrorKind::SampleRateEstimated);
    const QString message = text(outcome.warnings[0].toString());
    QVERIFY2(message.startsWith(QStringLiteral("no_rate.csv: sample_rate_hz missing: estimated 120")), qPrintable(message));
    QVERIFY2(message.endsWith(QStringLiteral(" Hz from 256 samples")), qPrintable(message));
    // The read-ahead samples come back in order and the rest follow.
    for (std::size_t i = 1; i < outcome.samples.size(); ++i)
        QVERIFY(outcome.samples[i].tS >= outcome.samples[i - 1].tS);
}

void TestSessionReader::headerWithoutRowsWarnsThatThereAreNoSamples()
{
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, "# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g\n", "header.csv");
    QVERIFY(outcome.opened);
    QVERIFY(!outcome.error);
    QVERIFY(outcome.samples.empty());
    QCOMPARE(outcome.warnings.size(), std::size_t{1});
    QCOMPARE(text(outcome.warnings[0].toString()), QStringLiteral("header.csv: no data rows after the header"));
}

void TestSessionReader::missingFileIsAnOpenError()
{
    SessionReader reader;
    const std::string path = fixture("does_not_exist.csv");
    const ReadOutcome outcome = readAll(reader, path);
    QVERIFY(!outcome.opened);
    QVERIFY(outcome.error);
    QCOMPARE(outcome.error->kind, FileErrorKind::OpenFailed);
    QCOMPARE(text(outcome.error->toString()), text(path) + ": cannot open: No such file or directory");
    Sample sample;
    QVERIFY(!reader.next(sample));
}

void TestSessionReader::directoryIsAReadError()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    SessionReader reader;
    const std::string path = dir.path().toStdString();
    const ReadOutcome outcome = readAll(reader, path);
    QVERIFY(!outcome.opened);
    QVERIFY(outcome.error);
    QCOMPARE(outcome.error->kind, FileErrorKind::ReadFailed);
    QCOMPARE(text(outcome.error->toString()), text(path) + ": byte 0: read error: Is a directory");
}

void TestSessionReader::lineLongerThanTheBufferIsRefusedOrSkipped()
{
    const std::string session = "# sample_rate_hz: 120\nt_s,ax_g,ay_g,az_g\n0,0,0,1\n# " + std::string(500, 'x')
                              + "\n0.1," + std::string(300, '0') + "1,0,1\n0.2,0,0,1\n";
    SessionReader::Settings settings;
    settings.bufferBytes = 128;
    SessionReader strict(settings);
    const ReadOutcome stopped = readBytes(strict, session, "long.csv");
    QVERIFY(stopped.error);
    QCOMPARE(text(stopped.error->toString()), QStringLiteral("long.csv:4: line longer than 128 bytes"));
    QCOMPARE(stopped.samples.size(), std::size_t{1});

    settings.badLines = BadLinePolicy::Skip;
    SessionReader lenient(settings);
    const ReadOutcome skipped = readBytes(lenient, session, "long.csv");
    QVERIFY(!skipped.error);
    QCOMPARE(skipped.samples.size(), std::size_t{2});
    QCOMPARE(skipped.samples[1].tS, 0.2);
    QCOMPARE(skipped.warnings.size(), std::size_t{2});
    QCOMPARE(text(skipped.warnings[1].toString()), QStringLiteral("long.csv:5: line longer than 128 bytes"));
    QCOMPARE(lenient.diagnostics().lines, std::int64_t{6});
}

void TestSessionReader::tinyBufferGivesTheSameSamplesAsALargeOne()
{
    const std::string bytes = fileBytes(fixture("valid_crlf_bom.csv"));
    QVERIFY(!bytes.empty());
    SessionReader large;
    const ReadOutcome reference = readBytes(large, bytes, "a.csv");
    QCOMPARE(reference.samples.size(), std::size_t{4});
    // 64 bytes holds one row at a time: every row crosses a buffer boundary somewhere.
    SessionReader::Settings settings;
    settings.bufferBytes = 64;
    SessionReader small(settings);
    const ReadOutcome outcome = readBytes(small, bytes, "a.csv");
    QVERIFY(!outcome.error);
    QCOMPARE(outcome.samples.size(), reference.samples.size());
    for (std::size_t i = 0; i < outcome.samples.size(); ++i) {
        QCOMPARE(outcome.samples[i].tS, reference.samples[i].tS);
        QVERIFY(outcome.samples[i].accelG == reference.samples[i].accelG);
    }
    QCOMPARE(text(small.metadata().device), QStringLiteral("ZSTAR3 MMA7456L"));
}

void TestSessionReader::numbersReadAreTheDoublesFromCharsGives()
{
    // The reader has a fast path for plain decimals; whatever the text, each value must
    // be bit for bit what std::from_chars makes of it (correct rounding).
    std::mt19937_64 rng(314159);
    std::vector<std::string> fields;
    std::string session = "t_s,ax_g,ay_g,az_g\n";
    const auto randomNumber = [&rng](int maxDigits) {
        std::string number = rng() % 2 == 0 ? "-" : "";
        const int digits = 1 + static_cast<int>(rng() % static_cast<std::uint64_t>(maxDigits));
        const int point = static_cast<int>(rng() % static_cast<std::uint64_t>(digits + 1));
        for (int d = 0; d < digits; ++d) {
            if (d == point && d > 0)
                number += '.';
            number += static_cast<char>('0' + rng() % 10);
        }
        if (rng() % 5 == 0)
            number += "e" + std::to_string(static_cast<int>(rng() % 40) - 20);
        return number;
    };
    for (int i = 0; i < 20000; ++i) {
        const std::string ax = randomNumber(i % 3 == 0 ? 24 : 17);
        const std::string ay = randomNumber(9);
        const std::string az = randomNumber(22);
        session += std::to_string(i) + "," + ax + "," + ay + "," + az + "\n";
        fields.push_back(ax);
        fields.push_back(ay);
        fields.push_back(az);
    }
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, session, "numbers.csv");
    QVERIFY2(!outcome.error, outcome.error ? outcome.error->toString().c_str() : "");
    QCOMPARE(outcome.samples.size(), std::size_t{20000});
    for (std::size_t i = 0; i < outcome.samples.size(); ++i) {
        for (Eigen::Index axis = 0; axis < 3; ++axis) {
            const std::string& field = fields[3 * i + static_cast<std::size_t>(axis)];
            double expected = 0.0;
            std::from_chars(field.data(), field.data() + field.size(), expected);
            const double read = outcome.samples[i].accelG[axis];
            QVERIFY2(std::memcmp(&read, &expected, sizeof read) == 0, field.c_str());
        }
    }
}

void TestSessionReader::mutatedFilesNeverCrashOrInventData()
{
    const std::string original = fileBytes(fixture("reordered_extra_columns.csv")) + fileBytes(fixture("valid.csv"));
    QVERIFY(original.size() > 200);
    std::mt19937 rng(20261213);
    const char symbols[] = "0123456789.,-+e#:\r\n \t\0\xEF\xBB\xBF\xFFnaninf";
    const std::string alphabet(symbols, sizeof symbols - 1);
    int errors = 0;
    for (int round = 0; round < 3000; ++round) {
        std::string bytes = original;
        const int edits = 1 + static_cast<int>(rng() % 6);
        for (int e = 0; e < edits && !bytes.empty(); ++e) {
            const std::size_t at = rng() % bytes.size();
            switch (rng() % 4) {
            case 0: bytes[at] = alphabet[rng() % alphabet.size()]; break;
            case 1: bytes.erase(at, 1 + rng() % 8); break;
            case 2: bytes.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
            case 3: bytes.resize(at); break;
            }
        }
        SessionReader::Settings settings;
        settings.badLines = round % 2 == 0 ? BadLinePolicy::Stop : BadLinePolicy::Skip;
        settings.bufferBytes = round % 3 == 0 ? 64 : 4096;
        settings.rateProbeSamples = 1 + static_cast<std::size_t>(round % 5);
        SessionReader reader(settings);
        const ReadOutcome outcome = readBytes(reader, bytes, "mutated.csv");
        const auto lines = static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n')) + 1;
        QVERIFY(outcome.samples.size() <= lines);
        for (std::size_t i = 0; i < outcome.samples.size(); ++i) {
            const Sample& sample = outcome.samples[i];
            QVERIFY(std::isfinite(sample.tS));
            QVERIFY(sample.accelG.allFinite());
            QVERIFY(sample.sensor <= 15);
            if (i > 0)
                QVERIFY(sample.tS >= outcome.samples[i - 1].tS);
        }
        if (outcome.error) {
            ++errors;
            QVERIFY(outcome.error->toString().rfind("mutated.csv", 0) == 0);
            QVERIFY(!outcome.error->reason.empty());
        }
    }
    // The mutations are heavy enough that many reads must fail; none may crash.
    QVERIFY(errors > 300);
}

void TestSessionReader::longSessionStreamsInBoundedMemory()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = (dir.path() + "/long.csv").toStdString();
    constexpr int kSamples = 500000;
    {
        accelnav::io::SessionWriter writer;
        accelnav::io::SessionMetadata metadata;
        metadata.sampleRateHz = 120.0;
        metadata.device = "simulated";
        QVERIFY(!writer.open(path, metadata));
        Sample sample;
        for (int i = 0; i < kSamples; ++i) {
            sample.tS = i / 120.0;
            sample.accelG = accelnav::dsp::Vec3((i % 64) / 64.0, -(i % 32) / 64.0, 1.0 + (i % 7) / 64.0);
            sample.button = (i / 120) % 2 == 1;
            QVERIFY(!writer.write(sample));
        }
        QVERIFY(!writer.close());
    }
    const long long residentBefore = residentBytes();
    SessionReader::Settings settings;
    settings.bufferBytes = 4096;
    SessionReader reader(settings);
    QVERIFY(reader.open(path));
    Sample sample;
    Sample last;
    std::int64_t count = 0;
    while (reader.next(sample)) {
        last = sample;
        ++count;
    }
    const long long residentAfter = residentBytes();
    QVERIFY(!reader.error());
    QCOMPARE(count, std::int64_t{kSamples});
    constexpr int kLast = kSamples - 1;
    QCOMPARE(last.tS, 4166.658333);   // 499999 / 120 to 6 decimals
    QCOMPARE(last.accelG.x(), (kLast % 64) / 64.0);
    QCOMPARE(last.accelG.y(), -(kLast % 32) / 64.0);
    QCOMPARE(last.accelG.z(), 1.0 + (kLast % 7) / 64.0);
    QCOMPARE(last.button, (kLast / 120) % 2 == 1);
    // The file is about 20 MB; a streaming read keeps only its 4 KiB buffer.
    if (residentBefore > 0 && residentAfter > 0)
        QVERIFY2(residentAfter - residentBefore < 4 * 1024 * 1024, std::to_string(residentAfter - residentBefore).c_str());
}

void TestSessionReader::readsGyroColumnsAndTheGyroRange()
{
    // docs/formats.md §2.2: the gyro columns in any order, the button and sensor columns optional.
    const std::string bytes = "# accelnav-session: 1\n"
                              "# sample_rate_hz: 200\n"
                              "# gyro_range_dps: 2000\n"
                              "gz_dps,t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,sensor\n"
                              "-90.5,0.000,0.015625,-0.03125,1.0,0.25,-1.5,2\n"
                              "1e-3,0.005,0,0,1,+0.125,2000,2\n";
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, bytes, "six_axis.csv");
    QVERIFY(outcome.opened);
    QVERIFY2(!outcome.error, outcome.error ? outcome.error->toString().c_str() : "");
    QVERIFY(outcome.warnings.empty());
    QVERIFY(reader.hasGyroColumns());
    QVERIFY(!reader.hasButtonColumn());
    QVERIFY(reader.hasSensorColumn());
    QCOMPARE(reader.layout(), accelnav::io::SessionLayout::Accelnav);
    QCOMPARE(reader.metadata().gyroRangeDps.value_or(0.0), 2000.0);
    QCOMPARE(outcome.samples.size(), std::size_t{2});
    for (const Sample& sample : outcome.samples)
        QVERIFY(sample.hasGyro);
    // The values as std::from_chars reads the decimals.
    QCOMPARE(outcome.samples[0].gyroDps.x(), 0.25);
    QCOMPARE(outcome.samples[0].gyroDps.y(), -1.5);
    QCOMPARE(outcome.samples[0].gyroDps.z(), -90.5);
    QCOMPARE(outcome.samples[0].accelG.x(), 0.015625);
    QCOMPARE(outcome.samples[1].gyroDps.x(), 0.125);
    QCOMPARE(outcome.samples[1].gyroDps.y(), 2000.0);
    QCOMPARE(outcome.samples[1].gyroDps.z(), 0.001);
    QCOMPARE(outcome.samples[1].tS, 0.005);
    QCOMPARE(outcome.samples[1].sensor, std::uint8_t{2});
}

void TestSessionReader::accelerometerOnlyFileHasNoGyro()
{
    SessionReader reader;
    const ReadOutcome outcome = readAll(reader, fixture("valid.csv"));
    QVERIFY(!outcome.error);
    QVERIFY(!reader.hasGyroColumns());
    QCOMPARE(reader.layout(), accelnav::io::SessionLayout::Accelnav);
    QVERIFY(!reader.metadata().gyroRangeDps);
    for (const Sample& sample : outcome.samples) {
        QVERIFY(!sample.hasGyro);
        QVERIFY(sample.gyroDps == accelnav::dsp::Vec3::Zero());
    }
    const accelnav::io::SessionData data = accelnav::io::readSession(fixture("valid.csv"));
    QVERIFY(!data.hasGyro);
    QCOMPARE(data.layout, accelnav::io::SessionLayout::Accelnav);
}

void TestSessionReader::refusesBadGyroFilesWithFileLineAndReason_data()
{
    QTest::addColumn<QString>("bytes");
    QTest::addColumn<FileErrorKind>("kind");
    QTest::addColumn<QString>("where");   // what follows the name in toString()
    QTest::addColumn<int>("samplesBefore");

    const QString header = QStringLiteral("# accelnav-session: 1\n# sample_rate_hz: 100\n");
    QTest::newRow("only gx_dps") << header + "t_s,ax_g,ay_g,az_g,gx_dps,button\n0,0,0,1,0,0\n"
                                 << FileErrorKind::MissingColumn
                                 << ":3: incomplete gyroscope columns: 'gy_dps', 'gz_dps' missing (a gyroscope "
                                    "needs all three axes or none)"
                                 << 0;
    QTest::newRow("two gyro axes") << header + "t_s,ax_g,ay_g,az_g,gx_dps,gz_dps\n0,0,0,1,0,0\n"
                                   << FileErrorKind::MissingColumn
                                   << ":3: incomplete gyroscope columns: 'gy_dps' missing (a gyroscope needs all "
                                      "three axes or none)"
                                   << 0;
    QTest::newRow("duplicate gyro column")
        << header + "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps,gy_dps\n" << FileErrorKind::DuplicateColumn
        << ":3: duplicate column 'gy_dps'" << 0;
    const QString six = header + "t_s,ax_g,ay_g,az_g,gx_dps,gy_dps,gz_dps,button\n0,0,0,1,0,0,0,0\n";
    QTest::newRow("gyro not a number") << six + "0.01,0,0,1,0,x1,0,0\n" << FileErrorKind::NonNumeric
                                       << ":5: field 6 (gy_dps) is not a number: 'x1'" << 1;
    QTest::newRow("gyro not finite") << six + "0.01,0,0,1,0,0,nan,1\n" << FileErrorKind::NonFinite
                                     << ":5: field 7 (gz_dps) is not finite: 'nan'" << 1;
    QTest::newRow("gyro field missing") << six + "0.01,0,0,1,0,0,1\n" << FileErrorKind::WrongFieldCount
                                        << ":5: expected 8 fields, found 7" << 1;
    QTest::newRow("bad gyro range") << "# gyro_range_dps: -250\nt_s,ax_g,ay_g,az_g\n" << FileErrorKind::BadMetadata
                                    << ":1: gyro_range_dps must be a positive number, found '-250'" << 0;
    QTest::newRow("bad ground") << "# ground: hilly\nt_s,ax_g,ay_g,az_g\n" << FileErrorKind::BadMetadata
                                << ":1: ground must be level or sloped, found 'hilly'" << 0;
}

void TestSessionReader::refusesBadGyroFilesWithFileLineAndReason()
{
    QFETCH(QString, bytes);
    QFETCH(FileErrorKind, kind);
    QFETCH(QString, where);
    QFETCH(int, samplesBefore);
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, bytes.toStdString(), "gyro.csv");
    QVERIFY(outcome.error);
    QCOMPARE(outcome.error->kind, kind);
    QCOMPARE(text(outcome.error->toString()), QStringLiteral("gyro.csv") + where);
    QCOMPARE(static_cast<int>(outcome.samples.size()), samplesBefore);
}

void TestSessionReader::countsRepeatedTimeStampsWithoutAWarningForItsOwnFiles()
{
    // Equal times were always allowed in accelnav's own files; they are counted now, and
    // the warnings stay what they were.
    const std::string bytes = "# sample_rate_hz: 100\nt_s,ax_g,ay_g,az_g\n0,0,0,1\n0,0,0,1\n0.01,0,0,1\n"
                              "0.02,0,0,1\n0.02,0,0,1\n0.02,0,0,1\n";
    SessionReader reader;
    const ReadOutcome outcome = readBytes(reader, bytes, "repeats.csv");
    QVERIFY(!outcome.error);
    QVERIFY(outcome.warnings.empty());
    QCOMPARE(outcome.samples.size(), std::size_t{6});
    QCOMPARE(reader.diagnostics().repeatedTimeStamps, std::int64_t{3});
}

QTEST_APPLESS_MAIN(TestSessionReader)
#include "tst_session_reader.moc"
