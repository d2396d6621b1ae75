#pragma once

// Session review: open a recorded session (with progress and cancel for long files),
// list its strokes, show the seed's figures 4.1–4.9 for the selected one, re-run it with
// another preset, integrator, segmentation or ZVC and see the result beside the previous
// run, and export the results (CSV/JSON) and the figures (PNG/PDF).

#include "dsp/calibration.h"
#include "ui/review/review_job.h"

#include <QMainWindow>
#include <QPointer>
#include <QString>

#include <memory>

class QComboBox;
class QLabel;
class QProgressDialog;
class QStackedWidget;
class QTableView;

namespace accelnav::ui {

class AppSettings;
class ImuReviewPanel;
class ReviewFigures;
class StrokeTableModel;

/// The review window.
class SessionReviewWindow final : public QMainWindow {
    Q_OBJECT
public:
    explicit SessionReviewWindow(AppSettings& settings, QWidget* parent = nullptr);
    ~SessionReviewWindow() override;

    /// Reads a session and runs it with the current choice (asynchronous; see runFinished).
    void openSession(const QString& path);
    /// The calibration the runs apply; Identity for none. Re-runs a loaded session.
    void setCalibration(const dsp::Calibration& calibration, const QString& path);
    /// Sets the pipeline choice in the widgets, which re-runs the loaded session.
    void setChoice(const ReviewChoice& choice);
    [[nodiscard]] ReviewChoice choice() const;

    [[nodiscard]] bool isBusy() const;
    [[nodiscard]] StrokeTableModel* strokeModel() const { return m_model; }
    [[nodiscard]] ReviewFigures* figures() const { return m_figures; }
    /// A 6-axis run's stroke: its readings and the path views (shown instead of the figures).
    [[nodiscard]] ImuReviewPanel* imuPanel() const { return m_imuPanel; }
    [[nodiscard]] QTableView* strokeView() const { return m_table; }
    [[nodiscard]] const ReviewSession* session() const { return m_session.get(); }
    [[nodiscard]] const ReviewRun* currentRun() const { return m_run.get(); }
    [[nodiscard]] const ReviewRun* previousRun() const { return m_previous.get(); }
    [[nodiscard]] QString summaryText() const;

    /// Shows the figures of stroke `row` of the current run.
    void selectStroke(int row);
    [[nodiscard]] int selectedStroke() const { return m_selected; }

    /// Writes the current run as "accelnav-result" JSON or CSV (by the file's suffix).
    [[nodiscard]] bool exportResults(const QString& path, QString& error) const;
    /// Writes the selected stroke's figures as PNG or PDF (by the file's suffix).
    [[nodiscard]] bool exportFigures(const QString& path, QString& error);

signals:
    void sessionLoaded();
    void runFinished();
    void loadFailed(const QString& message);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void buildToolBar();
    void chooseSession();
    void chooseCalibration();
    void chooseExportResults();
    void chooseExportFigures();
    /// Tells the user how an export went: `done` in the status bar, or the error.
    void sayExported(bool written, const QString& error, const QString& done);
    void choiceChanged();
    /// Offers preset imu in the preset combo, or takes it away (a session without a gyro).
    void offerImu(bool offered);
    /// Shows a choice in the combos without running it.
    void showChoice(const ReviewChoice& choice);
    /// Preset imu's stroke `row`: the tip's path since the reference in the trajectory view.
    void showImuStroke(std::size_t row);
    void startRun();
    void showProgress(double fraction, const QString& stage);
    void takeSession(std::shared_ptr<const ReviewSession> session);
    void takeRun(std::shared_ptr<const ReviewRun> run);
    void jobEnded();
    void refreshSummary();
    /// Takes the calibration.json beside a session, or says why it could not be read.
    void takeCalibrationBeside(const QString& sessionPath);

    AppSettings& m_settings;
    ReviewJob* m_job;
    StrokeTableModel* m_model;
    QTableView* m_table;
    ReviewFigures* m_figures;
    ImuReviewPanel* m_imuPanel;
    QStackedWidget* m_views = nullptr;   ///< the figures, or the 6-axis panel
    QLabel* m_summary;
    QLabel* m_calibrationLabel;
    QComboBox* m_preset;
    QComboBox* m_integrator;
    QComboBox* m_segmentation;
    QComboBox* m_zvc;
    QPointer<QProgressDialog> m_progress;
    std::shared_ptr<const ReviewSession> m_session;
    std::shared_ptr<const ReviewRun> m_run;
    std::shared_ptr<const ReviewRun> m_previous;
    dsp::Calibration m_calibration;
    QString m_calibrationPath;
    bool m_calibrationChosen = false;   ///< the user (or the console) set it; no guessing from the folder
    QString m_calibrationProblem;       ///< why the calibration.json beside the session was not used ("file:line: reason")
    bool m_rerunPending = false;
    bool m_settingChoice = false;
    int m_selected = -1;
};

} // namespace accelnav::ui
