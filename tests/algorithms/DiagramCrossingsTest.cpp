// The weighted crossing count of the evolution diagram: hand-made cases for each rule of its
// definition, and the fast count against a direct O(E^2) reference on many small random runs
// and layouts, ties included.
#include "algorithms/DiagramCrossings.h"

#include "model/data/Error.h"
#include "tests/support/HandBuiltTrackingGraph.h"
#include "tests/support/RandomTrackingGraph.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace coalesce;
using algorithms::weightedCrossings;
using tests::HandGroup;
using tests::HandTrack;

namespace {

constexpr double kNaN = model::DiagramLayout::kNotShown;

model::DiagramLayout layoutWith(std::vector<double> centres) {
    model::DiagramLayout layout;
    layout.centre = std::move(centres);
    layout.height = 10.0;
    return layout;
}

// The definition in the header, pair by pair.
double referenceCrossings(const tests::TrackingGraph& graph,
                          std::span<const std::uint32_t> shownGroups,
                          const model::DiagramLayout& layout) {
    struct Segment {
        double start, end;
        std::uint64_t weight;
    };
    std::size_t frames = 0;
    for (const model::ClusterTrack& track : graph.tracks.tracks())
        frames = std::max(frames, track.lastFrame() + 1);
    std::uint64_t total = 0;
    for (std::size_t f = 0; f + 1 < frames; ++f) {
        std::vector<Segment> segments;
        for (std::uint32_t id = 0; id < graph.tracks.trackCount(); ++id) {
            const model::ClusterTrack track = graph.tracks.track(id);
            if (layout.shows(id) && track.existsAt(f) && track.existsAt(f + 1))
                segments.push_back({layout.centre[id], layout.centre[id], track.sizeAt(f)});
        }
        for (const std::uint32_t index : shownGroups) {
            const model::FlowGroup g = graph.groups.group(index);
            if (!layout.shows(g.fromTrack) || !layout.shows(g.toTrack) || g.fromFrame > f ||
                g.toFrame < f + 1)
                continue;
            const double from = layout.centre[g.fromTrack], to = layout.centre[g.toTrack];
            const double travel = double(g.travelTime());
            segments.push_back({std::lerp(from, to, double(f - g.fromFrame) / travel),
                                std::lerp(from, to, double(f + 1 - g.fromFrame) / travel),
                                g.count()});
        }
        for (std::size_t i = 0; i < segments.size(); ++i)
            for (std::size_t j = i + 1; j < segments.size(); ++j) {
                const Segment &a = segments[i], &b = segments[j];
                if ((a.start < b.start && a.end > b.end) || (a.start > b.start && a.end < b.end))
                    total += a.weight * b.weight;
            }
    }
    return double(total);
}

// Tracks A (size 5), B (size 3) and C (size 7) over frames 0 and 1; one group of two molecules
// from A at frame 0 to B at frame 1.
tests::TrackingGraph bandFromAToB() {
    return tests::handBuiltTrackingGraph(
        {{0, {5, 5}}, {0, {3, 3}}, {0, {7, 7}}},
        {{.from = 0, .fromFrame = 0, .to = 1, .toFrame = 1, .count = 2}});
}

} // namespace

TEST(DiagramCrossingsTest, BandPassingALineCountsTheProductOfTheirWeights) {
    const tests::TrackingGraph graph = bandFromAToB();
    // A at 0, B at 2, C between them at 1: the band crosses C (2 x 7), and leaves A's and
    // reaches B's line at their own heights, which is no crossing.
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, tests::allGroups(graph.groups),
                                layoutWith({0.0, 2.0, 1.0})),
              14.0);
    // C below both: nothing crosses.
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, tests::allGroups(graph.groups),
                                layoutWith({0.0, 1.0, 2.0})),
              0.0);
}

TEST(DiagramCrossingsTest, LinesAloneNeverCross) {
    const tests::TrackingGraph graph = bandFromAToB();
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, {}, layoutWith({2.0, 0.0, 1.0})), 0.0);
}

TEST(DiagramCrossingsTest, BandsThatSwapOrderCrossEachOther) {
    // A at 0 and B at 1 exchange both ways between frames 0 and 1: an X of weights 2 and 3.
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {5, 5}}, {0, {3, 3}}}, {{0, 0, 1, 1, 2}, {1, 0, 0, 1, 3}});
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, tests::allGroups(graph.groups),
                                layoutWith({0.0, 1.0})),
              6.0);
}

