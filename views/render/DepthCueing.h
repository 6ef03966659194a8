#pragma once
// Depth cueing (fog): glyphs fade towards the background colour with their distance, from
// the nearest to the farthest depth of the data, so depth reads in still images. One
// setting for every glyph renderer; the shaders get it from lighting.glsl's uniforms.

#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>

namespace coalesce::views::render {

struct DepthCueing {
    bool enabled = false;
    glm::vec3 colour{0.0f}; // what glyphs fade to: the background
    float nearDepth = 0.0f; // eye-space distances along the view axis
    float farDepth = 1.0f;
    float strength = 0.7f; // the share of `colour` at farDepth
};

// Sets lighting.glsl's depth-cueing uniforms of `program`.
void setDepthCueingUniforms(QOpenGLFunctions_4_5_Core& gl, GLuint program,
                            const DepthCueing& cueing);

} // namespace coalesce::views::render
