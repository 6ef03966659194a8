// A cluster's tendency: the growth rate relative to its previous size (none at a birth) and
// the colour that blends steady into growing or decaying, complete at the saturating rate.
#include "views/ClusterTendency.h"

#include "tests/support/HandBuiltClusterRun.h"

#include <gtest/gtest.h>

using namespace coalesce;
using views::tendencyColour;

namespace {

const views::TendencyColours kColours{{1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};

void expectColour(const glm::vec3& actual, const glm::vec3& expected) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], 1e-6f) << "channel " << c;
}

} // namespace

TEST(ClusterTendencyTest, TheRateIsTheSizeChangeOverThePreviousSize) {
    const auto run = tests::handBuiltClusterRun();
    EXPECT_DOUBLE_EQ(*views::growthRate(*run, 1, 1), 1.0 / 5.0);  // track 1: 5 → 6
    EXPECT_DOUBLE_EQ(*views::growthRate(*run, 1, 2), -1.0 / 3.0); // track 0: 3 → 2
    EXPECT_EQ(views::growthRate(*run, 1, 3), std::nullopt);       // track 2 is born
    EXPECT_EQ(views::growthRate(*run, 0, 1), std::nullopt);       // the first frame
}

TEST(ClusterTendencyTest, ColoursBlendFromSteadyAndSaturateAtTheSaturatingRate) {
    const double full = views::kSaturatingGrowthRate;
    expectColour(tendencyColour(0.0, kColours), kColours.steady);
    expectColour(tendencyColour(std::nullopt, kColours), kColours.steady); // a birth
    expectColour(tendencyColour(full, kColours), kColours.growing);
    expectColour(tendencyColour(3.0 * full, kColours), kColours.growing);
    expectColour(tendencyColour(-full, kColours), kColours.decaying);
    expectColour(tendencyColour(-1.0, kColours), kColours.decaying);
    expectColour(tendencyColour(full / 2.0, kColours), {0.5f, 1.0f, 0.0f});
    expectColour(tendencyColour(-full / 4.0, kColours), {1.0f, 0.75f, 0.0f});
}
