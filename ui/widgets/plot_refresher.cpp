#include "ui/widgets/plot_refresher.h"

#include <qcustomplot.h>

#include <utility>

namespace accelnav::ui {

PlotRefresher::PlotRefresher(int intervalMs, QObject* parent)
    : QObject(parent)
{
    m_timer.setSingleShot(true);
    m_timer.setInterval(intervalMs);
    connect(&m_timer, &QTimer::timeout, this, &PlotRefresher::flush);
}

void PlotRefresher::requestReplot(PlotRefresher* refresher, QCustomPlot* plot)
{
    if (refresher != nullptr)
        refresher->markDirty(plot);
    else
        plot->replot(QCustomPlot::rpQueuedReplot);
}

void PlotRefresher::markDirty(QCustomPlot* plot)
{
    if (plot == nullptr)
        return;
    if (!m_dirty.contains(plot))
        m_dirty.append(plot);
    if (!m_timer.isActive())
        m_timer.start();
}

void PlotRefresher::flush()
{
    replotDirty(false);
}

void PlotRefresher::flushNow()
{
    replotDirty(true);
}

void PlotRefresher::replotDirty(bool immediate)
{
    m_timer.stop();
    const QVector<QPointer<QCustomPlot>> dirty = std::exchange(m_dirty, {});
    for (const QPointer<QCustomPlot>& plot : dirty) {
        if (plot) {
            plot->replot(immediate ? QCustomPlot::rpImmediateRefresh : QCustomPlot::rpQueuedReplot);
            ++m_replots;
        }
    }
}

} // namespace accelnav::ui
