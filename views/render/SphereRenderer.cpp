#include "views/render/SphereRenderer.h"

#include "views/Camera.h"
#include "views/render/BoxFootprint.h"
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
// shaders/occluderdepth.comp's bindings and work group size
constexpr GLuint kOccluderSpheres = 0;
constexpr GLuint kOccluderCells = 1;
constexpr GLuint kOccluderDepthImage = 0;
constexpr GLuint kOccluderGroupSize = 64;
constexpr GLuint kMaxGroupsPerRow = 65535;
// Culling cells: measured on 10^6 random spheres in a cube (llvmpipe), 256 spheres and at
// most 24 cells per axis drew the fewest spheres for the least query cost (512 / 16 and
// 128 / 32 were 1-20 % slower, finer grids far slower: a query costs about a box of work).
constexpr std::size_t kSpheresPerCell = 256;
constexpr int kMaxCellsPerAxis = 24;
// Cells are tested against the pyramid's finest level at most this many texels wide and
// high (level 1, 640 × 360, at 1280 × 720): coarser levels keep the farthest of a rough
// front over too many pixels and prove too few cells hidden.
constexpr int kCellTestTexels = 1024;

// sphere.vert and sphere.frag as the variant `defines` name (see sphere.frag).
const QString kSphereView = QStringLiteral(":/shaders/sphere_view.glsl");

