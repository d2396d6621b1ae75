#include "ui/live/main_window.h"

#include "acquisition/acquisition_controller.h"
#include "acquisition/live_navigation.h"
#include "acquisition/simulated_source.h"
#include "igtl/igtl_server.h"
#include "io/calibration_file.h"
#include "io/session_reader.h"
#include "ui/app_icon.h"
#include "ui/app_settings.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/widgets/chained_path_view.h"
#include "ui/live/controller_sample_feed.h"
#include "ui/live/igtl_settings_dialog.h"
#include "ui/live/live_plots.h"
#include "ui/live/source_messages.h"
#include "ui/live/source_panel.h"
#include "ui/live/stroke_readout.h"
#include "ui/report/experiment_report_window.h"
#include "ui/review/session_review.h"
#include "ui/widgets/file_choosers.h"
#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/stroke_table_model.h"
#include "ui/widgets/trajectory_view.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <memory>
#include <optional>

namespace accelnav::ui {

namespace {

using acquisition::LinkHealth;
using acquisition::SourceConfig;

constexpr int kMaxTableRows = 10000;
constexpr std::size_t kRecentStrokes = 500;   ///< strokes whose path can be shown again from the table
constexpr double kGuiStaleS = 2.0;   ///< no health from the worker this long: the console says so itself
constexpr double kSimulatedPoseMarginS = 2.5;   ///< the simulated pointer holds a pose this much past the wizard's hold time

QString stateStyle(LinkHealth::State state)
{
    QString colour = QStringLiteral("#888888");
    switch (state) {
    case LinkHealth::State::Connected: colour = QStringLiteral("#2ca02c"); break;
    case LinkHealth::State::Connecting: colour = QStringLiteral("#1f77b4"); break;
    case LinkHealth::State::Stale:
    case LinkHealth::State::Disconnected: colour = QStringLiteral("#d62728"); break;
    case LinkHealth::State::Finished:
    case LinkHealth::State::Stopped: break;
    }
    return QStringLiteral("QLabel { color: white; background: %1; border-radius: 3px; padding: 1px 8px; font-weight: bold; }")
        .arg(colour);
}

} // namespace

QString MainWindow::stateText(LinkHealth::State state)
{
    switch (state) {
    case LinkHealth::State::Stopped: return tr("Stopped");
    case LinkHealth::State::Connecting: return tr("Connecting…");
    case LinkHealth::State::Connected: return tr("Connected");
    case LinkHealth::State::Stale: return tr("No data");
    case LinkHealth::State::Disconnected: return tr("Disconnected");
    case LinkHealth::State::Finished: return tr("Finished");
    }
    return {};
}

MainWindow::MainWindow(AppSettings& settings, QWidget* parent)
    : QMainWindow(parent)
    , m_settings(settings)
    , m_controller(new acquisition::AcquisitionController(this))
    , m_feed(new ControllerSampleFeed(*m_controller, this))
    , m_refresher(new PlotRefresher(33, this))
    , m_sourcePanel(new SourcePanel(this))
    , m_calibrationStatus(new CalibrationStatus(this))
    , m_plots(new LivePlots(*m_refresher, this))
    , m_trajectory(new TrajectoryView(m_refresher, this))
    , m_readout(new StrokeReadout(this))
    , m_strokes(new StrokeTableModel(this))
    , m_table(new QTableView(this))
    , m_recordLabel(new QLabel(this))
    , m_linkState(new QLabel(this))
    , m_linkStats(new QLabel(this))
    , m_stale(new QLabel(this))
    , m_presetLabel(new QLabel(this))
    , m_watchdog(new QTimer(this))
{
    setWindowTitle(tr("accelnav — navigation console"));
    setWindowIcon(appIcon());
    setObjectName(QStringLiteral("accelnavMainWindow"));
    buildToolBars();
    buildCentre();
    buildMenus();
    buildStatusBar();
    connectAcquisition();
    connectViews();
    restoreLastSession();
}

void MainWindow::buildToolBars()
{
    // The source, connect and record; then the calibration bar.
    QToolBar* sourceBar = addToolBar(tr("Source"));
    sourceBar->setObjectName(QStringLiteral("sourceToolBar"));
    sourceBar->setMovable(false);
    sourceBar->addWidget(m_sourcePanel);
    sourceBar->addSeparator();
    m_recordAction = sourceBar->addAction(tr("● Record"));
    m_recordAction->setCheckable(true);
    m_recordAction->setToolTip(tr("Record the session to a file"));
    m_recordAction->setObjectName(QStringLiteral("recordAction"));
    m_recordLabel->setMinimumWidth(160);
    m_recordLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    sourceBar->addWidget(m_recordLabel);
    addToolBarBreak();
    QToolBar* calibrationBar = addToolBar(tr("Calibration"));
    calibrationBar->setObjectName(QStringLiteral("calibrationToolBar"));
    calibrationBar->setMovable(false);
    calibrationBar->addWidget(m_calibrationStatus);
}

void MainWindow::buildCentre()
{
    // Plots and table on the left, the readout and the trajectory on the right.
    m_table->setModel(m_strokes);
    configureStrokeView(*m_table);
    m_table->setColumnHidden(StrokeTableModel::Previous, true);
    m_table->setColumnHidden(StrokeTableModel::Difference, true);
    m_table->setObjectName(QStringLiteral("strokeTable"));
    m_strokes->setMaxRows(kMaxTableRows);

    auto* left = new QSplitter(Qt::Vertical, this);
    left->addWidget(m_plots);
    left->addWidget(m_table);
    left->setStretchFactor(0, 3);
    left->setStretchFactor(1, 1);
    auto* right = new QWidget(this);
    auto* rightLayout = new QVBoxLayout(right);
    rightLayout->setContentsMargins(0, 0, 0, 0);
    rightLayout->setSpacing(4);
    rightLayout->addWidget(m_readout, 0);
    // The last stroke alone, or every stroke since the reference end to end.
    m_navigation = new acquisition::LiveNavigation(this);
    m_chain = new ChainedPathView(m_refresher, this);
    m_chain->setObjectName(QStringLiteral("chainedPathView"));
    m_views = new QTabWidget(this);
    m_views->setObjectName(QStringLiteral("trajectoryTabs"));
    m_views->addTab(m_trajectory, tr("Stroke"));
    m_views->addTab(m_chain, tr("Path since reference"));
    rightLayout->addWidget(m_views, 1);
    m_readout->setMinimumHeight(130);
    auto* centre = new QSplitter(Qt::Horizontal, this);
    centre->addWidget(left);
    centre->addWidget(right);
    centre->setStretchFactor(0, 3);
    centre->setStretchFactor(1, 2);
    centre->setSizes({760, 520});
    left->setSizes({520, 200});
    setCentralWidget(centre);
    m_plots->setShowFiltered(m_settings.showFilteredAcceleration());
    m_plots->setHistoryS(m_settings.plotHistoryS());
}

void MainWindow::connectAcquisition()
{
    using Controller = acquisition::AcquisitionController;
    connect(m_sourcePanel, &SourcePanel::connectRequested, this, &MainWindow::connectSource);
    connect(m_sourcePanel, &SourcePanel::disconnectRequested, this, &MainWindow::disconnectSource);
    connect(m_recordAction, &QAction::toggled, this, &MainWindow::toggleRecording);
    connect(m_calibrationStatus, &CalibrationStatus::loadRequested, this, &MainWindow::chooseCalibrationFile);
    connect(m_calibrationStatus, &CalibrationStatus::wizardRequested, this, [this] { openCalibrationWizard(); });
    connect(m_controller, &Controller::blockReady, this, &MainWindow::takeBlock);
    connect(m_controller, &Controller::strokeFinished, this, &MainWindow::takeStroke);
    connect(m_controller, &Controller::linkHealthChanged, this, &MainWindow::takeHealth);
    connect(m_controller, &Controller::recorderStatusChanged, this, &MainWindow::takeRecorderStatus);
    connect(m_controller, &Controller::stopped, this, &MainWindow::sourceStopped);
    connect(m_controller, &Controller::blockReady, m_navigation, &acquisition::LiveNavigation::addBlock);
    connect(m_controller, &Controller::strokeFinished, m_navigation, &acquisition::LiveNavigation::addStroke);
    connect(m_watchdog, &QTimer::timeout, this, &MainWindow::checkStale);
    m_watchdog->start(250);
}

void MainWindow::connectViews()
{
    connect(m_navigation, &acquisition::LiveNavigation::strokeChained, m_chain,
            [this](const dsp::StrokeResult& stroke, const dsp::ChainedStroke& chained) {
                m_chain->addStroke(chained, stroke.positionNavM);
            });
    connect(m_navigation, &acquisition::LiveNavigation::poseChanged, this, [this](const acquisition::TipPose& pose) {
        m_chain->showTip(pose);
        m_tipLabel->setText(tr("tip %1 ± %2 cm from the reference")
                                .arg(QLocale().toString(pose.distanceFromReferenceM * 100.0, 'f', 2),
                                     QLocale().toString(pose.distanceSigmaM * 100.0, 'f', 2)));
    });
    connect(m_navigation, &acquisition::LiveNavigation::referenceSet, this, [this](double tS) {
        m_chain->clear();
        m_controller->markReference(tS);
        statusBar()->showMessage(tr("Reference set at %1 s: the tip is the origin").arg(QLocale().toString(tS, 'f', 2)), 5000);
    });
    connect(m_strokes, &QAbstractItemModel::rowsInserted, m_table, [this] { m_table->scrollToBottom(); });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, &MainWindow::showSelectedStroke);
}

