#include "ui/calibration/calibration_result_page.h"

#include "ui/calibration/calibration_wizard.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QTableWidget>
#include <QToolButton>
#include <QVBoxLayout>

namespace accelnav::ui {

CalibrationResultPage::CalibrationResultPage(CalibrationWizard& wizard)
    : m_wizard(wizard)
    , m_verdict(new QLabel(this))
    , m_parameters(new QLabel(this))
    , m_poses(new QTableWidget(this))
    , m_findings(new QLabel(this))
    , m_path(new QLineEdit(this))
    , m_activate(new QCheckBox(tr("Make it the active calibration"), this))
{
    setTitle(tr("The calibration"));
    setSubTitle(tr("Fitted so that every still pose reads 1 g. Check the verdict, then save it."));
    auto* layout = new QVBoxLayout(this);
    QFont big = m_verdict->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.4);
    m_verdict->setFont(big);
    m_verdict->setObjectName(QStringLiteral("calibrationVerdict"));
    layout->addWidget(m_verdict);

    auto* middle = new QHBoxLayout;
    m_parameters->setTextFormat(Qt::RichText);
    m_parameters->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_parameters->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    middle->addWidget(m_parameters, 2);
    m_poses->setColumnCount(7);
    m_poses->setHorizontalHeaderLabels({tr("Pose"), tr("mean x (g)"), tr("mean y (g)"), tr("mean z (g)"), tr("noise (mg)"),
                                        tr("still (s)"), tr("residual (mg)")});
    m_poses->verticalHeader()->setVisible(false);
    m_poses->verticalHeader()->setDefaultSectionSize(22);
    m_poses->horizontalHeader()->setStretchLastSection(true);
    m_poses->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_poses->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    middle->addWidget(m_poses, 3);
    layout->addLayout(middle, 1);

    m_findings->setWordWrap(true);
    m_findings->setTextFormat(Qt::RichText);
    layout->addWidget(m_findings);

    auto* saveRow = new QHBoxLayout;
    saveRow->addWidget(new QLabel(tr("Save as"), this));
    m_path->setObjectName(QStringLiteral("calibrationSavePath"));
    saveRow->addWidget(m_path, 1);
    auto* browse = new QToolButton(this);
    browse->setText(tr("…"));
    saveRow->addWidget(browse);
    layout->addLayout(saveRow);
    m_activate->setChecked(true);
    layout->addWidget(m_activate);
    setButtonText(QWizard::NextButton, tr("Save and check >"));

    connect(browse, &QToolButton::clicked, this, &CalibrationResultPage::browse);
    connect(m_path, &QLineEdit::textChanged, this, &CalibrationResultPage::completeChanged);
    m_path->setText(wizard.options().savePath);
}

void CalibrationResultPage::initializePage()
{
    m_wizard.refit();
    const dsp::CalibrationFitResult& fit = m_wizard.fit();
    showVerdict(fit);
    m_parameters->setText(parametersHtml(fit));
    fillPoses(fit.calibration);
    showFindings(fit);
    setButtonText(QWizard::NextButton, m_wizard.hasGyro() ? tr("Save and pivot >") : tr("Save and check >"));
    emit completeChanged();
}

int CalibrationResultPage::nextId() const
{
    return m_wizard.hasGyro() ? CalibrationWizard::PivotPageId : CalibrationWizard::CheckPageId;
}

void CalibrationResultPage::showVerdict(const dsp::CalibrationFitResult& fit)
{
    if (fit.verdict.accepted) {
        m_verdict->setText(tr("✓ Accepted — RMS residual %1 mg").arg(QLocale().toString(fit.calibration.residualMg, 'f', 2)));
        m_verdict->setStyleSheet(QStringLiteral("color: #1e7a1e;"));
    } else {
        m_verdict->setText(tr("✗ Refused — go back and retake the poses named below"));
        m_verdict->setStyleSheet(QStringLiteral("color: #b01e1e;"));
    }
}

