// accelnav-cli report: the seed's chapter 4 experiment over recorded sessions, every
// session through every configuration, as JSON, CSV tables and a PDF.

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "report/experiment_runner.h"
#include "report/report_files.h"
#include "report/report_pdf.h"
#include "report/session_inputs.h"

#include <cstdio>
#include <iostream>
#include <ostream>
#include <string>
#include <unistd.h>

namespace accelnav::cli {

namespace {

constexpr int kProgressBarWidth = 40;

/// Draws "[#####     ] 12/200 sessions" over itself on a terminal; silent otherwise, so
/// logs and tests see only the results.
report::ProgressCallback terminalProgress(std::ostream& err)
{
    if (&err != &std::cerr || !isatty(STDERR_FILENO))
        return {};
    return [&err](std::size_t done, std::size_t total) {
        const std::size_t filled = total == 0 ? kProgressBarWidth : done * kProgressBarWidth / total;
        err << "\r[" << std::string(filled, '#') << std::string(kProgressBarWidth - filled, ' ') << "] " << done << '/'
            << total << " sessions" << (done == total ? "\n" : "") << std::flush;
    };
}

report::TruthSettings truthFrom(const Options& options)
{
    report::TruthSettings truth;
    if (options.expectedLengthCm) {
        truth.kind = report::TruthKind::ExpectedLength;
        truth.expectedLengthCm = *options.expectedLengthCm;
    } else {
        truth.kind = report::TruthKind::GroundTruthFiles;
        truth.groundTruthDirectory = options.groundTruth;
        truth.match = options.match;
    }
    return truth;
}

/// The Table 4.3 comparison for a terminal.
void printSummary(const report::ExperimentReport& r, std::ostream& out)
{
    char line[320];
    // "≤1σ" takes 6 bytes for 3 columns, hence the wider fields in the heading.
    std::snprintf(line, sizeof line, "%-36s %6s %8s %8s %8s %8s %8s %9s %7s %10s %10s\n", "configuration", "n", "RMS cm",
                  "mean cm", "median", "min cm", "max cm", "signed cm", "<1 cm", "≤1σ", "≤2σ");
    out << line;
    for (const report::ConfigurationReport& c : r.configurations) {
        const dsp::AccuracySummary& s = c.statistics;
        auto share = [](bool known, double v) {
            return known ? std::to_string(std::lround(100.0 * v)) + "%" : std::string("-");
        };
        std::snprintf(line, sizeof line, "%-36s %6zu %8.3f %8.3f %8.3f %8.3f %8.3f %9.3f %7s %7s %7s\n",
                      c.name.c_str(), s.strokes, s.rmsErrorCm, s.meanErrorCm, s.medianErrorCm, s.minErrorCm,
                      s.maxErrorCm, s.meanSignedErrorCm, share(true, s.shareUnder1Cm).c_str(),
                      share(s.withUncertainty > 0, s.coveredAt1Sigma).c_str(),
                      share(s.withUncertainty > 0, s.coveredByUncertainty).c_str());
        out << line;
    }
    if (const int best = r.bestConfiguration(); best >= 0)
        out << "best: " << r.configurations[static_cast<std::size_t>(best)].name << '\n';
    out << r.sessions.size() << " sessions, " << r.skipped.size() << " skipped, " << r.unmatched.size()
        << " unmatched strokes or sessions\n";
}

/// Writes the files asked for; false after printing the reason of the first that failed.
bool writeOutputs(const Options& options, const report::ExperimentReport& r, std::ostream& out, std::ostream& err)
{
    if (options.format == OutputFormat::Json)
        out << report::reportToJson(r) << std::flush;
    else
        printSummary(r, out);
    if (!options.csvDirectory.empty()) {
        if (const auto failure = report::writeReportCsv(r, options.csvDirectory)) {
            err << "accelnav-cli: " << failure->toString() << '\n';
            return false;
        }
    }
    if (!options.output.empty()) {
        if (const auto failure = report::writeReportPdf(r, options.output)) {
            err << "accelnav-cli: " << failure->toString() << '\n';
            return false;
        }
    }
    return true;
}

} // namespace

int runReport(const Options& options, std::ostream& out, std::ostream& err)
{
    report::ExperimentSettings settings;
    std::string error;
    if (!loadCalibration(options, settings.calibration, error)) {
        err << "accelnav-cli: " << error << '\n';
        return kExitUsage;
    }
    settings.configurations = options.configs.empty() ? report::defaultConfigurationsFor(options.inputs)
                                                      : report::configurationsOf(options.configs);
    settings.sessions = options.inputs;
    settings.calibrationPath = options.calibration;
    settings.truth = truthFrom(options);
    settings.jobs = options.jobs;
    if (options.calibration.empty())
        err << "accelnav-cli: warning: no calibration given: raw readings are taken as calibrated\n";

    const report::ExperimentReport r = report::runExperiment(settings, terminalProgress(err));
    bool sessionSkipped = false;
    for (const report::Skipped& s : r.skipped) {
        err << "accelnav-cli: " << s.reason << (s.wholeSession() ? " (session skipped)\n" : "\n");
        sessionSkipped = sessionSkipped || s.wholeSession();
    }
    if (!writeOutputs(options, r, out, err))
        return kExitFailed;
    // A configuration that cannot run a session (imu without a gyro) is said, not a failure.
    return sessionSkipped ? kExitFailed : kExitOk;
}

} // namespace accelnav::cli
