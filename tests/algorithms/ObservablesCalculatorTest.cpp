// Observables on synthetic runs with known answers and on the dev-small LAMMPS run against the
// independently computed stats.txt.
#include "algorithms/ObservablesCalculator.h"

#include "algorithms/ClusterTracker.h"
#include "algorithms/DistanceCriterion.h"
#include "algorithms/MfptFit.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "tests/support/RunValues.h"

#include <QTemporaryDir>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

const std::string kData = std::string(COALESCE_TEST_DATA_DIR) + "/dev-small/";

model::ParameterValues parameters(std::string_view text) {
    return model::parseParameters(ObservablesCalculator::parameters(), text, "observables");
}

// A frame whose clusters have the given sizes (plus one vapour particle).
model::ClusterLabels labelsWithSizes(const std::vector<std::uint32_t>& sizes) {
    std::vector<std::uint32_t> component;
    for (const std::uint32_t size : sizes) {
        const auto representative = static_cast<std::uint32_t>(component.size());
        component.insert(component.end(), size, representative);
    }
    component.push_back(model::ClusterLabels::kIneligible);
    return model::ClusterLabels(component, 2);
}

// Tracks that carry no per-frame assignment: enough for observables, which only read sizes.
model::ClusterTracks tracksOver(std::size_t frames, const std::vector<tests::TrackValue>& tracks) {
    return tests::tracksOf(std::vector<std::vector<std::uint32_t>>(frames), tracks, {});
}

// N(>= 3): 0 for frames 0..4, then 2 per frame up to 20 at frame 14, then 20 until frame 19.
// Timesteps 100 per frame, so with dt = 0.5 the ramp rises 2 clusters per 50 time units.
model::Observables rampRun(std::string_view parameterText) {
    ObservablesCalculator calculator(parameters(parameterText), "ramp");
    for (std::size_t f = 0; f < 20; ++f) {
        const std::size_t n = f < 4 ? 0 : std::min<std::size_t>(2 * (f - 4), 20);
        std::vector<std::uint32_t> sizes(n, 5);
        sizes.push_back(2); // a cluster below the threshold never counts
        calculator.addFrame(std::int64_t(100 * f), 1000.0, labelsWithSizes(sizes));
    }
    return calculator.finish(tracksOver(20, {}));
}

struct StatsLine {
    std::uint32_t clusters = 0;
    std::uint32_t largest = 0;
};

// The "frame F step S clusters>=10: N largest: L ..." lines of one criterion's section.
std::map<std::size_t, StatsLine> readStats(const std::string& path, const std::string& criterion) {
    std::ifstream in(path);
    EXPECT_TRUE(in) << path;
    std::map<std::size_t, StatsLine> stats;
    bool inSection = false;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("###", 0) == 0) {
            inSection = line.find("criterion " + criterion + " ") != std::string::npos;
            continue;
        }
        if (!inSection || line.rfind("frame ", 0) != 0)
            continue;
        std::istringstream fields(line);
        std::string word, step, clustersKey, largestKey, largest;
        std::size_t frame = 0;
        std::int64_t timestep = 0;
        StatsLine entry;
        fields >> word >> frame >> step >> timestep >> clustersKey >> entry.clusters >>
            largestKey >> largest;
        EXPECT_EQ(clustersKey, "clusters>=10:") << line;
        EXPECT_EQ(largestKey, "largest:") << line;
        entry.largest = largest == "|" ? 0 : std::uint32_t(std::stoul(largest));
        stats[frame] = entry;
    }
    return stats;
}

} // namespace

