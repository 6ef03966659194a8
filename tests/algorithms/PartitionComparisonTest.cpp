// algorithms/PartitionComparison: the adjusted Rand index and the matched clusters of two
// labellings of a frame, against hand-computed cases (the arithmetic beside each) and against
// a brute-force count over all pairs of particles on random partitions.
#include "algorithms/PartitionComparison.h"

#include "model/data/Error.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <utility>
#include <vector>

using namespace coalesce;
using algorithms::ClusterMatch;
using algorithms::comparePartitions;
using algorithms::LabelledFrame;

namespace {

struct Labelling {
    std::vector<std::int64_t> ids;
    std::vector<std::uint32_t> labels;
    LabelledFrame frame() const { return {ids, labels}; }
};

algorithms::PartitionComparison compare(const Labelling& a, const Labelling& b) {
    return comparePartitions(a.frame(), b.frame());
}

} // namespace

TEST(PartitionComparison, IdenticalPartitionsHaveIndexOneAndMatchWholly) {
    const Labelling a{{1, 2, 3, 4, 5, 6}, {1, 1, 1, 2, 2, 0}};
    const auto c = compare(a, a);
    EXPECT_DOUBLE_EQ(c.adjustedRandIndex, 1.0);
    EXPECT_EQ(c.particles, 6u);
    EXPECT_EQ(c.clustersA, 2u);
    EXPECT_EQ(c.largestA, 3u);
    // The vapour particle 6 is a singleton on both sides and not listed.
    EXPECT_EQ(c.matches, (std::vector<ClusterMatch>{{1, 1, 3, 1.0}, {2, 2, 2, 1.0}}));
}

TEST(PartitionComparison, RenumberedClustersAreTheSamePartition) {
    const Labelling a{{10, 20, 30, 40}, {1, 1, 2, 2}};
    const Labelling b{{10, 20, 30, 40}, {2, 2, 1, 1}};
    const auto c = compare(a, b);
    EXPECT_DOUBLE_EQ(c.adjustedRandIndex, 1.0);
    EXPECT_EQ(c.matches, (std::vector<ClusterMatch>{{1, 2, 2, 1.0}, {2, 1, 2, 1.0}}));
}

TEST(PartitionComparison, AFrameAllVapourIsIdenticalToItselfAndUnrelatedToClusters) {
    const Labelling vapour{{1, 2, 3, 4}, {0, 0, 0, 0}};
    const auto same = compare(vapour, vapour);
    // Both all singletons: expected = max = 0, the degenerate case, identical → 1.
    EXPECT_DOUBLE_EQ(same.adjustedRandIndex, 1.0);
    EXPECT_EQ(same.clustersA, 0u);
    EXPECT_EQ(same.largestA, 0u);
    EXPECT_TRUE(same.matches.empty());
    // B pairs {1,2}: index 0, ΣA = 0, ΣB = 1, C(4,2) = 6, expected 0·1/6 = 0,
    // max (0+1)/2 = 0.5 → ARI (0 − 0)/(0.5 − 0) = 0.
    const Labelling pair{{1, 2, 3, 4}, {1, 1, 0, 0}};
    const auto c = compare(vapour, pair);
    EXPECT_DOUBLE_EQ(c.adjustedRandIndex, 0.0);
    EXPECT_EQ(c.clustersB, 1u);
    EXPECT_EQ(c.largestB, 2u);
    EXPECT_TRUE(c.matches.empty());
}

TEST(PartitionComparison, OneClusterEachSideIsIdentical) {
    // Both one cluster: ΣA = ΣB = C(3,2) = 3 = all pairs, expected = max = 3 → 1 by definition.
    const auto c = compare({{1, 2, 3}, {1, 1, 1}}, {{1, 2, 3}, {7, 7, 7}});
    EXPECT_DOUBLE_EQ(c.adjustedRandIndex, 1.0);
    EXPECT_EQ(c.matches, (std::vector<ClusterMatch>{{1, 7, 3, 1.0}}));
}

TEST(PartitionComparison, SplitClustersGiveTheHandComputedIndexAndJaccards) {
    // A: {1,2,3} {4,5,6}; B: {1,2} {3,4} {5,6}. Cells: (1,1)=2, (1,2)=1, (2,2)=1, (2,3)=2.
    // index = C(2,2)+C(2,2) = 2; ΣA = 3+3 = 6; ΣB = 1+1+1 = 3; C(6,2) = 15;
    // expected = 6·3/15 = 1.2; max = (6+3)/2 = 4.5; ARI = (2 − 1.2)/(4.5 − 1.2) = 8/33.
    const auto c =
        compare({{1, 2, 3, 4, 5, 6}, {1, 1, 1, 2, 2, 2}}, {{1, 2, 3, 4, 5, 6}, {1, 1, 2, 2, 3, 3}});
    EXPECT_NEAR(c.adjustedRandIndex, 8.0 / 33.0, 1e-12);
    EXPECT_EQ(c.clustersA, 2u);
    EXPECT_EQ(c.clustersB, 3u);
    EXPECT_EQ(c.largestB, 2u);
    // Jaccard: (1,1) 2/(3+2−2) = 2/3, (1,2) 1/(3+2−1) = 1/4, (2,2) 1/4, (2,3) 2/3.
    EXPECT_EQ(c.matches,
              (std::vector<ClusterMatch>{
                  {1, 1, 2, 2.0 / 3.0}, {1, 2, 1, 0.25}, {2, 2, 1, 0.25}, {2, 3, 2, 2.0 / 3.0}}));
}

