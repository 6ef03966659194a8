// The flow groups' mean positions: on the dev-small LAMMPS run every group's means equal a
// brute-force reference taken from the frames themselves; on hand-made periodic frames a group
// straddling a box face averages among its members, not to the box's middle, its arrival is the
// image nearest its departure, a molecule that vanished from the frames is found again, and a
// run on molecules places each by its centre of mass; inconsistent input is refused.
#include "algorithms/FlowGroupPositionExtractor.h"

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterTracker.h"
#include "algorithms/FlowGroupExtractor.h"
#include "model/data/Error.h"
#include "tests/model/io/FormatTestSupport.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/FrameBuilder.h"
#include "tests/support/GroupedFrame.h"
#include "tests/support/RunValues.h"

#include <gtest/gtest.h>
#include <map>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

// The cluster of track `track` at `frame`.
std::uint32_t clusterOf(const model::ClusterTracks& tracks, std::size_t frame,
                        std::uint32_t track) {
    const auto ofFrame = tracks.tracksOfFrame(frame);
    const auto at = std::find(ofFrame.begin(), ofFrame.end(), track);
    EXPECT_NE(at, ofFrame.end()) << "track " << track << " at frame " << frame;
    return std::uint32_t(at - ofFrame.begin()) + 1;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance,
                const std::string& what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << what << " axis " << i;
}

// A hand-made frame: IDs, cluster groups (0 = vapour) and x positions (y = z = 5).
struct PlacedFrame {
    tests::GroupedFrame grouped;
    std::vector<double> x;
};

// Each cluster's record with its centre: the mean of its members unwrapped about the first.
model::ClusterProperties centresOf(const PlacedFrame& frame, const model::ClusterLabels& labels,
                                   const model::Box& box) {
    std::vector<model::ClusterRecord> records(labels.clusterCount());
    std::vector<glm::dvec3> first(labels.clusterCount());
    for (std::size_t i = 0; i < frame.x.size(); ++i) {
        const std::uint32_t label = labels.label(i);
        if (label == 0)
            continue;
        model::ClusterRecord& r = records[label - 1];
        const glm::dvec3 p(frame.x[i], 5.0, 5.0);
        if (r.size == 0)
            first[label - 1] = p;
        r.cluster = label;
        r.centre += first[label - 1] + box.minimumImage(p - first[label - 1]);
        ++r.size;
    }
    for (model::ClusterRecord& r : records)
        r.centre /= double(r.size);
    return model::ClusterProperties(std::move(records), "hand-made");
}

struct Positioned {
    model::FlowGroups flows;
    model::FlowGroupPositions positions;
};

Positioned positionsOf(const std::vector<PlacedFrame>& frames, const model::Box& box) {
    ClusterTracker tracker;
    FlowGroupPositionExtractor positions;
    for (const PlacedFrame& f : frames) {
        const model::ClusterLabels labels = f.grouped.labels();
        tracker.addFrame(f.grouped.ids, labels);
        std::vector<glm::dvec3> placed;
        for (const double x : f.x)
            placed.emplace_back(x, 5.0, 5.0);
        positions.addFrame({f.grouped.ids, labels, tracker.tracksOfLastFrame(), placed,
                            centresOf(f, labels, box), box});
    }
    const model::ClusterTracks tracks = tracker.finish();
    FlowGroupExtractor extractor(tracks);
    for (const PlacedFrame& f : frames)
        extractor.addFrame(f.grouped.ids, f.grouped.labels());
    Positioned out{extractor.finish(), {}};
    out.positions = positions.finish(out.flows);
    return out;
}

const model::Box kTenBox =
    model::Box::orthogonal(glm::dvec3(0.0), glm::dvec3(10.0), {true, true, true});

} // namespace

