#pragma once

// The pivot step of the calibration wizard, for a pointer with a gyroscope (docs/pipeline.md
// §15): the tip rests in a divot while the pointer is swung about it; a live polar picture
// shows the directions covered so far; when the pointer is still again the tip offset is
// fitted with the accelerometer calibration just made, shown with its residual, or refused
// with the reason (a sweep too small or about one axis only). Skippable; an accepted tip is
// added to the saved calibration.

#include "dsp/inertial/pivot_calibration.h"

#include <QWizardPage>

#include <optional>

class QLabel;
class QPushButton;
class QTimer;

namespace accelnav::ui {

class CalibrationWizard;
class PivotCoverage;

/// Records a pivot, fits the tip, and saves it with the calibration on Next.
class CalibrationPivotPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit CalibrationPivotPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    [[nodiscard]] int nextId() const override;

    /// Fits the tip to the pivot recorded so far and shows the result.
    void fitNow();
    /// Forgets the recording and the result: a new pivot begins.
    void startAgain();

    /// The last fit, if one was made since the recording began.
    [[nodiscard]] const std::optional<dsp::PivotCalibrationResult>& result() const { return m_result; }
    /// How many samples of the recording the last fit was of.
    [[nodiscard]] std::size_t fittedSamples() const { return m_fittedSamples; }
    [[nodiscard]] QString verdictText() const;
    /// The reasons of a refusal and the warnings, as shown (plain text).
    [[nodiscard]] QString findingsText() const;
    [[nodiscard]] PivotCoverage* coverage() const { return m_coverage; }

    /// A pivot finding's advice to the user (what to do differently).
    [[nodiscard]] static QString advice(dsp::FindingCode code);

private:
    /// Fits the first `samples` of the recording, the sweep whose last turn was at lastTurningS.
    void fitFirst(std::size_t samples, double lastTurningS);
    void takeSamples();
    void refreshLive();
    void showResult();
    [[nodiscard]] QString resultHtml(const dsp::PivotCalibrationResult& fit) const;
    [[nodiscard]] QString findingsHtml(const dsp::PivotCalibrationResult& fit) const;
    void updateNextButton();

    CalibrationWizard& m_wizard;
    PivotCoverage* m_coverage;
    QLabel* m_live;
    QLabel* m_verdict;
    QLabel* m_numbers;
    QLabel* m_findings;
    QPushButton* m_fit;
    QPushButton* m_again;
    QTimer* m_refreshTimer;
    std::optional<dsp::PivotCalibrationResult> m_result;
    double m_fittedAtTurningS = -1.0;   ///< the sweep the last automatic fit was of
    std::size_t m_fittedSamples = 0;
    int m_fittedRecording = -1;   ///< PivotCapture::recordingNumber of the shown result
};

} // namespace accelnav::ui
