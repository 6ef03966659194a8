// Flow groups on hand-made label sequences, the coupled filter, and the size balance of every
// track on the dev-small LAMMPS run.
#include "algorithms/FlowGroupExtractor.h"

#include "algorithms/ClusterTracker.h"
#include "algorithms/CriterionRegistry.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/GroupedFrame.h"
#include "tests/support/RunValues.h"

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
    EXPECT_EQ(tests::groupValues(run.flows)[0], (tests::FlowGroupValue{a, 0, b, 1, {4}}));
    EXPECT_EQ(run.flows.group(0).travelTime(), 1u);
    EXPECT_EQ(run.flows.trackFlows(a).frames[0].toTracks, 1u);
    EXPECT_EQ(run.flows.trackFlows(b).frames[1].fromTracks, 1u);
    EXPECT_EQ(run.flows.trackFlows(a).frames[0].evaporated, 0u);
    EXPECT_EQ(run.flows.trackFlows(b).frames[1].condensed, 0u);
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
    EXPECT_EQ(tests::groupValues(run.flows)[0], (tests::FlowGroupValue{a, 0, a, 3, {4}}));
    EXPECT_EQ(tests::column(run.flows.trackFlows(a), &model::FlowCounts::evaporated),
              (std::vector<std::uint32_t>{1, 0, 0, 0}));
    EXPECT_EQ(tests::column(run.flows.trackFlows(a), &model::FlowCounts::condensed),
              (std::vector<std::uint32_t>{0, 0, 0, 1}));
}

TEST(FlowGroupExtractorTest, EvaporatedMoleculeJoiningAnotherTrackLaterFormsASlowGroup) {
    const std::vector<Frame> frames = {{kSeven, {1, 1, 1, 1, 2, 2, 2}},
                                       {kSeven, {1, 1, 1, 0, 2, 2, 2}},
                                       {kSeven, {1, 1, 1, 2, 2, 2, 2}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    const std::uint32_t b = run.trackOf(frames, 0, 5);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(tests::groupValues(run.flows)[0], (tests::FlowGroupValue{a, 0, b, 2, {4}}));
    EXPECT_EQ(run.flows.trackFlows(a).frames[0].evaporated, 1u);
    EXPECT_EQ(run.flows.trackFlows(b).frames[2].condensed, 1u);
    EXPECT_EQ(run.flows.trackFlows(b).frames[2].fromTracks, 0u);
}

TEST(FlowGroupExtractorTest, EvaporationWithoutReturnIsCountedButFormsNoGroup) {
    const std::vector<std::int64_t> ids = {1, 2, 3, 4};
    const std::vector<Frame> frames = {
        {ids, {1, 1, 1, 1}}, {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 0}}};
    const Extracted run = extract(frames);
    EXPECT_TRUE(run.flows.groups().empty());
    EXPECT_EQ(tests::column(run.flows.trackFlows(0), &model::FlowCounts::evaporated),
              (std::vector<std::uint32_t>{1, 0, 0}));
    EXPECT_EQ(run.flows.trackFlows(0).outflowAt(0), 1u);
}

TEST(FlowGroupExtractorTest, CondensationOfAMoleculeInTheVapourFromTheStartFormsNoGroup) {
    const std::vector<std::int64_t> ids = {1, 2, 3, 4};
    const std::vector<Frame> frames = {
        {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 0}}, {ids, {1, 1, 1, 1}}};
    const Extracted run = extract(frames);
    EXPECT_TRUE(run.flows.groups().empty());
    EXPECT_EQ(tests::column(run.flows.trackFlows(0), &model::FlowCounts::condensed),
              (std::vector<std::uint32_t>{0, 0, 1}));
    EXPECT_EQ(run.flows.trackFlows(0).inflowAt(2), 1u);
}

TEST(FlowGroupExtractorTest, MoleculeMissingFromAFrameCountsAsAnExcursionThroughTheVapour) {
    const std::vector<Frame> frames = {
        {{1, 2, 3, 4}, {1, 1, 1, 1}}, {{3, 1, 2}, {1, 1, 1}}, {{4, 3, 2, 1}, {1, 1, 1, 1}}};
    const Extracted run = extract(frames);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(tests::groupValues(run.flows)[0], (tests::FlowGroupValue{0, 0, 0, 2, {4}}));
    EXPECT_EQ(run.flows.trackFlows(0).frames[0].evaporated, 1u);
    EXPECT_EQ(run.flows.trackFlows(0).frames[2].condensed, 1u);
}

