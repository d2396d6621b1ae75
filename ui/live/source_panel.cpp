#include "ui/live/source_panel.h"

#include "ui/widgets/enum_combo.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStyle>
#include <QToolButton>

namespace accelnav::ui {

using acquisition::SourceConfig;

SourcePanel::SourcePanel(QWidget* parent)
    : QWidget(parent)
    , m_kind(new QComboBox(this))
    , m_pages(new QStackedWidget(this))
    , m_seed(new QSpinBox(this))
    , m_sixAxis(new QCheckBox(tr("6-axis pointer (gyroscope)"), this))
    , m_port(new QComboBox(this))
    , m_refresh(new QToolButton(this))
    , m_protocol(new QComboBox(this))
    , m_baud(new QComboBox(this))
    , m_replayPath(new QLineEdit(this))
    , m_replayRealTime(new QCheckBox(tr("real time"), this))
    , m_connect(new QPushButton(tr("Connect"), this))
{
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(new QLabel(tr("Source:"), this));
    m_kind->addItem(tr("Simulated pointer"), static_cast<int>(SourceConfig::Kind::Simulated));
    m_kind->addItem(tr("Serial port"), static_cast<int>(SourceConfig::Kind::Serial));
    m_kind->addItem(tr("Replay file"), static_cast<int>(SourceConfig::Kind::Replay));
    m_kind->setObjectName(QStringLiteral("sourceKind"));
    layout->addWidget(m_kind);

    m_pages->addWidget(buildSimulatedPage());
    m_pages->addWidget(buildSerialPage());
    m_pages->addWidget(buildReplayPage());
    layout->addWidget(m_pages, 1);
    m_connect->setObjectName(QStringLiteral("connectButton"));
    m_connect->setMinimumWidth(110);
    layout->addWidget(m_connect);

    connect(m_kind, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);
    connect(m_refresh, &QToolButton::clicked, this, &SourcePanel::refreshPorts);
    connect(m_connect, &QPushButton::clicked, this, &SourcePanel::toggleConnection);
    refreshPorts();
}

/// Simulated pointer: the seed picks the device and the strokes; 6-axis adds a gyroscope and a tip offset.
QWidget* SourcePanel::buildSimulatedPage()
{
    auto* simulated = new QWidget(this);
    auto* simLayout = new QHBoxLayout(simulated);
    simLayout->setContentsMargins(0, 0, 0, 0);
    simLayout->addWidget(new QLabel(tr("seed"), simulated));
    m_seed->setRange(1, 1000000);
    m_seed->setToolTip(tr("The simulated device and its strokes follow from the seed"));
    simLayout->addWidget(m_seed);
    m_sixAxis->setObjectName(QStringLiteral("simulatorSixAxis"));
    m_sixAxis->setToolTip(tr("A simulated pointer with an accelerometer and a gyroscope at 200 Hz, its tip a few "
                             "centimetres from the sensor; it turns while drawing and about its tip between strokes"));
    simLayout->addWidget(m_sixAxis);
    simLayout->addStretch();
    return simulated;
}

/// Serial port: the list, refresh, protocol and baud.
QWidget* SourcePanel::buildSerialPage()
{
    auto* serial = new QWidget(this);
    auto* serialLayout = new QHBoxLayout(serial);
    serialLayout->setContentsMargins(0, 0, 0, 0);
    m_port->setEditable(true);
    m_port->setMinimumContentsLength(14);
    m_port->setToolTip(tr("Serial device; a path such as /dev/ttyACM0 or a symbolic link may be typed"));
    m_port->setObjectName(QStringLiteral("serialPort"));
    serialLayout->addWidget(m_port);
    m_refresh->setIcon(style()->standardIcon(QStyle::SP_BrowserReload));
    m_refresh->setToolTip(tr("Refresh the list of serial ports"));
    serialLayout->addWidget(m_refresh);
    addEnumItems<SourceConfig::Protocol>(*m_protocol, [](SourceConfig::Protocol p) {
        return p == SourceConfig::Protocol::Line ? tr("Line protocol") : tr("ZSTAR3 burst");
    });
    serialLayout->addWidget(m_protocol);
    m_baud->setEditable(true);
    m_baud->addItem(tr("default baud"), 0);
    for (int baud : {9600, 19200, 38400, 57600, 115200, 230400, 460800})
        m_baud->addItem(QString::number(baud), baud);
    m_baud->setToolTip(tr("Baud rate; the default is 38400 for the ZSTAR3 and 115200 for the line protocol"));
    serialLayout->addWidget(m_baud);
    return serial;
}

/// Replay of a session file.
QWidget* SourcePanel::buildReplayPage()
{
    auto* replay = new QWidget(this);
    auto* replayLayout = new QHBoxLayout(replay);
    replayLayout->setContentsMargins(0, 0, 0, 0);
    m_replayPath->setPlaceholderText(tr("session file (.csv)"));
    m_replayPath->setMinimumWidth(180);
    replayLayout->addWidget(m_replayPath, 1);
    auto* browse = new QToolButton(replay);
    browse->setText(tr("…"));
    browse->setToolTip(tr("Choose a session file to replay"));
    replayLayout->addWidget(browse);
    connect(browse, &QToolButton::clicked, this, &SourcePanel::browseReplay);
    m_replayRealTime->setChecked(true);
    m_replayRealTime->setToolTip(tr("Replay at the recorded speed; unchecked: as fast as possible"));
    replayLayout->addWidget(m_replayRealTime);
    return replay;
}

SourceConfig SourcePanel::config() const
{
    SourceConfig c;
    c.kind = static_cast<SourceConfig::Kind>(m_kind->currentData().toInt());
    c.simulatorSeed = static_cast<quint64>(m_seed->value());
    c.simulatorSixAxis = m_sixAxis->isChecked();
    const QVariant portData = m_port->currentData();
    c.portName = portData.isValid() && m_port->currentText() == m_port->itemText(m_port->currentIndex())
        ? portData.toString()
        : m_port->currentText().trimmed();
    c.protocol = static_cast<SourceConfig::Protocol>(m_protocol->currentData().toInt());
    bool ok = false;
    const int typed = m_baud->currentText().toInt(&ok);
    c.baud = ok && typed > 0 ? typed : m_baud->currentData().toInt();
    c.replayPath = m_replayPath->text().trimmed();
    c.replayRealTime = m_replayRealTime->isChecked();
    return c;
}

void SourcePanel::setConfig(const SourceConfig& config)
{
    m_kind->setCurrentIndex(std::max(0, m_kind->findData(static_cast<int>(config.kind))));
    m_seed->setValue(static_cast<int>(std::clamp<quint64>(config.simulatorSeed, 1, 1000000)));
    m_sixAxis->setChecked(config.simulatorSixAxis);
    if (!config.portName.isEmpty()) {
        int i = m_port->findData(config.portName);
        if (i < 0) {
            m_port->addItem(config.portName, config.portName);
            i = m_port->count() - 1;
        }
        m_port->setCurrentIndex(i);
    }
    m_protocol->setCurrentIndex(std::max(0, m_protocol->findData(static_cast<int>(config.protocol))));
    const int baudIndex = m_baud->findData(config.baud);
    if (baudIndex >= 0)
        m_baud->setCurrentIndex(baudIndex);
    else
        m_baud->setEditText(QString::number(config.baud));
    m_replayPath->setText(config.replayPath);
    m_replayRealTime->setChecked(config.replayRealTime);
}

void SourcePanel::setConnected(bool connected)
{
    m_connected = connected;
    m_connect->setText(connected ? tr("Disconnect") : tr("Connect"));
    m_kind->setEnabled(!connected);
    m_pages->setEnabled(!connected);
}

void SourcePanel::refreshPorts()
{
    const QString current = config().portName;
    m_port->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        QString label = info.systemLocation();
        if (!info.description().isEmpty())
            label += QStringLiteral(" — ") + info.description();
        m_port->addItem(label, info.systemLocation());
    }
    if (!current.isEmpty()) {
        int i = m_port->findData(current);
        if (i < 0) {
            m_port->addItem(current, current);
            i = m_port->count() - 1;
        }
        m_port->setCurrentIndex(i);
    }
}

void SourcePanel::browseReplay()
{
    const QString start = m_replayPath->text().isEmpty() ? QString() : QFileInfo(m_replayPath->text()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Replay a session"), start,
                                                      tr("Sessions (*.csv);;All files (*)"));
    if (!path.isEmpty())
        m_replayPath->setText(path);
}

void SourcePanel::toggleConnection()
{
    if (m_connected)
        emit disconnectRequested();
    else
        emit connectRequested(config());
}

} // namespace accelnav::ui
