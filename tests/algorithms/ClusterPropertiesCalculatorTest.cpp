// Per-cluster geometry: exact moments of hand-made points, the PCA ellipsoid of a sampled
// solid ellipsoid, unwrapping across periodic faces, and the largest cluster of the dev run.
#include "algorithms/ClusterPropertiesCalculator.h"

#include "algorithms/DistanceCriterion.h"
#include "model/data/Error.h"
#include "model/io/TrajectoryOpener.h"
#include "tests/support/DevTrajectory.h"
#include "tests/support/FrameBuilder.h"

#include <QTemporaryDir>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace coalesce;
using namespace coalesce::algorithms;

namespace {

constexpr auto kIneligible = model::ClusterLabels::kIneligible;

// A frame of particles with IDs 1, 2, ... of one type "A" unless `typeIndices` says otherwise.
model::ParticleFrame makeFrame(const model::Box& box, std::vector<glm::dvec3> positions,
                               std::vector<std::uint32_t> typeIndices = {},
                               std::vector<std::string> typeNames = {"A"}) {
    return tests::frameOfParticles(box, std::move(positions), 1, std::move(typeIndices),
                                   std::move(typeNames));
}

// Every particle in one cluster.
model::ClusterLabels oneCluster(std::size_t count) {
    return model::ClusterLabels(std::vector<std::uint32_t>(count, 0), 1);
}

const model::Box kOpenBox = model::Box::orthogonal({0, 0, 0}, {20, 20, 20}, {false, false, false});
const model::Box kPeriodicBox = model::Box::orthogonal({0, 0, 0}, {10, 10, 10}, {true, true, true});

} // namespace

TEST(ClusterPropertiesCalculatorTest, HandComputedPointsGiveTheExactMassWeightedGyrationTensor) {
    // Masses 1, 3, 2 at (0,0,0), (4,0,0), (3,2,0) relative to (5,5,5): centre (3, 2/3, 0),
    // S_xx = (9 + 3 + 0) / 6 = 2, S_yy = (4/9 + 12/9 + 32/9) / 6 = 8/9, S_xy = (2 - 2 + 0) / 6.
    // The fourth particle is vapour and must not count.
    const glm::dvec3 base{5, 5, 5};
    const model::ParticleFrame frame = makeFrame(
        kOpenBox, {base, base + glm::dvec3{4, 0, 0}, base + glm::dvec3{3, 2, 0}, {1, 1, 1}},
        {0, 1, 2, 0}, {"A", "B", "C"});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}, {"B", 3.0}, {"C", 2.0}});
    const model::ClusterLabels labels({0, 0, 0, kIneligible}, 2);

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, labels, 5.0, "hand");

    ASSERT_EQ(properties.clusterCount(), 1u);
    const model::ClusterRecord& cluster = properties.cluster(1);
    EXPECT_EQ(cluster.cluster, 1u);
    EXPECT_EQ(cluster.size, 3u);
    EXPECT_DOUBLE_EQ(cluster.mass, 6.0);
    EXPECT_NEAR(cluster.centre.x, 8.0, 1e-12);
    EXPECT_NEAR(cluster.centre.y, 5.0 + 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(cluster.centre.z, 5.0, 1e-12);
    const glm::dmat3 expected{{2.0, 0.0, 0.0}, {0.0, 8.0 / 9.0, 0.0}, {0.0, 0.0, 0.0}};
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            EXPECT_NEAR(cluster.gyration()[c][r], expected[c][r], 1e-12) << r << "," << c;
    EXPECT_NEAR(cluster.radiusOfGyration, std::sqrt(26.0 / 9.0), 1e-12);
    // Principal axes are x then y; a planar cluster has a zero third radius.
    EXPECT_NEAR(std::abs(cluster.ellipsoid.axes[0].x), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(cluster.ellipsoid.axes[1].y), 1.0, 1e-12);
    EXPECT_NEAR(cluster.ellipsoid.radii[0], std::sqrt(10.0), 1e-12);
    EXPECT_NEAR(cluster.ellipsoid.radii[1], std::sqrt(40.0 / 9.0), 1e-12);
    EXPECT_NEAR(cluster.ellipsoid.radii[2], 0.0, 1e-6);
}

