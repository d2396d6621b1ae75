#include "ui/calibration/calibration_check_page.h"

#include "dsp/still_pose_detector.h"
#include "ui/calibration/calibration_wizard.h"

#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kWindowS = 0.5;
constexpr double kStillStdMg = 15.0;
constexpr double kHoldS = 1.0;
constexpr double kNewOrientationDeg = 20.0;

} // namespace

CalibrationCheckPage::CalibrationCheckPage(CalibrationWizard& wizard)
    : m_wizard(wizard)
    , m_magnitude(new QLabel(this))
    , m_deviation(new QLabel(this))
    , m_list(new QListWidget(this))
{
    setTitle(tr("Check: |a| must read 1 g"));
    setSubTitle(tr("The new calibration is active. Hold the pointer still in a few orientations, tilted ones too: "
                   "each should read 1 g within %1 mg.")
                    .arg(QLocale().toString(kToleranceMg, 'f', 0)));
    auto* layout = new QVBoxLayout(this);
    QFont huge = m_magnitude->font();
    huge.setBold(true);
    huge.setPixelSize(64);
    m_magnitude->setFont(huge);
    m_magnitude->setAlignment(Qt::AlignCenter);
    m_magnitude->setObjectName(QStringLiteral("checkMagnitude"));
    layout->addWidget(m_magnitude);
    QFont big = m_deviation->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_deviation->setFont(big);
    m_deviation->setAlignment(Qt::AlignCenter);
    layout->addWidget(m_deviation);
    layout->addWidget(new QLabel(tr("Orientations checked"), this));
    layout->addWidget(m_list, 1);
    connect(&wizard, &CalibrationWizard::samplesProcessed, this, &CalibrationCheckPage::takeSamples);
}

void CalibrationCheckPage::initializePage()
{
    m_window.clear();
    m_checks.clear();
    m_list->clear();
    m_stillSinceS = -1.0;
    m_magnitudeG = 0.0;
    m_magnitude->setText(QStringLiteral("—"));
    m_deviation->setText(tr("waiting for samples"));
}

void CalibrationCheckPage::takeSamples(const std::vector<dsp::Sample>& samples)
{
    if (m_wizard.currentId() != CalibrationWizard::CheckPageId)
        return;
    const dsp::Calibration& calibration = m_wizard.savedCalibration();
    bool still = false;
    for (const dsp::Sample& raw : samples) {
        dsp::Sample s = raw;
        s.accelG = calibration.apply(raw.accelG);
        m_window.push_back(s);
        while (m_window.size() > 1 && s.tS - m_window.front().tS > kWindowS)
            m_window.pop_front();

        dsp::Vec3 mean = dsp::Vec3::Zero();
        for (const dsp::Sample& w : m_window)
            mean += w.accelG;
        mean /= static_cast<double>(m_window.size());
        double worst = 0.0;
        for (const dsp::Sample& w : m_window)
            worst = std::max(worst, (w.accelG - mean).cwiseAbs().maxCoeff());
        m_magnitudeG = mean.norm();
        // The largest departure over the window, about 2.5 σ of still noise.
        still = m_window.size() >= 10 && worst * 1000.0 < 2.5 * kStillStdMg;
        if (!still) {
            m_stillSinceS = -1.0;
            continue;
        }
        if (m_stillSinceS < 0.0)
            m_stillSinceS = s.tS;
        if (s.tS - m_stillSinceS < kHoldS)
            continue;
        bool seen = false;
        for (const Check& c : m_checks) {
            const double cosine = std::clamp(c.directionG.normalized().dot(mean.normalized()), -1.0, 1.0);
            if (std::acos(cosine) * 180.0 / std::numbers::pi < kNewOrientationDeg)
                seen = true;
        }
        if (seen)
            continue;
        Check c;
        c.directionG = mean;
        c.magnitudeG = m_magnitudeG;
        c.orientation = dsp::angleToNearestAxisDeg(mean) <= 20.0 ? dsp::nearestAxisLabel(mean) : std::string("tilted");
        m_checks.push_back(c);
        const double deviationMg = (c.magnitudeG - 1.0) * 1000.0;
        const bool pass = std::abs(deviationMg) <= kToleranceMg;
        const QLocale locale;
        auto* item = new QListWidgetItem(tr("%1 %2: |a| = %3 g (%4 mg)")
                                             .arg(pass ? QStringLiteral("✓") : QStringLiteral("✗"),
                                                  c.orientation == "tilted" ? tr("tilted")
                                                                            : tr("%1 up").arg(displayPoseLabel(c.orientation)),
                                                  locale.toString(c.magnitudeG, 'f', 4),
                                                  locale.toString(deviationMg, 'f', 1)));
        item->setForeground(pass ? QColor(0x1e, 0x70, 0x1e) : QColor(0xb0, 0x1e, 0x1e));
        m_list->addItem(item);
    }
    if (m_window.empty())
        return;
    const QLocale locale;
    const double deviationMg = (m_magnitudeG - 1.0) * 1000.0;
    m_magnitude->setText(tr("|a| = %1 g").arg(locale.toString(m_magnitudeG, 'f', 3)));
    // While the pointer moves |a| is gravity plus the motion: only a still reading counts.
    if (!still) {
        m_deviation->setText(tr("moving: hold the pointer still to read it"));
        m_magnitude->setStyleSheet(QStringLiteral("color: #9a9a9a;"));
        return;
    }
    m_deviation->setText(tr("%1 mg from 1 g").arg(locale.toString(deviationMg, 'f', 1)));
    m_magnitude->setStyleSheet(std::abs(deviationMg) <= kToleranceMg ? QStringLiteral("color: #1e7a1e;")
                                                                      : QStringLiteral("color: #8a5a00;"));
}

} // namespace accelnav::ui
