#include "views/render/BoxOutlineRenderer.h"

#include "views/Camera.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace coalesce::views::render {
namespace {

constexpr std::array<glm::vec4, 3> kAxisColours{{
    {0.93f, 0.36f, 0.33f, 1.0f}, // a
    {0.42f, 0.80f, 0.38f, 1.0f}, // b
    {0.36f, 0.56f, 0.96f, 1.0f}, // c
}};
constexpr glm::vec4 kNonPeriodicColour{0.55f, 0.55f, 0.58f, 1.0f};
constexpr glm::vec4 kPlainColour{0.78f, 0.79f, 0.82f, 1.0f};

} // namespace

BoxOutlineRenderer::BoxOutlineRenderer(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
    program_ = buildShaderProgram(QStringLiteral(":/shaders/box.vert"),
                                  QStringLiteral(":/shaders/box.frag"));
    const GLuint id = program_->programId();
    uniforms_ = {gl_.glGetUniformLocation(id, "modelViewProjection"),
                 gl_.glGetUniformLocation(id, "viewportSize"),
                 gl_.glGetUniformLocation(id, "widthPixels")};

    gl_.glCreateBuffers(1, &buffer_);
    gl_.glNamedBufferData(buffer_, sizeof(BoxEdge) * 12, nullptr, GL_DYNAMIC_DRAW);
    gl_.glCreateVertexArrays(1, &vertexArray_);
    gl_.glVertexArrayVertexBuffer(vertexArray_, 0, buffer_, 0, sizeof(BoxEdge));
    gl_.glVertexArrayBindingDivisor(vertexArray_, 0, 1);
    const GLuint offsets[3] = {offsetof(BoxEdge, start), offsetof(BoxEdge, end),
                               offsetof(BoxEdge, colour)};
    const GLint sizes[3] = {3, 3, 4};
    for (GLuint attribute = 0; attribute < 3; ++attribute) {
        gl_.glEnableVertexArrayAttrib(vertexArray_, attribute);
        gl_.glVertexArrayAttribFormat(vertexArray_, attribute, sizes[attribute], GL_FLOAT, GL_FALSE,
                                      offsets[attribute]);
        gl_.glVertexArrayAttribBinding(vertexArray_, attribute, 0);
    }
}

BoxOutlineRenderer::~BoxOutlineRenderer() {
    gl_.glDeleteVertexArrays(1, &vertexArray_);
    gl_.glDeleteBuffers(1, &buffer_);
}

std::array<BoxEdge, 12> BoxOutlineRenderer::edgesOf(const model::Box& box, const glm::dvec3& offset,
                                                    bool colouredByAxis) {
    const auto corners = box.corners(); // corner i = origin + Σ bit_k(i) · cell vector k
    std::array<BoxEdge, 12> edges;
    std::size_t next = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const glm::vec4 colour = !colouredByAxis      ? kPlainColour
                                 : box.periodic(axis) ? kAxisColours[axis]
                                                      : kNonPeriodicColour;
        for (int i = 0; i < 8; ++i)
            if (!(i & (1 << axis)))
                edges[next++] = {glm::vec3(corners[i] - offset),
                                 glm::vec3(corners[i | (1 << axis)] - offset), colour};
    }
    return edges;
}

void BoxOutlineRenderer::setBox(const model::Box& box, const glm::dvec3& offset,
                                bool colouredByAxis) {
    empty_ = box.isEmpty();
    if (empty_)
        return;
    const auto edges = edgesOf(box, offset, colouredByAxis);
    gl_.glNamedBufferSubData(buffer_, 0, sizeof(edges), edges.data());
}

void BoxOutlineRenderer::draw(const Camera& camera, const glm::dvec3& offset, float widthPixels) {
    if (empty_)
        return;
    const glm::mat4 mvp(camera.projectionMatrix() * camera.viewMatrix() *
                        glm::translate(glm::dmat4(1.0), offset));
    const GLuint id = program_->programId();
    gl_.glUseProgram(id);
    gl_.glProgramUniformMatrix4fv(id, uniforms_.modelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(mvp));
    const PixelRect target = camera.renderedRect();
    gl_.glProgramUniform2f(id, uniforms_.viewportSize, float(target.width), float(target.height));
    gl_.glProgramUniform1f(id, uniforms_.widthPixels, widthPixels);

    // Depth-tested against the spheres but not written: the fringes blend over them.
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glDepthFunc(GL_LEQUAL);
    gl_.glDepthMask(GL_FALSE);
    gl_.glEnable(GL_BLEND);
    gl_.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl_.glBindVertexArray(vertexArray_);
    gl_.glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 12);
    gl_.glBindVertexArray(0);
    gl_.glDepthMask(GL_TRUE);
    gl_.glDisable(GL_BLEND);
    gl_.glUseProgram(0);
}

} // namespace coalesce::views::render
