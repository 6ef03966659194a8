#include "views/ParticleEllipsoids.h"

#include "model/data/ParticleShapes.h"

#include <algorithm>

namespace coalesce::views {

void ParticleEllipsoids::colour(std::span<const std::uint32_t> colours) {
    for (std::size_t k = 0; k < ellipsoids.size(); ++k)
        ellipsoids[k].rgba = particles[k] < colours.size() ? colours[particles[k]] : 0u;
}

std::vector<glm::vec4>
ParticleEllipsoids::withBoundingSpheres(std::span<const glm::vec4> spheres) const {
    std::vector<glm::vec4> out(spheres.begin(), spheres.end());
    for (std::size_t k = 0; k < ellipsoids.size(); ++k)
        if (particles[k] < out.size()) {
            const glm::vec3& r = ellipsoids[k].radii;
            out[particles[k]].w = std::max({r.x, r.y, r.z});
        }
    return out;
}

ParticleEllipsoids takeParticleEllipsoids(const model::ParticleFrame& frame,
                                          std::span<glm::vec4> spheres) {
    ParticleEllipsoids out;
    const model::ParticleShapes shapes(frame);
    if (!shapes.hasEllipsoids())
        return out;
    const std::size_t n = std::min(spheres.size(), frame.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!(spheres[i].w > 0.0f) || !shapes.isEllipsoid(i))
            continue;
        out.ellipsoids.push_back(
            {glm::vec3(spheres[i]), shapes.orientation(i), shapes.semiAxes(i), 0u});
        out.particles.push_back(i);
        spheres[i].w = 0.0f;
    }
    return out;
}

} // namespace coalesce::views
