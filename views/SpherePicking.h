#pragma once
// Exact picking of the ray-cast spheres on the CPU (no GL): the sphere a window pixel
// shows, and the spheres whose centres project into a window rectangle. Spheres are given
// as ParticleView uploads them (centre relative to `offset`, w = radius; radius 0 for
// particles not drawn), so what is picked is what is drawn. Pure functions, O(N).

#include "views/Camera.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

namespace coalesce::views {

// The sphere whose surface the view ray through window pixel (xPixel, yPixel) enters first
// between the near and the far plane, as the sphere shader shows it: a sphere entered in
// front of the near plane shows nothing there and is not hit. Radius 0 (hidden) or
// non-finite spheres never hit.
std::optional<std::size_t> firstSphereHit(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          double xPixel, double yPixel);

// Indices of the drawn spheres (radius > 0) whose centres project into the window rectangle
// [low, high] (pixels, as Camera::project) between the near and far planes, ascending.
std::vector<std::size_t> spheresCentredIn(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          const glm::dvec2& low, const glm::dvec2& high);

} // namespace coalesce::views
