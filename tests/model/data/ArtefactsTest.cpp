// The artefacts value: ranked by kind, then score (highest first), then frame; the flicker rate
// per 1,000 cluster-frames; box-spanning frames counted once however many clusters span them.
#include "model/data/Artefacts.h"

#include <gtest/gtest.h>

using namespace coalesce::model;

TEST(ArtefactsTest, RanksByKindThenByScoreHighestFirstThenByFrame) {
    const Artefacts artefacts({{ArtefactKind::BoxSpanning, 4, {7}, 300.0},
                               {ArtefactKind::Flicker, 9, {1, 2}, 2.0},
                               {ArtefactKind::Recondensation, 3, {5, 6}, 0.95},
                               {ArtefactKind::Flicker, 5, {3, 4}, 12.0},
                               {ArtefactKind::Flicker, 2, {8, 9}, 2.0}},
                              1000);

    std::vector<std::size_t> frames;
    for (const Artefact& a : artefacts.ranked())
        frames.push_back(a.frame);
    EXPECT_EQ(frames, (std::vector<std::size_t>{5, 2, 9, 3, 4}));
}

TEST(ArtefactsTest, CountsPerKindAndTheFlickerRatePerThousandClusterFrames) {
    const Artefacts artefacts({{ArtefactKind::Flicker, 1, {0}, 2.0},
                               {ArtefactKind::Flicker, 2, {0}, 2.0},
                               {ArtefactKind::Flicker, 3, {0}, 2.0},
                               {ArtefactKind::BoxSpanning, 4, {1}, 50.0},
                               {ArtefactKind::BoxSpanning, 4, {2}, 40.0},
                               {ArtefactKind::BoxSpanning, 6, {1}, 50.0}},
                              1500);

    EXPECT_EQ(artefacts.count(ArtefactKind::Flicker), 3u);
    EXPECT_EQ(artefacts.count(ArtefactKind::Recondensation), 0u);
    EXPECT_EQ(artefacts.count(ArtefactKind::BoxSpanning), 3u);
    EXPECT_EQ(artefacts.spanningFrames(), 2u);
    EXPECT_DOUBLE_EQ(artefacts.flickerRatePerThousand(), 2.0);
}

TEST(ArtefactsTest, ARunWithoutClustersHasARateOfZero) {
    EXPECT_EQ(Artefacts({}, 0).flickerRatePerThousand(), 0.0);
}

TEST(ArtefactsTest, KindNamesAreTheCsvColumnsWords) {
    EXPECT_EQ(artefactKindName(ArtefactKind::Flicker), "flicker");
    EXPECT_EQ(artefactKindName(ArtefactKind::Recondensation), "recondensation");
    EXPECT_EQ(artefactKindName(ArtefactKind::BoxSpanning), "box_spanning");
}