TEST(FlowGroupExtractorTest, GroupMembersAreSortedIdsOfAllMoleculesSharingTheKey) {
    const std::vector<Frame> frames = {{{1, 2, 3, 4, 5, 6, 7, 8}, {1, 1, 1, 1, 1, 2, 2, 2}},
                                       {{8, 7, 6, 5, 4, 3, 2, 1}, {2, 2, 2, 2, 2, 1, 1, 1}}};
    const Extracted run = extract(frames);
    const std::uint32_t a = run.trackOf(frames, 0, 1);
    const std::uint32_t b = run.trackOf(frames, 0, 6);
    ASSERT_EQ(run.flows.groups().size(), 1u);
    EXPECT_EQ(tests::groupValues(run.flows)[0], (tests::FlowGroupValue{a, 0, b, 1, {4, 5}}));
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
        const model::ClusterTrack track = tracks.track(t);
        const model::TrackFlows flow = flows.trackFlows(t);
        const auto size = [&](std::size_t f) { return track.existsAt(f) ? track.sizeAt(f) : 0u; };
        const auto out = [&](std::size_t f) { return track.existsAt(f) ? flow.outflowAt(f) : 0u; };
        const auto in = [&](std::size_t f) { return track.existsAt(f) ? flow.inflowAt(f) : 0u; };
        const std::size_t first = track.firstFrame == 0 ? 0 : track.firstFrame - 1;
        for (std::size_t f = first; f <= track.lastFrame() && f + 1 < tracks.frameCount(); ++f)
            EXPECT_EQ(size(f + 1) + out(f), size(f) + in(f + 1)) << "track " << t << " frame " << f;
        for (const model::FlowCounts& counts : flow.frames)
            evaporated += counts.evaporated;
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
        for (const model::FlowCounts& counts : flows.trackFlows(t).frames)
            total += counts.toTracks;
        EXPECT_EQ(total, toTracks[t]) << "track " << t;
    }
    // A nucleation run exchanges molecules in both ways; an empty result would balance too.
    EXPECT_GT(direct, 0u);
    EXPECT_GT(excursions, 0u);
    EXPECT_GT(evaporated, 0u);
}

namespace {

// ARCHITECTURE.md §6's flow-group rules written out plainly with maps, to check the extractor's
// look-ups by position and by ID against.
struct ReferenceFlows {
    std::vector<tests::FlowGroupValue> groups;
    std::vector<std::vector<model::FlowCounts>> counts; // per track over its span
};

ReferenceFlows referenceFlows(const model::ClusterTracks& tracks,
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
    ReferenceFlows out;
    for (std::uint32_t t = 0; t < tracks.trackCount(); ++t)
        out.counts.emplace_back(tracks.track(t).sizes.size());
    const auto at = [&](std::uint32_t track, std::size_t frame) -> model::FlowCounts& {
        return out.counts[track][frame - tracks.track(track).firstFrame];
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
                ++at(state.track, f - 1).evaporated;
                state = {kNone, state.track, f - 1};
            } else if (state.track != kNone) {
                ++at(state.track, f - 1).toTracks;
                ++at(track, f).fromTracks;
                members[{state.track, f - 1, track, f}].push_back(id);
                state = {track, kNone, 0};
            } else {
                ++at(track, f).condensed;
                if (state.lastTrack != kNone)
                    members[{state.lastTrack, state.lastFrame, track, f}].push_back(id);
                state = {track, kNone, 0};
            }
        }
        for (auto& [id, state] : states)
            if (!present.contains(id) && state.track != kNone) {
                ++at(state.track, f - 1).evaporated;
                state = {kNone, state.track, f - 1};
            }
    }
    for (auto& [key, ids] : members) {
        std::sort(ids.begin(), ids.end());
        out.groups.push_back(
            {std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), ids});
    }
    return out;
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
        const ReferenceFlows reference = referenceFlows(run.tracks, frames);
        EXPECT_EQ(tests::groupValues(run.flows), reference.groups) << "seed " << seed;
        groups += reference.groups.size();
        ASSERT_EQ(run.flows.trackCount(), reference.counts.size());
        for (std::uint32_t t = 0; t < run.flows.trackCount(); ++t) {
            const model::TrackFlows got = run.flows.trackFlows(t);
            EXPECT_EQ(got.firstFrame, run.tracks.track(t).firstFrame);
            EXPECT_EQ(tests::valuesOf(got.frames), reference.counts[t])
                << "seed " << seed << " track " << t;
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
        EXPECT_TRUE(extractor.finish() == run.flows) << "pass " << pass;
    }
}
