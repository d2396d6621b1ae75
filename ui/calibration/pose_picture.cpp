#include "ui/calibration/pose_picture.h"

#include "ui/calibration/calibration_wizard.h"

#include <QPainter>
#include <QPainterPath>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <numbers>

namespace accelnav::ui {

namespace {

constexpr double kPi = std::numbers::pi;

/// The rotation that points a body axis up (world +z).
dsp::Mat3 rotationFor(const QString& label)
{
    using Eigen::AngleAxisd;
    const dsp::Vec3 ex = dsp::Vec3::UnitX();
    const dsp::Vec3 ey = dsp::Vec3::UnitY();
    if (label == QLatin1String("x+"))
        return AngleAxisd(-kPi / 2.0, ey).toRotationMatrix();
    if (label == QLatin1String("x-"))
        return AngleAxisd(kPi / 2.0, ey).toRotationMatrix();
    if (label == QLatin1String("y+"))
        return AngleAxisd(kPi / 2.0, ex).toRotationMatrix();
    if (label == QLatin1String("y-"))
        return AngleAxisd(-kPi / 2.0, ex).toRotationMatrix();
    if (label == QLatin1String("z-"))
        return AngleAxisd(kPi, ex).toRotationMatrix();
    return dsp::Mat3::Identity();
}

/// A fixed three-quarter view: world x to the lower right, y to the upper right, z up.
struct Camera {
    double azimuthRad = -0.6;
    double elevationRad = 0.45;

    [[nodiscard]] QPointF project(const dsp::Vec3& p) const
    {
        const double sx = -std::sin(azimuthRad) * p.x() + std::cos(azimuthRad) * p.y();
        const double depth = std::cos(azimuthRad) * p.x() + std::sin(azimuthRad) * p.y();
        const double sy = -std::sin(elevationRad) * depth + std::cos(elevationRad) * p.z();
        return {sx, -sy};
    }
    [[nodiscard]] dsp::Vec3 towardsViewer() const
    {
        return {std::cos(elevationRad) * std::cos(azimuthRad), std::cos(elevationRad) * std::sin(azimuthRad),
                std::sin(elevationRad)};
    }
};


/// Where the drawing sits in the tile: body coordinates to screen points.
struct Projection {
    QPointF centre;
    double scale = 1.0;
    dsp::Mat3 bodyToWorld = dsp::Mat3::Identity();
    Camera camera;

