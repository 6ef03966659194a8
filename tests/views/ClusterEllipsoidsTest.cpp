#include "views/ClusterEllipsoids.h"

#include "tests/support/HandBuiltClusterRun.h"

#include <gtest/gtest.h>

using namespace coalesce;
using views::Colouring;

namespace {

model::ParticleFrame frameAt(std::int64_t timestep) {
    model::ParticleFrame frame;
    frame.timestep = timestep;
    return frame;
}

} // namespace

TEST(ClusterEllipsoidsTest, OneEllipsoidPerClusterOfTheFrameInItsTrackColour) {
    const auto run = tests::handBuiltClusterRun();
    const glm::dvec3 offset(1.0, 2.0, 3.0);
    const auto glyphs = views::clusterEllipsoids(
        frameAt(100), *run, Colouring::byClusters(Colouring::Source::Track, ""), offset, 0.25,
        std::nullopt);
    ASSERT_TRUE(glyphs.has_value());
    ASSERT_EQ(glyphs->ellipsoids.size(), 3u);
    EXPECT_EQ(glyphs->runFrame, 1u);
    EXPECT_EQ(glyphs->clusters, (std::vector<std::uint32_t>{1, 2, 3}));
    // Frame 1: cluster 1 continues track 1, cluster 2 track 0, cluster 3 is track 2.
    EXPECT_EQ(glyphs->categories, (std::vector<std::uint32_t>{2, 1, 3}));
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(glyphs->ellipsoids[k].rgba,
                  views::render::packRgba8(Colouring::categoryColour(glyphs->categories[k])));
    const views::render::Ellipsoid& first = glyphs->ellipsoids[0];
    EXPECT_EQ(first.centre, glm::vec3(glm::dvec3(9.5, 4.25, 5.5) - offset));
    EXPECT_EQ(first.radii, glm::vec3(1.75f, 1.25f, 1.0f));
    EXPECT_NEAR(std::abs(first.orientation.w), 1.0f, 1e-6f); // identity axes
    // Cluster 3's semi-axes 0.5, 0.2, 0.1: the thin ones grow to the members' radius.
    EXPECT_EQ(glyphs->ellipsoids[2].radii, glm::vec3(0.5f, 0.25f, 0.25f));
}

TEST(ClusterEllipsoidsTest, ClusterColouringUsesTheClusterNumbers) {
    const auto run = tests::handBuiltClusterRun();
    const auto glyphs = views::clusterEllipsoids(
        frameAt(0), *run, Colouring::byClusters(Colouring::Source::Cluster, ""), {}, 0.0,
        std::nullopt);
    ASSERT_TRUE(glyphs.has_value());
    ASSERT_EQ(glyphs->ellipsoids.size(), 2u);
    EXPECT_EQ(glyphs->categories, (std::vector<std::uint32_t>{1, 2}));
    EXPECT_EQ(glyphs->ellipsoids[1].rgba, views::render::packRgba8(Colouring::categoryColour(2)));
}

TEST(ClusterEllipsoidsTest, NothingWithoutClusterColouringOrForAnotherTimestep) {
    const auto run = tests::handBuiltClusterRun();
    EXPECT_FALSE(
        views::clusterEllipsoids(frameAt(0), *run, Colouring::byType(), {}, 0.0, std::nullopt));
    EXPECT_FALSE(views::clusterEllipsoids(frameAt(50), *run,
                                          Colouring::byClusters(Colouring::Source::Cluster, ""), {},
                                          0.0, std::nullopt));
}

TEST(ClusterEllipsoidsTest, WithTendencyColoursEachEllipsoidShowsItsClustersGrowth) {
    const auto run = tests::handBuiltClusterRun();
    const views::TendencyColours tendency{{1, 1, 0}, {0, 1, 0}, {1, 0, 0}};
    const auto glyphs = views::clusterEllipsoids(
        frameAt(100), *run, Colouring::byClusters(Colouring::Source::Track, ""), {}, 0.0, tendency);
    ASSERT_TRUE(glyphs.has_value());
    ASSERT_EQ(glyphs->ellipsoids.size(), 3u);
    // Cluster 1 grew 5 → 6 (+20 %: all green), cluster 2 shrank 3 → 2, cluster 3 was born.
    EXPECT_EQ(glyphs->ellipsoids[0].rgba, views::render::packRgba8(tendency.growing));
    EXPECT_EQ(glyphs->ellipsoids[1].rgba, views::render::packRgba8(tendency.decaying));
    EXPECT_EQ(glyphs->ellipsoids[2].rgba, views::render::packRgba8(tendency.steady));
    // The categories still say which particles each stands for.
    EXPECT_EQ(glyphs->categories, (std::vector<std::uint32_t>{2, 1, 3}));
}
