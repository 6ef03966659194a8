#include "model/FlowGroupFilter.h"

#include "model/data/Error.h"

#include <cstdint>
#include <gtest/gtest.h>
#include <span>
#include <vector>

using namespace coalesce::model;

TEST(FlowGroupFilterTest, DeclaresFourIntegerParametersWithDefaults) {
    const auto values = parseParameters(FlowGroupFilter::parameters(), "", "flow groups");
    EXPECT_EQ(values.integer("min_count"), 2);
    EXPECT_EQ(values.integer("max_travel"), 5);
    EXPECT_EQ(values.integer("short_time"), 1);
    EXPECT_EQ(values.integer("large_group"), 10);
    EXPECT_THROW(parseParameters(FlowGroupFilter::parameters(), "min_count=0", "flow"), Error);
}

TEST(FlowGroupFilterTest, SmallAndSlowGroupsAreDroppedUnlessShortLivedOrLarge) {
    const auto values =
        parseParameters(FlowGroupFilter::parameters(),
                        "min_count=3,max_travel=4,short_time=2,large_group=6", "flow groups");
    const FlowGroupFilter filter(values);
    const std::vector<std::int64_t> ids{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    const auto group = [&](std::size_t travel, std::size_t count) {
        return FlowGroup{0, 10, 1, 10 + travel, std::span(ids).first(count)};
    };
    EXPECT_TRUE(filter.keeps(group(3, 3)));  // big enough and fast enough
    EXPECT_FALSE(filter.keeps(group(3, 2))); // too small, not short-lived
    EXPECT_TRUE(filter.keeps(group(2, 1)));  // too small but short-lived
    EXPECT_FALSE(filter.keeps(group(5, 5))); // too slow, not large
    EXPECT_TRUE(filter.keeps(group(5, 6)));  // too slow but large
    EXPECT_TRUE(filter.keeps(group(4, 3)));  // at both limits

    // Coupling: a large group is kept however slow, but a short-lived one is still dropped when
    // the short-time exception lies beyond the travel limit and it is small.
    const FlowGroupFilter loose(
        parseParameters(FlowGroupFilter::parameters(),
                        "min_count=3,max_travel=1,short_time=3,large_group=6", "flow groups"));
    EXPECT_FALSE(loose.keeps(group(2, 1)));
    EXPECT_FALSE(loose.keeps(group(2, 3)));
    EXPECT_TRUE(loose.keeps(group(9, 6)));

    FlowGroupList list;
    for (const FlowGroup& g : {group(3, 2), group(5, 6)})
        list.add(g.fromTrack, g.fromFrame, g.toTrack, g.toFrame, g.members);
    const FlowGroups all(std::move(list), {}, {});
    const FlowGroups kept = filter.apply(all);
    ASSERT_EQ(kept.groupCount(), 1u);
    EXPECT_EQ(kept.group(0).count(), 6u);
}
