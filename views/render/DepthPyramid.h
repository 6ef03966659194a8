#pragma once
// The occluder depth of two-stage occlusion culling (DESIGN.md §4): a private depth target
// for occluders, and the max-depth mip pyramid (HZB) a compute
// shader builds from it. Texel (i, j) of level l holds the farthest depth over pixels
// [i·2^l, (i+1)·2^l) × [j·2^l, (j+1)·2^l); the last texel of a row or column also covers
// the odd pixels left over by the levels' halved sizes, so any pixel rectangle at most 2^l
// wide and high is covered by at most 2 × 2 texels of level l, clamped to the level's size.
// Needs the current 4.5 core context in every call, including the destructor.

#include "views/render/DepthPyramidLevel.h"

#include <QOpenGLFunctions_4_5_Core>
#include <memory>

class QOpenGLShaderProgram;

namespace coalesce::views::render {

class DepthPyramid {
public:
    // Throws model::Error when the compute shader does not build.
    explicit DepthPyramid(QOpenGLFunctions_4_5_Core& gl);
    ~DepthPyramid();
    DepthPyramid(const DepthPyramid&) = delete;
    DepthPyramid& operator=(const DepthPyramid&) = delete;

    // Binds the depth target, reallocated when the size or sample count changes and
    // cleared to the far plane, as draw framebuffer and viewport. The caller restores its
    // own afterwards. `samples` > 1 makes it multisampled: each pixel's level-0 texel is
    // then its farthest sample.
    void beginOccluders(int width, int height, int samples);
    // Reduces the target into the pyramid; later texture fetches see the result.
    void build();

    // The finest level at most `maxTexels` wide and high, read back (waits for the GPU).
    DepthPyramidLevel readLevel(int maxTexels) const;

    GLuint pyramidTexture() const { return pyramid_; } // R32F, window depth in [0, 1]
    int levels() const { return levels_; }

private:
    void allocate(int width, int height, int samples);
    void release();
    const QOpenGLShaderProgram& reduceProgram() const;

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> reduceProgram_;            // single-sample target
    std::unique_ptr<QOpenGLShaderProgram> multisampleReduceProgram_; // MULTISAMPLE variant
    GLuint framebuffer_ = 0;
    GLuint depth_ = 0;
    GLuint pyramid_ = 0;
    int width_ = 0;
    int height_ = 0;
    int samples_ = 0;
    int levels_ = 0;
};

} // namespace coalesce::views::render
