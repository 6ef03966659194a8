#include "views/render/SphereRenderer.h"

#include "views/Camera.h"
#include "views/render/InstancedGlyphs.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>
#include <numeric>

namespace coalesce::views::render {
namespace {

constexpr GLuint kSphereBinding = 0;
constexpr GLuint kColourBinding = 1;
constexpr GLuint kPyramidUnit = 0; // sphere.vert's hzb sampler binding
// Culling cells: measured on 10^6 random spheres in a cube (llvmpipe), 256 spheres and at
// most 24 cells per axis drew the fewest spheres for the least query cost (512 / 16 and
// 128 / 32 were 1-20 % slower, finer grids far slower: a query costs about a box of work).
constexpr std::size_t kSpheresPerCell = 256;
constexpr int kMaxCellsPerAxis = 24;
// Below this many drawn spheres per cell on average, culling costs more than it saves.
constexpr double kMinSpheresPerCulledCell = 32.0;
// Cells are tested against the pyramid's finest level at most this many texels wide and
// high (640 × 360 at 1280 × 720): coarser levels keep the farthest of a rough front over
// too many pixels and prove too few cells hidden.
constexpr int kCellTestTexels = 1024;

// sphere.vert and sphere.frag as the variant `defines` name (see sphere.frag).
std::unique_ptr<QOpenGLShaderProgram> buildSphereProgram(const QStringList& defines) {
    return buildShaderProgram(QStringLiteral(":/shaders/sphere.vert"),
                              ShaderStage(QStringLiteral(":/shaders/sphere.frag"),
                                          {QStringLiteral(":/shaders/lighting.glsl")}),
                              defines);
}

} // namespace

SphereRenderer::Uniforms SphereRenderer::lookUpUniforms(QOpenGLFunctions_4_5_Core& gl,
                                                        GLuint program) {
    return {gl.glGetUniformLocation(program, "modelView"),
            gl.glGetUniformLocation(program, "projection"),
            gl.glGetUniformLocation(program, "viewportSize"),
            gl.glGetUniformLocation(program, "orthographic"),
            gl.glGetUniformLocation(program, "quads"),
            gl.glGetUniformLocation(program, "maxPointSize"),
            gl.glGetUniformLocation(program, "sampleCount"),
            gl.glGetUniformLocation(program, "sampleOffsets"),
            gl.glGetUniformLocation(program, "radiusScale"),
            gl.glGetUniformLocation(program, "hzbTest"),
            gl.glGetUniformLocation(program, "ambientOcclusion")};
}

SphereRenderer::SphereRenderer(QOpenGLFunctions_4_5_Core& gl, Output output)
    : gl_(gl), output_(output), sphereStream_(gl, sizeof(glm::vec4)),
      colourStream_(gl, sizeof(std::uint32_t)) {
    outputProgram_ = buildSphereProgram(output == Output::CoverageOfDrawn
                                            ? QStringList{QStringLiteral("UNLIT_COVERAGE")}
                                            : QStringList{});
    program_ = outputProgram_.get();
    uniforms_ = lookUpUniforms(gl_, program_->programId());
    occluderProgram_ = buildSphereProgram({QStringLiteral("OCCLUDER_DEPTH")});
    occluderUniforms_ = lookUpUniforms(gl_, occluderProgram_->programId());

    cellBoxProgram_ = buildShaderProgram(QStringLiteral(":/shaders/cellbox.vert"),
                                         QStringLiteral(":/shaders/cellbox.frag"));
    const GLuint boxId = cellBoxProgram_->programId();
    cellBoxUniforms_ = {gl_.glGetUniformLocation(boxId, "modelViewProjection"),
                        gl_.glGetUniformLocation(boxId, "low"),
                        gl_.glGetUniformLocation(boxId, "high")};

    GLfloat range[2] = {1.0f, 1.0f};
    gl_.glGetFloatv(GL_POINT_SIZE_RANGE, range);
    maxPointSize_ = range[1];

    gl_.glGenQueries(1, &shadedQuery_);
    GLuint arrays[2];
    gl_.glCreateVertexArrays(2, arrays);
    pointArray_ = arrays[0];
    quadArray_ = arrays[1];
    for (const GLuint vao : arrays) {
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
    if (!boxQueries_.empty())
        gl_.glDeleteQueries(static_cast<GLsizei>(boxQueries_.size()), boxQueries_.data());
    gl_.glDeleteQueries(1, &shadedQuery_);
    if (!queries_.empty())
        gl_.glDeleteQueries(static_cast<GLsizei>(queries_.size()), queries_.data());
    const GLuint arrays[2] = {pointArray_, quadArray_};
    gl_.glDeleteVertexArrays(2, arrays);
}

void SphereRenderer::setSpheres(std::span<const glm::vec4> centreRadius) {
    const glm::ivec3 dimensions = cells_.dimensions();
    cells_ = SphereCells(centreRadius, kSpheresPerCell, kMaxCellsPerAxis);
    // Cells keep what was seen of them while the grid stays (playback, small motions).
    const std::size_t gridCells =
        std::size_t(cells_.dimensions().x) * cells_.dimensions().y * cells_.dimensions().z;
    if (cells_.dimensions() != dimensions || visibleCells_.size() != gridCells) {
        resolveVisibleCells(); // the queries must end before they are reused
        visibleCells_.assign(gridCells, 0);
    }
    // Written in cell order straight into the mapped buffer.
    auto* ordered = static_cast<glm::vec4*>(sphereStream_.beginWrite(centreRadius.size()));
    for (std::size_t k = 0; k < centreRadius.size(); ++k)
        ordered[k] = centreRadius[cells_.order()[k]];
    sphereStream_.commit(vertexArrays(), kSphereBinding);
    // The new order applies to the colours too.
    if (colours_.size() == centreRadius.size())
        uploadColours();
}

void SphereRenderer::setGBufferOutput(bool on) {
    if (on && !gBufferProgram_)
        gBufferProgram_ = buildSphereProgram({QStringLiteral("GBUFFER")});
    QOpenGLShaderProgram* const program = on ? gBufferProgram_.get() : outputProgram_.get();
    if (program == program_)
        return;
    program_ = program;
    uniforms_ = lookUpUniforms(gl_, program_->programId());
}

void SphereRenderer::setDetail(double fraction) {
    detailFraction_ = std::isfinite(fraction) ? std::clamp(fraction, 1e-6, 1.0) : 1.0;
}

float SphereRenderer::radiusScale() const {
    return float(std::cbrt(1.0 / detailFraction_));
}

std::uint32_t SphereRenderer::drawnOf(std::uint32_t count) const {
    if (detailFraction_ >= 1.0)
        return count;
    return std::max<std::uint32_t>(1, std::uint32_t(std::ceil(double(count) * detailFraction_)));
}

void SphereRenderer::setColours(std::span<const std::uint32_t> rgba) {
    colours_.assign(rgba.begin(), rgba.end());
    uploadColours();
}

void SphereRenderer::uploadColours() {
    const std::vector<std::uint32_t>& order = cells_.order();
    auto* ordered = static_cast<std::uint32_t*>(colourStream_.beginWrite(colours_.size()));
    // With spheres of another count (they come next), as given: draw() uses the common prefix.
    const bool reorder = order.size() == colours_.size();
    for (std::size_t k = 0; k < colours_.size(); ++k)
        ordered[k] = colours_[reorder ? order[k] : k];
    colourStream_.commit(vertexArrays(), kColourBinding);
}

bool SphereRenderer::mayExceedPointSize(const Camera& camera, const glm::dvec3& offset) const {
    const double r = cells_.maxRadius() * radiusScale();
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
    // format asks for samples. Occluders cover the samples the view's spheres cover.
    const FramebufferSamples samples = framebufferSamples(gl_);
    sampleCount_ = samples.count;
    for (const auto& [program, uniforms] :
         {std::pair{program_->programId(), uniforms_},
          std::pair{occluderProgram_->programId(), occluderUniforms_}}) {
        gl_.glProgramUniform1i(program, uniforms.sampleCount, samples.count);
        if (samples.count > 1)
            gl_.glProgramUniform2fv(program, uniforms.sampleOffsets, samples.count,
                                    glm::value_ptr(samples.offsets[0]));
    }
}

void SphereRenderer::setViewUniforms(GLuint program, const Uniforms& uniforms, const Camera& camera,
                                     const glm::dvec3& offset, bool quads) {
    const glm::dmat4 modelView = camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const glm::mat4 mv(modelView);
    const glm::mat4 p(camera.projectionMatrix());
    gl_.glProgramUniformMatrix4fv(program, uniforms.modelView, 1, GL_FALSE, glm::value_ptr(mv));
    gl_.glProgramUniformMatrix4fv(program, uniforms.projection, 1, GL_FALSE, glm::value_ptr(p));
    // The pixels rendered: the viewport, or the tile of a larger image being drawn.
    const PixelRect target = camera.renderedRect();
    gl_.glProgramUniform2f(program, uniforms.viewportSize, float(target.width),
                           float(target.height));
    gl_.glProgramUniform1i(program, uniforms.orthographic,
                           camera.projection() == Projection::Orthographic);
    gl_.glProgramUniform1i(program, uniforms.quads, quads);
    gl_.glProgramUniform1f(program, uniforms.maxPointSize, maxPointSize_);
    gl_.glProgramUniform1f(program, uniforms.radiusScale, radiusScale());
    gl_.glProgramUniform1i(program, uniforms.hzbTest, 0);
    setDepthCueingUniforms(gl_, program, depthCueing_);
    if (occlusion_)
        occlusion_->apply(program, modelView);
    else
        gl_.glProgramUniform1i(program, uniforms.ambientOcclusion, 0);
}

void SphereRenderer::beginCountingShaded() {
    if (timeStages_)
        gl_.glBeginQuery(GL_CLIPPING_OUTPUT_PRIMITIVES, shadedQuery_);
}

void SphereRenderer::endCountingShaded(bool quads) {
    if (!timeStages_) {
        statistics_.spheresShaded.reset();
        return;
    }
    gl_.glEndQuery(GL_CLIPPING_OUTPUT_PRIMITIVES);
    GLuint64 primitives = 0;
    gl_.glGetQueryObjectui64v(shadedQuery_, GL_QUERY_RESULT, &primitives);
    // Culled spheres lie outside the clip volume; a quad is two triangles.
    statistics_.spheresShaded = std::size_t(quads ? primitives / 2 : primitives);
}

double SphereRenderer::stageMilliseconds(std::int64_t& since) {
    if (!timeStages_)
        return 0.0;
    gl_.glFinish();
    const std::int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now().time_since_epoch())
                                 .count();
    const double milliseconds = 1e-6 * double(now - since);
    since = now;
    return milliseconds;
}

void SphereRenderer::draw(const Camera& camera, const glm::dvec3& offset) {
    const std::size_t n = count();
    if (n == 0)
        return;
    const bool quads = mayExceedPointSize(camera, offset);
    setViewUniforms(program_->programId(), uniforms_, camera, offset, quads);
    setSampleUniforms();

    const bool coverage = output_ == Output::CoverageOfDrawn;
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(coverage ? GL_LEQUAL : GL_LESS);
    gl_.glDepthMask(coverage ? GL_FALSE : GL_TRUE);
    gl_.glDisable(GL_BLEND);
    gl_.glEnable(GL_PROGRAM_POINT_SIZE);
    std::int64_t since = 0;
    stageMilliseconds(since);
    // A sparse subsample (level of detail) is cheaper drawn whole: culling costs a draw
    // and a query per cell, whatever the cell holds.
    const bool cull = culling_ && cells_.cells().size() > 1 && n == cells_.order().size() &&
                      detailFraction_ * double(kSpheresPerCell) >= kMinSpheresPerCulledCell;
    if (cull) {
        setViewUniforms(occluderProgram_->programId(), occluderUniforms_, camera, offset, quads);
        drawCulled(camera, offset, quads);
    } else {
        gl_.glUseProgram(program_->programId());
        statistics_ = {1, 1, n, 0, {}, {}};
        beginCountingShaded();
        const bool subsample = detailFraction_ < 1.0 && n == cells_.order().size();
        if (subsample) {
            std::vector<std::uint32_t> all(cells_.cells().size());
            std::iota(all.begin(), all.end(), 0u);
            drawCells(all, quads, {});
            statistics_.spheresDrawn = 0;
            for (const SphereCells::Cell& cell : cells_.cells())
                statistics_.spheresDrawn += drawnOf(cell.count);
        } else if (quads) {
            gl_.glBindVertexArray(quadArray_);
            gl_.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(n));
        } else {
            gl_.glBindVertexArray(pointArray_);
            gl_.glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
        }
        endCountingShaded(quads);
        statistics_.milliseconds.shading = stageMilliseconds(since);
    }
    if (occlusion_)
        occlusion_->unbind();
    sphereStream_.fence();
    colourStream_.fence();
    gl_.glBindVertexArray(0);
    gl_.glUseProgram(0);
}

