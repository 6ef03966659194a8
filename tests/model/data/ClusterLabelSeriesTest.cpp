// The compact per-frame label store: exact round trip in ID order, shared ID sets, lookups
// in another order, compactness for mostly-vapour frames, and refusal of inconsistent input.
#include "model/data/ClusterLabelSeries.h"

#include "model/data/Error.h"

#include <gtest/gtest.h>
#include <numeric>
#include <random>

using namespace coalesce::model;

namespace {

ClusterLabels labelsOf(std::vector<std::uint32_t> labels) {
    std::uint32_t count = 0;
    for (const auto l : labels)
        count = std::max(count, l);
    return ClusterLabels::fromLabels(std::move(labels), count);
}

} // namespace

TEST(ClusterLabelSeriesTest, FrameComesBackInIdOrderWithItsLabels) {
    ClusterLabelSeries series;
    const std::vector<std::int64_t> ids{30, 10, 20, 40};
    series.append(ids, labelsOf({1, 0, 2, 1}));
    const ClusterLabelSeries::Frame frame = series.frame(0);
    EXPECT_EQ(*frame.ids, (std::vector<std::int64_t>{10, 20, 30, 40}));
    EXPECT_EQ(frame.labels.labels(), (std::vector<std::uint32_t>{0, 2, 1, 1}));
    EXPECT_EQ(frame.labels.clusterCount(), 2u);
    EXPECT_EQ(frame.labels.sizes(), (std::vector<std::uint32_t>{2, 1}));
}

TEST(ClusterLabelSeriesTest, UnchangedParticleSetsShareOneIdList) {
    ClusterLabelSeries series;
    series.append(std::vector<std::int64_t>{3, 1, 2}, labelsOf({1, 1, 0}));
    series.append(std::vector<std::int64_t>{1, 2, 3}, labelsOf({0, 1, 1}));
    series.append(std::vector<std::int64_t>{1, 2, 4}, labelsOf({0, 1, 1}));
    EXPECT_EQ(series.frame(0).ids.get(), series.frame(1).ids.get());
    EXPECT_NE(series.frame(1).ids.get(), series.frame(2).ids.get());
    EXPECT_EQ(*series.frame(2).ids, (std::vector<std::int64_t>{1, 2, 4}));
}

TEST(ClusterLabelSeriesTest, LabelsForAnotherOrderGiveZeroForUnknownIds) {
    ClusterLabelSeries series;
    series.append(std::vector<std::int64_t>{5, 6, 7}, labelsOf({2, 1, 0}));
    EXPECT_EQ(series.labelsFor(0, std::vector<std::int64_t>{7, 99, 6, 5}),
              (std::vector<std::uint32_t>{0, 0, 1, 2}));
}

TEST(ClusterLabelSeriesTest, RandomFramesRoundTripExactly) {
    std::mt19937 random(11);
    ClusterLabelSeries series;
    std::vector<std::vector<std::uint32_t>> expected;
    for (int f = 0; f < 20; ++f) {
        std::vector<std::int64_t> ids(3000);
        std::iota(ids.begin(), ids.end(), 1000);
        std::shuffle(ids.begin(), ids.end(), random);
        std::vector<std::uint32_t> labels(ids.size());
        for (auto& l : labels)
            l = random() % 3 == 0 ? 1 + random() % 400 : 0;
        // fromLabels needs every cluster 1..K used: renumber densely.
        std::vector<std::uint32_t> dense(401, 0);
        std::uint32_t next = 0;
        for (auto& l : labels)
            if (l != 0)
                l = dense[l] != 0 ? dense[l] : (dense[l] = ++next);
        std::vector<std::uint32_t> byId(ids.size());
        for (std::size_t k = 0; k < ids.size(); ++k)
            byId[std::size_t(ids[k] - 1000)] = labels[k];
        expected.push_back(byId);
        series.append(ids, labelsOf(labels));
    }
    for (std::size_t f = 0; f < expected.size(); ++f)
        EXPECT_EQ(series.frame(f).labels.labels(), expected[f]) << "frame " << f;
}

TEST(ClusterLabelSeriesTest, MostlyVapourFramesTakeFarLessThanOneIntPerParticle) {
    // 10^5 particles × 50 frames, 5 % in clusters: an int per label would be 20 MB.
    ClusterLabelSeries series;
    std::vector<std::int64_t> ids(100000);
    std::iota(ids.begin(), ids.end(), 1);
    for (int f = 0; f < 50; ++f) {
        std::vector<std::uint32_t> labels(ids.size(), 0);
        for (std::size_t k = std::size_t(f); k < labels.size(); k += 20)
            labels[k] = 1 + std::uint32_t(k / 20 % 1000);
        series.append(ids, labelsOf(labels));
    }
    const std::size_t idBytes = ids.size() * sizeof(std::int64_t);
    EXPECT_LT(series.memoryBytes() - idBytes, 50u * ids.size() * 4 / 8);
}

TEST(ClusterLabelSeriesTest, MismatchedOrRepeatedIdsAreRefusedAndLeaveTheSeriesUnchanged) {
    ClusterLabelSeries series;
    EXPECT_THROW(series.append(std::vector<std::int64_t>{1, 2}, labelsOf({1, 1, 0})), Error);
    try {
        series.append(std::vector<std::int64_t>{4, 2, 4}, labelsOf({1, 1, 0}));
        FAIL() << "a repeated ID was accepted";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("particle ID 4 appears twice"), std::string::npos);
    }
    EXPECT_EQ(series.frameCount(), 0u);
}

TEST(ClusterLabelSeriesTest, TheClusteredParticlesComeInIdOrderAndClustersGiveTheirMembers) {
    ClusterLabelSeries series;
    const std::vector<std::int64_t> ids{30, 10, 20, 40, 50, 60};
    series.append(ids, labelsOf({1, 0, 2, 1, 0, 3}));
    std::vector<std::pair<std::int64_t, std::uint32_t>> visited;
    series.forEachClustered(
        0, [&](std::int64_t id, std::uint32_t label) { visited.emplace_back(id, label); });
    EXPECT_EQ(visited, (std::vector<std::pair<std::int64_t, std::uint32_t>>{
                           {20, 2}, {30, 1}, {40, 1}, {60, 3}}));
    EXPECT_EQ(series.membersOf(0, std::vector<std::uint32_t>{3, 1}),
              (std::vector<std::int64_t>{30, 40, 60}));
    // Numbers the frame lacks match nothing.
    EXPECT_EQ(series.membersOf(0, std::vector<std::uint32_t>{0, 2, 9}),
              (std::vector<std::int64_t>{20}));
    EXPECT_TRUE(series.membersOf(0, std::vector<std::uint32_t>{}).empty());
    EXPECT_THROW(series.membersOf(1, std::vector<std::uint32_t>{1}), std::out_of_range);
}
