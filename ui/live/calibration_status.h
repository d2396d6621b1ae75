#pragma once

// The active calibration, always in view: model, date, device and range, the tip offset
// and whether there is a gyro bias for a pointer with a gyroscope, with a warning when
// there is none or it was made for another device or range than the connected one.

#include "dsp/calibration.h"

#include <QString>
#include <QWidget>

class QLabel;
class QPushButton;

namespace accelnav::ui {

/// What the console knows of the connected pointer, to check the calibration against.
struct ConnectedDevice {
    QString name;          ///< empty: unknown (a line-protocol pointer says nothing)
    double rangeG = 0.0;   ///< 0: unknown
};

/// Whether a calibration fits a device: an empty text when it does (or cannot be told),
/// else the translated reason.
[[nodiscard]] QString calibrationMismatch(const dsp::Calibration& calibration, const ConnectedDevice& device);

/// The 6-axis part of a calibration as the bar shows it ("tip 12.35 cm · gyro bias"); empty
/// when it has neither a tip offset nor a gyro bias.
[[nodiscard]] QString sixAxisSummary(const dsp::Calibration& calibration);

/// Where the active calibration comes from.
enum class CalibrationOrigin {
    File,               ///< loaded or made by the wizard (Identity: none)
    SimulatedFactory,   ///< the simulated pointer's own device, as a factory calibration
};

/// The calibration bar of the main window.
class CalibrationStatus final : public QWidget {
    Q_OBJECT
public:
    explicit CalibrationStatus(QWidget* parent = nullptr);

    /// The active calibration and the file it came from (Identity: none active).
    void setCalibration(const dsp::Calibration& calibration, const QString& path,
                        CalibrationOrigin origin = CalibrationOrigin::File);
    [[nodiscard]] CalibrationOrigin origin() const { return m_origin; }
    void setConnectedDevice(const ConnectedDevice& device);

    [[nodiscard]] QString summaryText() const;
    /// The warning shown (no calibration, device or range mismatch); empty when none.
    [[nodiscard]] QString warningText() const;

signals:
    void loadRequested();
    void wizardRequested();

private:
    void refresh();
    void showFactoryCalibration();

    dsp::Calibration m_calibration;
    QString m_path;
    CalibrationOrigin m_origin = CalibrationOrigin::File;
    ConnectedDevice m_device;
    QLabel* m_summary;
    QLabel* m_warning;
};

} // namespace accelnav::ui
