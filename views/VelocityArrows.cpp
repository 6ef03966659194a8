#include "views/VelocityArrows.h"

#include "views/GlyphPicking.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

// In the particle's radius: a shaft thin enough to leave the sphere visible around it, a
// head wide enough to read as a direction.
constexpr double kShaftRadius = 0.25;
constexpr double kHeadRadius = 0.55;
constexpr double kLongestHead = 1.5;
// A short arrow's head takes this fraction of it, so that some shaft still shows.
constexpr double kHeadFraction = 0.35;
// The root-mean-square speed's arrow length, in largest drawn radii.
constexpr double kRmsLength = 3.0;

} // namespace

VelocityArrows velocityArrows(std::span<const glm::vec4> spheres,
                              std::span<const glm::dvec3> velocities,
                              std::span<const std::uint32_t> colours) {
    VelocityArrows out;
    const std::size_t n = std::min({spheres.size(), velocities.size(), colours.size()});
    double largestRadius = 0.0, sumOfSquares = 0.0;
    for (std::size_t i = 0; i < spheres.size(); ++i)
        if (isDrawnSphere(spheres[i]))
            largestRadius = std::max(largestRadius, double(spheres[i].w));
    for (std::size_t i = 0; i < n; ++i) {
        const double speed = glm::length(velocities[i]);
        if (isDrawnSphere(spheres[i]) && speed > 0.0 && std::isfinite(speed)) {
            out.particles.push_back(i);
            sumOfSquares += speed * speed;
        }
    }
    if (out.particles.empty())
        return out;
    out.scale = kRmsLength * largestRadius / std::sqrt(sumOfSquares / double(out.particles.size()));
    out.arrows.reserve(out.particles.size());
    for (const std::size_t i : out.particles) {
        const glm::vec4& sphere = spheres[i];
        const double radius = sphere.w;
        const glm::dvec3 extent = out.scale * velocities[i];
        render::Arrow arrow;
        arrow.base = glm::vec3(sphere);
        arrow.tip = glm::vec3(glm::dvec3(arrow.base) + extent);
        arrow.shaftRadius = float(kShaftRadius * radius);
        arrow.headRadius = float(kHeadRadius * radius);
        arrow.headLength =
            float(std::min(kHeadFraction * glm::length(extent), kLongestHead * radius));
        arrow.rgba = colours[i];
        out.arrows.push_back(arrow);
    }
    return out;
}

} // namespace coalesce::views
