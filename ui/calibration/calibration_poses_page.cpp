#include "ui/calibration/calibration_poses_page.h"

#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/pose_picture.h"

#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace accelnav::ui {

namespace {

const std::array<QString, 6> kAxisLabels{QStringLiteral("x+"), QStringLiteral("x-"), QStringLiteral("y+"),
                                         QStringLiteral("y-"), QStringLiteral("z+"), QStringLiteral("z-")};

} // namespace

CalibrationPosesPage::CalibrationPosesPage(CalibrationWizard& wizard)
    : m_wizard(wizard)
    , m_vector(new QLabel(this))
    , m_orientation(new QLabel(this))
    , m_stillness(new QProgressBar(this))
    , m_hold(new QProgressBar(this))
    , m_messages(new QListWidget(this))
    , m_freePoses(new QLabel(this))
    , m_missing(new QLabel(this))
    , m_retakeChoice(new QComboBox(this))
    , m_retake(new QPushButton(tr("Retake"), this))
    , m_refreshTimer(new QTimer(this))
{
    setTitle(tr("Hold the pointer still in each pose"));
    setSubTitle(tr("Any order. A pose is taken after it has been still for the hold time; keep holding to refine it."));

    auto* layout = new QHBoxLayout(this);
    auto* grid = new QGridLayout;
    grid->setSpacing(6);
    for (std::size_t k = 0; k < kAxisLabels.size(); ++k) {
        m_pictures[k] = new PosePicture(kAxisLabels[k], this);
        grid->addWidget(m_pictures[k], static_cast<int>(k / 3), static_cast<int>(k % 3));
    }
    layout->addLayout(grid, 3);

    auto* side = new QVBoxLayout;
    side->addWidget(buildLiveBox());
    m_freePoses->setWordWrap(true);
    side->addWidget(m_freePoses);
    m_missing->setWordWrap(true);
    m_missing->setStyleSheet(QStringLiteral("color: #555;"));
    side->addWidget(m_missing);
    side->addWidget(new QLabel(tr("Messages"), this));
    m_messages->setWordWrap(true);
    m_messages->setMinimumWidth(260);
    side->addWidget(m_messages, 1);
    auto* retakeRow = new QHBoxLayout;
    retakeRow->addWidget(m_retakeChoice, 1);
    retakeRow->addWidget(m_retake);
    side->addLayout(retakeRow);
    layout->addLayout(side, 2);

    m_retake->setEnabled(false);
    m_retake->setToolTip(tr("Forget the chosen pose and take it again"));
    connect(m_retake, &QPushButton::clicked, this, &CalibrationPosesPage::retake);
    // The live numbers are redrawn at about 12 Hz however fast samples come.
    m_refreshTimer->setSingleShot(true);
    m_refreshTimer->setInterval(80);
    connect(m_refreshTimer, &QTimer::timeout, this, &CalibrationPosesPage::refreshLive);
    connect(&wizard, &CalibrationWizard::samplesProcessed, this, [this] {
        if (!m_refreshTimer->isActive())
            m_refreshTimer->start();
    });
    connect(&wizard, &CalibrationWizard::posesChanged, this, [this] {
        refreshPoses();
        emit completeChanged();
    });
    connect(&wizard, &CalibrationWizard::poseMessage, this, &CalibrationPosesPage::addMessage);
    refreshLive();
    refreshPoses();
}

/// The live reading: the gravity vector, the orientation it is nearest, stillness and hold.
QGroupBox* CalibrationPosesPage::buildLiveBox()
{
    auto* live = new QGroupBox(tr("Now"), this);
    auto* liveLayout = new QVBoxLayout(live);
    QFont mono = m_vector->font();
    mono.setFamily(QStringLiteral("DejaVu Sans Mono"));
    mono.setStyleHint(QFont::Monospace);
    m_vector->setFont(mono);
    m_vector->setObjectName(QStringLiteral("gravityVector"));
    liveLayout->addWidget(m_vector);
    QFont big = m_orientation->font();
    big.setBold(true);
    big.setPointSizeF(big.pointSizeF() * 1.3);
    m_orientation->setFont(big);
    liveLayout->addWidget(m_orientation);
    liveLayout->addWidget(new QLabel(tr("Stillness"), live));
    m_stillness->setRange(0, 100);
    m_stillness->setTextVisible(true);
    liveLayout->addWidget(m_stillness);
    liveLayout->addWidget(new QLabel(tr("Hold"), live));
    m_hold->setRange(0, 100);
    liveLayout->addWidget(m_hold);

    return live;
}

