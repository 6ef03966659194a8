#pragma once
// Brings a scene drawn without multisampling (SingleSampleTarget) into the framebuffer that
// shows or exports it: smoothed by FXAA (shaders/fxaa.frag: luma edges, a sub-pixel blend
// and a search along each edge for its ends, after FXAA 3.11), or copied unchanged for
// anti-aliasing "none" (a blit cannot write into the view's multisampled framebuffer).
// Pixels without an edge keep their colour exactly. Needs the current 4.5 core context in
// every call, including the destructor; GUI thread.

#include "views/render/FullScreenTriangle.h"

#include <QOpenGLFunctions_4_5_Core>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views::render {

class FxaaPass {
public:
    // How far (pixels) the scene pixels that decide an output pixel lie from it at most: the
    // edge search of fxaa.frag reaches 26.5 pixels along the edge and one across. An image
    // drawn in tiles needs this margin around each tile to match the image drawn whole.
    static constexpr int kReachPixels = 32;

    // Throws model::Error when the shaders do not build.
    explicit FxaaPass(QOpenGLFunctions_4_5_Core& gl);
    ~FxaaPass();
    FxaaPass(const FxaaPass&) = delete;
    FxaaPass& operator=(const FxaaPass&) = delete;

    // Draws the lower-left width × height pixels of `scene` (a single-sample GL_TEXTURE_2D)
    // over the same pixels of the bound draw framebuffer, which becomes the viewport; its
    // edges smoothed, or unchanged when `smooth` is false. Pixels beyond width × height are
    // never read: the image's border is treated as the scene's.
    void draw(GLuint scene, int width, int height, bool smooth);

private:
    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    GLint sizeLocation_ = -1;
    GLint smoothLocation_ = -1;
    GLuint sampler_ = 0; // bilinear, for the fetches between pixels of the edge search
    FullScreenTriangle triangle_;
};

} // namespace coalesce::views::render