    [[nodiscard]] QPointF toScreen(const dsp::Vec3& body) const
    {
        const dsp::Vec3 world = bodyToWorld * body;
        return centre + camera.project(world) * scale;
    }
};

/// The frame and background colours of a tile in a state.
std::pair<QColor, QColor> tileColours(PosePicture::State state)
{
    using State = PosePicture::State;
    switch (state) {
    case State::Waiting: break;
    case State::Current: return {QColor(0x1f, 0x77, 0xb4), QColor(0xee, 0xf5, 0xfc)};
    case State::Holding: return {QColor(0x1f, 0x77, 0xb4), QColor(0xe3, 0xef, 0xfb)};
    case State::Captured: return {QColor(0x2c, 0xa0, 0x2c), QColor(0xea, 0xf7, 0xea)};
    case State::Refused: return {QColor(0xd6, 0x27, 0x28), QColor(0xfd, 0xec, 0xec)};
    }
    return {QColor(200, 200, 200), QColor(250, 250, 250)};
}

struct Face {
    dsp::Vec3 normal;
    std::array<dsp::Vec3, 4> corners;
};

/// The sensor board: a box 2.4 × 1.4 × 0.5 along its x, y, z axes.
std::array<Face, 6> boardFaces()
{
    const dsp::Vec3 half(1.2, 0.7, 0.25);
    const std::array<std::pair<double, double>, 4> uv{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};
    std::array<Face, 6> faces;
    for (int axis = 0; axis < 3; ++axis) {
        for (int side = 0; side < 2; ++side) {
            const double sign = side == 0 ? 1.0 : -1.0;
            const int u = (axis + 1) % 3;
            const int v = (axis + 2) % 3;
            Face f;
            f.normal = dsp::Vec3::Zero();
            f.normal[axis] = sign;
            for (std::size_t c = 0; c < 4; ++c) {
                dsp::Vec3 corner;
                corner[axis] = sign * half[axis];
                corner[u] = uv[c].first * half[u];
                corner[v] = uv[c].second * half[v];
                f.corners[c] = corner;
            }
            faces[static_cast<std::size_t>(axis * 2 + side)] = f;
        }
    }
    return faces;
}

void drawTable(QPainter& p, const Projection& view)
{
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(0, 0, 0, 25));
    p.drawEllipse(view.centre + QPointF(0, view.scale * 0.85), view.scale * 1.7, view.scale * 0.45);
}

void drawBoard(QPainter& p, const Projection& view)
{
    const dsp::Vec3 viewer = view.camera.towardsViewer();
    const dsp::Vec3 light = dsp::Vec3(0.3, -0.4, 1.0).normalized();
    for (const Face& f : boardFaces()) {
        const dsp::Vec3 n = view.bodyToWorld * f.normal;
        if (n.dot(viewer) <= 0.0)
            continue;
        QPolygonF poly;
        for (const dsp::Vec3& c : f.corners)
            poly << view.toScreen(c);
        const double shade = 0.55 + 0.45 * std::max(0.0, n.dot(light));
        // The face whose normal is +z carries the sensor chip: darker, like a PCB top.
        QColor colour = f.normal.z() > 0.5 ? QColor(0x2e, 0x7d, 0x4f) : QColor(0x9f, 0xb8, 0xa8);
        colour = QColor(static_cast<int>(colour.red() * shade), static_cast<int>(colour.green() * shade),
                        static_cast<int>(colour.blue() * shade));
        p.setPen(QPen(QColor(40, 60, 50), 1.0));
        p.setBrush(colour);
        p.drawPolygon(poly);
    }
}

/// One body axis from the centre with its arrow head and name; the one pointing up bold.
void drawAxis(QPainter& p, const Projection& view, int axis, const QFont& font)
{
    const std::array<QColor, 3> colours{QColor(0xd6, 0x27, 0x28), QColor(0x2c, 0xa0, 0x2c), QColor(0x1f, 0x77, 0xb4)};
    const std::array<QString, 3> names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    const QColor colour = colours[static_cast<std::size_t>(axis)];
    dsp::Vec3 tip = dsp::Vec3::Zero();
    tip[axis] = axis == 2 ? 1.35 : (axis == 0 ? 1.9 : 1.5);
    const bool up = (view.bodyToWorld * tip).z() > 0.5;
    const QPointF a = view.toScreen(dsp::Vec3::Zero());
    const QPointF b = view.toScreen(tip);
    p.setPen(QPen(colour, up ? 3.5 : 2.0, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(a, b);
    const QPointF d = b - a;
    const double len = std::hypot(d.x(), d.y());
    if (len > 1.0) {
        const QPointF unit = d / len;
        const QPointF normal(-unit.y(), unit.x());
        const double head = up ? 9.0 : 7.0;
        QPolygonF arrow;
        arrow << b << b - unit * head + normal * head * 0.45 << b - unit * head - normal * head * 0.45;
        p.setBrush(colour);
        p.setPen(Qt::NoPen);
        p.drawPolygon(arrow);
    }
    QFont f = font;
    f.setBold(up);
    p.setFont(f);
    p.setPen(colour.darker(120));
    const QPointF labelAt = b + (len > 1.0 ? (d / len) * 9.0 : QPointF());
    p.drawText(QRectF(labelAt.x() - 10, labelAt.y() - 9, 20, 18), Qt::AlignCenter, names[static_cast<std::size_t>(axis)]);
}

/// Gravity, pointing down at the side of the drawing.
void drawGravity(QPainter& p, const QRectF& drawing, double scale, const QFont& font)
{
    const QPointF g0(drawing.left() + 10, drawing.top() + 8);
    p.setPen(QPen(QColor(90, 90, 90), 1.5));
    p.drawLine(g0, g0 + QPointF(0, scale * 1.2));
    p.setBrush(QColor(90, 90, 90));
    p.setPen(Qt::NoPen);
    QPolygonF gArrow;
    gArrow << g0 + QPointF(0, scale * 1.2 + 6) << g0 + QPointF(-4, scale * 1.2) << g0 + QPointF(4, scale * 1.2);
    p.drawPolygon(gArrow);
    p.setPen(QColor(90, 90, 90));
    p.setFont(font);
    p.drawText(QRectF(g0.x() + 4, g0.y() + scale * 0.4, 20, 16), Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("g"));
}

/// The hold progress ring at the top right, closed with a tick once captured.
void drawHoldRing(QPainter& p, const QRectF& area, bool captured, double progress)
{
    const QRectF ring(area.right() - 30, area.top() + 6, 22, 22);
    p.setPen(QPen(QColor(0, 0, 0, 40), 3.0));
    p.setBrush(Qt::NoBrush);
    p.drawEllipse(ring);
    p.setPen(QPen(captured ? QColor(0x2c, 0xa0, 0x2c) : QColor(0x1f, 0x77, 0xb4), 3.0, Qt::SolidLine, Qt::RoundCap));
    p.drawArc(ring, 90 * 16, -static_cast<int>((captured ? 1.0 : progress) * 360.0 * 16.0));
    if (captured) {
        QPainterPath tick;
        tick.moveTo(ring.left() + 5, ring.center().y());
        tick.lineTo(ring.center().x() - 1, ring.bottom() - 6);
        tick.lineTo(ring.right() - 4, ring.top() + 6);
        p.drawPath(tick);
    }
}

} // namespace

PosePicture::PosePicture(const QString& axisLabel, QWidget* parent)
    : QWidget(parent)
    , m_label(axisLabel)
    , m_bodyToWorld(rotationFor(axisLabel))
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PosePicture::setState(State state)
{
    if (state != m_state) {
        m_state = state;
        update();
    }
}

void PosePicture::setHoldProgress(double progress)
{
    progress = std::clamp(progress, 0.0, 1.0);
    if (std::abs(progress - m_holdProgress) > 0.01) {
        m_holdProgress = progress;
        update();
    }
}

void PosePicture::setDetail(const QString& detail)
{
    if (detail != m_detail) {
        m_detail = detail;
        update();
    }
}

void PosePicture::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF area = rect().adjusted(2, 2, -2, -2);
    const auto [frame, background] = tileColours(m_state);
    p.setPen(QPen(frame, m_state == State::Waiting ? 1.0 : 2.5));
    p.setBrush(background);
    p.drawRoundedRect(area, 8, 8);

    const double captionH = 2.2 * QFontMetrics(font()).height();
    const QRectF drawing = area.adjusted(6, 4, -6, -captionH);
    Projection view;
    view.scale = std::min(drawing.width(), drawing.height()) / 4.2;
    view.centre = drawing.center() + QPointF(0, view.scale * 0.25);
    view.bodyToWorld = m_bodyToWorld;
    drawTable(p, view);
    drawBoard(p, view);
    for (int axis = 0; axis < 3; ++axis)
        drawAxis(p, view, axis, font());
    drawGravity(p, drawing, view.scale, font());
    if (m_state == State::Holding || m_state == State::Captured)
        drawHoldRing(p, area, m_state == State::Captured, m_holdProgress);
    drawCaption(p, QRectF(area.left() + 4, area.bottom() - captionH, area.width() - 8, captionH));
}

void PosePicture::drawCaption(QPainter& p, const QRectF& caption) const
{
    // The pose on the first line, its detail on the second.
    const QRectF line(caption.topLeft(), QSizeF(caption.width(), caption.height() / 2.0));
    QFont bold = font();
    bold.setBold(true);
    p.setFont(bold);
    p.setPen(QColor(30, 30, 30));
    p.drawText(line, Qt::AlignCenter, tr("%1 up").arg(displayPoseLabel(m_label.toStdString())));
    p.setFont(font());
    p.setPen(m_state == State::Refused ? QColor(0xb0, 0x1e, 0x1e) : QColor(70, 70, 70));
    p.drawText(line.translated(0, line.height()), Qt::AlignCenter | Qt::TextSingleLine,
               QFontMetrics(font()).elidedText(m_detail, Qt::ElideRight, static_cast<int>(line.width())));
}

} // namespace accelnav::ui
