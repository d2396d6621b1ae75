#include "ui/report/experiment_report_window.h"

#include "io/calibration_file.h"
#include "report/report_files.h"
#include "report/report_pdf.h"
#include "ui/app_settings.h"
#include "ui/widgets/enum_combo.h"
#include "ui/widgets/file_choosers.h"
#include "ui/widgets/plot_style.h"

#include <QButtonGroup>
#include <QCloseEvent>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QRadioButton>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <qcustomplot.h>

namespace accelnav::ui {

namespace {

constexpr int kPollMs = 100;
constexpr int kProgressSteps = 1000;
/// Role of a configuration item that holds its spec.
constexpr int kSpecRole = Qt::UserRole + 1;

QTableWidgetItem* numberItem(double value, int decimals)
{
    auto* item = new QTableWidgetItem(QLocale().toString(value, 'f', decimals));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QTableWidgetItem* shareItem(bool known, double share)
{
    auto* item = new QTableWidgetItem(known ? QLocale().toString(100.0 * share, 'f', 0) + QStringLiteral(" %")
                                            : QStringLiteral("–"));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

QTableWidget* makeTable(QWidget* parent, const QStringList& headings)
{
    auto* table = new QTableWidget(0, static_cast<int>(headings.size()), parent);
    table->setHorizontalHeaderLabels(headings);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->verticalHeader()->setVisible(false);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return table;
}

} // namespace

ExperimentReportWindow::ExperimentReportWindow(AppSettings& settings, QWidget* parent)
    : QMainWindow(parent)
    , m_settings(settings)
    , m_poll(new QTimer(this))
{
    setWindowTitle(tr("Experiment report — accelnav"));
    auto* splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(buildSetupPanel());
    splitter->addWidget(buildResultsPanel());
    splitter->setStretchFactor(1, 3);
    setCentralWidget(splitter);
    buildToolBar();
    setConfigurations(report::defaultConfigurations());
    m_poll->setInterval(kPollMs);
    connect(m_poll, &QTimer::timeout, this, &ExperimentReportWindow::pollProgress);
    resize(1360, 860);
    updateActions();
}

ExperimentReportWindow::~ExperimentReportWindow()
{
    cancel();
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
}

QWidget* ExperimentReportWindow::buildSetupPanel()
{
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    addSessionsSection(panel, layout);
    addCalibrationSection(panel, layout);
    addTruthSection(panel, layout);
    addConfigurationsSection(panel, layout);
    auto* run = new QPushButton(tr("Run the report"), panel);
    connect(run, &QPushButton::clicked, this, [this] { start(); });
    layout->addWidget(run);
    return panel;
}

void ExperimentReportWindow::addSessionsSection(QWidget* panel, QVBoxLayout* layout)
{
    layout->addWidget(new QLabel(tr("<b>Sessions</b>"), panel));
    m_sessionList = new QListWidget(panel);
    m_sessionList->setSelectionMode(QAbstractItemView::ExtendedSelection);
    layout->addWidget(m_sessionList, 2);
    auto* sessionButtons = new QHBoxLayout;
    auto* addFiles = new QPushButton(tr("Add sessions…"), panel);
    auto* addFolder = new QPushButton(tr("Add folder…"), panel);
    auto* remove = new QPushButton(tr("Remove"), panel);
    connect(addFiles, &QPushButton::clicked, this, &ExperimentReportWindow::chooseSessions);
    connect(addFolder, &QPushButton::clicked, this, &ExperimentReportWindow::chooseFolder);
    connect(remove, &QPushButton::clicked, this, [this] {
        qDeleteAll(m_sessionList->selectedItems());
        updateActions();
    });
    sessionButtons->addWidget(addFiles);
    sessionButtons->addWidget(addFolder);
    sessionButtons->addWidget(remove);
    layout->addLayout(sessionButtons);
}

void ExperimentReportWindow::addCalibrationSection(QWidget* panel, QVBoxLayout* layout)
{
    layout->addWidget(new QLabel(tr("<b>Calibration</b>"), panel));
    auto* calibrationRow = new QHBoxLayout;
    m_calibrationLabel = new QLabel(tr("none (raw readings)"), panel);
    m_calibrationLabel->setWordWrap(true);
    auto* chooseCal = new QPushButton(tr("Choose…"), panel);
    connect(chooseCal, &QPushButton::clicked, this, &ExperimentReportWindow::chooseCalibration);
    calibrationRow->addWidget(m_calibrationLabel, 1);
    calibrationRow->addWidget(chooseCal);
    layout->addLayout(calibrationRow);
}

void ExperimentReportWindow::addTruthSection(QWidget* panel, QVBoxLayout* layout)
{
    layout->addWidget(new QLabel(tr("<b>Truth</b>"), panel));
    auto* truth = new QFormLayout;
    m_lengthTruth = new QRadioButton(tr("Every stroke is"), panel);
    m_length = new QDoubleSpinBox(panel);
    m_length->setRange(0.01, 100.0);
    m_length->setDecimals(2);
    m_length->setValue(3.0);
    m_length->setSuffix(tr(" cm"));
    truth->addRow(m_lengthTruth, m_length);
    m_fileTruth = new QRadioButton(tr("Ground-truth folder"), panel);
    auto* folderRow = new QHBoxLayout;
    m_truthFolder = new QLineEdit(panel);
    auto* chooseTruth = new QPushButton(tr("…"), panel);
    connect(chooseTruth, &QPushButton::clicked, this, &ExperimentReportWindow::chooseGroundTruth);
    folderRow->addWidget(m_truthFolder, 1);
    folderRow->addWidget(chooseTruth);
    truth->addRow(m_fileTruth, folderRow);
    m_match = new QComboBox(panel);
    addEnumItems<report::MatchMode>(
        *m_match, [](report::MatchMode m) { return m == report::MatchMode::ByOrder ? tr("by order") : tr("by time"); });
    truth->addRow(tr("Match strokes"), m_match);
    auto* group = new QButtonGroup(panel);
    group->addButton(m_lengthTruth);
    group->addButton(m_fileTruth);
    m_lengthTruth->setChecked(true);
    layout->addLayout(truth);
}

void ExperimentReportWindow::addConfigurationsSection(QWidget* panel, QVBoxLayout* layout)
{
    layout->addWidget(new QLabel(tr("<b>Configurations</b>"), panel));
    m_configurationList = new QListWidget(panel);
    layout->addWidget(m_configurationList, 2);
    auto* addRow = new QHBoxLayout;
    m_newConfiguration = new QLineEdit(panel);
    m_newConfiguration->setPlaceholderText(tr("e.g. improved,segmentation=button"));
    auto* add = new QPushButton(tr("Add"), panel);
    connect(add, &QPushButton::clicked, this, [this] {
        if (addConfiguration(m_newConfiguration->text()))
            m_newConfiguration->clear();
    });
    connect(m_newConfiguration, &QLineEdit::returnPressed, add, &QPushButton::click);
    addRow->addWidget(m_newConfiguration, 1);
    addRow->addWidget(add);
    layout->addLayout(addRow);
    m_configurationError = new QLabel(panel);
    m_configurationError->setStyleSheet(QStringLiteral("color: #b00020"));
    m_configurationError->setWordWrap(true);
    layout->addWidget(m_configurationError);

}

QWidget* ExperimentReportWindow::buildResultsPanel()
{
    auto* panel = new QWidget(this);
    auto* layout = new QVBoxLayout(panel);
    m_summary = new QLabel(tr("Choose sessions, the truth and the configurations, then run the report."), panel);
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_comparison = makeTable(panel, {tr("configuration"), tr("n"), tr("RMS (cm)"), tr("mean (cm)"), tr("median (cm)"),
                                     tr("std (cm)"), tr("min (cm)"), tr("max (cm)"), tr("signed (cm)"), tr("< 0.5 cm"),
                                     tr("< 1 cm"), tr("≤ 1σ"), tr("≤ 2σ"), tr("mean distance (cm)")});
    connect(m_comparison, &QTableWidget::currentCellChanged, this,
            [this](int row, int, int, int) { selectConfiguration(row); });
    layout->addWidget(m_comparison, 3);

    auto* plots = new QHBoxLayout;
    m_histogram = new QCustomPlot(panel);
    setupPlot(*m_histogram, tr("Figure 4.10 — error histogram"));
    m_histogram->xAxis->setLabel(tr("distance error (cm)"));
    m_histogram->yAxis->setLabel(tr("strokes"));
    m_histogram->legend->setVisible(false);
    m_errors = new QCustomPlot(panel);
    setupPlot(*m_errors, tr("Figure 4.11 — error per stroke (click a stroke to review it)"));
    m_errors->xAxis->setLabel(tr("stroke"));
    m_errors->yAxis->setLabel(tr("distance error (cm)"));
    connect(m_errors, &QCustomPlot::plottableClick, this,
            [this](QCPAbstractPlottable* plottable, int dataIndex, QMouseEvent*) {
                if (plottable == m_errors->graph(0))
                    openStroke(dataIndex);
            });
    m_histogram->setMinimumHeight(260);
    m_errors->setMinimumHeight(260);
    plots->addWidget(m_histogram, 1);
    plots->addWidget(m_errors, 2);
    layout->addLayout(plots, 4);

    m_strokes = makeTable(panel, {tr("#"), tr("session"), tr("stroke"), tr("time (s)"), tr("mean accel. (cm/s²)"),
                                  tr("std accel. (cm/s²)"), tr("distance (cm)"), tr("error (cm)"), tr("± (cm)")});
    m_strokes->setToolTip(tr("Double-click a stroke to open it in the session review."));
    connect(m_strokes, &QTableWidget::cellDoubleClicked, this, [this](int row, int) { openStroke(row); });
    layout->addWidget(m_strokes, 3);
    return panel;
}

void ExperimentReportWindow::buildToolBar()
{
    QToolBar* bar = addToolBar(tr("Report"));
    bar->setObjectName(QStringLiteral("reportToolBar"));
    m_runAction = bar->addAction(tr("Run"), this, [this] { start(); });
    bar->addSeparator();
    m_exportPdfAction = bar->addAction(tr("Export PDF…"), this, &ExperimentReportWindow::chooseExportPdf);
    m_exportCsvAction = bar->addAction(tr("Export CSV…"), this, &ExperimentReportWindow::chooseExportCsv);
    m_exportJsonAction = bar->addAction(tr("Export JSON…"), this, &ExperimentReportWindow::chooseExportJson);
}

void ExperimentReportWindow::updateActions()
{
    const bool idle = !isRunning();
    m_runAction->setEnabled(idle && m_sessionList->count() > 0);
    for (QAction* a : {m_exportPdfAction, m_exportCsvAction, m_exportJsonAction})
        a->setEnabled(idle && m_report != nullptr);
}

// --- the choices ---

void ExperimentReportWindow::setSessions(const QStringList& paths)
{
    m_sessionList->clear();
    m_sessionList->addItems(paths);
    updateActions();
}

QStringList ExperimentReportWindow::sessions() const
{
    QStringList paths;
    for (int k = 0; k < m_sessionList->count(); ++k)
        paths.append(m_sessionList->item(k)->text());
    return paths;
}

void ExperimentReportWindow::setCalibration(const dsp::Calibration& calibration, const QString& path)
{
    m_calibration = calibration;
    m_calibrationPath = calibration.model == dsp::CalibrationModel::Identity ? QString() : path;
    m_calibrationLabel->setText(m_calibrationPath.isEmpty() ? tr("none (raw readings)") : m_calibrationPath);
}

void ExperimentReportWindow::setTruth(const report::TruthSettings& truth)
{
    (truth.kind == report::TruthKind::ExpectedLength ? m_lengthTruth : m_fileTruth)->setChecked(true);
    m_length->setValue(truth.expectedLengthCm);
    m_truthFolder->setText(QString::fromStdString(truth.groundTruthDirectory));
    m_match->setCurrentIndex(m_match->findData(static_cast<int>(truth.match)));
}

report::TruthSettings ExperimentReportWindow::truth() const
{
    report::TruthSettings t;
    t.kind = m_fileTruth->isChecked() ? report::TruthKind::GroundTruthFiles : report::TruthKind::ExpectedLength;
    t.expectedLengthCm = m_length->value();
    t.groundTruthDirectory = m_truthFolder->text().toStdString();
    t.match = static_cast<report::MatchMode>(m_match->currentData().toInt());
    return t;
}

void ExperimentReportWindow::setConfigurations(const std::vector<report::Configuration>& configurations)
{
    for (int k = 0; k < m_configurationList->count(); ++k)
        m_configurationList->item(k)->setCheckState(Qt::Unchecked);
    for (const report::Configuration& c : configurations)
        addConfiguration(QString::fromStdString(c.name));
}

bool ExperimentReportWindow::addConfiguration(const QString& spec)
{
    std::string error;
    const std::optional<dsp::PipelineChoice> choice = dsp::parsePipelineChoice(spec.trimmed().toStdString(), error);
    if (!choice) {
        m_configurationError->setText(tr("Not a configuration: %1").arg(QString::fromStdString(error)));
        return false;
    }
    m_configurationError->clear();
    const QString name = QString::fromStdString(choice->spec());
    for (int k = 0; k < m_configurationList->count(); ++k) {
        if (m_configurationList->item(k)->data(kSpecRole).toString() == name) {
            m_configurationList->item(k)->setCheckState(Qt::Checked);
            return true;
        }
    }
    auto* item = new QListWidgetItem(name, m_configurationList);
    item->setData(kSpecRole, name);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
    return true;
}

std::vector<report::Configuration> ExperimentReportWindow::configurations() const
{
    std::vector<std::string> specs;
    for (int k = 0; k < m_configurationList->count(); ++k)
        if (m_configurationList->item(k)->checkState() == Qt::Checked)
            specs.push_back(m_configurationList->item(k)->data(kSpecRole).toString().toStdString());
    std::string error;
    return report::parseConfigurations(specs, error).value_or(std::vector<report::Configuration>{});
}

void ExperimentReportWindow::chooseSessions()
{
    const QStringList paths = QFileDialog::getOpenFileNames(this, tr("Sessions for the report"),
                                                            m_settings.sessionDirectory(),
                                                            tr("Sessions (*.csv);;All files (*)"));
    if (paths.isEmpty())
        return;
    m_settings.setSessionDirectory(QFileInfo(paths.first()).absolutePath());
    m_sessionList->addItems(paths);
    updateActions();
}

void ExperimentReportWindow::chooseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("A folder of sessions"), m_settings.sessionDirectory());
    if (folder.isEmpty())
        return;
    m_sessionList->addItem(folder);
    updateActions();
}

void ExperimentReportWindow::chooseCalibration()
{
    if (const auto chosen = FileChoosers::calibrationToRead(this, tr("Calibration for the report"), m_settings.sessionDirectory()))
        setCalibration(chosen->calibration, chosen->path);
}

void ExperimentReportWindow::chooseGroundTruth()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Folder of ground-truth files"),
                                                             m_settings.sessionDirectory());
    if (folder.isEmpty())
        return;
    m_truthFolder->setText(folder);
    m_fileTruth->setChecked(true);
}

