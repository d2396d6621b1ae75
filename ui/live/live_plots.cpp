#include "ui/live/live_plots.h"

#include "dsp/inertial/strapdown.h"
#include "ui/widgets/plot_refresher.h"
#include "ui/widgets/plot_style.h"

#include <qcustomplot.h>

#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr int kLeftMarginPx = 62;    ///< room for the value axis's label and ticks
constexpr int kRightMarginPx = 58;   ///< room for the heading axis

} // namespace

LivePlots::LivePlots(PlotRefresher& refresher, QWidget* parent)
    : QWidget(parent)
    , m_refresher(refresher)
    , m_accel(new QCustomPlot(this))
    , m_rate(new QCustomPlot(this))
    , m_tilt(new QCustomPlot(this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_accel, 3);
    layout->addWidget(m_rate, 2);
    layout->addWidget(m_tilt, 2);
    m_accel->setMinimumHeight(150);
    m_rate->setMinimumHeight(110);
    m_tilt->setMinimumHeight(110);

    setupPlot(*m_accel, tr("Acceleration"));
    m_accel->xAxis->setLabel(tr("time (s)"));
    m_accel->yAxis->setLabel(tr("acceleration (g)"));
    // The button, shaded on a hidden 0–1 axis behind the curves.
    m_button = m_accel->addGraph(m_accel->xAxis, m_accel->yAxis2);
    m_button->setName(tr("button held"));
    m_button->setLineStyle(QCPGraph::lsStepLeft);
    m_button->setPen(Qt::NoPen);
    m_button->setBrush(QColor(255, 200, 0, 70));
    m_accel->yAxis2->setRange(0.0, 1.0);
    for (int a = 0; a < 3; ++a) {
        m_raw[static_cast<std::size_t>(a)] =
            addComponentGraph(*m_accel, componentColour(a), tr("%1 raw").arg(componentName(a)), 1.0);
        m_filtered[static_cast<std::size_t>(a)] =
            addComponentGraph(*m_accel, componentColour(a), tr("%1 filtered").arg(componentName(a)), 1.6);
    }

    // The gyro's plot waits for the first block that carries rates.
    setupPlot(*m_rate, tr("Angular rate"));
    m_rate->xAxis->setLabel(tr("time (s)"));
    m_rate->yAxis->setLabel(tr("rate (°/s)"));
    for (int a = 0; a < 3; ++a)
        m_rates[static_cast<std::size_t>(a)] =
            addComponentGraph(*m_rate, componentColour(a), tr("ω%1").arg(componentName(a)), 1.2);
    m_rate->setVisible(false);

    m_tiltTitle = setupPlot(*m_tilt, tr("Roll and pitch"));
    m_tilt->xAxis->setLabel(tr("time (s)"));
    m_tilt->yAxis->setLabel(tr("angle (°)"));
    const std::array<QString, 2> names{tr("roll φ"), tr("pitch θ")};
    for (std::size_t k = 0; k < 2; ++k) {
        const QColor colour = tiltColour(static_cast<int>(k));
        QColor light = colour;
        light.setAlpha(150);
        m_tiltSample[k] = addComponentGraph(*m_tilt, light, names[k], 1.0);
        m_tiltEstimate[k] = addComponentGraph(*m_tilt, colour.darker(130), tr("%1 estimate").arg(names[k]), 2.6);
    }
    // The heading (a 6-axis pointer's filter, one point a block) on its own scale at the right.
    m_heading = m_tilt->addGraph(m_tilt->xAxis, m_tilt->yAxis2);
    m_heading->setPen(QPen(QColor(0x17, 0xbe, 0xcf).darker(120), 2.0));
    m_heading->setName(tr("heading ψ (right)"));
    m_heading->removeFromLegend();
    m_tilt->yAxis2->setRange(-180.0, 180.0);
    m_tilt->yAxis2->setLabel(tr("heading (°)"));
    QSharedPointer<QCPAxisTickerFixed> headingTicks(new QCPAxisTickerFixed);
    headingTicks->setTickStep(90.0);
    headingTicks->setScaleStrategy(QCPAxisTickerFixed::ssNone);
    m_tilt->yAxis2->setTicker(headingTicks);
    placeLegendBelow(*m_accel);
    placeLegendBelow(*m_rate);
    placeLegendBelow(*m_tilt);
    // One time axis under another: equal margins keep a second at the same place in all three
    // (the attitude plot's heading axis takes the right margin the others leave empty).
    for (QCustomPlot* plot : plots()) {
        plot->axisRect()->setAutoMargins(QCP::msTop | QCP::msBottom);
        plot->axisRect()->setMargins(QMargins(kLeftMarginPx, 0, kRightMarginPx, 0));
    }
    setShowFiltered(true);
}

