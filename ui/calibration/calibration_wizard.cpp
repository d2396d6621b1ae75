#include "ui/calibration/calibration_wizard.h"

#include "io/calibration_file.h"
#include "ui/calibration/calibration_check_page.h"
#include "ui/calibration/calibration_intro_page.h"
#include "ui/calibration/calibration_pivot_page.h"
#include "ui/calibration/calibration_poses_page.h"
#include "ui/calibration/calibration_result_page.h"
#include "ui/calibration/raw_sample_feed.h"

#include <QDateTime>
#include <QLocale>

#include <algorithm>
#include <array>
#include <cmath>

namespace accelnav::ui {

namespace {

const std::array<const char*, 6> kAxisLabels{"x+", "x-", "y+", "y-", "z+", "z-"};

} // namespace

QString displayPoseLabel(const std::string& label)
{
    QString text = QString::fromStdString(label);
    if (text.size() == 2 && text.endsWith(QLatin1Char('-')))
        text[1] = QChar(0x2212);
    return text;
}

CalibrationWizard::CalibrationWizard(RawSampleFeed& feed, const CalibrationWizardOptions& options, QWidget* parent)
    : QWizard(parent)
    , m_feed(feed)
    , m_options(options)
    , m_introPage(new CalibrationIntroPage(*this))
    , m_posesPage(new CalibrationPosesPage(*this))
    , m_resultPage(new CalibrationResultPage(*this))
    , m_pivotPage(new CalibrationPivotPage(*this))
    , m_checkPage(new CalibrationCheckPage(*this))
{
    setWindowTitle(tr("Calibration wizard"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage);
    setOption(QWizard::NoCancelButtonOnLastPage);
    setButtonText(QWizard::NextButton, tr("Next >"));
    setButtonText(QWizard::BackButton, tr("< Back"));
    setButtonText(QWizard::CancelButton, tr("Cancel"));
    setButtonText(QWizard::FinishButton, tr("Finish"));
    setPage(IntroPageId, m_introPage);
    setPage(PosesPageId, m_posesPage);
    setPage(ResultPageId, m_resultPage);
    setPage(PivotPageId, m_pivotPage);
    setPage(CheckPageId, m_checkPage);
    setStartId(IntroPageId);
    m_capture.setSettings({});
    m_model = dsp::CalibrationModel::Identity;   // so that configure() applies the options
    configure(options.model, options.holdS);
    connect(&m_feed, &RawSampleFeed::samplesArrived, this, &CalibrationWizard::takeSamples);
    connect(this, &QWizard::currentIdChanged, this, &CalibrationWizard::notePage);
    resize(1000, 700);
}

CalibrationWizard::~CalibrationWizard() = default;

void CalibrationWizard::configure(dsp::CalibrationModel model, double holdS)
{
    if (model == dsp::CalibrationModel::Identity)
        model = dsp::CalibrationModel::SixPosition;
    const bool changed = model != m_model || std::abs(holdS - m_capture.settings().holdS) > 1e-9;
    m_model = model;
    m_fitSettings.model = model;
    if (!changed)
        return;
    // The capture judges poses as the command line's still-pose detector does.
    PoseCaptureSettings s;
    s.holdS = holdS;
    s.axisMaxDeg = m_fitSettings.detector.axisPoseMaxDeg;
    s.guardS = m_fitSettings.detector.guardS;
    s.gravityG = m_fitSettings.gravityG;
    s.freePoses = model == dsp::CalibrationModel::Full;
    s.unquantisedMean = model == dsp::CalibrationModel::Full && m_fitSettings.unquantisedMeansForFull;
    m_capture.setSettings(s);
    m_capture.reset();
    refit();
    emit posesChanged();
    emit captureConfigured(holdS);
}

bool CalibrationWizard::posesComplete() const
{
    if (m_model == dsp::CalibrationModel::Full)
        return static_cast<int>(m_capture.poses().size()) >= m_fitSettings.minFullPoses;
    for (const char* label : kAxisLabels) {
        if (!m_capture.hasPose(label))
            return false;
    }
    return true;
}

QString CalibrationWizard::posesMissingText() const
{
    if (m_model == dsp::CalibrationModel::Full) {
        const int have = static_cast<int>(m_capture.poses().size());
        if (have >= m_fitSettings.minFullPoses)
            return {};
        return tr("%1 of %2 poses: add tilted poses between the axes too").arg(have).arg(m_fitSettings.minFullPoses);
    }
    QStringList missing;
    for (const char* label : kAxisLabels) {
        if (!m_capture.hasPose(label))
            missing.append(displayPoseLabel(label));
    }
    return missing.isEmpty() ? QString() : tr("still to take: %1").arg(missing.join(QStringLiteral(", ")));
}

void CalibrationWizard::refit()
{
    m_fit = dsp::fitCalibration(m_capture.poses(), m_fitSettings);
    // A 6-axis pointer: the still poses' mean gyro reading is the gyro bias, as
    // fitCalibrationFromRecording gives it to `accelnav-cli calibrate`.
    if (const std::optional<dsp::GyroBiasEstimate> gyro = m_capture.gyroBias()) {
        m_fit.calibration.gyroBiasDps = gyro->biasDps;
        m_fit.fit.gyroBiasStandardErrorDps = gyro->standardErrorDps;
        m_fit.fit.gyroSamples = gyro->samples;
        // And, from the turns between the still poses of the stream, found as `calibrate`
        // finds them (the capture's holds are judged more loosely, and a turn's first
        // moments would read as a scale error), the gyro's scale and the accelerometer's
        // rotation from it, which the pivot step takes as its priors (docs/pipeline.md §3.1).
        // Not while a pose is still averaging: the refits every 0.5 s of a hold would run the
        // detector over the whole stream each time, and nothing shows the alignment then.
        if (!m_capture.refining()) {
            const std::span<const dsp::Sample> stream = m_capture.gyroStream();
            dsp::StillPoseDetector detector(m_fitSettings.detector);
            dsp::addGyroAlignment(stream, detector.process(stream), m_fit);
        }
    }
    m_posesAtLastFit = m_capture.poses().size();
}

bool CalibrationWizard::saveCalibration(const QString& path, bool activate, QString& error)
{
    if (!m_fit.verdict.accepted) {
        error = tr("The calibration was refused; it cannot be saved.");
        return false;
    }
    dsp::Calibration c = m_fit.calibration;
    c.created = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    c.device = m_options.deviceName.toStdString();
    c.rangeG = m_options.rangeG > 0.0 ? m_options.rangeG : 2.0;
    c.resolutionMode = m_options.resolutionMode.toStdString();
    c.sensorIndex = m_options.sensorIndex;
    if (const auto failure = io::writeCalibration(path.toStdString(), c)) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    m_saved = c;
    m_savedPath = path;
    m_savedActivate = activate;
    emit calibrationSaved(c, path, activate);
    return true;
}

bool CalibrationWizard::saveTipOffset(const dsp::PivotCalibrationResult& pivot, QString& error)
{
    if (!pivot.accepted || m_savedPath.isEmpty()) {
        error = tr("The pivot was refused, or no calibration was saved; the tip offset cannot be saved.");
        return false;
    }
    const dsp::Calibration c = dsp::withPivotResult(m_saved, pivot);
    if (const auto failure = io::writeCalibration(m_savedPath.toStdString(), c)) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    m_saved = c;
    emit calibrationSaved(c, m_savedPath, m_savedActivate);
    return true;
}

void CalibrationWizard::done(int result)
{
    notePage(-1);
    QWizard::done(result);
}

void CalibrationWizard::notePage(int id)
{
    const bool pivot = id == PivotPageId;
    if (pivot == m_pivotActive)
        return;
    m_pivotActive = pivot;
    emit pivotStepActive(pivot);
}

void CalibrationWizard::takeSamples(const std::vector<dsp::Sample>& samples)
{
    if (samples.empty())
        return;
    // Poses are taken only on the poses page and the pivot only on its page, so nothing
    // is captured while the user reads.
    if (currentId() == PosesPageId)
        takePoseSamples(samples);
    else if (currentId() == PivotPageId)
        m_pivot.push(samples);
    emit samplesProcessed(samples);
}

void CalibrationWizard::takePoseSamples(const std::vector<dsp::Sample>& samples)
{
    m_capture.push(samples);
    const std::vector<PoseEvent> events = m_capture.takeEvents();
    for (const PoseEvent& e : events) {
        const auto pose = std::find_if(m_capture.poses().begin(), m_capture.poses().end(),
                                       [&](const dsp::CalibrationPose& p) { return p.label == e.label; });
        emit poseMessage(QString::fromStdString(e.label),
                         describe(e, m_capture.settings(), pose != m_capture.poses().end() ? &*pose : nullptr),
                         e.kind == PoseEvent::Kind::Refused);
    }
    const double nowS = samples.back().tS;
    const bool changed = m_capture.poses().size() != m_posesAtLastFit
        || std::any_of(events.begin(), events.end(), [](const PoseEvent& e) { return e.kind != PoseEvent::Kind::Refused; });
    if (changed || (m_capture.refining() && nowS - m_lastRefitS >= 0.5)) {
        refit();
        m_lastRefitS = nowS;
        emit posesChanged();
    }
}

QString CalibrationWizard::describe(const PoseEvent& event, const PoseCaptureSettings& settings,
                                   const dsp::CalibrationPose* pose)
{
    const QLocale locale;
    const QString label = displayPoseLabel(event.label);
    switch (event.kind) {
    case PoseEvent::Kind::Captured:
        return tr("%1 captured. Keep still to refine it, or turn to the next pose.").arg(label);
    case PoseEvent::Kind::Finalised:
        if (pose != nullptr)
            return tr("%1 done: %2 s still, %3 mg noise.")
                .arg(label, locale.toString(pose->durationS, 'f', 1), locale.toString(pose->stdMg, 'f', 1));
        return tr("%1 done.").arg(label);
    case PoseEvent::Kind::Refused:
        break;
    }
    switch (event.refusal) {
    case PoseRefusal::Moving:
        return tr("%1 refused: the pointer is moving (%2 mg, at most %3 mg). Rest it against something firm.")
            .arg(label, locale.toString(event.valueMg, 'f', 1), locale.toString(settings.stillStdMg, 'f', 0));
    case PoseRefusal::Drifting:
        return tr("%1 refused: the orientation drifted by %2° while held (at most %3°).")
            .arg(label, locale.toString(event.valueDeg, 'f', 1), locale.toString(settings.driftDeg, 'f', 1));
    case PoseRefusal::Duplicate:
        return tr("%1 is captured already: turn to a pose not yet taken, or retake it.").arg(label);
    case PoseRefusal::NotNearAxis:
        return tr("Not a calibration pose: %1° from %2 (at most %3°). Put one axis straight up.")
            .arg(locale.toString(event.valueDeg, 'f', 0), label, locale.toString(settings.axisMaxDeg, 'f', 0));
    }
    return {};
}

QString CalibrationWizard::issueTitle(dsp::FindingCode issue)
{
    using I = dsp::FindingCode;
    switch (issue) {
    case I::NoPoses: return tr("No poses");
    case I::UnsupportedModel: return tr("Unsupported model");
    case I::InvalidPose: return tr("Invalid pose");
    case I::MissingPose: return tr("Missing pose");
    case I::TooFewPoses: return tr("Too few poses");
    case I::PoorlyConditioned: return tr("Poses too alike");
    case I::DidNotConverge: return tr("Fit did not converge");
    case I::PoseNotStill: return tr("Pose not still");
    case I::AxisInverted: return tr("Axis inverted");
    case I::ImplausibleScale: return tr("Implausible scale");
    case I::ResidualTooLarge: return tr("Residual too large");
    case I::PoseFarFromAxis: return tr("Pose far from its axis");
    case I::LowRedundancy: return tr("Few spare poses");
    case I::DuplicatePose: return tr("Repeated pose");
    case I::DetectionWarning: return tr("Detection");
    case I::GyroAlignmentNotFitted: return tr("Gyro alignment not fitted");
    case I::PivotTooFewSamples: return tr("Too short a pivot");
    case I::PivotSingleAxis: return tr("Turned about one axis only");
    case I::PivotSweepTooSmall: return tr("Sweep too small");
    case I::PivotNoGyro: return tr("No gyroscope");
    case I::PivotPartialCalibration: return tr("Accelerometer partly calibrated");
    default: break;   // an issue newer than this console: its stable code
    }
    return QString::fromLatin1(dsp::toString(issue));
}

} // namespace accelnav::ui
