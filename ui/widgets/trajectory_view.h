#pragma once

// The trajectory view (seed fig. 3.8 / 4.9): P_nx against P_ny of a stroke, equal axis
// scales on a centimetre grid, start and end markers, the provisional path while the
// button is held, the compensated path when the stroke ends, and the 1σ uncertainty as
// a circle around the end point.

#include "dsp/stroke_estimator.h"

#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QWidget>

#include <vector>

class QCustomPlot;
class QCPCurve;
class QCPGraph;
class QCPItemEllipse;
class QCPItemLine;
class QCPItemText;

namespace accelnav::ui {

class PlotRefresher;

/// Draws one stroke's horizontal trajectory; a previous result may be drawn beside it.
class TrajectoryView final : public QWidget {
    Q_OBJECT
public:
    /// With a refresher the replots are coalesced with the other live plots.
    explicit TrajectoryView(PlotRefresher* refresher = nullptr, QWidget* parent = nullptr);

    /// The stroke in progress (the running estimate, before ZVC settles it).
    void showProvisional(const dsp::StrokeResult& stroke);
    /// A finished stroke: its compensated path, markers and uncertainty circle.
    void showStroke(const dsp::StrokeResult& stroke);
    /// A path of points (m, navigation frame; drawn x against y) such as a 6-axis pointer's
    /// tip since the reference, its end with a 1σ circle of radiusCm, and a label.
    void showPath(const std::vector<dsp::Vec3>& positionsM, double radiusCm, const QString& label);
    /// The same stroke from another run, drawn grey and dashed, labelled (e.g. "thesis").
    void showComparison(const dsp::StrokeResult& stroke, const QString& label);
    void clearComparison();
    void clear();

    [[nodiscard]] QCustomPlot* plot() const { return m_plot; }
    /// A finished stroke is shown.
    [[nodiscard]] bool hasStroke() const { return m_hasStroke; }
    /// Only the provisional path of a stroke in progress is shown.
    [[nodiscard]] bool isProvisional() const { return m_provisional; }
    /// Points of the path shown (compensated or provisional).
    [[nodiscard]] int pathPointCount() const;
    /// End point of the path shown, cm in the navigation frame.
    [[nodiscard]] QPointF endPointCm() const { return m_endCm; }
    /// Radius of the uncertainty circle, cm (0 when none is drawn).
    [[nodiscard]] double uncertaintyRadiusCm() const { return m_radiusCm; }
    /// Plot scale of each axis after the last replot, cm per pixel (equal when the view is right).
    [[nodiscard]] double cmPerPixelX() const;
    [[nodiscard]] double cmPerPixelY() const;

private:
    void setPath(QCPCurve* curve, const dsp::StrokeResult& stroke);
    void setMarkers(const dsp::StrokeResult& stroke, bool withCircle);
    void updateBounds();
    void fitEqualScales();
    void checkLayout();
    void changed();

    QCustomPlot* m_plot;
    PlotRefresher* m_refresher;
    QCPCurve* m_path = nullptr;
    QCPCurve* m_provisionalPath = nullptr;
    QCPCurve* m_comparisonPath = nullptr;
    QCPGraph* m_startMarker = nullptr;
    QCPGraph* m_endMarker = nullptr;
    QCPItemEllipse* m_circle = nullptr;
    QCPItemLine* m_chord = nullptr;
    QCPItemText* m_label = nullptr;
    QRectF m_boundsCm;
    QPointF m_endCm;
    double m_radiusCm = 0.0;
    QSize m_fittedRect;
    bool m_hasStroke = false;
    bool m_provisional = false;
};

} // namespace accelnav::ui
