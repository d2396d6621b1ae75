#include "cli/pipeline_options.h"

#include "cli/cli.h"
#include "io/calibration_file.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace accelnav::cli {

namespace {

QJsonArray findingsToJson(const std::vector<dsp::Finding>& findings)
{
    QJsonArray a;
    for (const dsp::Finding& f : findings) {
        QJsonObject o;
        o[QStringLiteral("issue")] = QString::fromLatin1(dsp::toString(f.code));
        o[QStringLiteral("message")] = QString::fromStdString(f.message);
        if (!f.subject.empty())
            o[QStringLiteral("pose")] = QString::fromStdString(f.subject);
        a.append(o);
    }
    return a;
}

} // namespace

bool loadCalibration(const Options& options, dsp::Calibration& out, std::string& error)
{
    out = dsp::Calibration{};
    if (options.calibration.empty())
        return true;
    if (const auto failure = io::readCalibration(options.calibration, out)) {
        error = failure->toString();
        return false;
    }
    return true;
}

std::optional<io::SessionData> readInputSession(const Options& options, std::ostream& err)
{
    io::SessionData session = io::readSession(options.input);
    if (session.error) {
        err << "accelnav-cli: " << session.error->toString() << '\n';
        return std::nullopt;
    }
    for (const io::FileWarning& w : session.warnings)
        err << "accelnav-cli: warning: " << w.toString() << '\n';
    return session;
}

std::optional<FitInputs> readFitInputs(const Options& options, std::ostream& err)
{
    std::optional<io::SessionData> session = readInputSession(options, err);
    if (!session)
        return std::nullopt;
    FitInputs inputs{std::move(*session), {}};
    std::string error;
    if (!loadCalibration(options, inputs.calibration, error)) {
        err << "accelnav-cli: " << error << '\n';
        return std::nullopt;
    }
    return inputs;
}

void printFitJson(std::ostream& out, bool accepted, const dsp::Calibration& result, const char* key, const QJsonObject& fit,
                  const QJsonObject& verdict)
{
    QJsonObject doc;
    QByteArray calibrationJson;
    if (accepted && !io::calibrationToJson(result, calibrationJson))
        doc[QStringLiteral("calibration")] = QJsonDocument::fromJson(calibrationJson).object();
    doc[QLatin1String(key)] = fit;
    doc[QStringLiteral("verdict")] = verdict;
    out << QJsonDocument(doc).toJson(QJsonDocument::Indented).toStdString();
}

void printVerdictLines(std::ostream& out, bool accepted, const std::vector<dsp::Finding>& reasons)
{
    if (accepted) {
        out << "verdict: accepted\n";
        return;
    }
    out << "verdict: refused\n";
    for (const dsp::Finding& f : reasons)
        out << "  reason: " << f.message << '\n';
}

QJsonObject verdictToJson(bool accepted, const std::vector<dsp::Finding>& reasons,
                          const std::vector<dsp::Finding>& warnings)
{
    QJsonObject verdict;
    verdict[QStringLiteral("accepted")] = accepted;
    verdict[QStringLiteral("reasons")] = findingsToJson(reasons);
    verdict[QStringLiteral("warnings")] = findingsToJson(warnings);
    return verdict;
}

int writeFittedCalibration(const Options& options, const char* what, bool accepted,
                           const std::vector<dsp::Finding>& reasons, const dsp::Calibration& calibration,
                           std::ostream& err)
{
    if (!accepted) {
        err << "accelnav-cli: " << options.input << ": " << what << " refused";
        for (const dsp::Finding& f : reasons)
            err << "; " << f.message;
        err << '\n';
        return kExitFailed;
    }
    if (auto e = io::writeCalibration(options.output, calibration)) {
        err << "accelnav-cli: " << e->toString() << '\n';
        return kExitFailed;
    }
    return kExitOk;
}

} // namespace accelnav::cli
