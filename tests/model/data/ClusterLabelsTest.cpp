#include "model/data/ClusterLabels.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>

using coalesce::model::ClusterLabels;

namespace {
constexpr auto kNone = ClusterLabels::kIneligible;
}

TEST(ClusterLabelsTest, ClustersAreNumberedByTheirFirstParticleAndSmallOnesGetZero) {
    // Components {0, 3}, {1}, {2, 4, 5}; particle 6 takes no part.
    const ClusterLabels labels({3, 1, 5, 3, 5, 5, kNone}, 2);
    EXPECT_EQ(labels.labels(), (std::vector<std::uint32_t>{1, 0, 2, 1, 2, 2, 0}));
    EXPECT_EQ(labels.sizes(), (std::vector<std::uint32_t>{2, 3}));
    EXPECT_EQ(labels.clusterCount(), 2u);
}

TEST(ClusterLabelsTest, MinSizeOneKeepsMonomersButNotIneligibleParticles) {
    const ClusterLabels labels({0, 1, kNone}, 1);
    EXPECT_EQ(labels.labels(), (std::vector<std::uint32_t>{1, 2, 0}));
}

TEST(ClusterLabelsTest, ARepresentativeOutsideTheParticlesIsAnError) {
    EXPECT_THROW(ClusterLabels({0, 7}, 2), coalesce::model::Error);
}

TEST(ClusterLabelsTest, FromLabelsRefusesOutOfRangeAndEmptyClusters) {
    using coalesce::model::Error;
    EXPECT_THROW(ClusterLabels::fromLabels({0, 3}, 2), Error);
    EXPECT_THROW(ClusterLabels::fromLabels({0, 2}, 2), Error); // cluster 1 empty
    EXPECT_EQ(ClusterLabels::fromLabels({2, 1, 2}, 2).sizes(), (std::vector<std::uint32_t>{1, 2}));
}
