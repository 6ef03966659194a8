#include "views/render/SphereRenderer.h"

#include "views/Camera.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

namespace coalesce::views::render {
namespace {

constexpr GLuint kSphereBinding = 0;
constexpr GLuint kColourBinding = 1;
constexpr GLint kMaxSamples = 16; // size of the shader's sampleOffsets array
// Culling cells: measured on 10^6 random spheres in a cube (llvmpipe), 256 spheres and at
// most 24 cells per axis drew the fewest spheres for the least query cost (512 / 16 and
// 128 / 32 were 1-20 % slower, finer grids far slower: a query costs about a box of work).
constexpr std::size_t kSpheresPerCell = 256;
constexpr int kMaxCellsPerAxis = 24;

// Replaces a buffer's contents, reallocating only when the size changes.
void writeBuffer(QOpenGLFunctions_4_5_Core& gl, GLuint buffer, std::size_t& count,
                 std::size_t newCount, std::size_t elementBytes, const void* data) {
    const auto bytes = static_cast<GLsizeiptr>(newCount * elementBytes);
    if (newCount == count && newCount > 0)
        gl.glNamedBufferSubData(buffer, 0, bytes, data);
    else
        gl.glNamedBufferData(buffer, bytes, newCount > 0 ? data : nullptr, GL_STATIC_DRAW);
    count = newCount;
}

} // namespace

SphereRenderer::SphereRenderer(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
    program_ = buildShaderProgram(QStringLiteral(":/shaders/sphere.vert"),
                                  QStringLiteral(":/shaders/sphere.frag"));
    const GLuint id = program_->programId();
    uniforms_ = {gl_.glGetUniformLocation(id, "modelView"),
                 gl_.glGetUniformLocation(id, "projection"),
                 gl_.glGetUniformLocation(id, "viewportSize"),
                 gl_.glGetUniformLocation(id, "orthographic"),
                 gl_.glGetUniformLocation(id, "quads"),
                 gl_.glGetUniformLocation(id, "maxPointSize"),
                 gl_.glGetUniformLocation(id, "sampleCount"),
                 gl_.glGetUniformLocation(id, "sampleOffsets")};

    cellBoxProgram_ = buildShaderProgram(QStringLiteral(":/shaders/cellbox.vert"),
                                         QStringLiteral(":/shaders/cellbox.frag"));
    const GLuint boxId = cellBoxProgram_->programId();
    cellBoxUniforms_ = {gl_.glGetUniformLocation(boxId, "modelViewProjection"),
                        gl_.glGetUniformLocation(boxId, "low"),
                        gl_.glGetUniformLocation(boxId, "high")};

    GLfloat range[2] = {1.0f, 1.0f};
    gl_.glGetFloatv(GL_POINT_SIZE_RANGE, range);
    maxPointSize_ = range[1];

    gl_.glCreateBuffers(1, &sphereBuffer_);
    gl_.glCreateBuffers(1, &colourBuffer_);
    GLuint arrays[2];
    gl_.glCreateVertexArrays(2, arrays);
    pointArray_ = arrays[0];
    quadArray_ = arrays[1];
    for (const GLuint vao : arrays) {
        gl_.glVertexArrayVertexBuffer(vao, kSphereBinding, sphereBuffer_, 0, sizeof(glm::vec4));
        gl_.glVertexArrayVertexBuffer(vao, kColourBinding, colourBuffer_, 0, sizeof(std::uint32_t));
        gl_.glEnableVertexArrayAttrib(vao, 0);
        gl_.glVertexArrayAttribFormat(vao, 0, 4, GL_FLOAT, GL_FALSE, 0);
        gl_.glVertexArrayAttribBinding(vao, 0, kSphereBinding);
        gl_.glEnableVertexArrayAttrib(vao, 1);
        gl_.glVertexArrayAttribFormat(vao, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0);
        gl_.glVertexArrayAttribBinding(vao, 1, kColourBinding);
    }
    gl_.glVertexArrayBindingDivisor(quadArray_, kSphereBinding, 1);
    gl_.glVertexArrayBindingDivisor(quadArray_, kColourBinding, 1);
}

SphereRenderer::~SphereRenderer() {
    if (!queries_.empty())
        gl_.glDeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    const GLuint arrays[2] = {pointArray_, quadArray_};
    gl_.glDeleteVertexArrays(2, arrays);
    const GLuint buffers[2] = {sphereBuffer_, colourBuffer_};
    gl_.glDeleteBuffers(2, buffers);
}

void SphereRenderer::setSpheres(std::span<const glm::vec4> centreRadius) {
    const glm::ivec3 dimensions = cells_.dimensions();
    cells_ = SphereCells(centreRadius, kSpheresPerCell, kMaxCellsPerAxis);
    // Cells keep what was seen of them while the grid stays (playback, small motions).
    const std::size_t gridCells =
        std::size_t(cells_.dimensions().x) * cells_.dimensions().y * cells_.dimensions().z;
    if (cells_.dimensions() != dimensions || visibleCells_.size() != gridCells)
        visibleCells_.assign(gridCells, 0);
    if (queries_.size() < cells_.cells().size()) {
        const std::size_t had = queries_.size();
        queries_.resize(cells_.cells().size());
        gl_.glGenQueries(static_cast<GLsizei>(queries_.size() - had), queries_.data() + had);
    }
    std::vector<glm::vec4> ordered(centreRadius.size());
    for (std::size_t k = 0; k < ordered.size(); ++k)
        ordered[k] = centreRadius[cells_.order()[k]];
    writeBuffer(gl_, sphereBuffer_, sphereCount_, ordered.size(), sizeof(glm::vec4),
                ordered.data());
    // The new order applies to the colours too.
    if (colours_.size() == ordered.size())
        uploadColours();
}

void SphereRenderer::setColours(std::span<const std::uint32_t> rgba) {
    colours_.assign(rgba.begin(), rgba.end());
    uploadColours();
}

void SphereRenderer::uploadColours() {
    const std::vector<std::uint32_t>& order = cells_.order();
    if (order.size() != colours_.size()) {
        // Spheres of another count come next; until then draw() uses the common prefix.
        writeBuffer(gl_, colourBuffer_, colourCount_, colours_.size(), sizeof(std::uint32_t),
                    colours_.data());
        return;
    }
    std::vector<std::uint32_t> ordered(colours_.size());
    for (std::size_t k = 0; k < ordered.size(); ++k)
        ordered[k] = colours_[order[k]];
    writeBuffer(gl_, colourBuffer_, colourCount_, ordered.size(), sizeof(std::uint32_t),
                ordered.data());
}

bool SphereRenderer::mayExceedPointSize(const Camera& camera, const glm::dvec3& offset) const {
    const double r = cells_.maxRadius();
    const double pixelsPerUnit = 1.0 / camera.worldPerPixelAtTarget();
    const double slack = 2.0; // pixels: the shader adds half a pixel, plus float rounding
    if (camera.projection() == Projection::Orthographic)
        return 2.0 * r * pixelsPerUnit + slack > maxPointSize_;

    // The smallest depth of any centre is reached at a corner of the centres' bounds.
    const glm::dvec3 eye = camera.eye(), forward = camera.forward();
    double depth = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 low = cells_.centreLow(), high = cells_.centreHigh();
        const glm::dvec3 corner(i & 1 ? high.x : low.x, i & 2 ? high.y : low.y,
                                i & 4 ? high.z : low.z);
        depth = std::min(depth, glm::dot(corner + offset - eye, forward));
    }
    if (depth <= 2.0 * r)
        return true;
    // A sphere at depth z within the view (|x| ≤ z·tan + r) spans at most
    // 2 r f (z (1 + tan) + r) / (z² − r²) pixels on an axis; this falls with z.
    const double tanY = std::tan(0.5 * camera.state().fovY);
    const double tanMax = std::max(tanY, tanY * camera.aspect());
    const double focalPixels = 0.5 * camera.viewportHeight() / tanY;
    const double extent =
        2.0 * r * focalPixels * (depth * (1.0 + tanMax) + r) / (depth * depth - r * r);
    return extent + slack > maxPointSize_;
}

