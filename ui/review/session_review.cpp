#include "ui/review/session_review.h"

#include "io/calibration_file.h"
#include "io/result_file.h"
#include "ui/app_icon.h"
#include "ui/app_settings.h"
#include "ui/review/imu_review_panel.h"
#include "ui/review/review_figures.h"
#include "ui/widgets/enum_combo.h"
#include "ui/widgets/file_choosers.h"
#include "ui/widgets/stroke_table_model.h"
#include "ui/widgets/trajectory_view.h"

#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressDialog>
#include <QScrollArea>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include <cmath>
#include <utility>

namespace accelnav::ui {

namespace {

constexpr int kPresetDefault = -1;   ///< combo data: "as the preset says"

template <typename Enum>
std::optional<Enum> comboChoice(const QComboBox* combo)
{
    const int value = combo->currentData().toInt();
    if (value == kPresetDefault)
        return std::nullopt;
    return static_cast<Enum>(value);
}

template <typename Enum>
void setComboChoice(QComboBox* combo, const std::optional<Enum>& value)
{
    const int data = value ? static_cast<int>(*value) : kPresetDefault;
    combo->setCurrentIndex(std::max(0, combo->findData(data)));
}

/// The preset's name as the combo shows it.
QString presetLabel(dsp::Preset preset)
{
    switch (preset) {
    case dsp::Preset::Thesis: return SessionReviewWindow::tr("thesis");
    case dsp::Preset::Improved: return SessionReviewWindow::tr("improved");
    case dsp::Preset::Imu: return SessionReviewWindow::tr("imu");
    }
    return SessionReviewWindow::tr("improved");
}

} // namespace

SessionReviewWindow::SessionReviewWindow(AppSettings& settings, QWidget* parent)
    : QMainWindow(parent)
    , m_settings(settings)
    , m_job(new ReviewJob(this))
    , m_model(new StrokeTableModel(this))
    , m_table(new QTableView(this))
    , m_figures(new ReviewFigures(this))
    , m_imuPanel(new ImuReviewPanel(this))
    , m_summary(new QLabel(this))
    , m_calibrationLabel(new QLabel(this))
    , m_preset(new QComboBox(this))
    , m_integrator(new QComboBox(this))
    , m_segmentation(new QComboBox(this))
    , m_zvc(new QComboBox(this))
{
    setWindowTitle(tr("accelnav — session review"));
    setWindowIcon(appIcon());
    setAttribute(Qt::WA_DeleteOnClose, false);
    buildToolBar();

    auto* left = new QWidget(this);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(4, 4, 4, 4);
    m_summary->setWordWrap(true);
    m_summary->setTextFormat(Qt::RichText);
    m_summary->setObjectName(QStringLiteral("reviewSummary"));
    leftLayout->addWidget(m_summary);
    m_table->setModel(m_model);
    configureStrokeView(*m_table);
    m_table->setColumnHidden(StrokeTableModel::Previous, true);
    m_table->setColumnHidden(StrokeTableModel::Difference, true);
    leftLayout->addWidget(m_table, 1);

    auto* scroll = new QScrollArea(this);
    scroll->setWidget(m_figures);
    scroll->setWidgetResizable(true);
    m_views = new QStackedWidget(this);
    m_views->addWidget(scroll);
    m_views->addWidget(m_imuPanel);
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(left);
    splitter->addWidget(m_views);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 5);
    splitter->setSizes({600, 900});
    setCentralWidget(splitter);
    statusBar()->addPermanentWidget(m_calibrationLabel);
    resize(1500, 900);
    const QByteArray geometry = m_settings.windowGeometry(QStringLiteral("review"));
    if (!geometry.isEmpty())
        restoreGeometry(geometry);

    connect(m_model, &StrokeTableModel::comparisonChanged, this, [this](bool has) {
        m_table->setColumnHidden(StrokeTableModel::Previous, !has);
        m_table->setColumnHidden(StrokeTableModel::Difference, !has);
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid())
                    selectStroke(current.row());
            });
    connect(m_job, &ReviewJob::progressChanged, this, &SessionReviewWindow::showProgress);
    connect(m_job, &ReviewJob::loaded, this, &SessionReviewWindow::takeSession);
    connect(m_job, &ReviewJob::finished, this, &SessionReviewWindow::takeRun);
    connect(m_job, &ReviewJob::failed, this, [this](const QString& message) {
        jobEnded();
        statusBar()->showMessage(message);
        emit loadFailed(message);
        if (isVisible())
            QMessageBox::warning(this, tr("Session not read"), message);
    });
    connect(m_job, &ReviewJob::cancelled, this, [this] {
        jobEnded();
        statusBar()->showMessage(tr("Cancelled"), 5000);
        if (m_rerunPending && m_session)
            startRun();
    });
    setCalibration({}, {});
    m_calibrationChosen = false;
    refreshSummary();
}

