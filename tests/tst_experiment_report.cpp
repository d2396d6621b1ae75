// Tests of the experiment report (core/report): its statistics against values worked
// out by hand, the seed's appendix row against the appendix's own rows, matching by time
// and by order with what is unmatched listed, a broken session named and skipped while
// the rest is scored, threads that change nothing, the numbers of a direct pipeline run,
// and a PDF with its pages and figures.

#include "dsp/accuracy.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "dsp/simulator_scenarios.h"
#include "dsp/stroke_pipeline.h"
#include "io/ground_truth_file.h"
#include "io/session_reader.h"
#include "io/session_writer.h"
#include "report/experiment_runner.h"
#include "report/imu_session_run.h"
#include "report/report_files.h"
#include "report/report_pdf.h"
#include "report/session_inputs.h"
#include "report/thesis_appendix.h"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace accelnav;

namespace {

/// A simulated session and its ground truth written as accelnav-cli simulate does.
struct SimulatedSession {
    std::string session;
    std::string groundTruth;
    dsp::Calibration calibration;   ///< the device's exact inverse
};

SimulatedSession writeSimulated(const QString& dir, std::uint64_t seed, int strokes)
{
    QDir().mkpath(dir);
    dsp::SimulatorSettings settings;
    settings.seed = seed;
    settings.strokes = strokes;
    dsp::PointerSimulator simulator(settings);
    io::SessionMetadata metadata;
    metadata.sampleRateHz = settings.sampleRateHz;
    metadata.rangeG = settings.rangeG;
    SimulatedSession out;
    out.session = QDir(dir).filePath(QStringLiteral("session.csv")).toStdString();
    out.groundTruth = QDir(dir).filePath(QStringLiteral("ground_truth.json")).toStdString();
    if (const auto failure = io::writeSessionAndTruth(simulator, out.session, out.groundTruth, metadata))
        qFatal("%s", failure->toString().c_str());
    out.calibration = simulator.device().trueCalibration();
    return out;
}

/// A simulated 6-axis session (docs/simulator.md §5) with its ground truth; the calibration
/// is the device's exact inverse with its gyro bias and tip offset.
SimulatedSession writeSimulatedImu(const QString& dir, std::uint64_t seed, int strokes)
{
    QDir().mkpath(dir);
    const std::optional<dsp::ImuPointerSettings> settings = dsp::imuScenarioSettings("imu-square", seed, strokes);
    if (!settings)
        qFatal("no imu-square scenario");
    dsp::ImuPointerSimulator simulator(*settings);
    io::SessionMetadata metadata;
    metadata.sampleRateHz = settings->base.sampleRateHz;
    metadata.rangeG = settings->base.rangeG;
    metadata.gyroRangeDps = settings->gyro.rangeDps;
    io::SessionWriter::Settings columns;
    columns.gyroColumns = io::SessionWriter::GyroColumns::Present;
    SimulatedSession out;
    out.session = QDir(dir).filePath(QStringLiteral("session.csv")).toStdString();
    out.groundTruth = QDir(dir).filePath(QStringLiteral("ground_truth.json")).toStdString();
    if (const auto failure = io::writeSessionAndTruth(simulator, out.session, out.groundTruth, metadata, columns))
        qFatal("%s", failure->toString().c_str());
    out.calibration = simulator.device().trueCalibration();
    out.calibration.gyroBiasDps = simulator.gyro().biasDps;
    out.calibration.tipOffsetCm = simulator.tipOffsetCm();
    return out;
}

report::StrokeRow row(double estimatedCm, double trueCm, double uncertaintyCm, double durationS = 0.5)
{
    report::StrokeRow r;
    r.session = "hand.csv";
    r.durationS = durationS;
    r.match.estimatedCm = estimatedCm;
    r.match.trueLengthCm = trueCm;
    r.match.signedErrorCm = estimatedCm - trueCm;
    r.match.errorCm = std::abs(estimatedCm - trueCm);
    r.match.uncertaintyCm = uncertaintyCm;
    return r;
}

report::Configuration configuration(const std::string& spec)
{
    std::string error;
    const auto choice = dsp::parsePipelineChoice(spec, error);
    if (!choice)
        qFatal("%s", error.c_str());
    return {choice->spec(), *choice};
}

QByteArray readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Share of the pixels in a rectangle of the image that have exactly this colour.
double shareOfColour(const QImage& image, const QRect& area, QRgb colour)
{
    int hits = 0;
    int all = 0;
    for (int y = area.top(); y <= area.bottom(); y += 2)
        for (int x = area.left(); x <= area.right(); x += 2, ++all)
            hits += (image.pixel(x, y) & 0xffffff) == (colour & 0xffffff) ? 1 : 0;
    return all == 0 ? 0.0 : static_cast<double>(hits) / all;
}

} // namespace

