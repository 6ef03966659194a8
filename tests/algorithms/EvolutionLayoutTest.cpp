// The evolution diagram's layout: never more crossings than the ID order, far fewer on runs
// with structure, rows shared only by tracks apart in time, partners side by side, and the
// degenerate runs, determinism, progress and cancellation of a job.
#include "algorithms/EvolutionLayout.h"

#include "algorithms/DiagramCrossings.h"
#include "model/DiagramFilter.h"
#include "model/data/Error.h"
#include "tests/support/HandBuiltTrackingGraph.h"
#include "tests/support/HandLabelledRun.h"
#include "tests/support/RandomTrackingGraph.h"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <random>

using namespace coalesce;
using algorithms::computeAlignedEvolutionLayout;
using algorithms::computeEvolutionLayout;
using algorithms::weightedCrossings;

namespace {

struct Laid {
    model::DiagramLayout layout, idOrder;
    double crossings = 0.0, idCrossings = 0.0;
};

Laid layOut(const tests::TrackingGraph& graph, const std::vector<bool>& shown,
            const std::vector<std::uint32_t>& shownGroups,
            const algorithms::EvolutionLayoutOptions& options = {}) {
    model::ProgressToken progress;
    Laid laid;
    laid.layout =
        computeEvolutionLayout(graph.tracks, graph.groups, shownGroups, shown, options, progress);
    laid.idOrder = model::idOrderLayout(graph.tracks, shown);
    laid.crossings = weightedCrossings(graph.tracks, graph.groups, shownGroups, laid.layout);
    laid.idCrossings = weightedCrossings(graph.tracks, graph.groups, shownGroups, laid.idOrder);
    return laid;
}

Laid layOutAll(const tests::TrackingGraph& graph) {
    return layOut(graph, std::vector<bool>(graph.tracks.trackCount(), true),
                  tests::allGroups(graph.groups));
}

// Whether every two tracks alive together at some frame lie in the same vertical order in both
// layouts (a shared row counts as neither above nor below).
::testing::AssertionResult sameOrderOfContemporaries(const model::ClusterTracks& tracks,
                                                     const model::DiagramLayout& a,
                                                     const model::DiagramLayout& b) {
    for (std::size_t f = 0; f < tracks.frameCount(); ++f) {
        std::vector<std::uint32_t> alive;
        for (std::uint32_t t = 0; t < tracks.trackCount(); ++t)
            if (tracks.track(t).existsAt(f) && a.shows(t))
                alive.push_back(t);
        for (const std::uint32_t s : alive)
            for (const std::uint32_t t : alive) {
                const auto side = [&](const model::DiagramLayout& l) {
                    return (l.centre[s] > l.centre[t]) - (l.centre[s] < l.centre[t]);
                };
                if (!b.shows(s) || side(a) != side(b))
                    return ::testing::AssertionFailure()
                           << "tracks " << s << " and " << t << " at frame " << f;
            }
    }
    return ::testing::AssertionSuccess();
}

// Every shown track has a centre that keeps its line inside the diagram, every other none;
// tracks sharing a centre (a row) leave `gapFrames` frames between them.
void expectRowsApartInTime(const tests::TrackingGraph& graph, const std::vector<bool>& shown,
                           const model::DiagramLayout& layout, std::size_t gapFrames) {
    ASSERT_EQ(layout.centre.size(), graph.tracks.trackCount());
    std::map<double, std::vector<std::uint32_t>> rows;
    for (std::uint32_t t = 0; t < graph.tracks.trackCount(); ++t) {
        ASSERT_EQ(layout.shows(t), bool(shown[t])) << "track " << t;
        if (!layout.shows(t))
            continue;
        const double half = model::diagramSlotHeight(graph.tracks.track(t)) / 2.0;
        EXPECT_GE(layout.centre[t] - half, -1e-9);
        EXPECT_LE(layout.centre[t] + half, layout.height + 1e-9);
        rows[layout.centre[t]].push_back(t);
    }
    for (auto& [centre, row] : rows) {
        std::ranges::sort(row, {},
                          [&](std::uint32_t t) { return graph.tracks.track(t).firstFrame; });
        for (std::size_t i = 1; i < row.size(); ++i)
            EXPECT_GE(graph.tracks.track(row[i]).firstFrame,
                      graph.tracks.track(row[i - 1]).lastFrame() + gapFrames)
                << "tracks " << row[i - 1] << " and " << row[i] << " share a row";
    }
}

// Whether no track alive at `frame` lies strictly between the lines of a and b.
bool adjacentAt(const tests::TrackingGraph& graph, const model::DiagramLayout& layout,
                std::uint32_t a, std::uint32_t b, std::size_t frame) {
    const double low = std::min(layout.centre[a], layout.centre[b]);
    const double high = std::max(layout.centre[a], layout.centre[b]);
    for (std::uint32_t t = 0; t < graph.tracks.trackCount(); ++t)
        if (t != a && t != b && graph.tracks.track(t).existsAt(frame) && layout.shows(t) &&
            layout.centre[t] > low && layout.centre[t] < high)
            return false;
    return true;
}

} // namespace

