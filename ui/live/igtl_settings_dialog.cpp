#include "ui/live/igtl_settings_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHostAddress>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QVBoxLayout>

namespace accelnav::ui {

IgtlSettingsDialog::IgtlSettingsDialog(const Values& values, QWidget* parent)
    : QDialog(parent)
    , m_enabled(new QCheckBox(tr("Serve the tip pose over OpenIGTLink"), this))
    , m_address(new QLineEdit(values.address, this))
    , m_port(new QSpinBox(this))
    , m_rate(new QDoubleSpinBox(this))
    , m_note(new QLabel(this))
{
    setWindowTitle(tr("OpenIGTLink"));
    setObjectName(QStringLiteral("igtlSettingsDialog"));
    m_enabled->setChecked(values.enabled);
    m_enabled->setObjectName(QStringLiteral("igtlEnabled"));
    m_address->setObjectName(QStringLiteral("igtlAddress"));
    m_port->setObjectName(QStringLiteral("igtlPort"));
    m_port->setRange(1, 65535);
    m_port->setValue(values.port);
    m_rate->setRange(1.0, 1000.0);
    m_rate->setDecimals(0);
    m_rate->setSuffix(tr(" Hz"));
    m_rate->setValue(values.rateHz);
    m_note->setWordWrap(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Address"), m_address);
    form->addRow(tr("Port"), m_port);
    form->addRow(tr("TRANSFORM rate"), m_rate);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_enabled);
    layout->addLayout(form);
    layout->addWidget(m_note);
    layout->addWidget(new QLabel(tr("3D Slicer: OpenIGTLinkIF, a client connector to this address and port; "
                                    "the transform is StylusTipToReference (mm), each stroke's result the text StrokeResult."),
                                 this));
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_address, &QLineEdit::textChanged, this, &IgtlSettingsDialog::explainAddress);
    explainAddress();
}

IgtlSettingsDialog::Values IgtlSettingsDialog::values() const
{
    Values v;
    v.enabled = m_enabled->isChecked();
    v.address = m_address->text().trimmed();
    v.port = m_port->value();
    v.rateHz = m_rate->value();
    return v;
}

void IgtlSettingsDialog::explainAddress()
{
    const QHostAddress address(m_address->text().trimmed());
    if (address.isNull())
        m_note->setText(tr("Not an IP address: the server will not start."));
    else if (address.isLoopback())
        m_note->setText(tr("Only programs on this computer can connect."));
    else
        m_note->setText(tr("⚠ Other computers on the network can connect and read the pointer's position."));
}

} // namespace accelnav::ui
