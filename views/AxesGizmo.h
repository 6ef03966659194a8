#pragma once
// The axes gizmo in the particle view's bottom-right corner: the world x, y and z axes as
// the camera sees them (red, green, blue, labelled), farther axes drawn first so nearer
// ones lie on top. Pure painting from a Camera's orientation; works on any QPainter.

#include <QRect>

class QPainter;

namespace coalesce::views {

class Camera;

class AxesGizmo {
public:
    static constexpr int kSize = 64; // side of the square it occupies, logical pixels

    // Where the gizmo lies in `area`: its bottom-right corner, with a margin.
    static QRect boundsIn(const QRect& area);
    static void paint(QPainter& painter, const QRect& area, const Camera& camera);
};

} // namespace coalesce::views
