#include "model/data/RunComparison.h"

#include <algorithm>

namespace coalesce::model {

const FrameComparison* RunComparison::ofFrame(std::size_t frame) const {
    const auto it = std::ranges::lower_bound(frames, frame, {}, &FrameComparison::frame);
    return it != frames.end() && it->frame == frame ? &*it : nullptr;
}

} // namespace coalesce::model
