#include "views/render/OffscreenTarget.h"

#include "model/data/Error.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace coalesce::views::render {

int OffscreenTarget::maxSide(QOpenGLFunctions_4_5_Core& gl) {
    GLint viewport[2] = {0, 0}, renderbuffer = 0, framebufferWidth = 0, framebufferHeight = 0;
    gl.glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    gl.glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
    gl.glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &framebufferWidth);
    gl.glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &framebufferHeight);
    return std::min({viewport[0], viewport[1], renderbuffer, framebufferWidth, framebufferHeight});
}

OffscreenTarget::OffscreenTarget(QOpenGLFunctions_4_5_Core& gl, int width, int height, int samples,
                                 bool sixteenBits)
    : gl_(gl), sixteenBits_(sixteenBits) {
    const GLenum colourFormat = sixteenBits ? GL_RGBA16 : GL_RGBA8;
    gl_.glCreateRenderbuffers(3, renderbuffers_);
    gl_.glNamedRenderbufferStorageMultisample(renderbuffers_[0], samples, colourFormat, width,
                                              height);
    gl_.glNamedRenderbufferStorageMultisample(renderbuffers_[1], samples, GL_DEPTH24_STENCIL8,
                                              width, height);
    gl_.glNamedRenderbufferStorage(renderbuffers_[2], colourFormat, width, height);
    gl_.glCreateFramebuffers(1, &drawFramebuffer_);
    gl_.glNamedFramebufferRenderbuffer(drawFramebuffer_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       renderbuffers_[0]);
    gl_.glNamedFramebufferRenderbuffer(drawFramebuffer_, GL_DEPTH_STENCIL_ATTACHMENT,
                                       GL_RENDERBUFFER, renderbuffers_[1]);
    gl_.glCreateFramebuffers(1, &resolveFramebuffer_);
    gl_.glNamedFramebufferRenderbuffer(resolveFramebuffer_, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                       renderbuffers_[2]);
    for (const GLuint framebuffer : {drawFramebuffer_, resolveFramebuffer_})
        if (gl_.glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER) !=
            GL_FRAMEBUFFER_COMPLETE) {
            const std::string size = std::to_string(width) + "x" + std::to_string(height);
            release(); // the constructor throws: no destructor runs
            throw model::Error(
                "the OpenGL driver cannot render into a " + size + " image tile" +
                (samples > 1 ? " with " + std::to_string(samples) + " samples" : std::string()));
        }
}

OffscreenTarget::~OffscreenTarget() {
    release();
}

void OffscreenTarget::release() {
    const GLuint framebuffers[2] = {drawFramebuffer_, resolveFramebuffer_};
    gl_.glDeleteFramebuffers(2, framebuffers);
    gl_.glDeleteRenderbuffers(3, renderbuffers_);
}

void OffscreenTarget::bind(int width, int height) {
    gl_.glBindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
    gl_.glViewport(0, 0, width, height);
}

void OffscreenTarget::readInto(QImage& image, const PixelRect& placement, const PixelRect& drawn) {
    const int w = placement.width, h = placement.height;
    // GL counts rows from the bottom of the bound region.
    const int x = placement.x - drawn.x;
    const int y = drawn.y + drawn.height - placement.y - h;
    gl_.glBlitNamedFramebuffer(drawFramebuffer_, resolveFramebuffer_, x, y, x + w, y + h, x, y,
                               x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    const std::size_t pixelBytes = sixteenBits_ ? 8 : 4;
    const std::size_t rowBytes = pixelBytes * std::size_t(w);
    std::vector<unsigned char> pixels(rowBytes * std::size_t(h));
    gl_.glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFramebuffer_);
    gl_.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.glReadnPixels(x, y, w, h, GL_RGBA, sixteenBits_ ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE,
                      static_cast<GLsizei>(pixels.size()), pixels.data());
    gl_.glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer_);
    // GL rows go bottom-up; RGBA8888 and RGBA64 lay out their channels as GL_RGBA does.
    for (int row = 0; row < h; ++row)
        std::memcpy(image.scanLine(placement.y + row) + pixelBytes * std::size_t(placement.x),
                    pixels.data() + rowBytes * std::size_t(h - 1 - row), rowBytes);
}

} // namespace coalesce::views::render