TEST(EvolutionLayoutTest, NeverHasMoreCrossingsThanTheIdOrder) {
    // Random runs of many shapes, all shown or filtered as the diagram does, and hand-made
    // runs whose ID order is already best.
    const model::DiagramFilter filter(
        model::parseParameters(model::DiagramFilter::parameters(), "min_track_size=4", "test"));
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        const tests::TrackingGraphSize size{.tracks = 5 + 40 * (seed % 6),
                                            .flowGroups = 20 * seed,
                                            .frames = 2 + 13 * (seed % 4),
                                            .meanLifeFrames = 2.0 + double(seed % 5)};
        const tests::TrackingGraph graph = tests::randomTrackingGraph(size, seed);
        const Laid all = layOutAll(graph);
        EXPECT_LE(all.crossings, all.idCrossings) << "seed " << seed;
        const std::vector<bool> shown = filter.shownTracks(graph.tracks);
        const Laid filtered = layOut(graph, shown, filter.shownGroups(graph.groups, shown));
        EXPECT_LE(filtered.crossings, filtered.idCrossings) << "seed " << seed;
    }
    // Tracks 0 and 1 exchange; the ID order puts them side by side.
    const tests::TrackingGraph best = tests::handBuiltTrackingGraph(
        {{0, {5, 5, 5}}, {0, {4, 4, 4}}, {0, {6, 6, 6}}}, {{0, 0, 1, 1, 3}, {1, 1, 0, 2, 2}});
    const Laid laid = layOutAll(best);
    EXPECT_EQ(laid.crossings, 0.0);
    EXPECT_EQ(laid.idCrossings, 0.0);
}

TEST(EvolutionLayoutTest, FindsTheHiddenOrderOfARandomTrackingGraph) {
    // Its tracks exchange with neighbours along a hidden line. Measured: 0.061-0.066 of the ID
    // order's crossings for seeds 1-6 at this size, and a fifth to a third of its height.
    for (const std::uint64_t seed : {1, 2, 3}) {
        const tests::TrackingGraph graph =
            tests::randomTrackingGraph({.tracks = 3000, .flowGroups = 12000, .frames = 151}, seed);
        const Laid laid = layOutAll(graph);
        EXPECT_LT(laid.crossings, 0.1 * laid.idCrossings) << "seed " << seed;
        EXPECT_LT(laid.layout.height, 0.5 * laid.idOrder.height) << "seed " << seed;
    }
}

