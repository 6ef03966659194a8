// Hand-made label sequences for every tracking event, and a property test over random
// sequences checking the bookkeeping and the track rule against a brute-force recomputation.
#include "algorithms/ClusterTracker.h"

#include "model/data/Error.h"
#include "tests/support/GroupedFrame.h"
#include "tests/support/RunValues.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <random>
#include <tuple>

using namespace coalesce;
using namespace coalesce::algorithms;
using Event = tests::EventValue;
using model::TrackEventKind;

namespace {

struct Frame {
    std::vector<std::int64_t> ids;
    model::ClusterLabels labels;
};

// `members`: (particle ID, group) in frame order; group 0 = in no cluster, equal groups form
// one cluster (of any size, minSize 1).
Frame frameOf(const std::vector<std::pair<std::int64_t, int>>& members) {
    Frame frame;
    std::vector<int> groups;
    for (const auto& [id, group] : members) {
        frame.ids.push_back(id);
        groups.push_back(group);
    }
    frame.labels = tests::labelsOfGroups(groups);
    return frame;
}

std::uint32_t clusterOf(const Frame& frame, std::int64_t id) {
    const auto at = std::find(frame.ids.begin(), frame.ids.end(), id);
    return frame.labels.label(std::size_t(at - frame.ids.begin()));
}

struct Tracked {
    std::vector<Frame> frames;
    model::ClusterTracks tracks;

