// Recondensation on hand-built flow groups: a cluster that evaporates and recondenses carrying
// at least 90 % of itself within the window is one; less than 90 %, a slower return, or a direct
// transfer (a merge) is none; an excursion back into the same track names that track once.
#include "algorithms/RecondensationDetector.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::detectRecondensations;
using tests::HandGroup;
using tests::HandTrack;

namespace {

constexpr std::size_t kWindow = 3;
constexpr double kFraction = 0.9;

// Track 0: 10 molecules over frames 0..2, then gone; track 1: born at frame 4; track 2 lives
// throughout, 20 molecules.
const std::vector<HandTrack> kTracks{
    {0, {10, 10, 10}}, {4, {10, 10, 10}}, {0, std::vector<std::uint32_t>(8, 20)}};

std::vector<model::Artefact> recondensed(std::vector<HandGroup> groups) {
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(kTracks, std::move(groups));
    return detectRecondensations(graph.tracks, graph.groups, kWindow, kFraction);
}

} // namespace

TEST(RecondensationDetectorTest, NineTenthsOfAClusterBackWithinTheWindowIsARecondensation) {
    const std::vector<model::Artefact> found = recondensed({{0, 2, 1, 4, 9}});

    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].kind, model::ArtefactKind::Recondensation);
    EXPECT_EQ(found[0].frame, 2u); // where the cluster was last whole
    EXPECT_EQ(found[0].tracks, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_DOUBLE_EQ(found[0].score, 0.9);
}

TEST(RecondensationDetectorTest, LessThanNineTenthsIsNone) {
    EXPECT_TRUE(recondensed({{0, 2, 1, 4, 8}}).empty());
}

TEST(RecondensationDetectorTest, AReturnSlowerThanTheWindowIsNone) {
    // Leaves at frame 1, back at 1 + kWindow + 1 = 5.
    EXPECT_TRUE(recondensed({{0, 1, 1, 5, 10}}).empty());
}

TEST(RecondensationDetectorTest, ADirectTransferOfAWholeClusterIsAMergeNotARecondensation) {
    EXPECT_TRUE(recondensed({{0, 2, 2, 3, 10}}).empty());
}

TEST(RecondensationDetectorTest, AnExcursionBackIntoItsOwnTrackNamesThatTrackOnce) {
    const std::vector<model::Artefact> found = recondensed({{2, 1, 2, 4, 19}});

    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].tracks, (std::vector<std::uint32_t>{2}));
    EXPECT_DOUBLE_EQ(found[0].score, 0.95);
}
