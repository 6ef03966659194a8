// What a selection means at one frame of one run (model/SelectionAtFrame.h): the molecules to
// halo (a track's follow the track), the selected clusters (the run's own tracks and flow
// groups; otherwise clusters made mostly of the selection), the overlap of each cluster and of
// each track with a selection made elsewhere. By hand on the hand-built run (and a second copy
// of it standing for another criterion), and on a computed run against a brute-force reading.
#include "model/SelectionAtFrame.h"

#include "tests/support/ClusterRunReference.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/HandBuiltClusterRun.h"

#include <gtest/gtest.h>
#include <random>

using namespace coalesce;
using model::Selection;
using model::selectionAtFrame;
using Ids = std::vector<std::int64_t>;
using Clusters = std::vector<std::uint32_t>;
using Shares = std::vector<double>;

namespace {

constexpr model::DataSetId kDataSet = 1;
constexpr model::ClusterRunId kRunA = 1; // the hand-built run
constexpr model::ClusterRunId kRunB = 2; // another run of the same data (a copy)

class SelectionAtFrameTest : public ::testing::Test {
protected:
    std::shared_ptr<const model::ClusterRun> a_ = tests::handBuiltClusterRun();
    std::shared_ptr<const model::ClusterRun> b_ = tests::handBuiltClusterRun();
};

} // namespace

TEST_F(SelectionAtFrameTest, ATrackSelectionFollowsItsTrackThroughTheFrames) {
    // Track 0: cluster 1 = {1, 2, 3} at frame 0, cluster 2 = {2, 3} at frame 1.
    const Selection track = Selection::ofTracks(kDataSet, kRunA, *a_, {0});
    const model::SelectionAtFrame first = selectionAtFrame(track, a_.get(), kRunA, *a_, 0);
    EXPECT_EQ(first.molecules, (Ids{1, 2, 3}));
    EXPECT_EQ(first.selectedClusters, Clusters{1});
    EXPECT_EQ(first.clusterOverlap, (Shares{1.0, 0.0}));
    const model::SelectionAtFrame second = selectionAtFrame(track, a_.get(), kRunA, *a_, 1);
    EXPECT_EQ(second.molecules, (Ids{2, 3}));
    EXPECT_EQ(second.selectedClusters, Clusters{2});
    EXPECT_EQ(second.clusterOverlap, (Shares{0.0, 1.0, 0.0}));
    EXPECT_EQ(model::selectedMoleculesAt(track, a_.get(), 100), (Ids{2, 3}));
    EXPECT_TRUE(model::selectedMoleculesAt(track, a_.get(), 50).empty()); // no such frame
}

TEST_F(SelectionAtFrameTest, ATrackOfAnotherRunMarksTheClustersHoldingItsMoleculesThere) {
    const Selection track = Selection::ofTracks(kDataSet, kRunA, *a_, {1});
    // Track 1 of A at frame 1 is {1, 4..8}: B's cluster 1 there, all of it.
    const model::SelectionAtFrame inB = selectionAtFrame(track, a_.get(), kRunB, *b_, 1);
    EXPECT_EQ(inB.molecules, (Ids{1, 4, 5, 6, 7, 8}));
    EXPECT_EQ(inB.selectedClusters, Clusters{1});
    EXPECT_EQ(inB.clusterOverlap, (Shares{1.0, 0.0, 0.0}));
    // With A gone, the track is the molecules ever in it, {1, 4..8}: at frame 0, B's cluster 2
    // {4..8} holds five of six and cluster 1 {1, 2, 3} one.
    const model::SelectionAtFrame gone = selectionAtFrame(track, nullptr, kRunB, *b_, 0);
    EXPECT_EQ(gone.molecules, (Ids{1, 4, 5, 6, 7, 8}));
    EXPECT_EQ(gone.selectedClusters, Clusters{2});
    EXPECT_DOUBLE_EQ(gone.clusterOverlap[0], 1.0 / 6.0);
    EXPECT_DOUBLE_EQ(gone.clusterOverlap[1], 5.0 / 6.0);
    EXPECT_EQ(gone.clustersHoldingAny(), (Clusters{1, 2}));
}