    // The track holding particle `id` at frame `f`.
    std::uint32_t track(std::size_t f, std::int64_t id) const {
        return tracks.trackOf(f, clusterOf(frames[f], id));
    }
    std::vector<Event> eventsAt(std::size_t f) const {
        std::vector<Event> result;
        for (const model::TrackEvent& event : tracks.events())
            if (event.frame == f)
                result.push_back(tests::valueOf(event));
        return result;
    }
};

Tracked track(std::vector<Frame> frames) {
    ClusterTracker tracker;
    for (const Frame& frame : frames)
        tracker.addFrame(frame.ids, frame.labels);
    return {std::move(frames), tracker.finish()};
}

TEST(ClusterTrackerTest, ClustersOfTheFirstFrameAreBornInClusterOrder) {
    const Tracked run = track({frameOf({{1, 7}, {2, 0}, {3, 9}, {4, 7}})});
    ASSERT_EQ(run.tracks.trackCount(), 2u);
    EXPECT_EQ(run.track(0, 1), 0u);
    EXPECT_EQ(run.track(0, 3), 1u);
    EXPECT_EQ(tests::valuesOf(run.tracks.track(0).sizes), std::vector<std::uint32_t>{2});
    EXPECT_EQ(run.eventsAt(0), (std::vector<Event>{{0, TrackEventKind::Birth, {}, {0}},
                                                   {0, TrackEventKind::Birth, {}, {1}}}));
}

TEST(ClusterTrackerTest, BirthContinuationAndDeathAcrossReorderedFrames) {
    const Tracked run =
        track({frameOf({{1, 1}, {2, 1}, {3, 1}}), frameOf({{5, 2}, {3, 1}, {1, 1}, {4, 2}, {2, 1}}),
               frameOf({{4, 1}, {5, 1}})});
    const std::uint32_t a = run.track(0, 1);
    const std::uint32_t b = run.track(1, 4);
    EXPECT_EQ(run.track(1, 2), a);
    EXPECT_NE(b, a);
    EXPECT_EQ(run.track(2, 5), b);
    EXPECT_EQ(run.eventsAt(1), (std::vector<Event>{{1, TrackEventKind::Continuation, {a}, {a}},
                                                   {1, TrackEventKind::Birth, {}, {b}}}));
    EXPECT_EQ(run.eventsAt(2), (std::vector<Event>{{2, TrackEventKind::Death, {a}, {}},
                                                   {2, TrackEventKind::Continuation, {b}, {b}}}));
    EXPECT_EQ(run.tracks.track(a).firstFrame, 0u);
    EXPECT_EQ(run.tracks.track(a).lastFrame(), 1u);
    EXPECT_EQ(tests::valuesOf(run.tracks.track(a).sizes), (std::vector<std::uint32_t>{3, 3}));
    EXPECT_EQ(run.tracks.track(b).firstFrame, 1u);
    EXPECT_EQ(tests::valuesOf(run.tracks.track(b).sizes), (std::vector<std::uint32_t>{2, 2}));
}

TEST(ClusterTrackerTest, MergeOfTwoTracksKeepsTheLargerOnesId) {
    const Tracked run = track({frameOf({{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 2}, {6, 2}}),
                               frameOf({{6, 1}, {5, 1}, {4, 1}, {3, 1}, {2, 1}, {1, 1}})});
    const std::uint32_t large = run.track(0, 1);
    const std::uint32_t small = run.track(0, 5);
    EXPECT_EQ(run.track(1, 5), large);
    EXPECT_EQ(tests::valuesOf(run.tracks.track(large).sizes), (std::vector<std::uint32_t>{4, 6}));
    EXPECT_EQ(run.tracks.track(small).lastFrame(), 0u);
    EXPECT_EQ(run.eventsAt(1),
              (std::vector<Event>{{1, TrackEventKind::Death, {small}, {}},
                                  {1, TrackEventKind::Continuation, {large}, {large}},
                                  {1, TrackEventKind::Merge, {large, small}, {large}}}));
}

TEST(ClusterTrackerTest, EqualOverlapsInAMergeGoToTheLargerPredecessor) {
    // Both predecessors give two particles; the one of size 4 wins over the one of size 2,
    // whichever comes first in the frame.
    const Tracked run = track({frameOf({{5, 2}, {6, 2}, {1, 1}, {2, 1}, {3, 1}, {4, 1}}),
                               frameOf({{1, 1}, {2, 1}, {5, 1}, {6, 1}})});
    EXPECT_EQ(run.track(1, 1), run.track(0, 1));
}

TEST(ClusterTrackerTest, FullTiesGoToTheLowerTrackIdAndTheFirstCluster) {
    // Two equal tracks merge completely: the lower track ID continues. Then the merged
    // cluster splits into equal halves: the half numbered first in its frame continues.
    const Tracked run =
        track({frameOf({{3, 2}, {4, 2}, {1, 1}, {2, 1}}), frameOf({{1, 1}, {2, 1}, {3, 1}, {4, 1}}),
               frameOf({{3, 1}, {4, 1}, {1, 2}, {2, 2}})});
    EXPECT_EQ(run.track(0, 3), 0u);
    EXPECT_EQ(run.track(1, 1), 0u);
    EXPECT_EQ(run.track(2, 3), 0u);
    EXPECT_EQ(run.track(2, 1), 2u);
}

TEST(ClusterTrackerTest, SplitContinuesIntoTheLargestPartAndBirthsTheOthers) {
    const Tracked run = track({frameOf({{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}}),
                               frameOf({{5, 1}, {6, 1}, {1, 2}, {2, 2}, {3, 2}, {4, 2}})});
    const std::uint32_t a = run.track(0, 1);
    EXPECT_EQ(run.track(1, 1), a);
    const std::uint32_t offshoot = run.track(1, 5);
    EXPECT_NE(offshoot, a);
    EXPECT_EQ(run.eventsAt(1),
              (std::vector<Event>{
                  {1, TrackEventKind::Continuation, {a}, {a}},
                  {1, TrackEventKind::Split, {a}, {std::min(a, offshoot), std::max(a, offshoot)}},
                  {1, TrackEventKind::Birth, {}, {offshoot}}}));
}

TEST(ClusterTrackerTest, MergeAndSplitInTheSameFramePair) {
    // A = {1..6} splits into {1..4} and {5, 6}; {5, 6} merges with B = {7, 8, 9}. B gives the
    // merged cluster more particles than A does, so B continues there and A in {1..4}.
    const Tracked run =
        track({frameOf({{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}, {7, 2}, {8, 2}, {9, 2}}),
               frameOf({{1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 2}, {6, 2}, {7, 2}, {8, 2}, {9, 2}})});
    const std::uint32_t a = run.track(0, 1);
    const std::uint32_t b = run.track(0, 7);
    EXPECT_EQ(run.track(1, 1), a);
    EXPECT_EQ(run.track(1, 5), b);
    EXPECT_EQ(run.tracks.trackCount(), 2u);
    EXPECT_EQ(run.eventsAt(1),
              (std::vector<Event>{
                  {1, TrackEventKind::Continuation, {a}, {a}},
                  {1, TrackEventKind::Continuation, {b}, {b}},
                  {1, TrackEventKind::Merge, {std::min(a, b), std::max(a, b)}, {b}},
                  {1, TrackEventKind::Split, {a}, {std::min(a, b), std::max(a, b)}},
              }));
}

TEST(ClusterTrackerTest, ParticlesThatAppearOrVanishAreJoinedByIdOnly) {
    // Particle 20 vanishes, 50 and 60 appear; 40 condenses from the vapour. The cluster keeps
    // its track through the two particles it shares with its predecessor.
    const Tracked run = track({frameOf({{10, 1}, {20, 1}, {30, 1}, {40, 0}}),
                               frameOf({{60, 3}, {50, 2}, {40, 2}, {30, 2}, {10, 2}, {61, 3}})});
    const std::uint32_t a = run.track(0, 10);
    EXPECT_EQ(run.track(1, 50), a);
    EXPECT_EQ(tests::valuesOf(run.tracks.track(a).sizes), (std::vector<std::uint32_t>{3, 4}));
    const std::uint32_t fresh = run.track(1, 60);
    EXPECT_NE(fresh, a);
    EXPECT_EQ(run.tracks.track(fresh).firstFrame, 1u);
}

TEST(ClusterTrackerTest, AFrameWithoutClustersEndsEveryTrack) {
    const Tracked run =
        track({frameOf({{1, 1}, {2, 1}}), frameOf({{1, 0}, {2, 0}}), frameOf({{1, 1}, {2, 1}})});
    EXPECT_EQ(run.tracks.tracksOfFrame(1).size(), 0u);
    EXPECT_EQ(run.tracks.trackCount(), 2u);
    EXPECT_EQ(run.eventsAt(1), (std::vector<Event>{{1, TrackEventKind::Death, {0}, {}}}));
    EXPECT_EQ(run.eventsAt(2), (std::vector<Event>{{2, TrackEventKind::Birth, {}, {1}}}));
}

TEST(ClusterTrackerTest, MalformedFramesAreRefusedAndLeaveTheTrackerUnchanged) {
    ClusterTracker tracker;
    const Frame good = frameOf({{1, 1}, {2, 1}});
    tracker.addFrame(good.ids, good.labels);
    const Frame duplicate = frameOf({{1, 1}, {1, 0}});
    EXPECT_THROW(tracker.addFrame(duplicate.ids, duplicate.labels), model::Error);
    const Frame duplicateInVapour = frameOf({{3, 0}, {3, 0}});
    EXPECT_THROW(tracker.addFrame(duplicateInVapour.ids, duplicateInVapour.labels), model::Error);
    const std::vector<std::int64_t> tooFew{1};
    EXPECT_THROW(tracker.addFrame(tooFew, good.labels), model::Error);
    EXPECT_EQ(tracker.frameCount(), 1u);
    tracker.addFrame(good.ids, good.labels);
    const model::ClusterTracks tracks = tracker.finish();
    EXPECT_EQ(tracks.trackCount(), 1u);
    EXPECT_EQ(tests::valuesOf(tracks.track(0).sizes), (std::vector<std::uint32_t>{2, 2}));
    EXPECT_EQ(tracker.frameCount(), 0u);
}

// Random frames: a pool of IDs, each present with some probability, in shuffled order; each
// particle mostly keeps its group from frame to frame so tracks, merges and splits all occur.
std::vector<Frame> randomFrames(std::mt19937& rng, std::size_t frameCount) {
    constexpr int kPool = 80;
    constexpr int kGroups = 7;
    std::uniform_int_distribution<int> anyGroup(0, kGroups);
    std::bernoulli_distribution present(0.85), regroup(0.2);
    std::vector<int> group(kPool + 1);
    for (int& g : group)
        g = anyGroup(rng);
    std::vector<Frame> frames;
    for (std::size_t f = 0; f < frameCount; ++f) {
        std::vector<std::pair<std::int64_t, int>> members;
        for (int id = 1; id <= kPool; ++id) {
            if (regroup(rng))
                group[id] = anyGroup(rng);
            if (present(rng))
                members.push_back({std::int64_t(id) * 1000 - 7, group[id]});
        }
        std::shuffle(members.begin(), members.end(), rng);
        frames.push_back(frameOf(members));
    }
    return frames;
}

// The track rule recomputed by brute force: c continues p iff each is the other's best match.
void expectTrackRule(const Tracked& run, std::size_t f) {
    const Frame& before = run.frames[f - 1];
    const Frame& now = run.frames[f];
    std::map<std::int64_t, std::uint32_t> earlierLabel;
    for (std::size_t i = 0; i < before.ids.size(); ++i)
        earlierLabel[before.ids[i]] = before.labels.label(i);
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> overlap;
    for (std::size_t i = 0; i < now.ids.size(); ++i) {
        const auto found = earlierLabel.find(now.ids[i]);
        if (found != earlierLabel.end() && found->second != 0 && now.labels.label(i) != 0)
            ++overlap[{found->second, now.labels.label(i)}];
    }
    const auto bestPredecessor = [&](std::uint32_t c) {
        std::uint32_t best = 0;
        auto key = std::make_tuple(0u, 0u, 0);
        for (const auto& [pair, count] : overlap) {
            if (pair.second != c)
                continue;
            const auto candidate = std::make_tuple(count, before.labels.sizes()[pair.first - 1],
                                                   -int(run.tracks.trackOf(f - 1, pair.first)));
            if (best == 0 || candidate > key)
                std::tie(best, key) = std::make_pair(pair.first, candidate);
        }
        return best;
    };
    const auto bestSuccessor = [&](std::uint32_t p) {
        std::uint32_t best = 0;
        auto key = std::make_tuple(0u, 0u, 0);
        for (const auto& [pair, count] : overlap) {
            if (pair.first != p)
                continue;
            const auto candidate =
                std::make_tuple(count, now.labels.sizes()[pair.second - 1], -int(pair.second));
            if (best == 0 || candidate > key)
                std::tie(best, key) = std::make_pair(pair.second, candidate);
        }
        return best;
    };
    for (std::uint32_t c = 1; c <= now.labels.clusterCount(); ++c) {
        const std::uint32_t p = bestPredecessor(c);
        const bool continues = p != 0 && bestSuccessor(p) == c;
        const model::ClusterTrack& track = run.tracks.track(run.tracks.trackOf(f, c));
        if (continues)
            EXPECT_EQ(run.tracks.trackOf(f, c), run.tracks.trackOf(f - 1, p))
                << "frame " << f << " cluster " << c;
        else
            EXPECT_EQ(track.firstFrame, f) << "frame " << f << " cluster " << c;
    }
}

TEST(ClusterTrackerTest, RandomSequencesAccountForEveryMembershipOnceAndFollowTheTrackRule) {
    std::map<TrackEventKind, std::size_t> kindsSeen;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        const Tracked run = track(randomFrames(rng, 12));
        ASSERT_EQ(run.tracks.frameCount(), run.frames.size());
        std::size_t births = 0, deaths = 0;
        for (const model::TrackEvent& event : run.tracks.events()) {
            births += event.kind == TrackEventKind::Birth;
            deaths += event.kind == TrackEventKind::Death;
            ++kindsSeen[event.kind];
        }
        EXPECT_EQ(births, run.tracks.trackCount()) << "seed " << seed;
        std::size_t ended = 0;
        for (const model::ClusterTrack& track : run.tracks.tracks())
            ended += track.lastFrame() + 1 < run.frames.size();
        EXPECT_EQ(deaths, ended) << "seed " << seed;

        for (std::size_t f = 0; f < run.frames.size(); ++f) {
            const model::ClusterLabels& labels = run.frames[f].labels;
            ASSERT_EQ(run.tracks.tracksOfFrame(f).size(), labels.clusterCount());
            // Each cluster in exactly one track, each track alive at f in exactly one cluster
            // of the same size: every clustered particle is counted once.
            std::map<std::uint32_t, std::uint32_t> clusterOfTrack;
            for (std::uint32_t c = 1; c <= labels.clusterCount(); ++c) {
                const std::uint32_t t = run.tracks.trackOf(f, c);
                ASSERT_LT(t, run.tracks.trackCount());
                EXPECT_TRUE(clusterOfTrack.emplace(t, c).second) << "seed " << seed;
                ASSERT_TRUE(run.tracks.track(t).existsAt(f));
                EXPECT_EQ(run.tracks.track(t).sizeAt(f), labels.sizes()[c - 1]);
            }
            std::size_t trackTotal = 0;
            for (std::uint32_t t = 0; t < run.tracks.trackCount(); ++t)
                if (run.tracks.track(t).existsAt(f)) {
                    EXPECT_TRUE(clusterOfTrack.contains(t)) << "seed " << seed;
                    trackTotal += run.tracks.track(t).sizeAt(f);
                }
            const auto clustered = std::count_if(labels.labels().begin(), labels.labels().end(),
                                                 [](std::uint32_t l) { return l != 0; });
            EXPECT_EQ(trackTotal, std::size_t(clustered)) << "seed " << seed << " frame " << f;
            if (f > 0)
                expectTrackRule(run, f);
        }
    }
    // The sequences must exercise every event, or the checks above prove little.
    EXPECT_EQ(kindsSeen.size(), 5u);
}

} // namespace