TEST(PartitionComparison, AParticleMissingFromOneFrameIsVapourThere) {
    // A has 1..4: {1,2} {3,4}; B has 2..5: {2,3,4}, 5 vapour. Union 1..5, C(5,2) = 10.
    // With the missing as singletons: A {1,2} {3,4} {5}, ΣA = 2; B {2,3,4} {1} {5}, ΣB = 3.
    // Cells: (1,1) = {2}, (2,1) = {3,4}: index = C(2,2) = 1. expected = 2·3/10 = 0.6;
    // max = 2.5; ARI = 0.4/1.9 = 4/19.
    const auto c = compare({{1, 2, 3, 4}, {1, 1, 2, 2}}, {{2, 3, 4, 5}, {1, 1, 1, 0}});
    EXPECT_EQ(c.particles, 5u);
    EXPECT_NEAR(c.adjustedRandIndex, 4.0 / 19.0, 1e-12);
    EXPECT_EQ(c.largestA, 2u);
    EXPECT_EQ(c.largestB, 3u);
    // Jaccard over each frame's own clusters: (1,1) 1/(2+3−1) = 1/4, (2,1) 2/(2+3−2) = 2/3.
    EXPECT_EQ(c.matches, (std::vector<ClusterMatch>{{1, 1, 1, 0.25}, {2, 1, 2, 2.0 / 3.0}}));
}

TEST(PartitionComparison, MalformedFramesAreRefused) {
    EXPECT_THROW(compare({{1, 2}, {1}}, {{1}, {1}}), model::Error);
    EXPECT_THROW(compare({{2, 1}, {1, 1}}, {{1}, {1}}), model::Error);
    EXPECT_THROW(compare({{1}, {1}}, {{3, 3}, {1, 1}}), model::Error);
}

TEST(PartitionComparison, AgreesWithBruteForcePairCountingOnRandomPartitions) {
    std::mt19937 random(14);
    for (int trial = 0; trial < 200; ++trial) {
        const int range = 5 + int(random() % 60);
        const std::uint32_t clusters = 1 + random() % 6;
        Labelling a, b;
        for (int id = 0; id < range; ++id) {
            // Each run misses some particles; labels 0..clusters with vapour about as often.
            if (random() % 5 != 0) {
                a.ids.push_back(id);
                a.labels.push_back(random() % (clusters + 1));
            }
            if (random() % 5 != 0) {
                b.ids.push_back(id);
                b.labels.push_back(random() % (clusters + 1));
            }
        }
        // Brute force: each particle's cluster key, a vapour or missing one its own.
        std::map<std::int64_t, std::pair<std::int64_t, std::int64_t>> key;
        for (int id = 0; id < range; ++id)
            key[id] = {-1 - id, -1 - id};
        for (std::size_t i = 0; i < a.ids.size(); ++i)
            if (a.labels[i] != 0)
                key[a.ids[i]].first = a.labels[i];
        for (std::size_t i = 0; i < b.ids.size(); ++i)
            if (b.labels[i] != 0)
                key[b.ids[i]].second = b.labels[i];
        std::vector<std::int64_t> present;
        for (int id = 0; id < range; ++id)
            if (std::ranges::binary_search(a.ids, id) || std::ranges::binary_search(b.ids, id))
                present.push_back(id);
        double together = 0, apart = 0, onlyA = 0, onlyB = 0;
        std::map<std::pair<std::int64_t, std::int64_t>, std::uint64_t> shared;
        for (std::size_t i = 0; i < present.size(); ++i) {
            const auto [ka, kb] = key[present[i]];
            if (ka > 0 && kb > 0)
                ++shared[{ka, kb}];
            for (std::size_t j = i + 1; j < present.size(); ++j) {
                const bool sameA = ka == key[present[j]].first;
                const bool sameB = kb == key[present[j]].second;
                together += sameA && sameB;
                apart += !sameA && !sameB;
                onlyA += sameA && !sameB;
                onlyB += !sameA && sameB;
            }
        }
        // ARI from the four pair counts (Hubert & Arabie's form without the table).
        const double denominator =
            (apart + onlyB) * (onlyB + together) + (apart + onlyA) * (onlyA + together);
        const double expected =
            denominator == 0 ? 1.0 : 2 * (apart * together - onlyA * onlyB) / denominator;

        const auto c = compare(a, b);
        EXPECT_EQ(c.particles, present.size());
        EXPECT_NEAR(c.adjustedRandIndex, expected, 1e-9) << "trial " << trial;
        ASSERT_EQ(c.matches.size(), shared.size()) << "trial " << trial;
        for (const ClusterMatch& m : c.matches)
            EXPECT_EQ(m.shared, (shared[{m.clusterA, m.clusterB}])) << "trial " << trial;
    }
}
