// The analysis pipeline end to end on the dev-small LAMMPS run: every frame of every run,
// read back from the compact label store, equals the independent references; the result does
// not depend on the number of threads; errors and cancellation leave cleanly.
#include "algorithms/ClusterAnalysis.h"

#include "ReferencePartitions.h"
#include "algorithms/ClusterTracker.h"
#include "model/data/Error.h"
#include "tests/support/DevTrajectory.h"

#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

const std::string kData = std::string(COALESCE_TEST_DATA_DIR) + "/dev-small/";

std::vector<ClusterRunRequest> requests(std::initializer_list<const char*> specs) {
    std::vector<ClusterRunRequest> out;
    for (const char* spec : specs)
        out.push_back(ClusterRunRequest::parse(spec));
    return out;
}

std::vector<std::shared_ptr<const model::ClusterRun>>
analyse(const model::Trajectory& trajectory, const std::vector<ClusterRunRequest>& runs,
        unsigned threads) {
    model::ProgressToken progress;
    auto result = ClusterAnalysis::run(trajectory, trajectory.types, runs, {"", threads}, progress);
    EXPECT_DOUBLE_EQ(progress.fraction(), 1.0);
    return result;
}

std::size_t identicalFrames(const model::ClusterRun& run,
                            const std::vector<test::FrameLabels>& reference) {
    std::size_t identical = 0;
    for (std::size_t f = 0; f < run.frameCount(); ++f) {
        const model::ClusterLabelSeries::Frame frame = run.labels().frame(f);
        const std::vector<std::int64_t> ours(frame.labels.labels().begin(),
                                             frame.labels.labels().end());
        const std::string difference = test::comparePartitions(*frame.ids, ours, reference[f]);
        EXPECT_EQ(difference, "") << run.info().name << " frame " << f;
        identical += difference.empty();
    }
    return identical;
}

} // namespace

