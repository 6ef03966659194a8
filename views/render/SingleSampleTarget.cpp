#include "views/render/SingleSampleTarget.h"

#include "model/data/Error.h"

#include <string>

namespace coalesce::views::render {

SingleSampleTarget::SingleSampleTarget(QOpenGLFunctions_4_5_Core& gl, int width, int height,
                                       bool sixteenBits)
    : gl_(gl), width_(width), height_(height), sixteenBits_(sixteenBits) {
    gl_.glCreateTextures(GL_TEXTURE_2D, 1, &colour_);
    gl_.glTextureStorage2D(colour_, 1, sixteenBits ? GL_RGBA16 : GL_RGBA8, width, height);
    // The depth format of the view's own framebuffer, so that depth tests decide as there.
    gl_.glCreateTextures(GL_TEXTURE_2D, 1, &depthStencil_);
    gl_.glTextureStorage2D(depthStencil_, 1, GL_DEPTH24_STENCIL8, width, height);
    gl_.glCreateFramebuffers(1, &framebuffer_);
    gl_.glNamedFramebufferTexture(framebuffer_, GL_COLOR_ATTACHMENT0, colour_, 0);
    gl_.glNamedFramebufferTexture(framebuffer_, GL_DEPTH_STENCIL_ATTACHMENT, depthStencil_, 0);
    if (gl_.glCheckNamedFramebufferStatus(framebuffer_, GL_FRAMEBUFFER) !=
        GL_FRAMEBUFFER_COMPLETE) {
        release(); // the constructor throws: no destructor runs
        throw model::Error("the OpenGL driver cannot render into a " + std::to_string(width) + "x" +
                           std::to_string(height) + " single-sample target");
    }
}

SingleSampleTarget::~SingleSampleTarget() {
    release();
}

void SingleSampleTarget::release() {
    gl_.glDeleteFramebuffers(1, &framebuffer_);
    const GLuint textures[2] = {colour_, depthStencil_};
    gl_.glDeleteTextures(2, textures);
}

void SingleSampleTarget::bind(int width, int height) {
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    gl_.glViewport(0, 0, width, height);
}

} // namespace coalesce::views::render
