#include "views/render/OcclusionVolume.h"

#include "model/data/Slices.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace coalesce::views::render {
namespace {

// Below this many spheres a second thread costs more than it saves.
constexpr std::size_t kParallelThreshold = 100000;

bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

} // namespace

OcclusionVolume::OcclusionVolume(std::span<const glm::vec4> spheres, glm::vec3 low, glm::vec3 high,
                                 int resolution) {
    resolution = std::clamp(resolution, kMinResolution, kMaxResolution);
    const glm::vec3 extent = glm::max(high - low, glm::vec3(0.0f));
    const float longest = std::max({extent.x, extent.y, extent.z});
    if (!std::isfinite(longest))
        return;
    // Flat or single-point data still gets cells of a size that keeps spheres local.
    float maxRadius = 0.0f;
    for (const glm::vec4& s : spheres)
        if (finite(s))
            maxRadius = std::max(maxRadius, s.w);
    cellSize_ = longest > 0.0f ? longest / float(resolution) : std::max(4.0f * maxRadius, 1.0f);
    const glm::ivec3 inner = glm::max(glm::ivec3(glm::ceil(extent / cellSize_)), glm::ivec3(1));
    dimensions_ = glm::min(inner, glm::ivec3(resolution)) + 2;
    origin_ = low - glm::vec3(cellSize_);

    const std::size_t cells = std::size_t(dimensions_.x) * dimensions_.y * dimensions_.z;
    const unsigned threads = spheres.size() < kParallelThreshold ? 1 : model::usableCores();
    std::vector<std::vector<float>> parts(threads, std::vector<float>(cells, 0.0f));
    const float toFraction =
        float(4.0 / 3.0 * std::numbers::pi) / (cellSize_ * cellSize_ * cellSize_);
    model::inSlices(spheres.size(), threads, [&](std::size_t first, std::size_t end, unsigned t) {
        std::vector<float>& part = parts[t];
        for (std::size_t i = first; i < end; ++i) {
            const glm::vec4& s = spheres[i];
            if (!finite(s) || s.w <= 0.0f)
                continue;
            const glm::ivec3 cell =
                glm::clamp(glm::ivec3(glm::floor((glm::vec3(s) - origin_) / cellSize_)),
                           glm::ivec3(1), dimensions_ - 2);
            part[std::size_t(cell.x) +
                 std::size_t(dimensions_.x) *
                     (std::size_t(cell.y) + std::size_t(dimensions_.y) * cell.z)] +=
                toFraction * s.w * s.w * s.w;
        }
    });
    density_ = std::move(parts[0]);
    for (unsigned t = 1; t < threads; ++t)
        for (std::size_t c = 0; c < cells; ++c)
            density_[c] += parts[t][c];
}

float OcclusionVolume::densityAt(glm::ivec3 cell) const {
    if (glm::any(glm::lessThan(cell, glm::ivec3(0))) ||
        glm::any(glm::greaterThanEqual(cell, dimensions_)))
        return 0.0f;
    return density_[std::size_t(cell.x) +
                    std::size_t(dimensions_.x) *
                        (std::size_t(cell.y) + std::size_t(dimensions_.y) * cell.z)];
}

} // namespace coalesce::views::render
