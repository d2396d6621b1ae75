#include "ui/app_icon.h"

#include <QPainter>
#include <QPainterPath>

namespace accelnav::ui {

QImage appIconImage(int sizePx)
{
    QImage image(sizePx, sizePx, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.scale(sizePx / 64.0, sizePx / 64.0);

    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x1f, 0x3b, 0x57));
    p.drawRoundedRect(QRectF(2, 2, 60, 60), 12, 12);

    p.setPen(QPen(QColor(255, 255, 255, 50), 1.0));
    for (int k = 12; k < 60; k += 10) {
        p.drawLine(QPointF(k, 6), QPointF(k, 58));
        p.drawLine(QPointF(6, k), QPointF(58, k));
    }

    QPainterPath path;
    path.moveTo(14, 48);
    path.cubicTo(22, 46, 30, 30, 44, 20);
    p.setPen(QPen(QColor(0x7f, 0xd3, 0xff), 3.5, Qt::SolidLine, Qt::RoundCap));
    p.setBrush(Qt::NoBrush);
    p.drawPath(path);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0x4c, 0xd1, 0x6b));
    p.drawEllipse(QPointF(14, 48), 4.5, 4.5);
    p.setBrush(QColor(0xff, 0x5a, 0x4f));
    p.drawEllipse(QPointF(44, 20), 4.5, 4.5);
    p.setPen(QPen(QColor(255, 255, 255, 180), 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(QPointF(44, 20), 9, 9);
    return image;
}

QIcon appIcon()
{
    QIcon icon;
    for (int size : {16, 24, 32, 48, 64, 128, 256})
        icon.addPixmap(QPixmap::fromImage(appIconImage(size)));
    return icon;
}

} // namespace accelnav::ui