void SphereRenderer::drawCells(std::span<const std::uint32_t> cells, bool quads,
                               std::span<const GLuint> queries) {
    if (cells.empty())
        return;
    const std::vector<SphereCells::Cell>& all = cells_.cells();
    gl_.glBindVertexArray(quads ? quadArray_ : pointArray_);
    if (!quads && queries.empty()) {
        std::vector<GLint> firsts;
        std::vector<GLsizei> counts;
        for (const std::uint32_t c : cells) {
            firsts.push_back(static_cast<GLint>(all[c].first));
            counts.push_back(static_cast<GLsizei>(drawnOf(all[c].count)));
        }
        gl_.glMultiDrawArrays(GL_POINTS, firsts.data(), counts.data(),
                              static_cast<GLsizei>(cells.size()));
        return;
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const SphereCells::Cell& cell = all[cells[k]];
        if (!queries.empty())
            gl_.glBeginQuery(GL_ANY_SAMPLES_PASSED, queries[k]);
        if (quads)
            gl_.glDrawArraysInstancedBaseInstance(
                GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(drawnOf(cell.count)), cell.first);
        else
            gl_.glDrawArrays(GL_POINTS, static_cast<GLint>(cell.first),
                             static_cast<GLsizei>(drawnOf(cell.count)));
        if (!queries.empty())
            gl_.glEndQuery(GL_ANY_SAMPLES_PASSED);
    }
}