TEST(ClusterAnalysisTest, ThreeRunsInOnePassMatchTheReferencesInEveryFrame) {
    const auto dev = tests::openDevTrajectory();
    const auto runs = analyse(dev->trajectory,
                              requests({"distance:cutoff=1.5", "geometric:cutoff=1.5,name=tw",
                                        "hill:epsilon=1,sigma=1,rc=2.5"}),
                              2);
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0]->info().name, "distance");
    EXPECT_EQ(runs[1]->info().name, "tw");
    EXPECT_EQ(runs[1]->info().spec(), "geometric:cutoff=1.5,neighbours=4,min_size=2,name=tw");
    for (const auto& run : runs)
        ASSERT_EQ(run->frameCount(), 101u);
    EXPECT_EQ(
        identicalFrames(*runs[0], test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_dist")),
        101u);
    EXPECT_EQ(
        identicalFrames(*runs[1], test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_tw")),
        101u);
    EXPECT_EQ(identicalFrames(*runs[2], test::readCsvLabels(kData + "ref_hill.csv.gz")), 101u);
}

// A sweep's runs share each frame's neighbour search (the largest cut-off's); each must still
// be exactly the run computed alone, labels and tracks.
TEST(ClusterAnalysisTest, SweepRunsSharingSearchesEqualTheRunsComputedAlone) {
    const auto dev = tests::openDevTrajectory();
    const std::vector<ClusterRunRequest> sweep =
        ClusterRunRequest::expand("geometric:cutoff=1.3:1.7:0.2,neighbours=3:4");
    ASSERT_EQ(sweep.size(), 6u);
    const auto together = analyse(dev->trajectory, sweep, 2);
    for (std::size_t r = 0; r < sweep.size(); ++r) {
        const auto alone = analyse(dev->trajectory, {sweep[r]}, 2).front();
        EXPECT_EQ(together[r]->info().spec(), alone->info().spec());
        ASSERT_EQ(together[r]->frameCount(), 101u);
        std::size_t clustered = 0;
        for (std::size_t f = 0; f < alone->frameCount(); ++f) {
            const auto labels = alone->labels().frame(f).labels;
            EXPECT_EQ(together[r]->labels().frame(f).labels.labels(), labels.labels())
                << sweep[r].name << " frame " << f;
            clustered += labels.clusterCount();
        }
        EXPECT_GT(clustered, 0u) << sweep[r].name;
        EXPECT_TRUE(together[r]->tracks() == alone->tracks()) << sweep[r].name;
    }
    // The sweep's values make different runs.
    EXPECT_NE(together.front()->labels().frame(100).labels.labels(),
              together.back()->labels().frame(100).labels.labels());
}

TEST(ClusterAnalysisTest, ResultsDoNotDependOnTheNumberOfThreads) {
    const auto dev = tests::openDevTrajectory();
    const auto runs = requests({"geometric:cutoff=1.5"});
    const auto one = analyse(dev->trajectory, runs, 1).front();
    const auto three = analyse(dev->trajectory, runs, 3).front();
    ASSERT_EQ(one->frameCount(), three->frameCount());
    for (std::size_t f = 0; f < one->frameCount(); ++f) {
        EXPECT_EQ(one->labels().frame(f).labels.labels(), three->labels().frame(f).labels.labels());
        EXPECT_EQ(one->tracks().tracksOfFrame(f).size(), three->tracks().tracksOfFrame(f).size());
    }
    EXPECT_TRUE(one->tracks() == three->tracks());
    EXPECT_TRUE(one->flowGroups() == three->flowGroups());
}

TEST(ClusterAnalysisTest, RunPartsAgreeWithEachOther) {
    const auto dev = tests::openDevTrajectory();
    const auto run = analyse(dev->trajectory, requests({"geometric:cutoff=1.5"}), 2).front();
    // Tracks from the stored labels equal those the pipeline built while streaming.
    ClusterTracker tracker;
    for (std::size_t f = 0; f < run->frameCount(); ++f) {
        const auto frame = run->labels().frame(f);
        tracker.addFrame(*frame.ids, frame.labels);
        ASSERT_EQ(run->properties(f).clusterCount(), frame.labels.clusterCount());
        for (const model::ClusterRecord& record : run->properties(f).clusters())
            EXPECT_EQ(record.size, frame.labels.sizes()[record.cluster - 1]);
        EXPECT_EQ(run->timesteps()[f], dev->trajectory.frames->timestep(f));
    }
    EXPECT_TRUE(tracker.finish() == run->tracks());
    // The observables count what the labels hold.
    const auto& last = run->observables().frames().back();
    const auto sizes = run->labels().frame(run->frameCount() - 1).labels.sizes();
    EXPECT_EQ(last.largestCluster, *std::max_element(sizes.begin(), sizes.end()));
    // Growth is the size change along the track; nothing at a track's first frame.
    const std::size_t f = run->frameCount() - 1;
    std::size_t continued = 0;
    for (std::uint32_t cluster = 1; cluster <= run->properties(f).clusterCount(); ++cluster) {
        const auto& track = run->tracks().track(run->tracks().trackOf(f, cluster));
        if (track.firstFrame == f) {
            EXPECT_FALSE(run->growth(f, cluster).has_value());
            continue;
        }
        ++continued;
        EXPECT_EQ(*run->growth(f, cluster),
                  std::int64_t(track.sizeAt(f)) - std::int64_t(track.sizeAt(f - 1)));
    }
    EXPECT_GT(continued, 0u);
}

TEST(ClusterAnalysisTest, RepeatedNamesAndUnsupportedMoleculeRunsAreRefusedBeforeReading) {
    const auto dev = tests::openDevTrajectory();
    model::ProgressToken progress;
    try {
        ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                             requests({"distance:cutoff=1.5", "distance:cutoff=1.2"}), {},
                             progress);
        FAIL() << "two runs named distance were accepted";
    } catch (const model::Error& error) {
        EXPECT_NE(std::string(error.what()).find("two runs are named 'distance'"),
                  std::string::npos);
    }
    EXPECT_THROW(ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                                      requests({"hill:molecules=true"}), {}, progress),
                 model::Error);
    EXPECT_EQ(progress.done(), 0u);
}

