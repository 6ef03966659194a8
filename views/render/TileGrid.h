#pragma once
// How an image too large for one render target is cut into tiles. Pure math.

#include "views/Camera.h"

#include <vector>

namespace coalesce::views::render {

// Row by row from the top left: tiles of `maxSide` × `maxSide` pixels, narrower ones at
// the right and bottom edges, covering width × height exactly once. An odd `maxSide` is
// rounded down to even, so every tile starts on an even pixel and the 2 × 2 pixel quads
// that shader derivatives use line up with those of the whole image. Throws
// std::invalid_argument for sizes below 1 (maxSide below 2).
std::vector<PixelRect> tileGrid(int width, int height, int maxSide);

// `tile` grown by `margin` pixels on every side, cut to the width × height image: what a tile
// is drawn with when a pass over the image (FXAA) reads that far around each pixel. An even
// margin keeps tiles starting on even pixels.
PixelRect grownWithin(const PixelRect& tile, int margin, int width, int height);

} // namespace coalesce::views::render