SessionReviewWindow::~SessionReviewWindow() = default;

void SessionReviewWindow::buildToolBar()
{
    QToolBar* bar = addToolBar(tr("Review"));
    bar->setObjectName(QStringLiteral("reviewToolBar"));
    bar->setMovable(false);
    bar->addAction(tr("Open session…"), this, &SessionReviewWindow::chooseSession);
    bar->addAction(tr("Calibration…"), this, &SessionReviewWindow::chooseCalibration);
    bar->addSeparator();
    bar->addWidget(new QLabel(tr(" Preset "), bar));
    addEnumItems<dsp::Preset>(*m_preset, presetLabel);
    m_preset->setObjectName(QStringLiteral("reviewPreset"));
    m_preset->setToolTip(tr("thesis: the seed's pipeline as printed; improved: what the benchmark shows is better; "
                            "imu: the error-state filter of a pointer with a gyroscope (sessions with gyro columns)"));
    offerImu(false);
    bar->addWidget(m_preset);
    bar->addWidget(new QLabel(tr(" Integrator "), bar));
    m_integrator->addItem(tr("preset's"), kPresetDefault);
    addEnumItems<dsp::IntegratorKind>(*m_integrator);
    bar->addWidget(m_integrator);
    bar->addWidget(new QLabel(tr(" Segmentation "), bar));
    m_segmentation->addItem(tr("preset's"), kPresetDefault);
    addEnumItems<dsp::SegmentationMode>(*m_segmentation);
    bar->addWidget(m_segmentation);
    bar->addWidget(new QLabel(tr(" ZVC "), bar));
    m_zvc->addItem(tr("preset's"), kPresetDefault);
    addEnumItems<dsp::ZvcMode>(*m_zvc);
    bar->addWidget(m_zvc);
    bar->addSeparator();
    bar->addAction(tr("Export results…"), this, &SessionReviewWindow::chooseExportResults);
    bar->addAction(tr("Export figures…"), this, &SessionReviewWindow::chooseExportFigures);
    for (QComboBox* combo : {m_preset, m_integrator, m_segmentation, m_zvc})
        connect(combo, &QComboBox::currentIndexChanged, this, &SessionReviewWindow::choiceChanged);
}

ReviewChoice SessionReviewWindow::choice() const
{
    ReviewChoice c;
    c.preset = static_cast<dsp::Preset>(m_preset->currentData().toInt());
    c.integrator = comboChoice<dsp::IntegratorKind>(m_integrator);
    c.segmentation = comboChoice<dsp::SegmentationMode>(m_segmentation);
    c.zvc = comboChoice<dsp::ZvcMode>(m_zvc);
    return c;
}

void SessionReviewWindow::setChoice(const ReviewChoice& c)
{
    showChoice(c);
    choiceChanged();
}

void SessionReviewWindow::offerImu(bool offered)
{
    // docs/pipeline.md §14: preset imu reads the gyro columns, so only a session with them offers it.
    const int at = m_preset->findData(static_cast<int>(dsp::Preset::Imu));
    const bool settingBefore = std::exchange(m_settingChoice, true);   // the run that follows shows its own choice
    if (offered && at < 0)
        m_preset->addItem(presetLabel(dsp::Preset::Imu), static_cast<int>(dsp::Preset::Imu));
    else if (!offered && at >= 0)
        m_preset->removeItem(at);
    m_settingChoice = settingBefore;
}

void SessionReviewWindow::showChoice(const ReviewChoice& c)
{
    const bool settingBefore = std::exchange(m_settingChoice, true);
    m_preset->setCurrentIndex(std::max(0, m_preset->findData(static_cast<int>(c.preset))));
    setComboChoice(m_integrator, c.integrator);
    setComboChoice(m_segmentation, c.segmentation);
    setComboChoice(m_zvc, c.zvc);
    // Preset imu has no integrator, segmentation or ZVC to choose (docs/pipeline.md §14).
    for (QComboBox* combo : {m_integrator, m_segmentation, m_zvc})
        combo->setEnabled(c.preset != dsp::Preset::Imu);
    m_settingChoice = settingBefore;
}

