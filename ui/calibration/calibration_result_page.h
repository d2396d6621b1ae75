#pragma once

// The result page of the calibration wizard: bias, scale or matrix, per-pose residuals,
// the gyro bias of a pointer with a gyroscope, the verdict with its reasons and warnings;
// saving the calibration JSON and making it the active calibration.

#include "dsp/calibration_fit.h"

#include <QWizardPage>

class QCheckBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace accelnav::ui {

class CalibrationWizard;

/// Shows the fit; complete when it was accepted and a file name is given.
class CalibrationResultPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit CalibrationResultPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    [[nodiscard]] bool isComplete() const override;
    /// The pivot step for a pointer with a gyroscope, else the check.
    [[nodiscard]] int nextId() const override;

    void setSavePath(const QString& path);
    [[nodiscard]] QString verdictText() const;
    /// The fitted parameters as shown (rich text).
    [[nodiscard]] QString parametersText() const;

private:
    void browse();
    void showVerdict(const dsp::CalibrationFitResult& fit);
    [[nodiscard]] QString parametersHtml(const dsp::CalibrationFitResult& fit) const;
    void fillPoses(const dsp::Calibration& calibration);
    void showFindings(const dsp::CalibrationFitResult& fit);

    CalibrationWizard& m_wizard;
    QLabel* m_verdict;
    QLabel* m_parameters;
    QTableWidget* m_poses;
    QLabel* m_findings;
    QLineEdit* m_path;
    QCheckBox* m_activate;
};

} // namespace accelnav::ui
