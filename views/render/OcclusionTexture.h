#pragma once
// The ambient occlusion volume on the GPU (a 3D texture of OcclusionVolume's densities) and
// what the shaders need to look it up: lighting.glsl's ambientOcclusion uniforms. One per
// view, shared by every glyph renderer so that spheres, ellipsoids and tubes darken alike.
// Needs the current 4.5 core context in every call, including the destructor.

#include "views/render/OcclusionVolume.h"

#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>

namespace coalesce::views::render {

class OcclusionTexture {
public:
    explicit OcclusionTexture(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {}
    ~OcclusionTexture();
    OcclusionTexture(const OcclusionTexture&) = delete;
    OcclusionTexture& operator=(const OcclusionTexture&) = delete;

    // The volume, in the coordinates the glyphs are given in; an empty one turns it off.
    void upload(const OcclusionVolume& volume);
    // Scales the darkening: 1 makes a cell filled to a fraction f shade with 1 − f of the
    // ambient light.
    void setStrength(float strength) { strength_ = strength; }
    bool active() const { return texture_ != 0; }

    // Sets `program`'s uniforms for glyphs drawn with `modelView` (data → eye space) and
    // binds the texture to the shaders' unit; off when inactive. unbind() after the draw.
    void apply(GLuint program, const glm::dmat4& modelView) const;
    void unbind() const;

private:
    QOpenGLFunctions_4_5_Core& gl_;
    GLuint texture_ = 0; // 3D, R32F
    glm::mat4 textureFromData_{1.0f};
    float step_ = 0.0f; // half a cell: how far out from a surface the lookup goes
    float strength_ = 1.0f;
};

} // namespace coalesce::views::render
