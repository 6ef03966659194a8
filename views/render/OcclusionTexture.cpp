#include "views/render/OcclusionTexture.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace coalesce::views::render {
namespace {

constexpr GLuint kOcclusionUnit = 1; // lighting.glsl's occlusion sampler binding

} // namespace

OcclusionTexture::~OcclusionTexture() {
    gl_.glDeleteTextures(1, &texture_);
}

void OcclusionTexture::upload(const OcclusionVolume& volume) {
    gl_.glDeleteTextures(1, &texture_);
    texture_ = 0;
    if (volume.isEmpty())
        return;
    const glm::ivec3 size = volume.dimensions();
    gl_.glCreateTextures(GL_TEXTURE_3D, 1, &texture_);
    gl_.glTextureStorage3D(texture_, 1, GL_R32F, size.x, size.y, size.z);
    gl_.glTextureSubImage3D(texture_, 0, 0, 0, 0, size.x, size.y, size.z, GL_RED, GL_FLOAT,
                            volume.density().data());
    gl_.glTextureParameteri(texture_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.glTextureParameteri(texture_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    // The volume has an empty cell all round; beyond it there is nothing either.
    for (const GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl_.glTextureParameteri(texture_, axis, GL_CLAMP_TO_EDGE);
    const glm::vec3 extent = glm::vec3(size) * volume.cellSize();
    textureFromData_ = glm::scale(glm::mat4(1.0f), 1.0f / extent) *
                       glm::translate(glm::mat4(1.0f), -volume.origin());
    step_ = 0.5f * volume.cellSize();
}

void OcclusionTexture::apply(GLuint program, const glm::dmat4& modelView) const {
    // By name: a few lookups per draw, and no location table per glyph program.
    gl_.glProgramUniform1i(program, gl_.glGetUniformLocation(program, "ambientOcclusion"),
                           active());
    if (!active())
        return;
    const glm::mat4 eyeToVolume(glm::dmat4(textureFromData_) * glm::inverse(modelView));
    gl_.glProgramUniformMatrix4fv(program, gl_.glGetUniformLocation(program, "eyeToVolume"), 1,
                                  GL_FALSE, glm::value_ptr(eyeToVolume));
    gl_.glProgramUniform1f(program, gl_.glGetUniformLocation(program, "occlusionStep"), step_);
    gl_.glProgramUniform1f(program, gl_.glGetUniformLocation(program, "occlusionStrength"),
                           strength_);
    gl_.glBindTextureUnit(kOcclusionUnit, texture_);
}

void OcclusionTexture::unbind() const {
    if (active())
        gl_.glBindTextureUnit(kOcclusionUnit, 0);
}

} // namespace coalesce::views::render
