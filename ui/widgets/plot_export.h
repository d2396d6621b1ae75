#pragma once

// Figures written to files as a user asks for them (the review's "Export figures…"): one
// PNG of a window's plots as shown, or a PDF with one vector page per plot.

#include <QString>

#include <vector>

class QCustomPlot;
class QWidget;

namespace accelnav::ui {

/// Redraws the plots and saves a picture of `shown` (the widget that holds them) as PNG.
[[nodiscard]] bool savePlotsPng(QWidget& shown, const std::vector<QCustomPlot*>& plots, const QString& path, QString& error);
/// An A4 landscape PDF, one vector page per plot, titled `title`.
[[nodiscard]] bool savePlotsPdf(const std::vector<QCustomPlot*>& plots, const QString& path, const QString& title,
                                QString& error);

} // namespace accelnav::ui