class TestExperimentReport final : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    std::vector<SimulatedSession> m_sessions;   ///< four short sessions shared by the tests

    report::ExperimentSettings settingsFor(const std::vector<std::string>& sessions) const
    {
        report::ExperimentSettings s;
        s.sessions = sessions;
        s.calibration = m_sessions.front().calibration;
        s.configurations = {configuration("improved"), configuration("thesis,integrator=trapezoid")};
        s.truth.kind = report::TruthKind::GroundTruthFiles;
        s.truth.groundTruthDirectory = m_dir.path().toStdString();
        return s;
    }

    std::vector<std::string> sessionPaths() const
    {
        std::vector<std::string> paths;
        for (const SimulatedSession& s : m_sessions)
            paths.push_back(s.session);
        return paths;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        for (int k = 0; k < 4; ++k)
            m_sessions.push_back(writeSimulated(m_dir.filePath(QStringLiteral("run%1").arg(k)), 40 + k, 12));
    }

    void statisticsMatchHandComputedValues()
    {
        // Errors 0.25, 0.5, 0, 1.125 cm (binary fractions, so every share is exact).
        report::ConfigurationReport c;
        c.strokes = {row(3.25, 3.0, 0.125, 0.5), row(2.5, 3.0, 0.5, 0.75), row(3.0, 3.0, 0.0625, 0.25),
                     row(4.125, 3.0, 0.5, 0.5)};
        report::computeStatistics(c, 4, 4);
        const dsp::AccuracySummary& s = c.statistics;
        constexpr double tol = 1e-12;
        QCOMPARE(s.strokes, std::size_t(4));
        QVERIFY(std::abs(s.rmsErrorCm - std::sqrt((0.0625 + 0.25 + 0.0 + 1.265625) / 4.0)) < tol);
        QVERIFY(std::abs(s.meanErrorCm - 0.46875) < tol);
        QVERIFY(std::abs(s.medianErrorCm - 0.375) < tol);   // (0.25 + 0.5) / 2
        // Σ(e − 0.46875)² = 0.69921875 over n − 1 = 3
        QVERIFY(std::abs(s.stdErrorCm - std::sqrt(0.69921875 / 3.0)) < tol);
        QCOMPARE(s.minErrorCm, 0.0);
        QCOMPARE(s.maxErrorCm, 1.125);
        QVERIFY(std::abs(s.meanSignedErrorCm - 0.21875) < tol);   // (0.25 − 0.5 + 0 + 1.125) / 4
        QCOMPARE(s.shareUnderHalfCm, 0.5);    // 0.5 itself is not under 0.5
        QCOMPARE(s.shareUnder1Cm, 0.75);
        QCOMPARE(s.coveredAt1Sigma, 0.5);     // 0.5 ≤ 0.5 and 0 ≤ 0.0625
        QCOMPARE(s.coveredByUncertainty, 0.75);   // 0.25 ≤ 2·0.125 too
        QCOMPARE(c.histogram, (std::vector<int>{2, 1, 1}));
        QVERIFY(std::abs(c.averages.durationS - 0.5) < tol);
        QVERIFY(std::abs(c.averages.distanceCm - 12.875 / 4.0) < tol);
    }

    void appendixRowReproducesTheAppendix()
    {
        // The appendix's rows, read here on their own from the repository's copy.
        const QByteArray csv = readAll(QStringLiteral(ACCELNAV_DATA_DIR "/thesis/appendix_a.csv"));
        QVERIFY(!csv.isEmpty());
        QCOMPARE(readAll(QString::fromLatin1(report::kThesisAppendixResource)), csv);
        std::vector<double> errors, distances;
        for (const QByteArray& line : csv.split('\n')) {
            const QList<QByteArray> f = line.trimmed().split(',');
            if (line.startsWith('#') || f.size() != 6 || f[0] == "stroke")
                continue;
            distances.push_back(f[4].toDouble());
            errors.push_back(f[5].toDouble());
        }
        QCOMPARE(errors.size(), std::size_t(150));
        double squares = 0.0, sum = 0.0, distance = 0.0, maxError = 0.0;
        int under1 = 0;
        for (std::size_t k = 0; k < errors.size(); ++k) {
            squares += errors[k] * errors[k];
            sum += errors[k];
            distance += distances[k];
            maxError = std::max(maxError, errors[k]);
            under1 += errors[k] < 1.0 ? 1 : 0;
        }
        const report::ConfigurationReport a = report::thesisAppendix();
        QCOMPARE(a.name, std::string("thesis-appendix-a"));
        QVERIFY(a.isThesisAppendix());
        const dsp::AccuracySummary& s = a.statistics;
        QCOMPARE(s.strokes, std::size_t(150));
        QVERIFY(std::abs(s.rmsErrorCm - std::sqrt(squares / 150.0)) < 1e-12);
        QVERIFY(std::abs(s.meanErrorCm - sum / 150.0) < 1e-12);
        QCOMPARE(s.maxErrorCm, maxError);
        QCOMPARE(s.shareUnder1Cm, under1 / 150.0);
        QVERIFY(std::abs(a.averages.distanceCm - distance / 150.0) < 1e-12);
        QCOMPARE(s.withUncertainty, std::size_t(0));
        // docs/simulator.md §2's reading of the same rows.
        QVERIFY(std::abs(s.rmsErrorCm - 1.62) < 0.005);
        QVERIFY(std::abs(s.meanErrorCm - 1.234) < 0.0005);
        QVERIFY(std::abs(s.maxErrorCm - 7.02) < 0.0005);
        QCOMPARE(under1, 77);   // 51 %
        QVERIFY(std::abs(a.averages.distanceCm - 2.59) < 0.005);
        // The note names both sets of numbers.
        const QString note = report::printedTableNote(a);
        QVERIFY2(note.contains(QStringLiteral("1.2897")) && note.contains(QStringLiteral("1.619")), qPrintable(note));
    }

    void appendixWithABadRowIsRefusedWithItsLine()
    {
        report::ConfigurationReport out;
        const auto error = report::parseThesisAppendix("# comment\nstroke,a,b,c,d,e\n1,0.5,0,1,3,0\n2,0.5,x,1,3,0\n",
                                                       "appendix.csv", out);
        QVERIFY(error);
        QCOMPARE(error->toString(), std::string("appendix.csv:4: field 3 is not a number: 'x'"));
    }

    void matchingByTimeListsTheStrokeWithoutTruth()
    {
        // Drop one true stroke: by time its estimate is left over and every other stroke
        // keeps its own truth.
        const QString dir = m_dir.filePath(QStringLiteral("dropped"));
        QVERIFY(QDir().mkpath(dir));
        io::GroundTruth truth;
        QVERIFY(!io::readGroundTruth(m_sessions[0].groundTruth, truth));
        truth.strokes.erase(truth.strokes.begin() + 5);
        QVERIFY(!io::writeGroundTruth(QDir(dir).filePath(QStringLiteral("session.json")).toStdString(), truth));

        report::ExperimentSettings s = settingsFor({m_sessions[0].session});
        s.truth.groundTruthDirectory = dir.toStdString();
        s.configurations = {configuration("improved")};
        const report::ExperimentReport byTime = report::runExperiment(s);
        QVERIFY(byTime.skipped.empty());
        QCOMPARE(byTime.unmatched.size(), std::size_t(1));
        QCOMPARE(byTime.unmatched[0].kind, report::Unmatched::Kind::ExtraStroke);
        QCOMPARE(byTime.unmatched[0].index, 5);
        const report::ConfigurationReport& c = byTime.configurations[0];
        QCOMPARE(c.strokes.size(), std::size_t(11));
        for (const report::StrokeRow& r : c.strokes)
            QCOMPARE(r.match.truthIndex, r.match.resultIndex);
        QVERIFY(c.statistics.maxErrorCm < 0.5);

        // By order the strokes after the gap meet the wrong truth and the last is left over.
        s.truth.match = report::MatchMode::ByOrder;
        const report::ExperimentReport byOrder = report::runExperiment(s);
        QCOMPARE(byOrder.unmatched.size(), std::size_t(1));
        QCOMPARE(byOrder.unmatched[0].index, 11);
        const std::vector<report::StrokeRow>& rows = byOrder.configurations[0].strokes;
        QCOMPARE(rows.size(), std::size_t(11));
        QCOMPARE(rows[4].match.truthIndex, 4);
        QCOMPARE(rows[5].match.truthIndex, 6);
        QCOMPARE(rows[5].match.resultIndex, 5);
    }

    void missedTrueStrokeIsListed()
    {
        // Truth with a stroke no estimate can overlap (long after the recording ends).
        const QString dir = m_dir.filePath(QStringLiteral("extra-truth"));
        QVERIFY(QDir().mkpath(dir));
        io::GroundTruth truth;
        QVERIFY(!io::readGroundTruth(m_sessions[1].groundTruth, truth));
        dsp::GroundTruthStroke late = truth.strokes.back();
        late.index = 99;
        late.pressS += 1000.0;
        late.releaseS += 1000.0;
        truth.strokes.push_back(late);
        QVERIFY(!io::writeGroundTruth(QDir(dir).filePath(QStringLiteral("session.json")).toStdString(), truth));
        report::ExperimentSettings s = settingsFor({m_sessions[1].session});
        s.truth.groundTruthDirectory = dir.toStdString();
        s.configurations = {configuration("improved")};
        const report::ExperimentReport r = report::runExperiment(s);
        QCOMPARE(r.unmatched.size(), std::size_t(1));
        QCOMPARE(r.unmatched[0].kind, report::Unmatched::Kind::MissedStroke);
        QCOMPARE(r.unmatched[0].index, 99);
        QCOMPARE(r.configurations[0].statistics.missed, std::size_t(1));
    }

    void brokenSessionIsNamedAndSkipped()
    {
        // A copy of a good session with row 12 of the file made unreadable.
        const QString broken = m_dir.filePath(QStringLiteral("broken/session.csv"));
        QVERIFY(QDir().mkpath(QFileInfo(broken).path()));
        QList<QByteArray> lines = readAll(QString::fromStdString(m_sessions[2].session)).split('\n');
        QVERIFY(lines.size() > 20 && lines[11].count(',') >= 3);
        lines[11] = "0.5,0.0,abc,1.0,0";
        QFile out(broken);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(lines.join('\n'));
        out.close();

        report::ExperimentSettings s = settingsFor({m_sessions[0].session, broken.toStdString(), m_sessions[3].session,
                                                    m_dir.filePath(QStringLiteral("nowhere.csv")).toStdString()});
        s.truth.kind = report::TruthKind::ExpectedLength;
        const report::ExperimentReport r = report::runExperiment(s);
        QCOMPARE(r.sessions.size(), std::size_t(2));
        QCOMPARE(r.skipped.size(), std::size_t(2));
        QCOMPARE(r.skipped[0].session, broken.toStdString());
        QVERIFY2(r.skipped[0].reason.rfind(broken.toStdString() + ":12: ", 0) == 0, r.skipped[0].reason.c_str());
        QVERIFY(r.skipped[1].reason.find("nowhere.csv") != std::string::npos);
        // The two good sessions are scored in full, in the order given.
        const std::vector<report::StrokeRow>& rows = r.configurations[0].strokes;
        QCOMPARE(rows.size(), std::size_t(24));
        QCOMPARE(rows.front().session, m_sessions[0].session);
        QCOMPARE(rows.back().session, m_sessions[3].session);
    }

    void aButtonNeverPressedIsInTheSessionsWarnings()
    {
        // A copy of a good session with its button column held at 0: no stroke, and the
        // session's summary says why, in accelnav-cli's words.
        const QString held = m_dir.filePath(QStringLiteral("held/session.csv"));
        QVERIFY(QDir().mkpath(QFileInfo(held).path()));
        QList<QByteArray> lines = readAll(QString::fromStdString(m_sessions[2].session)).split('\n');
        bool header = true;
        for (QByteArray& line : lines) {
            if (line.isEmpty() || line.startsWith('#'))
                continue;
            if (header) {
                QVERIFY(line.endsWith(",button"));
                header = false;
                continue;
            }
            line[line.size() - 1] = '0';
        }
        QFile out(held);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(lines.join('\n'));
        out.close();
        report::ExperimentSettings s = settingsFor({m_sessions[2].session, held.toStdString()});
        s.truth.kind = report::TruthKind::ExpectedLength;
        s.configurations = {configuration("improved")};
        const report::ExperimentReport r = report::runExperiment(s);
        QCOMPARE(r.sessions.size(), std::size_t(2));
        const auto neverPressed = [](const report::SessionSummary& summary) {
            return std::any_of(summary.warnings.begin(), summary.warnings.end(), [](const std::string& w) {
                return w.find("the button is never pressed") != std::string::npos;
            });
        };
        QVERIFY(!neverPressed(r.sessions[0]));
        QVERIFY(neverPressed(r.sessions[1]));
    }

    void sessionWithoutGroundTruthIsSkipped()
    {
        report::ExperimentSettings s = settingsFor({m_sessions[0].session});
        s.truth.groundTruthDirectory = m_dir.filePath(QStringLiteral("empty")).toStdString();
        const report::ExperimentReport r = report::runExperiment(s);
        QCOMPARE(r.skipped.size(), std::size_t(1));
        QVERIFY(r.skipped[0].reason.find("no ground truth") != std::string::npos);
        QVERIFY(r.sessions.empty());
    }

    void folderStandsForItsSessions()
    {
        // The folder holds the four sessions (and none of the calibration recordings).
        QFile::copy(QString::fromStdString(m_sessions[0].session), m_dir.filePath(QStringLiteral("run0/calibration_session.csv")));
        const report::SessionInputs inputs = report::expandSessionInputs({m_dir.path().toStdString() + "/run1",
                                                                          m_dir.path().toStdString() + "/run0"});
        QCOMPARE(inputs.files.size(), std::size_t(2));
        QVERIFY(inputs.files[0].find("run1/session.csv") != std::string::npos);
        QVERIFY(inputs.files[1].find("run0/session.csv") != std::string::npos);
        // simulate's layout: runs/NAME/session.csv finds runs/NAME/ground_truth.json.
        const std::vector<std::string> candidates = report::groundTruthCandidates(m_sessions[1].session, m_dir.path().toStdString());
        QVERIFY(std::find(candidates.begin(), candidates.end(), m_sessions[1].groundTruth) != candidates.end());
    }

    void threadsGiveTheSameReport()
    {
        report::ExperimentSettings s = settingsFor(sessionPaths());
        s.jobs = 1;
        const report::ExperimentReport serial = report::runExperiment(s);
        s.jobs = 4;
        std::vector<std::size_t> progress;
        const report::ExperimentReport parallel =
            report::runExperiment(s, [&](std::size_t done, std::size_t total) { progress.push_back(done * 10 + total); });
        QCOMPARE(progress, (std::vector<std::size_t>{14, 24, 34, 44}));
        QCOMPARE(report::reportToJson(parallel), report::reportToJson(serial));
        const QString a = m_dir.filePath(QStringLiteral("csv-serial"));
        const QString b = m_dir.filePath(QStringLiteral("csv-parallel"));
        QVERIFY(!report::writeReportCsv(serial, a.toStdString()));
        QVERIFY(!report::writeReportCsv(parallel, b.toStdString()));
        for (const char* name : {report::kSummaryCsv, report::kStrokesCsv, report::kHistogramCsv})
            QCOMPARE(readAll(QDir(b).filePath(QString::fromLatin1(name))),
                     readAll(QDir(a).filePath(QString::fromLatin1(name))));
        QCOMPARE(serial.configurations.front().strokes.size(), std::size_t(48));
    }

    void cancelLeavesTheRestOut()
    {
        report::ExperimentSettings s = settingsFor(sessionPaths());
        std::atomic<bool> cancel{true};
        const report::ExperimentReport r = report::runExperiment(s, {}, &cancel);
        QVERIFY(r.cancelled);
        QVERIFY(r.sessions.empty());
    }

    void reportEqualsTheDirectPipelineRun()
    {
        // bench_accuracy's computation (docs/simulator.md §2's experiment, 150 strokes): the pipeline over
        // the session's samples, matched by time and summarised, against the report's numbers.
        const SimulatedSession sim = writeSimulated(m_dir.filePath(QStringLiteral("bench")), 7, 150);
        const io::SessionData data = io::readSession(sim.session);
        io::GroundTruth truth;
        QVERIFY(!io::readGroundTruth(sim.groundTruth, truth));
        report::ExperimentSettings s = settingsFor({sim.session});
        s.calibration = sim.calibration;
        s.truth.groundTruthDirectory = m_dir.filePath(QStringLiteral("bench")).toStdString();
        s.configurations = {configuration("improved"), configuration("thesis")};
        s.jobs = 2;
        const report::ExperimentReport r = report::runExperiment(s);
        for (std::size_t k = 0; k < s.configurations.size(); ++k) {
            dsp::StrokePipeline pipeline(s.configurations[k].choice.settingsFor(data.sampleRateHz, 2.0), sim.calibration);
            std::vector<dsp::StrokeResult> results;
            for (const dsp::Sample& sample : data.samples)
                if (auto result = pipeline.push(sample))
                    results.push_back(*result);
            if (auto result = pipeline.finish())
                results.push_back(*result);
            const dsp::AccuracySummary direct =
                dsp::summarise(dsp::matchStrokes(truth.strokes, results), truth.strokes.size(), results.size());
            const dsp::AccuracySummary& ours = r.configurations[k].statistics;
            QCOMPARE(ours.strokes, direct.strokes);
            QCOMPARE(ours.rmsErrorCm, direct.rmsErrorCm);
            QCOMPARE(ours.meanErrorCm, direct.meanErrorCm);
            QCOMPARE(ours.medianErrorCm, direct.medianErrorCm);
            QCOMPARE(ours.maxErrorCm, direct.maxErrorCm);
            QCOMPARE(ours.shareUnder1Cm, direct.shareUnder1Cm);
            QCOMPARE(ours.meanEstimatedCm, direct.meanEstimatedCm);
            QCOMPARE(ours.coveredByUncertainty, direct.coveredByUncertainty);
        }
        QVERIFY(r.configurations[0].statistics.rmsErrorCm < r.configurations[1].statistics.rmsErrorCm);
        QCOMPARE(r.configurations[static_cast<std::size_t>(r.bestConfiguration())].name, std::string("improved"));
    }

    void imuSessionIsScoredByImuAsProcessRunsIt()
    {
        // Preset imu through the report is the loop accelnav-cli process runs (report/imu_session_run.h):
        // the same distances.
        const QString folder = m_dir.filePath(QStringLiteral("imu"));
        const SimulatedSession sim = writeSimulatedImu(folder, 5, 4);
        report::ExperimentSettings s = settingsFor({sim.session});
        s.calibration = sim.calibration;
        s.truth.groundTruthDirectory = folder.toStdString();
        s.configurations = {configuration("imu"), configuration("improved")};
        const report::ExperimentReport r = report::runExperiment(s);
        QVERIFY(r.skipped.empty());
        const report::ConfigurationReport& imu = r.configurations[0];
        QCOMPARE(imu.name, std::string("imu"));
        QCOMPARE(imu.strokes.size(), std::size_t(4));

        io::SessionReader reader;
        QVERIFY(reader.open(sim.session));
        QVERIFY(reader.hasGyroColumns());
        report::ImuSessionRun direct(report::imuSettingsFor(reader.metadata(), false), sim.calibration,
                                     reader.hasButtonColumn());
        dsp::Sample sample;
        while (reader.next(sample))
            direct.push(sample, reader.referenceTimesS());
        direct.finish();
        QCOMPARE(direct.strokes().size(), std::size_t(4));
        for (std::size_t k = 0; k < 4; ++k)
            QCOMPARE(imu.strokes[k].match.estimatedCm, direct.strokes()[k].distanceCm());
        // With the device's exact calibration and tip offset preset imu measures the square's
        // sides to about a millimetre here (0.109 cm RMS measured; the 6-axis families of
        // bench_accuracy read 0.16 cm with the exact device; improved 9.9 cm), the
        // accelerometer-only preset blind to the turns while drawing far worse.
        QVERIFY2(imu.statistics.rmsErrorCm <= 0.15, std::to_string(imu.statistics.rmsErrorCm).c_str());
        QCOMPARE(r.configurations[1].strokes.size(), std::size_t(4));
        QVERIFY(r.configurations[1].statistics.rmsErrorCm > 3.0 * imu.statistics.rmsErrorCm);
        // Preset imu keeps no acceleration traces: its Appendix A acceleration columns are 0.
        QCOMPARE(imu.strokes.front().accelMeanCmS2, 0.0);
    }

    void imuOnAnAccelerometerSessionIsSkippedForImuOnly()
    {
        const SimulatedSession sim = writeSimulatedImu(m_dir.filePath(QStringLiteral("imu2")), 6, 4);
        report::ExperimentSettings s = settingsFor({m_sessions[0].session, sim.session});
        s.truth.kind = report::TruthKind::ExpectedLength;
        s.configurations = {configuration("imu"), configuration("improved")};
        const report::ExperimentReport r = report::runExperiment(s);
        QCOMPARE(r.sessions.size(), std::size_t(2));
        QCOMPARE(r.skipped.size(), std::size_t(1));
        QCOMPARE(r.skipped[0].session, m_sessions[0].session);
        QVERIFY2(r.skipped[0].reason.find("configuration imu needs a gyroscope") != std::string::npos,
                 r.skipped[0].reason.c_str());
        // imu scores the 6-axis session only; improved scores both (12 + 4 strokes).
        for (const report::StrokeRow& row : r.configurations[0].strokes)
            QCOMPARE(row.session, sim.session);
        QCOMPARE(r.configurations[0].strokes.size(), std::size_t(4));
        QCOMPARE(r.configurations[1].strokes.size(), std::size_t(16));
        for (const report::Unmatched& u : r.unmatched)
            QVERIFY(!(u.configuration == "imu" && u.session == m_sessions[0].session));
    }

    void defaultsAddImuWhenASessionHasAGyro()
    {
        const SimulatedSession sim = writeSimulatedImu(m_dir.filePath(QStringLiteral("imu3")), 8, 2);
        std::vector<std::string> plain;
        for (const report::Configuration& c : report::defaultConfigurations())
            plain.push_back(c.name);
        std::vector<std::string> names;
        for (const report::Configuration& c : report::defaultConfigurationsFor({m_sessions[0].session}))
            names.push_back(c.name);
        QCOMPARE(names, plain);
        names.clear();
        for (const report::Configuration& c : report::defaultConfigurationsFor({m_sessions[0].session, sim.session}))
            names.push_back(c.name);
        std::vector<std::string> withImu = plain;
        withImu.insert(withImu.begin() + 1, "imu");
        QCOMPARE(names, withImu);
    }

    void pdfHasItsPagesAndFigures()
    {
        report::ExperimentSettings s = settingsFor(sessionPaths());
        const report::ExperimentReport r = report::runExperiment(s);
        const QString path = m_dir.filePath(QStringLiteral("report.pdf"));
        QVERIFY(!report::writeReportPdf(r, path.toStdString()));
        const QByteArray pdf = readAll(path);
        QVERIFY(pdf.startsWith("%PDF-"));
        // title + comparison + a figure page per configuration (two and the appendix) + 1 page of 48 strokes
        const int expected = 1 + 1 + 3 + 1;
        QCOMPARE(report::reportPdfPageCount(r), expected);
        int pageObjects = 0;
        const QRegularExpression page(QStringLiteral("/Type\\s*/Page(?!s)"));
        for (auto it = page.globalMatch(QString::fromLatin1(pdf)); it.hasNext(); it.next())
            ++pageObjects;
        QCOMPARE(pageObjects, expected);

        // The first figure page as painted: bars in the histogram's half, the RMS line's
        // colour in the error plot's half.
        QImage image;
        QVERIFY(report::renderReportPage(r, 2, image));
        const QRect top(0, image.height() / 8, image.width(), image.height() * 3 / 8);
        const QRect bottom(0, image.height() / 2, image.width(), image.height() * 3 / 8);
        QVERIFY2(shareOfColour(image, top, qRgb(0x4c, 0x72, 0xb0)) > 0.01, "no histogram bars");
        QVERIFY2(shareOfColour(image, bottom, qRgb(0xc4, 0x3c, 0x2e)) > 0.0005, "no RMS line");
        QVERIFY2(shareOfColour(image, bottom, qRgb(0x1f, 0x5f, 0xa8)) > 0.0005, "no error trace");
        QVERIFY(!report::renderReportPage(r, expected, image));
    }
};

QTEST_MAIN(TestExperimentReport)
#include "tst_experiment_report.moc"
