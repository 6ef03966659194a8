#pragma once
// Where an axis-aligned box lands on screen, for the cell tests of occlusion culling
// (SphereRenderer, CellBoxTest). Pure CPU code, no GL.

#include <glm/glm.hpp>
#include <optional>

namespace coalesce::views::render {

// Corner i of the box [low, high]: bit 0 picks x, bit 1 y, bit 2 z (0 low, 1 high).
glm::dvec3 boxCorner(const glm::vec3& low, const glm::vec3& high, int i);

struct BoxFootprint {
    glm::dvec2 low, high; // window rectangle of the projected corners, pixels (GL convention)
    double nearestDepth;  // the nearest window depth among the corners
};

// The footprint in a viewport of `viewport` pixels; nullopt when a corner lies on or behind
// the eye plane, where the projection is unbounded.
std::optional<BoxFootprint> boxFootprint(const glm::vec3& low, const glm::vec3& high,
                                         const glm::dmat4& modelViewProjection,
                                         const glm::dvec2& viewport);

} // namespace coalesce::views::render
