#pragma once
// What the evolution diagram draws around its items (ARCHITECTURE.md §7), on screen and in
// exports: the background with a light grid at the time ticks, the time axis (frames, and the
// timesteps under them when the run has them), the legend in a strip of its own under the axis
// (the √size thickness mapping at the current zoom, and what ends, dots, ticks and colours
// mean: it never hides a line) and the time cursor. Const after construction; GUI or worker
// thread (it paints on whatever device the painter has).

#include "views/DiagramTransform.h"

#include <QRectF>
#include <cstdint>
#include <vector>

class QPainter;

namespace coalesce::views {

class DiagramDecorations {
public:
    // Height of the axis under the plot, with and without a row of timesteps, and of the
    // legend's strip under the axis.
    static constexpr double kAxisHeight = 30.0;
    static constexpr double kAxisHeightWithSteps = 44.0;
    static constexpr double kLegendHeight = 24.0;

    // Where plot, axis and legend go in a figure of `size` (the widget, an exported page).
    struct Layout {
        QRectF plot;
        QRectF axis;
        QRectF legend; // empty without a legend
    };
    static Layout layout(QSizeF size, const std::vector<std::int64_t>& timesteps, bool legend);

    // `timesteps` per frame, may be empty; must outlive the object.
    DiagramDecorations(const DiagramTransform& transform,
                       const std::vector<std::int64_t>& timesteps, std::size_t frameCount);

    static double axisHeight(const std::vector<std::int64_t>& timesteps) {
        return timesteps.empty() ? kAxisHeight : kAxisHeightWithSteps;
    }
    // Frames between two labelled ticks at the transform's zoom: 1, 2, 5, 10, 20, ...
    double tickStep() const;

    // Background and vertical grid lines over `region` of the plot.
    void paintBackground(QPainter& painter, const QRectF& region) const;
    // The axis in `axis` (the strip under the plot).
    void paintTimeAxis(QPainter& painter, const QRectF& axis) const;
    // The legend in one row of `strip`, as many entries as fit; `largestSize` is the biggest
    // shown cluster (the thickness samples go up to it).
    void paintLegend(QPainter& painter, const QRectF& strip, std::uint32_t largestSize) const;
    // The current frame's vertical line over the plot (down to the top of `axis`) and, with
    // `tab`, its mark on the axis.
    void paintTimeCursor(QPainter& painter, const QRectF& axis, std::size_t frame,
                         bool tab = true) const;

private:
    const DiagramTransform& transform_;
    const std::vector<std::int64_t>& timesteps_;
    std::size_t frameCount_;
};

} // namespace coalesce::views