std::vector<std::uint32_t> SphereRenderer::queryBoxes(const Camera& camera,
                                                      const glm::dvec3& offset,
                                                      std::span<const std::uint32_t> cells) {
    const std::vector<SphereCells::Cell>& all = cells_.cells();
    if (boxQueries_.size() < cells.size()) {
        const std::size_t had = boxQueries_.size();
        boxQueries_.resize(cells.size());
        gl_.glGenQueries(static_cast<GLsizei>(boxQueries_.size() - had), boxQueries_.data() + had);
    }
    const glm::mat4 mvp(camera.projectionMatrix() * camera.viewMatrix() *
                        glm::translate(glm::dmat4(1.0), offset));
    const GLuint boxId = cellBoxProgram_->programId();
    gl_.glUseProgram(boxId);
    gl_.glProgramUniformMatrix4fv(boxId, cellBoxUniforms_.modelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(mvp));
    gl_.glDepthMask(GL_FALSE);
    gl_.glDepthFunc(GL_LEQUAL); // a box face may touch an occluder: still counts as seen
    // Only the faces towards the eye (wound counter-clockwise seen from outside): the back
    // faces lie behind them and cannot pass where the front ones fail.
    gl_.glEnable(GL_CULL_FACE);
    gl_.glCullFace(GL_BACK);
    gl_.glFrontFace(GL_CCW);
    gl_.glBindVertexArray(pointArray_); // any VAO: the box shader reads no attributes
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const SphereCells::Cell& cell = all[cells[k]];
        gl_.glProgramUniform3fv(boxId, cellBoxUniforms_.low, 1, glm::value_ptr(cell.low));
        gl_.glProgramUniform3fv(boxId, cellBoxUniforms_.high, 1, glm::value_ptr(cell.high));
        gl_.glBeginQuery(GL_ANY_SAMPLES_PASSED, boxQueries_[k]);
        gl_.glDrawArrays(GL_TRIANGLES, 0, 36);
        gl_.glEndQuery(GL_ANY_SAMPLES_PASSED);
    }
    gl_.glDisable(GL_CULL_FACE);
    gl_.glDepthMask(GL_TRUE);
    gl_.glDepthFunc(GL_LESS);
    std::vector<std::uint32_t> seen;
    for (std::size_t k = 0; k < cells.size(); ++k) {
        GLuint passed = 0;
        gl_.glGetQueryObjectuiv(boxQueries_[k], GL_QUERY_RESULT, &passed);
        if (passed != 0)
            seen.push_back(cells[k]);
    }
    return seen;
}

