// The flat rows behind tracks, events and flow groups.
#include "model/data/JaggedArray.h"

#include <gtest/gtest.h>
#include <vector>

using coalesce::model::JaggedArray;

namespace {

std::vector<int> row(const JaggedArray<int>& array, std::size_t r) {
    return {array[r].begin(), array[r].end()};
}

} // namespace

TEST(JaggedArrayTest, RowsKeepTheirOwnLengthsIncludingEmptyOnes) {
    JaggedArray<int> array{{1, 2, 3}, {}, {4}};
    const std::vector<int> more{5, 6};
    array.pushBack(more);
    array.pushBack(2, 9);
    array.startRow();
    array.appendToLastRow(7);
    array.appendToLastRow(8);
    ASSERT_EQ(array.size(), 6u);
    EXPECT_EQ(row(array, 0), (std::vector<int>{1, 2, 3}));
    EXPECT_TRUE(array[1].empty());
    EXPECT_EQ(row(array, 2), (std::vector<int>{4}));
    EXPECT_EQ(row(array, 3), (std::vector<int>{5, 6}));
    EXPECT_EQ(row(array, 4), (std::vector<int>{9, 9}));
    EXPECT_EQ(row(array, 5), (std::vector<int>{7, 8}));
    EXPECT_EQ(array.values().size(), 10u);
}

TEST(JaggedArrayTest, RowsLaidOutInAdvanceCanBeFilledInPlace) {
    JaggedArray<int> array;
    array.pushBack(3, 0);
    array.pushBack(1, 0);
    array.mutableRow(0)[2] = 5;
    array.mutableRow(1)[0] = 6;
    EXPECT_EQ(array, (JaggedArray<int>{{0, 0, 5}, {6}}));
    EXPECT_NE(array, (JaggedArray<int>{{0, 0, 5, 6}}));
    EXPECT_TRUE(JaggedArray<int>().empty());
}
