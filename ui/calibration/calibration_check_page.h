#pragma once

// The last page of the calibration wizard: the new calibration applied to live samples,
// |a| shown large, and each still orientation the user tries listed with its reading, so
// one can see that the pointer reads 1 g whichever way it is held.

#include "dsp/types.h"

#include <QWizardPage>

#include <deque>
#include <string>
#include <vector>

class QLabel;
class QListWidget;

namespace accelnav::ui {

class CalibrationWizard;

/// Live check of the saved calibration.
class CalibrationCheckPage final : public QWizardPage {
    Q_OBJECT
public:
    /// One orientation held still during the check.
    struct Check {
        std::string orientation;   ///< nearest axis ("z+") or "tilted"
        dsp::Vec3 directionG = dsp::Vec3::Zero();
        double magnitudeG = 0.0;
    };

    explicit CalibrationCheckPage(CalibrationWizard& wizard);

    void initializePage() override;
    [[nodiscard]] const std::vector<Check>& checks() const { return m_checks; }
    /// Mean |a| over the last half second, g (0 before any sample).
    [[nodiscard]] double magnitudeG() const { return m_magnitudeG; }

    static constexpr double kToleranceMg = 5.0;   ///< |a| within this of 1 g counts as a pass

private:
    void takeSamples(const std::vector<dsp::Sample>& samples);

    CalibrationWizard& m_wizard;
    QLabel* m_magnitude;
    QLabel* m_deviation;
    QListWidget* m_list;
    std::deque<dsp::Sample> m_window;
    double m_stillSinceS = -1.0;
    double m_magnitudeG = 0.0;
    std::vector<Check> m_checks;
};

} // namespace accelnav::ui
