// accelnav-cli closed-walk: a foot's walk that ends where it began → the accelerometer's
// rotation from the gyro about the foot's lateral axis (docs/pipeline.md §14.7), added to a
// calibration file.

#include "cli/cli.h"
#include "cli/commands.h"
#include "cli/pipeline_options.h"
#include "dsp/inertial/closed_walk_calibration.h"
#include "io/json_fields.h"

#include <QJsonObject>

#include <cstdio>
#include <ostream>
#include <string>

namespace accelnav::cli {

namespace {

QJsonObject closedWalkToJson(const dsp::ClosedWalkResult& fit)
{
    QJsonObject o;
    o[QStringLiteral("lateral_axis")] = io::json::toJsonArray(fit.lateralAxisBody);
    o[QStringLiteral("rotation_deg")] = fit.rotationDeg;
    o[QStringLiteral("accel_rotation_deg")] = io::json::toJsonArray(fit.accelRotationDeg);
    o[QStringLiteral("strides")] = fit.strides;
    o[QStringLiteral("walked_m")] = fit.walkedM;
    o[QStringLiteral("end_before_mm")] = io::json::toJsonArray(dsp::Vec3(fit.endBeforeM * 1000.0));
    o[QStringLiteral("end_after_mm")] = io::json::toJsonArray(dsp::Vec3(fit.endAfterM * 1000.0));
    return o;
}

void printSummary(const dsp::ClosedWalkResult& fit, const std::string& input, std::ostream& out)
{
    char line[256];
    std::snprintf(line, sizeof line, "%s: %d strides, %.1f m walked\n", input.c_str(), fit.strides, fit.walkedM);
    out << line;
    const auto endLine = [&line, &out](const char* what, const dsp::Vec3& endM) {
        std::snprintf(line, sizeof line, "  end from the start %s: %.1f mm horizontally, %.1f mm in height\n", what,
                      1000.0 * std::hypot(endM.x(), endM.y()), 1000.0 * endM.z());
        out << line;
    };
    endLine("as given", fit.endBeforeM);
    if (fit.accepted) {
        std::snprintf(line, sizeof line, "  accelerometer turned by %.3f deg about the lateral axis (%.3f %.3f %.3f)\n",
                      fit.rotationDeg, fit.lateralAxisBody.x(), fit.lateralAxisBody.y(), fit.lateralAxisBody.z());
        out << line;
        endLine("turned", fit.endAfterM);
        std::snprintf(line, sizeof line, "  accel_rotation_deg %.3f %.3f %.3f\n", fit.accelRotationDeg.x(),
                      fit.accelRotationDeg.y(), fit.accelRotationDeg.z());
        out << line;
    }
    printVerdictLines(out, fit.accepted, fit.reasons);
}

} // namespace

int runClosedWalk(const Options& options, std::ostream& out, std::ostream& err)
{
    const std::optional<FitInputs> inputs = readFitInputs(options, err);
    if (!inputs)
        return kExitUsage;
    const dsp::ClosedWalkResult fit =
        dsp::fitClosedWalk(inputs->session.samples, inputs->calibration, inputs->session.hasButtonColumn);
    const dsp::Calibration result = dsp::withClosedWalkResult(inputs->calibration, fit);
    if (options.format == OutputFormat::Json)
        printFitJson(out, fit.accepted, result, "closed_walk", closedWalkToJson(fit), verdictToJson(fit.accepted, fit.reasons, {}));
    else
        printSummary(fit, options.input, out);
    return writeFittedCalibration(options, "closed-walk calibration", fit.accepted, fit.reasons, result, err);
}

} // namespace accelnav::cli
