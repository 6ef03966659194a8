#pragma once
// Large frame arrays and read buffers ask for transparent huge pages. On the virtual
// machines users run on, the first touch of a fresh 4 KiB page costs a page fault, and for
// a 10^6-atom frame (60 MB of text, 60 MB of arrays) those faults took longer than parsing
// the frame; with 2 MiB pages they are 512 times fewer. Only a hint: where the kernel
// refuses, small pages are used and nothing else changes.

#include <cstddef>
#include <memory>
#include <vector>

namespace coalesce::model {

// Advises the 2 MiB-aligned interior of [data, data + bytes) to use huge pages.
void adviseHugePages(void* data, std::size_t bytes);

// Sizes `v` to `n` elements, asking for huge pages before the memory is first touched.
template <typename T> void resizeWithHugePages(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), n * sizeof(T));
    v.resize(n);
}

// The allocator of vectors that grow to many megabytes one element at a time (the flat
// arrays of run results, the flow-group extractor's memberships): every block large enough
// for huge pages asks for them before it is first touched, growth copies included.
template <typename T> struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <typename U> HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        T* block = std::allocator<T>().allocate(n);
        adviseHugePages(block, n * sizeof(T));
        return block;
    }
    void deallocate(T* block, std::size_t n) noexcept { std::allocator<T>().deallocate(block, n); }

    template <typename U> bool operator==(const HugePageAllocator<U>&) const noexcept {
        return true;
    }
};

template <typename T> using HugePageVector = std::vector<T, HugePageAllocator<T>>;

} // namespace coalesce::model
