#include "views/Colouring.h"

#include "tests/support/HandBuiltClusterRun.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>

using coalesce::model::ParticleFrame;
using coalesce::views::Colouring;
using coalesce::views::ColourMap;
using coalesce::views::ValueRange;
using coalesce::views::VapourStyle;

namespace {

ParticleFrame frameWithVelocities() {
    ParticleFrame frame;
    frame.ids = {1, 2, 3};
    frame.positions = {glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(2.0)};
    frame.typeIndices = {0, 0, 0};
    frame.typeNames = {"1"};
    frame.velocities = {{3.0, 4.0, 0.0}, {0.0, 0.0, -2.0}, {1.0, 0.0, 0.0}};
    frame.columns.push_back({"c_pe", {-1.5f, std::numeric_limits<float>::quiet_NaN(), 2.5f}});
    return frame;
}

// sRGB in [0, 1] to OKLab (Ottosson), where Euclidean distance follows perceived difference.
glm::dvec3 oklab(const glm::vec3& srgb) {
    const auto linear = [](double c) {
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    const double r = linear(srgb.r), g = linear(srgb.g), b = linear(srgb.b);
    const double l = std::cbrt(0.4122214708 * r + 0.5363325363 * g + 0.0514459929 * b);
    const double m = std::cbrt(0.2119034982 * r + 0.6806995451 * g + 0.1073969566 * b);
    const double s = std::cbrt(0.0883024619 * r + 0.2817188376 * g + 0.6299787005 * b);
    return {0.2104542553 * l + 0.7936177850 * m - 0.0040720468 * s,
            1.9779984951 * l - 2.4285922050 * m + 0.4505937099 * s,
            0.0259040371 * l + 0.7827717662 * m - 0.8086757660 * s};
}

double difference(const glm::vec3& x, const glm::vec3& y) {
    return glm::length(oklab(x) - oklab(y));
}

double chroma(const glm::vec3& c) {
    const glm::dvec3 lab = oklab(c);
    return std::hypot(lab.y, lab.z);
}

// The hand-built run's particles, in an order other than ascending ID (as a dump may list
// them), at the run's frame with timestep `timestep`.
ParticleFrame shuffledFrameAt(std::int64_t timestep) {
    ParticleFrame frame;
    frame.timestep = timestep;
    frame.ids = {9, 4, 1, 10, 2, 8, 3, 7, 5, 6};
    frame.positions.assign(frame.ids.size(), glm::dvec3(0.0));
    frame.typeIndices.assign(frame.ids.size(), 0);
    frame.typeNames = {"1"};
    return frame;
}

const glm::vec3 kDarkBackground{0.11f, 0.12f, 0.14f}; // the particle view's default

} // namespace

TEST(ColouringTest, VelocityMagnitudeAndComponentsComeFromTheVelocities) {
    const ParticleFrame frame = frameWithVelocities();
    EXPECT_EQ(Colouring::byQuantity(Colouring::Source::VelocityMagnitude).values(frame),
              (std::vector<float>{5.0f, 2.0f, 1.0f}));
    EXPECT_EQ(Colouring::byQuantity(Colouring::Source::VelocityZ).values(frame),
              (std::vector<float>{0.0f, -2.0f, 0.0f}));
    EXPECT_EQ(Colouring::byQuantity(Colouring::Source::VelocityX).label(), "vx");
}

TEST(ColouringTest, AMissingQuantityGivesNoValues) {
    ParticleFrame frame = frameWithVelocities();
    EXPECT_TRUE(Colouring::byColumn("c_ke").values(frame).empty());
    frame.velocities.clear();
    EXPECT_TRUE(Colouring::byQuantity(Colouring::Source::VelocityMagnitude).values(frame).empty());
    EXPECT_TRUE(Colouring::byType().values(frame).empty());
}

TEST(ColouringTest, AutomaticRangeSkipsNonFiniteValues) {
    const Colouring colouring = Colouring::byColumn("c_pe");
    const auto values = colouring.values(frameWithVelocities());
    ASSERT_EQ(values.size(), 3u);
    EXPECT_EQ(colouring.effectiveRange(values), (ValueRange{-1.5f, 2.5f}));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(colouring.effectiveRange({nan, nan}).has_value());
    EXPECT_FALSE(colouring.effectiveRange({}).has_value());
}

TEST(ColouringTest, AFixedRangeWinsOverTheData) {
    Colouring colouring = Colouring::byColumn("c_pe", ColourMap::Kind::Coolwarm);
    colouring.range = ValueRange{-1.0f, 1.0f};
    EXPECT_EQ(colouring.effectiveRange({-5.0f, 7.0f}), (ValueRange{-1.0f, 1.0f}));
}

TEST(ColouringTest, AvailableListsVelocitiesOnlyWhenPresent) {
    ParticleFrame frame = frameWithVelocities();
    const auto with = Colouring::available(frame);
    EXPECT_EQ(with.size(), 6u); // type, |v|, vx, vy, vz, c_pe
    EXPECT_EQ(with.front(), Colouring::byType());
    EXPECT_TRUE(std::find(with.begin(), with.end(), Colouring::byColumn("c_pe")) != with.end());
    frame.velocities.clear();
    EXPECT_EQ(Colouring::available(frame).size(), 2u);
}

TEST(ColouringTest, ARunAddsClusterAndTrackEntriesNamedAfterIt) {
    const auto run = coalesce::tests::handBuiltClusterRun();
    const ParticleFrame frame = shuffledFrameAt(0);
    EXPECT_EQ(Colouring::available(frame).size(), 1u);
    const auto entries = Colouring::available(frame, run.get());
    ASSERT_EQ(entries.size(), 3u);
    EXPECT_EQ(entries[1].label(), "cluster (distance d=1.5)");
    EXPECT_EQ(entries[2].label(), "track (distance d=1.5)");
    EXPECT_TRUE(entries[2].usesClusters());
    EXPECT_FALSE(entries[2].usesColourMap());
    EXPECT_TRUE(entries[2].values(frame).empty());
}

TEST(ColouringTest, ClusterCategoriesAreTheClusterNumbersInTheFramesOwnOrder) {
    const auto run = coalesce::tests::handBuiltClusterRun();
    const auto byCluster = Colouring::byClusters(Colouring::Source::Cluster, "");
    // IDs 9, 4, 1, 10, 2, 8, 3, 7, 5, 6
    EXPECT_EQ(byCluster.categories(shuffledFrameAt(0), *run),
              (std::vector<std::uint32_t>{0, 2, 1, 0, 1, 2, 1, 2, 2, 2}));
    EXPECT_EQ(byCluster.categories(shuffledFrameAt(100), *run),
              (std::vector<std::uint32_t>{3, 1, 1, 3, 2, 1, 2, 1, 1, 1}));
}

TEST(ColouringTest, TrackCategoriesFollowTheTrackWhenClusterNumbersChange) {
    const auto run = coalesce::tests::handBuiltClusterRun();
    const auto byTrack = Colouring::byClusters(Colouring::Source::Track, "");
    // Particles 4..8 are cluster 2, then cluster 1, but track 1 (category 2) throughout;
    // particles 2 and 3 stay in track 0 (category 1) while their cluster number becomes 2.
    EXPECT_EQ(byTrack.categories(shuffledFrameAt(0), *run),
              (std::vector<std::uint32_t>{0, 2, 1, 0, 1, 2, 1, 2, 2, 2}));
    EXPECT_EQ(byTrack.categories(shuffledFrameAt(100), *run),
              (std::vector<std::uint32_t>{3, 2, 2, 3, 1, 2, 1, 2, 2, 2}));
}

TEST(ColouringTest, AFrameOutsideTheRunHasNoCategories) {
    const auto run = coalesce::tests::handBuiltClusterRun();
    EXPECT_FALSE(Colouring::byClusters(Colouring::Source::Track, "")
                     .categories(shuffledFrameAt(50), *run)
                     .has_value());
    EXPECT_FALSE(Colouring::byType().categories(shuffledFrameAt(0), *run).has_value());
}

TEST(ColouringTest, NeighbouringCategoriesGetClearlyDifferentColours) {
    double nearest = 1e9, nearestSecond = 1e9;
    for (std::uint32_t id = 1; id < 2000; ++id) {
        nearest = std::min(
            nearest, difference(Colouring::categoryColour(id), Colouring::categoryColour(id + 1)));
        nearestSecond = std::min(nearestSecond, difference(Colouring::categoryColour(id),
                                                           Colouring::categoryColour(id + 2)));
    }
    // OKLab: about 0.02 is just noticeable.
    EXPECT_GT(nearest, 0.15);
    EXPECT_GT(nearestSecond, 0.1);
}

TEST(ColouringTest, CategoryColoursStayOffGreyAndTheBackground) {
    const glm::vec3 grey = ColourMap::noDataColour();
    for (std::uint32_t id = 0; id < 2000; ++id) {
        const glm::vec3 c = Colouring::categoryColour(id);
        for (int k = 0; k < 3; ++k) {
            ASSERT_GE(c[k], 0.0f);
            ASSERT_LE(c[k], 1.0f);
        }
        ASSERT_GT(chroma(c), 0.06) << "id " << id;
        ASSERT_GT(difference(c, grey), 0.08) << "id " << id;
        ASSERT_GT(difference(c, kDarkBackground), 0.35) << "id " << id;
    }
}

TEST(ColouringTest, DimmedColoursLieCloseToTheBackgroundAndLoseSaturation) {
    for (const glm::vec3 c : {glm::vec3(0.90f, 0.62f, 0.00f), glm::vec3(0.34f, 0.71f, 0.91f),
                              Colouring::categoryColour(5)}) {
        const glm::vec3 dim = Colouring::dimmed(c, kDarkBackground);
        EXPECT_LT(difference(dim, kDarkBackground), 0.3 * difference(c, kDarkBackground));
        EXPECT_LE(chroma(dim), 0.5 * chroma(c) + 1e-6);
    }
    const glm::vec3 light(0.95f);
    EXPECT_LT(difference(Colouring::dimmed(glm::vec3(0.1f, 0.2f, 0.9f), light), light), 0.2);
}

// Vapour used to keep its type colour, which some cluster colours resemble (an orange type
// beside an orange cluster): now it is a grey that no category colour comes near.
TEST(ColouringTest, VapourShownOrDimmedIsFarFromEveryCategoryColour) {
    const glm::vec3 vapour = Colouring::vapourColour();
    const glm::vec3 dimmed = Colouring::dimmed(vapour, kDarkBackground);
    EXPECT_LT(chroma(vapour), 1e-3);
    // Dimmed, still told from the background (about 0.02 is just noticeable).
    EXPECT_GT(difference(dimmed, kDarkBackground), 0.05);
    for (std::uint32_t id = 1; id < 2000; ++id) {
        const glm::vec3 c = Colouring::categoryColour(id);
        ASSERT_GT(difference(c, vapour), 0.15) << "id " << id;
        ASSERT_GT(difference(c, dimmed), 0.25) << "id " << id;
    }
}
