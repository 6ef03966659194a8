#pragma once
// Paints an EvolutionDiagramScene through a DiagramTransform (ARCHITECTURE.md §7), for the
// screen and for SVG, PDF and PNG exports alike: items thinner than the level of detail's
// threshold through the DiagramRasteriser, the others as antialiased paths (bands, then lines
// with round ends where they meet the vapour), selected items red on top, merge and split
// dots, vapour ticks and track labels once zoomed in far enough. Const after construction;
// one painter per thread (it only reads the scene, which is thread-safe).

#include "views/DiagramHighlight.h"
#include "views/DiagramTransform.h"
#include "views/EvolutionDiagramScene.h"

#include <QPainterPath>
#include <QRect>
#include <cstddef>

class QPainter;

namespace coalesce::views {

// Which items are paths and how much sub-pixel work is allowed. Chosen once per zoom
// (choose()) and kept for every part of the image painted at that zoom, so that strips painted
// while panning match what is beside them.
struct DiagramDetail {
    // Lines at least this thick on screen (pixels) are paths; thinner ones are rasterised.
    double linePathPixels = 1.0;
    // Bands as paths (vector exports) or rasterised (the screen: the rasteriser's box filter
    // looks the same and costs per pixel covered, not per path).
    bool bandPaths = false;
    // Of the rasterised items thinner than a pixel, one in `stride` is drawn (the same ones at
    // every pan) with `stride` times the ink: a zoomed-out diagram of 10^6 bands keeps its
    // look at a bounded cost.
    std::uint32_t lineStride = 1;
    std::uint32_t bandStride = 1;

    struct Limits {
        std::size_t linePaths;    // at most this many lines as paths (the thickest)
        std::size_t bandPaths;    // bands are paths when no more than this many are in view
        std::size_t rasterPixels; // sub-pixel work before thinning out; 0: no limit
    };
    static constexpr Limits kScreen{2500, 400, 400'000};
    static constexpr Limits kVectorFile{50'000, 50'000, 0};
    static constexpr Limits kImageFile{20'000, 0, 0};

    // Merge/split dots, vapour ticks and labels need this many pixels per frame (unit).
    static constexpr double kMarkFramePixels = 6.0;
    static constexpr double kTickFramePixels = 14.0;
    static constexpr double kLabelUnitPixels = 9.0;

    // For the items `visible` in the transform's plot (EvolutionDiagramScene::itemsIn).
    static DiagramDetail choose(const EvolutionDiagramScene& scene,
                                const DiagramTransform& transform,
                                const EvolutionDiagramScene::Visible& visible,
                                const Limits& limits);
    bool operator==(const DiagramDetail&) const = default;
};

// How many items a paint looked at (those in view).
struct DiagramItemCount {
    std::size_t lines = 0;
    std::size_t bands = 0;
};

class EvolutionDiagramPainter {
public:
    // The references must outlive the painter.
    EvolutionDiagramPainter(const EvolutionDiagramScene& scene, const DiagramTransform& transform,
                            const DiagramHighlight& highlight);

    // The items within `region` (device pixels), clipped to it and to the plot. `visible`:
    // the items in the region when the caller has them already (else they are looked up).
    DiagramItemCount paintItems(QPainter& painter, const QRect& region, const DiagramDetail& detail,
                                const EvolutionDiagramScene::Visible* visible = nullptr) const;
    // An outline around one item (the hovered one, or one brushed from another view).
    void paintHover(QPainter& painter, const EvolutionDiagramScene::Item& item) const;
    // Line `line` at another centre, as it is being dragged there.
    void paintDraggedLine(QPainter& painter, std::uint32_t line, double centre) const;

    // How thick a band looks: its thickness across the curve at the steepest point, pixels.
    // Under a pixel it is "thin" for the level of detail.
    static double bandPixels(const EvolutionDiagramScene::Band& band,
                             const DiagramTransform& transform);

    // Outlines in device pixels. A line's at `centre` (its own, or where it is dragged).
    QPainterPath linePath(const EvolutionDiagramScene::Line& line, double centre,
                          double minHalfPixels) const;
    QPainterPath bandPath(const EvolutionDiagramScene::Band& band, double minHalfPixels) const;

private:
    double linePixels(const EvolutionDiagramScene::Line& line) const;
    void paintMarks(QPainter& painter, const QRectF& view) const;
    void paintVapourTicks(QPainter& painter, const EvolutionDiagramScene::Line& line,
                          const QRectF& view) const;
    void paintLabel(QPainter& painter, const EvolutionDiagramScene::Line& line) const;

    const EvolutionDiagramScene& scene_;
    const DiagramTransform& transform_;
    const DiagramHighlight& highlight_;
};

} // namespace coalesce::views
