#include "views/render/InstancedGlyphs.h"

#include "views/Camera.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace coalesce::views::render {
namespace {

constexpr GLuint kInstanceBinding = 0;

} // namespace

InstancedGlyphs::InstancedGlyphs(QOpenGLFunctions_4_5_Core& gl, const QString& vertexResource,
                                 const QString& fragmentResource,
                                 std::span<const InstanceAttribute> attributes,
                                 std::size_t recordBytes, SurfaceOutput output)
    : gl_(gl), recordBytes_(recordBytes), output_(output) {
    program_ = buildShaderProgram({vertexResource, {QStringLiteral(":/shaders/glyph_bound.glsl")}},
                                  {fragmentResource,
                                   {QStringLiteral(":/shaders/lighting.glsl"),
                                    QStringLiteral(":/shaders/glyph_surface.glsl")}},
                                  output == SurfaceOutput::CoverageOfDrawn
                                      ? QStringList{QStringLiteral("UNLIT_COVERAGE")}
                                      : QStringList{});
    const GLuint id = program_->programId();
    uniforms_ = {gl_.glGetUniformLocation(id, "modelView"),
                 gl_.glGetUniformLocation(id, "projection"),
                 gl_.glGetUniformLocation(id, "viewportSize"),
                 gl_.glGetUniformLocation(id, "orthographic"),
                 gl_.glGetUniformLocation(id, "sampleCount"),
                 gl_.glGetUniformLocation(id, "sampleOffsets")};

    gl_.glCreateBuffers(1, &buffer_);
    gl_.glCreateVertexArrays(1, &vertexArray_);
    gl_.glVertexArrayVertexBuffer(vertexArray_, kInstanceBinding, buffer_, 0,
                                  static_cast<GLsizei>(recordBytes_));
    gl_.glVertexArrayBindingDivisor(vertexArray_, kInstanceBinding, 1);
    for (const InstanceAttribute& a : attributes) {
        gl_.glEnableVertexArrayAttrib(vertexArray_, a.location);
        gl_.glVertexArrayAttribFormat(vertexArray_, a.location, a.components, a.type,
                                      a.normalised ? GL_TRUE : GL_FALSE, a.offset);
        gl_.glVertexArrayAttribBinding(vertexArray_, a.location, kInstanceBinding);
    }
}

InstancedGlyphs::~InstancedGlyphs() {
    gl_.glDeleteVertexArrays(1, &vertexArray_);
    gl_.glDeleteBuffers(1, &buffer_);
}

void InstancedGlyphs::setInstances(const void* records, std::size_t count) {
    const auto bytes = static_cast<GLsizeiptr>(count * recordBytes_);
    if (count > capacity_) {
        gl_.glNamedBufferData(buffer_, bytes, records, GL_DYNAMIC_DRAW);
        capacity_ = count;
    } else if (count > 0) {
        gl_.glNamedBufferSubData(buffer_, 0, bytes, records);
    }
    count_ = count;
}

void InstancedGlyphs::draw(const Camera& camera, const glm::dvec3& offset,
                           const DepthCueing& cueing, const OcclusionTexture* occlusion) {
    if (count_ == 0)
        return;
    const glm::dmat4 dataToEye = camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const glm::mat4 modelView(dataToEye);
    const glm::mat4 projection(camera.projectionMatrix());
    const GLuint id = program_->programId();
    gl_.glUseProgram(id);
    gl_.glProgramUniformMatrix4fv(id, uniforms_.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
    gl_.glProgramUniformMatrix4fv(id, uniforms_.projection, 1, GL_FALSE,
                                  glm::value_ptr(projection));
    const PixelRect target = camera.renderedRect(); // the viewport, or a tile of an image
    gl_.glProgramUniform2f(id, uniforms_.viewportSize, float(target.width), float(target.height));
    gl_.glProgramUniform1i(id, uniforms_.orthographic,
                           camera.projection() == Projection::Orthographic);
    setDepthCueingUniforms(gl_, id, cueing);
    if (occlusion)
        occlusion->apply(id, dataToEye);
    else
        gl_.glProgramUniform1i(id, gl_.glGetUniformLocation(id, "ambientOcclusion"), 0);
    const FramebufferSamples samples = framebufferSamples(gl_);
    gl_.glProgramUniform1i(id, uniforms_.sampleCount, samples.count);
    if (samples.count > 1)
        gl_.glProgramUniform2fv(id, uniforms_.sampleOffsets, samples.count,
                                glm::value_ptr(samples.offsets[0]));

    const bool coverage = output_ == SurfaceOutput::CoverageOfDrawn;
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(coverage ? GL_LEQUAL : GL_LESS);
    gl_.glDepthMask(coverage ? GL_FALSE : GL_TRUE);
    gl_.glDisable(GL_BLEND);
    gl_.glBindVertexArray(vertexArray_);
    gl_.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(count_));
    if (occlusion)
        occlusion->unbind();
    gl_.glBindVertexArray(0);
    gl_.glUseProgram(0);
}

FramebufferSamples framebufferSamples(QOpenGLFunctions_4_5_Core& gl) {
    FramebufferSamples samples;
    gl.glGetIntegerv(GL_SAMPLES, &samples.count);
    samples.count = std::clamp(samples.count, 0, FramebufferSamples::kMax);
    for (GLint i = 0; i < samples.count; ++i) {
        gl.glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i),
                              glm::value_ptr(samples.offsets[i]));
        samples.offsets[i] -= glm::vec2(0.5f);
    }
    return samples;
}

std::uint32_t packRgba8(const glm::vec3& colour, float gloss) {
    const auto byte = [](float v) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    const std::uint8_t bytes[4] = {byte(colour.r), byte(colour.g), byte(colour.b), byte(gloss)};
    std::uint32_t packed;
    std::memcpy(&packed, bytes, sizeof packed);
    return packed;
}

} // namespace coalesce::views::render
