// Testing a pixel rectangle against one read-back level of the max-depth pyramid: hidden
// only when every texel it touches is nearer than it, with the last texel of a row or
// column standing for the pixels the halved sizes leave over.
#include "views/render/DepthPyramidLevel.h"

#include <gtest/gtest.h>

using coalesce::views::render::DepthPyramidLevel;

namespace {

// Level 1 (2 × 2 pixel texels) of a 9 × 5 pixel target: 4 × 2 texels, the last column
// covering pixels 6 to 8 and the last row pixels 2 to 4.
DepthPyramidLevel levelOne() {
    DepthPyramidLevel level;
    level.level = 1;
    level.width = 4;
    level.height = 2;
    level.farthest = {0.2f, 0.2f, 0.2f, 0.9f,  // bottom row
                      0.2f, 0.2f, 0.2f, 0.2f}; // top row
    return level;
}

} // namespace

TEST(DepthPyramidLevelTest, HiddenOnlyBehindEveryTexelItTouches) {
    const DepthPyramidLevel level = levelOne();
    EXPECT_TRUE(level.hides({0.0, 0.0}, {5.9, 4.0}, 0.5));
    EXPECT_FALSE(level.hides({0.0, 0.0}, {5.9, 4.0}, 0.2)); // level with the occluders
    // Pixel 6 is the first of the last column, whose occluders reach only to 0.9.
    EXPECT_FALSE(level.hides({0.0, 0.0}, {6.0, 1.0}, 0.5));
    EXPECT_TRUE(level.hides({0.0, 0.0}, {6.0, 1.0}, 0.95));
}

TEST(DepthPyramidLevelTest, TheLastTexelCoversTheLeftOverPixelsAndOffLevelCoordinatesClamp) {
    const DepthPyramidLevel level = levelOne();
    // Pixel row 4 is beyond 2 texels of 2 pixels, so it belongs to the top row.
    EXPECT_TRUE(level.hides({0.0, 4.5}, {5.0, 4.5}, 0.5));
    // Off the level: to the right lands in the last column (0.9 in the bottom row).
    EXPECT_FALSE(level.hides({50.0, 0.0}, {60.0, 0.5}, 0.5));
    EXPECT_TRUE(level.hides({-10.0, -10.0}, {1.0, 1.0}, 0.5));
}

TEST(DepthPyramidLevelTest, EmptyLevelsAndInvertedOrNanRectanglesHideNothing) {
    EXPECT_FALSE(DepthPyramidLevel{}.hides({0.0, 0.0}, {1.0, 1.0}, 1.0));
    const DepthPyramidLevel level = levelOne();
    EXPECT_FALSE(level.hides({3.0, 0.0}, {1.0, 1.0}, 0.5));
    EXPECT_FALSE(level.hides({0.0, 0.0}, {1.0, 1.0}, std::nan("")));
    EXPECT_FALSE(level.hides({std::nan(""), 0.0}, {1.0, 1.0}, 0.5));
}
