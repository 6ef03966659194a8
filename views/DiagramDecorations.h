#pragma once
// What the evolution diagram draws around its items (ARCHITECTURE.md §7), on screen and in
// exports: the background with a light grid at the time ticks, the time axis (frames, and the
// timesteps under them when the run has them), the legend (the √size thickness mapping at the
// current zoom, and what ends, dots, ticks and colours mean) and the time cursor. Const after
// construction; GUI or worker thread (it paints on whatever device the painter has).

#include "views/DiagramTransform.h"

#include <QRectF>
#include <cstdint>
#include <vector>

class QPainter;

namespace coalesce::views {

class DiagramDecorations {
public:
    // Height of the axis under the plot, with and without a row of timesteps.
    static constexpr double kAxisHeight = 30.0;
    static constexpr double kAxisHeightWithSteps = 44.0;

    // `timesteps` per frame, may be empty; must outlive the object.
    DiagramDecorations(const DiagramTransform& transform,
                       const std::vector<std::int64_t>& timesteps, std::size_t frameCount);

    static double axisHeight(const std::vector<std::int64_t>& timesteps) {
        return timesteps.empty() ? kAxisHeight : kAxisHeightWithSteps;
    }
    // Where the plot and the axis go in a figure of `size` (the widget, an exported page).
    static QRectF plotRect(QSizeF size, const std::vector<std::int64_t>& timesteps);
    static QRectF axisRect(QSizeF size, const std::vector<std::int64_t>& timesteps);
    // Frames between two labelled ticks at the transform's zoom: 1, 2, 5, 10, 20, ...
    double tickStep() const;

    // Background and vertical grid lines over `region` of the plot.
    void paintBackground(QPainter& painter, const QRectF& region) const;
    // The axis in `axis` (the strip under the plot).
    void paintTimeAxis(QPainter& painter, const QRectF& axis) const;
    // The legend in the plot's top right corner; `largestSize` is the biggest shown cluster.
    void paintLegend(QPainter& painter, std::uint32_t largestSize) const;
    // The current frame's vertical line over the plot and its mark on the axis.
    void paintTimeCursor(QPainter& painter, const QRectF& axis, std::size_t frame) const;

private:
    const DiagramTransform& transform_;
    const std::vector<std::int64_t>& timesteps_;
    std::size_t frameCount_;
};

} // namespace coalesce::views
