#include "views/render/DeferredShading.h"

#include "views/Camera.h"
#include "views/render/DepthCueing.h"
#include "views/render/OcclusionTexture.h"
#include "views/render/ShaderProgram.h"
#include "views/render/SphereRenderer.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <utility>

namespace coalesce::views::render {
namespace {

// deferred.frag's bindings; unit 1 is lighting.glsl's occlusion volume.
constexpr GLuint kColourUnit = 2;
constexpr GLuint kNormalUnit = 3;
constexpr GLuint kDepthUnit = 4;
// Pixels of the G-buffer beyond the drawn rectangle on every side: deferred.frag's normals
// read the depths two pixels around.
constexpr int kBorder = 2;

} // namespace

DeferredShading::DeferredShading(QOpenGLFunctions_4_5_Core& gl) : gl_(gl), triangle_(gl) {
    program_ = buildShaderProgram(QStringLiteral(":/shaders/upscale.vert"),
                                  ShaderStage(QStringLiteral(":/shaders/deferred.frag"),
                                              {QStringLiteral(":/shaders/lighting.glsl")}));
    const GLuint id = program_->programId();
    uniforms_ = {gl_.glGetUniformLocation(id, "inverseProjection"),
                 gl_.glGetUniformLocation(id, "gBufferShift"),
                 gl_.glGetUniformLocation(id, "drawnSize"),
                 gl_.glGetUniformLocation(id, "orthographic"),
                 gl_.glGetUniformLocation(id, "ambientOcclusion")};
    gl_.glCreateFramebuffers(1, &framebuffer_);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    gl_.glNamedFramebufferDrawBuffers(framebuffer_, 2, buffers);
}

DeferredShading::~DeferredShading() {
    release();
    gl_.glDeleteFramebuffers(1, &framebuffer_);
}

void DeferredShading::release() {
    const GLuint textures[3] = {colour_, normal_, depth_};
    gl_.glDeleteTextures(3, textures);
    colour_ = normal_ = depth_ = 0;
    width_ = height_ = 0;
}

// The G-buffer is single-sampled even where the framebuffer is multisampled, and the
// lighting pass writes each pixel's colour and depth into all its samples. Image-space
// normals need the neighbouring pixels' depths, which a per-sample G-buffer would hold four
// times over and shade four times over (per-sample shading) for edges that, at the sub-pixel
// sizes this is for, are noise themselves; so the spheres' silhouettes lose their
// multisampled anti-aliasing with this option, while everything drawn after (box lines,
// ellipsoids, halos) keeps it against the spheres' depth.
void DeferredShading::reserve(int width, int height) {
    if (width <= width_ && height <= height_)
        return;
    const int w = std::max(width, width_), h = std::max(height, height_);
    release();
    width_ = w;
    height_ = h;
    const std::pair<GLuint*, GLenum> textures[3] = {
        {&colour_, GL_RGBA8}, {&normal_, GL_RGBA16F}, {&depth_, GL_DEPTH_COMPONENT32F}};
    for (const auto& [texture, format] : textures) {
        gl_.glCreateTextures(GL_TEXTURE_2D, 1, texture);
        gl_.glTextureStorage2D(*texture, 1, format, w, h);
        // Read with texelFetch only: no filtering, no mipmaps.
        gl_.glTextureParameteri(*texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.glTextureParameteri(*texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl_.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0);
    gl_.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT1, normal_, 0);
    gl_.glNamedFramebufferTexture(framebuffer_, GL_DEPTH_ATTACHMENT, depth_, 0);
}

void DeferredShading::draw(SphereRenderer& spheres, const Camera& camera,
                           const glm::dvec3& offset) {
    GLint target = 0;
    gl_.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    GLint viewport[4] = {};
    gl_.glGetIntegerv(GL_VIEWPORT, viewport);
    // The G-buffer holds a border of the pixels beyond, so that those at the edge have their
    // neighbours as all others do: the tiles of an image join without seams.
    const PixelRect shown = camera.renderedRect();
    const PixelRect drawn{shown.x - kBorder, shown.y - kBorder, shown.width + 2 * kBorder,
                          shown.height + 2 * kBorder};
    Camera bordered = camera;
    bordered.setTile(drawn);
    spheres.setGBufferOutput(true); // may build its shaders: before anything is bound
    reserve(drawn.width, drawn.height);

    // Only the depth needs clearing: the lighting pass reads the rest where a sphere was hit.
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    gl_.glViewport(0, 0, drawn.width, drawn.height);
    const GLfloat far = 1.0f;
    gl_.glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &far);
    spheres.draw(bordered, offset);
    spheres.setGBufferOutput(false);

    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
    gl_.glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    const GLuint id = program_->programId();
    const glm::mat4 inverseProjection(glm::inverse(bordered.projectionMatrix()));
    gl_.glProgramUniformMatrix4fv(id, uniforms_.inverseProjection, 1, GL_FALSE,
                                  glm::value_ptr(inverseProjection));
    gl_.glProgramUniform2i(id, uniforms_.gBufferShift, kBorder - viewport[0],
                           kBorder - viewport[1]);
    gl_.glProgramUniform2i(id, uniforms_.drawnSize, drawn.width, drawn.height);
    gl_.glProgramUniform1i(id, uniforms_.orthographic,
                           camera.projection() == Projection::Orthographic);
    setDepthCueingUniforms(gl_, id, spheres.depthCueing());
    const OcclusionTexture* occlusion = spheres.ambientOcclusion();
    if (occlusion)
        occlusion->apply(id, camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset));
    else
        gl_.glProgramUniform1i(id, uniforms_.ambientOcclusion, 0);

    gl_.glUseProgram(id);
    gl_.glBindTextureUnit(kColourUnit, colour_);
    gl_.glBindTextureUnit(kNormalUnit, normal_);
    gl_.glBindTextureUnit(kDepthUnit, depth_);
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_LESS);
    gl_.glDepthMask(GL_TRUE);
    gl_.glDisable(GL_BLEND);
    triangle_.draw();
    for (const GLuint unit : {kColourUnit, kNormalUnit, kDepthUnit})
        gl_.glBindTextureUnit(unit, 0);
    if (occlusion)
        occlusion->unbind();
    gl_.glUseProgram(0);
}

void drawShadedSpheres(SphereRenderer& spheres, DeferredShading* deferred, const Camera& camera,
                       const glm::dvec3& offset) {
    if (deferred)
        deferred->draw(spheres, camera, offset);
    else
        spheres.draw(camera, offset);
}

} // namespace coalesce::views::render
