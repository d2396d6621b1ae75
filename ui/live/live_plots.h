#pragma once

// The live panels: acceleration x/y/z (raw or filtered) and roll/pitch with the
// estimate of docs/pipeline.md §6, scrolling over a bounded window of recent time; with a
// 6-axis pointer also its angular rates (x/y/z, deg/s) and the filter's heading beside roll and
// pitch (docs/pipeline.md §14). Data arrives in blocks (20–50 Hz); the plots are redrawn by
// the PlotRefresher, never per block.

#include "acquisition/live_types.h"
#include "dsp/stroke_estimator.h"

#include <QWidget>

#include <array>
#include <deque>

class QCustomPlot;
class QCPGraph;
class QCPItemRect;
class QCPTextElement;

namespace accelnav::ui {

class PlotRefresher;

/// Acceleration, angular rate and attitude of the pointer over the last historyS seconds.
class LivePlots final : public QWidget {
    Q_OBJECT
public:
    explicit LivePlots(PlotRefresher& refresher, QWidget* parent = nullptr);

    /// New samples of the pipeline's sensor.
    void appendBlock(const acquisition::LiveBlock& block);
    /// A finished stroke: its motion bounds and the tilt estimate across it.
    void addStroke(const dsp::StrokeResult& stroke);
    /// Filtered (calibrated, low-passed, aligned for the filter delay) or raw readings.
    void setShowFiltered(bool filtered);
    /// Length of the scrolling window, s; older data is dropped.
    void setHistoryS(double historyS);
    void clear();

    [[nodiscard]] bool showsFiltered() const { return m_showFiltered; }
    [[nodiscard]] double historyS() const { return m_historyS; }
    /// Samples held by one acceleration graph (bounded by the window).
    [[nodiscard]] int heldSamples() const;
    /// Newest sample time shown, s.
    [[nodiscard]] double latestTimeS() const { return m_latestS; }
    /// Stroke bound markers currently held (bounded by the window).
    [[nodiscard]] int strokeMarkers() const { return static_cast<int>(m_strokeBands.size()); }
    [[nodiscard]] QCustomPlot* accelerationPlot() const { return m_accel; }
    [[nodiscard]] QCustomPlot* tiltPlot() const { return m_tilt; }
    /// The angular rates; shown once a block carries a gyro.
    [[nodiscard]] QCustomPlot* ratePlot() const { return m_rate; }
    [[nodiscard]] bool showsRates() const { return m_haveRates; }
    /// Heading points held (one per block of a 6-axis pointer's filter).
    [[nodiscard]] int headingPoints() const;

private:
    void appendRates(const acquisition::LiveBlock& block);
    void appendHeading(const acquisition::FilterPose& pose);
    void showRates();
    [[nodiscard]] std::array<QCustomPlot*, 3> plots() const { return {m_accel, m_rate, m_tilt}; }
    void markAllDirty();
    void trim();
    void updateAxes();

    PlotRefresher& m_refresher;
    QCustomPlot* m_accel;
    QCustomPlot* m_rate;
    QCustomPlot* m_tilt;
    std::array<QCPGraph*, 3> m_raw{};
    std::array<QCPGraph*, 3> m_filtered{};
    QCPGraph* m_button = nullptr;
    std::array<QCPGraph*, 3> m_rates{};
    QCPGraph* m_heading = nullptr;
    QCPTextElement* m_tiltTitle = nullptr;
    double m_lastHeadingDeg = 0.0;
    std::array<QCPGraph*, 2> m_tiltSample{};
    std::array<QCPGraph*, 2> m_tiltEstimate{};
    std::deque<QCPItemRect*> m_strokeBands;
    double m_historyS = 10.0;
    double m_latestS = 0.0;
    double m_firstS = 0.0;
    bool m_haveData = false;
    bool m_showFiltered = true;
    bool m_haveRates = false;
};

} // namespace accelnav::ui