TEST(DiagramCrossingsTest, ALongBandCrossesEachLineInTheIntervalItPassesIt) {
    // A band from A (at 0) at frame 0 to B (at 3) at frame 3 climbs one unit a frame. It passes
    // C (0.5, frames 0-3, size 4) in [0, 1] and E (2.5, frames 2-3, size 6) in [2, 3]; D (2.5,
    // frames 0-1, size 10) ends before the band reaches it.
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {1, 1, 1, 1}}, {0, {1, 1, 1, 1}}, {0, {4, 4, 4, 4}}, {0, {10, 10}}, {2, {6, 6}}},
        {{0, 0, 1, 3, 1}});
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, tests::allGroups(graph.groups),
                                layoutWith({0.0, 3.0, 0.5, 2.5, 2.5})),
              4.0 + 6.0);
}

TEST(DiagramCrossingsTest, TracksNotShownAndTheirBandsAreLeftOut) {
    const tests::TrackingGraph graph = bandFromAToB();
    const auto all = tests::allGroups(graph.groups);
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, all, layoutWith({0.0, 2.0, kNaN})),
              0.0);
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, all, layoutWith({0.0, kNaN, 1.0})),
              0.0);
    // A layout shorter than the run does not show the tracks beyond it.
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, all, layoutWith({0.0, 2.0})), 0.0);
    // Groups not listed as shown are left out too.
    EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, {}, layoutWith({0.0, 2.0, 1.0})), 0.0);
}

TEST(DiagramCrossingsTest, EmptyRunOrSingleFrameHasNoCrossings) {
    EXPECT_EQ(weightedCrossings({}, {}, {}, {}), 0.0);
    const tests::TrackingGraph oneFrame =
        tests::handBuiltTrackingGraph({{0, {4}}, {0, {9}}, {0, {2}}}, {});
    EXPECT_EQ(weightedCrossings(oneFrame.tracks, oneFrame.groups, {}, layoutWith({0.0, 1.0, 2.0})),
              0.0);
}

TEST(DiagramCrossingsTest, RefusesAGroupIndexOutsideTheRun) {
    const tests::TrackingGraph graph = bandFromAToB();
    const std::vector<std::uint32_t> shown{0, 1};
    try {
        weightedCrossings(graph.tracks, graph.groups, shown, layoutWith({0.0, 2.0, 1.0}));
        FAIL() << "no error";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.kind(), model::ErrorKind::OutOfRange);
    }
}

TEST(DiagramCrossingsTest, ACancelledCountStops) {
    const tests::TrackingGraph graph = bandFromAToB();
    const algorithms::DiagramCrossingCounter counter(graph.tracks, graph.groups,
                                                     tests::allGroups(graph.groups));
    model::ProgressToken token;
    token.cancel();
    EXPECT_THROW(counter.count(layoutWith({0.0, 2.0, 1.0}), &token), model::Cancelled);
}

TEST(DiagramCrossingsTest, OneCounterScoresManyLayoutsAsTheDirectCountDoes) {
    // Random runs of every small shape, shown groups a random subset, layouts with many equal
    // heights (ties at both ends), distinct random heights and tracks not shown.
    std::mt19937_64 random(7);
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
        const tests::TrackingGraphSize size{.tracks = 3 + seed % 37,
                                            .flowGroups = seed % 5 == 0 ? 0 : 4 * seed,
                                            .frames = 2 + seed % 9,
                                            .meanLifeFrames = 2.0 + double(seed % 4)};
        const tests::TrackingGraph graph = tests::randomTrackingGraph(size, seed);
        std::vector<std::uint32_t> shown;
        for (std::uint32_t g = 0; g < graph.groups.groupCount(); ++g)
            if (random() % 4 != 0)
                shown.push_back(g);
        const algorithms::DiagramCrossingCounter counter(graph.tracks, graph.groups, shown);
        for (int trial = 0; trial < 4; ++trial) {
            model::DiagramLayout layout;
            for (std::uint32_t t = 0; t < graph.tracks.trackCount(); ++t) {
                const bool hidden = trial == 3 && random() % 5 == 0;
                const double height =
                    trial == 0 ? double(random() % 4) : double(random() % 100000) / 1000.0;
                layout.centre.push_back(hidden ? kNaN : height);
            }
            if (trial == 2)
                layout = model::idOrderLayout(graph.tracks,
                                              std::vector<bool>(graph.tracks.trackCount(), true));
            const double expected = referenceCrossings(graph, shown, layout);
            EXPECT_EQ(counter.count(layout), expected) << "seed " << seed << " trial " << trial;
            EXPECT_EQ(weightedCrossings(graph.tracks, graph.groups, shown, layout), expected);
        }
    }
}
