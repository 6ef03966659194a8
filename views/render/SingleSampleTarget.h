#pragma once
// A single-sample colour (8 or 16 bits per channel) and depth-stencil target of textures, for
// drawing the scene without multisampling so that a pass (FxaaPass) can read its colour
// and write the result into the framebuffer that shows or exports it. Needs the current 4.5
// core context in every call, including the destructor; GUI thread.

#include <QOpenGLFunctions_4_5_Core>

namespace coalesce::views::render {

class SingleSampleTarget {
public:
    // Throws model::Error when the driver cannot make a complete framebuffer of this size.
    SingleSampleTarget(QOpenGLFunctions_4_5_Core& gl, int width, int height, bool sixteenBits);
    ~SingleSampleTarget();
    SingleSampleTarget(const SingleSampleTarget&) = delete;
    SingleSampleTarget& operator=(const SingleSampleTarget&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    bool sixteenBits() const { return sixteenBits_; }

    // Binds the target as framebuffer, the GL viewport its lower-left width × height pixels
    // (at most the target's size).
    void bind(int width, int height);
    GLuint framebuffer() const { return framebuffer_; }
    GLuint colour() const { return colour_; } // a GL_TEXTURE_2D

private:
    void release();

    QOpenGLFunctions_4_5_Core& gl_;
    int width_;
    int height_;
    bool sixteenBits_;
    GLuint framebuffer_ = 0;
    GLuint colour_ = 0;
    GLuint depthStencil_ = 0;
};

} // namespace coalesce::views::render
