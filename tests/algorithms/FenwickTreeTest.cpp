// Prefix sums of the Fenwick tree against a plain running sum.
#include "algorithms/FenwickTree.h"

#include <gtest/gtest.h>
#include <numeric>
#include <random>

using coalesce::algorithms::FenwickTree;

TEST(FenwickTreeTest, PrefixSumsFollowPointUpdates) {
    std::mt19937 random(3);
    FenwickTree<std::int64_t> tree(37);
    std::vector<std::int64_t> values(37, 0);
    for (int update = 0; update < 500; ++update) {
        const std::size_t position = random() % values.size();
        const std::int64_t value = std::int64_t(random() % 21) - 10;
        tree.add(position, value);
        values[position] += value;
        const std::size_t end = random() % (values.size() + 1);
        ASSERT_EQ(tree.prefixSum(end),
                  std::accumulate(values.begin(), values.begin() + end, std::int64_t{0}));
    }
    EXPECT_EQ(tree.prefixSum(0), 0);
}

TEST(FenwickTreeTest, ResetEmptiesEveryPosition) {
    FenwickTree<std::uint64_t> tree(4);
    tree.add(3, 7);
    tree.reset(9);
    EXPECT_EQ(tree.prefixSum(9), 0u);
    tree.add(8, 2);
    EXPECT_EQ(tree.prefixSum(9), 2u);
    EXPECT_EQ(tree.prefixSum(8), 0u);
}