void MainWindow::restoreLastSession()
{
    // The active calibration of the last session.
    const QString calibrationPath = m_settings.calibrationPath();
    if (!calibrationPath.isEmpty()) {
        QString error;
        if (!loadCalibration(calibrationPath, error))
            statusBar()->showMessage(tr("Calibration not loaded: %1").arg(error), 10000);
    } else {
        setActiveCalibration({}, {});
    }
    m_sourcePanel->setConfig(m_settings.sourceConfig());
    m_recordLabel->setText(tr("not recording"));
    applyIgtlSettings();

    resize(1360, 860);
    const QByteArray geometry = m_settings.windowGeometry(QStringLiteral("main"));
    if (!geometry.isEmpty())
        restoreGeometry(geometry);
    showHealth();
}

MainWindow::~MainWindow()
{
    // The windows that feed on the live data go first, then the acquisition, so that no
    // signal reaches a half-destroyed window.
    delete m_wizard;
    delete m_review;
    disconnect(m_controller, nullptr, this, nullptr);
    delete m_controller;
}

void MainWindow::buildMenus()
{
    buildFileMenu();
    buildAcquisitionMenu();
    QMenu* calibration = menuBar()->addMenu(tr("&Calibration"));
    calibration->addAction(tr("Calibration &wizard…"), this, [this] { openCalibrationWizard(); });
    calibration->addAction(tr("&Load calibration…"), this, &MainWindow::chooseCalibrationFile);
    calibration->addAction(tr("&Clear calibration"), this, [this] { setActiveCalibration({}, {}); });
    buildViewMenu();
    buildSettingsMenu();
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About accelnav"), this, &MainWindow::showAbout);
}

