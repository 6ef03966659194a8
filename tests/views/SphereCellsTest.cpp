// Binning spheres into culling cells: a permutation, contiguous cells, boxes that hold their
// spheres whole, and grids shaped by the data.
#include "views/render/SphereCells.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>
#include <random>

using coalesce::views::render::SphereCells;

namespace {

std::vector<glm::vec4> randomSpheres(std::size_t n, glm::vec3 extent, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec4> spheres(n);
    for (glm::vec4& s : spheres)
        s = {unit(random) * extent.x, unit(random) * extent.y, unit(random) * extent.z,
             0.1f + 0.2f * unit(random)};
    return spheres;
}

} // namespace

TEST(SphereCellsTest, EverySphereLiesInExactlyOneCellWhoseBoxHoldsIt) {
    const std::vector<glm::vec4> spheres = randomSpheres(20000, {10, 10, 10}, 1);
    const SphereCells cells(spheres, 100, 16);
    std::vector<std::uint32_t> order = cells.order();
    ASSERT_EQ(order.size(), spheres.size());
    std::sort(order.begin(), order.end());
    std::vector<std::uint32_t> all(spheres.size());
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(order, all);

    std::uint32_t next = 0;
    std::uint32_t previousId = 0;
    for (std::size_t c = 0; c < cells.cells().size(); ++c) {
        const SphereCells::Cell& cell = cells.cells()[c];
        EXPECT_EQ(cell.first, next); // contiguous, in grid order, none empty
        EXPECT_GT(cell.count, 0u);
        if (c > 0) {
            EXPECT_GT(cell.id, previousId);
        }
        previousId = cell.id;
        next += cell.count;
        for (std::uint32_t k = cell.first; k < cell.first + cell.count; ++k) {
            const glm::vec4& s = spheres[cells.order()[k]];
            EXPECT_TRUE(glm::all(glm::lessThanEqual(cell.low, glm::vec3(s) - s.w)));
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(cell.high, glm::vec3(s) + s.w)));
        }
    }
    EXPECT_EQ(next, spheres.size());
    EXPECT_EQ(cells.dimensions(), glm::ivec3(6)); // 200 cells of 100 wanted: 5.8 per axis
}

TEST(SphereCellsTest, GridFollowsTheShapeOfTheDataAndItsLimit) {
    const SphereCells slab(randomSpheres(40000, {40, 10, 1}, 2), 100, 16);
    EXPECT_EQ(slab.dimensions().x, 16); // 400 cells of edge ~1: 40 along x, capped at 16
    EXPECT_EQ(slab.dimensions().y, 10);
    EXPECT_EQ(slab.dimensions().z, 1);
    // A monolayer: its flat axis gets one cell, the others share the cells.
    std::vector<glm::vec4> layer = randomSpheres(6400, {8, 8, 1}, 5);
    for (glm::vec4& s : layer)
        s.z = 2.0f;
    EXPECT_EQ(SphereCells(layer, 100, 16).dimensions(), glm::ivec3(8, 8, 1));
    const SphereCells pair(std::vector<glm::vec4>{{0, 0, 0, 0.5f}, {2, 0, 0, 0.5f}}, 256, 24);
    EXPECT_EQ(pair.dimensions(), glm::ivec3(1));
    const SphereCells few(randomSpheres(50, {10, 10, 10}, 3), 512, 16);
    EXPECT_EQ(few.dimensions(), glm::ivec3(1));
    EXPECT_EQ(few.cells().size(), 1u);
    EXPECT_TRUE(SphereCells(std::vector<glm::vec4>{}).cells().empty());
}

TEST(SphereCellsTest, SpheresWithoutAFinitePositionNeitherShapeTheGridNorStretchABox) {
    std::vector<glm::vec4> spheres = randomSpheres(5000, {10, 10, 10}, 4);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    spheres[10] = {nan, 1.0f, 1.0f, 0.2f};
    spheres[20] = {std::numeric_limits<float>::infinity(), 0.0f, 0.0f, 0.2f};
    const SphereCells cells(spheres, 100, 16);
    EXPECT_EQ(cells.order().size(), spheres.size());
    for (const SphereCells::Cell& cell : cells.cells()) {
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(cell.low, glm::vec3(-0.5f))));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(cell.high, glm::vec3(10.5f))));
    }
    EXPECT_EQ(cells.dimensions(), glm::ivec3(4)); // 50 cells of 100 wanted
}

// Levels of detail draw the first spheres of each cell: a file sorted along x must still
// give a prefix spread over the whole cell, and the same one every time.
TEST(SphereCellsTest, APrefixOfACellIsAnEvenSampleOfItInAFixedOrder) {
    std::vector<glm::vec4> spheres;
    for (int i = 0; i < 4096; ++i)
        spheres.push_back({float(i) / 4096.0f, 0.5f, 0.5f, 0.001f}); // sorted along x
    const SphereCells cells(spheres, 4096, 1);
    ASSERT_EQ(cells.cells().size(), 1u);
    EXPECT_EQ(SphereCells(spheres, 4096, 1).order(), cells.order());
    double sum = 0.0;
    for (std::size_t k = 0; k < 256; ++k)
        sum += spheres[cells.order()[k]].x;
    EXPECT_NEAR(sum / 256.0, 0.5, 0.05); // the first 256 of 4096 in order would give 0.03
}