// --- the run ---

bool ExperimentReportWindow::start()
{
    if (isRunning() || m_sessionList->count() == 0)
        return false;
    report::ExperimentSettings settings;
    for (const QString& path : sessions())
        settings.sessions.push_back(path.toStdString());
    settings.calibration = m_calibration;
    settings.calibrationPath = m_calibrationPath.toStdString();
    settings.truth = truth();
    settings.configurations = configurations();
    if (settings.configurations.empty()) {
        m_configurationError->setText(tr("Tick at least one configuration."));
        return false;
    }
    m_done = std::make_shared<std::atomic<std::size_t>>(0);
    m_total = std::make_shared<std::atomic<std::size_t>>(0);
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_pending = std::make_shared<report::ExperimentReport>();
    // The worker holds its own references, so the window may go before it ends.
    m_thread = QThread::create([settings, done = m_done, total = m_total, cancel = m_cancel, out = m_pending] {
        *out = report::runExperiment(
            settings,
            [done, total](std::size_t d, std::size_t t) {
                done->store(d);
                total->store(t);
            },
            cancel.get());
    });
    connect(m_thread, &QThread::finished, this, &ExperimentReportWindow::runEnded);

    m_progress = new QProgressDialog(tr("Processing the sessions…"), tr("Cancel"), 0, kProgressSteps, this);
    m_progress->setWindowModality(Qt::WindowModal);
    m_progress->setMinimumDuration(300);
    m_progress->setAutoClose(false);
    m_progress->setAutoReset(false);
    m_progress->setValue(0);
    connect(m_progress, &QProgressDialog::canceled, this, &ExperimentReportWindow::cancel);
    m_thread->start();
    m_poll->start();
    updateActions();
    return true;
}

