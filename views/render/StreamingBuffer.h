#pragma once
// Per-frame vertex data streamed to the GPU through one persistently mapped buffer of three
// regions (ARCHITECTURE.md §4): each write goes to the next region once the GPU is done with it (a
// fence placed after the draws that read it), so playback neither stalls on a buffer in use
// nor reallocates per frame; the storage grows only when the data outgrows it, and data that
// does not change stays where it is. Needs the current 4.5 core context in every call,
// including the destructor.

#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <cstddef>
#include <span>

namespace coalesce::views::render {

class StreamingBuffer {
public:
    // `elementBytes` divides 256 (see kRegionAlignment).
    StreamingBuffer(QOpenGLFunctions_4_5_Core& gl, std::size_t elementBytes);
    ~StreamingBuffer();
    StreamingBuffer(const StreamingBuffer&) = delete;
    StreamingBuffer& operator=(const StreamingBuffer&) = delete;

    // Room for `count` elements in the next free region (waits for the GPU if it still reads
    // it); valid until commit(), which makes it the region the vertex arrays read, at
    // `binding` with the element size as stride.
    void* beginWrite(std::size_t count);
    void commit(std::span<const GLuint> vertexArrays, GLuint binding);
    // The committed region as shader storage buffer `binding`, for compute shaders.
    void bindStorage(GLuint binding) const;
    // After the draws of a frame: the committed region is in use until the GPU passes here.
    void fence();

    std::size_t count() const { return count_; } // elements committed

private:
    static constexpr int kRegions = 3;

    void reallocate(std::size_t capacity);
    void waitFor(int region);
    GLintptr regionOffset(int region) const;

    QOpenGLFunctions_4_5_Core& gl_;
    std::size_t elementBytes_;
    GLuint buffer_ = 0;
    std::byte* mapped_ = nullptr;
    std::size_t capacity_ = 0; // elements per region
    int current_ = -1;         // committed region, −1 before the first
    int pending_ = -1;         // region being written
    std::size_t count_ = 0;
    std::size_t pendingCount_ = 0;
    std::array<GLsync, kRegions> fences_{};
};

} // namespace coalesce::views::render