TEST(ClusterPropertiesCalculatorTest, SampledSolidEllipsoidGivesBackItsSemiAxesAndRotatedAxes) {
    const glm::dvec3 semiAxes{3.0, 2.0, 1.2};
    // A rotation about an oblique axis, so no principal axis lies along a box axis.
    const double angle = 0.7;
    const glm::dvec3 u = glm::normalize(glm::dvec3{1.0, 2.0, 3.0});
    const double c = std::cos(angle), s = std::sin(angle);
    const glm::dmat3 cross{{0, u.z, -u.y}, {-u.z, 0, u.x}, {u.y, -u.x, 0}};
    const glm::dmat3 rotation = c * glm::dmat3(1.0) + s * cross + (1 - c) * glm::outerProduct(u, u);

    const double spacing = 0.1;
    std::vector<glm::dvec3> points;
    for (double x = -semiAxes.x; x <= semiAxes.x; x += spacing)
        for (double y = -semiAxes.y; y <= semiAxes.y; y += spacing)
            for (double z = -semiAxes.z; z <= semiAxes.z; z += spacing) {
                const glm::dvec3 p{x, y, z};
                const glm::dvec3 scaled = p / semiAxes;
                if (glm::dot(scaled, scaled) <= 1.0)
                    points.push_back(kOpenBox.centre() + rotation * p);
            }
    const model::ParticleFrame frame = makeFrame(kOpenBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterProperties properties = ClusterPropertiesCalculator::compute(
        frame, types, oneCluster(points.size()), 1.5 * spacing, "ellipsoid");

    ASSERT_EQ(properties.clusterCount(), 1u);
    const model::ClusterEllipsoid& ellipsoid = properties.cluster(1).ellipsoid;
    EXPECT_LT(glm::length(properties.cluster(1).centre - kOpenBox.centre()), 0.01);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ellipsoid.radii[k], semiAxes[k], 0.02 * semiAxes[k]) << "axis " << k;
        EXPECT_GT(std::abs(glm::dot(ellipsoid.axes[k], rotation[k])), 0.999) << "axis " << k;
        for (int l = 0; l < 3; ++l)
            EXPECT_NEAR(glm::dot(ellipsoid.axes[k], ellipsoid.axes[l]), k == l ? 1.0 : 0.0, 1e-9);
    }
    EXPECT_NEAR(glm::determinant(ellipsoid.axes), 1.0, 1e-9);
}

TEST(ClusterPropertiesCalculatorTest, ClusterAcrossAPeriodicCornerGetsItsCentreAmongItsMembers) {
    // Four particles around the box corner at (10, 10, 5): unwrapped centre (10.05, 10.05, 5),
    // which wraps to (0.05, 0.05, 5); averaging the wrapped positions would give (5.05, 5.05, 5).
    const model::ParticleFrame frame = makeFrame(
        kPeriodicBox, {{9.6, 9.7, 5.0}, {9.9, 0.4, 5.0}, {0.2, 9.8, 5.0}, {0.5, 0.3, 5.0}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(4), 1.0, "corner");

    const model::ClusterRecord& cluster = properties.cluster(1);
    EXPECT_NEAR(cluster.centre.x, 0.05, 1e-12);
    EXPECT_NEAR(cluster.centre.y, 0.05, 1e-12);
    EXPECT_NEAR(cluster.centre.z, 5.0, 1e-12);
    EXPECT_LT(cluster.radiusOfGyration, 0.5);
}

TEST(ClusterPropertiesCalculatorTest, ChainLongerThanHalfTheBoxIsUnwrappedAlongItsLinks) {
    // 18 particles 0.4 apart from x = 7 through the periodic face to x = 13.8 (wrapped 3.8):
    // minimum image relative to one member would fold the far end back. Unwrapped, the
    // centre is at 10.4 (wrapped 0.4) and Rg² = 0.4² (18² - 1) / 12.
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 18; ++n)
        points.push_back(kPeriodicBox.wrap({7.0 + 0.4 * n, 5.0, 5.0}));
    const model::ParticleFrame frame = makeFrame(kPeriodicBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(points.size()), 0.5, "chain");

    const model::ClusterRecord& cluster = properties.cluster(1);
    EXPECT_NEAR(cluster.centre.x, 0.4, 1e-9);
    EXPECT_NEAR(cluster.radiusOfGyration, std::sqrt(0.16 * 323.0 / 12.0), 1e-9);
    EXPECT_NEAR(cluster.ellipsoid.radii[0], std::sqrt(5.0 * 0.16 * 323.0 / 12.0), 1e-9);
}

// A rod of 25 particles 0.4 apart along x through the whole periodic box (10 long): the gap
// across the face, 0.4, is within the link range 0.5, so the rod meets its own image along x.
TEST(ClusterPropertiesCalculatorTest, RodAcrossThePeriodicBoxSpansItAlongItsAxisOnly) {
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 25; ++n)
        points.push_back({0.2 + 0.4 * n, 5.0, 5.0});
    const model::ParticleFrame frame = makeFrame(kPeriodicBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterRecord cluster =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(points.size()), 0.5, "rod")
            .cluster(1);

    EXPECT_EQ(cluster.spanningAxes, 0b001);
    EXPECT_TRUE(cluster.spansBox());
}