TEST(ClusterAnalysisTest, AnErrorInAWorkerNamesTheFileAndField) {
    const auto dev = tests::openDevTrajectory();
    model::ProgressToken progress;
    // The dev data has no mol column: the worker's grouping fails on the first frame.
    try {
        ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                             requests({"distance:molecules=true"}), {"", 2}, progress);
        FAIL() << "molecule grouping without a mol column was accepted";
    } catch (const model::Error& error) {
        EXPECT_NE(std::string(error.what()).find("traj.dump.gz"), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("mol"), std::string::npos) << error.what();
    }
}

TEST(ClusterAnalysisTest, CancellingStopsWithCancelled) {
    const auto dev = tests::openDevTrajectory();
    model::ProgressToken progress;
    progress.cancel();
    EXPECT_THROW(ClusterAnalysis::run(dev->trajectory, dev->trajectory.types,
                                      requests({"geometric"}), {"", 2}, progress),
                 model::Cancelled);
}

TEST(ClusterAnalysisTest, BadObservablesParametersAreRefusedWithTheValidKeys) {
    const auto dev = tests::openDevTrajectory();
    model::ProgressToken progress;
    try {
        ClusterAnalysis::run(dev->trajectory, dev->trajectory.types, requests({"geometric"}),
                             {"n_treshold=5", 1}, progress);
        FAIL();
    } catch (const model::Error& error) {
        EXPECT_NE(std::string(error.what()).find("n_threshold"), std::string::npos);
    }
}

TEST(ClusterAnalysisTest, MoleculeRunsClusterMoleculeCentresAndLabelEveryAtom) {
    // Four dimers (atoms 0.8 apart): A and B with centres 1.1 apart, C and D far from all.
    // By atoms every dimer is a cluster; by molecules (min_size 2) only A+B is.
    QTemporaryDir folder;
    const std::string path = folder.filePath("dimers.dump").toStdString();
    {
        std::ofstream out(path);
        for (int timestep : {0, 10}) {
            out << "ITEM: TIMESTEP\n"
                << timestep << "\nITEM: NUMBER OF ATOMS\n8\nITEM: BOX BOUNDS pp pp pp\n"
                << "0 20\n0 20\n0 20\nITEM: ATOMS id mol type x y z\n";
            const double centres[4][3] = {{5, 5, 5}, {6.1, 5, 5}, {15, 15, 15}, {15, 5, 15}};
            for (int m = 0; m < 4; ++m)
                for (int a = 0; a < 2; ++a)
                    out << 2 * m + a + 1 << ' ' << m + 1 << " 1 " << centres[m][0] << ' '
                        << centres[m][1] + (a == 0 ? -0.4 : 0.4) << ' ' << centres[m][2] << '\n';
        }
    }
    model::ProgressToken progress;
    model::io::OpenOptions options;
    options.cacheDirectory = folder.filePath("cache").toStdString();
    const model::Trajectory trajectory = model::io::openTrajectory(path, progress, options);
    const auto runs = analyse(trajectory,
                              requests({"distance:cutoff=1.2,molecules=true,name=molecules",
                                        "distance:cutoff=1.2,name=atoms"}),
                              1);
    for (std::size_t f = 0; f < 2; ++f) {
        const auto molecules = runs[0]->labels().frame(f);
        const auto& labels = molecules.labels.labels(); // atoms by ID 1..8
        EXPECT_EQ(molecules.labels.clusterCount(), 1u);
        EXPECT_NE(labels[0], 0u);
        for (std::size_t atom : {1, 2, 3})
            EXPECT_EQ(labels[atom], labels[0]) << "atom " << atom + 1;
        for (std::size_t atom : {4, 5, 6, 7})
            EXPECT_EQ(labels[atom], 0u) << "atom " << atom + 1;
        EXPECT_EQ(runs[0]->properties(f).cluster(1).size, 4u); // in atoms
        EXPECT_EQ(runs[1]->labels().frame(f).labels.clusterCount(), 3u);
    }
    EXPECT_EQ(runs[0]->info().title, "distance d=1.2 (molecules)");
    EXPECT_TRUE(runs[0]->info().molecules);
}
