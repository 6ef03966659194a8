// compareRuns over the demo with three criteria: a row per frame, each neighbouring pair what
// comparePartitions gives for it, a run compared with itself agrees exactly, fewer than two runs
// give no rows, and a cancelled comparison stops.
#include "algorithms/RunComparison.h"

#include "model/data/Error.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/FramePartitionComparison.h"

#include <gtest/gtest.h>
#include <memory>

using namespace coalesce;

namespace {

class RunComparisonTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dev_ = tests::openDevTrajectory().release();
        for (const char* spec : {"geometric:cutoff=1.5,name=tw", "distance:cutoff=1.5,name=d",
                                 "distance:cutoff=1.3,name=d13"})
            runs_.push_back(tests::computeRun(dev_->trajectory, dev_->trajectory.types, spec));
    }
    static void TearDownTestSuite() {
        runs_.clear();
        delete dev_;
    }
    static inline tests::DevTrajectory* dev_ = nullptr;
    static inline std::vector<std::shared_ptr<const model::ClusterRun>> runs_;
};

} // namespace

TEST_F(RunComparisonTest, EveryFrameHoldsEachNeighbouringPairsComparison) {
    model::ProgressToken progress;
    const model::RunComparison c =
        algorithms::compareRuns({runs_[0].get(), runs_[1].get(), runs_[2].get()}, progress);
    EXPECT_EQ(c.runNames, (std::vector<std::string>{"tw", "d", "d13"}));
    EXPECT_EQ(c.pairCount(), 2u);
    ASSERT_EQ(c.frames.size(), runs_[0]->frameCount());
    bool differ = false;
    for (const model::FrameComparison& row : c.frames) {
        EXPECT_EQ(row.timestep, runs_[0]->timesteps()[row.frame]);
        const auto ab = tests::compareFrame(*runs_[0], *runs_[1], row.frame);
        const auto bc = tests::compareFrame(*runs_[1], *runs_[2], row.frame);
        EXPECT_EQ(row.clusters, (std::vector{ab.clustersA, ab.clustersB, bc.clustersB}));
        EXPECT_EQ(row.largest, (std::vector{ab.largestA, ab.largestB, bc.largestB}));
        EXPECT_EQ(row.adjustedRandIndex, (std::vector{ab.adjustedRandIndex, bc.adjustedRandIndex}));
        ASSERT_EQ(row.matches.size(), 2u);
        EXPECT_EQ(row.matches[0], ab.matches);
        EXPECT_EQ(row.matches[1], bc.matches);
        differ = differ || ab.adjustedRandIndex < 0.999;
    }
    EXPECT_TRUE(differ);
    EXPECT_EQ(c.ofFrame(40), &c.frames[40]);
    EXPECT_EQ(c.ofFrame(c.frames.size()), nullptr);
}

TEST_F(RunComparisonTest, ARunComparedWithItselfAgreesEverywhere) {
    model::ProgressToken progress;
    const model::RunComparison c =
        algorithms::compareRuns({runs_[1].get(), runs_[1].get()}, progress);
    for (const model::FrameComparison& row : c.frames) {
        EXPECT_EQ(row.adjustedRandIndex.front(), 1.0);
        for (const model::ClusterMatch& m : row.matches.front()) {
            EXPECT_EQ(m.clusterA, m.clusterB);
            EXPECT_EQ(m.jaccard, 1.0);
        }
    }
}

TEST_F(RunComparisonTest, OneRunGivesNoRows) {
    model::ProgressToken progress;
    const model::RunComparison c = algorithms::compareRuns({runs_[0].get()}, progress);
    EXPECT_EQ(c.runNames.size(), 1u);
    EXPECT_TRUE(c.frames.empty());
    EXPECT_EQ(c.pairCount(), 0u);
}

TEST_F(RunComparisonTest, ACancelledComparisonStops) {
    model::ProgressToken progress;
    progress.cancel();
    EXPECT_THROW(algorithms::compareRuns({runs_[0].get(), runs_[1].get()}, progress),
                 model::Cancelled);
}
