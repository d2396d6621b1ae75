#pragma once

// The shared look of the console's plots: component colours, title, fonts and margins,
// so that x, y and z mean the same colour in every panel and figure.

#include <QColor>
#include <QRectF>
#include <QSize>
#include <QString>

class QCustomPlot;
class QCPGraph;
class QCPTextElement;

namespace accelnav::ui {

/// Colour of a vector component (0 = x red, 1 = y green, 2 = z blue).
[[nodiscard]] QColor componentColour(int axis);
/// Colour of roll (0) and pitch (1) in the tilt plots.
[[nodiscard]] QColor tiltColour(int angle);
/// Name of a vector component: "x", "y" or "z".
[[nodiscard]] QString componentName(int axis);

/// Fonts, margins, antialiasing and a legend every plot of the console uses; adds a
/// title row when title is not empty and returns its element (nullptr otherwise).
QCPTextElement* setupPlot(QCustomPlot& plot, const QString& title = {});

/// Moves the legend out of the data, into a row of its own under the axis rect, with
/// at most `columns` items side by side (0: all in one row).
void placeLegendBelow(QCustomPlot& plot, int columns = 0);

/// A line graph of one component in its colour; `width` in pixels.
QCPGraph* addComponentGraph(QCustomPlot& plot, const QColor& colour, const QString& name, double width = 1.2);

/// Fits the value axis to the graphs' visible data (within the key range) with a margin,
/// never narrower than minSpan, so a still signal does not fill the plot with noise.
void fitValueAxis(QCustomPlot& plot, double minSpan);

/// Both axes on a centimetre grid with sub-grid and a visible zero line (plan views).
void setupCentimetreGrid(QCustomPlot& plot);
/// A plan view of the navigation frame: setupPlot with the title, Pnx across and Pny
/// up on a centimetre grid, the legend in rows of three below.
void setupPlanView(QCustomPlot& plot, const QString& title);
/// Equal cm per pixel on both axes around boundsCm (with a margin, never narrower than
/// minSpanCm), so a circle is round and a diagonal is 45°. Returns the axis-rect size it
/// fitted for; the layout may change it, see needsRefit.
QSize fitEqualScales(QCustomPlot& plot, const QRectF& boundsCm, double minSpanCm);
/// The axis rect's size from the last layout (estimated from the widget before the first).
[[nodiscard]] QSize axisRectSize(const QCustomPlot& plot);
/// The cm per pixel at which boundsCm, with a margin and never under minSpanCm either way, fits a rect this size.
[[nodiscard]] double centimetresPerPixelToShow(const QRectF& boundsCm, const QSize& rect, double minSpanCm);
/// Equal scales of cmPerPixel around centreCm (so views shown at one scale compare at a glance);
/// returns the axis-rect size it fitted for.
QSize showAtScale(QCustomPlot& plot, const QPointF& centreCm, double cmPerPixel);
/// True when the axis rect is no longer the size the ranges were fitted for.
[[nodiscard]] bool needsRefit(const QCustomPlot& plot, const QSize& fittedRect);

} // namespace accelnav::ui