std::unique_ptr<QOpenGLShaderProgram> buildSphereProgram(const QStringList& defines) {
    return buildShaderProgram(ShaderStage(QStringLiteral(":/shaders/sphere.vert"), {kSphereView}),
                              ShaderStage(QStringLiteral(":/shaders/sphere.frag"),
                                          {kSphereView, QStringLiteral(":/shaders/lighting.glsl")}),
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
    occluderProgram_ =
        buildComputeProgram({QStringLiteral(":/shaders/occluderdepth.comp"), {kSphereView}});
    occluderUniforms_ = lookUpUniforms(gl_, occluderProgram_->programId());
    occluderCellCount_ = gl_.glGetUniformLocation(occluderProgram_->programId(), "cellCount");
    occluderSphereCount_ = gl_.glGetUniformLocation(occluderProgram_->programId(), "sphereCount");
    gl_.glCreateBuffers(1, &occluderCellBuffer_);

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
    gl_.glDeleteBuffers(1, &occluderCellBuffer_);
    gl_.glDeleteQueries(1, &shadedQuery_);
    const GLuint arrays[2] = {pointArray_, quadArray_};
    gl_.glDeleteVertexArrays(2, arrays);
}

void SphereRenderer::setSpheres(std::span<const glm::vec4> centreRadius) {
    const glm::ivec3 dimensions = cells_.dimensions();
    cells_ = SphereCells(centreRadius, kSpheresPerCell, kMaxCellsPerAxis);
    // Cells keep what was seen of them while the grid stays (playback, small motions).
    const std::size_t gridCells =
        std::size_t(cells_.dimensions().x) * cells_.dimensions().y * cells_.dimensions().z;
    if (cells_.dimensions() != dimensions || visibleCells_.size() != gridCells)
        visibleCells_.assign(gridCells, 0);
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
    // format asks for samples.
    const FramebufferSamples samples = framebufferSamples(gl_);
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
    // Sparse subsamples (level of detail) too: their spheres grow to keep the density, so
    // as many layers of them overlap, and culling still spares most of their fragments.
    const bool cull = culling_ && cells_.cells().size() > 1 && n == cells_.order().size();
    if (cull) {
        drawCulled(camera, offset, quads);
    } else {
        gl_.glUseProgram(program_->programId());
        statistics_ = {1, 1, n, 0, {}, {}};
        beginCountingShaded();
        const bool subsample = detailFraction_ < 1.0 && n == cells_.order().size();
        if (subsample) {
            std::vector<std::uint32_t> all(cells_.cells().size());
            std::iota(all.begin(), all.end(), 0u);
            drawCells(all, quads);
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

void SphereRenderer::drawCells(std::span<const std::uint32_t> cells, bool quads) {
    if (cells.empty())
        return;
    const std::vector<SphereCells::Cell>& all = cells_.cells();
    gl_.glBindVertexArray(quads ? quadArray_ : pointArray_);
    if (quads) {
        for (const std::uint32_t c : cells)
            gl_.glDrawArraysInstancedBaseInstance(
                GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(drawnOf(all[c].count)), all[c].first);
        return;
    }
    std::vector<GLint> firsts;
    std::vector<GLsizei> counts;
    firsts.reserve(cells.size());
    counts.reserve(cells.size());
    for (const std::uint32_t c : cells) {
        firsts.push_back(static_cast<GLint>(all[c].first));
        counts.push_back(static_cast<GLsizei>(drawnOf(all[c].count)));
    }
    gl_.glMultiDrawArrays(GL_POINTS, firsts.data(), counts.data(),
                          static_cast<GLsizei>(cells.size()));
}

void SphereRenderer::buildOccluderPyramid(const Camera& camera, const glm::dvec3& offset,
                                          std::span<const std::uint32_t> cells) {
    const std::vector<SphereCells::Cell>& all = cells_.cells();
    // Per cell its first sphere, their count and the invocation of the first: one per
    // sphere, whatever the cells hold (a sparse subsample has one or two per cell).
    std::vector<glm::uvec4> spheres;
    spheres.reserve(cells.size());
    std::uint32_t invocations = 0;
    for (const std::uint32_t c : cells) {
        const std::uint32_t count = drawnOf(all[c].count);
        spheres.emplace_back(all[c].first, count, invocations, 0u);
        invocations += count;
    }
    const PixelRect rendered = camera.renderedRect();
    if (!pyramid_)
        pyramid_ = std::make_unique<DepthPyramid>(gl_);
    pyramid_->beginOccluders(rendered.width, rendered.height, kOccluderDepthImage);
    if (!spheres.empty()) {
        gl_.glNamedBufferData(occluderCellBuffer_, GLsizeiptr(spheres.size() * sizeof(glm::uvec4)),
                              spheres.data(), GL_STREAM_DRAW);
        const GLuint id = occluderProgram_->programId();
        setViewUniforms(id, occluderUniforms_, camera, offset, false);
        sphereStream_.bindStorage(kOccluderSpheres);
        gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kOccluderCells, occluderCellBuffer_);
        gl_.glUseProgram(id);
        gl_.glProgramUniform1ui(id, occluderCellCount_, GLuint(spheres.size()));
        gl_.glProgramUniform1ui(id, occluderSphereCount_, invocations);
        // Groups in rows: one row holds at most 65,535 (the least GL guarantees), 4·10^6
        // spheres at 64 a group.
        const GLuint groups = (invocations + kOccluderGroupSize - 1) / kOccluderGroupSize;
        const GLuint perRow = std::min<GLuint>(groups, kMaxGroupsPerRow);
        gl_.glDispatchCompute(perRow, (groups + perRow - 1) / perRow, 1);
        gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kOccluderSpheres, 0);
        gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kOccluderCells, 0);
    }
    pyramid_->build();
}

void SphereRenderer::drawCulled(const Camera& camera, const glm::dvec3& offset, bool quads) {
    const std::vector<SphereCells::Cell>& cells = cells_.cells();
    const glm::dmat4 modelViewProjection =
        camera.projectionMatrix() * camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const PixelRect rendered = camera.renderedRect();
    const glm::dvec2 viewportSize(rendered.width, rendered.height);
    // Cells reaching in front of the near plane (no footprint) skip the rectangle test, and
    // are always occluders: of their spheres, those the near plane leaves whole claim what
    // they cover.
    std::vector<std::optional<BoxFootprint>> footprints;
    footprints.reserve(cells.size());
    for (const SphereCells::Cell& cell : cells) {
        std::optional<BoxFootprint> f =
            boxFootprint(cell.low, cell.high, modelViewProjection, viewportSize);
        footprints.push_back(f && f->nearestDepth > 0.0 ? f : std::nullopt);
    }
    // Without cells seen before (the first frame, a new grid, everything out of view) every
    // cell is an occluder: writing occluders costs far less than drawing what a partial
    // guess would leave unculled.
    const bool cold = std::none_of(cells.begin(), cells.end(), [&](const SphereCells::Cell& c) {
        return visibleCells_[c.id] != 0;
    });
    std::vector<std::uint32_t> occluders;
    std::size_t occluderSpheres = 0;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        if (cold || visibleCells_[cells[c].id] || !footprints[c]) {
            occluders.push_back(c);
            occluderSpheres += drawnOf(cells[c].count);
        }
    }
    std::int64_t since = 0;
    stageMilliseconds(since);
    Statistics::StageTimes& times = statistics_.milliseconds;

    // 1. What was seen last frame (or the seed) as occluders, their depth pyramid, and
    // every cell's box rectangle against a fine level of it.
    buildOccluderPyramid(camera, offset, occluders);
    times.occluders = stageMilliseconds(since);
    const DepthPyramidLevel fine = pyramid_->readLevel(kCellTestTexels);
    // The rectangle test is cheap but coarse (a box seen obliquely fills a fraction of its
    // rectangle, at its nearest depth throughout): what it leaves, the box test decides.
    std::vector<std::uint32_t> unproven;
    for (std::uint32_t c = 0; c < cells.size(); ++c) {
        visibleCells_[cells[c].id] = 0; // until this frame's tests say otherwise
        const std::optional<BoxFootprint>& f = footprints[c];
        if (!f || !fine.hides(f->low, f->high, f->nearestDepth))
            unproven.push_back(c);
    }
    if (!boxTest_)
        boxTest_ = std::make_unique<CellBoxTest>(gl_);
    const std::vector<std::uint32_t> candidates =
        boxTest_->seen(*pyramid_, camera, offset, cells, unproven);
    // The cells not proven hidden are the next frame's occluders: they hold everything that
    // shows, and hidden ones among them claim only what lies behind the front anyway.
    std::size_t spheres = 0;
    for (const std::uint32_t c : candidates) {
        spheres += drawnOf(cells[c].count);
        visibleCells_[cells[c].id] = 1;
    }
    times.cells = stageMilliseconds(since);

    // 2. Those cells, sphere by sphere against the pyramid.
    const GLuint id = program_->programId();
    gl_.glUseProgram(id);
    gl_.glProgramUniform1i(id, uniforms_.hzbTest, 1);
    gl_.glBindTextureUnit(kPyramidUnit, pyramid_->pyramidTexture());
    beginCountingShaded();
    drawCells(candidates, quads);
    endCountingShaded(quads);
    gl_.glBindTextureUnit(kPyramidUnit, 0);
    gl_.glProgramUniform1i(id, uniforms_.hzbTest, 0);
    times.shading = stageMilliseconds(since);
    statistics_.cells = cells.size();
    statistics_.cellsDrawn = candidates.size();
    statistics_.spheresDrawn = spheres;
    statistics_.occluderSpheres = occluderSpheres;
}

} // namespace coalesce::views::render
