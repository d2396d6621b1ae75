#include "ui/live/stroke_readout.h"

#include "ui/widgets/stroke_warnings.h"

#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace accelnav::ui {

StrokeReadout::StrokeReadout(QWidget* parent)
    : QFrame(parent)
    , m_caption(new QLabel(this))
    , m_value(new QLabel(this))
    , m_detail(new QLabel(this))
{
    setFrameShape(QFrame::StyledPanel);
    setAutoFillBackground(true);
    QPalette p = palette();
    p.setColor(QPalette::Window, QColor(0x10, 0x1c, 0x2a));
    p.setColor(QPalette::WindowText, Qt::white);
    setPalette(p);
    m_caption->setAlignment(Qt::AlignCenter);
    m_value->setAlignment(Qt::AlignCenter);
    m_detail->setAlignment(Qt::AlignCenter);
    m_detail->setWordWrap(true);
    m_value->setObjectName(QStringLiteral("strokeReadoutValue"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 4, 8, 6);
    layout->setSpacing(0);
    layout->addWidget(m_caption);
    layout->addWidget(m_value, 1);
    layout->addWidget(m_detail);
    setMinimumHeight(110);
    clear();
}

void StrokeReadout::showStroke(const dsp::StrokeResult& stroke)
{
    const QLocale locale;
    m_provisional = false;
    m_caption->setText(tr("Stroke %1").arg(stroke.index + 1));
    m_value->setText(tr("%1 ± %2 cm").arg(locale.toString(stroke.distanceCm(), 'f', 2),
                                          locale.toString(stroke.uncertaintyCm, 'f', 2)));
    m_value->setStyleSheet(QStringLiteral("color: #ffffff;"));
    QString detail = tr("%1 s · tilt change %2° · path %3 cm")
                         .arg(locale.toString(stroke.durationS(), 'f', 2), locale.toString(stroke.tiltChangeDeg, 'f', 1),
                              locale.toString(stroke.pathLengthCm(), 'f', 2));
    if (!stroke.warnings.empty())
        detail += QStringLiteral("  ⚠ ") + StrokeWarnings::joined(stroke.warnings);
    m_detail->setText(detail);
    m_detail->setStyleSheet(stroke.warnings.empty() ? QStringLiteral("color: #b8c7d6;") : QStringLiteral("color: #ffb347;"));
    fitFont();
}

void StrokeReadout::showProvisional(const dsp::StrokeResult& stroke)
{
    const QLocale locale;
    m_provisional = true;
    m_caption->setText(tr("Stroke %1 — measuring…").arg(stroke.index + 1));
    m_value->setText(tr("%1 cm").arg(locale.toString(stroke.distanceCm(), 'f', 1)));
    m_value->setStyleSheet(QStringLiteral("color: #8aa0b4; font-style: italic;"));
    m_detail->setText(tr("provisional, the compensated value follows when the button is released"));
    m_detail->setStyleSheet(QStringLiteral("color: #8aa0b4;"));
    fitFont();
}

void StrokeReadout::clear()
{
    m_provisional = false;
    m_caption->setText(tr("Last stroke"));
    m_value->setText(QStringLiteral("—"));
    m_value->setStyleSheet(QStringLiteral("color: #8aa0b4;"));
    m_detail->setText(tr("hold the button while drawing a stroke"));
    m_detail->setStyleSheet(QStringLiteral("color: #8aa0b4;"));
    fitFont();
}

QString StrokeReadout::valueText() const
{
    return m_value->text();
}

void StrokeReadout::resizeEvent(QResizeEvent* event)
{
    QFrame::resizeEvent(event);
    fitFont();
}

void StrokeReadout::fitFont()
{
    // As large as the space allows: about half the height, and the text must fit the width.
    const int available = std::max(20, height() - m_caption->sizeHint().height() - m_detail->sizeHint().height() - 16);
    int pixels = std::clamp(static_cast<int>(available * 0.8), 18, 160);
    QFont font = m_value->font();
    font.setBold(true);
    for (; pixels > 14; pixels -= 2) {
        font.setPixelSize(pixels);
        if (QFontMetrics(font).horizontalAdvance(m_value->text()) <= width() - 20)
            break;
    }
    m_value->setFont(font);
    QFont captionFont = m_caption->font();
    captionFont.setPixelSize(std::clamp(pixels / 4, 11, 22));
    m_caption->setFont(captionFont);
}

} // namespace accelnav::ui
