#pragma once

// File ▸ New experiment report…: the seed's chapter 4 experiment on sessions the user
// picks (files or a folder), with the truth (a known length or ground-truth files) and
// the configurations to compare; runs on all cores with a progress dialog and cancel;
// shows the Table 4.3 comparison, Figures 4.10 and 4.11 and the Appendix A strokes of the
// selected configuration; a stroke opens in the session review; exports PDF, CSV, JSON.

#include "report/experiment_runner.h"

#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <QStringList>

#include <atomic>
#include <memory>

class QCustomPlot;
class QDoubleSpinBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressDialog;
class QRadioButton;
class QTableWidget;
class QThread;
class QTimer;
class QVBoxLayout;

namespace accelnav::ui {

class AppSettings;

/// The report window.
class ExperimentReportWindow final : public QMainWindow {
    Q_OBJECT
public:
    explicit ExperimentReportWindow(AppSettings& settings, QWidget* parent = nullptr);
    ~ExperimentReportWindow() override;   ///< cancels and waits for a run

    // The choices, as the widgets hold them.
    void setSessions(const QStringList& paths);
    [[nodiscard]] QStringList sessions() const;
    void setCalibration(const dsp::Calibration& calibration, const QString& path);
    void setTruth(const report::TruthSettings& truth);
    [[nodiscard]] report::TruthSettings truth() const;
    /// Checks these configurations (adding those not listed) and unchecks the others.
    void setConfigurations(const std::vector<report::Configuration>& configurations);
    [[nodiscard]] std::vector<report::Configuration> configurations() const;
    /// Adds a configuration from its spec; false with the reason shown when it is not one.
    bool addConfiguration(const QString& spec);

    /// Runs the report in the background (see reportReady); false when a run is going on
    /// or there is nothing to run.
    bool start();
    void cancel();
    [[nodiscard]] bool isRunning() const { return m_thread != nullptr; }
    [[nodiscard]] const report::ExperimentReport* report() const { return m_report.get(); }

    /// Shows the figures and strokes of configuration `row` of the comparison.
    void selectConfiguration(int row);
    [[nodiscard]] int selectedConfiguration() const { return m_selected; }
    /// Asks for the stroke at `row` of the selected configuration to be opened in the review.
    void openStroke(int row);

    [[nodiscard]] bool exportPdf(const QString& path, QString& error) const;
    [[nodiscard]] bool exportCsv(const QString& directory, QString& error) const;
    [[nodiscard]] bool exportJson(const QString& path, QString& error) const;

    [[nodiscard]] QTableWidget* comparisonTable() const { return m_comparison; }
    [[nodiscard]] QTableWidget* strokeTable() const { return m_strokes; }
    [[nodiscard]] QCustomPlot* histogramPlot() const { return m_histogram; }
    [[nodiscard]] QCustomPlot* errorPlot() const { return m_errors; }
    [[nodiscard]] QProgressDialog* progressDialog() const { return m_progress; }

signals:
    void reportReady();
    void runCancelled();
    /// A stroke to review: its session, the pipeline that measured it and its index there.
    void strokeOpened(const QString& session, const accelnav::dsp::PipelineChoice& choice, int strokeIndex);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    QWidget* buildSetupPanel();
    void addSessionsSection(QWidget* panel, QVBoxLayout* layout);
    void addCalibrationSection(QWidget* panel, QVBoxLayout* layout);
    void addTruthSection(QWidget* panel, QVBoxLayout* layout);
    void addConfigurationsSection(QWidget* panel, QVBoxLayout* layout);
    QWidget* buildResultsPanel();
    void buildToolBar();
    void chooseSessions();
    void chooseFolder();
    void chooseCalibration();
    void chooseGroundTruth();
    void chooseExportPdf();
    void chooseExportCsv();
    void chooseExportJson();
    void pollProgress();
    void runEnded();
    void fillComparison();
    void fillHistogram(const report::ConfigurationReport& c);
    void fillErrors(const report::ConfigurationReport& c);
    void fillStrokes(const report::ConfigurationReport& c);
    void updateActions();

    AppSettings& m_settings;
    QListWidget* m_sessionList;
    QLabel* m_calibrationLabel;
    QRadioButton* m_lengthTruth;
    QRadioButton* m_fileTruth;
    QDoubleSpinBox* m_length;
    QLineEdit* m_truthFolder;
    QComboBox* m_match;
    QListWidget* m_configurationList;
    QLineEdit* m_newConfiguration;
    QLabel* m_configurationError;
    QLabel* m_summary;
    QTableWidget* m_comparison;
    QTableWidget* m_strokes;
    QCustomPlot* m_histogram;
    QCustomPlot* m_errors;
    QAction* m_runAction = nullptr;
    QAction* m_exportPdfAction = nullptr;
    QAction* m_exportCsvAction = nullptr;
    QAction* m_exportJsonAction = nullptr;
    QPointer<QProgressDialog> m_progress;
    QTimer* m_poll;

    dsp::Calibration m_calibration;
    QString m_calibrationPath;
    QThread* m_thread = nullptr;
    std::shared_ptr<std::atomic<std::size_t>> m_done;
    std::shared_ptr<std::atomic<std::size_t>> m_total;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<report::ExperimentReport> m_pending;
    std::unique_ptr<report::ExperimentReport> m_report;
    int m_selected = -1;
};

} // namespace accelnav::ui