TEST_F(SelectionAtFrameTest, ParticlesSelectTheClustersMadeMostlyOfThemAndShadeByTheirShare) {
    const Selection particles = Selection::ofParticles(kDataSet, {4, 5, 6, 9});
    // Frame 0: cluster 2 {4..8} is three fifths selected; cluster 1 holds none.
    const model::SelectionAtFrame first = selectionAtFrame(particles, nullptr, kRunA, *a_, 0);
    EXPECT_EQ(first.molecules, particles.particleIds);
    EXPECT_EQ(first.selectedClusters, Clusters{2});
    EXPECT_EQ(first.clusterOverlap, (Shares{0.0, 0.75}));
    // Frame 1: half of {9, 10} and half of {1, 4..8} are not more than half.
    const model::SelectionAtFrame second = selectionAtFrame(particles, nullptr, kRunA, *a_, 1);
    EXPECT_TRUE(second.selectedClusters.empty());
    EXPECT_EQ(second.clusterOverlap, (Shares{0.75, 0.0, 0.25}));
    EXPECT_EQ(second.clustersHoldingAny(), (Clusters{1, 3}));
}

TEST_F(SelectionAtFrameTest, AClusterSelectsItselfAtItsFrameAndWhatIsMostlyItElsewhere) {
    const Selection cluster = Selection::ofClusters(kDataSet, kRunA, *a_, 0, {1}); // {1, 2, 3}
    EXPECT_EQ(selectionAtFrame(cluster, a_.get(), kRunA, *a_, 0).selectedClusters, Clusters{1});
    // Frame 1: {2, 3} is all of it; {1, 4..8} only one of six.
    const model::SelectionAtFrame later = selectionAtFrame(cluster, a_.get(), kRunA, *a_, 1);
    EXPECT_EQ(later.molecules, (Ids{1, 2, 3}));
    EXPECT_EQ(later.selectedClusters, Clusters{2});
}

TEST_F(SelectionAtFrameTest, AFlowGroupSelectsTheClustersHoldingMostOfIt) {
    // Particle 1 leaves track 0 (cluster 1 at frame 0) for track 1 (cluster 1 at frame 1).
    const Selection group = Selection::ofFlowGroups(kDataSet, kRunA, *a_, {0});
    EXPECT_EQ(selectionAtFrame(group, a_.get(), kRunA, *a_, 0).selectedClusters, Clusters{1});
    EXPECT_EQ(selectionAtFrame(group, a_.get(), kRunA, *a_, 1).selectedClusters, Clusters{1});
    // In another run the same molecule is one of six: no cluster is mostly it.
    const model::SelectionAtFrame inB = selectionAtFrame(group, a_.get(), kRunB, *b_, 1);
    EXPECT_TRUE(inB.selectedClusters.empty());
    EXPECT_EQ(inB.clusterOverlap, (Shares{1.0, 0.0, 0.0}));
}

TEST_F(SelectionAtFrameTest, NothingSelectedOrAFrameTheRunLacksMarksNothing) {
    const model::SelectionAtFrame none = selectionAtFrame({}, nullptr, kRunA, *a_, 1);
    EXPECT_TRUE(none.molecules.empty());
    EXPECT_TRUE(none.selectedClusters.empty());
    EXPECT_EQ(none.clusterOverlap, (Shares{0.0, 0.0, 0.0}));
    const Selection particles = Selection::ofParticles(kDataSet, {1});
    const model::SelectionAtFrame beyond = selectionAtFrame(particles, nullptr, kRunA, *a_, 2);
    EXPECT_TRUE(beyond.molecules.empty());
    EXPECT_TRUE(beyond.clusterOverlap.empty());
    EXPECT_EQ(model::trackOverlap({}, *a_), (Shares{0.0, 0.0, 0.0}));
}