namespace {

// The track rule and event order of ClusterTracker.h, written out plainly with maps, to check
// the tracker's joins by position and by sorted ID against.
model::ClusterTracks referenceTracks(const std::vector<Frame>& frames) {
    constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::vector<std::uint32_t>> trackOf;
    std::vector<tests::TrackValue> tracks;
    std::vector<Event> events;
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const model::ClusterLabels& now = frames[f].labels;
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> overlap;
        if (f > 0) {
            std::map<std::int64_t, std::uint32_t> earlier;
            for (std::size_t i = 0; i < frames[f - 1].ids.size(); ++i)
                earlier[frames[f - 1].ids[i]] = frames[f - 1].labels.label(i);
            for (std::size_t i = 0; i < frames[f].ids.size(); ++i)
                if (earlier.contains(frames[f].ids[i]) && earlier[frames[f].ids[i]] != 0 &&
                    now.label(i) != 0)
                    ++overlap[{earlier[frames[f].ids[i]], now.label(i)}];
        }
        const std::vector<std::uint32_t> none;
        const std::vector<std::uint32_t>& previous = f > 0 ? trackOf[f - 1] : none;
        std::map<std::uint32_t,
                 std::pair<std::uint32_t, std::tuple<std::uint32_t, std::uint32_t, int>>>
            bestP, bestS;
        std::map<std::uint32_t, std::vector<std::uint32_t>> predecessors, successors;
        for (const auto& [pair, count] : overlap) {
            const auto [p, c] = pair;
            const auto pKey =
                std::make_tuple(count, frames[f - 1].labels.sizes()[p - 1], -int(previous[p - 1]));
            const auto sKey = std::make_tuple(count, now.sizes()[c - 1], -int(c));
            if (!bestP.contains(c) || pKey > bestP[c].second)
                bestP[c] = {p, pKey};
            if (!bestS.contains(p) || sKey > bestS[p].second)
                bestS[p] = {c, sKey};
            predecessors[c].push_back(previous[p - 1]);
            successors[p].push_back(c);
        }
        std::vector<std::uint32_t> current(now.clusterCount(), kNone);
        std::vector<bool> continued(previous.size(), false);
        for (std::uint32_t c = 1; c <= now.clusterCount(); ++c)
            if (bestP.contains(c) && bestS[bestP[c].first].first == c) {
                current[c - 1] = previous[bestP[c].first - 1];
                continued[bestP[c].first - 1] = true;
            }
        std::vector<Event> births;
        for (std::uint32_t& t : current)
            if (t == kNone) {
                t = std::uint32_t(tracks.size());
                tracks.push_back({f, {}});
                births.push_back({f, TrackEventKind::Birth, {}, {t}});
            }
        for (std::size_t p = 0; p < previous.size(); ++p)
            if (!continued[p])
                events.push_back({f, TrackEventKind::Death, {previous[p]}, {}});
        for (std::uint32_t c = 1; c <= now.clusterCount(); ++c)
            if (current[c - 1] < tracks.size() - births.size())
                events.push_back(
                    {f, TrackEventKind::Continuation, {current[c - 1]}, {current[c - 1]}});
        for (auto& [c, from] : predecessors)
            if (from.size() > 1) {
                std::sort(from.begin(), from.end());
                events.push_back({f, TrackEventKind::Merge, from, {current[c - 1]}});
            }
        for (const auto& [p, to] : successors)
            if (to.size() > 1) {
                std::vector<std::uint32_t> toTracks;
                for (const std::uint32_t c : to)
                    toTracks.push_back(current[c - 1]);
                std::sort(toTracks.begin(), toTracks.end());
                events.push_back({f, TrackEventKind::Split, {previous[p - 1]}, toTracks});
            }
        events.insert(events.end(), births.begin(), births.end());
        for (std::uint32_t c = 1; c <= now.clusterCount(); ++c)
            tracks[current[c - 1]].sizes.push_back(now.sizes()[c - 1]);
        trackOf.push_back(std::move(current));
    }
    return tests::tracksOf(std::move(trackOf), tracks, events);
}

