#include "views/AxesGizmo.h"

#include "views/Camera.h"

#include <QPainter>
#include <algorithm>
#include <array>

namespace coalesce::views {
namespace {

constexpr int kMargin = 8;

} // namespace

QRect AxesGizmo::boundsIn(const QRect& area) {
    return {area.right() - kMargin - kSize, area.bottom() - kMargin - kSize, kSize, kSize};
}

void AxesGizmo::paint(QPainter& painter, const QRect& area, const Camera& camera) {
    struct Axis {
        glm::dvec3 direction;
        QColor colour;
        const char* label;
    };
    std::array<Axis, 3> axes{{{{1, 0, 0}, QColor(230, 70, 60), "x"},
                              {{0, 1, 0}, QColor(90, 200, 80), "y"},
                              {{0, 0, 1}, QColor(80, 140, 240), "z"}}};
    // Painter's order: the axis pointing farthest into the screen first.
    const glm::dvec3 forward = camera.forward(), right = camera.right(), up = camera.up();
    std::sort(axes.begin(), axes.end(), [&](const Axis& a, const Axis& b) {
        return glm::dot(a.direction, forward) > glm::dot(b.direction, forward);
    });
    const QRect box = boundsIn(area);
    const QPointF centre = QRectF(box).center();
    const double length = 0.36 * kSize;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    for (const Axis& axis : axes) {
        const QPointF tip = centre + length * QPointF(glm::dot(axis.direction, right),
                                                      -glm::dot(axis.direction, up));
        painter.setPen(QPen(axis.colour, 2.5, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(centre, tip);
        // The label beyond the tip, so it never sits on the line.
        const QPointF labelAt = centre + 1.3 * (tip - centre);
        painter.drawText(QRectF(labelAt - QPointF(8, 8), QSizeF(16, 16)), Qt::AlignCenter,
                         QString::fromLatin1(axis.label));
    }
    painter.restore();
}

} // namespace coalesce::views