TEST(EvolutionLayoutTest, SharesRowsOnlyBetweenTracksApartInTimeAndIsNoTallerThanIdOrder) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        const tests::TrackingGraph graph = tests::randomTrackingGraph(
            {.tracks = 100 * seed, .flowGroups = 300 * seed, .frames = 40}, seed);
        std::vector<bool> shown(graph.tracks.trackCount());
        for (std::uint32_t t = 0; t < shown.size(); ++t)
            shown[t] = t % 5 != 0;
        for (const std::size_t gap : {1, 2, 4}) {
            const Laid laid =
                layOut(graph, shown, model::DiagramFilter().shownGroups(graph.groups, shown),
                       {.rowGapFrames = gap});
            expectRowsApartInTime(graph, shown, laid.layout, gap);
            EXPECT_LE(laid.layout.height, laid.idOrder.height * (1.0 + 1e-12));
            EXPECT_LT(laid.layout.height, laid.idOrder.height) << "no row shared, seed " << seed;
        }
    }
}

TEST(EvolutionLayoutTest, TracksExchangingALargeGroupEndUpSideBySide) {
    // Five tracks alive over frames 0-3; track 0 hands 40 molecules to track 4 between frames
    // 1 and 2, and the others exchange a molecule now and then with their ID neighbours. In ID
    // order the large band crosses three thick lines.
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {60, 60, 20, 20}},
         {0, {30, 30, 30, 30}},
         {0, {30, 30, 30, 30}},
         {0, {30, 30, 30, 30}},
         {0, {20, 20, 60, 60}}},
        {{0, 1, 4, 2, 40}, {1, 0, 2, 1, 1}, {2, 2, 3, 3, 1}, {3, 0, 2, 1, 1}});
    const Laid laid = layOutAll(graph);
    EXPECT_TRUE(adjacentAt(graph, laid.layout, 0, 4, 1));
    EXPECT_TRUE(adjacentAt(graph, laid.layout, 0, 4, 2));
    EXPECT_LT(laid.crossings, laid.idCrossings);
}

TEST(EvolutionLayoutTest, ATrackSplitOffABiggerOneSitsNextToIt) {
    // Track 0 lives throughout; tracks 1-3 live beside it; track 4 is born at frame 3 from 12 of
    // track 0's molecules (and gives one back before it ends).
    const tests::TrackingGraph graph = tests::handBuiltTrackingGraph(
        {{0, {80, 80, 80, 68, 68, 70}},
         {0, {10, 10, 10, 10, 10, 10}},
         {0, {10, 10, 10, 10, 10, 10}},
         {0, {10, 10, 10, 10, 10, 10}},
         {3, {12, 12, 11}}},
        {{0, 2, 4, 3, 12}, {4, 4, 0, 5, 1}, {1, 0, 2, 1, 1}, {2, 1, 3, 2, 1}});
    const Laid laid = layOutAll(graph);
    for (std::size_t frame = 3; frame <= 5; ++frame)
        EXPECT_TRUE(adjacentAt(graph, laid.layout, 0, 4, frame)) << "frame " << frame;
    EXPECT_EQ(laid.crossings, 0.0);
}

TEST(EvolutionLayoutTest, LaysOutEmptyAndDegenerateRuns) {
    // No tracks at all.
    const Laid empty = layOutAll(tests::handBuiltTrackingGraph({}, {}));
    EXPECT_TRUE(empty.layout.centre.empty());
    EXPECT_EQ(empty.layout.height, 0.0);
    // One frame: nothing can share a row, nothing crosses.
    const tests::TrackingGraph oneFrame =
        tests::handBuiltTrackingGraph({{0, {3}}, {0, {12}}, {0, {5}}}, {});
    const Laid single = layOutAll(oneFrame);
    expectRowsApartInTime(oneFrame, {true, true, true}, single.layout, 2);
    EXPECT_DOUBLE_EQ(single.layout.height, single.idOrder.height);
    // Tracks without groups, one after another: they share one row.
    const tests::TrackingGraph lonely =
        tests::handBuiltTrackingGraph({{0, {3, 3}}, {4, {5, 5}}, {8, {2}}}, {});
    const Laid apart = layOutAll(lonely);
    EXPECT_EQ(apart.layout.centre[0], apart.layout.centre[1]);
    EXPECT_EQ(apart.layout.centre[1], apart.layout.centre[2]);
    EXPECT_DOUBLE_EQ(apart.layout.height, std::sqrt(5.0) + model::kDiagramLineGap);
    // Excursions from a track back to itself, and a group with an end not shown.
    const tests::TrackingGraph excursions = tests::handBuiltTrackingGraph(
        {{0, {6, 6, 6, 6, 6}}, {0, {4, 4, 4, 4, 4}}, {1, {3, 3}}},
        {{0, 0, 0, 3, 2}, {1, 1, 1, 4, 1}, {0, 1, 2, 2, 2}, {2, 2, 1, 3, 1}});
    const std::vector<bool> shown{true, true, false};
    const Laid withExcursions = layOut(excursions, shown, tests::allGroups(excursions.groups));
    expectRowsApartInTime(excursions, shown, withExcursions.layout, 2);
    EXPECT_LE(withExcursions.crossings, withExcursions.idCrossings);
    // A shown-track list shorter than the run shows none beyond it.
    const Laid shorter = layOut(excursions, {true}, {});
    EXPECT_TRUE(shorter.layout.shows(0));
    EXPECT_FALSE(shorter.layout.shows(1));
}