TEST(ClusterPropertiesCalculatorTest, RodWithAGapWiderThanTheLinkRangeDoesNotSpanTheBox) {
    // The same rod less its last two particles: a gap of 1.2 at the face, beyond the link 0.5,
    // though the rod is longer than the box minus two links.
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 23; ++n)
        points.push_back({0.2 + 0.4 * n, 5.0, 5.0});
    const model::ParticleFrame frame = makeFrame(kPeriodicBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterRecord cluster =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(points.size()), 0.5, "rod")
            .cluster(1);

    EXPECT_EQ(cluster.spanningAxes, 0);
}

TEST(ClusterPropertiesCalculatorTest,
     StaircaseCoveringTheBoxWidthWithoutMeetingItsImageDoesNotSpan) {
    // Two rods 0.4 apart along x, joined by a rung along y at x = 5.8: the lower from x = 0.2 to
    // 6.2 at y = 2, the upper from 5.0 on at y = 5, wrapped across the x face to 0.6. Modulo the
    // box their x cover the whole width with no gap above 0.4, but the upper rod's end (0.6, 5)
    // is 3 from the lower rod's start (0.2, 2): no chain of links leads to the own image.
    std::vector<glm::dvec3> points;
    for (int n = 0; n <= 15; ++n)
        points.push_back({0.2 + 0.4 * n, 2.0, 5.0});
    for (int n = 1; n < 8; ++n)
        points.push_back({5.8, 2.0 + 0.4 * n, 5.0});
    for (int n = 0; n <= 14; ++n)
        points.push_back({std::fmod(5.0 + 0.4 * n, 10.0), 5.0, 5.0});
    const model::ParticleFrame frame = makeFrame(kPeriodicBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterRecord cluster =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(points.size()), 0.5, "steps")
            .cluster(1);

    EXPECT_EQ(cluster.spanningAxes, 0);
}

TEST(ClusterPropertiesCalculatorTest, CompactClustersDoNotSpanTheBoxWrappedAcrossAFaceOrNot) {
    // One cluster of four in the middle, one of four wrapped around the corner at (10, 10, 5).
    const model::ParticleFrame frame = makeFrame(kPeriodicBox, {{5.0, 5.0, 5.0},
                                                                {5.4, 5.0, 5.0},
                                                                {5.0, 5.4, 5.0},
                                                                {5.0, 5.0, 5.4},
                                                                {9.6, 9.7, 5.0},
                                                                {9.9, 0.4, 5.0},
                                                                {0.2, 9.8, 5.0},
                                                                {0.5, 0.3, 5.0}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});
    const model::ClusterLabels labels({0, 0, 0, 0, 4, 4, 4, 4}, 2);

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, labels, 1.0, "compact");

    EXPECT_FALSE(properties.cluster(1).spansBox());
    EXPECT_FALSE(properties.cluster(2).spansBox());
}

TEST(ClusterPropertiesCalculatorTest, NothingSpansAnOpenBox) {
    std::vector<glm::dvec3> points;
    for (int n = 0; n < 60; ++n)
        points.push_back({0.2 + 0.4 * n, 5.0, 5.0});
    const model::ParticleFrame frame = makeFrame(kOpenBox, points);
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    EXPECT_FALSE(
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(points.size()), 0.5, "open")
            .cluster(1)
            .spansBox());
}

TEST(ClusterPropertiesCalculatorTest, MembersBeyondTheLinkCutoffArePlacedByMinimumImage) {
    // Two pairs of one cluster, 2.0 apart across the x face, with a link cut-off of 0.5:
    // the second pair is placed by minimum image relative to the first.
    const model::ParticleFrame frame = makeFrame(
        kPeriodicBox, {{9.0, 5.0, 5.0}, {9.2, 5.0, 5.0}, {1.0, 5.0, 5.0}, {1.2, 5.0, 5.0}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(4), 0.5, "pairs");

    EXPECT_NEAR(properties.cluster(1).centre.x, 0.1, 1e-9);
}

TEST(ClusterPropertiesCalculatorTest, SeveralClustersAreNumberedAsTheirLabels) {
    const model::ParticleFrame frame = makeFrame(
        kOpenBox, {{1, 1, 1}, {15, 15, 15}, {1.5, 1, 1}, {15.5, 15, 15}, {16, 15, 15}, {8, 8, 8}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 2.0}});
    const model::ClusterLabels labels({0, 1, 0, 1, 1, 5}, 2);

    const model::ClusterProperties properties =
        ClusterPropertiesCalculator::compute(frame, types, labels, 1.0, "two");

    ASSERT_EQ(properties.clusterCount(), 2u);
    EXPECT_EQ(properties.cluster(1).size, 2u);
    EXPECT_DOUBLE_EQ(properties.cluster(1).mass, 4.0);
    EXPECT_NEAR(properties.cluster(1).centre.x, 1.25, 1e-12);
    EXPECT_EQ(properties.cluster(2).size, 3u);
    EXPECT_NEAR(properties.cluster(2).centre.x, 15.5, 1e-12);
}

