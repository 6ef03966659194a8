#pragma once
// Draws arrows and cylinders (flow-group and velocity glyphs) ray cast with true depth: a
// cylinder shaft from the base and a cone head ending at the tip, both closed; head length 0
// gives a capped cylinder. One instanced quad each over the screen rectangle of the glyph's
// oriented box. Needs the current 4.5 core context in every call, including the destructor;
// GUI thread.

#include "views/render/InstancedGlyphs.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <type_traits>

namespace coalesce::views::render {

// Uploaded as it lies: the field order is the shader's attribute layout.
struct Arrow {
    glm::vec3 base; // relative to the offset later passed to draw()
    glm::vec3 tip;
    float shaftRadius = 0.0f;
    float headRadius = 0.0f;
    float headLength = 0.0f; // along the axis from the tip; clamped to the arrow's length
    std::uint32_t rgba = 0;  // packRgba8(): rgb colour, gloss in alpha
};
static_assert(std::is_standard_layout_v<Arrow>);

// The program, instance buffer and draw are InstancedGlyphs'; this class packs the records.
class ArrowRenderer : private InstancedGlyphs {
public:
    // Throws model::Error when the shaders do not build.
    explicit ArrowRenderer(QOpenGLFunctions_4_5_Core& gl,
                           SurfaceOutput output = SurfaceOutput::Shaded);

    void setArrows(std::span<const Arrow> arrows) { setInstances(arrows); }
    using InstancedGlyphs::count;
    using InstancedGlyphs::draw;
};

} // namespace coalesce::views::render
