#pragma once
// One level of the max-depth pyramid (DepthPyramid) read back to the CPU, to test whole
// culling cells without a GL query each. Pure CPU code, no GL.

#include <glm/glm.hpp>
#include <vector>

namespace coalesce::views::render {

struct DepthPyramidLevel {
    int level = 0; // texels are 2^level pixels wide
    int width = 0; // texels
    int height = 0;
    std::vector<float> farthest; // window depth in [0, 1], rows bottom-up as GL stores them

    // True when everything of a rectangle of window pixels (GL convention, origin at the
    // bottom left) lies behind `nearestDepth`: it is farther than the farthest occluder
    // depth over every texel the rectangle touches. An empty level hides nothing.
    bool hides(glm::dvec2 pixelLow, glm::dvec2 pixelHigh, double nearestDepth) const;
};

} // namespace coalesce::views::render