void ExperimentReportWindow::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

void ExperimentReportWindow::pollProgress()
{
    const std::size_t total = m_total->load();
    if (m_progress && total > 0) {
        m_progress->setValue(static_cast<int>(m_done->load() * kProgressSteps / total));
        m_progress->setLabelText(tr("Processing the sessions… %1 of %2").arg(m_done->load()).arg(total));
    }
}

void ExperimentReportWindow::runEnded()
{
    m_poll->stop();
    const bool cancelled = m_cancel->load() || m_pending->cancelled;
    if (m_progress) {
        // Closing a progress dialog emits canceled(); the run is over, so nothing listens.
        disconnect(m_progress, nullptr, this, nullptr);
        m_progress->close();
        m_progress->deleteLater();
    }
    m_thread->deleteLater();
    m_thread = nullptr;
    if (cancelled) {
        m_summary->setText(tr("The report was cancelled."));
        updateActions();
        emit runCancelled();
        return;
    }
    m_report = std::make_unique<report::ExperimentReport>(std::move(*m_pending));
    m_pending.reset();
    fillComparison();
    updateActions();
    const int best = m_report->bestConfiguration();
    m_comparison->setCurrentCell(best >= 0 ? best : 0, 0);
    selectConfiguration(best >= 0 ? best : 0);
    emit reportReady();
}

