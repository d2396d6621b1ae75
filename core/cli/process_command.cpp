// accelnav-cli process: every stroke of a recorded session through the pipeline.

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "dsp/position_tracker.h"
#include "dsp/stroke_pipeline.h"
#include "io/result_file.h"
#include "io/session_reader.h"
#include "report/imu_session_run.h"
#include "report/session_inputs.h"

#include <cstdio>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace accelnav::cli {

namespace {

void printTable(const std::vector<dsp::StrokeResult>& strokes, const std::string& preset, std::ostream& out)
{
    out << "preset " << preset << ", " << strokes.size() << " stroke" << (strokes.size() == 1 ? "" : "s") << '\n';
    char line[256];
    std::snprintf(line, sizeof line, "%5s %10s %8s %12s %10s %10s  %s\n", "#", "start s", "dur s", "distance cm",
                  "± cm", "tilt deg", "warnings");
    out << line;
    for (const dsp::StrokeResult& r : strokes) {
        const std::string warnings = dsp::joinedCodes(r.warnings, ",");
        std::snprintf(line, sizeof line, "%5d %10.3f %8.3f %12.3f %10.3f %10.2f  %s\n", r.index, r.startS,
                      r.durationS(), r.distanceCm(), r.uncertaintyCm, r.tiltChangeDeg, warnings.c_str());
        out << line;
    }
}

/// Drops the per-sample path unless --trajectory asked for it: memory follows the
/// number of strokes, not the length of the session.
void dropTrajectoryUnlessAsked(const Options& options, dsp::StrokeResult& r)
{
    if (options.trajectory)
        return;
    // Assigning {} would keep the capacity; swapping with empties frees it.
    std::vector<double>().swap(r.trajectoryTS);
    std::vector<dsp::Vec3>().swap(r.positionNavM);
}

/// Writes the strokes as JSON or CSV to -o or stdout; the exit code.
int writeResults(const Options& options, const std::string& preset, double sampleRateHz,
                 const std::vector<dsp::StrokeResult>& strokes, const std::vector<dsp::ChainedStroke>& chained,
                 const std::vector<std::string>& runWarnings, std::ostream& out, std::ostream& err)
{
    io::ResultOptions resultOptions;
    resultOptions.preset = preset;
    resultOptions.sampleRateHz = sampleRateHz;
    resultOptions.trajectory = options.trajectory;
    const io::ResultFormat format = options.format == OutputFormat::Csv ? io::ResultFormat::Csv : io::ResultFormat::Json;
    out.flush();
    io::ResultWriter writer(format, resultOptions);
    std::optional<io::FileError> failure = writer.open(options.output.empty() ? "-" : options.output);
    for (std::size_t i = 0; !failure && i < strokes.size(); ++i)
        failure = writer.writeStroke(strokes[i], &chained[i]);
    if (!failure)
        failure = writer.finish(runWarnings);
    if (failure) {
        err << "accelnav-cli: " << failure->toString() << '\n';
        return kExitFailed;
    }
    return kExitOk;
}

/// A button column that is never pressed cuts no stroke: say so, or the run reads as a session
/// without motion.
void warnIfNeverPressed(const io::SessionReader& reader, bool pressed, std::vector<std::string>& runWarnings)
{
    if (auto w = report::neverPressedWarning(reader.hasButtonColumn(), pressed))
        runWarnings.push_back(std::move(*w));
}

/// The reader's warnings: on stderr as they are, and among the run's.
void takeReaderWarnings(const io::SessionReader& reader, std::vector<std::string>& runWarnings, std::ostream& err)
{
    for (const io::FileWarning& w : reader.warnings()) {
        err << "accelnav-cli: warning: " << w.toString() << '\n';
        runWarnings.push_back(w.toString());
    }
}

/// The text table to stdout, when no -o and no --json/--csv asked for a file format.
bool printedAsText(const Options& options, const std::vector<dsp::StrokeResult>& strokes, const std::string& preset,
                   const std::vector<std::string>& runWarnings, std::ostream& out)
{
    if (options.format != OutputFormat::Text || !options.output.empty())
        return false;
    printTable(strokes, preset, out);
    for (const std::string& w : runWarnings)
        out << "warning: " << w << '\n';
    return true;
}

/// docs/formats.md §5: a press too short to measure is never lost without a trace.
std::optional<std::string> pressTooShortWarning(const dsp::StrokePipeline& pipeline,
                                                const dsp::PipelineSettings& settings)
{
    const std::size_t shortPresses = pipeline.diagnostics().pressesTooShort;
    if (shortPresses == 0)
        return std::nullopt;
    std::string times;
    for (const double t : pipeline.diagnostics().pressTooShortS)
        times += (times.empty() ? "" : ", ") + dsp::fixedText(t, 3) + " s";
    return std::string(dsp::toString(dsp::FindingCode::PressTooShort)) + ": " + std::to_string(shortPresses)
        + " button press" + (shortPresses == 1 ? "" : "es") + " shorter than "
        + dsp::fixedText(dsp::segmenterSettingsFor(settings).minStrokeS, 2) + " s gave no stroke (at " + times + ")";
}

/// Preset imu over the whole session: the strokes and their places in the reference's frame.
int runImuProcess(const Options& options, io::SessionReader& reader, const dsp::Calibration& calibration,
                  std::vector<std::string> runWarnings, std::ostream& out, std::ostream& err)
{
    report::ImuSessionRun run(report::imuSettingsFor(reader.metadata(), options.trajectory), calibration,
                              reader.hasButtonColumn());
    const std::vector<double> none;
    dsp::Sample sample;
    bool pressed = false;
    while (reader.next(sample)) {
        pressed = pressed || sample.button;
        run.push(sample, options.referenceAtStart ? none : reader.referenceTimesS());
    }
    if (reader.error()) {
        err << "accelnav-cli: " << reader.error()->toString() << '\n';
        return kExitUsage;
    }
    run.finish();
    takeReaderWarnings(reader, runWarnings, err);
    for (std::string& w : run.warnings())
        runWarnings.push_back(std::move(w));
    warnIfNeverPressed(reader, pressed, runWarnings);
    std::vector<dsp::StrokeResult>& strokes = run.strokes();
    if (printedAsText(options, strokes, dsp::toString(dsp::Preset::Imu), runWarnings, out))
        return kExitOk;
    for (dsp::StrokeResult& r : strokes)
        dropTrajectoryUnlessAsked(options, r);
    return writeResults(options, dsp::toString(dsp::Preset::Imu), reader.sampleRateHz(), strokes, run.chained(),
                        runWarnings, out, err);
}

/// An accelerometer-only preset over the whole session, one stroke at a time.
int runAccelerometerProcess(const Options& options, io::SessionReader& reader, const dsp::Calibration& calibration,
                            std::vector<std::string> runWarnings, std::ostream& out, std::ostream& err)
{
    const double rangeG = reader.metadata().rangeG.value_or(0.0);
    const dsp::PipelineSettings settings = options.pipeline.settingsFor(reader.sampleRateHz(), rangeG);
    dsp::StrokePipeline pipeline(settings, calibration);

    // Only the per-stroke results are kept, so memory follows the number of strokes,
    // not the length of the session.
    std::vector<dsp::StrokeResult> strokes;
    auto keep = [&](dsp::StrokeResult&& r) {
        dropTrajectoryUnlessAsked(options, r);
        strokes.push_back(std::move(r));
    };
    dsp::Sample sample;
    bool pressed = false;
    while (reader.next(sample)) {
        pressed = pressed || sample.button;
        if (auto r = pipeline.push(sample))
            keep(std::move(*r));
    }
    if (reader.error()) {
        err << "accelnav-cli: " << reader.error()->toString() << '\n';
        return kExitUsage;
    }
    if (auto r = pipeline.finish())
        keep(std::move(*r));

    takeReaderWarnings(reader, runWarnings, err);
    if (pipeline.diagnostics().timeGaps > 0)
        runWarnings.push_back(std::to_string(pipeline.diagnostics().timeGaps) + " gaps in the time stamps");
    if (settings.segmentation != dsp::SegmentationMode::Auto)   // auto finds motion without the button
        warnIfNeverPressed(reader, pressed, runWarnings);
    if (auto w = pressTooShortWarning(pipeline, settings))
        runWarnings.push_back(std::move(*w));

    if (printedAsText(options, strokes, dsp::toString(options.pipeline.preset), runWarnings, out))
        return kExitOk;
    // docs/pipeline.md §11: the session's own "# reference:" lines, unless told to chain from the start.
    const std::vector<dsp::ChainedStroke> chained =
        dsp::chainStrokes(strokes, options.referenceAtStart ? std::vector<double>{} : reader.referenceTimesS());
    return writeResults(options, dsp::toString(options.pipeline.preset), settings.sampleRateHz, strokes, chained,
                        runWarnings, out, err);
}

} // namespace

