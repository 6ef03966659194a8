#include "views/ParticleEllipsoids.h"

#include "tests/support/FrameBuilder.h"

#include <gtest/gtest.h>
#include <vector>

using namespace coalesce;
using views::ParticleEllipsoids;
using views::takeParticleEllipsoids;

namespace {

// Four particles: an ellipsoid, a point particle (shape 0 0 0), an ellipsoid turned a quarter
// about z, and an ellipsoid the view does not draw (radius 0).
model::ParticleFrame shapedFrame() {
    model::ParticleFrame frame =
        tests::frameOfParticles(model::Box(), {{0, 0, 0}, {5, 0, 0}, {10, 0, 0}, {15, 0, 0}}, 1);
    frame.columns = {{"shapex", {3, 0, 3, 3}},        {"shapey", {1, 0, 1, 1}},
                     {"shapez", {1, 0, 1, 1}},        {"quatw", {1, 1, 0.7071068f, 1}},
                     {"quati", {0, 0, 0, 0}},         {"quatj", {0, 0, 0, 0}},
                     {"quatk", {0, 0, 0.7071068f, 0}}};
    frame.validate("test frame");
    return frame;
}

} // namespace

TEST(ParticleEllipsoidsTest, ShapedParticlesBecomeEllipsoidsAndTheirSpheresAreHidden) {
    const model::ParticleFrame frame = shapedFrame();
    std::vector<glm::vec4> spheres{
        {0, 0, 0, 0.5f}, {5, 0, 0, 0.5f}, {10, 0, 0, 0.5f}, {15, 0, 0, 0.0f}};
    ParticleEllipsoids shaped = takeParticleEllipsoids(frame, spheres);
    EXPECT_EQ(shaped.particles, (std::vector<std::size_t>{0, 2}));
    ASSERT_EQ(shaped.ellipsoids.size(), 2u);
    EXPECT_EQ(shaped.ellipsoids[1].centre, glm::vec3(10, 0, 0));
    EXPECT_EQ(shaped.ellipsoids[1].radii, glm::vec3(1.5f, 0.5f, 0.5f));
    const glm::vec3 longAxis = shaped.ellipsoids[1].orientation * glm::vec3(1, 0, 0);
    EXPECT_NEAR(longAxis.y, 1.0f, 1e-6f);
    // Drawn once: the ellipsoids' spheres are gone, the point particle keeps its sphere.
    EXPECT_EQ(spheres[0].w, 0.0f);
    EXPECT_EQ(spheres[1].w, 0.5f);
    EXPECT_EQ(spheres[2].w, 0.0f);

    // For selection and arrows each ellipsoid is its bounding sphere again.
    const std::vector<glm::vec4> bounded = shaped.withBoundingSpheres(spheres);
    EXPECT_EQ(bounded[0].w, 1.5f);
    EXPECT_EQ(bounded[1].w, 0.5f);
    EXPECT_EQ(bounded[2].w, 1.5f);
    EXPECT_EQ(bounded[3].w, 0.0f);

    shaped.colour(std::vector<std::uint32_t>{11, 22, 33});
    EXPECT_EQ(shaped.ellipsoids[0].rgba, 11u);
    EXPECT_EQ(shaped.ellipsoids[1].rgba, 33u);
}

TEST(ParticleEllipsoidsTest, FrameWithoutShapeColumnsGivesNoEllipsoids) {
    const model::ParticleFrame frame = tests::frameOfParticles(model::Box(), {{0, 0, 0}}, 1);
    std::vector<glm::vec4> spheres{{0, 0, 0, 0.5f}};
    EXPECT_TRUE(takeParticleEllipsoids(frame, spheres).ellipsoids.empty());
    EXPECT_EQ(spheres[0].w, 0.5f);
}
