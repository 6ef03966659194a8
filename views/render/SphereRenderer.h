#pragma once
// Draws spheres as ray-cast impostors with true depth: one vertex per sphere as a point
// sprite, or as instanced quads when a sphere may exceed the largest point size (close
// to the eye). Buffers are rewritten only through setSpheres() / setColours(). Needs the
// current 4.5 core context in every call, including the destructor; GUI thread.

#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <span>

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

    // Draws with depth test and depth writes into the bound framebuffer.
    void draw(const Camera& camera, const glm::dvec3& offset);

private:
    bool mayExceedPointSize(const Camera& camera, const glm::dvec3& offset) const;
    void setSampleUniforms();

    QOpenGLFunctions_4_5_Core& gl_;
    std::unique_ptr<QOpenGLShaderProgram> program_;
    GLuint sphereBuffer_ = 0;
    GLuint colourBuffer_ = 0;
    GLuint pointArray_ = 0; // one vertex per sphere
    GLuint quadArray_ = 0;  // one instance per sphere
    std::size_t sphereCount_ = 0;
    std::size_t colourCount_ = 0;
    glm::vec3 centreLow_{0.0f};
    glm::vec3 centreHigh_{0.0f};
    float maxRadius_ = 0.0f;
    float maxPointSize_ = 1.0f;

    struct Uniforms {
        GLint modelView, projection, viewportSize, orthographic, quads, maxPointSize, sampleCount,
            sampleOffsets;
    } uniforms_{};
};

} // namespace coalesce::views::render
