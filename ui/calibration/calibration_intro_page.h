#pragma once

// First page of the calibration wizard: what will happen, the model, the hold time.

#include <QWizardPage>

class QDoubleSpinBox;
class QLabel;
class QRadioButton;

namespace accelnav::ui {

class CalibrationWizard;

/// Introduction: the six poses explained; six-position or full model; hold time.
class CalibrationIntroPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit CalibrationIntroPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool validatePage() override;

    /// Chooses the model as the user would (tests).
    void setFullModel(bool full);
    void setHoldS(double holdS);

private:
    void chooseReplay();
    void showFeed();

    CalibrationWizard& m_wizard;
    QRadioButton* m_sixPosition;
    QRadioButton* m_full;
    QDoubleSpinBox* m_holdS;
    QLabel* m_feed;
    bool m_sawSamples = false;
};

} // namespace accelnav::ui
