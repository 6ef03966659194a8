#include "views/render/CellBoxTest.h"

#include "views/Camera.h"
#include "views/render/BoxFootprint.h"
#include "views/render/DepthPyramid.h"
#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>

namespace coalesce::views::render {
namespace {

constexpr GLuint kBoxes = 0; // shaders/cellboxes.comp's bindings
constexpr GLuint kSeen = 1;
constexpr GLuint kPyramidUnit = 0;

struct Box { // as the shader's, std430
    glm::vec4 low, high;
    glm::ivec4 texels;
};

// The box grown by at least half a pixel's diagonal at its farthest point from the eye: the
// most a sample ray of a pixel strays from the ray through its centre there. Then the dilated box
// meets the centre ray no later than the box meets any sample ray; nullopt when it reaches the eye
// plane, where rays may miss the projection.
std::optional<Box> dilated(const SphereCells::Cell& cell, const glm::dmat4& modelView,
                           const glm::dmat4& projection, bool orthographic,
                           const glm::dvec2& viewport) {
    double farthest = 0.0;
    for (int i = 0; i < 8; ++i)
        farthest =
            std::max(farthest, -(modelView * glm::dvec4(boxCorner(cell.low, cell.high, i), 1.0)).z);
    const double distance = orthographic ? 1.0 : farthest;
    const double pixel = std::max(2.0 * distance / (projection[0][0] * viewport.x),
                                  2.0 * distance / (projection[1][1] * viewport.y));
    const auto margin = float(0.75 * pixel); // > √2 / 2
    Box box{glm::vec4(cell.low - margin, 0.0f), glm::vec4(cell.high + margin, 0.0f), {}};

    const std::optional<BoxFootprint> f =
        boxFootprint(glm::vec3(box.low), glm::vec3(box.high), projection * modelView, viewport);
    if (!f)
        return std::nullopt;
    // Huge values clamp before the conversion.
    const auto texel = [](double pixel) { return int(std::floor(std::clamp(pixel, -4.0, 1e9))); };
    box.texels = glm::ivec4(texel(f->low.x), texel(f->low.y), texel(f->high.x), texel(f->high.y));
    return box;
}

} // namespace

CellBoxTest::CellBoxTest(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
    program_ = buildComputeProgram({QStringLiteral(":/shaders/cellboxes.comp"),
                                    {QStringLiteral(":/shaders/sphere_view.glsl")}});
    GLuint buffers[2];
    gl_.glCreateBuffers(2, buffers);
    boxBuffer_ = buffers[0];
    seenBuffer_ = buffers[1];
}

CellBoxTest::~CellBoxTest() {
    const GLuint buffers[2] = {boxBuffer_, seenBuffer_};
    gl_.glDeleteBuffers(2, buffers);
}

std::vector<std::uint32_t> CellBoxTest::seen(const DepthPyramid& pyramid, const Camera& camera,
                                             const glm::dvec3& offset,
                                             std::span<const SphereCells::Cell> cells,
                                             std::span<const std::uint32_t> tested) {
    const glm::dmat4 modelView = camera.viewMatrix() * glm::translate(glm::dmat4(1.0), offset);
    const glm::dmat4 projection = camera.projectionMatrix();
    const bool orthographic = camera.projection() == Projection::Orthographic;
    const PixelRect rendered = camera.renderedRect();
    const glm::dvec2 viewport(rendered.width, rendered.height);
    const glm::ivec2 lastTexel = pyramid.baseSize() - 1;

    std::vector<std::uint32_t> seen;
    std::vector<Box> boxes;
    std::vector<std::uint32_t> traced; // cell of boxes[k]
    for (const std::uint32_t c : tested) {
        std::optional<Box> box = dilated(cells[c], modelView, projection, orthographic, viewport);
        if (!box) {
            seen.push_back(c);
            continue;
        }
        const glm::ivec4 t = box->texels;
        if (t.z < 0 || t.w < 0 || t.x > lastTexel.x || t.y > lastTexel.y)
            continue; // off the rendered rectangle
        box->texels = glm::clamp(t, glm::ivec4(0), glm::ivec4(lastTexel, lastTexel));
        boxes.push_back(*box);
        traced.push_back(c);
    }
    if (boxes.empty())
        return seen;

    gl_.glNamedBufferData(boxBuffer_, GLsizeiptr(boxes.size() * sizeof(Box)), boxes.data(),
                          GL_STREAM_DRAW);
    gl_.glNamedBufferData(seenBuffer_, GLsizeiptr(boxes.size() * sizeof(std::uint32_t)), nullptr,
                          GL_STREAM_READ);
    const GLuint id = program_->programId();
    const glm::mat4 eyeToModel(glm::inverse(modelView));
    const glm::mat4 p(projection);
    gl_.glProgramUniformMatrix4fv(id, gl_.glGetUniformLocation(id, "eyeToModel"), 1, GL_FALSE,
                                  glm::value_ptr(eyeToModel));
    gl_.glProgramUniformMatrix4fv(id, gl_.glGetUniformLocation(id, "projection"), 1, GL_FALSE,
                                  glm::value_ptr(p));
    gl_.glProgramUniform2f(id, gl_.glGetUniformLocation(id, "viewportSize"), float(viewport.x),
                           float(viewport.y));
    gl_.glProgramUniform1i(id, gl_.glGetUniformLocation(id, "orthographic"), orthographic);
    gl_.glUseProgram(id);
    gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBoxes, boxBuffer_);
    gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSeen, seenBuffer_);
    gl_.glBindTextureUnit(kPyramidUnit, pyramid.pyramidTexture());
    gl_.glDispatchCompute(GLuint(boxes.size()), 1, 1);
    gl_.glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    gl_.glBindTextureUnit(kPyramidUnit, 0);
    gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBoxes, 0);
    gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSeen, 0);
    gl_.glUseProgram(0);

    std::vector<std::uint32_t> flags(boxes.size());
    gl_.glGetNamedBufferSubData(seenBuffer_, 0, GLsizeiptr(flags.size() * sizeof(std::uint32_t)),
                                flags.data());
    for (std::size_t k = 0; k < flags.size(); ++k)
        if (flags[k] != 0)
            seen.push_back(traced[k]);
    return seen;
}

} // namespace coalesce::views::render
