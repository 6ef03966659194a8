#pragma once
// The spheres of a frame binned into a regular grid of cells, the unit of occlusion culling
// (ARCHITECTURE.md §4): the spheres are reordered so that each cell's are contiguous, and each
// non-empty cell keeps its range and the box that holds its spheres whole. Pure CPU work,
// no GL; built once per frame change.

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views::render {

class SphereCells {
public:
    struct Cell {
        std::uint32_t id = 0;    // x + nx (y + ny z) in the grid
        std::uint32_t first = 0; // into the reordered spheres
        std::uint32_t count = 0;
        glm::vec3 low{0.0f}; // box holding every sphere of the cell, radii included
        glm::vec3 high{0.0f};
    };

    SphereCells() = default;
    // Bins `spheres` (xyz centre, w radius) into about one cell per `perCell` spheres, at
    // most `maxPerAxis` cells along each axis of their bounds.
    explicit SphereCells(std::span<const glm::vec4> spheres, std::size_t perCell = 512,
                         int maxPerAxis = 16);

    // order()[k] is the index (in the given spheres) of the k-th sphere in cell order.
    const std::vector<std::uint32_t>& order() const { return order_; }
    // Non-empty cells only, in grid order.
    const std::vector<Cell>& cells() const { return cells_; }
    glm::ivec3 dimensions() const { return dimensions_; }
    // Bounds of the finite centres and the largest finite radius (zero without spheres).
    glm::vec3 centreLow() const { return centreLow_; }
    glm::vec3 centreHigh() const { return centreHigh_; }
    float maxRadius() const { return maxRadius_; }

private:
    std::vector<std::uint32_t> order_;
    std::vector<Cell> cells_;
    glm::ivec3 dimensions_{1};
    glm::vec3 centreLow_{0.0f};
    glm::vec3 centreHigh_{0.0f};
    float maxRadius_ = 0.0f;
};

} // namespace coalesce::views::render
