#include "views/render/SphereCells.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace coalesce::views::render {
namespace {

// A fixed pseudo-random permutation (Fisher-Yates, splitmix64 seeded by `seed`): the same
// spheres always come out in the same order, and any prefix is an even sample of the whole
// whatever order the file had (often sorted along space or by molecule).
void shuffle(std::span<std::uint32_t> items, std::uint64_t seed) {
    std::uint64_t state = seed * 0x9e3779b97f4a7c15ull + 1;
    for (std::size_t i = items.size(); i > 1; --i) {
        state += 0x9e3779b97f4a7c15ull;
        std::uint64_t z = state;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        std::swap(items[i - 1], items[z % i]);
    }
}

} // namespace

SphereCells::SphereCells(std::span<const glm::vec4> spheres, std::size_t perCell, int maxPerAxis) {
    const std::size_t n = spheres.size();
    if (n == 0)
        return;
    const auto finite = [](const glm::vec4& s) {
        return std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.z);
    };
    glm::vec3 low(std::numeric_limits<float>::max());
    glm::vec3 high(std::numeric_limits<float>::lowest());
    for (const glm::vec4& s : spheres)
        if (finite(s)) {
            low = glm::min(low, glm::vec3(s));
            high = glm::max(high, glm::vec3(s));
            if (std::isfinite(s.w))
                maxRadius_ = std::max(maxRadius_, s.w);
        }
    if (low.x > high.x) // nothing finite: one cell
        low = high = glm::vec3(0.0f);
    centreLow_ = low;
    centreHigh_ = high;
    // Cubic cells where the bounds allow: the axis share follows the extent. Axes along which
    // the data is flat (a monolayer, a line) get one cell and leave the edge to the others.
    const glm::vec3 extent = glm::max(high - low, glm::vec3(1e-30f));
    const double cells = std::max(1.0, double(n) / double(std::max<std::size_t>(perCell, 1)));
    const float longest = std::max({extent.x, extent.y, extent.z});
    double measure = 1.0;
    int spread = 0;
    for (int a = 0; a < 3; ++a)
        if (extent[a] > 1e-6f * longest) {
            measure *= extent[a];
            ++spread;
        }
    const double edge = std::pow(measure / cells, 1.0 / spread);
    for (int a = 0; a < 3; ++a)
        dimensions_[a] = extent[a] > 1e-6f * longest
                             ? int(std::clamp(std::round(extent[a] / std::max(edge, 1e-30)), 1.0,
                                              double(std::max(maxPerAxis, 1))))
                             : 1;
    const glm::vec3 scale = glm::vec3(dimensions_) / extent;

    // A sphere the renderer cannot place (non-finite centre) goes to the first cell.
    const auto cellOf = [&](const glm::vec4& s) {
        glm::ivec3 c(0);
        for (int a = 0; a < 3; ++a) {
            const float f = (s[a] - low[a]) * scale[a];
            c[a] = f > 0.0f ? int(std::min(f, float(dimensions_[a] - 1))) : 0;
        }
        return std::size_t(c.x) +
               std::size_t(dimensions_.x) * (c.y + std::size_t(dimensions_.y) * c.z);
    };
    const std::size_t total = std::size_t(dimensions_.x) * dimensions_.y * dimensions_.z;
    std::vector<std::uint32_t> start(total + 1, 0);
    std::vector<std::uint32_t> cellOfSphere(n);
    for (std::size_t i = 0; i < n; ++i) {
        cellOfSphere[i] = static_cast<std::uint32_t>(cellOf(spheres[i]));
        ++start[cellOfSphere[i] + 1];
    }
    for (std::size_t c = 0; c < total; ++c)
        start[c + 1] += start[c];
    order_.resize(n);
    {
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            order_[next[cellOfSphere[i]]++] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t c = 0; c < total; ++c) {
        if (start[c] == start[c + 1])
            continue;
        shuffle(std::span(order_).subspan(start[c], start[c + 1] - start[c]), c);
        Cell cell{static_cast<std::uint32_t>(c), start[c], start[c + 1] - start[c],
                  glm::vec3(std::numeric_limits<float>::max()),
                  glm::vec3(std::numeric_limits<float>::lowest())};
        for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
            const glm::vec4& s = spheres[order_[k]];
            if (!finite(s) || !std::isfinite(s.w))
                continue; // not drawn by the shaders either
            cell.low = glm::min(cell.low, glm::vec3(s) - s.w);
            cell.high = glm::max(cell.high, glm::vec3(s) + s.w);
        }
        if (cell.low.x > cell.high.x) // nothing drawable: an empty box, never visible
            cell.low = cell.high = glm::vec3(0.0f);
        cells_.push_back(cell);
    }
}

} // namespace coalesce::views::render
