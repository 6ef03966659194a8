#include "model/data/HugePages.h"

#include <cstdint>
#include <sys/mman.h>

namespace coalesce::model {

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    if (data == nullptr || bytes < 2 * kHuge)
        return;
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
    if (last > first)
        ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

} // namespace coalesce::model
