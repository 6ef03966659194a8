// Flicker on hand-built tracking graphs with known flickers: a split whose pieces rejoin within k
// frames (and at exactly k, but not at k + 1), a merge whose molecules split off again (but not
// a droplet shedding other molecules), pieces that go their own ways, a split, merge, split
// sequence counted once per undone event, and random events against a brute-force pairing.
#include "algorithms/FlickerDetector.h"

#include "tests/support/HandBuiltTrackingGraph.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <random>

using namespace coalesce;
using algorithms::detectFlickers;
using model::TrackEventKind;
using tests::HandGroup;
using tests::HandTrack;

namespace {

constexpr std::size_t kWithin = 3;

std::vector<model::Artefact> flickersOf(const std::vector<HandTrack>& tracks,
                                        model::TrackEventList events,
                                        std::vector<HandGroup> groups = {}) {
    const tests::TrackingGraph graph =
        tests::handBuiltTrackingGraph(tracks, std::move(groups), std::move(events));
    return detectFlickers(graph.tracks, graph.groups, kWithin);
}

// Track 0 (10 molecules, frames 0..11) sheds 3 molecules as track 1 at frame 3; they rejoin
// track 0 `apart` frames after the split.
std::vector<model::Artefact> splitRejoiningAfter(std::size_t apart) {
    std::vector<std::uint32_t> sizes(12, 10);
    for (std::size_t f = 3; f < 3 + apart; ++f)
        sizes[f] = 7;
    model::TrackEventList events;
    events.add(3, TrackEventKind::Split, {0}, {0, 1});
    events.add(3 + apart, TrackEventKind::Merge, {0, 1}, {0});
    return flickersOf({{0, sizes}, {3, std::vector<std::uint32_t>(apart, 3)}}, std::move(events));
}

} // namespace

