#pragma once
// The GL side shared by the instanced-quad glyph renderers (ellipsoids, arrows, tube
// segments): a program built from a glyph's shaders plus glyph_bound.glsl (vertex) and
// lighting.glsl + glyph_surface.glsl (fragment), one buffer of per-instance records
// described by a list of attributes, and the draw with the camera and sample uniforms the
// libraries declare. Needs the current 4.5 core context in every call, including the
// destructor; GUI thread.

#include "views/render/DepthCueing.h"
#include "views/render/OcclusionTexture.h"
#include "views/render/SurfaceOutput.h"

#include <QOpenGLFunctions_4_5_Core>
#include <QString>
#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>

class QOpenGLShaderProgram;

namespace coalesce::views {
class Camera;
}

namespace coalesce::views::render {

// One vertex attribute read per instance from the record at `offset` bytes.
struct InstanceAttribute {
    GLuint location;
    GLint components;
    GLenum type;     // GL_FLOAT, or GL_UNSIGNED_BYTE for packed RGBA8 colours
    bool normalised; // integer types read as [0, 1]
    GLuint offset;
};

class InstancedGlyphs {
public:
    // Throws model::Error when the shaders do not build.
    InstancedGlyphs(QOpenGLFunctions_4_5_Core& gl, const QString& vertexResource,
                    const QString& fragmentResource, std::span<const InstanceAttribute> attributes,
                    std::size_t recordBytes, SurfaceOutput output = SurfaceOutput::Shaded);
    ~InstancedGlyphs();
    InstancedGlyphs(const InstancedGlyphs&) = delete;
    InstancedGlyphs& operator=(const InstancedGlyphs&) = delete;

    // Replaces all instances: `count` records of the size given to the constructor.
    void setInstances(const void* records, std::size_t count);
    template <class Record> void setInstances(std::span<const Record> records) {
        setInstances(records.data(), records.size());
    }
    std::size_t count() const { return count_; }

    // Draws into the bound framebuffer, shaded with depth test and depth writes, or as
    // SurfaceOutput's coverage; positions are relative to `offset`.
    // With `occlusion` active, ambient occlusion from the view's volume.
    void draw(const Camera& camera, const glm::dvec3& offset, const DepthCueing& cueing = {},
              const OcclusionTexture* occlusion = nullptr);

private:
    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    std::size_t recordBytes_;
    SurfaceOutput output_;
    GLuint buffer_ = 0;
    GLuint vertexArray_ = 0;
    std::size_t count_ = 0;
    std::size_t capacity_ = 0; // records the buffer holds

    struct Uniforms {
        GLint modelView, projection, viewportSize, orthographic, sampleCount, sampleOffsets;
    } uniforms_{};
};

// The sample positions of the bound framebuffer relative to the pixel centre, in pixels, as
// the glyph shaders' sampleOffsets uniform takes them; count ≤ 1 without multisampling.
// The driver places samples, so they are asked for, not assumed.
struct FramebufferSamples {
    static constexpr GLint kMax = 16; // the shaders' sampleOffsets array size
    GLint count = 0;
    std::array<glm::vec2, kMax> offsets{};
};
FramebufferSamples framebufferSamples(QOpenGLFunctions_4_5_Core& gl);

// RGBA8 of an sRGB colour in [0, 1] and a gloss in [0, 1], bytes r, g, b, a in memory order,
// as GL_UNSIGNED_BYTE × 4 reads them on any host (the glyph shaders' colour attribute).
std::uint32_t packRgba8(const glm::vec3& colour, float gloss = 1.0f);

} // namespace coalesce::views::render