bool SessionReviewWindow::isBusy() const
{
    return m_job->busy();
}

void SessionReviewWindow::openSession(const QString& path)
{
    // A calibration.json beside the session is the one it was recorded with, unless one
    // was chosen: the demo data and accelnav-cli simulate write them that way.
    if (!m_calibrationChosen)
        takeCalibrationBeside(path);
    m_session.reset();
    m_run.reset();
    m_previous.reset();
    m_selected = -1;
    m_model->clearComparison();
    m_model->clear();
    m_figures->clear();
    m_rerunPending = false;
    m_settings.setSessionDirectory(QFileInfo(path).absolutePath());
    setWindowTitle(tr("accelnav — %1").arg(QFileInfo(path).fileName()));
    refreshSummary();
    m_job->load(path, choice(), m_calibration);
    if (m_progress)
        m_progress->deleteLater();
    m_progress = new QProgressDialog(tr("Reading the session…"), tr("Cancel"), 0, 1000, this);
    m_progress->setWindowModality(Qt::WindowModal);
    m_progress->setMinimumDuration(400);
    m_progress->setAutoClose(false);
    m_progress->setAutoReset(false);
    m_progress->setValue(0);
    connect(m_progress, &QProgressDialog::canceled, m_job, &ReviewJob::cancel);
}

void SessionReviewWindow::takeCalibrationBeside(const QString& sessionPath)
{
    const QString beside = QFileInfo(sessionPath).dir().filePath(QStringLiteral("calibration.json"));
    m_calibration = {};
    m_calibrationPath.clear();
    m_calibrationProblem.clear();
    if (!QFileInfo::exists(beside))
        return;
    dsp::Calibration found;
    if (const auto failure = io::readCalibration(beside.toStdString(), found)) {
        // Said in the summary and the status line: strokes without it read raw lengths.
        m_calibrationProblem = tr("not used (raw readings taken as calibrated): %1").arg(QString::fromStdString(failure->toString()));
        return;
    }
    m_calibration = found;
    m_calibrationPath = beside;
}

void SessionReviewWindow::setCalibration(const dsp::Calibration& calibration, const QString& path)
{
    m_calibration = calibration;
    m_calibrationPath = path;
    m_calibrationChosen = true;
    m_calibrationProblem.clear();
    refreshSummary();
    if (m_session)
        choiceChanged();
}

void SessionReviewWindow::choiceChanged()
{
    if (m_settingChoice)
        return;
    showChoice(choice());
    if (!m_session)
        return;
    if (m_job->busy()) {
        m_rerunPending = true;   // after the run in progress
        return;
    }
    startRun();
}

void SessionReviewWindow::startRun()
{
    m_rerunPending = false;
    statusBar()->showMessage(tr("Running %1…").arg(choice().label()));
    m_job->run(m_session, choice(), m_calibration);
}

void SessionReviewWindow::showProgress(double fraction, const QString& stage)
{
    if (!m_progress)
        return;
    m_progress->setLabelText(stage);
    m_progress->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0));
}

void SessionReviewWindow::takeSession(std::shared_ptr<const ReviewSession> session)
{
    m_session = std::move(session);
    offerImu(m_session->hasGyro);
    emit sessionLoaded();
}

void SessionReviewWindow::takeRun(std::shared_ptr<const ReviewRun> run)
{
    jobEnded();
    const int keepRow = m_selected;
    if (m_run)
        m_previous = m_run;
    m_run = std::move(run);
    // A newly opened session may have started on another preset than the one shown (ReviewChoice::forSession).
    if (!m_rerunPending)
        showChoice(m_run->choice);
    m_model->setStrokes(m_run->strokes);
    if (m_previous)
        m_model->setComparison(m_previous->strokes, m_previous->choice.label());
    QStringList warnings;
    if (!m_calibrationProblem.isEmpty())
        warnings.append(tr("Calibration: %1").arg(m_calibrationProblem));
    for (const std::string& w : m_run->warnings)
        warnings.append(QString::fromStdString(w));
    statusBar()->showMessage(warnings.isEmpty()
                                 ? tr("%1: %n stroke(s) in %2 s", nullptr, static_cast<int>(m_run->strokes.size()))
                                       .arg(m_run->choice.label(), QLocale().toString(m_run->elapsedS, 'f', 2))
                                 : warnings.join(QStringLiteral("; ")));
    refreshSummary();
    const int row = std::clamp(keepRow, 0, static_cast<int>(m_run->strokes.size()) - 1);
    m_selected = -1;
    if (row >= 0) {
        m_table->selectRow(row);
        if (m_selected != row)
            selectStroke(row);
    } else {
        m_figures->clear();
    }
    emit runFinished();
    if (m_rerunPending)
        startRun();
}

