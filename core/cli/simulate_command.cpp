// accelnav-cli simulate: a session of the seed's experiment with its ground truth, and
// a calibration recording of the same simulated device with the fitted calibration; for a
// 6-axis family (imu-…, docs/simulator.md §5) the session, calibration and pivot recordings
// have the gyro columns.

#include "cli/cli.h"
#include "cli/commands.h"
#include "dsp/calibration_fit.h"
#include "dsp/simulator.h"
#include "dsp/simulator_imu.h"
#include "dsp/simulator_scenarios.h"
#include "io/calibration_file.h"
#include "io/ground_truth_file.h"
#include "io/session_writer.h"

#include <QDir>
#include <QString>

#include <cstdio>

#include <ostream>
#include <string>
#include <vector>

namespace accelnav::cli {

namespace {

/// A simulated device's calibration recording is the simulator's own: its refusal is a failure.
int refusedCalibration(const dsp::CalibrationVerdict& verdict, std::ostream& err)
{
    err << "accelnav-cli: the simulated calibration recording was refused:";
    for (const dsp::Finding& f : verdict.reasons)
        err << ' ' << f.message << ';';
    err << '\n';
    return kExitFailed;
}

io::SessionMetadata simulatedMetadata(const dsp::SimulatorSettings& settings, const std::string& scenario)
{
    io::SessionMetadata m;
    m.formatVersion = 1;
    m.sampleRateHz = settings.sampleRateHz;
    char device[96];
    std::snprintf(device, sizeof device, "accelnav simulated pointer (%.0f counts/g)", settings.countsPerG);
    m.device = device;
    m.rangeG = settings.rangeG;
    m.set("simulator_seed", std::to_string(settings.seed));
    if (!scenario.empty())
        m.set("simulator_scenario", scenario);
    return m;
}

std::optional<io::FileError> writeSamples(const std::string& path, const io::SessionMetadata& metadata,
                                          const std::vector<dsp::Sample>& samples, bool gyroColumns = false)
{
    io::SessionWriter::Settings columns;
    columns.gyroColumns = gyroColumns ? io::SessionWriter::GyroColumns::Present : io::SessionWriter::GyroColumns::Absent;
    io::SessionWriter writer(columns);
    if (auto e = writer.open(path, metadata))
        return e;
    for (const dsp::Sample& s : samples)
        if (auto e = writer.write(s))
            return e;
    return writer.close();
}

io::SessionMetadata imuMetadata(const dsp::ImuPointerSettings& settings, const std::string& scenario)
{
    io::SessionMetadata m;
    m.formatVersion = 1;
    m.sampleRateHz = settings.base.sampleRateHz;
    char device[128];
    std::snprintf(device, sizeof device, "accelnav simulated 6-axis pointer (%.0f counts/g, %.4g counts/(deg/s))",
                  settings.base.countsPerG, settings.gyro.countsPerDps);
    m.device = device;
    m.rangeG = settings.base.rangeG;
    if (settings.gyro.rangeDps > 0.0)
        m.gyroRangeDps = settings.gyro.rangeDps;
    m.set("simulator_seed", std::to_string(settings.base.seed));
    m.set("simulator_scenario", scenario);
    return m;
}

/// A 6-axis family: session, ground truth, 6-axis calibration and pivot recordings of the
/// same device, and the calibration fitted from the calibration recording.
int runSimulateImu(const Options& options, const std::string& dir, std::ostream& out, std::ostream& err)
{
    dsp::ImuPointerSettings settings = *dsp::imuScenarioSettings(options.scenario, options.seed, options.strokes);
    if (options.rateGiven)
        settings.base.sampleRateHz = options.rateHz;
    if (options.noiseMg)
        settings.base.noiseMg = *options.noiseMg;
    dsp::ImuPointerSimulator simulator(settings);

    const io::SessionMetadata metadata = imuMetadata(settings, options.scenario);
    io::SessionWriter::Settings columns;
    columns.gyroColumns = io::SessionWriter::GyroColumns::Present;
    std::optional<io::FileError> failure =
        io::writeSessionAndTruth(simulator, dir + "session.csv", dir + "ground_truth.json", metadata, columns);

    const dsp::CalibrationRecording calRecording = dsp::simulateImuCalibrationSession(
        simulator.device(), simulator.gyro(), settings.gyro, dsp::imuCalibrationRecordingSettings(settings, dsp::CalibrationModel::Full));
    if (!failure)
        failure = writeSamples(dir + "calibration_session.csv", metadata, calRecording.samples, true);
    const std::vector<dsp::Sample> pivot = dsp::simulatePivotRecording(simulator.device(), simulator.gyro(), settings.gyro,
                                                                       simulator.tipOffsetCm(),
                                                                       dsp::imuPivotRecordingSettings(settings));
    if (!failure)
        failure = writeSamples(dir + "pivot_session.csv", metadata, pivot, true);
    if (failure) {
        err << "accelnav-cli: " << failure->toString() << '\n';
        return kExitFailed;
    }

    dsp::CalibrationFitSettings fit;
    fit.model = dsp::CalibrationModel::Full;
    dsp::CalibrationFitResult calibration = dsp::fitCalibrationFromRecording(calRecording.samples, fit);
    if (!calibration.verdict.accepted)
        return refusedCalibration(calibration.verdict, err);
    calibration.calibration.device = metadata.device;
    calibration.calibration.rangeG = settings.base.rangeG;
    calibration.calibration.resolutionMode = "16-bit";
    calibration.calibration.gyroBiasDps = dsp::meanGyroOverStillPoses(calRecording);
    if (auto e = io::writeCalibration(dir + "calibration.json", calibration.calibration)) {
        err << "accelnav-cli: " << e->toString() << '\n';
        return kExitFailed;
    }

    out << "simulated " << simulator.strokes().size() << " strokes of the " << options.scenario << " scenario (6-axis, tip "
        << simulator.tipOffsetCm().norm() << " cm from the sensor) at " << settings.base.sampleRateHz << " Hz (seed "
        << settings.base.seed << ") into " << options.output << ":\n"
        << "  session.csv              the raw session, with the gyro columns\n"
        << "  ground_truth.json        the true strokes, tip positions, headings and device errors\n"
        << "  calibration_session.csv  a 6-axis calibration recording of the same device (" << calRecording.poses.size()
        << " poses)\n"
        << "  pivot_session.csv        a pivot recording of the same device (tip in a divot)\n"
        << "  calibration.json         the full calibration fitted from it (residual "
        << calibration.calibration.residualMg << " mg)\n";
    return kExitOk;
}

} // namespace

int runSimulate(const Options& options, std::ostream& out, std::ostream& err)
{
    if (!QDir().mkpath(QString::fromStdString(options.output))) {
        err << "accelnav-cli: " << options.output << ": cannot create the directory\n";
        return kExitUsage;
    }
    const std::string dir = options.output + "/";
    if (dsp::findImuScenario(options.scenario))
        return runSimulateImu(options, dir, out, err);

    dsp::SimulatorSettings settings;
    if (!options.scenario.empty())
        settings = dsp::scenarioSettings(options.scenario, options.seed, options.strokes).value_or(settings);
    else
        settings.lengthCm = options.lengthCm;
    settings.seed = options.seed;
    settings.strokes = options.strokes;
    settings.sampleRateHz = options.rateHz;
    if (options.noiseMg)
        settings.noiseMg = *options.noiseMg;
    dsp::PointerSimulator simulator(settings);

    const io::SessionMetadata metadata = simulatedMetadata(settings, options.scenario);
    std::optional<io::FileError> failure =
        io::writeSessionAndTruth(simulator, dir + "session.csv", dir + "ground_truth.json", metadata);

    dsp::CalibrationRecordingSettings calSettings;
    calSettings.seed = settings.seed + 1;
    calSettings.sampleRateHz = settings.sampleRateHz;
    calSettings.noiseMg = settings.noiseMg;
    calSettings.countsPerG = settings.countsPerG;
    calSettings.rangeG = settings.rangeG;
    calSettings.poseDirections = dsp::fullCalibrationPoseDirections();
    const std::vector<dsp::Sample> calRecording = dsp::simulateCalibrationRecording(simulator.device(), calSettings);
    if (!failure)
        failure = writeSamples(dir + "calibration_session.csv", metadata, calRecording);
    if (failure) {
        err << "accelnav-cli: " << failure->toString() << '\n';
        return kExitFailed;
    }

    dsp::CalibrationFitSettings fit;
    fit.model = dsp::CalibrationModel::Full;
    dsp::CalibrationFitResult calibration = dsp::fitCalibrationFromRecording(calRecording, fit);
    calibration.calibration.device = metadata.device;
    calibration.calibration.rangeG = settings.rangeG;
    calibration.calibration.resolutionMode = settings.countsPerG > 64.0 ? "16-bit" : "8-bit";
    if (!calibration.verdict.accepted)
        return refusedCalibration(calibration.verdict, err);
    if (auto e = io::writeCalibration(dir + "calibration.json", calibration.calibration)) {
        err << "accelnav-cli: " << e->toString() << '\n';
        return kExitFailed;
    }

    out << "simulated " << simulator.strokes().size() << " strokes";
    if (options.scenario.empty())
        out << " of " << settings.lengthCm << " cm";
    else
        out << " of the " << options.scenario << " scenario";
    out << " at " << settings.sampleRateHz << " Hz (seed " << settings.seed << ") into " << options.output << ":\n"
        << "  session.csv              the raw session\n"
        << "  ground_truth.json        the true strokes and device errors\n"
        << "  calibration_session.csv  a calibration recording of the same device ("
        << calSettings.poseDirections.size() << " poses)\n"
        << "  calibration.json         the full calibration fitted from it (residual "
        << calibration.calibration.residualMg << " mg)\n";
    return kExitOk;
}

} // namespace accelnav::cli
