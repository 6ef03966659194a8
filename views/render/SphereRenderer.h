#pragma once
// Draws spheres as ray-cast impostors with true depth: one vertex per sphere as a point
// sprite, or as instanced quads when a sphere may exceed the largest point size (close
// to the eye). Buffers are rewritten only through setSpheres() / setColours(), streamed
// through persistently mapped buffers (StreamingBuffer). Needs the
// current 4.5 core context in every call, including the destructor; GUI thread.
//
// With occlusion culling on (ARCHITECTURE.md §4) the spheres are binned into grid cells and each
// frame goes in two stages. (1) The spheres of the cells not proven hidden in the previous
// frame (all cells after a cold start) are written as occluders into a max-depth pyramid
// by a compute shader (shaders/occluderdepth.comp), and every cell's box is tested against
// a fine level of the pyramid on the CPU, then, where that cannot prove it hidden, traced
// through level 0 on the GPU (CellBoxTest). (2) The cells not proven hidden are drawn, each
// sphere first tested against the pyramid in the vertex shader; they are the next frame's
// occluders. An occluder claims only the pixels whose samples the sphere it stands for
// covers when drawn, no nearer than it is drawn there, so the image is the same as without
// culling.

#include "views/render/CellBoxTest.h"
#include "views/render/DepthCueing.h"
#include "views/render/DepthPyramid.h"
#include "views/render/OcclusionTexture.h"
#include "views/render/SphereCells.h"
#include "views/render/StreamingBuffer.h"
#include "views/render/SurfaceOutput.h"

#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <span>
#include <vector>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

class SphereRenderer {
public:
    // CoverageOfDrawn draws without occlusion culling: the depth is there already.
    using Output = SurfaceOutput;
    // Throws model::Error when the shaders do not build.
    explicit SphereRenderer(QOpenGLFunctions_4_5_Core& gl, Output output = Output::Shaded);
    ~SphereRenderer();
    SphereRenderer(const SphereRenderer&) = delete;
    SphereRenderer& operator=(const SphereRenderer&) = delete;

    // Centres relative to the offset later passed to draw() (float keeps precision
    // there), w = radius in world units.
    void setSpheres(std::span<const glm::vec4> centreRadius);
    // RGBA8 per sphere (bytes r, g, b, a in memory order), same count as the spheres; alpha
    // is not transparency but the gloss: it scales the specular highlight.
    void setColours(std::span<const std::uint32_t> rgba);
    std::size_t count() const { return std::min(sphereStream_.count(), colourStream_.count()); }

    // Object-space ambient occlusion from the view's volume (built from the same spheres,
    // in the same coordinates); nullptr or an inactive one turns it off. Not owned.
    void setAmbientOcclusion(const OcclusionTexture* occlusion) { occlusion_ = occlusion; }
    const OcclusionTexture* ambientOcclusion() const { return occlusion_; }

    // Level of detail: draws the first `fraction` (0, 1] of each cell's spheres, an even
    // subsample (SphereCells shuffles each cell), with radii grown by fraction^(−1/3) to
    // keep the volume they fill. 1 draws everything as it is.
    void setDetail(double fraction);
    double detail() const { return detailFraction_; }

    void setDepthCueing(const DepthCueing& cueing) { depthCueing_ = cueing; }
    const DepthCueing& depthCueing() const { return depthCueing_; }

    // Deferred shading (DeferredShading.h): draw() then writes each sphere's colour and gloss
    // (draw buffer 0) and its glyph normal with its confidence (draw buffer 1) into the
    // bound G-buffer instead of the shaded colour. For Output::Shaded only.
    void setGBufferOutput(bool on);

