#pragma once

// The source picker: the simulated pointer (the default; accelerometer only or 6-axis), a serial port with its
// protocol and baud rate (the port list refreshes on demand), or the replay of a session
// file; and the connect/disconnect button.

#include "acquisition/live_types.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QToolButton;

namespace accelnav::ui {

/// Edits a SourceConfig and asks for (dis)connection.
class SourcePanel final : public QWidget {
    Q_OBJECT
public:
    explicit SourcePanel(QWidget* parent = nullptr);

    /// The source as configured in the widgets.
    [[nodiscard]] acquisition::SourceConfig config() const;
    void setConfig(const acquisition::SourceConfig& config);
    /// Connected: the button says Disconnect and the choices are locked.
    void setConnected(bool connected);
    [[nodiscard]] bool isConnected() const { return m_connected; }

public slots:
    /// Lists the serial ports again (QSerialPortInfo), keeping the current choice.
    void refreshPorts();

signals:
    void connectRequested(const accelnav::acquisition::SourceConfig& config);
    void disconnectRequested();

private:
    QWidget* buildSimulatedPage();
    QWidget* buildSerialPage();
    QWidget* buildReplayPage();
    void browseReplay();
    void toggleConnection();

    QComboBox* m_kind;
    QStackedWidget* m_pages;
    QSpinBox* m_seed;
    QCheckBox* m_sixAxis;
    QComboBox* m_port;
    QToolButton* m_refresh;
    QComboBox* m_protocol;
    QComboBox* m_baud;
    QLineEdit* m_replayPath;
    QCheckBox* m_replayRealTime;
    QPushButton* m_connect;
    bool m_connected = false;
};

} // namespace accelnav::ui
