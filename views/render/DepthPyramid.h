#pragma once
// The occluder depth of two-stage occlusion culling (ARCHITECTURE.md §4) as a max-depth mip
// pyramid (HZB). Level 0 has a texel per pixel, written by the occluders
// (shaders/occluderdepth.comp); a compute shader builds the coarser levels from it. Texel
// (i, j) of level l holds the farthest depth over pixels [i·2^l, (i+1)·2^l) ×
// [j·2^l, (j+1)·2^l); the last texel of a row or column also covers the odd pixels left
// over by the levels' halved sizes, so any pixel rectangle at most 2^l wide and high is
// covered by at most 2 × 2 texels of level l, clamped to the level's size.
// Needs the current 4.5 core context in every call, including the destructor.

#include "views/render/DepthPyramidLevel.h"

#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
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

    // Level 0 for a target of width × height pixels, reallocated when that changes, cleared
    // to the far plane and bound as r32ui image `imageUnit` (window depth as float bits, for
    // atomicMin) to the occluders' shader.
    void beginOccluders(int width, int height, GLuint imageUnit);
    // Reduces level 0 into the coarser levels; later texture fetches see the result.
    void build();

    // The finest level at most `maxTexels` wide and high, read back (waits for the GPU).
    DepthPyramidLevel readLevel(int maxTexels) const;

    GLuint pyramidTexture() const { return pyramid_; } // R32F, window depth in [0, 1]
    int levels() const { return levels_; }
    glm::ivec2 baseSize() const { return {width_, height_}; } // = the target's pixels

private:
    void allocate(int width, int height);
    void release();

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> reduceProgram_;
    GLuint pyramid_ = 0;
    GLuint levelZeroAsInteger_ = 0; // an R32UI view of level 0, for image atomics
    int width_ = 0;                 // of level 0
    int height_ = 0;
    int levels_ = 0;
};

} // namespace coalesce::views::render
