// Flow groups on hand-made label sequences, the coupled filter, and the size balance of every
// track on the dev-small LAMMPS run.
#include "algorithms/FlowGroupExtractor.h"

#include "algorithms/ClusterTracker.h"
#include "algorithms/CriterionRegistry.h"
#include "algorithms/FlowGroupFilter.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/GroupedFrame.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

// One frame by hand: particle IDs and per particle a cluster group (0 = vapour).
using Frame = tests::GroupedFrame;

struct Extracted {
    model::ClusterTracks tracks;
    model::FlowGroups flows;

    // The track of the cluster holding particle `id` at `frame` of `frames`.
    std::uint32_t trackOf(const std::vector<Frame>& frames, std::size_t frame,
                          std::int64_t id) const {
        const Frame& f = frames[frame];
        const auto i = std::size_t(std::find(f.ids.begin(), f.ids.end(), id) - f.ids.begin());
        return tracks.trackOf(frame, f.labels().label(i));
    }
};

Extracted extract(const std::vector<Frame>& frames) {
    ClusterTracker tracker;
    for (const Frame& f : frames)
        tracker.addFrame(f.ids, f.labels());
    Extracted run{tracker.finish(), {}};
    FlowGroupExtractor extractor(run.tracks);
    for (const Frame& f : frames)
        extractor.addFrame(f.ids, f.labels());
    run.flows = extractor.finish();
    return run;
}

const std::vector<std::int64_t> kSeven = {1, 2, 3, 4, 5, 6, 7};

} // namespace