TEST(FlowGroupPositionExtractorTest, MeansOnTheDevDataEqualABruteForceReferenceFromTheFrames) {
    const auto dev = tests::openDevTrajectory();
    model::ProgressToken progress;
    const auto run =
        ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                             {ClusterRunRequest::parse("geometric:cutoff=1.5,neighbours=4")}, {},
                             progress)
            .front();
    const model::FlowGroups& flows = run->flowGroups();
    ASSERT_GT(flows.groupCount(), 100u);
    ASSERT_EQ(run->flowGroupPositions().size(), flows.groupCount());
    std::vector<std::shared_ptr<const model::ParticleFrame>> frames;
    std::vector<std::map<std::int64_t, std::size_t>> indexOf(run->frameCount());
    for (std::size_t f = 0; f < run->frameCount(); ++f) {
        frames.push_back(dev->trajectory.frames->readFrame(f));
        for (std::size_t i = 0; i < frames[f]->ids.size(); ++i)
            indexOf[f][frames[f]->ids[i]] = i;
    }
    // Mean of the members at `frame`, each unwrapped about the centre of the cluster that
    // track `track` has there.
    const auto meanAt = [&](const model::FlowGroup& group, std::size_t frame, std::uint32_t track) {
        const glm::dvec3 centre =
            run->properties(frame).cluster(clusterOf(run->tracks(), frame, track)).centre;
        glm::dvec3 sum(0.0);
        for (const std::int64_t id : group.members) {
            const glm::dvec3& p = frames[frame]->positions[indexOf[frame].at(id)];
            sum += centre + frames[frame]->box.minimumImage(p - centre);
        }
        return sum / double(group.count());
    };
    std::size_t acrossAFace = 0;
    for (std::size_t g = 0; g < flows.groupCount(); ++g) {
        const model::FlowGroup group = flows.group(g);
        const glm::dvec3 departure = meanAt(group, group.fromFrame, group.fromTrack);
        const glm::dvec3 arrival = meanAt(group, group.toFrame, group.toTrack);
        const model::Box& box = frames[group.toFrame]->box;
        const model::FlowGroupPlace& place = run->flowGroupPositions()[g];
        expectNear(place.departure, departure, 1e-9, "departure of group " + std::to_string(g));
        expectNear(place.arrival, departure + box.minimumImage(arrival - departure), 1e-9,
                   "arrival of group " + std::to_string(g));
        const glm::dvec3 f = box.toFractional(place.departure);
        acrossAFace += glm::any(glm::lessThan(f, glm::dvec3(0.0))) ||
                       glm::any(glm::greaterThanEqual(f, glm::dvec3(1.0)));
    }
    // Clusters straddle the faces in many frames (tests/data/dev-small/README.md): some groups
    // leave one at a place outside the box.
    EXPECT_GT(acrossAFace, 0u);
}

TEST(FlowGroupPositionExtractorTest, AGroupAcrossAPeriodicFaceAveragesAmongItsMembers) {
    // P = {1, 2, 3, 7, 8} about x = 2, Q = {4, 5, 6} straddling x = 0. Then 2 and 3 move to
    // Q, arriving at 9.9 and 0.1 (their naive mean, 5, is the box's middle); 4 leaves Q, is
    // missing from frame 2 and joins P at frame 3.
    const std::vector<std::int64_t> all = {1, 2, 3, 4, 5, 6, 7, 8};
    const std::vector<std::int64_t> without4 = {1, 2, 3, 5, 6, 7, 8};
    const std::vector<PlacedFrame> frames = {
        {{all, {1, 1, 1, 2, 2, 2, 1, 1}}, {1.5, 2.0, 2.5, 9.5, 9.75, 0.25, 1.75, 2.25}},
        {{all, {1, 2, 2, 2, 2, 2, 1, 1}}, {1.5, 9.9, 0.1, 9.5, 9.75, 0.25, 1.75, 2.25}},
        {{without4, {1, 2, 2, 2, 2, 1, 1}}, {1.5, 9.9, 0.1, 9.75, 0.25, 1.75, 2.25}},
        {{all, {1, 2, 2, 1, 2, 2, 1, 1}}, {1.5, 9.9, 0.1, 2.2, 9.75, 0.25, 1.75, 2.25}},
    };
    const Positioned run = positionsOf(frames, kTenBox);
    const std::vector<tests::FlowGroupValue> groups = tests::groupValues(run.flows);
    ASSERT_EQ(groups.size(), 2u);
    ASSERT_EQ(run.positions.size(), 2u);
    // Sorted by from track: P (track 0) first.
    EXPECT_EQ(groups[0].members, (std::vector<std::int64_t>{2, 3}));
    EXPECT_EQ(groups[0].fromFrame, 0u);
    EXPECT_EQ(groups[0].toFrame, 1u);
    expectNear(run.positions[0].departure, {2.25, 5.0, 5.0}, 1e-12, "2 and 3 leaving P");
    // Unwrapped about Q's centre (9.9, 10.1), mean 10.0; its image nearest 2.25 is 0.0.
    expectNear(run.positions[0].arrival, {0.0, 5.0, 5.0}, 1e-12, "2 and 3 joining Q");
    EXPECT_EQ(groups[1].members, (std::vector<std::int64_t>{4}));
    EXPECT_EQ(groups[1].fromFrame, 1u);
    EXPECT_EQ(groups[1].toFrame, 3u);
    expectNear(run.positions[1].departure, {9.5, 5.0, 5.0}, 1e-12, "4 leaving Q");
    // P's 2.2 seen from 9.5 is 2.7 further along x, across the face.
    expectNear(run.positions[1].arrival, {12.2, 5.0, 5.0}, 1e-12, "4 joining P");
}

