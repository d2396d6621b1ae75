// accelnav-cli pivot: a recording of the pointer turned about its tip → the tip's offset
// from the sensor (docs/pipeline.md §15), added to a calibration file.

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "dsp/inertial/pivot_calibration.h"

#include <QJsonArray>
#include <QJsonObject>

#include <cstdio>
#include <ostream>
#include <string>

namespace accelnav::cli {

namespace {

QJsonArray numbers(const dsp::Vec3& v)
{
    return QJsonArray{v.x(), v.y(), v.z()};
}

QJsonObject pivotToJson(const dsp::PivotCalibrationResult& fit)
{
    QJsonObject o;
    o[QStringLiteral("tip_offset_cm")] = numbers(fit.tipOffsetCm);
    o[QStringLiteral("tip_offset_sigma_mm")] = numbers(fit.tipOffsetSigmaMm);
    o[QStringLiteral("residual_mm")] = fit.residualMm;
    o[QStringLiteral("swept_deg")] = fit.sweptDeg;
    o[QStringLiteral("sweep_axes_deg")] = numbers(fit.sweepAxesDeg);
    o[QStringLiteral("gyro_bias_dps")] = numbers(fit.gyroBiasDps);
    o[QStringLiteral("accel_bias_g")] = numbers(fit.accelBiasG);
    o[QStringLiteral("gyro_scale_error")] = numbers(fit.gyroScaleError);
    o[QStringLiteral("gyro_scale_error_sigma")] = numbers(fit.gyroScaleErrorSigma);
    o[QStringLiteral("accel_rotation_deg")] = numbers(fit.accelRotationDeg);
    o[QStringLiteral("accel_rotation_sigma_deg")] = numbers(fit.accelRotationSigmaDeg);
    o[QStringLiteral("rest_gravity_g")] = numbers(fit.restGravityG);
    o[QStringLiteral("rest_s")] = fit.restS;
    o[QStringLiteral("turning_s")] = fit.movingS;
    o[QStringLiteral("sample_rate_hz")] = fit.sampleRateHz;
    o[QStringLiteral("samples")] = static_cast<qint64>(fit.samplesUsed);
    return o;
}

void printSummary(const dsp::PivotCalibrationResult& fit, const std::string& input, std::ostream& out)
{
    char line[256];
    std::snprintf(line, sizeof line, "%s: %.1f s of rest, %.1f s turning, %.0f Hz\n", input.c_str(), fit.restS, fit.movingS,
                  fit.sampleRateHz);
    out << line;
    std::snprintf(line, sizeof line, "  swept %.1f deg at most; RMS %.1f, %.1f, %.1f deg about the principal axes\n",
                  fit.sweptDeg, fit.sweepAxesDeg.x(), fit.sweepAxesDeg.y(), fit.sweepAxesDeg.z());
    out << line;
    std::snprintf(line, sizeof line, "  tip offset cm %9.3f %9.3f %9.3f  (1 sigma %.2f %.2f %.2f mm)\n", fit.tipOffsetCm.x(),
                  fit.tipOffsetCm.y(), fit.tipOffsetCm.z(), fit.tipOffsetSigmaMm.x(), fit.tipOffsetSigmaMm.y(),
                  fit.tipOffsetSigmaMm.z());
    out << line;
    std::snprintf(line, sizeof line, "  tip distance %.2f cm, residual %.2f mm\n", fit.tipOffsetCm.norm(), fit.residualMm);
    out << line;
    std::snprintf(line, sizeof line, "  gyro bias dps %8.4f %8.4f %8.4f, accelerometer bias mg %7.2f %7.2f %7.2f\n",
                  fit.gyroBiasDps.x(), fit.gyroBiasDps.y(), fit.gyroBiasDps.z(), 1000.0 * fit.accelBiasG.x(),
                  1000.0 * fit.accelBiasG.y(), 1000.0 * fit.accelBiasG.z());
    out << line;
    std::snprintf(line, sizeof line, "  gyro scale error %% %7.3f %7.3f %7.3f, accelerometer axes turned from the gyro's deg %6.2f %6.2f %6.2f\n",
                  100.0 * fit.gyroScaleError.x(), 100.0 * fit.gyroScaleError.y(), 100.0 * fit.gyroScaleError.z(),
                  fit.accelRotationDeg.x(), fit.accelRotationDeg.y(), fit.accelRotationDeg.z());
    out << line;
    for (const dsp::Finding& f : fit.warnings)
        out << "  warning: " << f.message << '\n';
    printVerdictLines(out, fit.accepted, fit.reasons);
}

} // namespace

int runPivot(const Options& options, std::ostream& out, std::ostream& err)
{
    const std::optional<FitInputs> inputs = readFitInputs(options, err);
    if (!inputs)
        return kExitUsage;
    const dsp::Calibration& calibration = inputs->calibration;
    if (options.calibration.empty())
        err << "accelnav-cli: warning: no calibration given: the accelerometer's bias is fitted, its scale taken as 1\n";

    const dsp::PivotCalibrationResult fit = dsp::fitPivotCalibration(inputs->session.samples, calibration);
    // OUT is CAL (or the identity model) with the tip.
    const dsp::Calibration result = dsp::withPivotResult(calibration, fit);

    if (options.format == OutputFormat::Json)
        printFitJson(out, fit.accepted, result, "pivot", pivotToJson(fit), verdictToJson(fit.accepted, fit.reasons, fit.warnings));
    else
        printSummary(fit, options.input, out);

    return writeFittedCalibration(options, "pivot calibration", fit.accepted, fit.reasons, result, err);
}

} // namespace accelnav::cli
