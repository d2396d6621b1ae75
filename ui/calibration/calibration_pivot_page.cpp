#include "ui/calibration/calibration_pivot_page.h"

#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/pivot_coverage.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QTextDocument>
#include <QTimer>
#include <QVBoxLayout>

namespace accelnav::ui {

CalibrationPivotPage::CalibrationPivotPage(CalibrationWizard& wizard)
    : m_wizard(wizard)
    , m_coverage(new PivotCoverage(this))
    , m_live(new QLabel(this))
    , m_verdict(new QLabel(this))
    , m_numbers(new QLabel(this))
    , m_findings(new QLabel(this))
    , m_fit(new QPushButton(tr("Fit now"), this))
    , m_again(new QPushButton(tr("Start again"), this))
    , m_refreshTimer(new QTimer(this))
{
    setTitle(tr("Pivot about the tip"));
    setSubTitle(tr("Put the tip in a divot and hold the pointer still for 2 s. Then swing it about the tip in "
                   "every direction for 10–20 s, keeping the tip in place, and hold still again: the tip's "
                   "offset is fitted then. You may skip this step."));
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(m_coverage, 3);
    auto* side = new QVBoxLayout;
    auto* legend = new QLabel(tr("Seen from above: the centre is straight up, each ring 15° more lean. "
                                 "The line is the pointer's axis, the green area the directions covered."), this);
    legend->setWordWrap(true);
    legend->setStyleSheet(QStringLiteral("color: #555;"));
    side->addWidget(legend);
    m_live->setObjectName(QStringLiteral("pivotLive"));
    side->addWidget(m_live);
    QFont big = m_verdict->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_verdict->setFont(big);
    m_verdict->setWordWrap(true);
    m_verdict->setObjectName(QStringLiteral("pivotVerdict"));
    side->addWidget(m_verdict);
    m_numbers->setTextFormat(Qt::RichText);
    m_numbers->setTextInteractionFlags(Qt::TextSelectableByMouse);
    side->addWidget(m_numbers);
    m_findings->setTextFormat(Qt::RichText);
    m_findings->setWordWrap(true);
    m_findings->setObjectName(QStringLiteral("pivotFindings"));
    side->addWidget(m_findings);
    side->addStretch(1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_fit);
    buttons->addWidget(m_again);
    buttons->addStretch(1);
    side->addLayout(buttons);
    layout->addLayout(side, 2);

    m_fit->setToolTip(tr("Fit the tip to the pivot recorded so far"));
    m_again->setToolTip(tr("Forget the pivot recorded so far and begin a new one"));
    connect(m_fit, &QPushButton::clicked, this, &CalibrationPivotPage::fitNow);
    connect(m_again, &QPushButton::clicked, this, &CalibrationPivotPage::startAgain);
    // The picture is redrawn at about 12 Hz however fast samples come.
    m_refreshTimer->setSingleShot(true);
    m_refreshTimer->setInterval(80);
    connect(m_refreshTimer, &QTimer::timeout, this, &CalibrationPivotPage::refreshLive);
    connect(&wizard, &CalibrationWizard::samplesProcessed, this, &CalibrationPivotPage::takeSamples);
}

void CalibrationPivotPage::initializePage()
{
    // The accelerometer model and gyro bias just fitted are the fit's calibration.
    m_wizard.pivotCapture().setCalibration(m_wizard.savedCalibration());
    startAgain();
}

int CalibrationPivotPage::nextId() const
{
    return CalibrationWizard::CheckPageId;
}

bool CalibrationPivotPage::validatePage()
{
    if (!m_result || !m_result->accepted)
        return true;   // skipped: the calibration stays as saved
    QString error;
    if (!m_wizard.saveTipOffset(*m_result, error)) {
        QMessageBox::warning(this, tr("Tip offset not saved"), error);
        return false;
    }
    return true;
}

void CalibrationPivotPage::startAgain()
{
    m_wizard.pivotCapture().reset();
    m_result.reset();
    m_fittedAtTurningS = -1.0;
    m_fittedSamples = 0;
    showResult();
    refreshLive();
}

void CalibrationPivotPage::fitNow()
{
    const PivotCapture& capture = m_wizard.pivotCapture();
    fitFirst(capture.recording().size(), capture.lastTurningS());
}

void CalibrationPivotPage::fitFirst(std::size_t samples, double lastTurningS)
{
    const PivotCapture& capture = m_wizard.pivotCapture();
    m_result = capture.fit(samples);
    m_fittedRecording = capture.recordingNumber();
    m_fittedAtTurningS = lastTurningS;
    m_fittedSamples = std::min(samples, capture.recording().size());
    showResult();
}

void CalibrationPivotPage::takeSamples()
{
    if (m_wizard.currentId() != CalibrationWizard::PivotPageId)
        return;
    const PivotCapture& capture = m_wizard.pivotCapture();
    // The source started over (its time ran backwards): the result shown was of another recording.
    if (m_result && capture.recordingNumber() != m_fittedRecording) {
        m_result.reset();
        m_fittedAtTurningS = -1.0;
        showResult();
    }
    // A sweep that has come to rest is fitted once; swinging again makes a new one.
    if (const auto& ended = capture.endedSweep(); ended && ended->lastTurningS != m_fittedAtTurningS)
        fitFirst(ended->samples, ended->lastTurningS);
    if (!m_refreshTimer->isActive())
        m_refreshTimer->start();
}

void CalibrationPivotPage::refreshLive()
{
    const PivotCapture& capture = m_wizard.pivotCapture();
    m_coverage->setDirections(capture.axisDirections());
    const QLocale locale;
    QString text = tr("Turning %1 s · the axis up to %2° from the start · %3 of %4 directions")
                       .arg(locale.toString(capture.turningS(), 'f', 1), locale.toString(capture.largestLeanDeg(), 'f', 0))
                       .arg(m_coverage->coveredSectors())
                       .arg(PivotCoverage::kSectors);
    if (capture.full())
        text += QLatin1Char('\n') + tr("The recording is full: fit it or start again.");
    m_live->setText(text);
    m_fit->setEnabled(!capture.recording().empty());
}

void CalibrationPivotPage::showResult()
{
    if (!m_result) {
        m_verdict->setText(tr("Waiting for the pivot…"));
        m_verdict->setStyleSheet(QStringLiteral("color: #555;"));
        m_numbers->clear();
        m_findings->clear();
        updateNextButton();
        return;
    }
    const QLocale locale;
    if (m_result->accepted) {
        m_verdict->setText(tr("✓ Tip fitted — %1 cm from the sensor, residual %2 mm")
                               .arg(locale.toString(m_result->tipOffsetCm.norm(), 'f', 2),
                                    locale.toString(m_result->residualMm, 'f', 2)));
        m_verdict->setStyleSheet(QStringLiteral("color: #1e7a1e;"));
    } else {
        m_verdict->setText(tr("✗ Refused — pivot again as said below, or skip this step"));
        m_verdict->setStyleSheet(QStringLiteral("color: #b01e1e;"));
    }
    m_numbers->setText(resultHtml(*m_result));
    m_findings->setText(findingsHtml(*m_result));
    updateNextButton();
}

QString CalibrationPivotPage::resultHtml(const dsp::PivotCalibrationResult& fit) const
{
    const QLocale locale;
    auto num = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
    auto row = [&](const QString& name, const dsp::Vec3& v, int decimals) {
        return QStringLiteral("<tr><td><b>%1</b></td><td align='right'>%2</td><td align='right'>%3</td>"
                              "<td align='right'>%4</td></tr>")
            .arg(name, num(v.x(), decimals), num(v.y(), decimals), num(v.z(), decimals));
    };
    auto line = [&](const QString& name, const QString& value) {
        return QStringLiteral("<tr><td><b>%1</b></td><td colspan='3'>%2</td></tr>").arg(name, value);
    };
    QString html = QStringLiteral("<table cellspacing='4'>");
    // A refused fit's numbers would only mislead: the sweep alone says what was recorded.
    if (fit.accepted) {
        html += QStringLiteral("<tr><td></td><td align='right'>x</td><td align='right'>y</td><td align='right'>z</td></tr>");
        html += row(tr("tip offset (cm)"), fit.tipOffsetCm, 2);
        html += row(tr("1σ (mm)"), fit.tipOffsetSigmaMm, 2);
        // Saved with the tip; preset imu applies them to every reading.
        html += row(tr("gyro scale error (%)"), 100.0 * fit.gyroScaleError, 2);
        html += row(tr("accelerometer turned from the gyro (°)"), fit.accelRotationDeg, 2);
        html += line(tr("distance"), tr("%1 cm").arg(num(fit.tipOffsetCm.norm(), 2)));
        html += line(tr("residual"), tr("%1 mm").arg(num(fit.residualMm, 2)));
    }
    html += line(tr("sweep"), tr("%1° at most, %2 s turning").arg(num(fit.sweptDeg, 0), num(fit.movingS, 1)));
    html += QStringLiteral("</table>");
    return html;
}

QString CalibrationPivotPage::findingsHtml(const dsp::PivotCalibrationResult& fit) const
{
    QString html;
    for (const dsp::Finding& f : fit.reasons)
        html += QStringLiteral("<p><span style='color:#b01e1e'>✗ <b>%1</b>: %2</span><br/>%3</p>")
                    .arg(CalibrationWizard::issueTitle(f.code), QString::fromStdString(f.message).toHtmlEscaped(),
                         advice(f.code).toHtmlEscaped());
    for (const dsp::Finding& f : fit.warnings)
        html += QStringLiteral("<p style='color:#8a5a00'>⚠ <b>%1</b>: %2</p>")
                    .arg(CalibrationWizard::issueTitle(f.code), QString::fromStdString(f.message).toHtmlEscaped());
    return html;
}

void CalibrationPivotPage::updateNextButton()
{
    setButtonText(QWizard::NextButton, m_result && m_result->accepted ? tr("Save the tip and check >") : tr("Skip >"));
}

QString CalibrationPivotPage::verdictText() const
{
    return m_verdict->text();
}

QString CalibrationPivotPage::findingsText() const
{
    QTextDocument document;
    document.setHtml(m_findings->text());
    return document.toPlainText();
}

QString CalibrationPivotPage::advice(dsp::FindingCode code)
{
    using C = dsp::FindingCode;
    switch (code) {
    case C::PivotSingleAxis:
        return tr("Swing the pointer in every direction about the tip, not only back and forth.");
    case C::PivotSweepTooSmall:
        return tr("Swing it further from where it started, keeping the tip in the divot.");
    case C::PivotTooFewSamples:
        return tr("Hold still for 2 s first, then swing for longer: 10 to 20 s.");
    case C::PivotNoGyro:
        return tr("This pointer has no gyroscope: its tip offset cannot be fitted.");
    default: break;
    }
    return {};
}

} // namespace accelnav::ui
