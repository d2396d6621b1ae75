#pragma once

// The calibration wizard (QWizard) on live raw data: an introduction, the six poses (any
// order, recognised automatically, captured after the hold time), the fitted model with
// its verdict (and, for a pointer with a gyroscope, the gyro bias the still poses give),
// saving it as the active calibration, for a pointer with a gyroscope the pivot step that
// adds the tip's offset, and a live check that |a| reads 1 g. It drives
// core/dsp/calibration_fit.h and core/dsp/inertial/pivot_calibration.h; samples come from
// a RawSampleFeed.

#include "acquisition/live_types.h"   // the metatype of dsp::Calibration, before any signal uses it
#include "dsp/calibration.h"
#include "dsp/calibration_fit.h"
#include "ui/calibration/pivot_capture.h"
#include "ui/calibration/pose_capture.h"

#include <QString>
#include <QWizard>

#include <string>
#include <vector>

namespace accelnav::ui {

class RawSampleFeed;
class CalibrationIntroPage;
class CalibrationPosesPage;
class CalibrationResultPage;
class CalibrationPivotPage;
class CalibrationCheckPage;

/// A pose label as the user reads it: "x−" with a minus sign, "pose 7".
[[nodiscard]] QString displayPoseLabel(const std::string& label);

/// What the wizard is told about the pointer and where to save.
struct CalibrationWizardOptions {
    QString deviceName;                 ///< written into the calibration ("device")
    double rangeG = 2.0;                ///< full scale of the connected pointer
    QString resolutionMode;             ///< e.g. "8-bit", empty when unknown
    int sensorIndex = 0;
    QString savePath;                   ///< proposed file name of the calibration JSON
    dsp::CalibrationModel model = dsp::CalibrationModel::SixPosition;
    double holdS = 2.0;                 ///< still this long before a pose is captured, s
    bool offerReplay = true;            ///< the introduction offers to replay a calibration recording
};

/// The wizard; emits calibrationSaved when the user saved an accepted calibration.
class CalibrationWizard final : public QWizard {
    Q_OBJECT
public:
    enum PageId { IntroPageId, PosesPageId, ResultPageId, PivotPageId, CheckPageId };

    CalibrationWizard(RawSampleFeed& feed, const CalibrationWizardOptions& options, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    [[nodiscard]] const CalibrationWizardOptions& options() const { return m_options; }
    [[nodiscard]] PoseCapture& capture() { return m_capture; }
    [[nodiscard]] const PoseCapture& capture() const { return m_capture; }

    /// The model and hold time chosen in the introduction; resets the capture.
    void configure(dsp::CalibrationModel model, double holdS);
    [[nodiscard]] dsp::CalibrationModel model() const { return m_model; }
    /// Poses the model needs before the fit may run (6 axis poses, or 9 for the full model).
    [[nodiscard]] bool posesComplete() const;
    [[nodiscard]] QString posesMissingText() const;
    /// The fit of the poses captured so far (refreshed whenever they change).
    [[nodiscard]] const dsp::CalibrationFitResult& fit() const { return m_fit; }
    [[nodiscard]] const dsp::CalibrationFitSettings& fitSettings() const { return m_fitSettings; }
    void refit();
    /// The pointer has a gyroscope: the poses gave a gyro bias, and the pivot step is offered.
    [[nodiscard]] bool hasGyro() const { return m_fit.calibration.gyroBiasDps.has_value(); }
    [[nodiscard]] PivotCapture& pivotCapture() { return m_pivot; }
    [[nodiscard]] const PivotCapture& pivotCapture() const { return m_pivot; }

    /// Writes the fitted calibration (accepted only) and, if activate, makes it active.
    [[nodiscard]] bool saveCalibration(const QString& path, bool activate, QString& error);
    [[nodiscard]] const dsp::Calibration& savedCalibration() const { return m_saved; }
    [[nodiscard]] const QString& savedPath() const { return m_savedPath; }
    [[nodiscard]] bool saved() const { return !m_savedPath.isEmpty(); }
    /// Adds an accepted pivot's tip offset and residual to the saved calibration and writes it again.
    [[nodiscard]] bool saveTipOffset(const dsp::PivotCalibrationResult& pivot, QString& error);

    [[nodiscard]] CalibrationPosesPage* posesPage() const { return m_posesPage; }
    [[nodiscard]] CalibrationResultPage* resultPage() const { return m_resultPage; }
    [[nodiscard]] CalibrationPivotPage* pivotPage() const { return m_pivotPage; }
    [[nodiscard]] CalibrationCheckPage* checkPage() const { return m_checkPage; }

    /// Closes the wizard; the pivot step, if shown, ends first (pivotStepActive(false)).
    void done(int result) override;

    /// A pose event as the user reads it; `pose` is the pose concerned, when captured.
    [[nodiscard]] static QString describe(const PoseEvent& event, const PoseCaptureSettings& settings,
                                          const dsp::CalibrationPose* pose = nullptr);
    /// A calibration issue's name as the user reads it.
    [[nodiscard]] static QString issueTitle(dsp::FindingCode issue);

signals:
    /// Raw samples arrived (after the capture saw them); the pages redraw from here.
    void samplesProcessed(const std::vector<accelnav::dsp::Sample>& samples);
    /// A pose was captured, refined, finalised, refused or removed.
    void posesChanged();
    /// A message for the user: a capture or a refusal with its reason, about the pose `label`.
    void poseMessage(const QString& label, const QString& text, bool refusal);
    void calibrationSaved(const accelnav::dsp::Calibration& calibration, const QString& path, bool activate);
    /// The user asked to replay a calibration recording as the source.
    void replayRequested(const QString& path);
    /// The model or the hold time changed (the capture starts afresh with this hold time).
    void captureConfigured(double holdS);
    /// The pivot page was shown (true) or left (false): a simulated pointer should pivot meanwhile.
    void pivotStepActive(bool active);

private:
    void takeSamples(const std::vector<dsp::Sample>& samples);
    void takePoseSamples(const std::vector<dsp::Sample>& samples);
    void notePage(int id);

    RawSampleFeed& m_feed;
    CalibrationWizardOptions m_options;
    dsp::CalibrationModel m_model = dsp::CalibrationModel::SixPosition;
    PoseCapture m_capture;
    PivotCapture m_pivot;
    dsp::CalibrationFitSettings m_fitSettings;
    dsp::CalibrationFitResult m_fit;
    dsp::Calibration m_saved;
    QString m_savedPath;
    bool m_savedActivate = false;
    bool m_pivotActive = false;
    std::size_t m_posesAtLastFit = 0;
    double m_lastRefitS = 0.0;
    CalibrationIntroPage* m_introPage;
    CalibrationPosesPage* m_posesPage;
    CalibrationResultPage* m_resultPage;
    CalibrationPivotPage* m_pivotPage;
    CalibrationCheckPage* m_checkPage;
};

} // namespace accelnav::ui
