// Overlap counts of the join by position and the join by sorted ID against a brute-force count,
// and the checks of a frame's IDs.
#include "algorithms/OverlapMatrix.h"

#include "model/data/Error.h"
#include "tests/support/GroupedFrame.h"

#include <gtest/gtest.h>
#include <map>
#include <numeric>
#include <random>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

std::vector<OverlapMatrix::Entry> bruteForce(const std::vector<std::int64_t>& earlierIds,
                                             const model::ClusterLabels& earlier,
                                             const std::vector<std::int64_t>& laterIds,
                                             const model::ClusterLabels& later) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> counts;
    for (std::size_t i = 0; i < earlierIds.size(); ++i)
        for (std::size_t j = 0; j < laterIds.size(); ++j)
            if (earlierIds[i] == laterIds[j] && earlier.label(i) != 0 && later.label(j) != 0)
                ++counts[{earlier.label(i), later.label(j)}];
    std::vector<OverlapMatrix::Entry> entries;
    for (const auto& [pair, count] : counts)
        entries.push_back({pair.first, pair.second, count});
    return entries;
}

OverlapMatrix joinedById(const std::vector<std::int64_t>& earlierIds,
                         const model::ClusterLabels& earlier,
                         const std::vector<std::int64_t>& laterIds,
                         const model::ClusterLabels& later) {
    OverlapMatrix::SortedLabels a, b;
    OverlapMatrix::sortById(earlierIds, earlier.labels(), a);
    OverlapMatrix::sortById(laterIds, later.labels(), b);
    return OverlapMatrix(a, b);
}

} // namespace

TEST(OverlapMatrixTest, RandomFramesGiveTheBruteForceCountsByPositionAndById) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> group(0, 5);
    std::bernoulli_distribution present(0.8);
    std::size_t entries = 0;
    for (int round = 0; round < 50; ++round) {
        std::vector<std::int64_t> ids;
        std::vector<int> before, after;
        for (std::int64_t id = 1; id <= 40; ++id) {
            ids.push_back(id * 3);
            before.push_back(group(rng));
            after.push_back(group(rng));
        }
        const model::ClusterLabels earlier = tests::labelsOfGroups(before),
                                   later = tests::labelsOfGroups(after);
        const auto expected = bruteForce(ids, earlier, ids, later);
        entries += expected.size();
        EXPECT_EQ(OverlapMatrix(earlier.labels(), later).entries(), expected);
        EXPECT_EQ(joinedById(ids, earlier, ids, later).entries(), expected);

        // Another order and set for the later frame: only the join by ID applies.
        std::vector<std::int64_t> laterIds;
        std::vector<int> laterGroups;
        for (std::size_t i = 0; i < ids.size(); ++i)
            if (present(rng)) {
                laterIds.push_back(ids[i]);
                laterGroups.push_back(after[i]);
            }
        laterIds.push_back(1000); // in the later frame only
        laterGroups.push_back(1);
        std::vector<std::size_t> order(laterIds.size());
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), rng);
        std::vector<std::int64_t> shuffledIds;
        std::vector<int> shuffledGroups;
        for (const std::size_t i : order) {
            shuffledIds.push_back(laterIds[i]);
            shuffledGroups.push_back(laterGroups[i]);
        }
        const model::ClusterLabels shuffled = tests::labelsOfGroups(shuffledGroups);
        EXPECT_EQ(joinedById(ids, earlier, shuffledIds, shuffled).entries(),
                  bruteForce(ids, earlier, shuffledIds, shuffled));
    }
    EXPECT_GT(entries, 500u);
}

TEST(OverlapMatrixTest, RepeatedIdsAndMismatchedLengthsAreRejected) {
    const std::vector<std::int64_t> repeated = {5, 2, 9, 2};
    const model::ClusterLabels four = tests::labelsOfGroups({1, 1, 0, 2});
    EXPECT_THROW(OverlapMatrix::checkFrame(repeated, four), model::Error);
    EXPECT_THROW(OverlapMatrix::requireUniqueIds(std::vector<std::int64_t>{1, 1}), model::Error);
    const std::vector<std::int64_t> three = {9, 2, 5};
    EXPECT_THROW(OverlapMatrix::checkFrame(three, four), model::Error);
    EXPECT_NO_THROW(OverlapMatrix::checkFrame(std::vector<std::int64_t>{9, 2, 5, 7}, four));
    EXPECT_THROW(OverlapMatrix(std::vector<std::uint32_t>{1, 1, 0}, four), model::Error);
}
