#include "ui/widgets/plot_style.h"

#include <QCoreApplication>

#include <qcustomplot.h>

#include <algorithm>
#include <array>

namespace accelnav::ui {

QColor componentColour(int axis)
{
    static const std::array<QColor, 3> colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c),
                                               QColor(0x1f, 0x77, 0xb4)};
    return colours[static_cast<std::size_t>(std::clamp(axis, 0, 2))];
}

QColor tiltColour(int angle)
{
    return angle == 0 ? QColor(0x94, 0x67, 0xbd) : QColor(0xff, 0x7f, 0x0e);
}

QString componentName(int axis)
{
    static const std::array<QString, 3> names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    return names[static_cast<std::size_t>(std::clamp(axis, 0, 2))];
}

QCPTextElement* setupPlot(QCustomPlot& plot, const QString& title)
{
    plot.setAntialiasedElements(QCP::aePlottables | QCP::aeItems);
    plot.setNoAntialiasingOnDrag(true);
    QFont tickFont = plot.font();
    tickFont.setPointSizeF(std::max(7.0, tickFont.pointSizeF() * 0.85));
    for (QCPAxis* axis : {plot.xAxis, plot.yAxis}) {
        axis->setTickLabelFont(tickFont);
        axis->setLabelFont(plot.font());
        axis->grid()->setPen(QPen(QColor(0, 0, 0, 40), 0, Qt::SolidLine));
        axis->grid()->setSubGridPen(QPen(QColor(0, 0, 0, 18), 0, Qt::DotLine));
    }
    plot.legend->setVisible(true);
    plot.legend->setFont(tickFont);
    plot.legend->setBrush(QColor(255, 255, 255, 200));
    plot.legend->setBorderPen(QPen(QColor(0, 0, 0, 60)));
    plot.legend->setRowSpacing(0);
    plot.legend->setIconSize(16, 8);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignTop | Qt::AlignRight);
    if (title.isEmpty())
        return nullptr;
    plot.plotLayout()->insertRow(0);
    QFont titleFont = plot.font();
    titleFont.setBold(true);
    auto* element = new QCPTextElement(&plot, title, titleFont);
    plot.plotLayout()->addElement(0, 0, element);
    return element;
}

void placeLegendBelow(QCustomPlot& plot, int columns)
{
    // The legend lives in the axis rect's inset layout by default; take it out and give
    // it a row under the plot, centred between two empty cells that take the spare width.
    QCPLegend* legend = plot.legend;
    if (legend->layout() != nullptr)
        legend->layout()->take(legend);
    auto* row = new QCPLayoutGrid;
    const int r = plot.plotLayout()->rowCount();
    plot.plotLayout()->addElement(r, 0, row);
    plot.plotLayout()->setRowStretchFactor(r, 0.001);
    plot.plotLayout()->setRowSpacing(0);
    row->addElement(0, 0, new QCPLayoutElement(&plot));
    row->addElement(0, 1, legend);
    row->addElement(0, 2, new QCPLayoutElement(&plot));
    row->setColumnStretchFactor(0, 1.0);
    row->setColumnStretchFactor(1, 0.001);
    row->setColumnStretchFactor(2, 1.0);
    legend->setFillOrder(QCPLegend::foColumnsFirst);
    legend->setWrap(columns);
    legend->setBorderPen(Qt::NoPen);
    legend->setBrush(Qt::NoBrush);
    legend->setMargins(QMargins(4, 0, 4, 2));
    legend->setColumnSpacing(14);
}

QCPGraph* addComponentGraph(QCustomPlot& plot, const QColor& colour, const QString& name, double width)
{
    QCPGraph* graph = plot.addGraph();
    graph->setPen(QPen(colour, width));
    graph->setName(name);
    graph->setAdaptiveSampling(true);
    return graph;
}

void fitValueAxis(QCustomPlot& plot, double minSpan)
{
    bool haveRange = false;
    QCPRange total;
    const QCPRange keys = plot.xAxis->range();
    for (int i = 0; i < plot.graphCount(); ++i) {
        QCPGraph* graph = plot.graph(i);
        if (!graph->visible() || graph->valueAxis() != plot.yAxis)
            continue;
        bool found = false;
        const QCPRange r = graph->getValueRange(found, QCP::sdBoth, keys);
        if (!found)
            continue;
        total = haveRange ? QCPRange(std::min(total.lower, r.lower), std::max(total.upper, r.upper)) : r;
        haveRange = true;
    }
    if (!haveRange)
        return;
    double span = std::max(total.size(), minSpan);
    const double centre = total.center();
    span *= 1.15;
    plot.yAxis->setRange(centre - span / 2.0, centre + span / 2.0);
}

void setupPlanView(QCustomPlot& plot, const QString& title)
{
    setupPlot(plot, title);
    plot.xAxis->setLabel(QCoreApplication::translate("accelnav::ui::TrajectoryView", "Pnx (cm)"));
    plot.yAxis->setLabel(QCoreApplication::translate("accelnav::ui::TrajectoryView", "Pny (cm)"));
    setupCentimetreGrid(plot);
    placeLegendBelow(plot, 3);
}

void setupCentimetreGrid(QCustomPlot& plot)
{
    for (QCPAxis* axis : {plot.xAxis, plot.yAxis}) {
        QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
        ticker->setTickStep(1.0);
        ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
        axis->setTicker(ticker);
        axis->grid()->setSubGridVisible(true);
        axis->grid()->setZeroLinePen(QPen(QColor(0, 0, 0, 90), 0));
    }
}

QSize axisRectSize(const QCustomPlot& plot)
{
    // The axis rect's size comes from the previous layout (corrected through needsRefit).
    const QSize rect = plot.axisRect()->rect().size();
    if (rect.width() >= 20 && rect.height() >= 20)
        return rect;
    return QSize(std::max(20, plot.width() - 70), std::max(20, plot.height() - 80));
}

double centimetresPerPixelToShow(const QRectF& boundsCm, const QSize& rect, double minSpanCm)
{
    const double margin = 1.25;
    const double spanX = std::max(boundsCm.width() * margin, minSpanCm);
    const double spanY = std::max(boundsCm.height() * margin, minSpanCm);
    return std::max(spanX / rect.width(), spanY / rect.height());
}

QSize showAtScale(QCustomPlot& plot, const QPointF& centreCm, double cmPerPixel)
{
    const QSize rect = axisRectSize(plot);
    const double spanX = cmPerPixel * rect.width();
    const double spanY = cmPerPixel * rect.height();
    plot.xAxis->setRange(centreCm.x() - spanX / 2.0, centreCm.x() + spanX / 2.0);
    plot.yAxis->setRange(centreCm.y() - spanY / 2.0, centreCm.y() + spanY / 2.0);
    return rect;
}

QSize fitEqualScales(QCustomPlot& plot, const QRectF& boundsCm, double minSpanCm)
{
    return showAtScale(plot, boundsCm.center(), centimetresPerPixelToShow(boundsCm, axisRectSize(plot), minSpanCm));
}

bool needsRefit(const QCustomPlot& plot, const QSize& fittedRect)
{
    const QSize now = plot.axisRect()->rect().size();
    return std::abs(now.width() - fittedRect.width()) > 1 || std::abs(now.height() - fittedRect.height()) > 1;
}

} // namespace accelnav::ui