TEST(ObservablesCalculatorTest, SizeDistributionCountsClustersPerSizeAndIgnoresVapour) {
    ObservablesCalculator calculator(parameters("n_threshold=4"), "synthetic");
    calculator.addFrame(0, 8.0, labelsWithSizes({2, 5, 2, 4, 9}));
    const model::Observables observables = calculator.finish(tracksOver(1, {}));
    ASSERT_EQ(observables.frames().size(), 1u);
    const model::FrameObservables& frame = observables.frames()[0];
    using Bin = std::pair<std::uint32_t, std::uint32_t>;
    EXPECT_EQ(frame.sizeDistribution, (std::vector<Bin>{{2, 2}, {4, 1}, {5, 1}, {9, 1}}));
    EXPECT_EQ(frame.clustersAtThreshold, 3u);
    EXPECT_EQ(frame.largestCluster, 9u);
    EXPECT_EQ(observables.threshold(), 4u);
}

TEST(ObservablesCalculatorTest, LinearRampGivesTheExactSlopeAndTheRampAsWindow) {
    const model::Observables observables =
        rampRun("n_threshold=3,dt=0.5,fit_r2=0.999,fit_min_frames=3");
    const model::NucleationRate& rate = observables.nucleationRate();
    ASSERT_TRUE(rate.found);
    EXPECT_EQ(rate.firstFrame, 4u);
    EXPECT_EQ(rate.lastFrame, 14u);
    EXPECT_NEAR(rate.slope, 2.0 / 50.0, 1e-12);
    EXPECT_NEAR(rate.rSquared, 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(rate.volume, 1000.0);
    EXPECT_NEAR(rate.rate, 2.0 / 50.0 / 1000.0, 1e-15);
    EXPECT_NE(rate.unit.find("0.5"), std::string::npos) << rate.unit;
    EXPECT_EQ(observables.frames()[14].time, 700.0);
}

TEST(ObservablesCalculatorTest, LooserFitThresholdTakesTheLongestWindowThatStillFits) {
    // R² of the ramp plus one plateau frame is 0.9947, plus two 0.9821, plus three 0.9642.
    const model::NucleationRate rate = rampRun("n_threshold=3,fit_r2=0.98").nucleationRate();
    ASSERT_TRUE(rate.found);
    EXPECT_EQ(rate.firstFrame, 4u);
    EXPECT_EQ(rate.lastFrame, 16u);
    EXPECT_NEAR(rate.rSquared, 0.9821428571428571, 1e-12);
    EXPECT_NE(rate.unit.find("timestep"), std::string::npos) << rate.unit;
}

TEST(ObservablesCalculatorTest, NoRiseGivesNoRate) {
    ObservablesCalculator calculator(parameters("n_threshold=3"), "flat");
    for (std::int64_t step = 0; step < 5; ++step)
        calculator.addFrame(step, 1.0, labelsWithSizes({4, 4}));
    EXPECT_FALSE(calculator.finish(tracksOver(5, {})).nucleationRate().found);
}

TEST(ObservablesCalculatorTest, MfptRateIsTheFitOfTheLargestClusterWithTheChosenWindow) {
    // The largest cluster waits at 6 molecules, then crosses 12 to 14 and grows on: a barrier.
    const std::vector<std::uint32_t> largest{3, 4,  6,  6,  6,  6,  6,  6,  7,  6,  8,  6,  9, 10,
                                             9, 11, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32};
    ObservablesCalculator calculator(parameters("dt=0.5,mfpt_window=2.5,mfpt_min_sizes=6"),
                                     "barrier");
    std::vector<double> volumes;
    for (std::size_t f = 0; f < largest.size(); ++f) {
        volumes.push_back(1000.0 + double(f));
        calculator.addFrame(std::int64_t(100 * f), volumes.back(),
                            labelsWithSizes({largest[f], 2}));
    }
    const model::Observables observables = calculator.finish(tracksOver(largest.size(), {}));
    const model::MfptRate& mfpt = observables.mfpt();
    ASSERT_TRUE(mfpt.found);
    EXPECT_EQ(mfpt.firstSize, 3u);
    EXPECT_EQ(mfpt.lastSize, std::uint32_t(std::ceil(2.5 * mfpt.criticalSize)));
    EXPECT_GT(mfpt.criticalSize, 6.0);
    EXPECT_LT(mfpt.criticalSize, 12.0);
    EXPECT_EQ(mfpt.unit, "1 / (length^3 · time), time = timestep × 0.5");
    EXPECT_NE(mfpt.windowRule.find("2.5 n*"), std::string::npos) << mfpt.windowRule;
    EXPECT_NE(mfpt.windowRule.find("at least 6 sizes"), std::string::npos) << mfpt.windowRule;
    // τ(n) in time units from the first frame: size 7 first at frame 8, 50 time units a frame.
    ASSERT_EQ(mfpt.passageTimes.size(), 32u);
    EXPECT_EQ(mfpt.passageTimes[6].time, 400.0);
    // Exactly what the fit makes of the frames and volumes.
    const model::MfptRate direct = fitMfpt(observables.frames(), volumes,
                                           {.windowFactor = 2.5, .minSizes = 6, .unit = mfpt.unit});
    EXPECT_EQ(direct.passageTimes, mfpt.passageTimes);
    EXPECT_EQ(direct.lastSize, mfpt.lastSize);
    EXPECT_EQ(direct.tauJ, mfpt.tauJ);
    EXPECT_EQ(direct.volume, mfpt.volume);
    EXPECT_EQ(direct.rate, mfpt.rate);
}

TEST(ObservablesCalculatorTest, CriticalSizeInterpolatesTheGrowthProbabilityCrossing) {
    // Per size: how many tracks grow, stay, shrink from frame 0 to frame 1.
    struct Row {
        std::uint32_t size, grew, unchanged, shrank;
    };
    const std::vector<Row> table{
        {4, 2, 3, 5},  // P = 0.2
        {6, 4, 0, 6},  // P = 0.4
        {7, 3, 0, 0},  // P = 1, but only 3 samples: reported, not used
        {8, 7, 1, 2},  // P = 0.7
        {10, 9, 0, 1}, // P = 0.9
    };
    std::vector<tests::TrackValue> tracks;
    for (const Row& row : table) {
        for (std::uint32_t i = 0; i < row.grew; ++i)
            tracks.push_back({0, {row.size, row.size + 2}});
        for (std::uint32_t i = 0; i < row.unchanged; ++i)
            tracks.push_back({0, {row.size, row.size}});
        for (std::uint32_t i = 0; i < row.shrank; ++i)
            tracks.push_back({0, {row.size, row.size - 1}});
    }
    tracks.push_back({1, {40}}); // born in the last frame: no continuation, no sample
    ObservablesCalculator calculator(parameters("growth_min_samples=10"), "table");
    calculator.addFrame(0, 1.0, labelsWithSizes({}));
    calculator.addFrame(1, 1.0, labelsWithSizes({}));
    const model::CriticalSize critical = calculator.finish(tracksOver(2, tracks)).criticalSize();
    ASSERT_TRUE(critical.found);
    EXPECT_NEAR(critical.size, 6.0 + (0.5 - 0.4) / (0.7 - 0.4) * 2.0, 1e-12);
    // Only sizes a track has before a continuation are samples, not the sizes it reaches.
    ASSERT_EQ(critical.perSize.size(), table.size());
    std::map<std::uint32_t, model::GrowthCount> bySize;
    for (const model::GrowthCount& count : critical.perSize)
        bySize[count.size] = count;
    for (const Row& row : table) {
        EXPECT_EQ(bySize[row.size].grew, row.grew) << row.size;
        EXPECT_EQ(bySize[row.size].unchanged, row.unchanged) << row.size;
        EXPECT_EQ(bySize[row.size].shrank, row.shrank) << row.size;
    }
}

TEST(ObservablesCalculatorTest, GrowthProbabilityThatNeverCrossesHalfGivesNoCriticalSize) {
    std::vector<tests::TrackValue> tracks(10, {0, {5, 4}});
    ObservablesCalculator calculator(parameters("growth_min_samples=1"), "shrinking");
    calculator.addFrame(0, 1.0, labelsWithSizes({5}));
    calculator.addFrame(1, 1.0, labelsWithSizes({4}));
    const model::CriticalSize critical = calculator.finish(tracksOver(2, tracks)).criticalSize();
    EXPECT_FALSE(critical.found);
    ASSERT_EQ(critical.perSize.size(), 1u);
    EXPECT_EQ(critical.perSize[0].shrank, 10u);
}

TEST(ObservablesCalculatorTest, NonIncreasingTimestepIsRejectedAndTheFrameLeftOut) {
    ObservablesCalculator calculator(parameters(""), "steps.dump");
    calculator.addFrame(100, 1.0, labelsWithSizes({3}));
    try {
        calculator.addFrame(100, 1.0, labelsWithSizes({3}));
        FAIL() << "no error";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.context().file, "steps.dump");
        EXPECT_EQ(error.context().value, "100");
    }
    EXPECT_EQ(calculator.frameCount(), 1u);
    EXPECT_THROW(calculator.addFrame(200, 0.0, labelsWithSizes({3})), model::Error);
    EXPECT_EQ(calculator.frameCount(), 1u);
}