void SessionReviewWindow::jobEnded()
{
    if (m_progress) {
        m_progress->close();
        m_progress->deleteLater();
    }
}

void SessionReviewWindow::selectStroke(int row)
{
    if (!m_run || !m_session || row < 0 || row >= static_cast<int>(m_run->strokes.size()))
        return;
    if (m_table->currentIndex().row() != row) {
        m_table->selectRow(row);   // comes back here through currentRowChanged
        if (m_table->currentIndex().row() == row)
            return;
    }
    m_selected = row;
    if (m_run->choice.preset == dsp::Preset::Imu) {
        showImuStroke(static_cast<std::size_t>(row));
        return;
    }
    const std::optional<dsp::StrokeResult> stroke = m_run->strokeWithTraces(*m_session, static_cast<std::size_t>(row));
    if (!stroke) {
        m_figures->clear();
        statusBar()->showMessage(tr("The traces of this stroke could not be recomputed"), 5000);
        return;
    }
    const dsp::StrokeResult* previous = nullptr;
    if (m_previous) {
        if (const auto match = m_model->comparisonIndexFor(row))
            previous = &m_previous->strokes[*match];
    }
    m_figures->showStroke(*stroke, previous, m_previous ? m_previous->choice.label() : QString());
    m_views->setCurrentIndex(0);
}

void SessionReviewWindow::showImuStroke(std::size_t row)
{
    // Preset imu keeps the tip's path, not the accelerometer pipeline's traces: the panel
    // shows the stroke's readings and the path views; the figures' trajectory (the top
    // view alone) is kept up to date for an export of the figures.
    m_figures->clear();
    m_imuPanel->showStroke(*m_session, *m_run, row);
    m_views->setCurrentWidget(m_imuPanel);
    const dsp::ChainedStroke& chained = m_run->chained[row];
    const dsp::StrokeResult& stroke = m_run->strokes[row];
    const QLocale locale;
    const double sigmaCm = std::hypot(chained.positionSigmaM.x(), chained.positionSigmaM.y()) * 100.0;
    QString label = tr("Stroke %1: %2 ± %3 cm; tip %4 cm from the reference")
                        .arg(stroke.index + 1)
                        .arg(locale.toString(stroke.distanceCm(), 'f', 2), locale.toString(stroke.uncertaintyCm, 'f', 2),
                             locale.toString(chained.distanceFromReferenceM * 100.0, 'f', 1));
    if (stroke.headingDeg)
        label += tr(", heading %1°").arg(locale.toString(*stroke.headingDeg, 'f', 1));
    m_figures->trajectory()->showPath(m_run->chainedPathM(row), sigmaCm, label);
}

QString SessionReviewWindow::summaryText() const
{
    return m_summary->text();
}

