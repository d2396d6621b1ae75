#pragma once

// The pivot step's live picture: the pointer's axis seen from above on a polar plot
// (centre: straight up, rings every 15° of lean, the outer one at 60°), its path since the
// start, and the directions covered so far as a shaded area around the starting point,
// so the user sees which ways are still to swing.

#include "dsp/types.h"

#include <QPointF>
#include <QWidget>

#include <array>
#include <vector>

class QPainter;

namespace accelnav::ui {

/// A polar plot of the pointer's axis directions (unit vectors, z up).
class PivotCoverage final : public QWidget {
    Q_OBJECT
public:
    explicit PivotCoverage(QWidget* parent = nullptr);

    /// The directions so far, oldest first (the first is the start's).
    void setDirections(const std::vector<dsp::Vec3>& directions);
    /// Sectors around the start (of kSectors) the axis has swung at least kCoveredDeg into.
    [[nodiscard]] int coveredSectors() const;

    static constexpr int kSectors = 12;
    static constexpr double kCoveredDeg = 10.0;   ///< a sector counts as covered from this swing, deg
    static constexpr double kOuterLeanDeg = 60.0; ///< lean at the plot's edge, deg

    [[nodiscard]] QSize sizeHint() const override { return {360, 360}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {220, 220}; }

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    /// Plot coordinates of a direction: lean from vertical as radius (degrees), azimuth as angle.
    [[nodiscard]] static QPointF planeDeg(const dsp::Vec3& direction);
    void drawGrid(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const;
    void drawCoverage(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const;
    void drawPath(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const;
    void drawRingLabels(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const;

    std::vector<QPointF> m_pointsDeg;
    std::array<double, kSectors> m_reachDeg{};   ///< farthest swing from the start per sector, deg
};

} // namespace accelnav::ui
