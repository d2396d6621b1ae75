#include "ui/calibration/calibration_intro_page.h"

#include "ui/calibration/calibration_wizard.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace accelnav::ui {

CalibrationIntroPage::CalibrationIntroPage(CalibrationWizard& wizard)
    : m_wizard(wizard)
    , m_sixPosition(new QRadioButton(tr("Six-position (seed §2.2.3): bias and scale per axis from the six axis poses"), this))
    , m_full(new QRadioButton(tr("Full model: bias, scale and cross-axis misalignment; nine or more poses, the six axes "
                                 "and tilted ones between them"),
                              this))
    , m_holdS(new QDoubleSpinBox(this))
    , m_feed(new QLabel(this))
{
    setTitle(tr("Calibrate the accelerometer"));
    setSubTitle(tr("Gravity is the reference: held still, the sensor must read exactly 1 g."));
    auto* layout = new QVBoxLayout(this);
    auto* text = new QLabel(
        tr("<p>You will hold the pointer still in six orientations, each with one axis of the sensor straight up "
           "(x+, x−, y+, y−, z+, z−), in any order. Rest it against a firm surface such as a box or the edge of a "
           "table: the pose is recognised by itself and taken once it has been still for the hold time.</p>"
           "<p>Then the wizard fits the calibration, shows its residual and verdict, saves it and makes it the "
           "active calibration, and finally lets you check that the pointer reads 1 g in any orientation.</p>"
           "<p>The calibration works on raw readings: the active calibration is not applied while calibrating.</p>"),
        this);
    text->setWordWrap(true);
    layout->addWidget(text);

    auto* modelBox = new QGroupBox(tr("Model"), this);
    auto* modelLayout = new QVBoxLayout(modelBox);
    m_sixPosition->setObjectName(QStringLiteral("modelSixPosition"));
    m_full->setObjectName(QStringLiteral("modelFull"));
    modelLayout->addWidget(m_sixPosition);
    modelLayout->addWidget(m_full);
    layout->addWidget(modelBox);

    auto* form = new QFormLayout;
    m_holdS->setRange(0.5, 10.0);
    m_holdS->setSingleStep(0.5);
    m_holdS->setDecimals(1);
    m_holdS->setSuffix(tr(" s"));
    m_holdS->setMaximumWidth(120);
    form->addRow(tr("Hold each pose still for"), m_holdS);
    form->addRow(tr("Samples from"), m_feed);
    layout->addLayout(form);

    if (wizard.options().offerReplay) {
        auto* replay = new QPushButton(tr("Replay a calibration recording…"), this);
        replay->setToolTip(tr("No pointer at hand: replay a recorded calibration session as the source"));
        layout->addWidget(replay, 0, Qt::AlignLeft);
        connect(replay, &QPushButton::clicked, this, &CalibrationIntroPage::chooseReplay);
    }
    layout->addStretch();
    connect(&wizard, &CalibrationWizard::samplesProcessed, this, [this] {
        if (!m_sawSamples) {
            m_sawSamples = true;
            showFeed();
        }
    });
}

void CalibrationIntroPage::initializePage()
{
    const bool full = m_wizard.model() == dsp::CalibrationModel::Full;
    m_full->setChecked(full);
    m_sixPosition->setChecked(!full);
    m_holdS->setValue(m_wizard.capture().settings().holdS);
    showFeed();
}

bool CalibrationIntroPage::validatePage()
{
    m_wizard.configure(m_full->isChecked() ? dsp::CalibrationModel::Full : dsp::CalibrationModel::SixPosition,
                       m_holdS->value());
    return true;
}

void CalibrationIntroPage::setFullModel(bool full)
{
    m_full->setChecked(full);
    m_sixPosition->setChecked(!full);
}

void CalibrationIntroPage::setHoldS(double holdS)
{
    m_holdS->setValue(holdS);
}

void CalibrationIntroPage::chooseReplay()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Replay a calibration recording"), QString(),
                                                      tr("Sessions (*.csv);;All files (*)"));
    if (!path.isEmpty())
        emit m_wizard.replayRequested(path);
}

void CalibrationIntroPage::showFeed()
{
    const QString device = m_wizard.options().deviceName.isEmpty() ? tr("an unknown device") : m_wizard.options().deviceName;
    m_feed->setText(m_sawSamples ? tr("%1 — receiving").arg(device)
                                 : tr("%1 — no samples yet: connect a source in the main window").arg(device));
}

} // namespace accelnav::ui
