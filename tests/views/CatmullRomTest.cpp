#include "views/render/CatmullRom.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using coalesce::views::render::CurveSample;
using coalesce::views::render::sampleCentripetalCatmullRom;

namespace {

constexpr float kTolerance = 1e-5f;

void expectNear(const glm::vec3& a, const glm::vec3& b) {
    EXPECT_NEAR(a.x, b.x, kTolerance);
    EXPECT_NEAR(a.y, b.y, kTolerance);
    EXPECT_NEAR(a.z, b.z, kTolerance);
}

} // namespace

TEST(CatmullRomTest, NoPointsGiveNoSamplesAndOnePointOneSample) {
    EXPECT_TRUE(sampleCentripetalCatmullRom({}, 4).empty());
    const std::vector<glm::vec3> one{{1.0f, 2.0f, 3.0f}};
    const auto samples = sampleCentripetalCatmullRom(one, 4);
    ASSERT_EQ(samples.size(), 1u);
    expectNear(samples[0].position, one[0]);
}

TEST(CatmullRomTest, PassesThroughEveryControlPoint) {
    const std::vector<glm::vec3> points{{0, 0, 0}, {1, 2, 0}, {3, 2, 1}, {4, 0, 1}, {6, 1, 0}};
    const auto samples = sampleCentripetalCatmullRom(points, 5);
    ASSERT_EQ(samples.size(), (points.size() - 1) * 5 + 1);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
        EXPECT_EQ(samples[i * 5].segment, i);
        EXPECT_EQ(samples[i * 5].fraction, 0.0f);
        expectNear(samples[i * 5].position, points[i]);
    }
    expectNear(samples.back().position, points.back());
    EXPECT_EQ(samples.back().fraction, 1.0f);
}

TEST(CatmullRomTest, EvenlySpacedCollinearPointsGiveTheStraightLineUniformly) {
    const std::vector<glm::vec3> points{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    const auto samples = sampleCentripetalCatmullRom(points, 4);
    for (std::size_t k = 0; k < samples.size(); ++k)
        expectNear(samples[k].position, glm::vec3(0.25f * float(k), 0.0f, 0.0f));
}

// The case that makes uniform Catmull-Rom loop: a long segment followed by a short one
// turning back. Centripetal stays within the control points' reach and never reverses.
TEST(CatmullRomTest, CentripetalParametrisationMakesNoLoopAtASharpTurn) {
    const std::vector<glm::vec3> points{{0, 0, 0}, {10, 0, 0}, {10.2f, 0.5f, 0}, {0, 1, 0}};
    const auto samples = sampleCentripetalCatmullRom(points, 50);
    // Along the long first segment x rises monotonically: no overshoot past the corner.
    for (std::size_t k = 1; k <= 50; ++k)
        EXPECT_GT(samples[k].position.x, samples[k - 1].position.x - kTolerance) << k;
    for (const CurveSample& s : samples)
        EXPECT_LT(s.position.x, 10.5f);
}

// Known value: centripetal knots for these points are 0, 1, 2, 3 (unit-square steps have
// length 1), so the curve equals the uniform one there: at the middle of the segment
// (0,0) → (1,0) with neighbours (0,-1) and (1,1) the point is (0.5, 0).
TEST(CatmullRomTest, MidpointMatchesTheClosedFormForEqualSteps) {
    const std::vector<glm::vec3> points{{0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
    const auto samples = sampleCentripetalCatmullRom(points, 2);
    // Uniform Catmull-Rom at s = ½: (−P0 + 9 P1 + 9 P2 − P3) / 16.
    const glm::vec3 expected =
        (-points[0] + 9.0f * points[1] + 9.0f * points[2] - points[3]) / 16.0f;
    expectNear(samples[3].position, expected);
}
