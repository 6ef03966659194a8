// Who exchanges with whom: molecules summed over groups both ways, excursions and tracks not
// shown left out.
#include "algorithms/TrackExchanges.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::TrackExchanges;

TEST(TrackExchangesTest, SumsTheMoleculesOfEveryGroupBetweenTwoTracksBothWays) {
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {9, 9, 9}}, {0, {5, 5, 5}}, {0, {4, 4, 4}}},
        {{0, 0, 1, 1, 3}, {1, 1, 0, 2, 2}, {0, 1, 1, 2, 4}, {2, 0, 0, 1, 1}});
    const TrackExchanges exchanges(3, graph.groups, tests::allGroups(graph.groups),
                                   {true, true, true});
    ASSERT_EQ(exchanges.partners(0).size(), 2u);
    EXPECT_EQ(exchanges.partners(0)[0].track, 1u);
    EXPECT_EQ(exchanges.partners(0)[0].molecules, 9.0);
    EXPECT_EQ(exchanges.partners(0)[1].track, 2u);
    EXPECT_EQ(exchanges.partners(0)[1].molecules, 1.0);
    ASSERT_EQ(exchanges.partners(1).size(), 1u);
    EXPECT_EQ(exchanges.partners(1)[0].molecules, 9.0);
}

TEST(TrackExchangesTest, LeavesOutExcursionsGroupsNotShownAndTracksNotShown) {
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph({{0, {9, 9, 9, 9}}, {0, {5, 5, 5, 5}}, {0, {4, 4, 4, 4}}},
                                      {{0, 0, 0, 3, 2}, {0, 0, 1, 1, 3}, {1, 1, 2, 2, 1}});
    // Group 1 (0 -> 1) is not shown; track 2 is not shown.
    const std::vector<std::uint32_t> shown{0, 2};
    const TrackExchanges exchanges(3, graph.groups, shown, {true, true, false});
    EXPECT_TRUE(exchanges.partners(0).empty());
    EXPECT_TRUE(exchanges.partners(1).empty());
    EXPECT_TRUE(exchanges.partners(2).empty());
}