void MainWindow::buildFileMenu()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Replay a session…"), this, &MainWindow::chooseReplay);
    file->addAction(tr("Re&view a session…"), QKeySequence::Open, this, &MainWindow::chooseReview);
    file->addAction(tr("New &experiment report…"), this, [this] { openExperimentReport(); });
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::buildAcquisitionMenu()
{
    QMenu* acquisition = menuBar()->addMenu(tr("&Acquisition"));
    m_connectAction = acquisition->addAction(tr("&Connect"), this, [this] {
        if (m_connected)
            disconnectSource();
        else
            connectSource(m_sourcePanel->config());
    });
    m_connectAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    acquisition->addAction(m_recordAction);
    QAction* reference = acquisition->addAction(tr("Set &reference"), this, &MainWindow::setReference);
    reference->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    reference->setObjectName(QStringLiteral("setReferenceAction"));
    reference->setToolTip(tr("The tip, held still, becomes the origin of the chained position"));
    acquisition->addAction(tr("Recording &folder…"), this, &MainWindow::chooseRecordDirectory);
    acquisition->addAction(tr("Refresh serial &ports"), m_sourcePanel, &SourcePanel::refreshPorts);
}

void MainWindow::buildViewMenu()
{
    QMenu* view = menuBar()->addMenu(tr("&View"));
    QAction* filtered = view->addAction(tr("&Filtered acceleration"));
    filtered->setCheckable(true);
    filtered->setChecked(m_settings.showFilteredAcceleration());
    connect(filtered, &QAction::toggled, this, [this](bool on) {
        m_plots->setShowFiltered(on);
        m_settings.setShowFilteredAcceleration(on);
    });
    QMenu* history = view->addMenu(tr("Plot &history"));
    auto* historyGroup = new QActionGroup(this);
    for (double s : {5.0, 10.0, 30.0, 60.0}) {
        QAction* a = history->addAction(tr("%1 s").arg(s));
        a->setCheckable(true);
        a->setChecked(std::abs(s - m_settings.plotHistoryS()) < 0.5);
        historyGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, s] {
            m_plots->setHistoryS(s);
            m_settings.setPlotHistoryS(s);
        });
    }
    view->addAction(tr("&Clear strokes"), this, [this] {
        m_strokes->clear();
        m_recentStrokes.clear();
        m_trajectory->clear();
        m_readout->clear();
    });
}

void MainWindow::buildSettingsMenu()
{
    QMenu* settings = menuBar()->addMenu(tr("&Settings"));
    QMenu* preset = settings->addMenu(tr("Live &preset"));
    auto* presetGroup = new QActionGroup(this);
    for (dsp::Preset p : {dsp::Preset::Improved, dsp::Preset::Thesis}) {
        QAction* a = preset->addAction(p == dsp::Preset::Improved ? tr("improved (default)") : tr("thesis (the seed's pipeline)"));
        a->setCheckable(true);
        a->setChecked(m_settings.livePreset() == p);
        presetGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, p] { setLivePreset(p); });
    }
    settings->addAction(tr("&OpenIGTLink…"), this, &MainWindow::chooseIgtlSettings);
    QMenu* language = settings->addMenu(tr("&Language"));
    auto* languageGroup = new QActionGroup(this);
    // Each language is named in its own tongue, so these two are not translated.
    const std::array<std::pair<QString, QString>, 3> languages{
        {{QString(), tr("System")}, {QStringLiteral("en"), QStringLiteral("English")}, {QStringLiteral("es"), QStringLiteral("Español")}}};
    for (const auto& [code, name] : languages) {
        QAction* a = language->addAction(name);
        a->setCheckable(true);
        a->setChecked(m_settings.language() == code);
        languageGroup->addAction(a);
        const QString chosen = code;
        connect(a, &QAction::triggered, this, [this, chosen] { setLanguage(chosen); });
    }
}