void SessionReviewWindow::refreshSummary()
{
    const QLocale locale;
    const QString calibration = !m_calibrationProblem.isEmpty() ? m_calibrationProblem
        : m_calibration.model == dsp::CalibrationModel::Identity
        ? tr("none (raw readings taken as calibrated)")
        : tr("%1 (%2)").arg(QFileInfo(m_calibrationPath).fileName(),
                            m_calibration.model == dsp::CalibrationModel::Full ? tr("full") : tr("six-position"));
    m_calibrationLabel->setText(tr("Calibration: %1").arg(calibration));
    if (!m_session) {
        m_summary->setText(m_job->busy() ? tr("Reading…") : tr("Open a session file with “Open session…”."));
        return;
    }
    const std::vector<dsp::Sample>& s = m_session->samples;
    const double durationS = s.empty() ? 0.0 : s.back().tS - s.front().tS;
    QString html = tr("<b>%1</b><br>%2 samples · %3 s · %4 Hz%5 · %6")
                       .arg(QFileInfo(m_session->path).fileName().toHtmlEscaped())
                       .arg(s.size())
                       .arg(locale.toString(durationS, 'f', 1), locale.toString(m_session->sampleRateHz, 'f', 1),
                            m_session->sampleRateEstimated ? tr(" (estimated)") : QString(),
                            QString::fromStdString(m_session->metadata.device).toHtmlEscaped());
    html += tr("<br>Calibration: %1").arg(calibration.toHtmlEscaped());
    auto meanOf = [](const ReviewRun& run) {
        double sum = 0.0;
        for (const dsp::StrokeResult& r : run.strokes)
            sum += r.distanceCm();
        return run.strokes.empty() ? 0.0 : sum / static_cast<double>(run.strokes.size());
    };
    if (m_run)
        html += tr("<br><b>%1</b>: %n stroke(s), mean distance %2 cm", nullptr, static_cast<int>(m_run->strokes.size()))
                    .arg(m_run->choice.label(), locale.toString(meanOf(*m_run), 'f', 2));
    if (m_run && !m_run->chained.empty()) {
        const dsp::ChainedStroke& last = m_run->chained.back();
        html += tr("<br>Tip after the last stroke: %1 ± %2 cm from the reference (%n reference(s) in the file)", nullptr,
                   static_cast<int>(m_session->referenceTimesS.size()))
                    .arg(locale.toString(last.distanceFromReferenceM * 100.0, 'f', 2),
                         locale.toString(last.distanceSigmaM * 100.0, 'f', 2));
    }
    if (m_previous)
        html += tr("<br>previous, <b>%1</b>: %n stroke(s), mean distance %2 cm", nullptr,
                   static_cast<int>(m_previous->strokes.size()))
                    .arg(m_previous->choice.label(), locale.toString(meanOf(*m_previous), 'f', 2));
    m_summary->setText(html);
}

bool SessionReviewWindow::exportResults(const QString& path, QString& error) const
{
    if (!m_run) {
        error = tr("No results to export yet");
        return false;
    }
    std::string text;
    if (path.endsWith(QStringLiteral(".csv"), Qt::CaseInsensitive)) {
        text = io::resultCsvHeader();
        for (const dsp::StrokeResult& r : m_run->strokes)
            text += io::strokeToCsvRow(r);
    } else {
        io::ResultOptions options;
        options.preset = dsp::toString(m_run->choice.preset);
        options.sampleRateHz = m_run->settings.sampleRateHz;
        text = io::resultToJson(m_run->strokes, options, m_run->warnings, &m_run->chained);
    }
    return FileChoosers::writeWhole(path, QByteArray::fromStdString(text), error);
}

bool SessionReviewWindow::exportFigures(const QString& path, QString& error)
{
    if (m_selected < 0) {
        error = tr("Select a stroke first");
        return false;
    }
    const bool pdf = path.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive);
    if (m_views->currentWidget() == m_imuPanel)
        return pdf ? m_imuPanel->exportPdf(path, error) : m_imuPanel->exportPng(path, error);
    return pdf ? m_figures->exportPdf(path, error) : m_figures->exportPng(path, error);
}

void SessionReviewWindow::chooseSession()
{
    const QString path = FileChoosers::sessionToOpen(this, tr("Open a session"), m_settings.sessionDirectory());
    if (!path.isEmpty())
        openSession(path);
}

void SessionReviewWindow::chooseCalibration()
{
    const QString start = m_calibrationPath.isEmpty() ? m_settings.sessionDirectory() : m_calibrationPath;
    if (const auto chosen = FileChoosers::calibrationToRead(this, tr("Calibration for the review"), start))
        setCalibration(chosen->calibration, chosen->path);
}

void SessionReviewWindow::chooseExportResults()
{
    QString selected;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export results"), m_settings.sessionDirectory(),
                                                      tr("JSON (*.json);;CSV (*.csv)"), &selected);
    if (path.isEmpty())
        return;
    QString error;
    sayExported(exportResults(path, error), error, tr("Results written to %1").arg(path));
}

void SessionReviewWindow::chooseExportFigures()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export figures"), m_settings.sessionDirectory(),
                                                      tr("PNG picture (*.png);;PDF document (*.pdf)"));
    if (path.isEmpty())
        return;
    QString error;
    sayExported(exportFigures(path, error), error, tr("Figures written to %1").arg(path));
}

void SessionReviewWindow::sayExported(bool written, const QString& error, const QString& done)
{
    if (written)
        statusBar()->showMessage(done, 5000);
    else
        QMessageBox::warning(this, tr("Export failed"), error);
}

void SessionReviewWindow::closeEvent(QCloseEvent* event)
{
    m_settings.setWindowGeometry(QStringLiteral("review"), saveGeometry());
    m_job->cancel();
    QMainWindow::closeEvent(event);
}

} // namespace accelnav::ui