TEST(FlowGroupPositionExtractorTest, ARunOnMoleculesPlacesEachMoleculeByItsCentreOfMass) {
    // Diatomic molecules (H of mass 3 at centre − 0.125, L of mass 1 at centre + 0.375) in a
    // periodic box 16 wide; distance criterion on the centres, cut-off 1.5. A = molecules 1-4
    // at x = 15, 15.875, 0.25, 15.5, straddling x = 0 (molecule 2's atoms lie at 15.75 and
    // 0.25); B = molecules 5-7 at x = 7, 8, 9. Molecule 2 then joins B at x = 9.625.
    const model::Box box =
        model::Box::orthogonal(glm::dvec3(0.0), glm::dvec3(16.0), {true, true, true});
    const auto frameWithCentres = [&](std::vector<double> centres, std::int64_t timestep) {
        std::vector<glm::dvec3> positions;
        std::vector<std::uint32_t> types;
        model::ParticleFrame frame;
        for (std::size_t m = 0; m < centres.size(); ++m) {
            positions.push_back(box.wrap({centres[m] - 0.125, 8.0, 8.0}));
            positions.push_back(box.wrap({centres[m] + 0.375, 8.0, 8.0}));
            types.insert(types.end(), {0, 1});
        }
        frame = tests::frameOfParticles(box, positions, 1, types, {"H", "L"});
        for (std::size_t m = 0; m < centres.size(); ++m)
            frame.moleculeIds.insert(frame.moleculeIds.end(),
                                     {std::int64_t(m + 1), std::int64_t(m + 1)});
        frame.timestep = timestep;
        return frame;
    };
    std::vector<model::ParticleFrame> frames;
    frames.push_back(frameWithCentres({15.0, 15.875, 0.25, 15.5, 7.0, 8.0, 9.0}, 0));
    frames.push_back(frameWithCentres({15.0, 9.625, 0.25, 15.5, 7.0, 8.0, 9.0}, 100));
    model::Trajectory trajectory;
    trajectory.path = "molecules.xyz";
    trajectory.frames = std::make_shared<model::io::test::VectorFrameSource>(std::move(frames));
    trajectory.types = tests::typesWithMasses({{"H", 3.0}, {"L", 1.0}});
    model::ProgressToken progress;
    const auto run =
        ClusterAnalysis::run(trajectory, trajectory.types,
                             {ClusterRunRequest::parse("distance:cutoff=1.5,molecules=true")}, {},
                             progress)
            .front();
    ASSERT_EQ(run->flowGroups().groupCount(), 1u);
    const model::FlowGroup group = run->flowGroups().group(0);
    EXPECT_EQ(tests::valuesOf(group.members), (std::vector<std::int64_t>{3, 4})); // its atoms
    EXPECT_EQ(group.fromFrame, 0u);
    EXPECT_EQ(group.toFrame, 1u);
    // The centre of mass, unwrapped about A's centre: not the atoms' mean (16.0 and 9.75), nor
    // the wrapped 0-side of the face.
    expectNear(run->flowGroupPositions()[0].departure, {15.875, 8.0, 8.0}, 1e-12, "departure");
    expectNear(run->flowGroupPositions()[0].arrival, {9.625, 8.0, 8.0}, 1e-12, "arrival");
}

TEST(FlowGroupPositionExtractorTest, InconsistentFramesAndForeignGroupsAreRefused) {
    FlowGroupPositionExtractor positions;
    const std::vector<std::int64_t> ids = {1, 2, 3};
    const model::ClusterLabels labels = tests::labelsOfGroups({1, 1, 0});
    const std::vector<std::uint32_t> tracks = {0};
    const std::vector<glm::dvec3> placed(3, glm::dvec3(1.0));
    model::ClusterRecord cluster;
    cluster.cluster = 1;
    cluster.size = 2;
    const model::ClusterProperties clusters({cluster}, "hand-made");
    const std::vector<glm::dvec3> short_(2, glm::dvec3(1.0));
    EXPECT_THROW(positions.addFrame({ids, labels, tracks, short_, clusters, kTenBox}),
                 model::Error);
    EXPECT_THROW(positions.addFrame({ids, labels, {}, placed, clusters, kTenBox}), model::Error);
    const std::vector<std::int64_t> repeated = {1, 1, 3};
    EXPECT_THROW(positions.addFrame({repeated, labels, tracks, placed, clusters, kTenBox}),
                 model::Error);
    EXPECT_EQ(positions.frameCount(), 0u);
    positions.addFrame({ids, labels, tracks, placed, clusters, kTenBox});
    positions.addFrame({ids, labels, tracks, placed, clusters, kTenBox});
    // A group of another run: nobody changed track here.
    model::FlowGroupList list;
    list.add(0, 0, 0, 1, std::vector<std::int64_t>{3});
    EXPECT_THROW(positions.finish(model::FlowGroups(std::move(list), {0}, {{{}, {}}})),
                 model::Error);
}