void LivePlots::appendBlock(const acquisition::LiveBlock& block)
{
    const std::size_t n = block.tS.size();
    if (n == 0)
        return;
    const double delayS = block.filterDelayS;
    for (std::size_t k = 0; k < n; ++k) {
        const double t = block.tS[k];
        if (k < block.rawG.size()) {
            for (std::size_t a = 0; a < 3; ++a)
                m_raw[a]->addData(t, block.rawG[k][static_cast<Eigen::Index>(a)]);
        }
        // The streaming filter and the tilt from it lag by the FIR's group delay: drawn
        // where the motion happened, so raw and filtered line up.
        if (k < block.filteredG.size()) {
            for (std::size_t a = 0; a < 3; ++a)
                m_filtered[a]->addData(t - delayS, block.filteredG[k][static_cast<Eigen::Index>(a)]);
        }
        if (k < block.tilt.size()) {
            m_tiltSample[0]->addData(t - delayS, block.tilt[k].rollRad * kRadToDeg);
            m_tiltSample[1]->addData(t - delayS, block.tilt[k].pitchRad * kRadToDeg);
        }
        if (k < block.button.size())
            m_button->addData(t, block.button[k] ? 1.0 : 0.0);
    }
    if (block.rateDps.size() == n)
        appendRates(block);
    if (block.filterPose)
        appendHeading(*block.filterPose);
    if (!m_haveData)
        m_firstS = block.tS.front();
    m_latestS = std::max(m_latestS, block.tS.back());
    m_haveData = true;
    trim();
    updateAxes();
    markAllDirty();
}

void LivePlots::appendRates(const acquisition::LiveBlock& block)
{
    if (!m_haveRates)
        showRates();
    for (std::size_t k = 0; k < block.tS.size(); ++k) {
        for (std::size_t a = 0; a < 3; ++a)
            m_rates[a]->addData(block.tS[k], block.rateDps[k][static_cast<Eigen::Index>(a)]);
    }
}

void LivePlots::appendHeading(const acquisition::FilterPose& pose)
{
    // The filter lags the stream by its look-ahead: drawn at the time it has reached. A
    // wrap through ±180° breaks the line rather than drawing a stroke across the plot.
    const double headingDeg = dsp::inertial::headingDeg(pose.qBodyToNav);
    if (!m_heading->data()->isEmpty() && pose.streamTimeS <= (m_heading->data()->constEnd() - 1)->key)
        return;
    if (!m_heading->data()->isEmpty() && std::abs(headingDeg - m_lastHeadingDeg) > 180.0)
        m_heading->addData(pose.streamTimeS - 1e-6, qQNaN());
    m_heading->addData(pose.streamTimeS, headingDeg);
    m_lastHeadingDeg = headingDeg;
    if (!m_tilt->yAxis2->visible()) {
        m_tilt->yAxis2->setVisible(true);
        m_heading->addToLegend();
        m_tiltTitle->setText(tr("Roll, pitch and heading"));
    }
}

void LivePlots::showRates()
{
    m_haveRates = true;
    m_rate->setVisible(true);
}

void LivePlots::markAllDirty()
{
    // The rate plot stays hidden for an accelerometer-only pointer: nothing to redraw there.
    for (QCustomPlot* plot : plots())
        if (plot != m_rate || m_haveRates)
            m_refresher.markDirty(plot);
}

