#include "views/render/BoxFootprint.h"

#include <algorithm>
#include <limits>

namespace coalesce::views::render {

glm::dvec3 boxCorner(const glm::vec3& low, const glm::vec3& high, int i) {
    return {i & 1 ? high.x : low.x, i & 2 ? high.y : low.y, i & 4 ? high.z : low.z};
}

std::optional<BoxFootprint> boxFootprint(const glm::vec3& low, const glm::vec3& high,
                                         const glm::dmat4& modelViewProjection,
                                         const glm::dvec2& viewport) {
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    BoxFootprint f{glm::dvec2(kInfinity), glm::dvec2(-kInfinity), kInfinity};
    for (int i = 0; i < 8; ++i) {
        const glm::dvec4 clip = modelViewProjection * glm::dvec4(boxCorner(low, high, i), 1.0);
        if (!(clip.w > 0.0))
            return std::nullopt;
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        const glm::dvec2 window = (0.5 * glm::dvec2(ndc) + 0.5) * viewport;
        f.low = glm::min(f.low, window);
        f.high = glm::max(f.high, window);
        f.nearestDepth = std::min(f.nearestDepth, 0.5 * ndc.z + 0.5);
    }
    return f;
}

} // namespace coalesce::views::render
