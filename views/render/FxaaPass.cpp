#include "views/render/FxaaPass.h"

#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>

namespace coalesce::views::render {
namespace {

constexpr GLuint kSceneUnit = 0; // fxaa.frag's binding

} // namespace

FxaaPass::FxaaPass(QOpenGLFunctions_4_5_Core& gl) : gl_(gl), triangle_(gl) {
    program_ = buildShaderProgram(QStringLiteral(":/shaders/upscale.vert"),
                                  QStringLiteral(":/shaders/fxaa.frag"));
    const GLuint id = program_->programId();
    sizeLocation_ = gl_.glGetUniformLocation(id, "sceneSize");
    smoothLocation_ = gl_.glGetUniformLocation(id, "smoothEdges");
    gl_.glCreateSamplers(1, &sampler_);
    gl_.glSamplerParameteri(sampler_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_.glSamplerParameteri(sampler_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_.glSamplerParameteri(sampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_.glSamplerParameteri(sampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

FxaaPass::~FxaaPass() {
    gl_.glDeleteSamplers(1, &sampler_);
}

void FxaaPass::draw(GLuint scene, int width, int height, bool smooth) {
    gl_.glViewport(0, 0, width, height);
    const GLuint id = program_->programId();
    gl_.glUseProgram(id);
    gl_.glProgramUniform2i(id, sizeLocation_, width, height);
    gl_.glProgramUniform1i(id, smoothLocation_, smooth ? 1 : 0);
    gl_.glBindTextureUnit(kSceneUnit, scene);
    gl_.glBindSampler(kSceneUnit, sampler_);
    // Every pixel is written, nothing tested: the output keeps no depth.
    gl_.glDisable(GL_DEPTH_TEST);
    triangle_.draw();
    gl_.glEnable(GL_DEPTH_TEST);
    gl_.glBindSampler(kSceneUnit, 0);
    gl_.glBindTextureUnit(kSceneUnit, 0);
    gl_.glUseProgram(0);
}

} // namespace coalesce::views::render