void LivePlots::addStroke(const dsp::StrokeResult& stroke)
{
    const dsp::StrokeTraces& traces = stroke.traces;
    if (!traces.tS.empty() && traces.tiltEstimate.size() == traces.tS.size()) {
        // Consecutive windows overlap in their rests: the newer estimate replaces the older.
        // Each stroke's estimate is its own segment: a NaN on either side breaks the line.
        const double gapS = 1e-6;
        for (QCPGraph* g : m_tiltEstimate) {
            g->data()->remove(traces.tS.front() - 2.0 * gapS, traces.tS.back() + 2.0 * gapS);
            g->addData(traces.tS.front() - gapS, qQNaN());
            g->addData(traces.tS.back() + gapS, qQNaN());
        }
        for (std::size_t k = 0; k < traces.tS.size(); ++k) {
            m_tiltEstimate[0]->addData(traces.tS[k], traces.tiltEstimate[k].rollRad * kRadToDeg);
            m_tiltEstimate[1]->addData(traces.tS[k], traces.tiltEstimate[k].pitchRad * kRadToDeg);
        }
    } else {
        // Without traces: the estimator's shape, constant in the rests and linear across
        // the motion (seed eqs. 3.9–3.14).
        const double restS = 0.4;
        for (QCPGraph* g : m_tiltEstimate)
            g->data()->remove(stroke.startS - restS, stroke.endS + restS + 1e-9);
        const std::array<double, 4> t{stroke.startS - restS, stroke.startS, stroke.endS, stroke.endS + restS};
        const std::array<dsp::Tilt, 4> v{stroke.tiltStart, stroke.tiltStart, stroke.tiltEnd, stroke.tiltEnd};
        for (std::size_t k = 0; k < 4; ++k) {
            m_tiltEstimate[0]->addData(t[k], v[k].rollRad * kRadToDeg);
            m_tiltEstimate[1]->addData(t[k], v[k].pitchRad * kRadToDeg);
        }
    }
    for (QCustomPlot* plot : plots()) {
        auto* band = new QCPItemRect(plot);
        band->topLeft->setTypeX(QCPItemPosition::ptPlotCoords);
        band->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
        band->bottomRight->setTypeX(QCPItemPosition::ptPlotCoords);
        band->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
        band->topLeft->setCoords(stroke.startS, 0.0);
        band->bottomRight->setCoords(stroke.endS, 1.0);
        band->setPen(QPen(QColor(0x1f, 0x77, 0xb4, 160), 1.0, Qt::DashLine));
        band->setBrush(QColor(0x1f, 0x77, 0xb4, 28));
        band->setClipToAxisRect(true);
        m_strokeBands.push_back(band);
    }
    trim();
    markAllDirty();
}

void LivePlots::setShowFiltered(bool filtered)
{
    m_showFiltered = filtered;
    for (std::size_t a = 0; a < 3; ++a) {
        m_raw[a]->setVisible(!filtered);
        m_filtered[a]->setVisible(filtered);
        if (filtered) {
            m_raw[a]->removeFromLegend();
            m_filtered[a]->addToLegend();
        } else {
            m_filtered[a]->removeFromLegend();
            m_raw[a]->addToLegend();
        }
    }
    m_accel->yAxis->setLabel(filtered ? tr("calibrated, filtered (g)") : tr("raw (g)"));
    updateAxes();
    m_refresher.markDirty(m_accel);
}

void LivePlots::setHistoryS(double historyS)
{
    m_historyS = std::clamp(historyS, 1.0, 600.0);
    trim();
    updateAxes();
    markAllDirty();
}

void LivePlots::clear()
{
    for (QCustomPlot* plot : plots()) {
        for (int i = 0; i < plot->graphCount(); ++i)
            plot->graph(i)->data()->clear();
    }
    for (QCPItemRect* band : m_strokeBands)
        band->parentPlot()->removeItem(band);
    m_strokeBands.clear();
    m_haveData = false;
    m_latestS = 0.0;
    m_firstS = 0.0;
    // The next source may have no gyro: its rates and heading appear again with its first block.
    m_haveRates = false;
    m_rate->setVisible(false);
    m_tilt->yAxis2->setVisible(false);
    m_heading->removeFromLegend();
    m_tiltTitle->setText(tr("Roll and pitch"));
    markAllDirty();
}

int LivePlots::headingPoints() const
{
    return m_heading->dataCount();
}

int LivePlots::heldSamples() const
{
    return m_raw[0]->dataCount();
}

void LivePlots::trim()
{
    // Bounded history: a little more than the window, so the left edge never shows a gap.
    const double oldestS = m_latestS - m_historyS - 1.0;
    for (QCustomPlot* plot : plots()) {
        for (int i = 0; i < plot->graphCount(); ++i)
            plot->graph(i)->data()->removeBefore(oldestS);
    }
    while (!m_strokeBands.empty() && m_strokeBands.front()->bottomRight->coords().x() < oldestS) {
        QCPItemRect* band = m_strokeBands.front();
        band->parentPlot()->removeItem(band);
        m_strokeBands.pop_front();
    }
}

void LivePlots::updateAxes()
{
    if (!m_haveData)
        return;
    // Until the window is full it starts at the first sample, so nothing is empty on the left.
    const double lowerS = std::max(m_firstS, m_latestS - m_historyS);
    for (QCustomPlot* plot : plots())
        plot->xAxis->setRange(lowerS, lowerS + m_historyS);
    fitValueAxis(*m_accel, 0.25);
    fitValueAxis(*m_rate, 20.0);
    fitValueAxis(*m_tilt, 4.0);
}

} // namespace accelnav::ui