void SphereRenderer::resolveVisibleCells() {
    for (std::size_t k = 0; k < queriedCells_.size(); ++k) {
        GLuint passed = 0;
        gl_.glGetQueryObjectuiv(queries_[k], GL_QUERY_RESULT, &passed);
        visibleCells_[queriedCells_[k]] = passed != 0;
    }
    queriedCells_.clear();
}

void SphereRenderer::drawCulled(const Camera& camera, const glm::dvec3& offset, bool quads) {
    resolveVisibleCells();
    const std::vector<SphereCells::Cell>& cells = cells_.cells();
    const glm::dmat4 modelViewProjection =
        camera.projectionMatrix() * camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const PixelRect rendered = camera.renderedRect();
    const glm::dvec2 viewportSize(rendered.width, rendered.height);
    // Window rectangle and nearest window depth of a cell's box; nullopt when the box
    // reaches the eye plane, where its projection is unbounded.
    struct Footprint {
        glm::dvec2 low, high;
        double nearestDepth;
    };
    const auto footprint = [&](const SphereCells::Cell& cell) -> std::optional<Footprint> {
        Footprint f{glm::dvec2(std::numeric_limits<double>::infinity()),
                    glm::dvec2(-std::numeric_limits<double>::infinity()),
                    std::numeric_limits<double>::infinity()};
        for (int i = 0; i < 8; ++i) {
            const glm::dvec4 clip =
                modelViewProjection * glm::dvec4(i & 1 ? cell.high.x : cell.low.x,
                                                 i & 2 ? cell.high.y : cell.low.y,
                                                 i & 4 ? cell.high.z : cell.low.z, 1.0);
            if (!(clip.w > 0.0))
                return std::nullopt;
            const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
            const glm::dvec2 window = (0.5 * glm::dvec2(ndc) + 0.5) * viewportSize;
            f.low = glm::min(f.low, window);
            f.high = glm::max(f.high, window);
            f.nearestDepth = std::min(f.nearestDepth, 0.5 * ndc.z + 0.5);
        }
        return f;
    };
    // Cells in front of the near plane, even in part, are always drawn: their spheres may
    // be cut open there, and occluders do not stand for what the cut reveals.
    std::vector<std::optional<Footprint>> footprints;
    footprints.reserve(cells.size());
    for (const SphereCells::Cell& cell : cells) {
        std::optional<Footprint> f = footprint(cell);
        footprints.push_back(f && f->nearestDepth > 0.0 ? f : std::nullopt);
    }
    // Without cells seen before (the first frame, a new grid, everything out of view) the
    // nearest quarter of the cells' depth range stands in: on dense data they hide most
    // of the rest.
    const bool cold = std::none_of(cells.begin(), cells.end(), [&](const SphereCells::Cell& c) {
        return visibleCells_[c.id] != 0;
    });
    const glm::dvec3 eye = camera.eye(), forward = camera.forward();
    const auto depthOf = [&](const SphereCells::Cell& cell) {
        return glm::dot(0.5 * glm::dvec3(cell.low + cell.high) + offset - eye, forward);
    };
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
    std::vector<std::uint32_t> occluders;
    std::size_t occluderSpheres = 0;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        if (visibleCells_[cells[c].id] || !footprints[c] || depthOf(cells[c]) <= seedDepth) {
            occluders.push_back(c);
            occluderSpheres += drawnOf(cells[c].count);
        }
    }
    GLint target = 0;
    gl_.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
    GLint viewport[4] = {};
    gl_.glGetIntegerv(GL_VIEWPORT, viewport);
    if (!pyramid_)
        pyramid_ = std::make_unique<DepthPyramid>(gl_);
    std::int64_t since = 0;
    stageMilliseconds(since);
    Statistics::StageTimes& times = statistics_.milliseconds;

    // 1. What was seen last frame (or the seed) as occluders, their depth pyramid, and
    // every cell's box against a coarse level of it.
    pyramid_->beginOccluders(rendered.width, rendered.height, sampleCount_);
    gl_.glUseProgram(occluderProgram_->programId());
    drawCells(occluders, quads, {});
    times.occluders = stageMilliseconds(since);
    pyramid_->build();
    const DepthPyramidLevel coarse = pyramid_->readLevel(kCellTestTexels);
    times.pyramid = stageMilliseconds(since);
    // The rectangle test is cheap but coarse (a box seen obliquely fills a fraction of its
    // rectangle, at its nearest depth throughout): what it leaves, the box queries decide.
    std::vector<std::uint32_t> unproven, candidates;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        visibleCells_[cells[c].id] = 0; // until this frame's queries say otherwise
        const std::optional<Footprint>& f = footprints[c];
        if (!f)
            candidates.push_back(c);
        else if (!coarse.hides(f->low, f->high, f->nearestDepth))
            unproven.push_back(c);
    }
    const std::vector<std::uint32_t> seen = queryBoxes(camera, offset, unproven);
    candidates.insert(candidates.end(), seen.begin(), seen.end());
    std::size_t spheres = 0;
    for (const std::uint32_t c : candidates)
        spheres += drawnOf(cells[c].count);
    times.cells = stageMilliseconds(since);

    // 2. Those cells, sphere by sphere against the pyramid, each in an occlusion query
    // that tells the next frame which cells showed anything.
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(target));
    gl_.glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    const GLuint id = program_->programId();
    gl_.glUseProgram(id);
    gl_.glProgramUniform1i(id, uniforms_.hzbTest, 1);
    gl_.glBindTextureUnit(kPyramidUnit, pyramid_->pyramidTexture());
    if (queries_.size() < candidates.size()) {
        const std::size_t had = queries_.size();
        queries_.resize(candidates.size());
        gl_.glGenQueries(static_cast<GLsizei>(queries_.size() - had), queries_.data() + had);
    }
    beginCountingShaded();
    drawCells(candidates, quads, std::span(queries_).first(candidates.size()));
    endCountingShaded(quads);
    for (const std::uint32_t c : candidates)
        queriedCells_.push_back(cells[c].id);
    gl_.glBindTextureUnit(kPyramidUnit, 0);
    gl_.glProgramUniform1i(id, uniforms_.hzbTest, 0);
    times.shading = stageMilliseconds(since);
    statistics_.cells = cells.size();
    statistics_.cellsDrawn = candidates.size();
    statistics_.spheresDrawn = spheres;
    statistics_.occluderSpheres = occluderSpheres;
}

} // namespace coalesce::views::render
