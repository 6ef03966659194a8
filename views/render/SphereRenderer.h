#pragma once
// Draws spheres as ray-cast impostors with true depth: one vertex per sphere as a point
// sprite, or as instanced quads when a sphere may exceed the largest point size (close
// to the eye). Buffers are rewritten only through setSpheres() / setColours(). Needs the
// current 4.5 core context in every call, including the destructor; GUI thread.
//
// With occlusion culling on (DESIGN.md §4) the spheres are drawn by grid cell: first the
// cells seen in the previous frame, then an occlusion query of every cell's box against
// that depth, then the cells that came into view. A cell with any visible sphere has a
// visible box, so the image is the same as without culling; hidden cells cost a box.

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

class SphereRenderer {
public:
    // Throws model::Error when the shaders do not build.
    explicit SphereRenderer(QOpenGLFunctions_4_5_Core& gl);
    ~SphereRenderer();
    SphereRenderer(const SphereRenderer&) = delete;
    SphereRenderer& operator=(const SphereRenderer&) = delete;

    // Centres relative to the offset later passed to draw() (float keeps precision
    // there), w = radius in world units.
    void setSpheres(std::span<const glm::vec4> centreRadius);
    // RGBA8 per sphere (bytes r, g, b, a in memory order), same count as the spheres; alpha
    // is not transparency but the gloss: it scales the specular highlight.
    void setColours(std::span<const std::uint32_t> rgba);
    std::size_t count() const { return std::min(sphereCount_, colourCount_); }

    void setCulling(bool on) { culling_ = on; }
    bool culling() const { return culling_; }
    // What the last draw() did.
    struct Statistics {
        std::size_t cells = 0;        // non-empty grid cells (1 without culling)
        std::size_t cellsDrawn = 0;   // of them drawn
        std::size_t spheresDrawn = 0; // sent to the rasteriser
    };
    const Statistics& statistics() const { return statistics_; }

    // Draws with depth test and depth writes into the bound framebuffer.
    void draw(const Camera& camera, const glm::dvec3& offset);

private:
    bool mayExceedPointSize(const Camera& camera, const glm::dvec3& offset) const;
    void setSampleUniforms();
    // The spheres of `cells` (indices into cells_.cells()), with the sphere program bound.
    void drawCells(std::span<const std::uint32_t> cells, bool quads);
    void drawCulled(const Camera& camera, const glm::dvec3& offset, bool quads);
    void uploadColours();

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    std::unique_ptr<QOpenGLShaderProgram> cellBoxProgram_;
    GLuint sphereBuffer_ = 0;
    GLuint colourBuffer_ = 0;
    GLuint pointArray_ = 0; // one vertex per sphere
    GLuint quadArray_ = 0;  // one instance per sphere
    std::size_t sphereCount_ = 0;
    std::size_t colourCount_ = 0;
    float maxPointSize_ = 1.0f;

    bool culling_ = false;
    SphereCells cells_;                  // the spheres in the buffer are in cells_.order()
    std::vector<char> visibleCells_;     // per grid cell (Cell::id), seen in the previous frame
    std::vector<GLuint> queries_;        // one occlusion query per non-empty cell
    std::vector<std::uint32_t> colours_; // as given, in the caller's sphere order

    Statistics statistics_;

    struct Uniforms {
        GLint modelView, projection, viewportSize, orthographic, quads, maxPointSize, sampleCount,
            sampleOffsets;
    } uniforms_{};
    struct CellBoxUniforms {
        GLint modelViewProjection, low, high;
    } cellBoxUniforms_{};
};

} // namespace coalesce::views::render
