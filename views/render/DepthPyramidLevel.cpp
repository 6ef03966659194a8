#include "views/render/DepthPyramidLevel.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views::render {
namespace {

// The texel of a pixel coordinate; the last texel also covers the pixels that the halved
// level sizes leave over, and coordinates off the level clamp to its border.
int texelOf(double pixel, int level, int size) {
    const double clamped = std::clamp(std::floor(pixel), 0.0, double(1 << 30));
    return std::min(int(clamped) >> level, size - 1);
}

} // namespace

bool DepthPyramidLevel::hides(glm::dvec2 pixelLow, glm::dvec2 pixelHigh,
                              double nearestDepth) const {
    if (width <= 0 || height <= 0 || !(pixelLow.x <= pixelHigh.x && pixelLow.y <= pixelHigh.y))
        return false;
    const int x0 = texelOf(pixelLow.x, level, width), x1 = texelOf(pixelHigh.x, level, width);
    const int y0 = texelOf(pixelLow.y, level, height), y1 = texelOf(pixelHigh.y, level, height);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (!(nearestDepth > farthest[std::size_t(y) * std::size_t(width) + std::size_t(x)]))
                return false;
    return true;
}

} // namespace coalesce::views::render
