// Rows placed at their anchors: exactly there when they have room, pushed apart just enough
// (about the weighted mean) when not, in their order, never above the top, rows without anchors
// carried along; tracks sharing a row stay together.
#include "algorithms/AnchoredRows.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::placeRowsAtAnchors;
using algorithms::TrackAnchor;

namespace {

// Four tracks of size 9 (slot 3 + 1 = 4 units), the first three alive together, the fourth
// after the first (sharing its row); packed one row each: centres 2, 6, 10 and 2.
struct Packed {
    tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {9, 9, 9}}, {0, {9, 9, 9, 9, 9, 9}}, {0, {9, 9, 9, 9, 9, 9}}, {5, {9}}}, {});
    model::DiagramLayout layout{{2.0, 6.0, 10.0, 2.0}, 12.0};
};

} // namespace

TEST(AnchoredRowsTest, RowsWithRoomSitAtTheirAnchors) {
    const Packed packed;
    const std::vector<TrackAnchor> anchors{{20.0, 1.0}, {40.0, 1.0}, {60.0, 1.0}, {20.0, 1.0}};
    const model::DiagramLayout placed =
        placeRowsAtAnchors(packed.graph.tracks, packed.layout, anchors);
    EXPECT_DOUBLE_EQ(placed.centre[0], 20.0);
    EXPECT_DOUBLE_EQ(placed.centre[1], 40.0);
    EXPECT_DOUBLE_EQ(placed.centre[2], 60.0);
    EXPECT_DOUBLE_EQ(placed.centre[3], 20.0);
    EXPECT_DOUBLE_EQ(placed.height, 62.0);
}

TEST(AnchoredRowsTest, RowsAnchoredTooCloseArePushedApartAboutTheirWeightedMeanInOrder) {
    const Packed packed;
    // All three rows want 30; the second weighs most, so the three sit about it, 4 apart.
    const std::vector<TrackAnchor> anchors{{30.0, 1.0}, {30.0, 10.0}, {30.0, 1.0}};
    const model::DiagramLayout placed =
        placeRowsAtAnchors(packed.graph.tracks, packed.layout, anchors);
    EXPECT_DOUBLE_EQ(placed.centre[0], 26.0);
    EXPECT_DOUBLE_EQ(placed.centre[1], 30.0);
    EXPECT_DOUBLE_EQ(placed.centre[2], 34.0);
    EXPECT_DOUBLE_EQ(placed.centre[3], placed.centre[0]); // its row, no anchor of its own
    // Anchors in the wrong order for the rows: the rows keep theirs, pooled at the mean.
    const std::vector<TrackAnchor> crossed{{50.0, 1.0}, {30.0, 1.0}, {10.0, 1.0}};
    const model::DiagramLayout kept =
        placeRowsAtAnchors(packed.graph.tracks, packed.layout, crossed);
    EXPECT_DOUBLE_EQ(kept.centre[0], 26.0);
    EXPECT_DOUBLE_EQ(kept.centre[1], 30.0);
    EXPECT_DOUBLE_EQ(kept.centre[2], 34.0);
}

TEST(AnchoredRowsTest, NoRowGoesAboveTheTopAndRowsWithoutAnchorsFollowTheirNeighbours) {
    const Packed packed;
    const std::vector<TrackAnchor> anchors{{-50.0, 1.0}, {}, {80.0, 1.0}};
    const model::DiagramLayout placed =
        placeRowsAtAnchors(packed.graph.tracks, packed.layout, anchors);
    EXPECT_DOUBLE_EQ(placed.centre[0], 2.0);
    EXPECT_DOUBLE_EQ(placed.centre[2], 80.0);
    EXPECT_GE(placed.centre[1], placed.centre[0] + 4.0);
    EXPECT_LE(placed.centre[1], placed.centre[2] - 4.0);
    // Nothing shown, nothing anchored: the layout as it was.
    model::DiagramLayout none;
    none.centre.assign(4, model::DiagramLayout::kNotShown);
    EXPECT_EQ(placeRowsAtAnchors(packed.graph.tracks, none, anchors), none);
    EXPECT_EQ(placeRowsAtAnchors(packed.graph.tracks, packed.layout, {}), packed.layout);
}