void MainWindow::buildStatusBar()
{
    m_linkState->setObjectName(QStringLiteral("linkState"));
    m_linkStats->setObjectName(QStringLiteral("linkStats"));
    m_stale->setObjectName(QStringLiteral("staleWarning"));
    m_stale->setStyleSheet(
        QStringLiteral("QLabel { color: white; background: #d62728; border-radius: 3px; padding: 1px 8px; font-weight: bold; }"));
    m_stale->setVisible(false);
    statusBar()->addWidget(m_linkState);
    statusBar()->addWidget(m_linkStats, 1);
    statusBar()->addWidget(m_stale);
    m_tipLabel = new QLabel(this);
    m_tipLabel->setObjectName(QStringLiteral("tipLabel"));
    m_igtlLabel = new QLabel(this);
    m_igtlLabel->setObjectName(QStringLiteral("igtlStatus"));
    m_gyroLabel = new QLabel(this);
    m_gyroLabel->setObjectName(QStringLiteral("gyroBiasStatus"));
    m_gyroLabel->setVisible(false);
    statusBar()->addPermanentWidget(m_gyroLabel);
    statusBar()->addPermanentWidget(m_tipLabel);
    statusBar()->addPermanentWidget(m_igtlLabel);
    statusBar()->addPermanentWidget(m_presetLabel);
    showPreset();
}

dsp::PipelineSettings MainWindow::livePipelineSettings() const
{
    dsp::PipelineSettings s = dsp::presetSettings(m_settings.livePreset());
    // The tilt estimate across each stroke is drawn in the live tilt plot.
    s.keepTraces = true;
    if (m_device.rangeG > 0.0)
        s.rangeG = m_device.rangeG;
    return s;
}

ConnectedDevice MainWindow::deviceFor(const SourceConfig& config) const
{
    ConnectedDevice d;
    switch (config.kind) {
    case SourceConfig::Kind::Simulated:
        d.name = QString::fromLatin1(acquisition::SimulatedSource::deviceName());
        d.rangeG = 2.0;
        break;
    case SourceConfig::Kind::Replay: {
        io::SessionReader reader;
        if (reader.open(config.replayPath.toStdString())) {
            d.name = QString::fromStdString(reader.metadata().device);
            d.rangeG = reader.metadata().rangeG.value_or(0.0);
        }
        break;
    }
    case SourceConfig::Kind::Serial:
        // The ZSTAR3 stick names no sensor board; the line protocol names nothing.
        if (config.protocol == SourceConfig::Protocol::Zstar3)
            d.name = QStringLiteral("ZSTAR3");
        break;
    }
    return d;
}

void MainWindow::connectSource(const SourceConfig& config)
{
    if (config.kind == SourceConfig::Kind::Serial && config.portName.isEmpty()) {
        statusBar()->showMessage(tr("Choose a serial port first"), 5000);
        return;
    }
    if (config.kind == SourceConfig::Kind::Replay && !QFileInfo::exists(config.replayPath)) {
        statusBar()->showMessage(tr("%1: no such file").arg(config.replayPath), 8000);
        return;
    }
    m_source = config;
    m_sourceStarted = true;
    m_device = deviceFor(config);
    m_calibrationStatus->setConnectedDevice(m_device);
    m_settings.setSourceConfig(config);
    m_sourcePanel->setConfig(config);
    m_plots->clear();
    m_gyroLabel->setVisible(false);
    m_sixAxis = false;
    showPreset();
    m_trajectory->clear();
    m_readout->clear();
    m_provisionalShown = false;
    // A new acquisition chains from its own start until a reference is set.
    m_navigation->reset();
    m_chain->clear();
    if (m_igtl)
        m_igtl->setAcquiring(true);
    applyLiveCalibration();
    m_controller->setPipelineSettings(livePipelineSettings());
    const QString recordPath = m_recordAction->isChecked() ? newRecordingPath() : QString();
    if (recordPath.isEmpty()) {
        m_controller->start(config);
    } else {
        m_controller->startRecordingFromTheFirstSample(config, recordPath);
        showRecordingTo(recordPath);
    }
    m_connected = true;
    m_sourcePanel->setConnected(true);
    m_connectAction->setText(tr("&Disconnect"));
    m_health = {};
    m_health.state = LinkHealth::State::Connecting;
    m_sinceHealth.restart();
    showHealth();
}

void MainWindow::disconnectSource()
{
    m_controller->stop();
    m_connected = false;
    m_sourcePanel->setConnected(false);
    m_connectAction->setText(tr("&Connect"));
}

void MainWindow::sourceStopped()
{
    // A replay or a finite simulation ended, or the user stopped: the panel is free again.
    m_connected = false;
    m_sourcePanel->setConnected(false);
    m_connectAction->setText(tr("&Connect"));
    if (m_health.state != LinkHealth::State::Finished)
        m_health.state = LinkHealth::State::Stopped;
    if (m_igtl)
        m_igtl->setAcquiring(false);
    showHealth();
}

void MainWindow::setReference()
{
    m_navigation->setReferenceNow();
}

