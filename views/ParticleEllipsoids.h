#pragma once
// The particles a frame shapes as ellipsoids (model::ParticleShapes: LAMMPS's shapex/y/z and
// quatw/i/j/k), as the 3D view draws and picks them, in place of their spheres. Pure function
// of what the view uploads: no GL.

#include "model/data/ParticleFrame.h"
#include "views/render/EllipsoidRenderer.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views {

struct ParticleEllipsoids {
    std::vector<render::Ellipsoid> ellipsoids;
    std::vector<std::size_t> particles; // per ellipsoid: the particle it draws; ascending

    // Gives every ellipsoid its particle's colour (packRgba8()); beyond `colours`, 0.
    void colour(std::span<const std::uint32_t> colours);
    // `spheres` (as takeParticleEllipsoids() left them) with each ellipsoid's particle given
    // its bounding sphere again, for what needs only a particle's centre and size: selection
    // by centre, velocity arrows.
    std::vector<glm::vec4> withBoundingSpheres(std::span<const glm::vec4> spheres) const;
};

// `spheres` as ParticleView uploads them (centre relative to the data offset, w = radius; 0:
// not drawn). Each drawn particle with three positive semi-axes becomes an ellipsoid at its
// sphere's centre, and its sphere's radius becomes 0, so that it is drawn and hit only once.
// Uncoloured: see colour().
ParticleEllipsoids takeParticleEllipsoids(const model::ParticleFrame& frame,
                                          std::span<glm::vec4> spheres);

} // namespace coalesce::views