// Random frames whose particle set and order mostly stay as they were (the tracker then joins
// by position) and now and then are reshuffled or lose and gain particles (a join by ID).
std::vector<Frame> framesWithOccasionalSetChanges(std::mt19937& rng, std::size_t frameCount) {
    std::vector<Frame> frames;
    for (tests::GroupedFrame& frame : tests::framesWithOccasionalSetChanges(rng, frameCount, 1))
        frames.push_back({std::move(frame.ids), frame.labels()});
    return frames;
}

} // namespace

TEST(ClusterTrackerTest, JoinsByPositionAndByIdGiveTheReferenceTracksWhenTheParticleSetChanges) {
    std::size_t positional = 0, byId = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        const std::vector<Frame> frames = framesWithOccasionalSetChanges(rng, 30);
        for (std::size_t f = 1; f < frames.size(); ++f)
            (frames[f].ids == frames[f - 1].ids ? positional : byId) += 1;
        const Tracked run = track(frames);
        const model::ClusterTracks reference = referenceTracks(frames);
        ASSERT_EQ(run.tracks.frameCount(), reference.frameCount());
        for (std::size_t f = 0; f < frames.size(); ++f)
            EXPECT_TRUE(std::ranges::equal(run.tracks.tracksOfFrame(f), reference.tracksOfFrame(f)))
                << "seed " << seed << " frame " << f;
        ASSERT_EQ(run.tracks.trackCount(), reference.trackCount()) << "seed " << seed;
        for (std::uint32_t t = 0; t < reference.trackCount(); ++t) {
            EXPECT_EQ(run.tracks.track(t).firstFrame, reference.track(t).firstFrame);
            EXPECT_EQ(tests::valuesOf(run.tracks.track(t).sizes),
                      tests::valuesOf(reference.track(t).sizes));
        }
        EXPECT_EQ(tests::eventValues(run.tracks), tests::eventValues(reference)) << "seed " << seed;
    }
    // Both joins must have been exercised, many times.
    EXPECT_GT(positional, 200u);
    EXPECT_GT(byId, 50u);
}
