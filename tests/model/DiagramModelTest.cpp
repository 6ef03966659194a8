// The diagram's model pieces: the filter's table and choices, the ID-order baseline layout and
// the per-run diagram state in the Workbench.
#include "model/DiagramFilter.h"
#include "model/DiagramLayout.h"
#include "model/DiagramState.h"
#include "model/data/Error.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace coalesce::model;

namespace {

// Tracks 0 (sizes 2, 3), 1 (sizes 12, 20, 16) and 2 (size 4) over three frames.
ClusterTracks threeTracks() {
    JaggedArray<std::uint32_t> sizes;
    for (const auto& row : std::vector<std::vector<std::uint32_t>>{{2, 3}, {12, 20, 16}, {4}})
        sizes.pushBack(std::span(row));
    return ClusterTracks({{0, 1}, {0, 1, 2}, {1}}, {0, 0, 2}, std::move(sizes), {});
}

FlowGroups groupsBetween(std::initializer_list<std::array<std::uint32_t, 5>> keys) {
    FlowGroupList list;
    std::vector<std::int64_t> ids{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
    for (const auto& [from, fromFrame, to, toFrame, count] : keys)
        list.add(from, fromFrame, to, toFrame, std::span(ids).first(count));
    return FlowGroups(std::move(list), {}, {});
}

} // namespace

TEST(DiagramFilterTest, DeclaresTheTrackSizeBeforeTheFlowGroupFilter) {
    const auto& parameters = DiagramFilter::parameters();
    ASSERT_EQ(parameters.size(), 5u);
    EXPECT_EQ(parameters[0].key, "min_track_size");
    EXPECT_EQ(parameters[1].key, "min_count");
    EXPECT_THROW(parseParameters(parameters, "min_track_size=0", "diagram"), Error);
}

TEST(DiagramFilterTest, ShowsTracksThatEverReachTheMinimumSize) {
    const DiagramFilter filter(
        parseParameters(DiagramFilter::parameters(), "min_track_size=4", "diagram"));
    EXPECT_EQ(filter.shownTracks(threeTracks()), (std::vector<bool>{false, true, true}));
}

TEST(DiagramFilterTest, ShowsGroupsBetweenShownTracksThatTheFlowFilterKeeps) {
    const DiagramFilter filter(parseParameters(
        DiagramFilter::parameters(), "min_track_size=4,min_count=3,short_time=0", "diagram"));
    const FlowGroups groups = groupsBetween({{0, 0, 1, 1, 5},   // from a hidden track
                                             {1, 0, 2, 1, 5},   // shown
                                             {1, 0, 2, 1, 2},   // too small
                                             {2, 0, 1, 2, 4}}); // shown
    EXPECT_EQ(filter.shownGroups(groups, {false, true, true}), (std::vector<std::uint32_t>{1, 3}));
}

TEST(DiagramLayoutTest, IdOrderStacksShownTracksInSlotsOfTheirThickestPoint) {
    const DiagramLayout layout = idOrderLayout(threeTracks(), {false, true, true});
    ASSERT_EQ(layout.centre.size(), 3u);
    EXPECT_FALSE(layout.shows(0));
    const double slot1 = std::sqrt(20.0) + kDiagramLineGap;
    const double slot2 = 2.0 + kDiagramLineGap;
    EXPECT_DOUBLE_EQ(layout.centre[1], slot1 / 2);
    EXPECT_DOUBLE_EQ(layout.centre[2], slot1 + slot2 / 2);
    EXPECT_DOUBLE_EQ(layout.height, slot1 + slot2);
    EXPECT_EQ(layout, idOrderLayout(threeTracks(), {false, true, true}));
    EXPECT_NE(layout, idOrderLayout(threeTracks(), {true, true, true}));
}

TEST(DiagramStateTest, OrderNamesRoundTrip) {
    for (const auto order : {DiagramState::Order::Layout, DiagramState::Order::Id})
        EXPECT_EQ(diagramOrderNamed(diagramOrderName(order)), order);
    EXPECT_FALSE(diagramOrderNamed("crossings"));
}

TEST(DiagramLayoutTest, MovedTracksTakeTheirDroppedCentresWithinTheLayout) {
    const DiagramLayout base = idOrderLayout(threeTracks(), {false, true, true});
    const DiagramLayout moved =
        withMovedTracks(base, {{0, 3.0}, {1, base.height + 50.0}, {2, 1.5}});
    EXPECT_FALSE(moved.shows(0)); // hidden by the filter: the move waits
    EXPECT_DOUBLE_EQ(moved.centre[1], base.height);
    EXPECT_DOUBLE_EQ(moved.centre[2], 1.5);
    EXPECT_DOUBLE_EQ(moved.height, base.height);
    EXPECT_EQ(withMovedTracks(base, {}), base);
}
