#pragma once
// Draws ellipsoids (cluster glyphs) ray cast with true depth, one instanced quad each over
// the projected quadric's bounding rectangle. Ellipsoids are few (one per cluster): the
// buffer is rewritten whole by setEllipsoids(). Needs the current 4.5 core context in every
// call, including the destructor; GUI thread.

#include "views/render/InstancedGlyphs.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <span>

namespace coalesce::views::render {

struct Ellipsoid {
    glm::vec3 centre;       // relative to the offset later passed to draw()
    glm::quat orientation;  // unit: rotates the body axes x, y, z into world space
    glm::vec3 radii;        // semi-axes along the body x, y, z axes; ≤ 0 draws nothing
    std::uint32_t rgba = 0; // packRgba8(): rgb colour, gloss in alpha
};

// The program, instance buffer and draw are InstancedGlyphs'; this class packs the records.
class EllipsoidRenderer : private InstancedGlyphs {
public:
    // Throws model::Error when the shaders do not build.
    explicit EllipsoidRenderer(QOpenGLFunctions_4_5_Core& gl,
                               SurfaceOutput output = SurfaceOutput::Shaded);

    void setEllipsoids(std::span<const Ellipsoid> ellipsoids);
    using InstancedGlyphs::count;
    using InstancedGlyphs::draw;
};

} // namespace coalesce::views::render
