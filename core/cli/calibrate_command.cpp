// accelnav-cli calibrate: still poses of a raw recording → a judged calibration.

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "dsp/calibration_fit.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <string>

namespace accelnav::cli {

namespace {

void printSummary(const dsp::CalibrationFitResult& fit, const std::string& input, double rawPerG, std::ostream& out)
{
    const dsp::Calibration& c = fit.calibration;
    const char* unit = rawPerG == 1.0 ? "g" : "raw";
    char line[256];
    out << input << ": " << fit.detectedPoses.size() << " still poses found (rest noise "
        << fit.detection.restNoiseRaw / rawPerG * 1000.0 << " mg)\n";
    char x[16];
    char y[16];
    char z[16];
    std::snprintf(x, sizeof x, "x %s", unit);
    std::snprintf(y, sizeof y, "y %s", unit);
    std::snprintf(z, sizeof z, "z %s", unit);
    std::snprintf(line, sizeof line, "  %-8s %11s %11s %11s %8s %7s %10s\n", "pose", x, y, z, "std mg", "hold s",
                  "resid mg");
    out << line;
    for (const dsp::CalibrationPose& p : c.poses) {
        std::snprintf(line, sizeof line, "  %-8s %11.5f %11.5f %11.5f %8.2f %7.2f %10.2f\n", p.label.c_str(),
                      p.meanRawG.x(), p.meanRawG.y(), p.meanRawG.z(), p.stdMg, p.durationS, p.residualMg);
        out << line;
    }
    out << "model " << dsp::toString(c.model) << '\n';
    std::snprintf(line, sizeof line, "  bias %-4s %10.6f %10.6f %10.6f\n", unit, c.biasG.x(), c.biasG.y(), c.biasG.z());
    out << line;
    if (c.model == dsp::CalibrationModel::SixPosition) {
        std::snprintf(line, sizeof line, "  scale    %10.6f %10.6f %10.6f\n", c.scale.x(), c.scale.y(), c.scale.z());
        out << line;
        std::snprintf(line, sizeof line, "  misalignment deg %7.3f %7.3f %7.3f\n", c.misalignmentDeg.x(),
                      c.misalignmentDeg.y(), c.misalignmentDeg.z());
        out << line;
    } else {
        for (int r = 0; r < 3; ++r) {
            std::snprintf(line, sizeof line, "  %s %10.6f %10.6f %10.6f\n", r == 0 ? "matrix" : "      ", c.matrix(r, 0),
                          c.matrix(r, 1), c.matrix(r, 2));
            out << line;
        }
    }
    std::snprintf(line, sizeof line, "  RMS residual %.2f mg\n", c.residualMg);
    out << line;
    if (c.gyroBiasDps) {
        const dsp::Vec3& b = *c.gyroBiasDps;
        const dsp::Vec3& e = fit.fit.gyroBiasStandardErrorDps;
        std::snprintf(line, sizeof line, "  gyro bias dps %9.4f %9.4f %9.4f (± %.4f %.4f %.4f, %zu samples)\n", b.x(), b.y(),
                      b.z(), e.x(), e.y(), e.z(), fit.fit.gyroSamples);
        out << line;
    }
    if (c.gyroScaleError && c.gyroScaleErrorSigma && c.accelRotationDeg && c.accelRotationSigmaDeg) {
        const dsp::Vec3 s = 100.0 * *c.gyroScaleError;
        const dsp::Vec3 se = 100.0 * *c.gyroScaleErrorSigma;
        const dsp::Vec3& r = *c.accelRotationDeg;
        const dsp::Vec3& re = *c.accelRotationSigmaDeg;
        std::snprintf(line, sizeof line, "  gyro scale error %% %7.3f %7.3f %7.3f (± %.3f %.3f %.3f)\n", s.x(), s.y(), s.z(),
                      se.x(), se.y(), se.z());
        out << line;
        std::snprintf(line, sizeof line,
                      "  accelerometer axes turned from the gyro's deg %6.3f %6.3f %6.3f (± %.3f %.3f %.3f)\n", r.x(),
                      r.y(), r.z(), re.x(), re.y(), re.z());
        out << line;
        std::snprintf(line, sizeof line,
                      "  from %zu turns between the poses (%zu left out): gravity matched to %.3f deg RMS (%.3f before)\n",
                      fit.fit.gyroAlignmentTurns, fit.fit.gyroAlignmentTurnsLeftOut, fit.fit.gyroAlignmentResidualDeg,
                      fit.fit.gyroAlignmentResidualBeforeDeg);
        out << line;
    }
    for (const dsp::Finding& f : fit.verdict.warnings)
        out << "  warning: " << f.message << '\n';
    if (fit.verdict.accepted) {
        out << "verdict: accepted\n";
    } else {
        out << "verdict: refused\n";
        for (const dsp::Finding& f : fit.verdict.reasons)
            out << "  reason: " << f.message << '\n';
    }
}

double medianMagnitude(const std::vector<dsp::Sample>& samples)
{
    std::vector<double> norms;
    norms.reserve(samples.size());
    for (const dsp::Sample& s : samples)
        norms.push_back(s.accelG.norm());
    if (norms.empty())
        return 1.0;
    const auto mid = norms.begin() + static_cast<std::ptrdiff_t>(norms.size() / 2);
    std::nth_element(norms.begin(), mid, norms.end());
    return *mid;
}

} // namespace

int runCalibrate(const Options& options, std::ostream& out, std::ostream& err)
{
    // Raw data only: no --calibration option exists here, so an active calibration can
    // never be applied to the data being calibrated.
    const std::optional<io::SessionData> read = readInputSession(options, err);
    if (!read)
        return kExitUsage;
    const io::SessionData& session = *read;

    dsp::CalibrationFitSettings settings;
    settings.model = options.model;
    settings.gravityG = options.gravityG;
    settings.detector.sampleRateHz = session.sampleRateHz;
    settings.gyroRangeDps = session.metadata.gyroRangeDps.value_or(0.0);
    // A recording exported in raw counts (a foreign IMU, a logger that skipped the
    // scaling) still calibrates: the plausibility band is then taken around its own
    // gravity magnitude, and bias and scale come out in counts.
    const double magnitude = medianMagnitude(session.samples);
    if (magnitude > 2.0 * options.gravityG || magnitude < 0.5 * options.gravityG) {
        settings.rawPerG = magnitude / options.gravityG;
        err << "accelnav-cli: note: " << options.input << ": readings are about " << settings.rawPerG
            << " units per g, not g; bias and scale are given in those units\n";
    }
    dsp::CalibrationFitResult fit = dsp::fitCalibrationFromRecording(session.samples, settings);
    dsp::Calibration& c = fit.calibration;
    c.created = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    c.device = session.metadata.device;
    c.rangeG = session.metadata.rangeG.value_or(2.0);
    if (const std::string* mode = session.metadata.find("resolution_mode"))
        c.resolutionMode = *mode;
    if (const std::string* sensor = session.metadata.find("sensor"))
        c.sensorIndex = std::atoi(sensor->c_str());

    if (options.format == OutputFormat::Json) {
        QJsonObject doc;
        QByteArray calibrationJson;
        if (!io::calibrationToJson(c, calibrationJson))
            doc[QStringLiteral("calibration")] = QJsonDocument::fromJson(calibrationJson).object();
        doc[QStringLiteral("verdict")] = verdictToJson(fit.verdict.accepted, fit.verdict.reasons, fit.verdict.warnings);
        doc[QStringLiteral("poses_found")] = static_cast<int>(fit.detectedPoses.size());
        if (c.gyroBiasDps) {
            const dsp::Vec3& e = fit.fit.gyroBiasStandardErrorDps;
            doc[QStringLiteral("gyro_bias_standard_error_dps")] = QJsonArray{e.x(), e.y(), e.z()};
            doc[QStringLiteral("gyro_samples")] = static_cast<qint64>(fit.fit.gyroSamples);
        }
        if (c.gyroScaleError) {
            doc[QStringLiteral("gyro_alignment_turns")] = static_cast<qint64>(fit.fit.gyroAlignmentTurns);
            doc[QStringLiteral("gyro_alignment_turns_left_out")] = static_cast<qint64>(fit.fit.gyroAlignmentTurnsLeftOut);
            doc[QStringLiteral("gyro_alignment_residual_deg")] = fit.fit.gyroAlignmentResidualDeg;
            doc[QStringLiteral("gyro_alignment_residual_before_deg")] = fit.fit.gyroAlignmentResidualBeforeDeg;
        }
        out << QJsonDocument(doc).toJson(QJsonDocument::Indented).toStdString();
    } else {
        printSummary(fit, options.input, settings.rawPerG, out);
    }

    return writeFittedCalibration(options, "calibration", fit.verdict.accepted, fit.verdict.reasons, c, err);
}

} // namespace accelnav::cli