// --- the results ---

void ExperimentReportWindow::fillComparison()
{
    const report::ExperimentReport& r = *m_report;
    QString summary = tr("%1 sessions read, %2 skipped, %3 strokes or sessions without a partner in the truth.")
                          .arg(r.sessions.size())
                          .arg(r.skipped.size())
                          .arg(r.unmatched.size());
    for (const report::Skipped& s : r.skipped)
        summary += QStringLiteral("\n") + tr("Skipped: %1").arg(QString::fromStdString(s.reason));
    m_summary->setText(summary);

    const QSignalBlocker block(m_comparison);
    m_comparison->setRowCount(static_cast<int>(r.configurations.size()));
    const int best = r.bestConfiguration();
    for (int row = 0; row < m_comparison->rowCount(); ++row) {
        const report::ConfigurationReport& c = r.configurations[static_cast<std::size_t>(row)];
        const dsp::AccuracySummary& s = c.statistics;
        const bool coverage = s.withUncertainty > 0;
        auto* name = new QTableWidgetItem(QString::fromStdString(c.name) + (row == best ? QStringLiteral("  ★") : QString()));
        if (row == best)
            name->setToolTip(tr("the lowest RMS error"));
        m_comparison->setItem(row, 0, name);
        auto* n = new QTableWidgetItem(QString::number(s.strokes));
        n->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_comparison->setItem(row, 1, n);
        const double values[] = {s.rmsErrorCm, s.meanErrorCm, s.medianErrorCm, s.stdErrorCm, s.minErrorCm, s.maxErrorCm,
                                 s.meanSignedErrorCm};
        int column = 2;
        for (double v : values)
            m_comparison->setItem(row, column++, numberItem(v, 3));
        m_comparison->setItem(row, column++, shareItem(true, s.shareUnderHalfCm));
        m_comparison->setItem(row, column++, shareItem(true, s.shareUnder1Cm));
        m_comparison->setItem(row, column++, shareItem(coverage, s.coveredAt1Sigma));
        m_comparison->setItem(row, column++, shareItem(coverage, s.coveredByUncertainty));
        m_comparison->setItem(row, column, numberItem(c.averages.distanceCm, 3));
    }
}

