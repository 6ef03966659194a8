#include "views/render/DepthPyramid.h"

#include "views/render/ShaderProgram.h"

#include <QOpenGLShaderProgram>
#include <algorithm>
#include <bit>

namespace coalesce::views::render {
namespace {

constexpr GLuint kFinerImage = 0; // shaders/depthpyramid.comp's image bindings
constexpr GLuint kCoarserImage = 1;
constexpr int kGroupSize = 8; // its local_size

GLuint groups(int texels) {
    return GLuint((texels + kGroupSize - 1) / kGroupSize);
}

} // namespace

DepthPyramid::DepthPyramid(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
    reduceProgram_ = buildComputeProgram(QStringLiteral(":/shaders/depthpyramid.comp"));
}

DepthPyramid::~DepthPyramid() {
    release();
}

void DepthPyramid::release() {
    const GLuint textures[2] = {levelZeroAsInteger_, pyramid_};
    gl_.glDeleteTextures(2, textures);
    levelZeroAsInteger_ = pyramid_ = 0;
}

void DepthPyramid::allocate(int width, int height) {
    release();
    width_ = width;
    height_ = height;
    // Down to 1 × 1, so that every rectangle fits into 2 × 2 texels of some level.
    levels_ = int(std::bit_width(unsigned(std::max(width_, height_))));

    gl_.glCreateTextures(GL_TEXTURE_2D, 1, &pyramid_);
    gl_.glTextureStorage2D(pyramid_, levels_, GL_R32F, width_, height_);
    gl_.glTextureParameteri(pyramid_, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    gl_.glTextureParameteri(pyramid_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    // A view needs a name that was never bound, which glGenTextures gives.
    gl_.glGenTextures(1, &levelZeroAsInteger_);
    gl_.glTextureView(levelZeroAsInteger_, GL_TEXTURE_2D, pyramid_, GL_R32UI, 0, 1, 0, 1);
}

void DepthPyramid::beginOccluders(int width, int height, GLuint imageUnit) {
    width = std::max(width, 1);
    height = std::max(height, 1);
    if (width != width_ || height != height_)
        allocate(width, height);
    const GLfloat far = 1.0f;
    gl_.glClearTexImage(pyramid_, 0, GL_RED, GL_FLOAT, &far);
    gl_.glBindImageTexture(imageUnit, levelZeroAsInteger_, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
}

void DepthPyramid::build() {
    gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                        GL_TEXTURE_UPDATE_BARRIER_BIT);
    gl_.glUseProgram(reduceProgram_->programId());
    int width = width_, height = height_;
    for (int level = 1; level < levels_; ++level) {
        width = std::max(width / 2, 1);
        height = std::max(height / 2, 1);
        gl_.glBindImageTexture(kFinerImage, pyramid_, level - 1, GL_FALSE, 0, GL_READ_ONLY,
                               GL_R32F);
        gl_.glBindImageTexture(kCoarserImage, pyramid_, level, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        gl_.glDispatchCompute(groups(width), groups(height), 1);
        gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT |
                            GL_TEXTURE_UPDATE_BARRIER_BIT);
    }
    gl_.glUseProgram(0);
}

DepthPyramidLevel DepthPyramid::readLevel(int maxTexels) const {
    DepthPyramidLevel read;
    if (levels_ == 0)
        return read;
    int level = 0;
    read.width = width_;
    read.height = height_;
    while (level + 1 < levels_ && std::max(read.width, read.height) > maxTexels) {
        ++level;
        read.width = std::max(read.width / 2, 1);
        read.height = std::max(read.height / 2, 1);
    }
    read.level = level;
    read.farthest.resize(std::size_t(read.width) * std::size_t(read.height));
    gl_.glGetTextureImage(pyramid_, level, GL_RED, GL_FLOAT,
                          GLsizei(read.farthest.size() * sizeof(float)), read.farthest.data());
    return read;
}

} // namespace coalesce::views::render