void CalibrationPosesPage::initializePage()
{
    m_messages->clear();
    m_lastRefusedLabel.clear();
    refreshLive();
    refreshPoses();
}

bool CalibrationPosesPage::validatePage()
{
    // A pose still being held ends here, trimmed like any other.
    m_wizard.capture().finish();
    (void)m_wizard.capture().takeEvents();
    m_wizard.refit();
    return m_wizard.posesComplete();
}

bool CalibrationPosesPage::isComplete() const
{
    return m_wizard.posesComplete();
}

QStringList CalibrationPosesPage::messages() const
{
    QStringList texts;
    for (int i = 0; i < m_messages->count(); ++i)
        texts.append(m_messages->item(i)->text());
    return texts;
}

void CalibrationPosesPage::addMessage(const QString& label, const QString& text, bool refusal)
{
    auto* item = new QListWidgetItem((refusal ? QStringLiteral("✗ ") : QStringLiteral("✓ ")) + text);
    item->setForeground(refusal ? QColor(0xb0, 0x1e, 0x1e) : QColor(0x1e, 0x70, 0x1e));
    m_messages->addItem(item);
    while (m_messages->count() > 50)
        delete m_messages->takeItem(0);
    m_messages->scrollToBottom();
    if (refusal) {
        // The tile of the pose concerned shows the reason too.
        m_lastRefusedLabel = label;
        m_lastRefusalText = text;
    } else {
        m_lastRefusedLabel.clear();
    }
    refreshPoses();
}

void CalibrationPosesPage::refreshLive()
{
    const PoseCaptureStatus& st = m_wizard.capture().status();
    const PoseCaptureSettings& settings = m_wizard.capture().settings();
    const QLocale locale;
    if (!st.haveData) {
        m_vector->setText(tr("no samples yet"));
        m_orientation->setText(QStringLiteral("—"));
        m_stillness->setValue(0);
        m_hold->setValue(0);
        return;
    }
    m_vector->setText(tr("x %1 g\ny %2 g\nz %3 g\n|a| %4 g (raw)")
                          .arg(locale.toString(st.meanG.x(), 'f', 3).rightJustified(7),
                               locale.toString(st.meanG.y(), 'f', 3).rightJustified(7),
                               locale.toString(st.meanG.z(), 'f', 3).rightJustified(7),
                               locale.toString(st.magnitudeG, 'f', 3)));
    const bool nearAxis = st.axisAngleDeg <= settings.axisMaxDeg;
    m_orientation->setText(nearAxis ? tr("%1 up, %2° off").arg(displayPoseLabel(st.nearestAxis),
                                                               locale.toString(st.axisAngleDeg, 'f', 1))
                                    : tr("between axes (%1° from %2)")
                                          .arg(locale.toString(st.axisAngleDeg, 'f', 0), displayPoseLabel(st.nearestAxis)));
    // 100 % perfectly still, 50 % at the limit.
    const double stillness = std::clamp(1.0 - st.windowStdMg / (2.0 * settings.stillStdMg), 0.0, 1.0);
    m_stillness->setValue(static_cast<int>(stillness * 100.0));
    m_stillness->setFormat(tr("%1 mg").arg(locale.toString(st.windowStdMg, 'f', 1)));
    m_stillness->setStyleSheet(st.still ? QStringLiteral("QProgressBar::chunk { background: #2ca02c; }")
                                        : QStringLiteral("QProgressBar::chunk { background: #ff7f0e; }"));
    m_hold->setValue(static_cast<int>(st.holdProgress * 100.0));
    m_hold->setFormat(st.holdingLabel.empty() ? QString()
                      : m_wizard.capture().refining() ? tr("%1: refining").arg(displayPoseLabel(st.holdingLabel))
                                                      : tr("%1: %p%").arg(displayPoseLabel(st.holdingLabel)));
    refreshPoses();
}

