#pragma once

// The console's persistent settings (QSettings): the last source, the active
// calibration, the language override, the live preset and the plots' choices. One place
// knows the keys, so a setting is spelled once.

#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_settings.h"

#include <QByteArray>
#include <QString>

class QSettings;

namespace accelnav::ui {

/// Typed access to the console's QSettings; the QSettings object is the caller's.
class AppSettings final {
public:
    explicit AppSettings(QSettings& settings);

    /// The last source used; the simulated pointer when nothing was ever configured.
    [[nodiscard]] acquisition::SourceConfig sourceConfig() const;
    void setSourceConfig(const acquisition::SourceConfig& config);

    /// Path of the active calibration file; empty: none (raw readings taken as calibrated).
    [[nodiscard]] QString calibrationPath() const;
    void setCalibrationPath(const QString& path);

    /// "" follows the system locale; "en" or "es" override it (applies at the next start).
    [[nodiscard]] QString language() const;
    void setLanguage(const QString& language);

    [[nodiscard]] dsp::Preset livePreset() const;
    void setLivePreset(dsp::Preset preset);

    /// Live acceleration plot: filtered (true) or raw readings.
    [[nodiscard]] bool showFilteredAcceleration() const;
    void setShowFilteredAcceleration(bool filtered);

    /// Length of the scrolling window of the live plots, s.
    [[nodiscard]] double plotHistoryS() const;
    void setPlotHistoryS(double historyS);

    /// Folder new recordings go to.
    [[nodiscard]] QString recordDirectory() const;
    void setRecordDirectory(const QString& directory);

    /// Folder of the last session opened for review or replay.
    [[nodiscard]] QString sessionDirectory() const;
    void setSessionDirectory(const QString& directory);

    /// Calibration wizard: "six-position" or "full", and the hold time of a pose in s.
    [[nodiscard]] dsp::CalibrationModel wizardModel() const;
    void setWizardModel(dsp::CalibrationModel model);
    [[nodiscard]] double wizardHoldS() const;
    void setWizardHoldS(double holdS);

    /// The console's OpenIGTLink server: on or off, where it listens, TRANSFORMs per second.
    [[nodiscard]] bool igtlEnabled() const;
    void setIgtlEnabled(bool enabled);
    [[nodiscard]] QString igtlAddress() const;   ///< 127.0.0.1 unless set
    void setIgtlAddress(const QString& address);
    [[nodiscard]] int igtlPort() const;          ///< 18944 unless set
    void setIgtlPort(int port);
    [[nodiscard]] double igtlRateHz() const;     ///< 30 unless set
    void setIgtlRateHz(double rateHz);

    [[nodiscard]] QByteArray windowGeometry(const QString& window) const;
    void setWindowGeometry(const QString& window, const QByteArray& geometry);
    [[nodiscard]] QByteArray windowState(const QString& window) const;
    void setWindowState(const QString& window, const QByteArray& state);

    [[nodiscard]] QSettings& store() const { return m_settings; }

private:
    QSettings& m_settings;
};

} // namespace accelnav::ui