TEST(ObservablesCalculatorTest, TracksOfAnotherFrameCountAreRejected) {
    ObservablesCalculator calculator(parameters(""), "run");
    calculator.addFrame(0, 1.0, labelsWithSizes({3}));
    EXPECT_THROW(calculator.finish(tracksOver(2, {})), model::Error);
}

TEST(ObservablesCalculatorTest, DevRunMatchesTheIndependentStatsEveryTenFrames) {
    QTemporaryDir cache;
    ASSERT_TRUE(cache.isValid());
    model::io::OpenOptions options;
    options.cacheDirectory = cache.path().toStdString();
    model::ProgressToken progress;
    const model::Trajectory trajectory =
        model::io::openTrajectory(kData + "traj.dump.gz", progress, options);
    ASSERT_EQ(trajectory.frameCount(), 101u);

    const DistanceCriterion criterion;
    const model::ParameterValues criterionValues = criterion.parse("cutoff=1.5");
    ClusterTracker tracker;
    ObservablesCalculator calculator(parameters("n_threshold=10"), trajectory.path);
    ObservablesCalculator looseFit(parameters("n_threshold=10,fit_r2=0.9"), trajectory.path);
    for (std::size_t f = 0; f < trajectory.frameCount(); ++f) {
        const auto frame = trajectory.frames->readFrame(f);
        const model::ClusterLabels labels =
            criterion.label(*frame, trajectory.types, criterionValues, progress, trajectory.path);
        tracker.addFrame(frame->ids, labels);
        calculator.addFrame(frame->timestep, frame->box.volume(), labels);
        looseFit.addFrame(frame->timestep, frame->box.volume(), labels);
    }
    const model::ClusterTracks tracks = tracker.finish();
    const model::Observables observables = calculator.finish(tracks);

    const auto stats = readStats(kData + "stats.txt", "c_clu_dist");
    ASSERT_EQ(stats.size(), 11u);
    for (const auto& [frame, expected] : stats) {
        ASSERT_LT(frame, observables.frames().size());
        EXPECT_EQ(observables.frames()[frame].clustersAtThreshold, expected.clusters) << frame;
        EXPECT_EQ(observables.frames()[frame].largestCluster, expected.largest) << frame;
    }
    // N(>= 10) jumps 1, 20, 28 over frames 0..2 (1600 steps apart) and then levels off, so no
    // three frames fit a line with R² >= 0.98; [0, 2] fits with R² 0.948.
    EXPECT_FALSE(observables.nucleationRate().found);
    const model::NucleationRate rate = looseFit.finish(tracks).nucleationRate();
    ASSERT_TRUE(rate.found);
    EXPECT_EQ(rate.firstFrame, 0u);
    EXPECT_EQ(rate.lastFrame, 2u);
    EXPECT_NEAR(rate.slope, 13.5 / 1600.0, 1e-12);
    EXPECT_NEAR(rate.rSquared, 0.9475736568457539, 1e-9);
}
