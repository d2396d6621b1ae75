#pragma once

// The chained path (docs/pipeline.md §11, §14): every stroke since the reference placed end
// to end in the reference frame, as a top view (Pnx against Pny) and a side view (Pnx against
// Pnz) side by side, both at one scale (equal cm per pixel across and within the views, cm
// grid), each stroke's end numbered, the reference at the origin, and the tip now with its
// 1σ ellipse (the per-axis σ of the two axes a view shows). Above them, the tip's position,
// its distance from the reference and its heading — which an accelerometer alone does not
// observe, and the readout says so.

#include "acquisition/live_navigation.h"
#include "dsp/position_tracker.h"
#include "dsp/types.h"

#include <QSize>
#include <QString>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

class QCustomPlot;
class QLabel;

namespace accelnav::ui {

class PlotRefresher;

/// The path of the strokes since the reference and the tip's readout.
class ChainedPathView final : public QWidget {
    Q_OBJECT
public:
    enum class Projection { Top, Side };

    explicit ChainedPathView(PlotRefresher* refresher = nullptr, QWidget* parent = nullptr);
    ~ChainedPathView() override;

    /// "Tip x 1.23 y −4.56 z 0.10 cm · 4.73 ± 0.31 cm from the reference · heading 12.3°",
    /// with "(stroke in progress)" while a stroke is open; an accelerometer-only pose says
    /// that the heading is not observed.
    [[nodiscard]] static QString tipText(const acquisition::TipPose& pose);

    /// A new reference: the path starts again at the origin.
    void clear();
    /// A stroke chained since the reference (a stroke placed on an ended chain is ignored);
    /// pathM, when given, is the tip's path during it from its start (StrokeResult::positionNavM),
    /// drawn thinned; without it the stroke is a straight line from its start to its end.
    void addStroke(const dsp::ChainedStroke& chained, const std::vector<dsp::Vec3>& pathM = {});
    /// Where the tip is now.
    void showTip(const acquisition::TipPose& pose);

    [[nodiscard]] QCustomPlot* plot(Projection projection = Projection::Top) const;
    [[nodiscard]] int strokeCount() const { return m_strokes; }
    /// The numbers drawn at the stroke ends of a view, in order.
    [[nodiscard]] QStringList numberLabels(Projection projection = Projection::Top) const;
    /// The tip and its 1σ per axis as drawn, cm.
    [[nodiscard]] const dsp::Vec3& tipCm() const { return m_tipCm; }
    [[nodiscard]] const dsp::Vec3& tipSigmaCm() const { return m_tipSigmaCm; }
    /// Centimetres per pixel of a view, across and up (equal within and across the views once laid out).
    [[nodiscard]] QPointF centimetresPerPixel(Projection projection) const;
    [[nodiscard]] QString readoutText() const;

private:
    class PathPlot;

    void fit();
    void checkLayout();
    void changed();

    std::array<std::unique_ptr<PathPlot>, 2> m_views;
    PlotRefresher* m_refresher;
    QLabel* m_readout;
    dsp::Vec3 m_tipCm = dsp::Vec3::Zero();
    dsp::Vec3 m_tipSigmaCm = dsp::Vec3::Zero();
    int m_strokes = 0;
};

} // namespace accelnav::ui