bool MainWindow::applyIgtlSettings()
{
    delete m_igtl;
    m_igtl = nullptr;
    if (!m_settings.igtlEnabled()) {
        m_igtlLabel->setText(tr("OpenIGTLink off"));
        return true;
    }
    openigtlink::IgtlServer::Settings s;
    s.address = m_settings.igtlAddress();
    s.port = static_cast<quint16>(m_settings.igtlPort());
    s.rateHz = m_settings.igtlRateHz();
    m_igtl = new openigtlink::IgtlServer(s, this);
    connect(m_igtl, &openigtlink::IgtlServer::logMessage, this, [this](const QString& line) {
        qInfo("%s", qPrintable(line));
        statusBar()->showMessage(line, 5000);
    });
    if (!m_igtl->start()) {
        const QString reason = m_igtl->errorString();
        delete m_igtl;
        m_igtl = nullptr;
        m_igtlLabel->setText(tr("OpenIGTLink: not serving"));
        m_igtlLabel->setToolTip(reason);
        statusBar()->showMessage(reason, 10000);
        return false;
    }
    connect(m_igtl, &openigtlink::IgtlServer::clientCountChanged, this, &MainWindow::showIgtlClients);
    connect(m_navigation, &acquisition::LiveNavigation::poseChanged, m_igtl, &openigtlink::IgtlServer::setPose);
    connect(m_navigation, &acquisition::LiveNavigation::strokeChained, m_igtl, &openigtlink::IgtlServer::publishStroke);
    m_igtl->setAcquiring(m_connected);
    m_igtlLabel->setToolTip(tr("StylusTipToReference (TRANSFORM, mm) at %1 Hz and StrokeResult (STRING)")
                                .arg(QLocale().toString(s.rateHz, 'f', 0)));
    showIgtlClients(0);
    return true;
}

void MainWindow::showIgtlClients(int clients)
{
    if (m_igtl)
        m_igtlLabel->setText(tr("OpenIGTLink %1 · clients: %2").arg(m_igtl->endpoint()).arg(clients));
}

QString MainWindow::igtlStatusText() const
{
    return m_igtlLabel->text();
}