int runProcess(const Options& options, std::ostream& out, std::ostream& err)
{
    io::SessionReader reader;
    if (!reader.open(options.input)) {
        err << "accelnav-cli: " << (reader.error() ? reader.error()->toString() : options.input + ": cannot open")
            << '\n';
        return kExitUsage;
    }
    dsp::Calibration calibration;
    std::string error;
    if (!loadCalibration(options, calibration, error)) {
        err << "accelnav-cli: " << error << '\n';
        return kExitUsage;
    }
    std::vector<std::string> runWarnings;
    if (options.calibration.empty())
        runWarnings.emplace_back("no calibration given: raw readings are taken as calibrated");
    // docs/pipeline.md §14: a session with a gyro gets the imu preset unless another is asked for.
    const bool imu = options.presetGiven ? options.pipeline.preset == dsp::Preset::Imu : reader.hasGyroColumns();
    if (imu && !reader.hasGyroColumns()) {
        err << "accelnav-cli: " << options.input
            << ": preset imu needs a gyroscope (columns gx_dps, gy_dps, gz_dps); use --preset improved\n";
        return kExitUsage;
    }
    if (imu)
        return runImuProcess(options, reader, calibration, runWarnings, out, err);
    return runAccelerometerProcess(options, reader, calibration, runWarnings, out, err);
}

} // namespace accelnav::cli
