// The ambient occlusion density volume: each sphere's volume lands in the cell of its
// centre, as a fraction of the cell; an empty cell all round; bad spheres left out.
#include "views/render/OcclusionVolume.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <numeric>
#include <random>

using coalesce::views::render::OcclusionVolume;

namespace {

double sphereVolume(double r) {
    return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

} // namespace

TEST(OcclusionVolumeTest, EachSphereFillsTheCellOfItsCentre) {
    // 10 × 5 × 1 units at resolution 10: unit cells, 10 × 5 × 1 inside, 12 × 7 × 3 in all.
    const std::vector<glm::vec4> spheres = {{0.5f, 0.5f, 0.0f, 0.5f}, {9.9f, 4.9f, 1.0f, 0.25f}};
    const OcclusionVolume volume(spheres, {0.0f, 0.0f, 0.0f}, {10.0f, 5.0f, 1.0f}, 10);
    EXPECT_EQ(volume.dimensions(), glm::ivec3(12, 7, 3));
    EXPECT_FLOAT_EQ(volume.cellSize(), 1.0f);
    EXPECT_EQ(volume.origin(), glm::vec3(-1.0f));
    EXPECT_NEAR(volume.densityAt({1, 1, 1}), sphereVolume(0.5), 1e-6);
    // On the upper bounds: clamped into the last inner cell, never the empty border.
    EXPECT_NEAR(volume.densityAt({10, 5, 1}), sphereVolume(0.25), 1e-6);
    const double total = std::accumulate(volume.density().begin(), volume.density().end(), 0.0);
    EXPECT_NEAR(total, sphereVolume(0.5) + sphereVolume(0.25), 1e-6);
    EXPECT_EQ(volume.densityAt({0, 0, 0}), 0.0f);
    EXPECT_EQ(volume.densityAt({-1, 0, 0}), 0.0f);
    EXPECT_EQ(volume.densityAt({12, 0, 0}), 0.0f);
}

TEST(OcclusionVolumeTest, ManySpheresOnSeveralThreadsSumAsOne) {
    std::mt19937_64 random(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec4> spheres(300000);
    for (glm::vec4& s : spheres)
        s = {unit(random) * 20.0f, unit(random) * 20.0f, unit(random) * 20.0f, 0.1f};
    const OcclusionVolume volume(spheres, glm::vec3(0.0f), glm::vec3(20.0f), 16);
    EXPECT_EQ(volume.dimensions(), glm::ivec3(18));
    // The reference: one loop, one grid.
    std::vector<double> expected(volume.density().size(), 0.0);
    const float cell = volume.cellSize();
    const double fraction = sphereVolume(0.1) / (double(cell) * cell * cell);
    for (const glm::vec4& s : spheres) {
        const glm::ivec3 c =
            glm::clamp(glm::ivec3(glm::floor((glm::vec3(s) - volume.origin()) / cell)),
                       glm::ivec3(1), glm::ivec3(16));
        expected[std::size_t(c.x) + 18 * (std::size_t(c.y) + 18 * std::size_t(c.z))] += fraction;
    }
    for (std::size_t i = 0; i < expected.size(); ++i)
        ASSERT_NEAR(volume.density()[i], expected[i], 1e-4 * (1.0 + expected[i])) << i;
}

TEST(OcclusionVolumeTest, BadSpheresAndDegenerateBoundsAreHandled) {
    const std::vector<glm::vec4> spheres = {{1.0f, 1.0f, 1.0f, 0.5f},
                                            {std::nanf(""), 1.0f, 1.0f, 0.5f},
                                            {1.0f, 1.0f, 1.0f, std::nanf("")},
                                            {1.0f, 1.0f, 1.0f, 0.0f}};
    // All centres in one point: cells of four radii, one inside.
    const OcclusionVolume point(spheres, glm::vec3(1.0f), glm::vec3(1.0f), 64);
    EXPECT_EQ(point.dimensions(), glm::ivec3(3));
    EXPECT_FLOAT_EQ(point.cellSize(), 2.0f);
    EXPECT_NEAR(point.densityAt({1, 1, 1}), sphereVolume(0.5) / 8.0, 1e-6);
    // Resolution is clamped to its range.
    EXPECT_EQ(OcclusionVolume(spheres, glm::vec3(0.0f), glm::vec3(1.0f), 1).dimensions(),
              glm::ivec3(OcclusionVolume::kMinResolution + 2));
    EXPECT_EQ(OcclusionVolume(spheres, glm::vec3(0.0f), glm::vec3(1.0f), 100000).dimensions(),
              glm::ivec3(OcclusionVolume::kMaxResolution + 2));
    EXPECT_TRUE(OcclusionVolume(spheres, glm::vec3(0.0f), glm::vec3(INFINITY), 8).isEmpty());
}