TEST_F(SelectionAtFrameTest, ATracksOverlapIsTheShareOfTheSelectionEverInIt) {
    // 1 and 2 were in track 0; 1 in track 1 at frame 1; 9 in track 2.
    const Shares overlap = model::trackOverlap(Selection::ofParticles(kDataSet, {1, 2, 9}), *a_);
    ASSERT_EQ(overlap.size(), 3u);
    EXPECT_DOUBLE_EQ(overlap[0], 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(overlap[1], 1.0 / 3.0);
    EXPECT_DOUBLE_EQ(overlap[2], 1.0 / 3.0);
}

TEST_F(SelectionAtFrameTest, OnAComputedRunEverythingAgreesWithABruteForceReading) {
    const auto dev = tests::openDevTrajectory();
    const auto run =
        tests::computeRun(dev->trajectory, dev->trajectory.types, "geometric:cutoff=1.5,name=tw");
    const auto other =
        tests::computeRun(dev->trajectory, dev->trajectory.types, "distance:cutoff=1.3,name=d");
    const std::vector<std::set<std::int64_t>> everIn = tests::everInEachTrack(*other);

    // A random tenth of the molecules, and a long track of the other run.
    const auto lastFrame = tests::clusterOfIds(*run, run->frameCount() - 1);
    std::mt19937 random(5);
    Ids picked;
    for (const auto& [id, cluster] : lastFrame)
        if (random() % 10 == 0)
            picked.push_back(id);
    std::uint32_t longest = 0;
    for (std::uint32_t t = 0; t < other->tracks().trackCount(); ++t)
        if (other->tracks().track(t).sizes.size() > other->tracks().track(longest).sizes.size())
            longest = t;
    const Selection selections[] = {Selection::ofParticles(kDataSet, picked),
                                    Selection::ofTracks(kDataSet, kRunB, *other, {longest})};

    for (const Selection& selection : selections) {
        for (const std::size_t frame : {std::size_t{10}, std::size_t{55}, run->frameCount() - 1}) {
            // M(f): the track's members at f in its own run, or the particles.
            std::set<std::int64_t> molecules(selection.particleIds.begin(),
                                             selection.particleIds.end());
            if (selection.origin == Selection::Origin::Track) {
                molecules.clear();
                for (const auto& [id, cluster] : tests::clusterOfIds(*other, frame))
                    if (cluster != 0 && other->tracks().trackOf(frame, cluster) == longest)
                        molecules.insert(id);
            }
            const std::size_t clusters = run->labels().clusterCount(frame);
            std::vector<std::size_t> size(clusters + 1, 0), held(clusters + 1, 0);
            for (const auto& [id, cluster] : tests::clusterOfIds(*run, frame)) {
                ++size[cluster];
                held[cluster] += molecules.count(id);
            }
            Clusters selected;
            Shares overlap;
            for (std::uint32_t k = 1; k <= clusters; ++k) {
                if (2 * held[k] > size[k])
                    selected.push_back(k);
                overlap.push_back(molecules.empty() ? 0.0
                                                    : double(held[k]) / double(molecules.size()));
            }
            const model::SelectionAtFrame at =
                selectionAtFrame(selection, other.get(), kRunA, *run, frame);
            EXPECT_EQ(at.molecules, Ids(molecules.begin(), molecules.end())) << frame;
            EXPECT_EQ(at.selectedClusters, selected) << frame;
            EXPECT_EQ(at.clusterOverlap, overlap) << frame;
        }
    }

    // Per track of the other run, the share of the picked molecules ever in it.
    const Shares overlap = model::trackOverlap(selections[0], *other);
    ASSERT_EQ(overlap.size(), everIn.size());
    std::size_t shared = 0;
    for (std::size_t t = 0; t < everIn.size(); ++t) {
        std::size_t count = 0;
        for (const std::int64_t id : picked)
            count += everIn[t].count(id);
        EXPECT_DOUBLE_EQ(overlap[t], double(count) / double(picked.size())) << t;
        shared += count > 0;
    }
    EXPECT_GT(shared, 5u);
}