TEST(FlowGroupExtractorTest, MoleculeMovingBetweenClustersInConsecutiveFramesFormsADirectGroup) {
    const std::vector<Frame> frames = {{kSeven, {1, 1, 1, 1, 2, 2, 2}},
                                       {kSeven, {1, 1, 1, 2, 2, 2, 2}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    const std::uint32_t b = run.trackOf(frames, 0, 5);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(run.flows.groups()[0], (model::FlowGroup{a, 0, b, 1, {4}}));
    EXPECT_EQ(run.flows.groups()[0].travelTime(), 1u);
    EXPECT_EQ(run.flows.trackFlows(a).toTracks[0], 1u);
    EXPECT_EQ(run.flows.trackFlows(b).fromTracks[1], 1u);
    EXPECT_EQ(run.flows.trackFlows(a).evaporated[0], 0u);
    EXPECT_EQ(run.flows.trackFlows(b).condensed[1], 0u);
}

TEST(FlowGroupExtractorTest, ExcursionThroughTheVapourBackToTheSameTrackFormsASlowGroup) {
    const std::vector<std::int64_t> ids = {1, 2, 3, 4, 5};
    const std::vector<Frame> frames = {{ids, {1, 1, 1, 1, 0}},
                                       {ids, {1, 1, 1, 0, 0}},
                                       {ids, {1, 1, 1, 0, 0}},
                                       {ids, {1, 1, 1, 1, 0}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    ASSERT_EQ(run.tracks.trackCount(), 1u);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(run.flows.groups()[0], (model::FlowGroup{a, 0, a, 3, {4}}));
    EXPECT_EQ(run.flows.trackFlows(a).evaporated, (std::vector<std::uint32_t>{1, 0, 0, 0}));
    EXPECT_EQ(run.flows.trackFlows(a).condensed, (std::vector<std::uint32_t>{0, 0, 0, 1}));
}

TEST(FlowGroupExtractorTest, EvaporatedMoleculeJoiningAnotherTrackLaterFormsASlowGroup) {
    const std::vector<Frame> frames = {{kSeven, {1, 1, 1, 1, 2, 2, 2}},
                                       {kSeven, {1, 1, 1, 0, 2, 2, 2}},
                                       {kSeven, {1, 1, 1, 2, 2, 2, 2}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    const std::uint32_t b = run.trackOf(frames, 0, 5);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(run.flows.groups()[0], (model::FlowGroup{a, 0, b, 2, {4}}));
    EXPECT_EQ(run.flows.trackFlows(a).evaporated[0], 1u);
    EXPECT_EQ(run.flows.trackFlows(b).condensed[2], 1u);
    EXPECT_EQ(run.flows.trackFlows(b).fromTracks[2], 0u);
}

TEST(FlowGroupExtractorTest, EvaporationWithoutReturnIsCountedButFormsNoGroup) {
    const std::vector<std::int64_t> ids = {1, 2, 3, 4};
    const std::vector<Frame> frames = {
        {ids, {1, 1, 1, 1}}, {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 0}}};
    const Extracted run = extract(frames);
    EXPECT_TRUE(run.flows.groups().empty());
    EXPECT_EQ(run.flows.trackFlows(0).evaporated, (std::vector<std::uint32_t>{1, 0, 0}));
    EXPECT_EQ(run.flows.trackFlows(0).outflowAt(0), 1u);
}

TEST(FlowGroupExtractorTest, CondensationOfAMoleculeInTheVapourFromTheStartFormsNoGroup) {
    const std::vector<std::int64_t> ids = {1, 2, 3, 4};
    const std::vector<Frame> frames = {
        {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 1}}};
    const Extracted run = extract(frames);
    EXPECT_TRUE(run.flows.groups().empty());
    EXPECT_EQ(run.flows.trackFlows(0).condensed, (std::vector<std::uint32_t>{0, 0, 1}));
    EXPECT_EQ(run.flows.trackFlows(0).inflowAt(2), 1u);
}

TEST(FlowGroupExtractorTest, MoleculeMissingFromAFrameCountsAsAnExcursionThroughTheVapour) {
    const std::vector<Frame> frames = {
        {{1, 2, 3, 4}, {1, 1, 1, 1}}, {{3, 1, 2}, {1, 1, 1}}, {{4, 3, 2, 1}, {1, 1, 1, 1}}};
    const Extracted run = extract(frames);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(run.flows.groups()[0], (model::FlowGroup{0, 0, 0, 2, {4}}));
    EXPECT_EQ(run.flows.trackFlows(0).evaporated[0], 1u);
    EXPECT_EQ(run.flows.trackFlows(0).condensed[2], 1u);
}

TEST(FlowGroupExtractorTest, GroupMembersAreSortedIdsOfAllMoleculesSharingTheKey) {
    const std::vector<Frame> frames = {{{1, 2, 3, 4, 5, 6, 7, 8}, {1, 1, 1, 1, 1, 2, 2, 2}},
                                       {{8, 7, 6, 5, 4, 3, 2, 1}, {2, 2, 2, 2, 2, 1, 1, 1}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    const std::uint32_t b = run.trackOf(frames, 0, 6);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(run.flows.groups()[0], (model::FlowGroup{a, 0, b, 1, {4, 5}}));
}

TEST(FlowGroupExtractorTest, InconsistentFramesAreRejectedAndLeaveTheExtractorUnchanged) {
    const std::vector<std::int64_t> ids = {1, 2, 3};
    const Frame frame{ids, {1, 1, 0}};
    ClusterTracker tracker;
    tracker.addFrame(frame.ids, frame.labels());
    const model::ClusterTracks tracks = tracker.finish();
    FlowGroupExtractor extractor(tracks);
    EXPECT_THROW(extractor.finish(), model::Error);
    const std::vector<std::int64_t> shorter = {1, 2};
    EXPECT_THROW(extractor.addFrame(shorter, frame.labels()), model::Error);
    const std::vector<std::int64_t> repeated = {1, 2, 1};
    EXPECT_THROW(extractor.addFrame(repeated, frame.labels()), model::Error);
    const Frame twoClusters{ids, {1, 2, 0}};
    EXPECT_THROW(extractor.addFrame(ids, twoClusters.labels()), model::Error);
    EXPECT_EQ(extractor.frameCount(), 0u);
    extractor.addFrame(ids, frame.labels());
    EXPECT_THROW(extractor.addFrame(ids, frame.labels()), model::Error);
    EXPECT_EQ(extractor.frameCount(), 1u);
    EXPECT_TRUE(extractor.finish().groups().empty());
}

TEST(FlowGroupFilterTest, DeclaresFourIntegerParametersWithDefaults) {
    const auto values = model::parseParameters(FlowGroupFilter::parameters(), "", "flow groups");
    EXPECT_EQ(values.integer("min_count"), 2);
    EXPECT_EQ(values.integer("max_travel"), 5);
    EXPECT_EQ(values.integer("short_time"), 1);
    EXPECT_EQ(values.integer("large_group"), 10);
    EXPECT_THROW(model::parseParameters(FlowGroupFilter::parameters(), "min_count=0", "flow"),
                 model::Error);
}

TEST(FlowGroupFilterTest, SmallAndSlowGroupsAreDroppedUnlessShortLivedOrLarge) {
    const auto values = model::parseParameters(
        FlowGroupFilter::parameters(), "min_count=3,max_travel=4,short_time=2,large_group=6",
        "flow groups");
    const FlowGroupFilter filter(values);
    const auto group = [](std::size_t travel, std::size_t count) {
        model::FlowGroup g{0, 10, 1, 10 + travel, {}};
        for (std::size_t i = 0; i < count; ++i)
            g.members.push_back(std::int64_t(i));
        return g;
    };
    EXPECT_TRUE(filter.keeps(group(3, 3)));  // big enough and fast enough
    EXPECT_FALSE(filter.keeps(group(3, 2))); // too small, not short-lived
    EXPECT_TRUE(filter.keeps(group(2, 1)));  // too small but short-lived
    EXPECT_FALSE(filter.keeps(group(5, 5))); // too slow, not large
    EXPECT_TRUE(filter.keeps(group(5, 6)));  // too slow but large
    EXPECT_TRUE(filter.keeps(group(4, 3)));  // at both limits

    // Coupling: a large group is kept however slow, but a short-lived one is still dropped when
    // the short-time exception lies beyond the travel limit and it is small.
    const FlowGroupFilter loose(model::parseParameters(
        FlowGroupFilter::parameters(), "min_count=3,max_travel=1,short_time=3,large_group=6",
        "flow groups"));
    EXPECT_FALSE(loose.keeps(group(2, 1)));
    EXPECT_FALSE(loose.keeps(group(2, 3)));
    EXPECT_TRUE(loose.keeps(group(9, 6)));

    const model::FlowGroups all({group(3, 2), group(5, 6)}, {});
    const model::FlowGroups kept = filter.apply(all);
    ASSERT_EQ(kept.groups().size(), 1u);
    EXPECT_EQ(kept.groups()[0].count(), 6u);
}

TEST(FlowGroupExtractorTest, EveryTrackSizeBalancesWithItsFlowsOnTheDevData) {
    const auto dev = coalesce::tests::openDevTrajectory();
    const model::Trajectory& trajectory = dev->trajectory;
    model::ProgressToken progress;
    ASSERT_EQ(trajectory.frameCount(), 101u);
    const ClusterCriterion& criterion = CriterionRegistry::instance().get("geometric");
    const model::ParameterValues values = criterion.parse("cutoff=1.5,neighbours=4");

    std::vector<std::vector<std::int64_t>> ids;
    std::vector<model::ClusterLabels> labels;
    ClusterTracker tracker;
    for (std::size_t f = 0; f < trajectory.frameCount(); ++f) {
        const auto frame = trajectory.frames->readFrame(f);
        labels.push_back(
            criterion.label(*frame, trajectory.types, values, progress, trajectory.path));
        ids.push_back(frame->ids);
        tracker.addFrame(ids.back(), labels.back());
    }
    const model::ClusterTracks tracks = tracker.finish();
    FlowGroupExtractor extractor(tracks);
    for (std::size_t f = 0; f < ids.size(); ++f)
        extractor.addFrame(ids[f], labels[f]);
    const model::FlowGroups flows = extractor.finish();

    std::size_t direct = 0, excursions = 0, evaporated = 0;
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t) {
        const model::ClusterTrack& track = tracks.track(t);
        const model::TrackFlows& flow = flows.trackFlows(t);
        const auto size = [&](std::size_t f) { return track.existsAt(f) ? track.sizeAt(f) : 0u; };
        const auto out = [&](std::size_t f) { return track.existsAt(f) ? flow.outflowAt(f) : 0u; };
        const auto in = [&](std::size_t f) { return track.existsAt(f) ? flow.inflowAt(f) : 0u; };
        const std::size_t first = track.firstFrame == 0 ? 0 : track.firstFrame - 1;
        for (std::size_t f = first; f <= track.lastFrame() && f + 1 < tracks.frameCount(); ++f)
            EXPECT_EQ(size(f + 1) + out(f), size(f) + in(f + 1)) << "track " << t << " frame " << f;
        for (const std::uint32_t n : flow.evaporated)
            evaporated += n;
    }
    std::vector<std::size_t> toTracks(tracks.trackCount(), 0);
    for (const model::FlowGroup& group : flows.groups()) {
        ASSERT_GT(group.count(), 0u);
        ASSERT_GT(group.toFrame, group.fromFrame);
        if (group.travelTime() == 1) {
            EXPECT_NE(group.fromTrack, group.toTrack);
            toTracks[group.fromTrack] += group.count();
            ++direct;
        } else {
            ++excursions;
        }
    }
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t) {
        std::size_t total = 0;
        for (const std::uint32_t n : flows.trackFlows(t).toTracks)
            total += n;
        EXPECT_EQ(total, toTracks[t]) << "track " << t;
    }
    // A nucleation run exchanges molecules in both ways; an empty result would balance too.
    EXPECT_GT(direct, 0u);
    EXPECT_GT(excursions, 0u);
    EXPECT_GT(evaporated, 0u);
}

namespace {

// DESIGN.md §6's flow-group rules written out plainly with maps, to check the extractor's
// look-ups by position and by ID against.
model::FlowGroups referenceFlows(const model::ClusterTracks& tracks,
                                 const std::vector<Frame>& frames) {
    constexpr std::uint32_t kNone = UINT32_MAX;
    struct State {
        std::uint32_t track = kNone, lastTrack = kNone;
        std::size_t lastFrame = 0;
    };
    std::map<std::int64_t, State> states;
    std::map<std::tuple<std::uint32_t, std::size_t, std::uint32_t, std::size_t>,
             std::vector<std::int64_t>>
        members;
    std::vector<model::TrackFlows> flows(tracks.trackCount());
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t) {
        const std::size_t span = tracks.track(t).sizes.size();
        flows[t] = {tracks.track(t).firstFrame, std::vector<std::uint32_t>(span),
                    std::vector<std::uint32_t>(span), std::vector<std::uint32_t>(span),
                    std::vector<std::uint32_t>(span)};
    }
    const auto at = [](std::vector<std::uint32_t>& counts, const model::TrackFlows& track,
                       std::size_t frame) -> std::uint32_t& {
        return counts[frame - track.firstFrame];
    };
    for (std::size_t f = 0; f < frames.size(); ++f) {
        const model::ClusterLabels labels = frames[f].labels();
        std::set<std::int64_t> present;
        for (std::size_t i = 0; i < frames[f].ids.size(); ++i) {
            const std::int64_t id = frames[f].ids[i];
            present.insert(id);
            State& state = states[id];
            const std::uint32_t track =
                labels.label(i) == 0 ? kNone : tracks.trackOf(f, labels.label(i));
            if (f == 0 || track == state.track) {
                state.track = track;
                continue;
            }
            if (track == kNone) {
                ++at(flows[state.track].evaporated, flows[state.track], f - 1);
                state = {kNone, state.track, f - 1};
            } else if (state.track != kNone) {
                ++at(flows[state.track].toTracks, flows[state.track], f - 1);
                ++at(flows[track].fromTracks, flows[track], f);
                members[{state.track, f - 1, track, f}].push_back(id);
                state = {track, kNone, 0};
            } else {
                ++at(flows[track].condensed, flows[track], f);
                if (state.lastTrack != kNone)
                    members[{state.lastTrack, state.lastFrame, track, f}].push_back(id);
                state = {track, kNone, 0};
            }
        }
        for (auto& [id, state] : states)
            if (!present.contains(id) && state.track != kNone) {
                ++at(flows[state.track].evaporated, flows[state.track], f - 1);
                state = {kNone, state.track, f - 1};
            }
    }
    std::vector<model::FlowGroup> groups;
    for (auto& [key, ids] : members) {
        std::sort(ids.begin(), ids.end());
        groups.push_back(
            {std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), ids});
    }
    return model::FlowGroups(std::move(groups), std::move(flows));
}

} // namespace

TEST(FlowGroupExtractorTest, LookupsByPositionAndByIdGiveTheReferenceGroupsWhenTheSetChanges) {
    std::size_t positional = 0, byId = 0, groups = 0;
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        const std::vector<Frame> frames = tests::framesWithOccasionalSetChanges(rng, 30, 10);
        for (std::size_t f = 1; f < frames.size(); ++f)
            (frames[f].ids == frames[f - 1].ids ? positional : byId) += 1;
        const Extracted run = extract(frames);
        const model::FlowGroups reference = referenceFlows(run.tracks, frames);
        EXPECT_EQ(run.flows.groups(), reference.groups()) << "seed " << seed;
        groups += reference.groups().size();
        ASSERT_EQ(run.flows.trackCount(), reference.trackCount());
        for (std::uint32_t t = 0; t < reference.trackCount(); ++t) {
            const model::TrackFlows& got = run.flows.trackFlows(t);
            const model::TrackFlows& want = reference.trackFlows(t);
            EXPECT_EQ(got.firstFrame, want.firstFrame);
            EXPECT_EQ(got.toTracks, want.toTracks) << "seed " << seed << " track " << t;
            EXPECT_EQ(got.evaporated, want.evaporated) << "seed " << seed << " track " << t;
            EXPECT_EQ(got.fromTracks, want.fromTracks) << "seed " << seed << " track " << t;
            EXPECT_EQ(got.condensed, want.condensed) << "seed " << seed << " track " << t;
        }
    }
    EXPECT_GT(positional, 200u);
    EXPECT_GT(byId, 50u);
    EXPECT_GT(groups, 500u);
}

TEST(FlowGroupExtractorTest, FinishedExtractorGivesTheSameGroupsForTheSameTracksAgain) {
    std::mt19937 rng(7);
    const std::vector<Frame> frames = tests::framesWithOccasionalSetChanges(rng, 20, 10);
    const Extracted run = extract(frames);
    FlowGroupExtractor extractor(run.tracks);
    for (int pass = 0; pass < 2; ++pass) {
        for (const Frame& f : frames)
            extractor.addFrame(f.ids, f.labels());
        EXPECT_EQ(extractor.finish().groups(), run.flows.groups()) << "pass " << pass;
    }
}
