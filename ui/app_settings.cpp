#include "ui/app_settings.h"

#include <QDir>
#include <QSettings>
#include <QStandardPaths>

#include <algorithm>

namespace accelnav::ui {

namespace {

using acquisition::SourceConfig;

QString kindKey(SourceConfig::Kind kind)
{
    switch (kind) {
    case SourceConfig::Kind::Simulated: return QStringLiteral("simulated");
    case SourceConfig::Kind::Serial: return QStringLiteral("serial");
    case SourceConfig::Kind::Replay: return QStringLiteral("replay");
    }
    return QStringLiteral("simulated");
}

SourceConfig::Kind kindFromKey(const QString& key)
{
    if (key == QLatin1String("serial"))
        return SourceConfig::Kind::Serial;
    if (key == QLatin1String("replay"))
        return SourceConfig::Kind::Replay;
    return SourceConfig::Kind::Simulated;
}

} // namespace

AppSettings::AppSettings(QSettings& settings)
    : m_settings(settings)
{
}

SourceConfig AppSettings::sourceConfig() const
{
    SourceConfig c;
    c.kind = kindFromKey(m_settings.value(QStringLiteral("source/kind")).toString());
    c.portName = m_settings.value(QStringLiteral("source/port")).toString();
    (void)dsp::parseEnum(m_settings.value(QStringLiteral("source/protocol")).toString().toStdString(), c.protocol);
    c.baud = std::max(0, m_settings.value(QStringLiteral("source/baud"), 0).toInt());
    c.replayPath = m_settings.value(QStringLiteral("source/replay_path")).toString();
    c.replayRealTime = m_settings.value(QStringLiteral("source/replay_real_time"), true).toBool();
    c.simulatorSeed = m_settings.value(QStringLiteral("source/simulator_seed"), 1).toULongLong();
    c.simulatorSixAxis = m_settings.value(QStringLiteral("source/simulator_six_axis"), false).toBool();
    if (c.kind == SourceConfig::Kind::Serial && c.portName.isEmpty())
        c.kind = SourceConfig::Kind::Simulated;
    if (c.kind == SourceConfig::Kind::Replay && c.replayPath.isEmpty())
        c.kind = SourceConfig::Kind::Simulated;
    return c;
}

void AppSettings::setSourceConfig(const SourceConfig& config)
{
    m_settings.setValue(QStringLiteral("source/kind"), kindKey(config.kind));
    m_settings.setValue(QStringLiteral("source/port"), config.portName);
    m_settings.setValue(QStringLiteral("source/protocol"), QString::fromLatin1(dsp::enumName(config.protocol)));
    m_settings.setValue(QStringLiteral("source/baud"), config.baud);
    m_settings.setValue(QStringLiteral("source/replay_path"), config.replayPath);
    m_settings.setValue(QStringLiteral("source/replay_real_time"), config.replayRealTime);
    m_settings.setValue(QStringLiteral("source/simulator_seed"), QVariant::fromValue(config.simulatorSeed));
    m_settings.setValue(QStringLiteral("source/simulator_six_axis"), config.simulatorSixAxis);
}

QString AppSettings::calibrationPath() const
{
    return m_settings.value(QStringLiteral("calibration/path")).toString();
}

void AppSettings::setCalibrationPath(const QString& path)
{
    m_settings.setValue(QStringLiteral("calibration/path"), path);
}

QString AppSettings::language() const
{
    const QString language = m_settings.value(QStringLiteral("ui/language")).toString();
    return language == QLatin1String("en") || language == QLatin1String("es") ? language : QString();
}

void AppSettings::setLanguage(const QString& language)
{
    m_settings.setValue(QStringLiteral("ui/language"), language);
}

dsp::Preset AppSettings::livePreset() const
{
    dsp::Preset preset = dsp::Preset::Improved;
    (void)dsp::parsePreset(m_settings.value(QStringLiteral("live/preset"), QStringLiteral("improved"))
                               .toString()
                               .toStdString(),
                           preset);
    return preset;
}

void AppSettings::setLivePreset(dsp::Preset preset)
{
    m_settings.setValue(QStringLiteral("live/preset"), QString::fromLatin1(dsp::toString(preset)));
}

bool AppSettings::showFilteredAcceleration() const
{
    return m_settings.value(QStringLiteral("live/show_filtered"), true).toBool();
}

void AppSettings::setShowFilteredAcceleration(bool filtered)
{
    m_settings.setValue(QStringLiteral("live/show_filtered"), filtered);
}

double AppSettings::plotHistoryS() const
{
    const double historyS = m_settings.value(QStringLiteral("live/history_s"), 10.0).toDouble();
    return std::clamp(historyS, 2.0, 120.0);
}

void AppSettings::setPlotHistoryS(double historyS)
{
    m_settings.setValue(QStringLiteral("live/history_s"), historyS);
}

QString AppSettings::recordDirectory() const
{
    const QString fallback = QDir(QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation))
                                 .filePath(QStringLiteral("accelnav"));
    return m_settings.value(QStringLiteral("record/directory"), fallback).toString();
}

