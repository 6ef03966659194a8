// The flow-group arrows: one per shown group while the frame lies in [t_e, t_v], its middle the
// fraction (f − t_e) / (t_v − t_e) of the way from the mean departure to the mean arrival,
// pointing along it, sized by the cube root of the count, red to blue by the share of its
// source cluster it carries.
#include "views/FlowGroupArrows.h"

#include "tests/support/FlowGroupClusterRun.h"

#include <gtest/gtest.h>

using namespace coalesce;
using tests::kFlowFrom;
using tests::kFlowTo;

namespace {

const std::vector<std::uint32_t> kShown{0};

} // namespace

TEST(FlowGroupArrowsTest, AnArrowMovesFromTheDepartureToTheArrivalWhileTheGroupTravels) {
    const auto run = tests::flowGroupClusterRun(1);
    const glm::dvec3 offset(1.0, 2.0, 3.0);
    for (std::size_t f = 0; f < tests::kFlowFrames; ++f) {
        const views::FlowGroupArrows arrows = views::flowGroupArrows(*run, kShown, f, offset, 0.5);
        if (f < kFlowFrom || f > kFlowTo) {
            EXPECT_TRUE(arrows.arrows.empty()) << "frame " << f;
            continue;
        }
        ASSERT_EQ(arrows.arrows.size(), 1u) << "frame " << f;
        EXPECT_EQ(arrows.groups, (std::vector<std::size_t>{0}));
        const views::render::Arrow& arrow = arrows.arrows[0];
        const double along = double(f - kFlowFrom) / double(kFlowTo - kFlowFrom);
        const glm::dvec3 middle =
            glm::mix(tests::kSourceCentre, tests::kTargetCentre, along) - offset;
        const glm::dvec3 base(arrow.base), tip(arrow.tip);
        EXPECT_NEAR(glm::length(0.5 * (base + tip) - middle), 0.0, 1e-5) << "frame " << f;
        // Along +x, 3 molecule radii long for one molecule.
        EXPECT_NEAR(tip.x - base.x, 1.5, 1e-5);
        EXPECT_NEAR(glm::length(glm::dvec2(tip.y - base.y, tip.z - base.z)), 0.0, 1e-6);
    }
}

TEST(FlowGroupArrowsTest, SizeGrowsWithTheCubeRootOfTheCountAndColourWithTheCarriedShare) {
    for (const std::uint32_t movers : {1u, 4u, 8u}) {
        const auto run = tests::flowGroupClusterRun(movers);
        EXPECT_DOUBLE_EQ(views::carriedFraction(*run, 0), movers / 8.0);
        const auto arrows = views::flowGroupArrows(*run, kShown, 3, {}, 1.0);
        ASSERT_EQ(arrows.arrows.size(), 1u);
        const views::render::Arrow& arrow = arrows.arrows[0];
        const double scale = std::cbrt(double(movers));
        EXPECT_NEAR(glm::length(arrow.tip - arrow.base), 3.0 * scale, 1e-5);
        EXPECT_NEAR(arrow.shaftRadius, 0.3 * scale, 1e-6);
        EXPECT_NEAR(arrow.headRadius, 0.7 * scale, 1e-6);
        EXPECT_EQ(arrow.rgba, views::render::packRgba8(views::flowGroupColour(movers / 8.0)));
    }
    const glm::vec3 none = views::flowGroupColour(0.0), all = views::flowGroupColour(1.0);
    EXPECT_GT(none.r, 2.0f * none.b); // red
    EXPECT_GT(all.b, 2.0f * all.r);   // blue
    EXPECT_EQ(views::flowGroupColour(-1.0), none);
    EXPECT_EQ(views::flowGroupColour(2.0), all);
}

TEST(FlowGroupArrowsTest, OnlyShownGroupsWithADirectionGetArrows) {
    const auto run = tests::flowGroupClusterRun(2);
    EXPECT_TRUE(views::flowGroupArrows(*run, {}, 3, {}, 1.0).arrows.empty());
    const std::vector<std::uint32_t> beyond{7};
    EXPECT_TRUE(views::flowGroupArrows(*run, beyond, 3, {}, 1.0).arrows.empty());
}
