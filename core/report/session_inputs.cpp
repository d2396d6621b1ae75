#include "report/session_inputs.h"

#include "io/session_reader.h"

#include <QDir>
#include <QDirIterator>
#include <QFileInfo>
#include <QStringList>

#include <algorithm>
#include <set>

namespace accelnav::report {

namespace {

QStringList sessionsInFolder(const QString& folder)
{
    QStringList files;
    QDirIterator it(folder, {QStringLiteral("*.csv")}, QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString path = it.next();
        if (!it.fileName().startsWith(QStringLiteral("calibration")))
            files.append(path);
    }
    files.sort();
    return files;
}

} // namespace

SessionInputs expandSessionInputs(const std::vector<std::string>& inputs)
{
    SessionInputs out;
    std::set<QString> seen;
    auto add = [&](const QString& path) {
        if (seen.insert(QFileInfo(path).absoluteFilePath()).second)
            out.files.push_back(path.toStdString());
    };
    for (const std::string& input : inputs) {
        const QString path = QString::fromStdString(input);
        if (!QFileInfo(path).isDir()) {
            // A missing or unreadable file is the session reader's to report, with its reason.
            add(path);
            continue;
        }
        const QStringList files = sessionsInFolder(path);
        if (files.isEmpty())
            out.skipped.push_back({input, input + ": no session files (*.csv) in the folder", {}});
        for (const QString& file : files)
            add(file);
    }
    return out;
}

std::vector<std::string> groundTruthCandidates(const std::string& session, const std::string& directory)
{
    const QFileInfo info(QString::fromStdString(session));
    const QDir dir(QString::fromStdString(directory));
    const QString stem = info.completeBaseName();
    std::vector<std::string> candidates = {
        dir.filePath(stem + QStringLiteral(".json")).toStdString(),
        dir.filePath(stem + QStringLiteral("_ground_truth.json")).toStdString(),
        dir.filePath(info.dir().dirName() + QStringLiteral("/ground_truth.json")).toStdString(),
    };
    if (QDir(dir.absolutePath()) == info.absoluteDir())
        candidates.push_back(dir.filePath(QStringLiteral("ground_truth.json")).toStdString());
    return candidates;
}

bool anySessionHasGyro(const std::vector<std::string>& inputs)
{
    const SessionInputs expanded = expandSessionInputs(inputs);
    return std::any_of(expanded.files.begin(), expanded.files.end(), [](const std::string& file) {
        io::SessionReader reader;
        return reader.open(file) && reader.hasGyroColumns();
    });
}

std::vector<Configuration> defaultConfigurationsFor(const std::vector<std::string>& inputs)
{
    std::vector<Configuration> configurations = defaultConfigurations();
    if (anySessionHasGyro(inputs)) {
        dsp::PipelineChoice imu;
        imu.preset = dsp::Preset::Imu;
        configurations.insert(configurations.begin() + 1, Configuration{imu.spec(), imu});
    }
    return configurations;
}

std::optional<std::string> neverPressedWarning(bool hasButtonColumn, bool pressed)
{
    if (!hasButtonColumn || pressed)
        return std::nullopt;
    return "the button is never pressed in this session, so no stroke is cut by it "
           "(a session without a button column is cut at its rests)";
}

} // namespace accelnav::report
