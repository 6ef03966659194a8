#pragma once
// One triangle that covers the viewport, for the full-screen passes (upscaling, FXAA,
// deferred lighting, halos): its corners come from gl_VertexID in the vertex shader, so the
// vertex array it binds is empty. Needs the current 4.5 core context in every call,
// including the destructor.

#include <QOpenGLFunctions_4_5_Core>

namespace coalesce::views::render {

class FullScreenTriangle {
public:
    explicit FullScreenTriangle(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
        gl_.glCreateVertexArrays(1, &vertexArray_);
    }
    ~FullScreenTriangle() { gl_.glDeleteVertexArrays(1, &vertexArray_); }
    FullScreenTriangle(const FullScreenTriangle&) = delete;
    FullScreenTriangle& operator=(const FullScreenTriangle&) = delete;

    // With the pass's program, textures and state bound.
    void draw() {
        gl_.glBindVertexArray(vertexArray_);
        gl_.glDrawArrays(GL_TRIANGLES, 0, 3);
        gl_.glBindVertexArray(0);
    }

private:
    QOpenGLFunctions_4_5_Core& gl_;
    GLuint vertexArray_ = 0;
};

} // namespace coalesce::views::render