TEST(ClusterPropertiesCalculatorTest, LabelsOfAnotherFrameAreRejectedWithTheSourceNamed) {
    const model::ParticleFrame frame = makeFrame(kOpenBox, {{1, 1, 1}, {1.5, 1, 1}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});
    try {
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(3), 1.0, "run.dump");
        FAIL() << "no error";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.context().file, "run.dump");
        EXPECT_EQ(error.context().field, "particle count");
    }
}

TEST(ClusterPropertiesCalculatorTest, TypeMissingFromTheTableIsRejected) {
    const model::ParticleFrame frame = makeFrame(kOpenBox, {{1, 1, 1}, {1.5, 1, 1}});
    const model::ParticleTypes types = tests::typesWithMasses({{"B", 1.0}});
    try {
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(2), 1.0, "run.dump");
        FAIL() << "no error";
    } catch (const model::Error& error) {
        EXPECT_EQ(error.context().field, "type");
        EXPECT_EQ(error.context().value, "A");
    }
}

TEST(ClusterPropertiesCalculatorTest, NonPositiveLinkCutoffIsRejected) {
    const model::ParticleFrame frame = makeFrame(kOpenBox, {{1, 1, 1}, {1.5, 1, 1}});
    const model::ParticleTypes types = tests::typesWithMasses({{"A", 1.0}});
    EXPECT_THROW(ClusterPropertiesCalculator::compute(frame, types, oneCluster(2), 0.0, "x"),
                 model::Error);
    EXPECT_THROW(
        ClusterPropertiesCalculator::compute(frame, types, oneCluster(2), std::nan(""), "x"),
        model::Error);
}

TEST(ClusterPropertiesCalculatorTest, LargestDevClusterStraddlingTwoFacesIsCompactAroundItsCentre) {
    const auto dev = coalesce::tests::openDevTrajectory();
    const model::Trajectory& trajectory = dev->trajectory;
    model::ProgressToken progress;
    ASSERT_EQ(trajectory.frameCount(), 101u);
    const auto frame = trajectory.frames->readFrame(100);
    const DistanceCriterion criterion;
    const model::ClusterLabels labels = criterion.label(
        *frame, trajectory.types, criterion.parse("cutoff=1.5"), progress, trajectory.path);

    const model::ClusterProperties properties = ClusterPropertiesCalculator::compute(
        *frame, trajectory.types, labels, 1.5, trajectory.path);

    ASSERT_EQ(properties.clusterCount(), labels.clusterCount());
    const auto largest =
        std::max_element(properties.clusters().begin(), properties.clusters().end(),
                         [](const model::ClusterRecord& a, const model::ClusterRecord& b) {
                             return a.size < b.size;
                         });
    ASSERT_EQ(largest->size, 720u);
    // Its wrapped members span most of the box in y and z: it straddles those faces.
    glm::dvec3 low{1e300}, high{-1e300};
    double nearest = 1e300;
    for (std::size_t i = 0; i < frame->size(); ++i) {
        if (labels.label(i) != largest->cluster)
            continue;
        low = glm::min(low, frame->positions[i]);
        high = glm::max(high, frame->positions[i]);
        nearest = std::min(
            nearest, glm::length(frame->box.minimumImage(frame->positions[i] - largest->centre)));
    }
    const glm::dvec3 heights = frame->box.heights();
    EXPECT_GT(high.y - low.y, 0.8 * heights.y);
    EXPECT_GT(high.z - low.z, 0.8 * heights.z);
    EXPECT_LT(nearest, 2.0);
    EXPECT_LT(largest->radiusOfGyration, 0.25 * std::min({heights.x, heights.y, heights.z}));
    for (const model::ClusterRecord& cluster : properties.clusters())
        EXPECT_EQ(cluster.size, labels.sizes()[cluster.cluster - 1]);
}