void CalibrationPosesPage::refreshPoses()
{
    const PoseCapture& capture = m_wizard.capture();
    const PoseCaptureStatus& st = capture.status();
    const bool fitted = m_wizard.posesComplete();
    const QLocale locale;
    for (PosePicture* picture : m_pictures) {
        const std::string label = picture->axisLabel().toStdString();
        const auto pose = std::find_if(capture.poses().begin(), capture.poses().end(),
                                       [&](const dsp::CalibrationPose& p) { return p.label == label; });
        if (pose != capture.poses().end()) {
            picture->setState(PosePicture::State::Captured);
            double residualMg = pose->residualMg;
            for (const dsp::CalibrationPose& p : m_wizard.fit().calibration.poses) {
                if (p.label == label)
                    residualMg = p.residualMg;
            }
            picture->setDetail(fitted ? tr("std %1 mg · residual %2 mg")
                                            .arg(locale.toString(pose->stdMg, 'f', 1), locale.toString(residualMg, 'f', 2))
                                      : tr("std %1 mg · |raw| %2 g")
                                            .arg(locale.toString(pose->stdMg, 'f', 1),
                                                 locale.toString(pose->meanRawG.norm(), 'f', 3)));
        } else if (st.holdingLabel == label) {
            picture->setState(PosePicture::State::Holding);
            picture->setHoldProgress(st.holdProgress);
            picture->setDetail(tr("holding…"));
        } else if (m_lastRefusedLabel == picture->axisLabel()) {
            picture->setState(PosePicture::State::Refused);
            picture->setDetail(m_lastRefusalText);
        } else if (st.haveData && st.nearestAxis == label && st.axisAngleDeg <= capture.settings().axisMaxDeg) {
            picture->setState(PosePicture::State::Current);
            picture->setDetail(tr("hold still"));
        } else {
            picture->setState(PosePicture::State::Waiting);
            picture->setDetail(tr("waiting"));
        }
    }
    int freePoses = 0;
    QStringList captured;
    for (const dsp::CalibrationPose& p : capture.poses()) {
        captured.append(displayPoseLabel(p.label));
        if (p.label.rfind("pose ", 0) == 0)
            ++freePoses;
    }
    const bool full = m_wizard.model() == dsp::CalibrationModel::Full;
    m_freePoses->setVisible(full);
    m_freePoses->setText(tr("Tilted poses: %1 (the full model needs %2 poses in all)")
                             .arg(freePoses)
                             .arg(m_wizard.fitSettings().minFullPoses));
    const QString missing = m_wizard.posesMissingText();
    m_missing->setText(missing.isEmpty() ? tr("All poses taken: press Next to fit the calibration.") : missing);
    if (captured != m_capturedLabels) {
        m_capturedLabels = captured;
        const QString current = m_retakeChoice->currentText();
        m_retakeChoice->clear();
        m_retakeChoice->addItems(captured);
        m_retakeChoice->setCurrentIndex(std::max(0, m_retakeChoice->findText(current)));
        m_retake->setEnabled(!captured.isEmpty());
    }
}

void CalibrationPosesPage::retake()
{
    const int index = m_retakeChoice->currentIndex();
    if (index < 0 || static_cast<std::size_t>(index) >= m_wizard.capture().poses().size())
        return;
    const std::string pose = m_wizard.capture().poses()[static_cast<std::size_t>(index)].label;
    const QString label = displayPoseLabel(pose);
    m_wizard.capture().removePose(pose);
    m_wizard.refit();
    addMessage(QString::fromStdString(pose), tr("%1 removed: hold it again to retake it.").arg(label), false);
    emit m_wizard.posesChanged();
}

} // namespace accelnav::ui
