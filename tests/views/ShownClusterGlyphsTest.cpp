#include "views/ShownClusterGlyphs.h"

#include <gtest/gtest.h>

using coalesce::views::ClusterGlyphs;
using coalesce::views::ShownClusterGlyphs;
using Indices = std::vector<std::size_t>;

namespace {

// Two ellipsoids: category 3 (cluster 1) with particles 0, 2, 5; category 1 (cluster 2)
// with 1, 3, 4, 6; particle 7 is vapour, particle 8 of a category without an ellipsoid.
ShownClusterGlyphs twoClusters() {
    ClusterGlyphs glyphs;
    glyphs.runFrame = 4;
    glyphs.ellipsoids.resize(2);
    glyphs.clusters = {1, 2};
    glyphs.categories = {3, 1};
    const std::vector<std::uint32_t> categories{3, 1, 3, 1, 1, 3, 1, 0, 2};
    return ShownClusterGlyphs(glyphs, categories);
}

} // namespace

TEST(ShownClusterGlyphsTest, AnEllipsoidsMembersAreTheParticlesOfItsCategory) {
    const ShownClusterGlyphs glyphs = twoClusters();
    EXPECT_EQ(glyphs.size(), 2u);
    EXPECT_EQ(glyphs.runFrame(), 4u);
    EXPECT_EQ(glyphs.cluster(1), 2u);
    EXPECT_EQ(glyphs.members(0), (Indices{0, 2, 5}));
    EXPECT_EQ(glyphs.members(1), (Indices{1, 3, 4, 6}));
    EXPECT_TRUE(glyphs.members(2).empty());
    EXPECT_EQ(glyphs.members(Indices{1, 0, 1, 7}), (Indices{0, 1, 2, 3, 4, 5, 6}));
    EXPECT_EQ(glyphs.members(Indices{1}), glyphs.members(1));
    EXPECT_TRUE(glyphs.isMember(6));
    EXPECT_FALSE(glyphs.isMember(7));
    EXPECT_FALSE(glyphs.isMember(8));
    EXPECT_FALSE(glyphs.isMember(9));
}

TEST(ShownClusterGlyphsTest, ClustersOfTheShownFrameFindTheirEllipsoids) {
    const ShownClusterGlyphs glyphs = twoClusters();
    using Clusters = std::vector<std::uint32_t>;
    EXPECT_EQ(glyphs.ellipsoidsOf(4, Clusters{2}), Indices{1});
    EXPECT_EQ(glyphs.ellipsoidsOf(4, Clusters{1, 2, 9}), (Indices{0, 1}));
    EXPECT_TRUE(glyphs.ellipsoidsOf(4, Clusters{}).empty());
    // The same numbers of another frame name other clusters.
    EXPECT_TRUE(glyphs.ellipsoidsOf(3, Clusters{1, 2}).empty());
}

TEST(ShownClusterGlyphsTest, AToggleAddsTheMissingMembersOrRemovesTheSelectedOnes) {
    const ShownClusterGlyphs glyphs = twoClusters();
    EXPECT_EQ(glyphs.toggledBy(1, Indices{3, 7}), (Indices{1, 4, 6}));
    EXPECT_EQ(glyphs.toggledBy(1, Indices{1, 3, 4}), (Indices{1, 3, 4}));
    EXPECT_EQ(glyphs.toggledBy(0, Indices{}), (Indices{0, 2, 5}));
    EXPECT_TRUE(glyphs.toggledBy(5, Indices{1}).empty());
}

TEST(ShownClusterGlyphsTest, NoGlyphsHaveNoMembers) {
    const ShownClusterGlyphs glyphs;
    EXPECT_EQ(glyphs.size(), 0u);
    EXPECT_FALSE(glyphs.isMember(0));
    EXPECT_TRUE(glyphs.ellipsoidsOf(0, std::vector<std::uint32_t>{1}).empty());
}
