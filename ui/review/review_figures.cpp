#include "ui/review/review_figures.h"

#include "ui/widgets/plot_export.h"
#include "ui/widgets/plot_style.h"
#include "ui/widgets/trajectory_view.h"

#include <qcustomplot.h>

#include <QGridLayout>

#include <array>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

void addBound(QCustomPlot& plot, double tS, const QPen& pen)
{
    auto* line = new QCPItemStraightLine(&plot);
    line->point1->setCoords(tS, 0.0);
    line->point2->setCoords(tS, 1.0);
    line->setPen(pen);
}

/// The motion bounds (solid) and the button edges (dashed), as the seed marks them.
void addStrokeBounds(QCustomPlot& plot, const dsp::StrokeResult& s)
{
    addBound(plot, s.startS, QPen(QColor(0, 0, 0, 200), 1.5));
    addBound(plot, s.endS, QPen(QColor(0, 0, 0, 200), 1.5));
    addBound(plot, s.buttonStartS, QPen(QColor(120, 120, 120), 1.0, Qt::DashLine));
    addBound(plot, s.buttonEndS, QPen(QColor(120, 120, 120), 1.0, Qt::DashLine));
}

/// Three components of a vector trace against time, scaled.
void plotVectors(QCustomPlot& plot, const std::vector<double>& tS, const std::vector<dsp::Vec3>& v, double scale,
                 const QString& symbol, std::size_t offset = 0)
{
    for (int a = 0; a < 3; ++a) {
        QCPGraph* g = addComponentGraph(plot, componentColour(a), QStringLiteral("%1%2").arg(symbol, componentName(a)));
        QVector<double> keys;
        QVector<double> values;
        const std::size_t n = std::min(v.size(), tS.size() >= offset ? tS.size() - offset : 0);
        keys.reserve(static_cast<int>(n));
        values.reserve(static_cast<int>(n));
        for (std::size_t k = 0; k < n; ++k) {
            keys.append(tS[k + offset]);
            values.append(v[k][a] * scale);
        }
        g->setData(keys, values, true);
    }
}

} // namespace

ReviewFigures::ReviewFigures(QWidget* parent)
    : QWidget(parent)
    , m_trajectory(new TrajectoryView(nullptr, this))
{
    const std::array<QString, 8> titles{tr("Fig. 4.1 Acceleration, calibrated"),   tr("Fig. 4.2 Acceleration, filtered"),
                                        tr("Fig. 4.3 Roll, pitch, estimate"),      tr("Fig. 4.4 Transformed acceleration"),
                                        tr("Fig. 4.5 Acceleration, uncompensated"), tr("Fig. 4.6 Velocity, uncompensated"),
                                        tr("Fig. 4.7 Acceleration, compensated"),  tr("Fig. 4.8 Velocity, compensated")};
    const std::array<QString, 8> units{tr("g"), tr("g"), tr("°"), tr("m/s²"), tr("m/s²"), tr("cm/s"), tr("m/s²"), tr("cm/s")};
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(4);
    for (std::size_t k = 0; k < m_plots.size(); ++k) {
        auto* plot = new QCustomPlot(this);
        setupPlot(*plot, titles[k]);
        plot->xAxis->setLabel(tr("time (s)"));
        plot->yAxis->setLabel(units[k]);
        plot->setMinimumSize(280, 210);
        plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        placeLegendBelow(*plot, k == 2 ? 2 : 0);
        m_plots[k] = plot;
        grid->addWidget(plot, static_cast<int>(k / 3), static_cast<int>(k % 3));
    }
    m_trajectory->setMinimumSize(280, 210);
    m_trajectory->plot()->setInteractions(QCP::Interactions());
    grid->addWidget(m_trajectory, 2, 2);
}

QCustomPlot* ReviewFigures::figure(int k) const
{
    if (k == kFigureCount - 1)
        return m_trajectory->plot();
    return k >= 0 && k < static_cast<int>(m_plots.size()) ? m_plots[static_cast<std::size_t>(k)] : nullptr;
}

int ReviewFigures::pointCount(int k) const
{
    if (k == kFigureCount - 1)
        return m_trajectory->pathPointCount();
    const QCustomPlot* plot = figure(k);
    if (plot == nullptr)
        return 0;
    int total = 0;
    for (int i = 0; i < plot->graphCount(); ++i)
        total += plot->graph(i)->dataCount();
    return total;
}

