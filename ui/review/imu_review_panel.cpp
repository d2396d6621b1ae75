#include "ui/review/imu_review_panel.h"

#include "ui/widgets/chained_path_view.h"
#include "ui/widgets/plot_export.h"
#include "ui/widgets/plot_style.h"

#include <qcustomplot.h>

#include <QVBoxLayout>

#include <algorithm>
#include <array>

namespace accelnav::ui {

namespace {

constexpr double kContextS = 0.5;   ///< readings shown before and after the motion, s

/// The motion's bounds as a shaded band across the plot's height.
void addMotionBand(QCustomPlot& plot, double startS, double endS)
{
    auto* band = new QCPItemRect(&plot);
    band->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
    band->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
    band->topLeft->setCoords(startS, 0.0);
    band->bottomRight->setCoords(endS, 1.0);
    band->setPen(QPen(QColor(0x1f, 0x77, 0xb4, 160), 1.0, Qt::DashLine));
    band->setBrush(QColor(0x1f, 0x77, 0xb4, 28));
}

} // namespace

ImuReviewPanel::ImuReviewPanel(QWidget* parent)
    : QWidget(parent)
    , m_accel(new QCustomPlot(this))
    , m_rate(new QCustomPlot(this))
    , m_path(new ChainedPathView(nullptr, this))
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    const std::array<QCustomPlot*, 2> readings{m_accel, m_rate};
    const std::array<QString, 2> titles{tr("Acceleration, raw"), tr("Angular rate, raw")};
    const std::array<QString, 2> units{tr("g"), tr("°/s")};
    const std::array<QString, 2> symbols{QStringLiteral("a"), QStringLiteral("ω")};
    for (std::size_t k = 0; k < readings.size(); ++k) {
        QCustomPlot& plot = *readings[k];
        setupPlot(plot, titles[k]);
        plot.xAxis->setLabel(tr("time (s)"));
        plot.yAxis->setLabel(units[k]);
        plot.setMinimumHeight(170);
        plot.setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        for (int a = 0; a < 3; ++a)
            addComponentGraph(plot, componentColour(a), symbols[k] + componentName(a));
        placeLegendBelow(plot);
        layout->addWidget(&plot, 2);
    }
    m_path->setObjectName(QStringLiteral("reviewPathView"));
    m_path->setMinimumHeight(320);
    layout->addWidget(m_path, 5);
}

void ImuReviewPanel::showStroke(const ReviewSession& session, const ReviewRun& run, std::size_t row)
{
    if (row >= run.strokes.size() || row >= run.chained.size()) {
        clear();
        return;
    }
    showReadings(session, run.strokes[row]);
    showPath(run, row);
}

void ImuReviewPanel::showReadings(const ReviewSession& session, const dsp::StrokeResult& stroke)
{
    const double fromS = stroke.startS - kContextS;
    const double toS = stroke.endS + kContextS;
    const auto first = std::lower_bound(session.samples.begin(), session.samples.end(), fromS,
                                        [](const dsp::Sample& s, double t) { return s.tS < t; });
    std::array<QVector<double>, 3> accel;
    std::array<QVector<double>, 3> rate;
    QVector<double> keys;
    for (auto it = first; it != session.samples.end() && it->tS <= toS; ++it) {
        keys.append(it->tS);
        for (int a = 0; a < 3; ++a) {
            accel[static_cast<std::size_t>(a)].append(it->accelG[a]);
            rate[static_cast<std::size_t>(a)].append(it->gyroDps[a]);
        }
    }
    for (QCustomPlot* plot : {m_accel, m_rate}) {
        plot->clearItems();
        const auto& values = plot == m_accel ? accel : rate;
        for (int a = 0; a < 3; ++a)
            plot->graph(a)->setData(keys, values[static_cast<std::size_t>(a)], true);
        addMotionBand(*plot, stroke.startS, stroke.endS);
        plot->xAxis->setRange(fromS, toS);
    }
    fitValueAxis(*m_accel, 0.25);
    fitValueAxis(*m_rate, 20.0);
    for (QCustomPlot* plot : {m_accel, m_rate})
        plot->replot(QCustomPlot::rpQueuedReplot);
}

void ImuReviewPanel::showPath(const ReviewRun& run, std::size_t row)
{
    // The strokes since the reference up to this one, and the tip where this one ended.
    m_path->clear();
    const dsp::ChainedStroke& at = run.chained[row];
    const std::size_t since = static_cast<std::size_t>(std::max(1, at.number));
    for (std::size_t k = row + 1 - std::min(row + 1, since); k <= row; ++k)
        m_path->addStroke(run.chained[k], run.strokes[k].positionNavM);
    acquisition::TipPose tip;
    tip.positionM = at.positionM;
    tip.positionSigmaM = at.positionSigmaM;
    tip.distanceFromReferenceM = at.distanceFromReferenceM;
    tip.distanceSigmaM = at.distanceSigmaM;
    tip.orientation = run.strokes[row].orientationEnd;
    tip.strokesSinceReference = at.number;
    m_path->showTip(tip);
}

void ImuReviewPanel::clear()
{
    for (QCustomPlot* plot : {m_accel, m_rate}) {
        plot->clearItems();
        for (int i = 0; i < plot->graphCount(); ++i)
            plot->graph(i)->data()->clear();
        plot->replot(QCustomPlot::rpQueuedReplot);
    }
    m_path->clear();
}

std::vector<QCustomPlot*> ImuReviewPanel::plots() const
{
    return {m_accel, m_rate, m_path->plot(ChainedPathView::Projection::Top), m_path->plot(ChainedPathView::Projection::Side)};
}

bool ImuReviewPanel::exportPng(const QString& path, QString& error)
{
    return savePlotsPng(*this, plots(), path, error);
}

bool ImuReviewPanel::exportPdf(const QString& path, QString& error)
{
    return savePlotsPdf(plots(), path, tr("accelnav stroke of a 6-axis pointer"), error);
}

} // namespace accelnav::ui
