#include "views/render/DepthPyramid.h"

#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <bit>

namespace coalesce::views::render {
namespace {

constexpr GLuint kDepthUnit = 0; // the reduce shader's sampler binding
constexpr GLuint kFinerImage = 0;
constexpr GLuint kCoarserImage = 1;
constexpr int kGroupSize = 8; // local_size of shaders/depthpyramid.comp

GLuint groups(int texels) {
    return GLuint((texels + kGroupSize - 1) / kGroupSize);
}

} // namespace

DepthPyramid::DepthPyramid(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
    const QString source = QStringLiteral(":/shaders/depthpyramid.comp");
    reduceProgram_ = buildComputeProgram(source);
    multisampleReduceProgram_ = buildComputeProgram(source, {QStringLiteral("MULTISAMPLE")});
    gl_.glCreateFramebuffers(1, &framebuffer_);
    gl_.glNamedFramebufferDrawBuffer(framebuffer_, GL_NONE);
    gl_.glNamedFramebufferReadBuffer(framebuffer_, GL_NONE);
}

DepthPyramid::~DepthPyramid() {
    release();
    gl_.glDeleteFramebuffers(1, &framebuffer_);
}

void DepthPyramid::release() {
    const GLuint textures[2] = {depth_, pyramid_};
    gl_.glDeleteTextures(2, textures);
    depth_ = pyramid_ = 0;
}

const QOpenGLShaderProgram& DepthPyramid::reduceProgram() const {
    return samples_ > 1 ? *multisampleReduceProgram_ : *reduceProgram_;
}

void DepthPyramid::allocate(int width, int height, int samples) {
    release();
    width_ = width;
    height_ = height;
    samples_ = samples;
    // Down to 1 × 1, so that every rectangle fits into 2 × 2 texels of some level.
    levels_ = int(std::bit_width(unsigned(std::max(width, height))));

    if (samples > 1) {
        // Fixed sample locations: the same as the view's target, whose coverage they repeat.
        gl_.glCreateTextures(GL_TEXTURE_2D_MULTISAMPLE, 1, &depth_);
        gl_.glTextureStorage2DMultisample(depth_, samples, GL_DEPTH_COMPONENT32F, width, height,
                                          GL_TRUE);
    } else {
        gl_.glCreateTextures(GL_TEXTURE_2D, 1, &depth_);
        gl_.glTextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width, height);
        gl_.glTextureParameteri(depth_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl_.glTextureParameteri(depth_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl_.glNamedFramebufferTexture(framebuffer_, GL_DEPTH_ATTACHMENT, depth_, 0);

    gl_.glCreateTextures(GL_TEXTURE_2D, 1, &pyramid_);
    gl_.glTextureStorage2D(pyramid_, levels_, GL_R32F, width, height);
    gl_.glTextureParameteri(pyramid_, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    gl_.glTextureParameteri(pyramid_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

void DepthPyramid::beginOccluders(int width, int height, int samples) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    samples = std::max(samples, 1);
    if (width != width_ || height != height_ || samples != samples_)
        allocate(width, height, samples);
    gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
    gl_.glViewport(0, 0, width, height);
    const GLfloat far = 1.0f;
    gl_.glClearNamedFramebufferfv(framebuffer_, GL_DEPTH, 0, &far);
}

void DepthPyramid::build() {
    const GLuint id = reduceProgram().programId();
    const GLint fromDepth = gl_.glGetUniformLocation(id, "fromDepth");
    gl_.glUseProgram(id);
    gl_.glBindTextureUnit(kDepthUnit, depth_);
    int width = width_, height = height_;
    for (int level = 0; level < levels_; ++level) {
        if (level > 0) {
            width = std::max(width / 2, 1);
            height = std::max(height / 2, 1);
            gl_.glBindImageTexture(kFinerImage, pyramid_, level - 1, GL_FALSE, 0, GL_READ_ONLY,
                                   GL_R32F);
        }
        gl_.glProgramUniform1i(id, fromDepth, level == 0);
        gl_.glBindImageTexture(kCoarserImage, pyramid_, level, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        gl_.glDispatchCompute(groups(width), groups(height), 1);
        gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                            GL_TEXTURE_UPDATE_BARRIER_BIT);
    }
    gl_.glBindTextureUnit(kDepthUnit, 0);
    gl_.glUseProgram(0);
}

DepthPyramidLevel DepthPyramid::readLevel(int maxTexels) const {
    DepthPyramidLevel read;
    if (levels_ == 0)
        return read;
    read.width = width_;
    read.height = height_;
    while (read.level + 1 < levels_ && std::max(read.width, read.height) > maxTexels) {
        ++read.level;
        read.width = std::max(read.width / 2, 1);
        read.height = std::max(read.height / 2, 1);
    }
    read.farthest.resize(std::size_t(read.width) * std::size_t(read.height));
    gl_.glGetTextureImage(pyramid_, read.level, GL_RED, GL_FLOAT,
                          GLsizei(read.farthest.size() * sizeof(float)), read.farthest.data());
    return read;
}

} // namespace coalesce::views::render
