#include "ui/live/calibration_status.h"

#include <QDateTime>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>

#include <cmath>

namespace accelnav::ui {

QString calibrationMismatch(const dsp::Calibration& calibration, const ConnectedDevice& device)
{
    if (calibration.model == dsp::CalibrationModel::Identity)
        return {};
    const QString own = QString::fromStdString(calibration.device).trimmed();
    const QString connected = device.name.trimmed();
    QStringList problems;
    // A device name may carry details ("accelnav simulated pointer (64 counts/g)"): the
    // same device when one name begins with the other.
    if (!own.isEmpty() && !connected.isEmpty() && !own.startsWith(connected, Qt::CaseInsensitive)
        && !connected.startsWith(own, Qt::CaseInsensitive))
        problems.append(CalibrationStatus::tr("made for “%1”, connected: “%2”").arg(own, connected));
    if (calibration.rangeG > 0.0 && device.rangeG > 0.0 && std::abs(calibration.rangeG - device.rangeG) > 1e-6)
        problems.append(CalibrationStatus::tr("made at ±%1 g, the pointer runs at ±%2 g")
                            .arg(QLocale().toString(calibration.rangeG), QLocale().toString(device.rangeG)));
    return problems.join(QStringLiteral("; "));
}

QString sixAxisSummary(const dsp::Calibration& calibration)
{
    const QLocale locale;
    if (calibration.tipOffsetCm) {
        const QString tip = CalibrationStatus::tr("tip %1 cm").arg(locale.toString(calibration.tipOffsetCm->norm(), 'f', 2));
        return calibration.gyroBiasDps ? CalibrationStatus::tr("%1 · gyro bias").arg(tip)
                                       : CalibrationStatus::tr("%1 · no gyro bias").arg(tip);
    }
    return calibration.gyroBiasDps ? CalibrationStatus::tr("gyro bias, no tip offset") : QString();
}

CalibrationStatus::CalibrationStatus(QWidget* parent)
    : QWidget(parent)
    , m_summary(new QLabel(this))
    , m_warning(new QLabel(this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(6, 2, 6, 2);
    auto* title = new QLabel(tr("<b>Calibration:</b>"), this);
    layout->addWidget(title);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_summary->setObjectName(QStringLiteral("calibrationSummary"));
    layout->addWidget(m_summary, 1);
    m_warning->setObjectName(QStringLiteral("calibrationWarning"));
    m_warning->setStyleSheet(
        QStringLiteral("QLabel { color: #7a3e00; background: #ffe2a8; border-radius: 3px; padding: 1px 6px; }"));
    layout->addWidget(m_warning);
    auto* load = new QPushButton(tr("Load…"), this);
    load->setToolTip(tr("Make a calibration file the active calibration"));
    auto* wizard = new QPushButton(tr("Calibrate…"), this);
    wizard->setToolTip(tr("Open the calibration wizard: six still poses"));
    layout->addWidget(load);
    layout->addWidget(wizard);
    connect(load, &QPushButton::clicked, this, &CalibrationStatus::loadRequested);
    connect(wizard, &QPushButton::clicked, this, &CalibrationStatus::wizardRequested);
    refresh();
}

void CalibrationStatus::setCalibration(const dsp::Calibration& calibration, const QString& path, CalibrationOrigin origin)
{
    m_calibration = calibration;
    m_path = path;
    m_origin = origin;
    refresh();
}

void CalibrationStatus::setConnectedDevice(const ConnectedDevice& device)
{
    m_device = device;
    refresh();
}

QString CalibrationStatus::summaryText() const
{
    return m_summary->text();
}

QString CalibrationStatus::warningText() const
{
    return m_warning->isVisibleTo(this) ? m_warning->text() : QString();
}

void CalibrationStatus::refresh()
{
    const QLocale locale;
    if (m_calibration.model == dsp::CalibrationModel::Identity) {
        m_summary->setText(tr("none"));
        m_summary->setToolTip({});
        m_warning->setText(tr("⚠ No calibration: raw readings are taken as calibrated"));
        m_warning->setVisible(true);
        return;
    }
    if (m_origin == CalibrationOrigin::SimulatedFactory) {
        showFactoryCalibration();
        return;
    }
    const QString model = m_calibration.model == dsp::CalibrationModel::Full ? tr("full model") : tr("six-position");
    QString date = QString::fromStdString(m_calibration.created);
    const QDateTime created = QDateTime::fromString(date, Qt::ISODate);
    if (created.isValid())
        date = locale.toString(created.toLocalTime(), QLocale::ShortFormat);
    else if (date.isEmpty())
        date = tr("undated");
    const QString device =
        m_calibration.device.empty() ? tr("unknown device") : QString::fromStdString(m_calibration.device);
    QString summary = tr("%1, %2 · %3 · ±%4 g · residual %5 mg")
                          .arg(model, date, device, locale.toString(m_calibration.rangeG),
                               locale.toString(m_calibration.residualMg, 'f', 2));
    const QString sixAxis = sixAxisSummary(m_calibration);
    if (!sixAxis.isEmpty())
        summary += QStringLiteral(" · ") + sixAxis;
    m_summary->setText(summary);
    m_summary->setToolTip(m_path.isEmpty() ? QString() : QFileInfo(m_path).absoluteFilePath());
    const QString mismatch = calibrationMismatch(m_calibration, m_device);
    m_warning->setText(mismatch.isEmpty() ? QString() : tr("⚠ Calibration %1").arg(mismatch));
    m_warning->setVisible(!mismatch.isEmpty());
}

void CalibrationStatus::showFactoryCalibration()
{
    // Said plainly: these numbers are the simulator's own, not a measurement; a real
    // pointer never gets them.
    QString summary = tr("factory calibration of the simulated pointer (full model, ±%1 g)")
                          .arg(QLocale().toString(m_calibration.rangeG));
    const QString sixAxis = sixAxisSummary(m_calibration);
    if (!sixAxis.isEmpty())
        summary += QStringLiteral(" · ") + sixAxis;
    m_summary->setText(summary);
    m_summary->setToolTip(tr("The simulated pointer comes with the calibration of its own simulated device, as a "
                             "factory calibration would. A real pointer needs a calibration of its own: load one "
                             "or run the wizard (Calibrate…)."));
    m_warning->clear();
    m_warning->setVisible(false);
}

} // namespace accelnav::ui
