#include "ui/widgets/trajectory_view.h"

#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/plot_style.h"

#include <qcustomplot.h>

#include <QLocale>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace accelnav::ui {

namespace {

constexpr double kMToCm = 100.0;
constexpr double kMinSpanCm = 2.0;   ///< the view never shows less than 2 cm, so a still pointer shows a grid

QCPCurve* makeCurve(QCustomPlot* plot, const QPen& pen, const QString& name)
{
    auto* curve = new QCPCurve(plot->xAxis, plot->yAxis);
    curve->setPen(pen);
    curve->setName(name);
    return curve;
}

QCPGraph* makeMarker(QCustomPlot* plot, const QColor& colour, QCPScatterStyle::ScatterShape shape, const QString& name)
{
    QCPGraph* graph = plot->addGraph();
    graph->setLineStyle(QCPGraph::lsNone);
    graph->setScatterStyle(QCPScatterStyle(shape, QPen(colour.darker(140), 1.5), colour, 11));
    graph->setName(name);
    return graph;
}

} // namespace

TrajectoryView::TrajectoryView(PlotRefresher* refresher, QWidget* parent)
    : QWidget(parent)
    , m_plot(new QCustomPlot(this))
    , m_refresher(refresher)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_plot);
    setMinimumSize(240, 240);

    setupPlanView(*m_plot, tr("Trajectory (Pnx against Pny)"));

    m_provisionalPath = makeCurve(m_plot, QPen(QColor(0xff, 0x7f, 0x0e), 2.0, Qt::DashLine), tr("provisional"));
    m_path = makeCurve(m_plot, QPen(QColor(0x1f, 0x77, 0xb4), 3.0), tr("compensated path"));
    // Over the current path, so it shows where the two runs agree.
    m_comparisonPath = makeCurve(m_plot, QPen(QColor(60, 60, 60, 200), 2.0, Qt::DashLine), tr("previous"));
    m_startMarker = makeMarker(m_plot, QColor(0x2c, 0xa0, 0x2c), QCPScatterStyle::ssCircle, tr("start"));
    m_endMarker = makeMarker(m_plot, QColor(0xd6, 0x27, 0x28), QCPScatterStyle::ssDiamond, tr("end"));

    m_circle = new QCPItemEllipse(m_plot);
    m_circle->setPen(QPen(QColor(0xd6, 0x27, 0x28, 200), 1.5, Qt::DashLine));
    m_circle->setBrush(QColor(0xd6, 0x27, 0x28, 35));
    m_circle->setVisible(false);

    m_chord = new QCPItemLine(m_plot);
    m_chord->setPen(QPen(QColor(0, 0, 0, 110), 1.0, Qt::DotLine));
    m_chord->setVisible(false);

    m_label = new QCPItemText(m_plot);
    m_label->position->setType(QCPItemPosition::ptAxisRectRatio);
    m_label->position->setCoords(0.02, 0.02);
    m_label->setPositionAlignment(Qt::AlignTop | Qt::AlignLeft);
    m_label->setTextAlignment(Qt::AlignLeft);
    QFont labelFont = m_plot->font();
    labelFont.setBold(true);
    labelFont.setPointSizeF(labelFont.pointSizeF() * 1.15);
    m_label->setFont(labelFont);
    m_label->setBrush(QColor(255, 255, 255, 210));
    m_label->setPadding(QMargins(4, 2, 4, 2));
    m_label->setText(tr("no stroke yet"));

    connect(m_plot, &QCustomPlot::beforeReplot, this, &TrajectoryView::fitEqualScales);
    connect(m_plot, &QCustomPlot::afterLayout, this, &TrajectoryView::checkLayout);
    clear();
}

void TrajectoryView::setPath(QCPCurve* curve, const dsp::StrokeResult& stroke)
{
    QVector<double> t;
    QVector<double> x;
    QVector<double> y;
    const std::size_t n = stroke.positionNavM.size();
    t.reserve(static_cast<int>(n));
    x.reserve(static_cast<int>(n));
    y.reserve(static_cast<int>(n));
    for (std::size_t k = 0; k < n; ++k) {
        t.append(static_cast<double>(k));
        x.append(stroke.positionNavM[k].x() * kMToCm);
        y.append(stroke.positionNavM[k].y() * kMToCm);
    }
    curve->setData(t, x, y, true);
}

void TrajectoryView::setMarkers(const dsp::StrokeResult& stroke, bool withCircle)
{
    m_startMarker->data()->clear();
    m_endMarker->data()->clear();
    if (stroke.positionNavM.empty()) {
        m_endCm = {};
        m_radiusCm = 0.0;
        m_circle->setVisible(false);
        m_chord->setVisible(false);
        return;
    }
    const dsp::Vec3& first = stroke.positionNavM.front();
    const dsp::Vec3& last = stroke.positionNavM.back();
    const QPointF startCm(first.x() * kMToCm, first.y() * kMToCm);
    m_endCm = QPointF(last.x() * kMToCm, last.y() * kMToCm);
    m_startMarker->addData(startCm.x(), startCm.y());
    m_endMarker->addData(m_endCm.x(), m_endCm.y());
    m_chord->start->setCoords(startCm);
    m_chord->end->setCoords(m_endCm);
    m_chord->setVisible(true);
    m_radiusCm = withCircle ? std::max(0.0, stroke.uncertaintyCm) : 0.0;
    m_circle->topLeft->setCoords(m_endCm.x() - m_radiusCm, m_endCm.y() + m_radiusCm);
    m_circle->bottomRight->setCoords(m_endCm.x() + m_radiusCm, m_endCm.y() - m_radiusCm);
    m_circle->setVisible(withCircle && m_radiusCm > 0.0);
}

