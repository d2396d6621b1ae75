#include "ui/calibration/pivot_coverage.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kSectorRad = 2.0 * std::numbers::pi / PivotCoverage::kSectors;

/// A plot point in degrees to the screen (y up).
QPointF toScreen(const QPointF& centre, double pixelsPerDeg, const QPointF& pointDeg)
{
    return {centre.x() + pixelsPerDeg * pointDeg.x(), centre.y() - pixelsPerDeg * pointDeg.y()};
}

} // namespace

PivotCoverage::PivotCoverage(QWidget* parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("pivotCoverage"));
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

QPointF PivotCoverage::planeDeg(const dsp::Vec3& direction)
{
    const double norm = direction.norm();
    if (!(norm > 0.0))
        return {};
    const double leanDeg = std::acos(std::clamp(direction.z() / norm, -1.0, 1.0)) * kRadToDeg;
    const double azimuthRad = std::atan2(direction.y(), direction.x());
    return {leanDeg * std::cos(azimuthRad), leanDeg * std::sin(azimuthRad)};
}

void PivotCoverage::setDirections(const std::vector<dsp::Vec3>& directions)
{
    m_pointsDeg.clear();
    m_reachDeg.fill(0.0);
    m_pointsDeg.reserve(directions.size());
    for (const dsp::Vec3& d : directions)
        m_pointsDeg.push_back(planeDeg(d));
    if (!m_pointsDeg.empty()) {
        const QPointF start = m_pointsDeg.front();
        for (const QPointF& p : m_pointsDeg) {
            const QPointF d = p - start;
            const double reach = std::hypot(d.x(), d.y());
            if (!(reach > 0.0))
                continue;
            double angle = std::atan2(d.y(), d.x());
            if (angle < 0.0)
                angle += 2.0 * std::numbers::pi;
            const int sector = std::min(kSectors - 1, static_cast<int>(angle / kSectorRad));
            double& sectorReach = m_reachDeg[static_cast<std::size_t>(sector)];
            sectorReach = std::max(sectorReach, reach);
        }
    }
    update();
}

int PivotCoverage::coveredSectors() const
{
    return static_cast<int>(std::count_if(m_reachDeg.begin(), m_reachDeg.end(), [](double r) { return r >= kCoveredDeg; }));
}

void PivotCoverage::paintEvent(QPaintEvent*)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().base());
    const double radiusPx = 0.5 * std::min(width(), height()) - 18.0;
    if (radiusPx <= 10.0)
        return;
    const QPointF centre(0.5 * width(), 0.5 * height());
    const double pixelsPerDeg = radiusPx / kOuterLeanDeg;
    drawGrid(painter, centre, pixelsPerDeg);
    drawCoverage(painter, centre, pixelsPerDeg);
    drawPath(painter, centre, pixelsPerDeg);
    drawRingLabels(painter, centre, pixelsPerDeg);
}

void PivotCoverage::drawGrid(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const
{
    const QColor grid = palette().color(QPalette::Mid);
    painter.setPen(QPen(grid, 1.0));
    painter.setBrush(Qt::NoBrush);
    for (int ringDeg = 15; ringDeg <= static_cast<int>(kOuterLeanDeg); ringDeg += 15) {
        const double r = ringDeg * pixelsPerDeg;
        painter.drawEllipse(centre, r, r);
    }
    const double outer = kOuterLeanDeg * pixelsPerDeg;
    painter.drawLine(QPointF(centre.x() - outer, centre.y()), QPointF(centre.x() + outer, centre.y()));
    painter.drawLine(QPointF(centre.x(), centre.y() - outer), QPointF(centre.x(), centre.y() + outer));
}

void PivotCoverage::drawRingLabels(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const
{
    // Drawn last on a patch of the background, on the lower right diagonal, so the path never hides them.
    const QFontMetricsF metrics(painter.font());
    const double diagonal = std::numbers::sqrt2 / 2.0;
    for (int ringDeg = 15; ringDeg <= static_cast<int>(kOuterLeanDeg); ringDeg += 15) {
        const QString text = QStringLiteral("%1°").arg(ringDeg);
        const double r = ringDeg * pixelsPerDeg;
        QRectF box = metrics.boundingRect(text).adjusted(-2.0, 0.0, 2.0, 0.0);
        box.moveCenter(QPointF(centre.x() + r * diagonal, centre.y() + r * diagonal));
        painter.fillRect(box, palette().base());
        painter.setPen(palette().color(QPalette::Dark));
        painter.drawText(box, Qt::AlignCenter, text);
    }
}

void PivotCoverage::drawCoverage(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const
{
    if (m_pointsDeg.empty())
        return;
    // One vertex per sector at its middle angle: the area the axis has swung over.
    QPolygonF area;
    const QPointF start = m_pointsDeg.front();
    for (int k = 0; k < kSectors; ++k) {
        const double angle = (k + 0.5) * kSectorRad;
        const double reach = m_reachDeg[static_cast<std::size_t>(k)];
        area << toScreen(centre, pixelsPerDeg, start + QPointF(reach * std::cos(angle), reach * std::sin(angle)));
    }
    painter.setPen(QPen(QColor(30, 122, 30, 160), 1.0));
    painter.setBrush(QColor(60, 170, 60, 70));
    painter.drawPolygon(area);
}

void PivotCoverage::drawPath(QPainter& painter, const QPointF& centre, double pixelsPerDeg) const
{
    if (m_pointsDeg.empty())
        return;
    const double edgeDeg = kOuterLeanDeg;
    auto clamped = [&](const QPointF& p) {
        const double r = std::hypot(p.x(), p.y());
        return r > edgeDeg ? p * (edgeDeg / r) : p;
    };
    QPainterPath path;
    path.moveTo(toScreen(centre, pixelsPerDeg, clamped(m_pointsDeg.front())));
    for (const QPointF& p : m_pointsDeg)
        path.lineTo(toScreen(centre, pixelsPerDeg, clamped(p)));
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(QColor(40, 90, 170), 1.5));
    painter.drawPath(path);
    // The start as a square, the axis now as a dot.
    const QPointF start = toScreen(centre, pixelsPerDeg, clamped(m_pointsDeg.front()));
    painter.setPen(QPen(Qt::black, 1.0));
    painter.setBrush(Qt::white);
    painter.drawRect(QRectF(start.x() - 4.0, start.y() - 4.0, 8.0, 8.0));
    painter.setBrush(QColor(190, 30, 30));
    painter.drawEllipse(toScreen(centre, pixelsPerDeg, clamped(m_pointsDeg.back())), 5.5, 5.5);
}

} // namespace accelnav::ui
