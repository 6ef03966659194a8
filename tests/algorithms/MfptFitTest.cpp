// The mean-first-passage-time fit on synthetic largest-cluster series built from a known
// τ(n) = (τ_J / 2) [1 + erf(c (n − n*))]: recovery of J and n*, the window rule, noise, and the
// cases without a rate.
#include "algorithms/MfptFit.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

constexpr double kTauJ = 5000.0; // timesteps
constexpr double kC = 0.2;       // 1 / molecules
constexpr double kCriticalSize = 30.0;
constexpr double kVolume = 1000.0;

// A frame at timestep `time` (dt = 1) whose largest cluster has `largest` molecules.
model::FrameObservables frameAt(double time, std::uint32_t largest) {
    model::FrameObservables frame;
    frame.timestep = std::int64_t(time);
    frame.time = time;
    frame.largestCluster = largest;
    return frame;
}

// The model's τ(n), plus `growth` timesteps per molecule beyond `growthFrom`: the nucleus'
// growth after the barrier, which the window must leave out.
double modelTau(double n, double growth = 0.0, double growthFrom = 0.0) {
    return kTauJ / 2.0 * (1.0 + std::erf(kC * (n - kCriticalSize))) +
           growth * std::max(0.0, n - growthFrom);
}

// One frame per timestep whose largest cluster is the largest n with τ(n) <= t (the inverse
// of a non-decreasing τ), capped at `largest` molecules, over frames 0 .. τ(largest).
std::vector<model::FrameObservables> seriesOf(std::uint32_t largest, double growth = 0.0,
                                              double growthFrom = 0.0) {
    std::vector<model::FrameObservables> frames;
    std::uint32_t n = 0;
    for (std::int64_t t = 0; n < largest; ++t) {
        while (n < largest && modelTau(n + 1, growth, growthFrom) <= double(t))
            ++n;
        frames.push_back(frameAt(double(t), n));
    }
    return frames;
}

MfptFitSettings settings(double windowFactor = 2.0) {
    return {.windowFactor = windowFactor, .minSizes = 5, .unit = "1 / (length^3 · timestep)"};
}

model::MfptRate fit(const std::vector<model::FrameObservables>& frames,
                    const MfptFitSettings& chosen = settings()) {
    const std::vector<double> volumes(frames.size(), kVolume);
    return fitMfpt(frames, volumes, chosen);
}

void expectNoRate(const model::MfptRate& rate) {
    EXPECT_FALSE(rate.found);
    EXPECT_EQ(rate.firstSize, 0u);
    EXPECT_EQ(rate.lastSize, 0u);
    for (const double value :
         {rate.tauJ, rate.c, rate.criticalSize, rate.volume, rate.rate, rate.rSquared})
        EXPECT_EQ(value, 0.0);
    EXPECT_FALSE(rate.windowRule.empty());
}

} // namespace

TEST(MfptFitTest, FirstPassageTimeIsTheFirstFrameWhoseLargestClusterReachesTheSize) {
    const std::vector<model::FrameObservables> frames{
        frameAt(10.0, 0), frameAt(20.0, 3), frameAt(30.0, 2), frameAt(40.0, 5), frameAt(50.0, 4)};
    EXPECT_EQ(firstPassageTimes(frames),
              (std::vector<model::FirstPassageTime>{
                  {1, 10.0}, {2, 10.0}, {3, 10.0}, {4, 30.0}, {5, 30.0}}));
    EXPECT_TRUE(firstPassageTimes(std::vector<model::FrameObservables>(3)).empty());
}

TEST(MfptFitTest, ExactErfSeriesGivesTheRateAndCriticalSizeItWasBuiltFrom) {
    const model::MfptRate rate = fit(seriesOf(75));
    ASSERT_TRUE(rate.found);
    // τ(n) is quantised to whole timesteps: at most 1 in 5000.
    EXPECT_NEAR(rate.tauJ, kTauJ, 2.0);
    EXPECT_NEAR(rate.criticalSize, kCriticalSize, 0.01);
    EXPECT_NEAR(rate.c, kC, 0.001);
    EXPECT_DOUBLE_EQ(rate.volume, kVolume);
    EXPECT_NEAR(rate.rate, 1.0 / (kTauJ * kVolume), 1e-3 / (kTauJ * kVolume));
    EXPECT_GT(rate.rSquared, 0.9999);
    EXPECT_EQ(rate.unit, "1 / (length^3 · timestep)");
    ASSERT_EQ(rate.passageTimes.size(), 75u);
    EXPECT_EQ(rate.passageTimes[29].size, 30u);
    EXPECT_EQ(rate.passageTimes[29].time, std::ceil(modelTau(30.0)));
}

TEST(MfptFitTest, WindowRunsFromTheFirstFramesLargestClusterToTwiceTheCriticalSize) {
    std::vector<model::FrameObservables> frames = seriesOf(75);
    // The first frame already holds a cluster of 4: sizes 1..3 only repeat its τ = 0.
    frames.front().largestCluster = 4;
    const model::MfptRate rate = fit(frames);
    ASSERT_TRUE(rate.found);
    EXPECT_EQ(rate.firstSize, 4u);
    EXPECT_EQ(rate.lastSize, std::uint32_t(std::ceil(2.0 * rate.criticalSize)));
    const model::MfptRate wider = fit(frames, settings(2.4));
    ASSERT_TRUE(wider.found);
    EXPECT_EQ(wider.lastSize, std::uint32_t(std::ceil(2.4 * wider.criticalSize)));
    // Never beyond the largest size reached.
    const model::MfptRate whole = fit(frames, settings(10.0));
    ASSERT_TRUE(whole.found);
    EXPECT_EQ(whole.lastSize, 75u);
    EXPECT_NE(rate.windowRule.find("ceil(2 n*)"), std::string::npos) << rate.windowRule;
}