void ExperimentReportWindow::selectConfiguration(int row)
{
    if (!m_report || row < 0 || row >= static_cast<int>(m_report->configurations.size()))
        return;
    m_selected = row;
    const report::ConfigurationReport& c = m_report->configurations[static_cast<std::size_t>(row)];
    fillHistogram(c);
    fillErrors(c);
    fillStrokes(c);
}

void ExperimentReportWindow::fillHistogram(const report::ConfigurationReport& c)
{
    m_histogram->clearPlottables();
    auto* bars = new QCPBars(m_histogram->xAxis, m_histogram->yAxis);
    bars->setWidth(report::kHistogramBinCm * 0.92);
    bars->setBrush(QColor(0x4c, 0x72, 0xb0));
    bars->setPen(Qt::NoPen);
    QVector<double> keys, counts;
    for (std::size_t k = 0; k < c.histogram.size(); ++k) {
        keys.append((static_cast<double>(k) + 0.5) * report::kHistogramBinCm);
        counts.append(c.histogram[k]);
    }
    bars->setData(keys, counts);
    m_histogram->xAxis->setRange(0.0, std::max(1.0, static_cast<double>(c.histogram.size()) * report::kHistogramBinCm));
    // Ticks on the bin edges, so each bar reads as its range.
    auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
    ticker->setTickStep(report::kHistogramBinCm);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
    m_histogram->xAxis->setTicker(ticker);
    const double highest = counts.isEmpty() ? 1.0 : *std::max_element(counts.begin(), counts.end());
    m_histogram->yAxis->setRange(0.0, std::max(1.0, highest * 1.1));
    m_histogram->replot();
}

