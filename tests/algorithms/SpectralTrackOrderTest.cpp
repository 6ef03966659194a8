// The first order of the layout: a chain of exchanges laid out along the chain, connected
// groups larger first and lone tracks last, and zero means in time on a long run of
// short-lived tracks.
#include "algorithms/SpectralTrackOrder.h"

#include "algorithms/DiagramCrossings.h"
#include "algorithms/DiagramRows.h"
#include "tests/support/HandBuiltTrackingGraph.h"
#include "tests/support/RandomTrackingGraph.h"

#include <algorithm>
#include <gtest/gtest.h>

using namespace coalesce;
using algorithms::spectralTrackOrder;
using algorithms::TrackExchanges;

TEST(SpectralTrackOrderTest, LaysAChainOfExchangesOutAlongTheChain) {
    // 120 tracks over frames 0-2; the chain runs 0 - 60 - 1 - 61 - 2 - ... (IDs interleaved, so
    // the ID order is far from it), each link a few molecules.
    std::vector<tests::HandTrack> tracks(120, {0, {5, 5, 5}});
    std::vector<std::uint32_t> chain;
    for (std::uint32_t i = 0; i < 60; ++i) {
        chain.push_back(i);
        chain.push_back(60 + i);
    }
    std::vector<tests::HandGroup> groups;
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        groups.push_back({chain[i], i % 2, chain[i + 1], i % 2 + 1, 2 + i % 3});
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(tracks, groups);
    const std::vector<bool> shown(120, true);
    const TrackExchanges exchanges(120, graph.groups, tests::allGroups(graph.groups), shown);
    std::vector<std::uint32_t> ids(120);
    std::iota(ids.begin(), ids.end(), 0u);
    model::ProgressToken token;
    for (const std::size_t bins : {1, 8}) {
        std::vector<std::uint32_t> order =
            spectralTrackOrder(graph.tracks, exchanges, ids, bins, token);
        if (order.front() != chain.front())
            std::ranges::reverse(order);
        EXPECT_EQ(order, chain) << bins << " time bins";
    }
}

TEST(SpectralTrackOrderTest, PutsLargerConnectedGroupsFirstAndLoneTracksLast) {
    // Tracks 0-1 exchange, tracks 2-4 exchange, tracks 5 and 6 exchange with no one.
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph(std::vector<tests::HandTrack>(7, {0, {4, 4}}),
                                      {{0, 0, 1, 1, 3}, {2, 0, 3, 1, 2}, {3, 0, 4, 1, 2}});
    const TrackExchanges exchanges(7, graph.groups, tests::allGroups(graph.groups),
                                   std::vector<bool>(7, true));
    const std::vector<std::uint32_t> ids{6, 0, 1, 2, 3, 4, 5};
    model::ProgressToken token;
    const std::vector<std::uint32_t> order =
        spectralTrackOrder(graph.tracks, exchanges, ids, 8, token);
    ASSERT_EQ(order.size(), 7u);
    std::vector<std::uint32_t> first(order.begin(), order.begin() + 3);
    std::ranges::sort(first);
    EXPECT_EQ(first, (std::vector<std::uint32_t>{2, 3, 4}));
    EXPECT_EQ(order[3] + order[4], 1u);
    EXPECT_EQ(order[5], 6u);
    EXPECT_EQ(order[6], 5u);
}

TEST(SpectralTrackOrderTest, ZeroMeansInTimeOrderShortLivedTracksAmongTheirContemporaries) {
    // 2,000 tracks of about four frames over 151 frames, exchanging with neighbours along a
    // hidden line: the graph is longer in time than along the line, so the plain Fiedler
    // vector runs along time. Measured (strict rows): 0.41 of the ID order's crossings centred
    // only, 0.10 with eight stretches of time.
    const tests::TrackingGraph graph =
        tests::randomTrackingGraph({.tracks = 2000, .flowGroups = 8000, .frames = 151}, 1);
    const std::vector<bool> shown(2000, true);
    const auto groups = tests::allGroups(graph.groups);
    const TrackExchanges exchanges(2000, graph.groups, groups, shown);
    std::vector<std::uint32_t> ids(2000);
    std::iota(ids.begin(), ids.end(), 0u);
    const algorithms::DiagramCrossingCounter counter(graph.tracks, graph.groups, groups);
    model::ProgressToken token;
    const auto crossings = [&](std::size_t bins) {
        const auto order = spectralTrackOrder(graph.tracks, exchanges, ids, bins, token);
        return counter.count(algorithms::packIntoRows(graph.tracks, order, {}));
    };
    const double idOrder = counter.count(model::idOrderLayout(graph.tracks, shown));
    EXPECT_LT(crossings(8), 0.2 * idOrder);
    EXPECT_LT(crossings(8), 0.5 * crossings(1));
}

TEST(SpectralTrackOrderTest, StopsWhenCancelled) {
    const tests::TrackingGraph graph =
        tests::randomTrackingGraph({.tracks = 400, .flowGroups = 1600, .frames = 30}, 2);
    const TrackExchanges exchanges(400, graph.groups, tests::allGroups(graph.groups),
                                   std::vector<bool>(400, true));
    std::vector<std::uint32_t> ids(400);
    std::iota(ids.begin(), ids.end(), 0u);
    model::ProgressToken token;
    token.cancel();
    EXPECT_THROW(spectralTrackOrder(graph.tracks, exchanges, ids, 1, token), model::Cancelled);
}
