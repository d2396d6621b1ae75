#pragma once

// The chained path (docs/pipeline.md §11): every stroke since the reference placed end to end in the
// reference frame's horizontal plane (Pnx against Pny, equal scales, cm grid), each stroke's
// end numbered, the reference at the origin, and the tip now with its 1σ distance
// uncertainty as a circle; above it, the tip's position and distance from the reference.

#include "acquisition/live_navigation.h"
#include "dsp/position_tracker.h"

#include <QPointF>
#include <QSize>
#include <QString>
#include <QWidget>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPItemEllipse;
class QLabel;

namespace accelnav::ui {

class PlotRefresher;

/// The path of the strokes since the reference and the tip's readout.
class ChainedPathView final : public QWidget {
    Q_OBJECT
public:
    explicit ChainedPathView(PlotRefresher* refresher = nullptr, QWidget* parent = nullptr);

    /// "x 1.23 y −4.56 z 0.10 cm · 4.73 ± 0.31 cm from the reference", with "provisional" while a stroke is open.
    [[nodiscard]] static QString tipText(const acquisition::TipPose& pose);

    /// A new reference: the path starts again at the origin.
    void clear();
    /// A stroke chained since the reference (a stroke placed on an ended chain is ignored).
    void addStroke(const dsp::ChainedStroke& chained);
    /// Where the tip is now.
    void showTip(const acquisition::TipPose& pose);

    [[nodiscard]] QCustomPlot* plot() const { return m_plot; }
    [[nodiscard]] int strokeCount() const { return m_strokes; }
    /// The numbers drawn at the stroke ends, in order.
    [[nodiscard]] QStringList numberLabels() const;
    [[nodiscard]] QPointF tipCm() const { return m_tipCm; }
    [[nodiscard]] double tipRadiusCm() const { return m_radiusCm; }
    [[nodiscard]] QString readoutText() const;

private:
    void fit();
    void checkLayout();
    void changed();

    QCustomPlot* m_plot;
    PlotRefresher* m_refresher;
    QLabel* m_readout;
    QCPCurve* m_path = nullptr;
    QCPGraph* m_ends = nullptr;
    QCPGraph* m_reference = nullptr;
    QCPGraph* m_tip = nullptr;
    QCPItemEllipse* m_circle = nullptr;
    QPointF m_tipCm;
    double m_radiusCm = 0.0;
    QSize m_fittedRect;
    int m_strokes = 0;
};

} // namespace accelnav::ui