void ExperimentReportWindow::fillErrors(const report::ConfigurationReport& c)
{
    m_errors->clearGraphs();
    QCPGraph* errors = m_errors->addGraph();
    errors->setName(tr("error of the stroke"));
    errors->setPen(QPen(QColor(0x1f, 0x5f, 0xa8), 1.2));
    errors->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 5));
    errors->setSelectable(QCP::stSingleData);
    QVector<double> keys, values;
    for (std::size_t k = 0; k < c.strokes.size(); ++k) {
        keys.append(static_cast<double>(k + 1));
        values.append(c.strokes[k].match.errorCm);
    }
    errors->setData(keys, values, true);
    const double n = std::max(2.0, static_cast<double>(c.strokes.size()));
    QCPGraph* rms = m_errors->addGraph();
    rms->setName(tr("RMS error = %1 cm").arg(QLocale().toString(c.statistics.rmsErrorCm, 'f', 3)));
    rms->setPen(QPen(QColor(0xc4, 0x3c, 0x2e), 1.6, Qt::DashLine));
    rms->setSelectable(QCP::stNone);
    rms->setData({1.0, n}, {c.statistics.rmsErrorCm, c.statistics.rmsErrorCm});
    m_errors->xAxis->setRange(1.0, n);
    m_errors->yAxis->setRange(0.0, std::max(0.1, std::max(c.statistics.maxErrorCm, c.statistics.rmsErrorCm) * 1.3));
    m_errors->setInteractions(QCP::iSelectPlottables);
    m_errors->replot();
}

