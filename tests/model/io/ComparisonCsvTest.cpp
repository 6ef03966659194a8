// The comparison's CSV text: `coalesce compare`'s headers for two runs, a column per run and per
// neighbouring pair for three, doubles in their shortest exact form, the matches of a chosen pair.
#include "model/io/ComparisonCsv.h"

#include <gtest/gtest.h>

using namespace coalesce;
using model::io::framesCsv;
using model::io::matchesCsv;

namespace {

model::RunComparison twoFrames(std::size_t runs) {
    model::RunComparison c;
    for (std::size_t k = 0; k < runs; ++k)
        c.runNames.push_back(std::string("r").append(std::to_string(k)));
    for (std::size_t f = 0; f < 2; ++f) {
        model::FrameComparison row{f + 3, std::int64_t(100 * f), {}, {}, {}, {}};
        for (std::size_t k = 0; k < runs; ++k) {
            row.clusters.push_back(10 * f + k);
            row.largest.push_back(100 + k);
        }
        for (std::size_t k = 0; k + 1 < runs; ++k) {
            row.adjustedRandIndex.push_back(k == 0 ? 0.1 : -0.25);
            row.matches.push_back({{1, std::uint32_t(2 + k), 5, 1.0 / 3.0}});
        }
        c.frames.push_back(row);
    }
    return c;
}

} // namespace

TEST(ComparisonCsv, TwoRunsWriteCompareCommandsFramesTable) {
    EXPECT_EQ(framesCsv(twoFrames(2)),
              "frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari\n"
              "3,0,0,1,100,101,0.1\n"
              "4,100,10,11,100,101,0.1\n");
}

TEST(ComparisonCsv, ThreeRunsWriteAnIndexPerNeighbouringPair) {
    EXPECT_EQ(framesCsv(twoFrames(3)),
              "frame,timestep,clusters_a,clusters_b,clusters_c,largest_a,largest_b,largest_c,"
              "ari_a_b,ari_b_c\n"
              "3,0,0,1,2,100,101,102,0.1,-0.25\n"
              "4,100,10,11,12,100,101,102,0.1,-0.25\n");
}

TEST(ComparisonCsv, MatchesOfAChosenPairKeepTheirJaccardExactly) {
    EXPECT_EQ(matchesCsv(twoFrames(3), 1), "frame,cluster_a,cluster_b,shared,jaccard\n"
                                           "3,1,3,5,0.3333333333333333\n"
                                           "4,1,3,5,0.3333333333333333\n");
    EXPECT_EQ(matchesCsv(twoFrames(2), 1), "frame,cluster_a,cluster_b,shared,jaccard\n");
}