void SphereRenderer::setSampleUniforms() {
    // The bound framebuffer decides: QOpenGLWidget's is multisampled when the surface
    // format asks for samples. Positions are where the driver puts them, not assumed.
    GLint samples = 0;
    gl_.glGetIntegerv(GL_SAMPLES, &samples);
    samples = std::clamp(samples, 0, kMaxSamples);
    std::array<glm::vec2, kMaxSamples> offsets{};
    for (GLint i = 0; i < samples; ++i) {
        gl_.glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i),
                               glm::value_ptr(offsets[i]));
        offsets[i] -= glm::vec2(0.5f);
    }
    const GLuint id = program_->programId();
    gl_.glProgramUniform1i(id, uniforms_.sampleCount, samples);
    if (samples > 1)
        gl_.glProgramUniform2fv(id, uniforms_.sampleOffsets, samples, glm::value_ptr(offsets[0]));
}

void SphereRenderer::draw(const Camera& camera, const glm::dvec3& offset) {
    const std::size_t n = count();
    if (n == 0)
        return;
    const glm::dmat4 modelView = camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const glm::dmat4 projection = camera.projectionMatrix();
    const glm::mat4 mv(modelView), p(projection);
    const bool quads = mayExceedPointSize(camera, offset);
    const GLuint id = program_->programId();

    gl_.glUseProgram(id);
    gl_.glProgramUniformMatrix4fv(id, uniforms_.modelView, 1, GL_FALSE, glm::value_ptr(mv));
    gl_.glProgramUniformMatrix4fv(id, uniforms_.projection, 1, GL_FALSE, glm::value_ptr(p));
    const PixelRect target = camera.renderedRect();
    gl_.glProgramUniform2f(id, uniforms_.viewportSize, float(target.width), float(target.height));
    gl_.glProgramUniform1i(id, uniforms_.orthographic,
                           camera.projection() == Projection::Orthographic);
    gl_.glProgramUniform1i(id, uniforms_.quads, quads);
    gl_.glProgramUniform1f(id, uniforms_.maxPointSize, maxPointSize_);
    setSampleUniforms();

    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_LESS);
    gl_.glDepthMask(GL_TRUE);
    gl_.glDisable(GL_BLEND);
    gl_.glEnable(GL_PROGRAM_POINT_SIZE);
    if (culling_ && cells_.cells().size() > 1 && n == cells_.order().size()) {
        drawCulled(camera, offset, quads);
    } else {
        if (quads) {
            gl_.glBindVertexArray(quadArray_);
            gl_.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
        } else {
            gl_.glBindVertexArray(pointArray_);
            gl_.glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
        }
        statistics_ = {1, 1, n};
    }
    gl_.glBindVertexArray(0);
    gl_.glUseProgram(0);
}