void ReviewFigures::clear()
{
    for (QCustomPlot* plot : m_plots) {
        plot->clearGraphs();
        plot->clearItems();
        plot->replot();
    }
    m_trajectory->clear();
}

void ReviewFigures::showStroke(const dsp::StrokeResult& stroke, const dsp::StrokeResult* previous,
                               const QString& previousLabel)
{
    clear();
    const dsp::StrokeTraces& traces = stroke.traces;
    // Figures 4.5–4.8 cover the motion only: their samples start at t1 in the window.
    const auto motionBegin = static_cast<std::size_t>(
        std::lower_bound(traces.tS.begin(), traces.tS.end(), stroke.startS) - traces.tS.begin());

    plotVectors(*m_plots[0], traces.tS, traces.accelBodyG, 1.0, QStringLiteral("Ab"));
    plotVectors(*m_plots[1], traces.tS, traces.accelFilteredG, 1.0, QStringLiteral("Ab"));
    {
        QCustomPlot& plot = *m_plots[2];
        const std::array<QString, 2> names{tr("roll φ"), tr("pitch θ")};
        for (std::size_t angle = 0; angle < 2; ++angle) {
            QColor light = tiltColour(static_cast<int>(angle));
            light.setAlpha(140);
            QCPGraph* sample = addComponentGraph(plot, light, names[angle], 1.0);
            QCPGraph* estimate = addComponentGraph(plot, tiltColour(static_cast<int>(angle)).darker(130),
                                                   tr("%1 estimate").arg(names[angle]), 2.5);
            QVector<double> keys;
            QVector<double> values;
            QVector<double> estimates;
            for (std::size_t k = 0; k < traces.tS.size() && k < traces.tiltSample.size() && k < traces.tiltEstimate.size(); ++k) {
                keys.append(traces.tS[k]);
                values.append((angle == 0 ? traces.tiltSample[k].rollRad : traces.tiltSample[k].pitchRad) * kRadToDeg);
                estimates.append((angle == 0 ? traces.tiltEstimate[k].rollRad : traces.tiltEstimate[k].pitchRad) * kRadToDeg);
            }
            sample->setData(keys, values, true);
            estimate->setData(keys, estimates, true);
        }
    }
    plotVectors(*m_plots[3], traces.tS, traces.accelNavMs2, 1.0, QStringLiteral("An"));
    {
        const std::vector<dsp::Vec3> motion(traces.accelNavMs2.begin() + static_cast<std::ptrdiff_t>(std::min(motionBegin, traces.accelNavMs2.size())),
                                            traces.accelNavMs2.begin() + static_cast<std::ptrdiff_t>(std::min(motionBegin + stroke.trajectoryTS.size(), traces.accelNavMs2.size())));
        plotVectors(*m_plots[4], stroke.trajectoryTS, motion, 1.0, QStringLiteral("An"));
    }
    plotVectors(*m_plots[5], stroke.trajectoryTS, traces.velocityRawMps, 100.0, QStringLiteral("Vn"));
    plotVectors(*m_plots[6], stroke.trajectoryTS, traces.accelCompensatedMs2, 1.0, QStringLiteral("A′n"));
    plotVectors(*m_plots[7], stroke.trajectoryTS, traces.velocityMps, 100.0, QStringLiteral("Vn"));

    for (std::size_t k = 0; k < m_plots.size(); ++k) {
        QCustomPlot& plot = *m_plots[k];
        if (k < 4)
            addStrokeBounds(plot, stroke);
        plot.rescaleAxes();
        const QCPRange y = plot.yAxis->range();
        const double pad = std::max(y.size() * 0.08, 1e-3);
        plot.yAxis->setRange(y.lower - pad, y.upper + pad);
        plot.replot();
    }
    m_trajectory->showStroke(stroke);
    if (previous != nullptr)
        m_trajectory->showComparison(*previous, previousLabel);
    m_trajectory->plot()->replot();
}

std::vector<QCustomPlot*> ReviewFigures::figures() const
{
    std::vector<QCustomPlot*> all;
    for (int k = 0; k < kFigureCount; ++k)
        all.push_back(figure(k));
    return all;
}

bool ReviewFigures::exportPng(const QString& path, QString& error)
{
    return savePlotsPng(*this, figures(), path, error);
}

bool ReviewFigures::exportPdf(const QString& path, QString& error)
{
    return savePlotsPdf(figures(), path, tr("accelnav stroke figures"), error);
}

} // namespace accelnav::ui
