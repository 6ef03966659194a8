#pragma once
// The evolution diagram's items drawn without QPainter paths (ARCHITECTURE.md §7): each line and
// band adds its area to float coverage planes (box-filtered, so sub-pixel items shade their
// pixels in proportion and nothing thinner than a pixel vanishes), which become one image:
// bands in their colours blended by density, lines over them. Cost grows with the pixels the
// items cover, not with path setup, so 10^6 bands fit in a frame. The planes are stored in
// square tiles — within a tile bands column by column (they run up and down a column), lines
// row by row — so that writes and the final pass stay in the cache, and only tiles written are
// cleared and resolved. One rasteriser at a time per thread (the planes and the image are the
// thread's, reused between images); pixel coordinates of the target.

#include "views/DiagramTransform.h"
#include "views/EvolutionDiagramScene.h"

#include <QImage>
#include <QRect>
#include <QRgb>
#include <vector>

namespace coalesce::views {

class DiagramRasteriser {
public:
    // Covers `region` of the target (pixels); the image it makes goes at region.topLeft().
    explicit DiagramRasteriser(const QRect& region);
    ~DiagramRasteriser();
    DiagramRasteriser(const DiagramRasteriser&) = delete;
    DiagramRasteriser& operator=(const DiagramRasteriser&) = delete;

    // A line, stepped per frame cell, with `weight` times its ink.
    void addLine(const EvolutionDiagramScene& scene, const EvolutionDiagramScene::Line& line,
                 const DiagramTransform& transform, double weight);
    // A band in `colour`; `opacity` scales its ink (and may exceed 1 for a stand-in of several).
    void addBand(const EvolutionDiagramScene::Band& band, const DiagramTransform& transform,
                 QRgb colour, double opacity);

    // What was added, premultiplied ARGB, region-sized; transparent where nothing was. Valid
    // until the thread's next rasteriser makes its image.
    const QImage& image();
    bool isEmpty() const { return empty_; }

private:
    // Channels of a band pixel: colour sums weighted by ink, and the ink.
    enum BandChannel { kRed, kGreen, kBlue, kInk, kBandChannels };

    // Planes and image of one thread, kept between rasterisers: allocating tens of megabytes
    // per frame costs page faults; clearing only the tiles the last image touched is cheaper
    // still. Tiles are kTile pixels square.
    static constexpr int kTile = 32;
    static constexpr int kTilePixels = kTile * kTile;
    struct Scratch {
        std::vector<float> bands;        // per tile column-major, kBandChannels per pixel
        std::vector<float> lines;        // per tile row-major ink
        std::vector<std::uint8_t> dirty; // per tile, row-major
        int width = 0;
        int height = 0;
        QImage output;
        bool inUse = false;
    };

    // Adds `ink` times the box coverage of [x0, x1] × [y0, y1] (pixels) to the line plane.
    void addLineBox(double x0, double x1, double y0, double y1, double ink);
    // The first pixel of tile (tx, ty) in the planes.
    std::size_t tileStart(int tx, int ty) const {
        return (std::size_t(ty) * tilesX_ + tx) * kTilePixels;
    }
    void touch(int tx, int ty) { scratch_.dirty[std::size_t(ty) * tilesX_ + tx] = 1; }
    // Zeroes what the thread's last image wrote, or everything for another size.
    void clear();

    QRect region_;
    int width_;
    int height_;
    int tilesX_;
    int tilesY_;
    Scratch& scratch_;
    bool empty_ = true;
};

} // namespace coalesce::views