void TrajectoryView::showProvisional(const dsp::StrokeResult& stroke)
{
    m_hasStroke = false;
    m_provisional = true;
    m_path->data()->clear();
    setPath(m_provisionalPath, stroke);
    setMarkers(stroke, false);
    m_label->setText(tr("Stroke %1 — measuring… %2 cm")
                         .arg(stroke.index + 1)
                         .arg(QLocale().toString(stroke.distanceCm(), 'f', 1)));
    changed();
}

void TrajectoryView::showStroke(const dsp::StrokeResult& stroke)
{
    m_hasStroke = true;
    m_provisional = false;
    m_provisionalPath->data()->clear();
    m_path->setName(tr("compensated path"));
    setPath(m_path, stroke);
    setMarkers(stroke, true);
    const QLocale locale;
    m_label->setText(tr("Stroke %1: %2 ± %3 cm")
                         .arg(stroke.index + 1)
                         .arg(locale.toString(stroke.distanceCm(), 'f', 2), locale.toString(stroke.uncertaintyCm, 'f', 2)));
    changed();
}

void TrajectoryView::showPath(const std::vector<dsp::Vec3>& positionsM, double radiusCm, const QString& label)
{
    // The path as the one stroke setPath and setMarkers draw: its points and its end's circle.
    dsp::StrokeResult path;
    path.positionNavM = positionsM;
    path.uncertaintyCm = radiusCm;
    m_hasStroke = true;
    m_provisional = false;
    m_provisionalPath->data()->clear();
    m_comparisonPath->data()->clear();
    m_path->setName(tr("tip since the reference"));
    setPath(m_path, path);
    setMarkers(path, true);
    m_label->setText(label);
    changed();
}

void TrajectoryView::showComparison(const dsp::StrokeResult& stroke, const QString& label)
{
    setPath(m_comparisonPath, stroke);
    m_comparisonPath->setName(tr("%1: %2 cm").arg(label, QLocale().toString(stroke.distanceCm(), 'f', 2)));
    changed();
}

void TrajectoryView::clearComparison()
{
    m_comparisonPath->data()->clear();
    changed();
}

void TrajectoryView::clear()
{
    m_hasStroke = false;
    m_provisional = false;
    m_path->data()->clear();
    m_provisionalPath->data()->clear();
    m_comparisonPath->data()->clear();
    m_startMarker->data()->clear();
    m_endMarker->data()->clear();
    m_circle->setVisible(false);
    m_chord->setVisible(false);
    m_endCm = {};
    m_radiusCm = 0.0;
    m_label->setText(tr("no stroke yet"));
    changed();
}

int TrajectoryView::pathPointCount() const
{
    return m_hasStroke ? m_path->dataCount() : m_provisionalPath->dataCount();
}

double TrajectoryView::cmPerPixelX() const
{
    const int w = m_plot->axisRect()->width();
    return w > 0 ? m_plot->xAxis->range().size() / w : 0.0;
}

double TrajectoryView::cmPerPixelY() const
{
    const int h = m_plot->axisRect()->height();
    return h > 0 ? m_plot->yAxis->range().size() / h : 0.0;
}

void TrajectoryView::updateBounds()
{
    // The origin, every path point and the whole uncertainty circle stay in view.
    double x0 = 0.0;
    double x1 = 0.0;
    double y0 = 0.0;
    double y1 = 0.0;
    auto include = [&](double x, double y) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
    };
    for (QCPCurve* curve : {m_path, m_provisionalPath, m_comparisonPath}) {
        for (auto it = curve->data()->constBegin(); it != curve->data()->constEnd(); ++it)
            include(it->key, it->value);
    }
    if (m_radiusCm > 0.0) {
        include(m_endCm.x() - m_radiusCm, m_endCm.y() - m_radiusCm);
        include(m_endCm.x() + m_radiusCm, m_endCm.y() + m_radiusCm);
    }
    m_boundsCm = QRectF(QPointF(x0, y0), QPointF(x1, y1));
}

void TrajectoryView::fitEqualScales()
{
    m_fittedRect = ui::fitEqualScales(*m_plot, m_boundsCm, kMinSpanCm);
}

void TrajectoryView::checkLayout()
{
    // Tick labels or a resize changed the axis rect since the ranges were set: go again.
    if (needsRefit(*m_plot, m_fittedRect))
        m_plot->replot(QCustomPlot::rpQueuedReplot);
}

void TrajectoryView::changed()
{
    // The legend names only what is drawn.
    for (QCPAbstractPlottable* p : {static_cast<QCPAbstractPlottable*>(m_provisionalPath), static_cast<QCPAbstractPlottable*>(m_path),
                                    static_cast<QCPAbstractPlottable*>(m_comparisonPath), static_cast<QCPAbstractPlottable*>(m_startMarker),
                                    static_cast<QCPAbstractPlottable*>(m_endMarker)}) {
        const bool drawn = p->interface1D() != nullptr && p->interface1D()->dataCount() > 0;
        if (drawn)
            p->addToLegend();
        else
            p->removeFromLegend();
    }
    updateBounds();
    PlotRefresher::requestReplot(m_refresher, m_plot);
}

} // namespace accelnav::ui