void SphereRenderer::drawCells(std::span<const std::uint32_t> cells, bool quads) {
    if (cells.empty())
        return;
    const std::vector<SphereCells::Cell>& all = cells_.cells();
    if (quads) {
        gl_.glBindVertexArray(quadArray_);
        for (const std::uint32_t c : cells)
            gl_.glDrawArraysInstancedBaseInstance(GL_TRIANGLE_STRIP, 0, 4,
                                                  static_cast<GLsizei>(all[c].count), all[c].first);
        return;
    }
    std::vector<GLint> firsts;
    std::vector<GLsizei> counts;
    for (const std::uint32_t c : cells) {
        firsts.push_back(static_cast<GLint>(all[c].first));
        counts.push_back(static_cast<GLsizei>(all[c].count));
    }
    gl_.glBindVertexArray(pointArray_);
    gl_.glMultiDrawArrays(GL_POINTS, firsts.data(), counts.data(),
                          static_cast<GLsizei>(cells.size()));
}

void SphereRenderer::drawCulled(const Camera& camera, const glm::dvec3& offset, bool quads) {
    const std::vector<SphereCells::Cell>& cells = cells_.cells();
    // Boxes cut by the near plane cannot answer a query (their front is clipped away):
    // such cells are always drawn.
    const glm::dvec3 eye = camera.eye(), forward = camera.forward();
    const double nearEnough = 1.001 * camera.nearPlane();
    const auto nearEye = [&](const SphereCells::Cell& cell) {
        double depth = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 corner(i & 1 ? cell.high.x : cell.low.x,
                                    i & 2 ? cell.high.y : cell.low.y,
                                    i & 4 ? cell.high.z : cell.low.z);
            depth = std::min(depth, glm::dot(corner + offset - eye, forward));
        }
        return depth < nearEnough;
    };
    const auto depthOf = [&](const SphereCells::Cell& cell) {
        return glm::dot(0.5 * glm::dvec3(cell.low + cell.high) + offset - eye, forward);
    };
    // Without cells seen before (the first frame, a new grid) the nearest quarter of the
    // cells' depth range stands in: on dense data they hide most of the rest.
    const bool cold = std::none_of(cells.begin(), cells.end(), [&](const SphereCells::Cell& c) {
        return visibleCells_[c.id] != 0;
    });
    double seedDepth = -std::numeric_limits<double>::infinity();
    if (cold) {
        double nearest = std::numeric_limits<double>::infinity();
        double farthest = -nearest;
        for (const SphereCells::Cell& cell : cells) {
            nearest = std::min(nearest, depthOf(cell));
            farthest = std::max(farthest, depthOf(cell));
        }
        seedDepth = nearest + 0.25 * (farthest - nearest);
    }
    std::vector<char> near(cells.size(), 0), drawn(cells.size(), 0);
    std::vector<std::uint32_t> first;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        near[c] = nearEye(cells[c]);
        if (visibleCells_[cells[c].id] || near[c] || depthOf(cells[c]) <= seedDepth) {
            drawn[c] = 1;
            first.push_back(c);
        }
    }
    // 1. What was seen last frame (or the seed), fully shaded: most of this frame's occluders.
    drawCells(first, quads);

    // 2. Every cell's box against that depth, writing nothing.
    const glm::mat4 mvp(camera.projectionMatrix() * camera.viewMatrix() *
                        glm::translate(glm::dmat4(1.0), offset));
    const GLuint boxId = cellBoxProgram_->programId();
    gl_.glUseProgram(boxId);
    gl_.glProgramUniformMatrix4fv(boxId, cellBoxUniforms_.modelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(mvp));
    gl_.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl_.glDepthMask(GL_FALSE);
    gl_.glDepthFunc(GL_LEQUAL); // a box face may touch a sphere: still counts as seen
    // Only the faces towards the eye (wound counter-clockwise seen from outside): the back
    // faces lie behind them and cannot pass where the front ones fail.
    gl_.glEnable(GL_CULL_FACE);
    gl_.glCullFace(GL_BACK);
    gl_.glFrontFace(GL_CCW);
    gl_.glBindVertexArray(pointArray_); // any VAO: the box shader reads no attributes
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        gl_.glProgramUniform3fv(boxId, cellBoxUniforms_.low, 1, glm::value_ptr(cells[c].low));
        gl_.glProgramUniform3fv(boxId, cellBoxUniforms_.high, 1, glm::value_ptr(cells[c].high));
        gl_.glBeginQuery(GL_ANY_SAMPLES_PASSED, queries_[c]);
        gl_.glDrawArrays(GL_TRIANGLES, 0, 36);
        gl_.glEndQuery(GL_ANY_SAMPLES_PASSED);
    }
    gl_.glDisable(GL_CULL_FACE);
    gl_.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl_.glDepthMask(GL_TRUE);
    gl_.glDepthFunc(GL_LESS);

    // 3. The cells that came into view.
    std::vector<std::uint32_t> second;
    std::size_t spheres = 0;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        GLuint seen = 0;
        gl_.glGetQueryObjectuiv(queries_[c], GL_QUERY_RESULT, &seen);
        // A cell drawn but hidden now is dropped next frame.
        visibleCells_[cells[c].id] = seen != 0 || near[c];
        if (seen != 0 && !drawn[c]) {
            second.push_back(c);
            drawn[c] = 1;
        }
        if (drawn[c])
            spheres += cells[c].count;
    }
    gl_.glUseProgram(program_->programId());
    drawCells(second, quads);
    statistics_ = {cells.size(), first.size() + second.size(), spheres};
}

} // namespace coalesce::views::render
