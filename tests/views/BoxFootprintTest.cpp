// The window footprint of culling cells' boxes: rectangle and nearest depth of the corners.

#include "views/render/BoxFootprint.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using coalesce::views::render::boxCorner;
using coalesce::views::render::boxFootprint;

TEST(BoxFootprintTest, CornersCountInBinary) {
    const glm::vec3 low(1.0f, 2.0f, 3.0f), high(4.0f, 5.0f, 6.0f);
    EXPECT_EQ(boxCorner(low, high, 0), glm::dvec3(1.0, 2.0, 3.0));
    EXPECT_EQ(boxCorner(low, high, 5), glm::dvec3(4.0, 2.0, 6.0));
    EXPECT_EQ(boxCorner(low, high, 7), glm::dvec3(4.0, 5.0, 6.0));
}

TEST(BoxFootprintTest, AnOrthographicBoxMapsToItsRectangleAndNearestDepth) {
    // x, y in [−10, 10] onto 200 × 100 pixels; eye-space z from −1 (depth 0) to −21 (depth 1).
    const glm::dmat4 projection = glm::ortho(-10.0, 10.0, -10.0, 10.0, 1.0, 21.0);
    const auto f = boxFootprint({-5.0f, 0.0f, -11.0f}, {5.0f, 10.0f, -6.0f}, projection,
                                glm::dvec2(200.0, 100.0));
    ASSERT_TRUE(f);
    EXPECT_NEAR(f->low.x, 50.0, 1e-9);
    EXPECT_NEAR(f->high.x, 150.0, 1e-9);
    EXPECT_NEAR(f->low.y, 50.0, 1e-9);
    EXPECT_NEAR(f->high.y, 100.0, 1e-9);
    EXPECT_NEAR(f->nearestDepth, 0.25, 1e-9); // z = −6
}

TEST(BoxFootprintTest, ABoxReachingBehindTheEyeHasNone) {
    const glm::dmat4 projection = glm::perspective(1.0, 1.0, 0.1, 100.0);
    EXPECT_TRUE(
        boxFootprint({-1.0f, -1.0f, -5.0f}, {1.0f, 1.0f, -3.0f}, projection, glm::dvec2(100.0)));
    EXPECT_FALSE(
        boxFootprint({-1.0f, -1.0f, -5.0f}, {1.0f, 1.0f, 2.0f}, projection, glm::dvec2(100.0)));
}
