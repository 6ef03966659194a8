#pragma once
// Centripetal Catmull-Rom interpolation of a polyline (Barry-Goldman evaluation, knot
// spacing |P_{i+1} - P_i|^½): passes through every control point and, unlike the uniform
// parametrisation, forms no cusps or self-intersections within a segment (Yuksel et al.
// 2011). The end segments use mirrored phantom points, P_{-1} = 2 P_0 - P_1. Pure math.

#include <cstddef>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views::render {

struct CurveSample {
    glm::vec3 position;
    std::size_t segment; // from control point `segment` to `segment + 1`
    float fraction;      // 0 at the segment's start, 1 at its end
};

// `samplesPerSegment` ≥ 1 samples per segment, evenly spaced in the curve parameter, and the
// last control point: (n - 1) · samplesPerSegment + 1 samples for n ≥ 2 points; one sample
// for one point, none for none.
std::vector<CurveSample> sampleCentripetalCatmullRom(std::span<const glm::vec3> points,
                                                     int samplesPerSegment);

} // namespace coalesce::views::render
