#pragma once

// Coalesced replots (STYLE: replot on a timer, PlotJuggler-like ~30–40 ms): data may
// arrive at 20–50 Hz per plot and per sensor, but each plot is redrawn at most once per
// interval, with QCustomPlot's queued replot.

#include <QObject>
#include <QPointer>
#include <QTimer>
#include <QVector>

class QCustomPlot;

namespace accelnav::ui {

/// Collects plots whose data changed and replots them together when the interval ends.
class PlotRefresher final : public QObject {
    Q_OBJECT
public:
    explicit PlotRefresher(int intervalMs = 33, QObject* parent = nullptr);

    /// The plot's data changed; it is redrawn at the end of the current interval.
    void markDirty(QCustomPlot* plot);
    /// Queues the replot of everything marked (the timer's end).
    void flush();
    /// Replots everything marked at once (before a screenshot or an export).
    void flushNow();
    /// The plot's data changed: marked on the refresher when there is one, else replotted
    /// at the next event-loop turn.
    static void requestReplot(PlotRefresher* refresher, QCustomPlot* plot);

    [[nodiscard]] int intervalMs() const { return m_timer.interval(); }
    /// Replots issued so far, for tests and the latency benchmark.
    [[nodiscard]] quint64 replots() const { return m_replots; }

private:
    void replotDirty(bool immediate);

    QTimer m_timer;
    QVector<QPointer<QCustomPlot>> m_dirty;
    quint64 m_replots = 0;
};

} // namespace accelnav::ui