    void setCulling(bool on) { culling_ = on; }
    bool culling() const { return culling_; }
    // What the last draw() did.
    struct Statistics {
        std::size_t cells = 0;           // non-empty grid cells (1 without culling)
        std::size_t cellsDrawn = 0;      // of them drawn
        std::size_t spheresDrawn = 0;    // sent to the shading pass
        std::size_t occluderSpheres = 0; // written as occluders (culling only)
        // Of spheresDrawn, those that passed the pyramid and the view's bounds; counted only
        // when stages are timed (a pipeline statistics query).
        std::optional<std::size_t> spheresShaded;
        // Milliseconds per stage, when timed: occluders, depth pyramid (with the read
        // back of the level the cells are tested on), cell tests, shading pass (the whole
        // draw without culling).
        struct StageTimes {
            double occluders = 0.0, pyramid = 0.0, cells = 0.0, shading = 0.0;
        } milliseconds;
    };
    const Statistics& statistics() const { return statistics_; }
    // Waits for the GPU after each stage to time it (slower: for the statistics overlay).
    void setTimeStages(bool on) { timeStages_ = on; }

    // Draws with depth test and depth writes into the bound framebuffer.
    void draw(const Camera& camera, const glm::dvec3& offset);

private:
    struct Uniforms {
        GLint modelView, projection, viewportSize, orthographic, quads, maxPointSize, sampleCount,
            sampleOffsets, radiusScale, hzbTest, ambientOcclusion;
    };
    static Uniforms lookUpUniforms(QOpenGLFunctions_4_5_Core& gl, GLuint program);
    bool mayExceedPointSize(const Camera& camera, const glm::dvec3& offset) const;
    float radiusScale() const;                        // for the level of detail
    std::uint32_t drawnOf(std::uint32_t count) const; // of a cell's spheres, at the detail
    void setViewUniforms(GLuint program, const Uniforms& uniforms, const Camera& camera,
                         const glm::dvec3& offset, bool quads);
    void setSampleUniforms();
    // The spheres of `cells` (indices into cells_.cells()), with a sphere program bound.
    void drawCells(std::span<const std::uint32_t> cells, bool quads);
    void drawCulled(const Camera& camera, const glm::dvec3& offset, bool quads);
    // The spheres of `cells` into the pyramid's level 0 (stage 1), then the pyramid.
    void buildOccluderPyramid(const Camera& camera, const glm::dvec3& offset,
                              std::span<const std::uint32_t> cells);
    // Milliseconds since `since` after the GPU finished, when timing stages; 0 otherwise.
    double stageMilliseconds(std::int64_t& since);
    void uploadColours();
    std::array<GLuint, 2> vertexArrays() const { return {pointArray_, quadArray_}; }
    // Around the shading pass: counts the spheres that leave the clipper when timing.
    void beginCountingShaded();
    void endCountingShaded(bool quads);

    QOpenGLFunctions_4_5_Core& gl_;
    Output output_;
    std::unique_ptr<QOpenGLShaderProgram> outputProgram_;   // the Output's variant
    std::unique_ptr<QOpenGLShaderProgram> gBufferProgram_;  // variant GBUFFER, made when asked
    QOpenGLShaderProgram* program_ = nullptr;               // of the two, the one drawing
    std::unique_ptr<QOpenGLShaderProgram> occluderProgram_; // shaders/occluderdepth.comp
    GLuint occluderCellBuffer_ = 0;         // per occluder cell: first sphere, count, invocation
    std::unique_ptr<DepthPyramid> pyramid_; // made on the first culled draw
    std::unique_ptr<CellBoxTest> boxTest_;  // likewise
    StreamingBuffer sphereStream_;          // in cells_.order()
    StreamingBuffer colourStream_;          // the same order once the counts agree
    GLuint pointArray_ = 0;                 // one vertex per sphere
    GLuint quadArray_ = 0;                  // one instance per sphere
    float maxPointSize_ = 1.0f;

    const OcclusionTexture* occlusion_ = nullptr;

    double detailFraction_ = 1.0;
    DepthCueing depthCueing_;
    bool culling_ = false;
    bool timeStages_ = false;
    SphereCells cells_; // the spheres in the buffer are in cells_.order()
    // Per grid cell (Cell::id): not proven hidden in the previous frame.
    std::vector<char> visibleCells_;
    GLuint shadedQuery_ = 0;             // primitives the clipper passes, when timing
    std::vector<std::uint32_t> colours_; // as given, in the caller's sphere order

    Statistics statistics_;

    Uniforms uniforms_{};
    Uniforms occluderUniforms_{}; // those of them the compute shader has
    GLint occluderCellCount_ = -1, occluderSphereCount_ = -1;
};

} // namespace coalesce::views::render