void AppSettings::setRecordDirectory(const QString& directory)
{
    m_settings.setValue(QStringLiteral("record/directory"), directory);
}

QString AppSettings::sessionDirectory() const
{
    return m_settings.value(QStringLiteral("review/directory"), QDir::homePath()).toString();
}

void AppSettings::setSessionDirectory(const QString& directory)
{
    m_settings.setValue(QStringLiteral("review/directory"), directory);
}

dsp::CalibrationModel AppSettings::wizardModel() const
{
    dsp::CalibrationModel model = dsp::CalibrationModel::SixPosition;
    (void)dsp::parseCalibrationModel(
        m_settings.value(QStringLiteral("wizard/model"), QStringLiteral("six-position")).toString().toStdString(),
        model);
    return model == dsp::CalibrationModel::Identity ? dsp::CalibrationModel::SixPosition : model;
}

void AppSettings::setWizardModel(dsp::CalibrationModel model)
{
    m_settings.setValue(QStringLiteral("wizard/model"), QString::fromLatin1(dsp::toString(model)));
}

double AppSettings::wizardHoldS() const
{
    return std::clamp(m_settings.value(QStringLiteral("wizard/hold_s"), 2.0).toDouble(), 0.5, 10.0);
}

void AppSettings::setWizardHoldS(double holdS)
{
    m_settings.setValue(QStringLiteral("wizard/hold_s"), holdS);
}

QByteArray AppSettings::windowGeometry(const QString& window) const
{
    return m_settings.value(window + QStringLiteral("/geometry")).toByteArray();
}

void AppSettings::setWindowGeometry(const QString& window, const QByteArray& geometry)
{
    m_settings.setValue(window + QStringLiteral("/geometry"), geometry);
}

QByteArray AppSettings::windowState(const QString& window) const
{
    return m_settings.value(window + QStringLiteral("/state")).toByteArray();
}

void AppSettings::setWindowState(const QString& window, const QByteArray& state)
{
    m_settings.setValue(window + QStringLiteral("/state"), state);
}

bool AppSettings::igtlEnabled() const
{
    return m_settings.value(QStringLiteral("igtl/enabled"), false).toBool();
}

void AppSettings::setIgtlEnabled(bool enabled)
{
    m_settings.setValue(QStringLiteral("igtl/enabled"), enabled);
}

QString AppSettings::igtlAddress() const
{
    const QString address = m_settings.value(QStringLiteral("igtl/address")).toString().trimmed();
    return address.isEmpty() ? QStringLiteral("127.0.0.1") : address;
}

void AppSettings::setIgtlAddress(const QString& address)
{
    m_settings.setValue(QStringLiteral("igtl/address"), address.trimmed());
}

int AppSettings::igtlPort() const
{
    const int port = m_settings.value(QStringLiteral("igtl/port"), 18944).toInt();
    return port >= 1 && port <= 65535 ? port : 18944;
}

void AppSettings::setIgtlPort(int port)
{
    m_settings.setValue(QStringLiteral("igtl/port"), port);
}

double AppSettings::igtlRateHz() const
{
    return std::clamp(m_settings.value(QStringLiteral("igtl/rate_hz"), 30.0).toDouble(), 1.0, 1000.0);
}

void AppSettings::setIgtlRateHz(double rateHz)
{
    m_settings.setValue(QStringLiteral("igtl/rate_hz"), rateHz);
}

} // namespace accelnav::ui
