#pragma once
// The box test of occlusion culling (ARCHITECTURE.md §4), for the cells the CPU rectangle test
// (DepthPyramidLevel) cannot prove hidden: a compute shader (shaders/cellboxes.comp) traces
// each box through the centres of the level-0 texels it covers and compares the depth where
// the ray enters it with the texel's. Finer than the rectangle test, which takes a box's
// nearest depth over its whole screen rectangle: a box seen obliquely fills only part of it,
// mostly farther away. Needs the current 4.5 core context in every call, including the
// destructor.

#include "views/render/SphereCells.h"

#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <vector>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

class DepthPyramid;

class CellBoxTest {
public:
    // Throws model::Error when the compute shader does not build.
    explicit CellBoxTest(QOpenGLFunctions_4_5_Core& gl);
    ~CellBoxTest();
    CellBoxTest(const CellBoxTest&) = delete;
    CellBoxTest& operator=(const CellBoxTest&) = delete;

    // Of `tested` (indices into `cells`, boxes relative to `offset`), those whose box may
    // show in front of the pyramid's occluders; waits for the GPU. A box that reaches the
    // eye plane always may; one wholly outside the rendered rectangle never does.
    std::vector<std::uint32_t> seen(const DepthPyramid& pyramid, const Camera& camera,
                                    const glm::dvec3& offset,
                                    std::span<const SphereCells::Cell> cells,
                                    std::span<const std::uint32_t> tested);

private:
    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    GLuint boxBuffer_ = 0;
    GLuint seenBuffer_ = 0;
};

} // namespace coalesce::views::render
