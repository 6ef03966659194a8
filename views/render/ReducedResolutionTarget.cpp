#include "views/render/ReducedResolutionTarget.h"

#include "views/Camera.h"
#include "views/render/DeferredShading.h"
#include "views/render/ShaderProgram.h"
#include "views/render/SphereRenderer.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <cmath>

namespace coalesce::views::render {
namespace {

constexpr GLuint kColourUnit = 0; // upscale.frag's bindings
constexpr GLuint kDepthUnit = 1;

} // namespace

ReducedResolutionTarget::ReducedResolutionTarget(QOpenGLFunctions_4_5_Core& gl)
    : gl_(gl), triangle_(gl) {
    program_ = buildShaderProgram(QStringLiteral(":/shaders/upscale.vert"),
                                  QStringLiteral(":/shaders/upscale.frag"));
    gl_.glCreateFramebuffers(1, &framebuffer_);
}

ReducedResolutionTarget::~ReducedResolutionTarget() {
    release();
    gl_.glDeleteFramebuffers(1, &framebuffer_);
}

void ReducedResolutionTarget::release() {
    const GLuint textures[2] = {colour_, depth_};
    gl_.glDeleteTextures(2, textures);
    colour_ = depth_ = 0;
}

void ReducedResolutionTarget::begin(int width, int height, const QColor& background) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (width != width_ || height != height_) {
        release();
        width_ = width;
        height_ = height;
        gl_.glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
        gl_.glTextureStorage2D(colour_, 1, GL_RGBA8, width, height);
        gl_.glTextureParameteri(colour_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl_.glTextureParameteri(colour_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl_.glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
        gl_.glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width, height);
        // Depths are not blended: interpolating across a silhouette would invent surfaces.
        gl_.glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.glTextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        for (const GLuint texture : {colour_, depth_}) {
            gl_.glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            gl_.glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        }
        gl_.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0);
        gl_.glNamedFramebufferTexture(framebuffer_, GL_DEPTH_ATTACHMENT, depth_, 0);
    }
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    gl_.glViewport(0, 0, width, height);
    const GLfloat clear[4] = {float(background.redF()), float(background.greenF()),
                              float(background.blueF()), 1.0f};
    const GLfloat far = 1.0f;
    gl_.glClearNamedFramebufferfv(framebuffer_, GL_COLOR, 0, clear);
    gl_.glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &far);
}

void ReducedResolutionTarget::present(GLuint framebuffer, int width, int height) {
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    gl_.glViewport(0, 0, width, height);
    gl_.glUseProgram(program_->programId());
    gl_.glBindTextureUnit(kColourUnit, colour_);
    gl_.glBindTextureUnit(kDepthUnit, depth_);
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_ALWAYS);
    gl_.glDepthMask(GL_TRUE);
    triangle_.draw();
    gl_.glDepthFunc(GL_LESS);
    gl_.glBindTextureUnit(kColourUnit, 0);
    gl_.glBindTextureUnit(kDepthUnit, 0);
    gl_.glUseProgram(0);
}

void drawSpheresAtDetail(SphereRenderer& spheres, ReducedResolutionTarget& reduced,
                         DeferredShading* deferred, const Camera& camera, const glm::dvec3& offset,
                         const DetailController::Detail& detail, GLuint framebuffer,
                         const QColor& background) {
    spheres.setDetail(detail.sphereFraction);
    if (!(detail.pixelScale > 1.0)) {
        drawShadedSpheres(spheres, deferred, camera, offset);
        return;
    }
    Camera reducedCamera = camera;
    reducedCamera.setViewport(
        std::max(1, int(std::lround(camera.viewportWidth() / detail.pixelScale))),
        std::max(1, int(std::lround(camera.viewportHeight() / detail.pixelScale))));
    reduced.begin(reducedCamera.viewportWidth(), reducedCamera.viewportHeight(), background);
    drawShadedSpheres(spheres, deferred, reducedCamera, offset);
    reduced.present(framebuffer, camera.viewportWidth(), camera.viewportHeight());
}

} // namespace coalesce::views::render
