#pragma once

// The result page of the calibration wizard: bias, scale or matrix, per-pose residuals,
// the verdict with its reasons and warnings; saving the calibration JSON and making it
// the active calibration.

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

    void setSavePath(const QString& path);
    [[nodiscard]] QString verdictText() const;

private:
    void browse();

    CalibrationWizard& m_wizard;
    QLabel* m_verdict;
    QLabel* m_parameters;
    QTableWidget* m_poses;
    QLabel* m_findings;
    QLineEdit* m_path;
    QCheckBox* m_activate;
};

} // namespace accelnav::ui
