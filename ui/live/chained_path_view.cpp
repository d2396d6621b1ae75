#include "ui/live/chained_path_view.h"

#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/plot_style.h"

#include <qcustomplot.h>

#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>

#include <algorithm>

namespace accelnav::ui {

namespace {

constexpr double kMToCm = 100.0;
constexpr double kMinSpanCm = 4.0;
constexpr int kMaxNumbers = 200;   ///< numbered ends drawn; a longer chain numbers its newest

} // namespace

ChainedPathView::ChainedPathView(PlotRefresher* refresher, QWidget* parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot(this))
    , m_refresher(refresher)
    , m_readout(new QLabel(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_readout);
    layout->addWidget(m_plot, 1);
    m_readout->setObjectName(QStringLiteral("tipReadout"));
    m_readout->setWordWrap(true);
    QFont big = m_readout->font();
    big.setPointSizeF(big.pointSizeF() * 1.25);
    big.setBold(true);
    m_readout->setFont(big);
    setMinimumSize(240, 240);

    setupPlanView(*m_plot, tr("Path since the reference (Pnx against Pny)"));

    m_path = new QCPCurve(m_plot->xAxis, m_plot->yAxis);
    m_path->setPen(QPen(QColor(0x1f, 0x77, 0xb4), 2.5));
    m_path->setName(tr("strokes"));
    m_ends = m_plot->addGraph();
    m_ends->setLineStyle(QCPGraph::lsNone);
    m_ends->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x1f, 0x77, 0xb4), 6));
    m_ends->removeFromLegend();
    m_reference = m_plot->addGraph();
    m_reference->setLineStyle(QCPGraph::lsNone);
    m_reference->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCrossCircle, QPen(QColor(0x2c, 0xa0, 0x2c), 2.0), Qt::NoBrush, 14));
    m_reference->setName(tr("reference"));
    m_reference->addData(0.0, 0.0);
    m_tip = m_plot->addGraph();
    m_tip->setLineStyle(QCPGraph::lsNone);
    m_tip->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(QColor(0xd6, 0x27, 0x28).darker(140), 1.5),
                                           QColor(0xd6, 0x27, 0x28), 12));
    m_tip->setName(tr("tip ± 1σ"));

    connect(m_plot, &QCustomPlot::beforeReplot, this, &ChainedPathView::fit);
    connect(m_plot, &QCustomPlot::afterLayout, this, &ChainedPathView::checkLayout);
    clear();
}

QString ChainedPathView::tipText(const acquisition::TipPose& pose)
{
    const QLocale locale;
    auto cm = [&locale](double m) { return locale.toString(m * kMToCm, 'f', 2); };
    QString text = tr("Tip x %1  y %2  z %3 cm · %4 ± %5 cm from the reference")
                       .arg(cm(pose.positionM.x()), cm(pose.positionM.y()), cm(pose.positionM.z()),
                            cm(pose.distanceFromReferenceM), cm(pose.distanceSigmaM));
    if (pose.provisional)
        text += tr(" (stroke in progress)");
    return text;
}

void ChainedPathView::clear()
{
    m_strokes = 0;
    m_path->data()->clear();
    m_path->addData(0.0, 0.0, 0.0);
    m_ends->data()->clear();
    m_plot->clearItems();   // the numbers and the circle
    m_circle = new QCPItemEllipse(m_plot);
    m_circle->setPen(QPen(QColor(0xd6, 0x27, 0x28, 200), 1.5, Qt::DashLine));
    m_circle->setBrush(QColor(0xd6, 0x27, 0x28, 35));
    m_circle->setVisible(false);
    showTip(acquisition::TipPose{});
}

void ChainedPathView::addStroke(const dsp::ChainedStroke& chained)
{
    if (chained.chainedBeforeReference)
        return;
    ++m_strokes;
    const double x = chained.positionM.x() * kMToCm;
    const double y = chained.positionM.y() * kMToCm;
    m_path->addData(static_cast<double>(m_strokes), x, y);
    m_ends->addData(x, y);
    auto* number = new QCPItemText(m_plot);
    number->setObjectName(QStringLiteral("strokeNumber"));
    number->position->setCoords(x, y);
    number->setPositionAlignment(Qt::AlignLeft | Qt::AlignBottom);
    number->setPadding(QMargins(3, 0, 0, 2));
    number->setText(QString::number(chained.number));
    // Only the newest keep their number: a long session stays readable and bounded.
    QList<QCPItemText*> numbers;
    for (int i = 0; i < m_plot->itemCount(); ++i)
        if (auto* t = qobject_cast<QCPItemText*>(m_plot->item(i)))
            numbers.append(t);
    for (int i = 0; i + kMaxNumbers < numbers.size(); ++i)
        m_plot->removeItem(numbers[i]);
    changed();
}

void ChainedPathView::showTip(const acquisition::TipPose& pose)
{
    m_tipCm = QPointF(pose.positionM.x() * kMToCm, pose.positionM.y() * kMToCm);
    m_radiusCm = pose.distanceSigmaM * kMToCm;
    m_tip->data()->clear();
    m_tip->addData(m_tipCm.x(), m_tipCm.y());
    m_circle->topLeft->setCoords(m_tipCm.x() - m_radiusCm, m_tipCm.y() + m_radiusCm);
    m_circle->bottomRight->setCoords(m_tipCm.x() + m_radiusCm, m_tipCm.y() - m_radiusCm);
    m_circle->setVisible(m_radiusCm > 0.0);
    m_readout->setText(tipText(pose) + QStringLiteral(" · ") + tr("%n stroke(s) since the reference", nullptr, m_strokes));
    changed();
}

QStringList ChainedPathView::numberLabels() const
{
    QStringList labels;
    for (int i = 0; i < m_plot->itemCount(); ++i)
        if (auto* t = qobject_cast<QCPItemText*>(m_plot->item(i)))
            labels.append(t->text());
    return labels;
}

QString ChainedPathView::readoutText() const
{
    return m_readout->text();
}

void ChainedPathView::fit()
{
    // The reference, every stroke end and the tip's circle stay in view.
    double x0 = std::min(0.0, m_tipCm.x() - m_radiusCm);
    double x1 = std::max(0.0, m_tipCm.x() + m_radiusCm);
    double y0 = std::min(0.0, m_tipCm.y() - m_radiusCm);
    double y1 = std::max(0.0, m_tipCm.y() + m_radiusCm);
    for (auto it = m_path->data()->constBegin(); it != m_path->data()->constEnd(); ++it) {
        x0 = std::min(x0, it->key);
        x1 = std::max(x1, it->key);
        y0 = std::min(y0, it->value);
        y1 = std::max(y1, it->value);
    }
    m_fittedRect = fitEqualScales(*m_plot, QRectF(QPointF(x0, y0), QPointF(x1, y1)), kMinSpanCm);
}

void ChainedPathView::checkLayout()
{
    if (needsRefit(*m_plot, m_fittedRect))
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void ChainedPathView::changed()
{
    PlotRefresher::requestReplot(m_refresher, m_plot);
}

} // namespace accelnav::ui
