#include "views/VelocityArrows.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <vector>

using coalesce::views::VelocityArrows;
using coalesce::views::velocityArrows;
using Indices = std::vector<std::size_t>;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kRed = 0xff0000e6u, kBlue = 0xffe6331au, kGreen = 0xff1ae633u;

void expectNear(const glm::vec3& actual, const glm::dvec3& expected) {
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], 1e-5) << "component " << c;
}

} // namespace

// Speeds 1 and 3: the root-mean-square speed √5 becomes 3 largest radii (2).
TEST(VelocityArrowsTest, TheRmsSpeedReachesThreeLargestRadii) {
    const std::vector<glm::vec4> spheres{{0, 0, 0, 1.0f}, {5, 0, 0, 2.0f}};
    const std::vector<glm::dvec3> velocities{{0, 1, 0}, {0, 0, -3}};
    const VelocityArrows a = velocityArrows(spheres, velocities, std::vector{kRed, kBlue});
    ASSERT_EQ(a.arrows.size(), 2u);
    EXPECT_DOUBLE_EQ(a.scale, 3.0 * 2.0 / std::sqrt(5.0));
    const double rmsLength =
        std::sqrt((std::pow(glm::distance(a.arrows[0].base, a.arrows[0].tip), 2) +
                   std::pow(glm::distance(a.arrows[1].base, a.arrows[1].tip), 2)) /
                  2.0);
    EXPECT_NEAR(rmsLength, 6.0, 1e-5);
}

TEST(VelocityArrowsTest, AnArrowStartsAtItsCentreAlongTheVelocityInItsColour) {
    const std::vector<glm::vec4> spheres{{1, 2, 3, 1.0f}, {-4, 0, 1, 0.25f}};
    const std::vector<glm::dvec3> velocities{{0.6, 0, 0.8}, {0, -1, 0}};
    const VelocityArrows a = velocityArrows(spheres, velocities, std::vector{kRed, kBlue});
    ASSERT_EQ(a.arrows.size(), 2u);
    EXPECT_EQ(a.particles, (Indices{0, 1}));
    // Both at speed 1, the largest radius 1: 3 long each.
    EXPECT_DOUBLE_EQ(a.scale, 3.0);
    for (std::size_t i = 0; i < 2; ++i) {
        const auto& arrow = a.arrows[i];
        expectNear(arrow.base, glm::dvec3(spheres[i]));
        expectNear(arrow.tip, glm::dvec3(spheres[i]) + 3.0 * velocities[i]);
        EXPECT_FLOAT_EQ(arrow.shaftRadius, 0.25f * spheres[i].w);
        EXPECT_FLOAT_EQ(arrow.headRadius, 0.55f * spheres[i].w);
    }
    // The head is 0.35 of the length (1.05), but never longer than 1.5 radii (0.375).
    EXPECT_FLOAT_EQ(a.arrows[0].headLength, 1.05f);
    EXPECT_FLOAT_EQ(a.arrows[1].headLength, 0.375f);
    EXPECT_EQ(a.arrows[0].rgba, kRed);
    EXPECT_EQ(a.arrows[1].rgba, kBlue);
}

// Hidden (radius 0), unplaced, motionless and NaN-velocity particles get no arrow and do not
// count towards the scale; the others keep their particle's index and colour.
TEST(VelocityArrowsTest, HiddenNaNAndMotionlessParticlesGetNone) {
    const std::vector<glm::vec4> spheres{
        {0, 0, 0, 1.0f},           // arrowed
        {2, 0, 0, 0.0f},           // hidden
        {float(kNaN), 0, 0, 1.0f}, // no position
        {4, 0, 0, 1.0f},           // NaN velocity
        {6, 0, 0, 1.0f},           // at rest
        {8, 0, 0, 1.0f},           // arrowed
        {10, 0, 0, 1.0f},          // infinite velocity
    };
    const std::vector<glm::dvec3> velocities{{2, 0, 0},
                                             {100, 0, 0},
                                             {100, 0, 0},
                                             {kNaN, 0, 0},
                                             {0, 0, 0},
                                             {0, 2, 0},
                                             {std::numeric_limits<double>::infinity(), 0, 0}};
    const std::vector<std::uint32_t> colours{kRed, kBlue, kBlue, kBlue, kBlue, kGreen, kBlue};
    const VelocityArrows a = velocityArrows(spheres, velocities, colours);
    EXPECT_EQ(a.particles, (Indices{0, 5}));
    ASSERT_EQ(a.arrows.size(), 2u);
    EXPECT_DOUBLE_EQ(a.scale, 3.0 / 2.0);
    EXPECT_EQ(a.arrows[0].rgba, kRed);
    EXPECT_EQ(a.arrows[1].rgba, kGreen);
    expectNear(a.arrows[1].tip, {8.0, 3.0, 0.0});
}

TEST(VelocityArrowsTest, WithoutVelocitiesThereAreNone) {
    const std::vector<glm::vec4> spheres{{0, 0, 0, 1.0f}, {3, 0, 0, 1.0f}};
    const VelocityArrows a = velocityArrows(spheres, {}, std::vector{kRed, kBlue});
    EXPECT_TRUE(a.arrows.empty());
    EXPECT_TRUE(a.particles.empty());
    EXPECT_EQ(a.scale, 0.0);
    // All at rest: none either, and no division by a zero speed.
    const std::vector<glm::dvec3> still(2, glm::dvec3(0.0));
    EXPECT_TRUE(velocityArrows(spheres, still, std::vector{kRed, kBlue}).arrows.empty());
}

// A frame whose velocity (or colour) column is shorter than its particles: those past its
// end get none.
TEST(VelocityArrowsTest, ParticlesPastAShorterColumnGetNone) {
    const std::vector<glm::vec4> spheres{{0, 0, 0, 1.0f}, {3, 0, 0, 1.0f}, {6, 0, 0, 1.0f}};
    const std::vector<glm::dvec3> velocities{{1, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(velocityArrows(spheres, velocities, std::vector{kRed, kBlue, kGreen}).particles,
              (Indices{0, 1}));
    EXPECT_EQ(velocityArrows(spheres, velocities, std::vector{kRed}).particles, (Indices{0}));
}
