#include "ui/widgets/plot_export.h"

#include <qcustomplot.h>

#include <QCoreApplication>
#include <QPdfWriter>
#include <QPixmap>

namespace accelnav::ui {

namespace {

// The messages keep the context the review's figures gave them, so their translations stay.
QString text(const char* source)
{
    return QCoreApplication::translate("accelnav::ui::ReviewFigures", source);
}

} // namespace

bool savePlotsPng(QWidget& shown, const std::vector<QCustomPlot*>& plots, const QString& path, QString& error)
{
    for (QCustomPlot* plot : plots)
        plot->replot(QCustomPlot::rpImmediateRefresh);
    const QPixmap picture = shown.grab();
    if (picture.isNull() || !picture.save(path, "PNG")) {
        error = text("%1: the picture could not be written").arg(path);
        return false;
    }
    return true;
}

bool savePlotsPdf(const std::vector<QCustomPlot*>& plots, const QString& path, const QString& title, QString& error)
{
    QPdfWriter writer(path);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageOrientation(QPageLayout::Landscape);
    writer.setResolution(96);
    writer.setTitle(title);
    writer.setCreator(QStringLiteral("accelnav"));
    QCPPainter painter;
    if (!painter.begin(&writer)) {
        error = text("%1: the PDF could not be written").arg(path);
        return false;
    }
    painter.setMode(QCPPainter::pmVectorized);
    painter.setMode(QCPPainter::pmNoCaching);
    const QRect page = writer.pageLayout().paintRectPixels(writer.resolution());
    for (std::size_t k = 0; k < plots.size(); ++k) {
        if (k > 0 && !writer.newPage()) {
            error = text("%1: the PDF could not be written").arg(path);
            return false;
        }
        plots[k]->toPainter(&painter, page.width(), page.height());
    }
    painter.end();
    return true;
}

} // namespace accelnav::ui
