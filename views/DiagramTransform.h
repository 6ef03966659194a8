#pragma once
// Maps the evolution diagram's coordinates (x in frames, y in diagram units; ARCHITECTURE.md §7)
// to pixels of a plot rectangle and back: the part of the diagram shown (a DiagramViewport)
// stretched over the plot, each axis scaled on its own (time and tracks zoom separately).
// Plain value; the viewport's extent is kept above a minimum so the scales stay finite.

#include "model/DiagramState.h"

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <algorithm>

namespace coalesce::views {

struct DiagramTransform {
    // The smallest extent a viewport keeps on each axis: a twentieth of a frame, a hundredth of
    // a one-particle line.
    static constexpr double kMinFrames = 0.05;
    static constexpr double kMinUnits = 0.01;

    model::DiagramViewport viewport;
    QRectF plot; // pixels

    double frames() const { return std::max(viewport.lastFrame - viewport.firstFrame, kMinFrames); }
    double units() const { return std::max(viewport.bottom - viewport.top, kMinUnits); }
    // Pixels per frame and per diagram unit.
    double scaleX() const { return plot.width() / frames(); }
    double scaleY() const { return plot.height() / units(); }

    double pixelX(double x) const { return plot.left() + (x - viewport.firstFrame) * scaleX(); }
    double pixelY(double y) const { return plot.top() + (y - viewport.top) * scaleY(); }
    QPointF toPixel(QPointF p) const { return {pixelX(p.x()), pixelY(p.y())}; }
    QRectF toPixel(const QRectF& r) const {
        return QRectF(toPixel(r.topLeft()), toPixel(r.bottomRight()));
    }
    double diagramX(double px) const { return viewport.firstFrame + (px - plot.left()) / scaleX(); }
    double diagramY(double py) const { return viewport.top + (py - plot.top()) / scaleY(); }
    QPointF toDiagram(QPointF p) const { return {diagramX(p.x()), diagramY(p.y())}; }
    QRectF toDiagram(const QRectF& r) const {
        return QRectF(toDiagram(r.topLeft()), toDiagram(r.bottomRight())).normalized();
    }
    // A size in pixels (a pick radius) as diagram extents.
    QSizeF toDiagram(QSizeF pixels) const {
        return {pixels.width() / scaleX(), pixels.height() / scaleY()};
    }

    // The viewport showing all of `bounds` with a little room around it.
    static model::DiagramViewport fitting(const QRectF& bounds) {
        if (bounds.isEmpty())
            return {-0.5, 0.5, 0.0, 1.0};
        const double marginY = 0.02 * bounds.height() + 0.5;
        return {bounds.left(), bounds.right(), bounds.top() - marginY, bounds.bottom() + marginY};
    }
};

} // namespace coalesce::views
