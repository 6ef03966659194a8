// One pass through time: a permutation of the shown tracks; with nothing to move it keeps the
// previous order; a track sits next to the one it split from or merges into when that one
// carries most of its exchange.
#include "algorithms/TrackOrderSweep.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <numeric>

using namespace coalesce;
using algorithms::TrackExchanges;
using algorithms::TrackOrderSweep;

namespace {

std::size_t placeOf(const std::vector<std::uint32_t>& order, std::uint32_t track) {
    return std::size_t(std::ranges::find(order, track) - order.begin());
}

// Four tracks alive over frames 0-5 and track 4 over frames 2-3, which splits off track 0
// (`split` molecules at frame 2) and merges into track 3 (`merge` molecules at frame 4).
tests::TrackingGraph splitAndMerge(std::size_t split, std::size_t merge) {
    const std::vector<std::uint32_t> six{20, 20, 20, 20, 20, 20};
    return tests::handBuiltTrackingGraph({{0, six}, {0, six}, {0, six}, {0, six}, {2, {10, 9}}},
                                         {{0, 1, 4, 2, split}, {4, 3, 3, 4, merge}});
}

std::size_t distance(const std::vector<std::uint32_t>& order, std::uint32_t a, std::uint32_t b) {
    const std::size_t pa = placeOf(order, a), pb = placeOf(order, b);
    return std::max(pa, pb) - std::min(pa, pb);
}

} // namespace

TEST(TrackOrderSweepTest, APassWithNothingToMoveKeepsThePreviousOrder) {
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {3, 3}}, {1, {4, 4, 4}}, {0, {2}}, {3, {5, 5}}, {2, {6, 6}}}, {});
    const std::vector<bool> shown(5, true);
    const TrackExchanges exchanges(5, graph.groups, {}, shown);
    const TrackOrderSweep sweep(graph.tracks, shown, exchanges);
    const std::vector<std::uint32_t> previous{3, 0, 4, 2, 1};
    model::ProgressToken token;
    EXPECT_EQ(sweep.run(TrackOrderSweep::Direction::Forward, previous, token), previous);
    EXPECT_EQ(sweep.run(TrackOrderSweep::Direction::Backward, previous, token), previous);
}

TEST(TrackOrderSweepTest, TakesPartOnlyShownTracksEachOnce) {
    const tests::TrackingGraph graph =
        tests::randomTrackingGraph({.tracks = 200, .flowGroups = 800, .frames = 30}, 4);
    std::vector<bool> shown(200, true);
    shown[7] = shown[100] = false;
    const TrackExchanges exchanges(200, graph.groups, tests::allGroups(graph.groups), shown);
    const TrackOrderSweep sweep(graph.tracks, shown, exchanges);
    model::ProgressToken token;
    std::vector<std::uint32_t> order =
        sweep.run(TrackOrderSweep::Direction::Forward, sweep.tracks(), token);
    std::ranges::sort(order);
    EXPECT_EQ(order, sweep.tracks());
    EXPECT_EQ(order.size(), 198u);
    EXPECT_FALSE(std::ranges::binary_search(order, 7u));
}

TEST(TrackOrderSweepTest, ATrackSitsNextToThePartnerCarryingMostOfItsExchange) {
    const std::vector<bool> shown(5, true);
    model::ProgressToken token;
    for (const auto direction :
         {TrackOrderSweep::Direction::Forward, TrackOrderSweep::Direction::Backward}) {
        // Split off track 0 (10 molecules, 3 to track 3); the previous order puts track 4 at
        // the bottom, far from track 0.
        const tests::TrackingGraph split = splitAndMerge(10, 3);
        const TrackExchanges splitExchanges(5, split.groups, tests::allGroups(split.groups), shown);
        const TrackOrderSweep splitSweep(split.tracks, shown, splitExchanges);
        EXPECT_EQ(
            distance(splitSweep.run(direction, std::vector<std::uint32_t>{0, 1, 2, 3, 4}, token), 0,
                     4),
            1u);
        // Merging into track 3 (10 molecules, 3 from track 0); the previous order puts track
        // 4 at the top, far from track 3.
        const tests::TrackingGraph merge = splitAndMerge(3, 10);
        const TrackExchanges mergeExchanges(5, merge.groups, tests::allGroups(merge.groups), shown);
        const TrackOrderSweep mergeSweep(merge.tracks, shown, mergeExchanges);
        EXPECT_EQ(
            distance(mergeSweep.run(direction, std::vector<std::uint32_t>{4, 0, 1, 2, 3}, token), 3,
                     4),
            1u);
    }
}

TEST(TrackOrderSweepTest, ManyTracksCrowdingIntoOneGapKeepTheirOrder) {
    // Tracks 0-199 live at frame 0 only. Track 200 lives over frames 0-80; tracks 201-270 split
    // off it one frame after another and live on to frame 80, each going in right below track
    // 200, above the one before: more places nested in one gap than doubles near 200 can halve,
    // so the keys are renumbered on the way.
    std::vector<tests::HandTrack> tracks(200, {0, {2}});
    tracks.push_back({0, std::vector<std::uint32_t>(81, 200)});
    std::vector<tests::HandGroup> groups;
    for (std::uint32_t t = 1; t <= 70; ++t) {
        tracks.push_back({t, std::vector<std::uint32_t>(81 - t, 2)});
        groups.push_back({200, t - 1, 200 + t, t, 2});
    }
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(tracks, groups);
    const std::vector<bool> shown(tracks.size(), true);
    const TrackExchanges exchanges(tracks.size(), graph.groups, tests::allGroups(graph.groups),
                                   shown);
    const TrackOrderSweep sweep(graph.tracks, shown, exchanges);
    model::ProgressToken token;
    std::vector<std::uint32_t> expected(201);
    std::iota(expected.begin(), expected.end(), 0u);
    for (std::uint32_t t = 270; t > 200; --t)
        expected.push_back(t);
    EXPECT_EQ(sweep.run(TrackOrderSweep::Direction::Forward, sweep.tracks(), token), expected);
}

TEST(TrackOrderSweepTest, StopsWhenCancelled) {
    const tests::TrackingGraph graph = splitAndMerge(10, 3);
    const std::vector<bool> shown(5, true);
    const TrackExchanges exchanges(5, graph.groups, tests::allGroups(graph.groups), shown);
    const TrackOrderSweep sweep(graph.tracks, shown, exchanges);
    model::ProgressToken token;
    token.cancel();
    EXPECT_THROW(sweep.run(TrackOrderSweep::Direction::Forward, sweep.tracks(), token),
                 model::Cancelled);
}
