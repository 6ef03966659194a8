#pragma once
// A framebuffer for rendering an image off screen, one tile at a time: colour (8 or 16 bits
// per channel) with depth and stencil, multisampled like the on-screen view, resolved and
// read back into a QImage. Needs the current 4.5 core context in every call, including
// the destructor; GUI thread.

#include "views/Camera.h"

#include <QImage>
#include <QOpenGLFunctions_4_5_Core>

namespace coalesce::views::render {

class OffscreenTarget {
public:
    // The largest side a target may have on this context: the smallest of the viewport,
    // renderbuffer and framebuffer limits.
    static int maxSide(QOpenGLFunctions_4_5_Core& gl);

    // Throws model::Error when the driver cannot make a complete framebuffer of this size.
    OffscreenTarget(QOpenGLFunctions_4_5_Core& gl, int width, int height, int samples,
                    bool sixteenBits);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    // Binds the target for drawing, the GL viewport its lower-left width × height pixels
    // (a tile at most the target's size).
    void bind(int width, int height);
    // The bound region shows `drawn` of the image: resolves the samples of its part `placement`
    // (within `drawn`) and copies them into `image` there (rows top-down, premultiplied alpha,
    // the target's bit depth).
    void readInto(QImage& image, const PixelRect& placement, const PixelRect& drawn);

private:
    void release();

    QOpenGLFunctions_4_5_Core& gl_;
    bool sixteenBits_;
    GLuint drawFramebuffer_ = 0;
    GLuint resolveFramebuffer_ = 0;
    GLuint renderbuffers_[3] = {}; // multisampled colour, depth-stencil, resolved colour
};

} // namespace coalesce::views::render
