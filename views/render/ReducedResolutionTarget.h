#pragma once
// An offscreen colour and depth target at a fraction of the view's resolution, for frames
// drawn while the view moves (DetailController): the spheres go there, then the target is
// stretched over the view with its depth, so that the box outline drawn after it at full
// resolution still hides behind spheres. Needs the current 4.5 core context in every call,
// including the destructor.

#include "views/render/DetailController.h"
#include "views/render/FullScreenTriangle.h"

#include <QColor>
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

class ReducedResolutionTarget {
public:
    // Throws model::Error when the shaders do not build.
    explicit ReducedResolutionTarget(QOpenGLFunctions_4_5_Core& gl);
    ~ReducedResolutionTarget();
    ReducedResolutionTarget(const ReducedResolutionTarget&) = delete;
    ReducedResolutionTarget& operator=(const ReducedResolutionTarget&) = delete;

    // Binds the target, reallocated when the size changes and cleared to `background` and
    // the far plane, as draw framebuffer and viewport.
    void begin(int width, int height, const QColor& background);
    // Draws it over the whole of `framebuffer` (width × height pixels), colour filtered,
    // depth as it is; leaves `framebuffer` bound with that viewport.
    void present(GLuint framebuffer, int width, int height);

private:
    void release();

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    GLuint framebuffer_ = 0;
    GLuint colour_ = 0;
    GLuint depth_ = 0;
    FullScreenTriangle triangle_;
    int width_ = 0;
    int height_ = 0;
};

class DeferredShading;
class SphereRenderer;

// Draws `spheres` at `detail` into `framebuffer` (the camera's viewport): the sphere
// fraction through SphereRenderer::setDetail, a pixel scale above 1 through `reduced`;
// shaded through `deferred` (image-space normals, at the reduced resolution where reduced)
// unless it is nullptr.
void drawSpheresAtDetail(SphereRenderer& spheres, ReducedResolutionTarget& reduced,
                         DeferredShading* deferred, const Camera& camera, const glm::dvec3& offset,
                         const DetailController::Detail& detail, GLuint framebuffer,
                         const QColor& background);

} // namespace coalesce::views::render