TEST(EvolutionLayoutTest, SameRunSameLayout) {
    const tests::TrackingGraph graph =
        tests::randomTrackingGraph({.tracks = 800, .flowGroups = 3000, .frames = 60}, 11);
    EXPECT_EQ(layOutAll(graph).layout, layOutAll(graph).layout);
}

TEST(EvolutionLayoutTest, ReportsProgressAndStopsWhenCancelled) {
    const tests::TrackingGraph graph =
        tests::randomTrackingGraph({.tracks = 300, .flowGroups = 1000, .frames = 30}, 5);
    const std::vector<bool> shown(graph.tracks.trackCount(), true);
    const auto groups = tests::allGroups(graph.groups);
    model::ProgressToken progress;
    computeEvolutionLayout(graph.tracks, graph.groups, groups, shown, progress);
    EXPECT_GT(progress.total(), 0u);
    EXPECT_EQ(progress.done(), progress.total());

    model::ProgressToken cancelled;
    cancelled.cancel();
    EXPECT_THROW(computeEvolutionLayout(graph.tracks, graph.groups, groups, shown, cancelled),
                 model::Cancelled);
}

TEST(EvolutionLayoutTest, RefusesAGroupIndexOutsideTheRun) {
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph({{0, {3, 3}}, {0, {4, 4}}}, {{0, 0, 1, 1, 2}});
    model::ProgressToken progress;
    const std::vector<std::uint32_t> groups{0, 3};
    EXPECT_THROW(computeEvolutionLayout(graph.tracks, graph.groups, groups, {true, true}, progress),
                 model::Error);
}

TEST(EvolutionLayoutTest, AlignedToAnIdenticalRunTheLayoutKeepsItsOrder) {
    // Each track anchored at its own centre in the run's own layout: the aligned layout puts
    // every two tracks alive together in the same order.
    const model::DiagramFilter filter(
        model::parseParameters(model::DiagramFilter::parameters(), "min_track_size=3", "test"));
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const tests::TrackingGraph graph = tests::randomTrackingGraph(
            {.tracks = 200 * seed, .flowGroups = 800 * seed, .frames = 60}, seed);
        for (const bool filtered : {false, true}) {
            const std::vector<bool> shown =
                filtered ? filter.shownTracks(graph.tracks)
                         : std::vector<bool>(graph.tracks.trackCount(), true);
            const std::vector<std::uint32_t> groups = filter.shownGroups(graph.groups, shown);
            model::ProgressToken progress;
            const model::DiagramLayout reference =
                computeEvolutionLayout(graph.tracks, graph.groups, groups, shown, progress);
            std::vector<algorithms::TrackAnchor> anchors(graph.tracks.trackCount());
            for (std::uint32_t t = 0; t < anchors.size(); ++t)
                if (reference.shows(t))
                    anchors[t] = {reference.centre[t], 1.0};
            const model::DiagramLayout aligned = computeAlignedEvolutionLayout(
                graph.tracks, graph.groups, groups, shown, anchors, {}, progress);
            EXPECT_TRUE(sameOrderOfContemporaries(graph.tracks, reference, aligned))
                << "seed " << seed << (filtered ? ", filtered" : "");
            EXPECT_LE(aligned.height, model::idOrderLayout(graph.tracks, shown).height);
        }
    }
}

