#include "views/render/TileGrid.h"

#include <algorithm>
#include <stdexcept>

namespace coalesce::views::render {

std::vector<PixelRect> tileGrid(int width, int height, int maxSide) {
    if (width < 1 || height < 1 || maxSide < 2)
        throw std::invalid_argument("tileGrid: sizes must be at least 1, the tile side 2");
    const int side = maxSide & ~1;
    std::vector<PixelRect> tiles;
    for (int y = 0; y < height; y += side)
        for (int x = 0; x < width; x += side)
            tiles.push_back({x, y, std::min(side, width - x), std::min(side, height - y)});
    return tiles;
}

PixelRect grownWithin(const PixelRect& tile, int margin, int width, int height) {
    const int x = std::max(tile.x - margin, 0), y = std::max(tile.y - margin, 0);
    return {x, y, std::min(tile.x + tile.width + margin, width) - x,
            std::min(tile.y + tile.height + margin, height) - y};
}

} // namespace coalesce::views::render
