#include "views/render/DepthCueing.h"

#include <algorithm>

namespace coalesce::views::render {

void setDepthCueingUniforms(QOpenGLFunctions_4_5_Core& gl, GLuint program,
                            const DepthCueing& cueing) {
    // By name each time: a handful of lookups per draw, and no location table to keep in
    // step with every glyph program.
    gl.glProgramUniform1i(program, gl.glGetUniformLocation(program, "depthCueing"), cueing.enabled);
    if (!cueing.enabled)
        return;
    gl.glProgramUniform3f(program, gl.glGetUniformLocation(program, "cueColour"), cueing.colour.r,
                          cueing.colour.g, cueing.colour.b);
    gl.glProgramUniform2f(program, gl.glGetUniformLocation(program, "cueRange"), cueing.nearDepth,
                          std::max(cueing.farDepth, cueing.nearDepth));
    gl.glProgramUniform1f(program, gl.glGetUniformLocation(program, "cueStrength"),
                          std::clamp(cueing.strength, 0.0f, 1.0f));
}

} // namespace coalesce::views::render
