#pragma once

// The console's main window for live use: the source picker and connect button, the
// record toggle with its file, the active calibration, the live acceleration and tilt
// plots, the trajectory view, the stroke table, the large readout of the last stroke,
// and a status bar with the link health and a visible stale-data warning.

#include "acquisition/live_types.h"
#include "dsp/calibration.h"
#include "dsp/pipeline_choice.h"
#include "ui/live/calibration_status.h"

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <QString>

#include <deque>

class QAction;
class QLabel;
class QTabWidget;
class QTableView;
class QTimer;

namespace accelnav::acquisition {
class AcquisitionController;
class LiveNavigation;
}
namespace accelnav::openigtlink {
class IgtlServer;
}

namespace accelnav::ui {

class AppSettings;
class CalibrationWizard;
class ExperimentReportWindow;
class ChainedPathView;
class ControllerSampleFeed;
class LivePlots;
class PlotRefresher;
class SessionReviewWindow;
class SourcePanel;
class StrokeReadout;
class StrokeTableModel;
class TrajectoryView;

/// The live console.
class MainWindow final : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(AppSettings& settings, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Starts acquisition from a source (and remembers it in the settings).
    void connectSource(const acquisition::SourceConfig& config);
    void disconnectSource();
    [[nodiscard]] bool isConnected() const { return m_connected; }

    /// Reads a calibration file and makes it active; false with a "file: reason" message.
    [[nodiscard]] bool loadCalibration(const QString& path, QString& error);
    /// Makes a calibration active (Identity: none) for the live pipeline and the review.
    void setActiveCalibration(const dsp::Calibration& calibration, const QString& path);
    /// The calibration the live pipeline applies: the active one, or with none on the
    /// simulated pointer, its factory calibration.
    [[nodiscard]] const dsp::Calibration& activeCalibration() const { return m_liveCalibration; }

    /// Opens the calibration wizard on the live samples (modeless).
    CalibrationWizard* openCalibrationWizard();
    /// Opens (or raises) the session review, optionally on a file.
    SessionReviewWindow* openSessionReview(const QString& path = {});
    /// Opens a new experiment report window (File ▸ New experiment report…).
    ExperimentReportWindow* openExperimentReport();
    /// Opens a stroke of a report in the review, with the pipeline that measured it.
    SessionReviewWindow* reviewReportStroke(const QString& session, const dsp::PipelineChoice& choice, int strokeIndex);

    /// Replots everything now and writes a PNG of the window.
    [[nodiscard]] bool saveScreenshot(const QString& path);

    [[nodiscard]] StrokeTableModel* strokeModel() const { return m_strokes; }
    [[nodiscard]] QTableView* strokeView() const { return m_table; }
    [[nodiscard]] TrajectoryView* trajectoryView() const { return m_trajectory; }
    [[nodiscard]] StrokeReadout* readout() const { return m_readout; }
    [[nodiscard]] LivePlots* livePlots() const { return m_plots; }
    [[nodiscard]] CalibrationStatus* calibrationStatus() const { return m_calibrationStatus; }
    [[nodiscard]] SourcePanel* sourcePanel() const { return m_sourcePanel; }
    [[nodiscard]] PlotRefresher* refresher() const { return m_refresher; }
    [[nodiscard]] const acquisition::LinkHealth& linkHealth() const { return m_health; }
    [[nodiscard]] const ConnectedDevice& connectedDevice() const { return m_device; }
    /// The stale-data warning as shown, empty while data flows.
    [[nodiscard]] QString staleWarningText() const;
    [[nodiscard]] QString recordingText() const;
    /// Strokes finished since the window opened (the table may hold fewer).
    [[nodiscard]] int strokesFinished() const { return m_strokesFinished; }
    /// The chained position since the reference (docs/pipeline.md §11) and its view.
    [[nodiscard]] acquisition::LiveNavigation* navigation() const { return m_navigation; }
    [[nodiscard]] ChainedPathView* chainedPathView() const { return m_chain; }
    /// The OpenIGTLink server while Settings ▸ OpenIGTLink has it on, else nullptr.
    [[nodiscard]] openigtlink::IgtlServer* igtlServer() const { return m_igtl; }
    /// The status bar's OpenIGTLink part ("OpenIGTLink 127.0.0.1:18944 · clients: 1").
    [[nodiscard]] QString igtlStatusText() const;
    /// (Re)starts or stops the OpenIGTLink server from the settings; false with the reason shown.
    bool applyIgtlSettings();

public slots:
    void takeBlock(const accelnav::acquisition::LiveBlock& block);
    void takeStroke(const accelnav::dsp::StrokeResult& stroke);
    void takeHealth(const accelnav::acquisition::LinkHealth& health);
    void takeRecorderStatus(const accelnav::acquisition::RecorderStatus& status);
    /// The tip, at rest now, becomes the chained position's origin (recorded as "# reference:").
    void setReference();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildToolBars();
    void buildCentre();
    void buildMenus();
    void buildFileMenu();
    void buildAcquisitionMenu();
    void buildViewMenu();
    void buildSettingsMenu();
    void buildStatusBar();
    void connectAcquisition();
    void connectViews();
    /// The calibration, source and window geometry of the last session.
    void restoreLastSession();
    /// Gives the live pipeline and the calibration bar the calibration that applies now.
    void applyLiveCalibration();
    /// Restarts the simulated pointer holding calibration poses (wizardHoldS > 0) or making strokes.
    void holdSimulatedPoses(double wizardHoldS);
    /// Restarts the simulated pointer pivoting about its tip (the wizard's pivot step) or not.
    void pivotSimulatedPointer(bool pivoting);
    void sourceStopped();
    void toggleRecording(bool on);
    /// A new session file in the recording folder; empty (and Record unchecked) when the folder cannot be made.
    [[nodiscard]] QString newRecordingPath();
    void showRecordingTo(const QString& path);
    void chooseCalibrationFile();
    void chooseReplay();
    void chooseReview();
    void chooseRecordDirectory();
    void setLivePreset(dsp::Preset preset);
    void setLanguage(const QString& language);
    void showAbout();
    void checkStale();
    void showSelectedStroke();
    void showHealth();
    void showGyroBias(const acquisition::LiveBlock& block);
    void showPreset();
    void chooseIgtlSettings();
    void showIgtlClients(int clients);
    /// The link state as the status bar names it.
    [[nodiscard]] static QString stateText(acquisition::LinkHealth::State state);
    /// The status bar's gyro bias: the filter's estimate per axis, "settling" while its 1σ is above kSettledGyroBiasSigmaDps.
    [[nodiscard]] static QString gyroBiasText(const acquisition::FilterPose& pose);
    static constexpr double kSettledGyroBiasSigmaDps = 0.05;
    [[nodiscard]] ConnectedDevice deviceFor(const acquisition::SourceConfig& config) const;
    [[nodiscard]] dsp::PipelineSettings livePipelineSettings() const;

    AppSettings& m_settings;
    acquisition::AcquisitionController* m_controller;
    ControllerSampleFeed* m_feed;
    PlotRefresher* m_refresher;
    SourcePanel* m_sourcePanel;
    CalibrationStatus* m_calibrationStatus;
    LivePlots* m_plots;
    TrajectoryView* m_trajectory;
    StrokeReadout* m_readout;
    StrokeTableModel* m_strokes;
    QTableView* m_table;
    QAction* m_recordAction = nullptr;
    QAction* m_connectAction = nullptr;
    QLabel* m_recordLabel;
    QLabel* m_linkState;
    QLabel* m_linkStats;
    QLabel* m_stale;
    QLabel* m_presetLabel;
    acquisition::LiveNavigation* m_navigation = nullptr;
    ChainedPathView* m_chain = nullptr;
    QTabWidget* m_views = nullptr;
    QLabel* m_tipLabel = nullptr;
    QLabel* m_gyroLabel = nullptr;
    bool m_sixAxis = false;   ///< the source's samples carry a gyro
    QLabel* m_igtlLabel = nullptr;
    openigtlink::IgtlServer* m_igtl = nullptr;
    QTimer* m_watchdog;
    QElapsedTimer m_sinceHealth;
    QElapsedTimer m_sinceHealthShown;
    QPointer<SessionReviewWindow> m_review;
    QPointer<CalibrationWizard> m_wizard;

    dsp::Calibration m_calibration;       ///< the one the user chose (Identity: none)
    QString m_calibrationPath;
    dsp::Calibration m_liveCalibration;   ///< the one the live pipeline applies
    bool m_sourceStarted = false;
    acquisition::LinkHealth m_health;
    acquisition::SourceConfig m_source;
    ConnectedDevice m_device;
    bool m_connected = false;
    std::deque<dsp::StrokeResult> m_recentStrokes;   ///< the newest strokes with their paths, for the table
    bool m_provisionalShown = false;
    int m_strokesFinished = 0;
};

} // namespace accelnav::ui