TEST(FlickerDetectorTest, ASplitThatRejoinsWithinKFramesIsOneFlickerAtTheSplit) {
    const std::vector<model::Artefact> flickers = splitRejoiningAfter(2);

    ASSERT_EQ(flickers.size(), 1u);
    EXPECT_EQ(flickers[0].kind, model::ArtefactKind::Flicker);
    EXPECT_EQ(flickers[0].frame, 3u);
    EXPECT_EQ(flickers[0].tracks, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_DOUBLE_EQ(flickers[0].score, 3.0); // the piece that fell off and came back
}

TEST(FlickerDetectorTest, ARejoinExactlyKFramesLaterIsStillAFlicker) {
    EXPECT_EQ(splitRejoiningAfter(kWithin).size(), 1u);
}

TEST(FlickerDetectorTest, ARejoinKPlusOneFramesLaterIsNoFlicker) {
    EXPECT_TRUE(splitRejoiningAfter(kWithin + 1).empty());
}

namespace {

// Track 1 (molecules 1..4) merges into track 0 (8) at frame 3; at `splitFrame` the cluster
// splits again, 4 molecules from `firstShed` on going on as track 2.
std::vector<model::Artefact> mergeThenSplit(std::size_t splitFrame, std::int64_t firstShed) {
    std::vector<std::uint32_t> sizes0(12, 8);
    for (std::size_t f = 3; f < splitFrame; ++f)
        sizes0[f] = 12;
    model::TrackEventList events;
    events.add(3, TrackEventKind::Merge, {0, 1}, {0});
    events.add(splitFrame, TrackEventKind::Split, {0}, {0, 2});
    return flickersOf({{0, sizes0}, {0, {4, 4, 4}}, {splitFrame, {4, 4}}}, std::move(events),
                      {{1, 2, 0, 3, 4, 1}, {0, splitFrame - 1, 2, splitFrame, 4, firstShed}});
}

} // namespace

TEST(FlickerDetectorTest, AMergeWhoseMoleculesSplitOffWithinKFramesIsOneFlickerAtTheMerge) {
    const std::vector<model::Artefact> flickers = mergeThenSplit(5, 1);

    ASSERT_EQ(flickers.size(), 1u);
    EXPECT_EQ(flickers[0].frame, 3u);
    EXPECT_EQ(flickers[0].tracks, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_DOUBLE_EQ(flickers[0].score, 4.0); // the molecules that came and went
}

TEST(FlickerDetectorTest, AMergeWhoseClusterShedsOtherMoleculesIsNoFlicker) {
    EXPECT_TRUE(mergeThenSplit(5, 100).empty()); // half of them would be enough: none is
    EXPECT_EQ(mergeThenSplit(5, 3).size(), 1u);  // molecules 3 and 4 of the 4 go back out
}

TEST(FlickerDetectorTest, AMergeWhoseClusterSplitsOnlyAfterKPlusOneFramesIsNoFlicker) {
    EXPECT_EQ(mergeThenSplit(3 + kWithin, 1).size(), 1u);
    EXPECT_TRUE(mergeThenSplit(3 + kWithin + 1, 1).empty());
}

TEST(FlickerDetectorTest, PiecesThatMergeIntoOtherClustersAreNoFlicker) {
    // Track 0 splits into 0 and 1 at frame 2; at frame 3 piece 1 merges into track 2, a cluster
    // of its own: only one of the pieces takes part, so nothing is undone.
    model::TrackEventList events;
    events.add(2, TrackEventKind::Split, {0}, {0, 1});
    events.add(3, TrackEventKind::Merge, {1, 2}, {2});
    EXPECT_TRUE(
        flickersOf({{0, {9, 9, 6, 6, 6}}, {2, {3}}, {0, {5, 5, 5, 8, 8}}}, std::move(events))
            .empty());
}

TEST(FlickerDetectorTest, SplitMergeSplitIsTwoFlickersEachUndoingTheOneBefore) {
    model::TrackEventList events;
    events.add(2, TrackEventKind::Split, {0}, {0, 1});
    events.add(3, TrackEventKind::Merge, {0, 1}, {0});
    events.add(4, TrackEventKind::Split, {0}, {0, 2});
    const std::vector<model::Artefact> flickers =
        flickersOf({{0, {10, 10, 6, 10, 5, 5}}, {2, {4}}, {4, {5, 5}}}, std::move(events),
                   {{1, 2, 0, 3, 4}, {0, 3, 2, 4, 5}});

    ASSERT_EQ(flickers.size(), 2u);
    EXPECT_EQ(flickers[0].frame, 2u); // the split, rejoined at 3
    EXPECT_EQ(flickers[0].tracks, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(flickers[1].frame, 3u); // the merge, split again at 4
    EXPECT_EQ(flickers[1].tracks, (std::vector<std::uint32_t>{0, 1, 2}));
}

// Random splits and merges among 12 tracks living throughout, each moving molecules 1..3 between
// its two tracks: the frames of the flickers found are those a brute-force pairing of every two
// events gives.
TEST(FlickerDetectorTest, RandomEventsGiveTheFlickersOfABruteForcePairing) {
    constexpr std::uint32_t kTracks = 12;
    constexpr std::size_t kFrames = 60;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        std::mt19937_64 random(seed);
        struct Event {
            std::size_t frame;
            TrackEventKind kind;
            std::vector<std::uint32_t> from, to;
        };
        std::vector<Event> events;
        for (std::size_t f = 1; f < kFrames; ++f) {
            if (random() % 3 != 0)
                continue;
            const auto a = std::uint32_t(random() % kTracks);
            const auto b = std::uint32_t((a + 1 + random() % (kTracks - 1)) % kTracks);
            const std::vector<std::uint32_t> pair{std::min(a, b), std::max(a, b)};
            if (random() % 2 == 0)
                events.push_back({f, TrackEventKind::Split, {a}, pair});
            else
                events.push_back({f, TrackEventKind::Merge, pair, {a}});
        }
        model::TrackEventList list;
        std::vector<HandGroup> groups;
        for (const Event& e : events) {
            list.add(e.frame, e.kind, std::span<const std::uint32_t>(e.from),
                     std::span<const std::uint32_t>(e.to));
            const std::uint32_t a = e.kind == TrackEventKind::Split ? e.from.front() : e.to.front();
            const std::vector<std::uint32_t>& pair =
                e.kind == TrackEventKind::Split ? e.to : e.from;
            const std::uint32_t b = pair[0] == a ? pair[1] : pair[0];
            if (e.kind == TrackEventKind::Split)
                groups.push_back({a, e.frame - 1, b, e.frame, 3});
            else
                groups.push_back({b, e.frame - 1, a, e.frame, 3});
        }
        std::vector<HandTrack> tracks(kTracks,
                                      HandTrack{0, std::vector<std::uint32_t>(kFrames, 5)});

        std::vector<std::size_t> expected;
        for (const Event& first : events) {
            const bool undone = std::ranges::any_of(events, [&](const Event& later) {
                if (later.frame <= first.frame || later.frame > first.frame + kWithin ||
                    later.kind == first.kind)
                    return false;
                if (first.kind == TrackEventKind::Split)
                    return std::ranges::count_if(later.from, [&](std::uint32_t t) {
                               return std::ranges::find(first.to, t) != first.to.end();
                           }) >= 2;
                return later.from.front() == first.to.front();
            });
            if (undone)
                expected.push_back(first.frame);
        }
        std::vector<std::size_t> found;
        for (const model::Artefact& flicker : flickersOf(tracks, std::move(list), groups))
            found.push_back(flicker.frame);
        std::ranges::sort(found);
        EXPECT_EQ(found, expected) << "seed " << seed;
    }
}