TEST(EvolutionLayoutTest, AlignedTheHalvesOfAClusterSplitInTwoSitWhereItIs) {
    // The reference: three clusters of eight over five frames, laid out as track 1 on top, then
    // 2, then 0. The other criterion sees each as two clusters of four.
    std::vector<std::vector<int>> whole, halves;
    for (std::size_t f = 0; f < 5; ++f) {
        std::vector<int> w, h;
        for (int p = 0; p < 24; ++p) {
            w.push_back(1 + p / 8);
            h.push_back(1 + p / 4);
        }
        whole.push_back(w);
        halves.push_back(h);
    }
    const tests::HandLabelledRun a = tests::handLabelledRun(whole, {0, 1, 2, 3, 4});
    const tests::HandLabelledRun b = tests::handLabelledRun(halves, {0, 1, 2, 3, 4});
    ASSERT_EQ(a.tracks.trackCount(), 3u);
    ASSERT_EQ(b.tracks.trackCount(), 6u);
    model::DiagramLayout reference;
    reference.centre = {25.0, 5.0, 15.0};
    reference.height = 30.0;
    model::ProgressToken progress;
    const auto anchors = algorithms::trackAnchors(a.parts(), reference, b.parts(), progress);
    const std::vector<bool> shown(6, true);
    const model::DiagramLayout aligned = computeAlignedEvolutionLayout(
        b.tracks, model::FlowGroups(), {}, shown, anchors, {}, progress);
    // B's cluster k (clusters numbered by their first particle) is half of A's cluster
    // (k + 1) / 2.
    const auto wholeOf = [&](std::uint32_t half) {
        std::uint32_t cluster = 1;
        while (b.tracks.trackOf(0, cluster) != half)
            ++cluster;
        return a.tracks.trackOf(0, (cluster + 1) / 2);
    };
    for (std::uint32_t s = 0; s < 6; ++s) {
        EXPECT_DOUBLE_EQ(anchors[s].centre, reference.centre[wholeOf(s)]);
        for (std::uint32_t t = 0; t < 6; ++t) {
            if (reference.centre[wholeOf(s)] < reference.centre[wholeOf(t)]) {
                EXPECT_LT(aligned.centre[s], aligned.centre[t]) << "halves " << s << ", " << t;
            }
        }
    }
}

TEST(EvolutionLayoutTest, AlignedToAnyAnchorsNeverHasMoreCrossingsThanTheIdOrder) {
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
        const tests::TrackingGraph graph = tests::randomTrackingGraph(
            {.tracks = 5 + 40 * (seed % 6), .flowGroups = 20 * seed, .frames = 2 + 13 * (seed % 4)},
            seed);
        std::mt19937_64 random(seed);
        std::vector<algorithms::TrackAnchor> anchors(graph.tracks.trackCount());
        for (algorithms::TrackAnchor& anchor : anchors)
            if (random() % 3 != 0)
                anchor = {double(random() % 50), 1.0 + double(random() % 10)};
        const std::vector<bool> shown(graph.tracks.trackCount(), true);
        const std::vector<std::uint32_t> groups = tests::allGroups(graph.groups);
        model::ProgressToken progress;
        const model::DiagramLayout aligned = computeAlignedEvolutionLayout(
            graph.tracks, graph.groups, groups, shown, anchors, {}, progress);
        EXPECT_LE(weightedCrossings(graph.tracks, graph.groups, groups, aligned),
                  weightedCrossings(graph.tracks, graph.groups, groups,
                                    model::idOrderLayout(graph.tracks, shown)))
            << "seed " << seed;
        expectRowsApartInTime(graph, shown, aligned, 2);
    }
}
