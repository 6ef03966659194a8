#pragma once
// The density volume of object-space ambient occlusion (ARCHITECTURE.md §4, thesis 2.4.2): each
// sphere's volume is added to the grid cell holding its centre, and every cell keeps the
// fraction of its volume so filled. Shaders look it up, trilinearly filtered, half a cell
// out from a surface point along its normal: dense surroundings darken, an isolated sphere
// (a small fraction of a cell) hardly does. Pure CPU work on several threads, no GL.

#include <cstddef>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views::render {

// What the user sets: whether it is on, the volume's cells along the data's longest axis,
// and how strongly density darkens (see SphereRenderer::setOcclusionStrength).
struct AmbientOcclusionSettings {
    static constexpr double kMaxStrength = 10.0;
    bool enabled = false;
    int resolution = 64;
    double strength = 1.0;
    bool operator==(const AmbientOcclusionSettings&) const = default;
};

class OcclusionVolume {
public:
    static constexpr int kMinResolution = 4;
    static constexpr int kMaxResolution = 256;

    OcclusionVolume() = default;
    // Cells are cubes, `resolution` (clamped to the range above) along the longest axis of
    // the centres' bounds [low, high], plus one empty cell on every side so that lookups
    // beyond the data fade to nothing. Spheres with non-finite centres or radii are left out.
    OcclusionVolume(std::span<const glm::vec4> spheres, glm::vec3 low, glm::vec3 high,
                    int resolution);

    glm::ivec3 dimensions() const { return dimensions_; }
    glm::vec3 origin() const { return origin_; } // corner of cell (0, 0, 0)
    float cellSize() const { return cellSize_; }
    // Filled fraction per cell, x fastest, then y, then z.
    const std::vector<float>& density() const { return density_; }
    float densityAt(glm::ivec3 cell) const;
    bool isEmpty() const { return density_.empty(); }

private:
    glm::ivec3 dimensions_{0};
    glm::vec3 origin_{0.0f};
    float cellSize_ = 1.0f;
    std::vector<float> density_;
};

} // namespace coalesce::views::render