QString CalibrationResultPage::parametersHtml(const dsp::CalibrationFitResult& fit) const
{
    const dsp::Calibration& c = fit.calibration;
    const QLocale locale;
    auto num = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
    QString html = QStringLiteral("<table cellspacing='4'>");
    auto row = [&](const QString& name, const dsp::Vec3& v, int decimals) {
        html += QStringLiteral("<tr><td><b>%1</b></td><td align='right'>%2</td><td align='right'>%3</td>"
                               "<td align='right'>%4</td></tr>")
                    .arg(name, num(v.x(), decimals), num(v.y(), decimals), num(v.z(), decimals));
    };
    auto line = [&](const QString& name, const QString& value) {
        html += QStringLiteral("<tr><td><b>%1</b></td><td colspan='3'>%2</td></tr>").arg(name, value);
    };
    line(tr("model"), c.model == dsp::CalibrationModel::Full ? tr("full (matrix · (raw − bias))")
                                                             : tr("six-position ((raw − bias) / scale)"));
    html += QStringLiteral("<tr><td></td><td align='right'>x</td><td align='right'>y</td><td align='right'>z</td></tr>");
    row(tr("bias (g)"), c.biasG, 5);
    row(tr("scale (g/g)"), c.scale, 5);
    if (c.model == dsp::CalibrationModel::Full) {
        for (int r = 0; r < 3; ++r)
            row(r == 0 ? tr("matrix") : QString(), c.matrix.row(r).transpose(), 5);
    }
    row(tr("misalignment (°)"), c.misalignmentDeg, 3);
    if (c.gyroBiasDps) {
        // The mean gyro reading over the still poses (dsp/calibration_fit.h), with its σ/√n.
        row(tr("gyro bias (°/s)"), *c.gyroBiasDps, 4);
        row(tr("± (°/s, 1σ)"), fit.fit.gyroBiasStandardErrorDps, 4);
    }
    if (c.gyroScaleError && c.gyroScaleErrorSigma && c.accelRotationDeg && c.accelRotationSigmaDeg) {
        // From the turns between the poses (docs/pipeline.md §3.1): the pivot step's priors.
        row(tr("gyro scale error (%)"), 100.0 * *c.gyroScaleError, 2);
        row(tr("± (%, 1σ)"), 100.0 * *c.gyroScaleErrorSigma, 2);
        row(tr("accelerometer turned from the gyro (°)"), *c.accelRotationDeg, 3);
        row(tr("± (°, 1σ)"), *c.accelRotationSigmaDeg, 3);
    }
    line(tr("RMS residual"), tr("%1 mg").arg(num(c.residualMg, 2)));
    line(tr("poses"), QString::number(fit.fit.posesUsed));
    html += QStringLiteral("</table>");
    return html;
}

void CalibrationResultPage::fillPoses(const dsp::Calibration& c)
{
    const QLocale locale;
    auto num = [&](double v, int decimals) { return locale.toString(v, 'f', decimals); };
    m_poses->setRowCount(static_cast<int>(c.poses.size()));
    for (std::size_t i = 0; i < c.poses.size(); ++i) {
        const dsp::CalibrationPose& p = c.poses[i];
        const int r = static_cast<int>(i);
        const QStringList cells{displayPoseLabel(p.label), num(p.meanRawG.x(), 4), num(p.meanRawG.y(), 4),
                                num(p.meanRawG.z(), 4), num(p.stdMg, 1), num(p.durationS, 1), num(p.residualMg, 2)};
        for (int col = 0; col < cells.size(); ++col) {
            auto* item = new QTableWidgetItem(cells[col]);
            item->setTextAlignment(col == 0 ? Qt::AlignLeft | Qt::AlignVCenter : Qt::AlignRight | Qt::AlignVCenter);
            m_poses->setItem(r, col, item);
        }
    }
}

void CalibrationResultPage::showFindings(const dsp::CalibrationFitResult& fit)
{
    QString findings;
    for (const dsp::Finding& f : fit.verdict.reasons)
        findings += QStringLiteral("<p style='color:#b01e1e'>✗ <b>%1</b>: %2</p>")
                        .arg(CalibrationWizard::issueTitle(f.code), QString::fromStdString(f.message).toHtmlEscaped());
    for (const dsp::Finding& f : fit.verdict.warnings)
        findings += QStringLiteral("<p style='color:#8a5a00'>⚠ <b>%1</b>: %2</p>")
                        .arg(CalibrationWizard::issueTitle(f.code), QString::fromStdString(f.message).toHtmlEscaped());
    m_findings->setText(findings);
    m_findings->setVisible(!findings.isEmpty());
}

bool CalibrationResultPage::isComplete() const
{
    return m_wizard.fit().verdict.accepted && !m_path->text().trimmed().isEmpty();
}

bool CalibrationResultPage::validatePage()
{
    QString error;
    if (!m_wizard.saveCalibration(m_path->text().trimmed(), m_activate->isChecked(), error)) {
        QMessageBox::warning(this, tr("Calibration not saved"), error);
        return false;
    }
    return true;
}

void CalibrationResultPage::setSavePath(const QString& path)
{
    m_path->setText(path);
}

QString CalibrationResultPage::verdictText() const
{
    return m_verdict->text();
}

QString CalibrationResultPage::parametersText() const
{
    return m_parameters->text();
}

void CalibrationResultPage::browse()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the calibration"), m_path->text(),
                                                      tr("Calibrations (*.json);;All files (*)"));
    if (!path.isEmpty())
        m_path->setText(path);
}

} // namespace accelnav::ui
