// Whether runs form a parameter sweep: one kind, the same keys, exactly one differing with a
// number for every run; and reading one value of canonical parameter text.

#include "views/plots/RunSweep.h"

#include <gtest/gtest.h>

using coalesce::model::ClusterRunInfo;
using coalesce::views::findRunSweep;
using coalesce::views::parameterValue;

namespace {

ClusterRunInfo infoOf(const std::string& kind, const std::string& parameters) {
    ClusterRunInfo info;
    info.kind = kind;
    info.parameters = parameters;
    return info;
}

} // namespace

TEST(RunSweep, RunsDifferingInOneNumberAreASweepOverIt) {
    const ClusterRunInfo a = infoOf("geometric", "cutoff=1.5,min_size=2,neighbours=4");
    const ClusterRunInfo b = infoOf("geometric", "cutoff=1.5,min_size=2,neighbours=6");
    const ClusterRunInfo c = infoOf("geometric", "cutoff=1.5,min_size=2,neighbours=5");
    const auto sweep = findRunSweep({&a, &b, &c});
    ASSERT_TRUE(sweep.has_value());
    EXPECT_EQ(sweep->key, "neighbours");
    EXPECT_EQ(sweep->values, (std::vector<double>{4.0, 6.0, 5.0}));
}

TEST(RunSweep, OneRunOrIdenticalRunsAreNoSweep) {
    const ClusterRunInfo a = infoOf("distance", "cutoff=1.5,min_size=2");
    EXPECT_FALSE(findRunSweep({&a}));
    EXPECT_FALSE(findRunSweep({&a, &a}));
}

TEST(RunSweep, RunsDifferingInTwoKeysOrKindsAreNoSweep) {
    const ClusterRunInfo a = infoOf("geometric", "cutoff=1.5,min_size=2,neighbours=4");
    const ClusterRunInfo b = infoOf("geometric", "cutoff=1.7,min_size=2,neighbours=6");
    const ClusterRunInfo c = infoOf("distance", "cutoff=1.7,min_size=2");
    const ClusterRunInfo d = infoOf("geometric", "cutoff=1.7,min_size=2");
    EXPECT_FALSE(findRunSweep({&a, &b}));
    EXPECT_FALSE(findRunSweep({&a, &c}));
    EXPECT_FALSE(findRunSweep({&a, &d})); // a key missing
}

TEST(RunSweep, ARunGroupingMoleculesIsNoPartOfAnAtomSweep) {
    ClusterRunInfo a = infoOf("distance", "cutoff=1.5,min_size=2");
    ClusterRunInfo b = infoOf("distance", "cutoff=1.7,min_size=2");
    b.molecules = true;
    EXPECT_FALSE(findRunSweep({&a, &b}));
}

TEST(RunSweep, APerTypeListIsNoNumberToSweep) {
    const ClusterRunInfo a = infoOf("hill", "epsilon=1/0.7,rc=2.5");
    const ClusterRunInfo b = infoOf("hill", "epsilon=1/0.8,rc=2.5");
    EXPECT_FALSE(findRunSweep({&a, &b}));
}

TEST(RunSweep, ParameterValueReadsOneKey) {
    EXPECT_EQ(parameterValue("dt=0.005,n_threshold=10", "dt"), "0.005");
    EXPECT_EQ(parameterValue("dt=0.005,n_threshold=10", "n_threshold"), "10");
    EXPECT_FALSE(parameterValue("dt=0.005", "fit_r2"));
    EXPECT_FALSE(parameterValue("", "dt"));
}
