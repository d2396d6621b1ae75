#pragma once

// The poses page of the calibration wizard: a picture of each of the six orientations,
// the live gravity vector, a stillness bar and the hold progress; poses are recognised
// and captured by PoseCapture, refusals are shown with their reason.

#include <QString>
#include <QWizardPage>

#include <array>
#include <vector>

class QComboBox;
class QGroupBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTimer;

namespace accelnav::ui {

class CalibrationWizard;
class PosePicture;

/// Shows the poses as they are taken; complete when the model has the poses it needs.
class CalibrationPosesPage final : public QWizardPage {
    Q_OBJECT
public:
    explicit CalibrationPosesPage(CalibrationWizard& wizard);

    void initializePage() override;
    bool validatePage() override;
    [[nodiscard]] bool isComplete() const override;

    /// Messages shown so far (captures and refusals), newest last.
    [[nodiscard]] QStringList messages() const;
    [[nodiscard]] PosePicture* picture(int index) const { return m_pictures[static_cast<std::size_t>(index)]; }

private:
    QGroupBox* buildLiveBox();
    void refreshLive();
    void refreshPoses();
    void addMessage(const QString& label, const QString& text, bool refusal);
    void retake();

    CalibrationWizard& m_wizard;
    std::array<PosePicture*, 6> m_pictures{};
    QLabel* m_vector;
    QLabel* m_orientation;
    QProgressBar* m_stillness;
    QProgressBar* m_hold;
    QListWidget* m_messages;
    QLabel* m_freePoses;
    QLabel* m_missing;
    QComboBox* m_retakeChoice;
    QPushButton* m_retake;
    QTimer* m_refreshTimer;
    QString m_lastRefusedLabel;
    QString m_lastRefusalText;
    QStringList m_capturedLabels;
};

} // namespace accelnav::ui
