#include "views/render/StreamingBuffer.h"

#include "model/data/Error.h"

#include <algorithm>
#include <string>

namespace coalesce::views::render {
namespace {

constexpr GLbitfield kMapping = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
constexpr GLuint64 kWaitNanoseconds = 100'000'000; // per try; a frame never takes this long
// Regions start at multiples of this many bytes, so that each can be bound as a shader
// storage buffer: GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT is at most 256 by the spec.
constexpr std::size_t kRegionAlignment = 256;

} // namespace

StreamingBuffer::StreamingBuffer(QOpenGLFunctions_4_5_Core& gl, std::size_t elementBytes)
    : gl_(gl), elementBytes_(elementBytes) {}

StreamingBuffer::~StreamingBuffer() {
    for (GLsync& fence : fences_)
        if (fence)
            gl_.glDeleteSync(fence);
    if (buffer_) {
        gl_.glUnmapNamedBuffer(buffer_);
        gl_.glDeleteBuffers(1, &buffer_);
    }
}

GLintptr StreamingBuffer::regionOffset(int region) const {
    return GLintptr(std::size_t(region) * capacity_ * elementBytes_);
}

void StreamingBuffer::reallocate(std::size_t capacity) {
    // The old buffer may still be read by queued draws: GL keeps it alive until they end.
    for (GLsync& fence : fences_)
        if (fence) {
            gl_.glDeleteSync(fence);
            fence = nullptr;
        }
    if (buffer_) {
        gl_.glUnmapNamedBuffer(buffer_);
        gl_.glDeleteBuffers(1, &buffer_);
    }
    const std::size_t alignedBytes =
        (capacity * elementBytes_ + kRegionAlignment - 1) / kRegionAlignment * kRegionAlignment;
    capacity_ = alignedBytes / elementBytes_;
    const auto bytes = GLsizeiptr(kRegions * capacity_ * elementBytes_);
    gl_.glCreateBuffers(1, &buffer_);
    gl_.glNamedBufferStorage(buffer_, bytes, nullptr, kMapping);
    mapped_ = static_cast<std::byte*>(gl_.glMapNamedBufferRange(buffer_, 0, bytes, kMapping));
    if (mapped_ == nullptr)
        throw model::Error("cannot map a GPU buffer of " + std::to_string(bytes) + " bytes");
    current_ = -1;
}

void StreamingBuffer::waitFor(int region) {
    GLsync& fence = fences_[std::size_t(region)];
    if (!fence)
        return;
    while (gl_.glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, kWaitNanoseconds) ==
           GL_TIMEOUT_EXPIRED) {
    }
    gl_.glDeleteSync(fence);
    fence = nullptr;
}

void* StreamingBuffer::beginWrite(std::size_t count) {
    if (count > capacity_ || buffer_ == 0)
        // Half again as much, so that growing frames do not reallocate each time.
        reallocate(std::max<std::size_t>(count + count / 2, 1));
    pending_ = (current_ + 1) % kRegions;
    pendingCount_ = count;
    waitFor(pending_);
    return mapped_ + regionOffset(pending_);
}

void StreamingBuffer::commit(std::span<const GLuint> vertexArrays, GLuint binding) {
    current_ = pending_;
    count_ = pendingCount_;
    for (const GLuint vao : vertexArrays)
        gl_.glVertexArrayVertexBuffer(vao, binding, buffer_, regionOffset(current_),
                                      GLsizei(elementBytes_));
}

void StreamingBuffer::bindStorage(GLuint binding) const {
    if (current_ >= 0 && count_ > 0)
        gl_.glBindBufferRange(GL_SHADER_STORAGE_BUFFER, binding, buffer_, regionOffset(current_),
                              GLsizeiptr(count_ * elementBytes_));
}

void StreamingBuffer::fence() {
    if (current_ < 0)
        return;
    GLsync& fence = fences_[std::size_t(current_)];
    if (fence)
        gl_.glDeleteSync(fence);
    fence = gl_.glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
}

} // namespace coalesce::views::render