void ExperimentReportWindow::fillStrokes(const report::ConfigurationReport& c)
{
    m_strokes->setRowCount(static_cast<int>(c.strokes.size()));
    for (int row = 0; row < m_strokes->rowCount(); ++row) {
        const report::StrokeRow& r = c.strokes[static_cast<std::size_t>(row)];
        auto* number = new QTableWidgetItem(QString::number(row + 1));
        number->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_strokes->setItem(row, 0, number);
        m_strokes->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(r.session)));
        auto* index = new QTableWidgetItem(QString::number(r.match.resultIndex));
        index->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        m_strokes->setItem(row, 2, index);
        m_strokes->setItem(row, 3, numberItem(r.durationS, 3));
        m_strokes->setItem(row, 4, numberItem(r.accelMeanCmS2, 2));
        m_strokes->setItem(row, 5, numberItem(r.accelStdCmS2, 2));
        m_strokes->setItem(row, 6, numberItem(r.match.estimatedCm, 3));
        m_strokes->setItem(row, 7, numberItem(r.match.errorCm, 3));
        if (r.match.hasUncertainty)
            m_strokes->setItem(row, 8, numberItem(r.match.uncertaintyCm, 3));
        else
            m_strokes->setItem(row, 8, new QTableWidgetItem(QStringLiteral("–")));
    }
}

void ExperimentReportWindow::openStroke(int row)
{
    if (!m_report || m_selected < 0)
        return;
    const report::ConfigurationReport& c = m_report->configurations[static_cast<std::size_t>(m_selected)];
    // The seed's appendix rows have no session to open.
    if (!c.choice || row < 0 || row >= static_cast<int>(c.strokes.size()))
        return;
    const report::StrokeRow& r = c.strokes[static_cast<std::size_t>(row)];
    emit strokeOpened(QString::fromStdString(r.session), *c.choice, r.match.resultIndex);
}

// --- exports ---

bool ExperimentReportWindow::exportPdf(const QString& path, QString& error) const
{
    if (!m_report)
        return false;
    if (const auto failure = report::writeReportPdf(*m_report, path.toStdString(), QLocale())) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    return true;
}

bool ExperimentReportWindow::exportCsv(const QString& directory, QString& error) const
{
    if (!m_report)
        return false;
    if (const auto failure = report::writeReportCsv(*m_report, directory.toStdString())) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    return true;
}

bool ExperimentReportWindow::exportJson(const QString& path, QString& error) const
{
    if (!m_report)
        return false;
    return FileChoosers::writeWhole(path, QByteArray::fromStdString(report::reportToJson(*m_report)), error);
}

void ExperimentReportWindow::chooseExportPdf()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the report as PDF"),
                                                      m_settings.sessionDirectory() + QStringLiteral("/report.pdf"),
                                                      tr("PDF (*.pdf)"));
    QString error;
    if (!path.isEmpty() && !exportPdf(path, error))
        QMessageBox::warning(this, tr("Report not exported"), error);
}

void ExperimentReportWindow::chooseExportCsv()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Folder for the report's CSV tables"),
                                                          m_settings.sessionDirectory());
    QString error;
    if (!dir.isEmpty() && !exportCsv(dir, error))
        QMessageBox::warning(this, tr("Report not exported"), error);
}

void ExperimentReportWindow::chooseExportJson()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export the report as JSON"),
                                                      m_settings.sessionDirectory() + QStringLiteral("/report.json"),
                                                      tr("JSON (*.json)"));
    QString error;
    if (!path.isEmpty() && !exportJson(path, error))
        QMessageBox::warning(this, tr("Report not exported"), error);
}

void ExperimentReportWindow::closeEvent(QCloseEvent* event)
{
    cancel();
    QMainWindow::closeEvent(event);
}

} // namespace accelnav::ui
