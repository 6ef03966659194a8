#include "views/SpherePicking.h"

#include <cmath>
#include <limits>

namespace coalesce::views {
namespace {

bool drawn(const glm::vec4& sphere) {
    return sphere.w > 0.0f && std::isfinite(sphere.w) && std::isfinite(sphere.x) &&
           std::isfinite(sphere.y) && std::isfinite(sphere.z);
}

} // namespace

std::optional<std::size_t> firstSphereHit(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          double xPixel, double yPixel) {
    const Camera::Ray ray = camera.rayThrough(xPixel, yPixel);
    // In the spheres' coordinates, where their float centres are exact.
    const glm::dvec3 origin = ray.origin - offset;
    const glm::dvec3 eye = camera.eye() - offset, forward = camera.forward();
    const double nearPlane = camera.nearPlane(), farPlane = camera.farPlane();
    std::optional<std::size_t> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const glm::vec4& s = spheres[i];
        if (!drawn(s))
            continue;
        // As the shader: the centre's perpendicular offset from the ray, not b² − c.
        const glm::dvec3 toCentre = glm::dvec3(s) - origin;
        const double along = glm::dot(toCentre, ray.direction);
        const glm::dvec3 perpendicular = toCentre - along * ray.direction;
        const double radius = s.w;
        const double h = radius * radius - glm::dot(perpendicular, perpendicular);
        if (h < 0.0)
            continue;
        const double entry = along - std::sqrt(h);
        if (entry >= bestDistance)
            continue;
        const double depth = glm::dot(origin + entry * ray.direction - eye, forward);
        if (depth < nearPlane || depth > farPlane)
            continue;
        best = i;
        bestDistance = entry;
    }
    return best;
}

std::vector<std::size_t> spheresCentredIn(std::span<const glm::vec4> spheres,
                                          const glm::dvec3& offset, const Camera& camera,
                                          const glm::dvec2& low, const glm::dvec2& high) {
    std::vector<std::size_t> inside;
    const glm::dvec3 eye = camera.eye(), forward = camera.forward();
    const double nearPlane = camera.nearPlane(), farPlane = camera.farPlane();
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        const glm::vec4& s = spheres[i];
        if (!drawn(s))
            continue;
        const glm::dvec3 centre = glm::dvec3(s) + offset;
        // Between the planes; behind the eye project() would mirror a centre into the view.
        const double depth = glm::dot(centre - eye, forward);
        if (depth < nearPlane || depth > farPlane)
            continue;
        const glm::dvec3 window = camera.project(centre);
        if (window.x >= low.x && window.x <= high.x && window.y >= low.y && window.y <= high.y)
            inside.push_back(i);
    }
    return inside;
}

} // namespace coalesce::views