void MainWindow::chooseIgtlSettings()
{
    IgtlSettingsDialog::Values values;
    values.enabled = m_settings.igtlEnabled();
    values.address = m_settings.igtlAddress();
    values.port = m_settings.igtlPort();
    values.rateHz = m_settings.igtlRateHz();
    IgtlSettingsDialog dialog(values, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const IgtlSettingsDialog::Values chosen = dialog.values();
    m_settings.setIgtlEnabled(chosen.enabled);
    m_settings.setIgtlAddress(chosen.address);
    m_settings.setIgtlPort(chosen.port);
    m_settings.setIgtlRateHz(chosen.rateHz);
    applyIgtlSettings();
}

QString MainWindow::gyroBiasText(const acquisition::FilterPose& pose)
{
    const QLocale locale;
    auto dps = [&locale](double v) { return locale.toString(v, 'f', 2); };
    QString text = tr("gyro bias x %1 y %2 z %3 °/s")
                       .arg(dps(pose.gyroBiasDps.x()), dps(pose.gyroBiasDps.y()), dps(pose.gyroBiasDps.z()));
    const double sigmaDps = pose.gyroBiasSigmaDps.maxCoeff();
    if (sigmaDps > kSettledGyroBiasSigmaDps)
        text += QStringLiteral(" ") + tr("(settling, ±%1 °/s)").arg(dps(sigmaDps));
    return text;
}

void MainWindow::showGyroBias(const acquisition::LiveBlock& block)
{
    // A 6-axis pointer only; until the filter has levelled at the first rest there is no estimate yet.
    if (!block.rateDps.empty() && !m_sixAxis) {
        m_sixAxis = true;
        showPreset();
    }
    if (block.filterPose)
        m_gyroLabel->setText(gyroBiasText(*block.filterPose));
    else if (!block.rateDps.empty() && !m_gyroLabel->isVisible())
        m_gyroLabel->setText(tr("gyro bias: waiting for the first rest"));
    else
        return;
    m_gyroLabel->setVisible(true);
}

void MainWindow::showPreset()
{
    // A 6-axis pointer runs preset imu whatever the accelerometer preset is, unless it is the
    // thesis's (acquisition/live_pipeline.h): the label says what runs.
    const dsp::Preset chosen = m_settings.livePreset();
    const dsp::Preset running = m_sixAxis && chosen != dsp::Preset::Thesis ? dsp::Preset::Imu : chosen;
    m_presetLabel->setText(tr("preset: %1").arg(QString::fromLatin1(dsp::toString(running))));
}

void MainWindow::takeBlock(const acquisition::LiveBlock& block)
{
    m_sinceHealth.restart();
    m_plots->appendBlock(block);
    showGyroBias(block);
    if (block.inStroke && block.provisional) {
        m_trajectory->showProvisional(*block.provisional);
        m_readout->showProvisional(*block.provisional);
        m_provisionalShown = true;
    }
    // Every block carries the health; the status bar is redrawn at a few hertz.
    const bool changed = block.health.state != m_health.state;
    m_health = block.health;
    if (changed || !m_sinceHealthShown.isValid() || m_sinceHealthShown.elapsed() >= 250)
        showHealth();
}

void MainWindow::takeStroke(const dsp::StrokeResult& stroke)
{
    ++m_strokesFinished;
    m_plots->addStroke(stroke);
    m_trajectory->showStroke(stroke);
    m_readout->showStroke(stroke);
    m_provisionalShown = false;
    // The table keeps the numbers only: the per-sample traces went to the plots; the
    // newest paths are kept so a row can be shown again.
    m_strokes->append(stroke);
    dsp::StrokeResult kept = stroke;
    kept.traces = {};
    m_recentStrokes.push_back(std::move(kept));
    while (m_recentStrokes.size() > kRecentStrokes)
        m_recentStrokes.pop_front();
}

void MainWindow::showSelectedStroke()
{
    const QModelIndex current = m_table->currentIndex();
    if (!current.isValid())
        return;
    const int index = m_strokes->row(current.row()).index;
    for (const dsp::StrokeResult& s : m_recentStrokes) {
        if (s.index == index) {
            m_trajectory->showStroke(s);
            m_readout->showStroke(s);
            return;
        }
    }
}

void MainWindow::takeHealth(const LinkHealth& health)
{
    m_sinceHealth.restart();
    m_health = health;
    showHealth();
}

void MainWindow::takeRecorderStatus(const acquisition::RecorderStatus& status)
{
    if (!status.error.isEmpty()) {
        m_recordLabel->setText(tr("⚠ %1").arg(SourceMessages::translate(status.error)));
        m_recordLabel->setStyleSheet(QStringLiteral("color: #b01e1e;"));
        return;
    }
    m_recordLabel->setStyleSheet(status.recording ? QStringLiteral("color: #b01e1e; font-weight: bold;") : QString());
    m_recordLabel->setText(status.recording ? tr("● %1 (%2 samples)").arg(QDir::toNativeSeparators(status.path)).arg(status.samplesWritten)
                           : status.path.isEmpty() ? tr("not recording")
                                                   : tr("saved %1").arg(QDir::toNativeSeparators(status.path)));
    m_recordLabel->setToolTip(status.path);
    if (m_recordAction->isChecked() != status.recording && !status.recording && !m_connected) {
        const QSignalBlocker block(m_recordAction);
        m_recordAction->setChecked(false);
    }
}

void MainWindow::toggleRecording(bool on)
{
    if (!on) {
        m_controller->stopRecording();
        return;
    }
    const QString path = newRecordingPath();
    if (path.isEmpty())
        return;
    m_controller->startRecording(path);
    showRecordingTo(path);
}

QString MainWindow::newRecordingPath()
{
    const QString directory = m_settings.recordDirectory();
    if (!QDir().mkpath(directory)) {
        statusBar()->showMessage(tr("%1: the folder cannot be created").arg(directory), 8000);
        const QSignalBlocker block(m_recordAction);
        m_recordAction->setChecked(false);
        return {};
    }
    return QDir(directory).filePath(
        QStringLiteral("accelnav-%1.csv").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
}

void MainWindow::showRecordingTo(const QString& path)
{
    m_recordLabel->setText(tr("● %1").arg(QDir::toNativeSeparators(path)));
}

void MainWindow::showHealth()
{
    m_sinceHealthShown.restart();
    const QLocale locale;
    m_linkState->setText(stateText(m_health.state));
    m_linkState->setStyleSheet(stateStyle(m_health.state));
    QStringList parts;
    // The source's note often names the source already ("simulated pointer (seed 1)").
    if (!m_health.sourceName.isEmpty() && !m_health.message.startsWith(m_health.sourceName))
        parts.append(SourceMessages::translate(m_health.sourceName));
    parts.append(tr("%1 Hz").arg(locale.toString(m_health.measuredRateHz, 'f', 1)));
    parts.append(tr("%1 samples").arg(m_health.samples));
    parts.append(tr("%1 bad frames").arg(m_health.badFrames));
    parts.append(tr("%1 dropped").arg(m_health.droppedSamples));
    if (m_health.reconnects > 0)
        parts.append(tr("%1 reconnects").arg(m_health.reconnects));
    if (!m_health.message.isEmpty())
        parts.append(SourceMessages::translate(m_health.message));
    m_linkStats->setText(parts.join(QStringLiteral(" · ")));
    checkStale();
}

void MainWindow::checkStale()
{
    // The worker says Stale when the source goes quiet; if the worker itself goes quiet
    // (it should never), the console says so too.
    const bool connectedState =
        m_health.state == LinkHealth::State::Connected || m_health.state == LinkHealth::State::Stale;
    const double guiSilenceS = m_sinceHealth.isValid() ? static_cast<double>(m_sinceHealth.elapsed()) / 1000.0 : 0.0;
    QString text;
    if (m_connected && m_health.state == LinkHealth::State::Stale)
        text = tr("⚠ NO DATA for %1 s — check the pointer and the receiver")
                   .arg(QLocale().toString(m_health.lastSampleAgeS, 'f', 1));
    else if (m_connected && m_health.state == LinkHealth::State::Disconnected)
        text = tr("⚠ DISCONNECTED — retrying");
    else if (m_connected && connectedState && guiSilenceS > kGuiStaleS)
        text = tr("⚠ NO DATA for %1 s").arg(QLocale().toString(guiSilenceS, 'f', 1));
    m_stale->setText(text);
    m_stale->setVisible(!text.isEmpty());
}

QString MainWindow::staleWarningText() const
{
    return m_stale->isVisibleTo(this) ? m_stale->text() : QString();
}

QString MainWindow::recordingText() const
{
    return m_recordLabel->text();
}

bool MainWindow::loadCalibration(const QString& path, QString& error)
{
    dsp::Calibration c;
    if (const auto failure = io::readCalibration(path.toStdString(), c)) {
        error = QString::fromStdString(failure->toString());
        return false;
    }
    setActiveCalibration(c, path);
    return true;
}

void MainWindow::setActiveCalibration(const dsp::Calibration& calibration, const QString& path)
{
    m_calibration = calibration;
    m_calibrationPath = calibration.model == dsp::CalibrationModel::Identity ? QString() : path;
    m_settings.setCalibrationPath(m_calibrationPath);
    applyLiveCalibration();
    if (m_review)
        m_review->setCalibration(m_calibration, m_calibrationPath);
}

void MainWindow::applyLiveCalibration()
{
    // The simulated pointer comes with its own device's calibration, as a factory would
    // give it; a calibration the user chose always wins, and a real pointer never gets it.
    const std::optional<dsp::Calibration> factory =
        m_sourceStarted ? acquisition::SimulatedSource::factoryCalibrationFor(m_source, m_calibration) : std::nullopt;
    if (factory) {
        m_liveCalibration = *factory;
        m_calibrationStatus->setCalibration(m_liveCalibration, {}, CalibrationOrigin::SimulatedFactory);
    } else {
        m_liveCalibration = m_calibration;
        m_calibrationStatus->setCalibration(m_liveCalibration, m_calibrationPath, CalibrationOrigin::File);
    }
    m_controller->setCalibration(m_liveCalibration);
}

void MainWindow::holdSimulatedPoses(double wizardHoldS)
{
    // While the wizard is open the simulated pointer holds the calibration poses, each a
    // little longer than the wizard's hold time so that it is captured and refined; it
    // makes strokes again once the wizard closes (wizardHoldS 0).
    if (!m_connected || m_source.kind != SourceConfig::Kind::Simulated)
        return;
    const double poseHoldS = wizardHoldS > 0.0 ? wizardHoldS + kSimulatedPoseMarginS : 0.0;
    if (std::abs(poseHoldS - m_source.simulatorPoseHoldS) < 1e-9)
        return;
    SourceConfig c = m_source;
    c.simulatorPoseHoldS = poseHoldS;
    connectSource(c);
}

void MainWindow::pivotSimulatedPointer(bool pivoting)
{
    // While the wizard's pivot page is shown the simulated pointer pivots about its still
    // tip; it goes back to what it did before once the page is left.
    if (!m_connected || m_source.kind != SourceConfig::Kind::Simulated || m_source.simulatorPivoting == pivoting)
        return;
    SourceConfig c = m_source;
    c.simulatorPivoting = pivoting;
    connectSource(c);
}

CalibrationWizard* MainWindow::openCalibrationWizard()
{
    if (m_wizard) {
        m_wizard->raise();
        m_wizard->activateWindow();
        return m_wizard;
    }
    CalibrationWizardOptions options;
    options.deviceName = m_device.name;
    options.rangeG = m_device.rangeG > 0.0 ? m_device.rangeG : 2.0;
    // A 6-axis pointer's pivot step reads the tip against gravity: the full model, whose
    // cross-axis terms the six-position one lacks (docs/pipeline.md §15), unless chosen otherwise there.
    options.model = m_sixAxis || (m_source.kind == SourceConfig::Kind::Simulated && m_source.simulatorSixAxis)
        ? dsp::CalibrationModel::Full
        : m_settings.wizardModel();
    options.holdS = m_settings.wizardHoldS();
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(folder);
    options.savePath = QDir(folder).filePath(
        QStringLiteral("calibration-%1.json").arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"))));
    auto* wizard = new CalibrationWizard(*m_feed, options, this);
    wizard->setAttribute(Qt::WA_DeleteOnClose);
    wizard->setWindowModality(Qt::NonModal);
    connect(wizard, &CalibrationWizard::calibrationSaved, this,
            [this](const dsp::Calibration& c, const QString& path, bool activate) {
                if (activate)
                    setActiveCalibration(c, path);
                statusBar()->showMessage(tr("Calibration saved to %1").arg(path), 8000);
            });
    connect(wizard, &CalibrationWizard::replayRequested, this, [this](const QString& path) {
        SourceConfig c = m_sourcePanel->config();
        c.kind = SourceConfig::Kind::Replay;
        c.replayPath = path;
        c.replayRealTime = true;
        connectSource(c);
    });
    connect(wizard, &QWizard::finished, this, [this, wizard] {
        m_settings.setWizardModel(wizard->model());
        m_settings.setWizardHoldS(wizard->capture().settings().holdS);
        holdSimulatedPoses(0.0);
    });
    connect(wizard, &CalibrationWizard::captureConfigured, this, &MainWindow::holdSimulatedPoses);
    connect(wizard, &CalibrationWizard::pivotStepActive, this, &MainWindow::pivotSimulatedPointer);
    m_wizard = wizard;
    holdSimulatedPoses(wizard->capture().settings().holdS);
    wizard->show();
    return wizard;
}

SessionReviewWindow* MainWindow::openSessionReview(const QString& path)
{
    if (!m_review) {
        m_review = new SessionReviewWindow(m_settings, nullptr);
        m_review->setAttribute(Qt::WA_DeleteOnClose);
        if (m_calibration.model != dsp::CalibrationModel::Identity)
            m_review->setCalibration(m_calibration, m_calibrationPath);
    }
    m_review->show();
    m_review->raise();
    if (!path.isEmpty())
        m_review->openSession(path);
    return m_review;
}

ExperimentReportWindow* MainWindow::openExperimentReport()
{
    auto* window = new ExperimentReportWindow(m_settings, nullptr);
    window->setAttribute(Qt::WA_DeleteOnClose);
    window->setCalibration(m_calibration, m_calibrationPath);
    connect(window, &ExperimentReportWindow::strokeOpened, this, &MainWindow::reviewReportStroke);
    window->show();
    return window;
}

SessionReviewWindow* MainWindow::reviewReportStroke(const QString& session, const dsp::PipelineChoice& choice,
                                                    int strokeIndex)
{
    SessionReviewWindow* review = openSessionReview();
    ReviewChoice reviewChoice;
    static_cast<dsp::PipelineChoice&>(reviewChoice) = choice;
    review->setChoice(reviewChoice);
    // The review runs in the background, perhaps first on the session it had open; the
    // stroke is selected once the run of this session with this choice is in.
    auto connection = std::make_shared<QMetaObject::Connection>();
    *connection = connect(review, &SessionReviewWindow::runFinished, review, [review, session, choice, strokeIndex, connection] {
        const ReviewRun* run = review->currentRun();
        if (!review->session() || review->session()->path != session || !run
            || static_cast<const dsp::PipelineChoice&>(run->choice) != choice)
            return;
        disconnect(*connection);
        review->selectStroke(strokeIndex);
    });
    review->openSession(session);
    return review;
}

bool MainWindow::saveScreenshot(const QString& path)
{
    m_refresher->flushNow();
    QApplication::processEvents();
    const QPixmap picture = grab();
    return !picture.isNull() && picture.save(path, "PNG");
}

void MainWindow::chooseCalibrationFile()
{
    const QString start = m_calibrationPath.isEmpty() ? m_settings.sessionDirectory() : m_calibrationPath;
    if (const auto chosen = FileChoosers::calibrationToRead(this, tr("Load a calibration"), start))
        setActiveCalibration(chosen->calibration, chosen->path);
}

void MainWindow::chooseReplay()
{
    const QString path = FileChoosers::sessionToOpen(this, tr("Replay a session"), m_settings.sessionDirectory());
    if (path.isEmpty())
        return;
    m_settings.setSessionDirectory(QFileInfo(path).absolutePath());
    SourceConfig c = m_sourcePanel->config();
    c.kind = SourceConfig::Kind::Replay;
    c.replayPath = path;
    if (m_connected)
        disconnectSource();
    connectSource(c);
}

void MainWindow::chooseReview()
{
    const QString path = FileChoosers::sessionToOpen(this, tr("Review a session"), m_settings.sessionDirectory());
    if (!path.isEmpty())
        openSessionReview(path);
}

void MainWindow::chooseRecordDirectory()
{
    const QString directory =
        QFileDialog::getExistingDirectory(this, tr("Folder for recordings"), m_settings.recordDirectory());
    if (!directory.isEmpty())
        m_settings.setRecordDirectory(directory);
}

void MainWindow::setLivePreset(dsp::Preset preset)
{
    m_settings.setLivePreset(preset);
    showPreset();
    m_controller->setPipelineSettings(livePipelineSettings());
}

void MainWindow::setLanguage(const QString& language)
{
    m_settings.setLanguage(language);
    QMessageBox::information(this, tr("Language"), tr("The language changes the next time accelnav starts."));
}

void MainWindow::showAbout()
{
    QMessageBox::about(
        this, tr("About accelnav"),
        tr("<h3>accelnav %1</h3><p>Navigation console for a hand-held surgical pointer with a 3-axis MEMS "
           "accelerometer: calibration, live strokes with their length and uncertainty, and offline review.</p>"
           "<p>After the thesis “Localizador espacial para cirugía basado en acelerometría MEMS”.</p>"
           "<p>How a stroke is measured, with the thesis's equations: docs/pipeline.md; the session and "
           "calibration files: docs/formats.md.</p>")
            .arg(QStringLiteral(ACCELNAV_VERSION)));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    m_settings.setWindowGeometry(QStringLiteral("main"), saveGeometry());
    m_settings.setSourceConfig(m_sourcePanel->config());
    if (m_review)
        m_review->close();
    m_controller->stop();
    QMainWindow::closeEvent(event);
}

} // namespace accelnav::ui
