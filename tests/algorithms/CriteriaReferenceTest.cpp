// The three criteria against independent references on the dev-small LAMMPS run, every frame.
#include "ReferencePartitions.h"
#include "algorithms/CriterionRegistry.h"
#include "algorithms/FrameLabelling.h"
#include "model/io/TrajectoryOpener.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <map>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

const std::string kData = std::string(COALESCE_TEST_DATA_DIR) + "/dev-small/";

class CriteriaReferenceTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(cache_.isValid());
        model::io::OpenOptions options;
        options.cacheDirectory = cache_.path().toStdString();
        model::ProgressToken progress;
        trajectory_ = model::io::openTrajectory(kData + "traj.dump.gz", progress, options);
        ASSERT_EQ(trajectory_.frameCount(), 101u);
    }

    // Number of frames whose partition equals the reference; reports each difference.
    std::size_t identicalFrames(std::string_view kind, std::string_view parameters,
                                const std::vector<test::FrameLabels>& reference) {
        const ClusterCriterion& criterion = CriterionRegistry::instance().get(kind);
        const model::ParameterValues values = criterion.parse(parameters);
        model::ProgressToken progress;
        EXPECT_EQ(reference.size(), trajectory_.frameCount());
        std::size_t identical = 0;
        for (std::size_t f = 0; f < trajectory_.frameCount() && f < reference.size(); ++f) {
            const auto frame = trajectory_.frames->readFrame(f);
            const model::ClusterLabels labels =
                criterion.label(*frame, trajectory_.types, values, progress, trajectory_.path);
            const std::vector<std::int64_t> ours(labels.labels().begin(), labels.labels().end());
            const std::string difference = test::comparePartitions(frame->ids, ours, reference[f]);
            EXPECT_EQ(difference, "") << kind << " frame " << f;
            identical += difference.empty();
        }
        return identical;
    }

    QTemporaryDir cache_;
    model::Trajectory trajectory_;
};

} // namespace

TEST_F(CriteriaReferenceTest, DistanceCriterionMatchesLammpsClusterAtomInEveryFrame) {
    const auto reference = test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_dist");
    EXPECT_EQ(identicalFrames("distance", "cutoff=1.5", reference), 101u);
}

TEST_F(CriteriaReferenceTest, GeometricCriterionMatchesLammpsCoordinationGroupInEveryFrame) {
    const auto reference = test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_tw");
    EXPECT_EQ(identicalFrames("geometric", "cutoff=1.5,neighbours=4", reference), 101u);
}

TEST_F(CriteriaReferenceTest, EnergyCriterionMatchesThePythonHillReferenceInEveryFrame) {
    const auto reference = test::readCsvLabels(kData + "ref_hill.csv.gz");
    EXPECT_EQ(identicalFrames("hill", "epsilon=1,sigma=1,rc=2.5,shift=false,mass=1", reference),
              101u);
}

// Runs compared side by side share neighbour searches (distance and geometric at 1.5 here,
// Hill at 2.5 alone); each must still give exactly its own reference labels.
TEST_F(CriteriaReferenceTest, LabellingWithSeveralCriteriaAtOnceMatchesEachReference) {
    const auto& registry = CriterionRegistry::instance();
    const ClusterCriterion& distance = registry.get("distance");
    const ClusterCriterion& geometric = registry.get("geometric");
    const ClusterCriterion& hill = registry.get("hill");
    const model::ParameterValues distanceValues = distance.parse("cutoff=1.5");
    const model::ParameterValues geometricValues = geometric.parse("cutoff=1.5,neighbours=4");
    const model::ParameterValues hillValues =
        hill.parse("epsilon=1,sigma=1,rc=2.5,shift=false,mass=1");
    const std::vector<CriterionUse> uses{
        {&geometric, &geometricValues}, {&hill, &hillValues}, {&distance, &distanceValues}};
    const std::vector<std::vector<test::FrameLabels>> references{
        test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_tw"),
        test::readCsvLabels(kData + "ref_hill.csv.gz"),
        test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_dist")};
    model::ProgressToken progress;
    std::vector<std::size_t> identical(uses.size(), 0);
    for (std::size_t f = 0; f < trajectory_.frameCount(); ++f) {
        const auto frame = trajectory_.frames->readFrame(f);
        const std::vector<model::ClusterLabels> labels =
            labelWithEach(*frame, trajectory_.types, uses, progress, trajectory_.path);
        ASSERT_EQ(labels.size(), uses.size());
        for (std::size_t u = 0; u < uses.size(); ++u) {
            const std::vector<std::int64_t> ours(labels[u].labels().begin(),
                                                 labels[u].labels().end());
            const std::string difference =
                test::comparePartitions(frame->ids, ours, references[u][f]);
            EXPECT_EQ(difference, "") << uses[u].criterion->kind() << " frame " << f;
            identical[u] += difference.empty();
        }
    }
    EXPECT_EQ(identical, std::vector<std::size_t>(uses.size(), 101u));
}

TEST_F(CriteriaReferenceTest, ComparisonReportsAPerturbedLabelling) {
    const auto reference = test::readDumpLabels(kData + "ref_lammps.dump.gz", "c_clu_dist");
    const auto frame = trajectory_.frames->readFrame(100);
    std::vector<std::int64_t> labels;
    for (const auto id : frame->ids)
        labels.push_back(reference[100].at(id));
    EXPECT_EQ(test::comparePartitions(frame->ids, labels, reference[100]), "");
    // Move one member of a real cluster into another cluster.
    std::map<std::int64_t, int> size;
    for (const auto l : labels)
        ++size[l];
    std::size_t moved = labels.size(), target = labels.size();
    for (std::size_t i = 0; i < labels.size(); ++i) {
        if (size[labels[i]] >= 3 && moved == labels.size())
            moved = i;
        else if (size[labels[i]] >= 2 && moved != labels.size() && labels[i] != labels[moved])
            target = i;
    }
    ASSERT_LT(target, labels.size());
    labels[moved] = labels[target];
    EXPECT_NE(test::comparePartitions(frame->ids, labels, reference[100]), "");
}
