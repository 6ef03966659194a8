// Packing an order of tracks into rows: order kept among tracks near in time, rows shared by
// tracks apart in time, row heights, reaching up into free rows, and the first-fit order.
#include "algorithms/DiagramRows.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::packIntoRows;

namespace {

double slot(std::uint32_t size) {
    return std::sqrt(double(size)) + model::kDiagramLineGap;
}

} // namespace

TEST(DiagramRowsTest, TracksAliveTogetherFollowTheOrderFromTheTop) {
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph({{0, {4, 4}}, {1, {9, 9}}, {0, {1, 1, 1}}}, {});
    const std::vector<std::uint32_t> order{2, 0, 1};
    const model::DiagramLayout layout = packIntoRows(graph.tracks, order, {});
    EXPECT_DOUBLE_EQ(layout.centre[2], slot(1) / 2);
    EXPECT_DOUBLE_EQ(layout.centre[0], slot(1) + slot(4) / 2);
    EXPECT_DOUBLE_EQ(layout.centre[1], slot(1) + slot(4) + slot(9) / 2);
    EXPECT_DOUBLE_EQ(layout.height, slot(1) + slot(4) + slot(9));
}

TEST(DiagramRowsTest, TracksApartInTimeShareARowAsTallAsTheThickest) {
    // Track 1 starts two frames after track 0 ends, track 2 only one after track 1 ends.
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph({{0, {4, 16}}, {3, {9}}, {4, {25, 25}}}, {});
    const std::vector<std::uint32_t> order{0, 1, 2};
    const model::DiagramLayout layout = packIntoRows(graph.tracks, order, {.gapFrames = 2});
    EXPECT_EQ(layout.centre[0], layout.centre[1]);
    EXPECT_DOUBLE_EQ(layout.centre[0], slot(16) / 2);
    EXPECT_DOUBLE_EQ(layout.centre[2], slot(16) + slot(25) / 2);
    EXPECT_DOUBLE_EQ(layout.height, slot(16) + slot(25));
    // With a gap of one frame the third fits too; with four, the second no longer does.
    const model::DiagramLayout close = packIntoRows(graph.tracks, order, {.gapFrames = 1});
    EXPECT_EQ(close.centre[1], close.centre[2]);
    const model::DiagramLayout wide = packIntoRows(graph.tracks, order, {.gapFrames = 4});
    EXPECT_NE(wide.centre[0], wide.centre[1]);
}

TEST(DiagramRowsTest, TracksNotInTheOrderAreNotShown) {
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph({{0, {4}}, {0, {9}}}, {});
    const std::vector<std::uint32_t> order{1};
    const model::DiagramLayout layout = packIntoRows(graph.tracks, order, {});
    EXPECT_FALSE(layout.shows(0));
    EXPECT_DOUBLE_EQ(layout.centre[1], slot(9) / 2);
    EXPECT_EQ(packIntoRows(graph.tracks, {}, {}).height, 0.0);
}

TEST(DiagramRowsTest, ReachLetsATrackMoveUpIntoARowFreeOverItsLife) {
    // In order: L (frames 0-1), M (frames 0-9) below it, N (frames 5-7) below M. N may move
    // up past M into L's row, free from frame 3 on.
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {4, 4}}, {0, {4, 4, 4, 4, 4, 4, 4, 4, 4, 4}}, {5, {4, 4, 4}}}, {});
    const std::vector<std::uint32_t> order{0, 1, 2};
    const model::DiagramLayout strict = packIntoRows(graph.tracks, order, {.gapFrames = 2});
    EXPECT_GT(strict.centre[2], strict.centre[1]);
    EXPECT_DOUBLE_EQ(strict.height, 3 * slot(4));
    const model::DiagramLayout reaching =
        packIntoRows(graph.tracks, order, {.gapFrames = 2, .reachRows = 2});
    EXPECT_EQ(reaching.centre[2], reaching.centre[0]);
    EXPECT_DOUBLE_EQ(reaching.height, 2 * slot(4));
    // One row of reach is never enough: the row just above is held by the track it is below.
    EXPECT_DOUBLE_EQ(packIntoRows(graph.tracks, order, {.gapFrames = 2, .reachRows = 1}).height,
                     3 * slot(4));
}

TEST(DiagramRowsTest, FirstFitOrderPacksIntoTheFewestRows) {
    // Frames 0-3, 2-6 and 5-9: never more than two alive together, but in ID order each must
    // go below the one before.
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {1, 1, 1, 1}}, {2, {1, 1, 1, 1, 1}}, {5, {1, 1, 1, 1, 1}}}, {});
    const std::vector<std::uint32_t> ids{0, 1, 2};
    EXPECT_DOUBLE_EQ(packIntoRows(graph.tracks, ids, {.gapFrames = 1}).height, 3 * slot(1));
    const std::vector<std::uint32_t> order = algorithms::firstFitOrder(graph.tracks, ids, 1);
    ASSERT_EQ(order.size(), ids.size());
    EXPECT_DOUBLE_EQ(packIntoRows(graph.tracks, order, {.gapFrames = 1}).height, 2 * slot(1));
}
