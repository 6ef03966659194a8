#pragma once
// The velocity glyphs of the 3D view: one arrow per drawn particle along its velocity, from
// its centre, in its colour, all at one automatic scale. Pure function of what the view
// uploads: no GL.

#include "views/render/ArrowRenderer.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views {

struct VelocityArrows {
    std::vector<render::Arrow> arrows;
    std::vector<std::size_t> particles; // per arrow: the particle (sphere) it belongs to
    double scale = 0.0;                 // world length per speed unit; 0 without arrows
};

// `spheres` as ParticleView uploads them (centre relative to the data offset, w = radius; 0:
// not drawn), `velocities` and `colours` (packRgba8(), gloss in alpha) per particle; a particle
// beyond the end of any of them gets no arrow, nor one not drawn, with a non-finite centre or
// with a zero or non-finite velocity. The root-mean-square speed of the arrowed particles
// becomes 3 largest drawn radii: typical arrows reach well beyond their spheres whatever the
// units, and are proportional to the speed. Shaft and head are sized by the particle's radius.
VelocityArrows velocityArrows(std::span<const glm::vec4> spheres,
                              std::span<const glm::dvec3> velocities,
                              std::span<const std::uint32_t> colours);

} // namespace coalesce::views
