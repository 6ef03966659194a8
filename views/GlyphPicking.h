#pragma once
// Exact picking of the ray-cast glyphs on the CPU (no GL): the sphere, ellipsoid or arrow a
// window pixel shows, and the spheres whose centres project into a window rectangle. Glyphs are
// given as ParticleView uploads them (centres relative to `offset`; spheres with w = radius,
// radius 0 for particles not drawn), so what is picked is what is drawn. Pure functions, O(N).

#include "views/Camera.h"
#include "views/render/ArrowRenderer.h"
#include "views/render/EllipsoidRenderer.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <vector>

namespace coalesce::views {

struct RayHit {
    std::size_t index; // of the glyph in the list searched
    // Along the unit view ray from Camera::rayThrough's origin to where it enters the glyph:
    // hits of different glyph kinds compare by it.
    double distance;
};

// Whether a sphere (centre and w = radius) is drawn and can be hit: a positive radius and
// finite numbers.
bool isDrawnSphere(const glm::vec4& sphere);

// The sphere whose surface the view ray through window pixel (xPixel, yPixel) enters first
// between the near and the far plane, as the sphere shader shows it: a sphere entered in
// front of the near plane shows nothing there and is not hit. Radius 0 (hidden) or
// non-finite spheres never hit.
std::optional<RayHit> firstSphereHit(std::span<const glm::vec4> spheres, const glm::dvec3& offset,
                                     const Camera& camera, double xPixel, double yPixel);

// The same for ellipsoids, as ellipsoid.frag casts them: an ellipsoid with a semi-axis ≤ 0 or
// a non-finite number is never hit, nor one the eye is inside.
std::optional<RayHit> firstEllipsoidHit(std::span<const render::Ellipsoid> ellipsoids,
                                        const glm::dvec3& offset, const Camera& camera,
                                        double xPixel, double yPixel);

// The same for arrows, as arrow.frag casts them (shaft, cone head, base disc and the ring
// between shaft and head; a capped cylinder without a head): an arrow of length 0, without
// a positive radius or with a non-finite number is never hit.
std::optional<RayHit> firstArrowHit(std::span<const render::Arrow> arrows, const glm::dvec3& offset,
                                    const Camera& camera, double xPixel, double yPixel);

// Indices of the drawn spheres (radius > 0) whose centres project into the window rectangle
// [low, high] (pixels, as Camera::project) between the near and far planes, ascending.
std::vector<std::size_t> spheresCentredIn(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          const glm::dvec2& low, const glm::dvec2& high);

} // namespace coalesce::views