TEST(MfptFitTest, WindowLeavesOutTheGrowthRegimeBeyondThePlateau) {
    // After the plateau (from n* + 3/c = 45 on) the nucleus grows at 20 timesteps a molecule, up
    // to 300 molecules: τ(300) is twice τ_J.
    const std::vector<model::FrameObservables> frames = seriesOf(300, 20.0, 45.0);
    const model::MfptRate rate = fit(frames);
    ASSERT_TRUE(rate.found);
    EXPECT_LE(rate.lastSize, 65u);
    EXPECT_NEAR(rate.criticalSize, kCriticalSize, 1.0);
    EXPECT_NEAR(rate.tauJ, kTauJ, 0.05 * kTauJ);
    // The whole range would fit the growth as part of the erf.
    const model::MfptRate whole = fit(frames, settings(100.0));
    ASSERT_TRUE(whole.found);
    EXPECT_EQ(whole.lastSize, 300u);
    EXPECT_GT(std::abs(whole.tauJ - kTauJ), 0.3 * kTauJ);
}

TEST(MfptFitTest, VolumeIsTheMeanOverTheFramesUpToTheWindowsLastPassage) {
    const std::vector<model::FrameObservables> frames = seriesOf(75);
    std::vector<double> volumes;
    for (std::size_t f = 0; f < frames.size(); ++f)
        volumes.push_back(1000.0 + double(f));
    const model::MfptRate rate = fitMfpt(frames, volumes, settings());
    ASSERT_TRUE(rate.found);
    const auto reached = std::size_t(rate.passageTimes[rate.lastSize - 1].time);
    // Frame f has volume 1000 + f: the mean over frames 0..reached.
    EXPECT_DOUBLE_EQ(rate.volume, 1000.0 + double(reached) / 2.0);
    EXPECT_DOUBLE_EQ(rate.rate, 1.0 / (rate.tauJ * rate.volume));
}

TEST(MfptFitTest, NoisyLargestClusterStillFits) {
    // Every 25th timestep, the largest cluster dipping below the model's by 0 .. 6 molecules at
    // random: its first passages come late by those dips, so τ(n) is noisy (still
    // non-decreasing, as first passages are). Dips, not spikes: a first passage follows the
    // series' upper envelope, so a spike of k molecules would shift n* by k, not average out.
    const std::vector<model::FrameObservables> exact = seriesOf(75);
    std::vector<model::FrameObservables> frames;
    std::mt19937 random(7);
    std::uniform_int_distribution<int> fluctuation(-6, 0);
    for (std::size_t f = 0; f < exact.size(); f += 25) {
        const int noisy = int(exact[f].largestCluster) + fluctuation(random);
        frames.push_back(frameAt(exact[f].time, std::uint32_t(std::clamp(noisy, 0, 75))));
    }
    frames.push_back(frameAt(exact.back().time, 75));
    const model::MfptRate rate = fit(frames);
    ASSERT_TRUE(rate.found);
    EXPECT_NEAR(rate.criticalSize, kCriticalSize, 2.0);
    EXPECT_NEAR(rate.tauJ, kTauJ, 0.1 * kTauJ);
    EXPECT_GT(rate.rSquared, 0.95);
    EXPECT_LT(rate.rSquared, 0.9999); // the noise is there
}

TEST(MfptFitTest, ALargestClusterThatNeverGrowsGivesNoRate) {
    std::vector<model::FrameObservables> frames;
    for (std::int64_t t = 0; t < 50; ++t)
        frames.push_back(frameAt(double(t), 6));
    const model::MfptRate rate = fit(frames);
    expectNoRate(rate);
    EXPECT_EQ(rate.passageTimes.size(), 6u); // still reported, all at τ = 0
    expectNoRate(fit(std::vector<model::FrameObservables>(10)));
}

TEST(MfptFitTest, TooFewSizesGiveNoRate) {
    // Sizes 1..4 only: fewer than the 5 the settings ask for.
    std::vector<model::FrameObservables> frames;
    for (std::uint32_t n = 0; n <= 4; ++n)
        frames.push_back(frameAt(100.0 * n, n));
    expectNoRate(fit(frames));
}

TEST(MfptFitTest, AWindowThatNeverSettlesKeepsTheLastFitWithTheWindowItWasFittedOver) {
    // τ(n) = 10 n, no plateau: each fit's n* asks for a window a few sizes longer than the
    // last, so the windows do not repeat within kMaxWindowIterations fits.
    std::vector<model::FrameObservables> frames;
    for (std::int64_t t = 0; t <= 10000; ++t)
        frames.push_back(frameAt(double(t), std::uint32_t(t / 10)));
    const MfptFitSettings growing{.windowFactor = 2.05, .minSizes = 4, .unit = ""};
    const model::MfptRate rate = fit(frames, growing);
    ASSERT_TRUE(rate.found);
    // The next window the kept n* asks for was not fitted: the reported one is shorter.
    EXPECT_LT(rate.lastSize, std::uint32_t(std::ceil(2.05 * rate.criticalSize)));
}
