#pragma once
// Deferred shading of the spheres with image-space normals (ARCHITECTURE.md §4, thesis 2.4.1): the
// spheres go into a G-buffer (colour and gloss, glyph normal and its confidence, depth), then
// one full-screen pass estimates each pixel's normal from the depths around it, blends it
// with the glyph normal by that confidence, shades with lighting.glsl (ambient occlusion and
// depth cueing as the forward path) and writes colour and depth into the framebuffer that
// was bound. Sub-pixel spheres, whose own normals are noise, then show the shape of the
// surface they form; spheres 8 pixels or more across keep their exact normals. Needs the
// current 4.5 core context in every call, including the destructor; GUI thread.

#include "views/render/FullScreenTriangle.h"

#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

class SphereRenderer;

class DeferredShading {
public:
    // Throws model::Error when the shaders do not build.
    explicit DeferredShading(QOpenGLFunctions_4_5_Core& gl);
    ~DeferredShading();
    DeferredShading(const DeferredShading&) = delete;
    DeferredShading& operator=(const DeferredShading&) = delete;

    // Draws `spheres` as SphereRenderer::draw would, into the bound draw framebuffer, whose
    // viewport is the camera's rendered rectangle, with the spheres' own ambient occlusion
    // and depth cueing. Depth test LESS and depth writes: what was drawn before (nothing, as
    // a rule) stays where it is nearer. Leaves that framebuffer and viewport bound.
    void draw(SphereRenderer& spheres, const Camera& camera, const glm::dvec3& offset);

private:
    // Grows the G-buffer to hold width × height pixels (it is never shrunk: reduced
    // resolution and tiles draw into its lower-left corner).
    void reserve(int width, int height);
    void release();

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    GLuint framebuffer_ = 0;
    GLuint colour_ = 0; // RGBA8: rgb colour, a gloss
    GLuint normal_ = 0; // RGBA16F: xyz glyph normal (eye space), w its confidence
    GLuint depth_ = 0;  // DEPTH32F, window depth
    FullScreenTriangle triangle_;
    int width_ = 0;
    int height_ = 0;
    struct Uniforms {
        GLint inverseProjection, gBufferShift, drawnSize, orthographic, ambientOcclusion;
    } uniforms_{};
};

// `spheres` drawn through `deferred`, or shaded forward by themselves where it is nullptr.
void drawShadedSpheres(SphereRenderer& spheres, DeferredShading* deferred, const Camera& camera,
                       const glm::dvec3& offset);

} // namespace coalesce::views::render
