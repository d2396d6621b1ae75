#pragma once

// Settings ▸ OpenIGTLink: whether the console serves the tip pose, on which address and
// port, and how many TRANSFORMs per second. The address says plainly who can connect.

#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace accelnav::ui {

/// The OpenIGTLink server's settings, edited.
class IgtlSettingsDialog final : public QDialog {
    Q_OBJECT
public:
    struct Values {
        bool enabled = false;
        QString address = QStringLiteral("127.0.0.1");
        int port = 18944;
        double rateHz = 30.0;
    };

    explicit IgtlSettingsDialog(const Values& values, QWidget* parent = nullptr);

    [[nodiscard]] Values values() const;

private:
    void explainAddress();

    QCheckBox* m_enabled;
    QLineEdit* m_address;
    QSpinBox* m_port;
    QDoubleSpinBox* m_rate;
    QLabel* m_note;
};

} // namespace accelnav::ui
