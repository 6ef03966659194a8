#include "views/GlyphPicking.h"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

using coalesce::views::Camera;
using coalesce::views::CameraState;
using coalesce::views::firstArrowHit;
using coalesce::views::firstEllipsoidHit;
using coalesce::views::firstSphereHit;
using coalesce::views::Projection;
using coalesce::views::RayHit;
using coalesce::views::spheresCentredIn;
using coalesce::views::render::Arrow;
using coalesce::views::render::Ellipsoid;

namespace {

std::optional<std::size_t> indexOf(const std::optional<RayHit>& hit) {
    return hit ? std::optional(hit->index) : std::nullopt;
}

// Looking down −z at `target` on a 200 × 100 viewport, the scene bounds around the spheres.
Camera topDownCamera(const glm::dvec3& target, double distance, Projection projection,
                     const glm::dvec3& low, const glm::dvec3& high) {
    Camera camera;
    camera.setViewport(200, 100);
    CameraState state;
    state.target = target;
    state.distance = distance;
    state.yaw = std::numbers::pi / 2.0;
    state.pitch = std::numbers::pi / 2.0;
    state.projection = projection;
    camera.setState(state);
    camera.setSceneBounds(low, high);
    return camera;
}

// An oblique camera on random spheres in [−5, 5]³ (radii 0.3..0.8), relative to `offset`.
struct RandomScene {
    glm::dvec3 offset{100.0, -40.0, 7.0};
    std::vector<glm::vec4> spheres;
    Camera camera;

    RandomScene(Projection projection, unsigned seed) {
        std::mt19937 random(seed);
        std::uniform_real_distribution<float> position(-5.0f, 5.0f), radius(0.3f, 0.8f);
        for (int i = 0; i < 60; ++i)
            spheres.emplace_back(position(random), position(random), position(random),
                                 radius(random));
        camera.setViewport(160, 120);
        CameraState state;
        state.target = offset;
        state.distance = 14.0; // every sphere lies beyond the near plane
        state.projection = projection;
        camera.setState(state);
        camera.setSceneBounds(offset - 6.0, offset + 6.0);
    }
};

constexpr double kMarchStep = 2e-3;

// Brute force: walks the ray in small steps between the near and the far plane and returns
// the first of `count` glyphs whose `contains(i, point)` holds for a step's point.
template <class Contains>
std::optional<std::size_t> marchedHit(const RandomScene& scene, double x, double y,
                                      std::size_t count, Contains contains) {
    const Camera& camera = scene.camera;
    const Camera::Ray ray = camera.rayThrough(x, y);
    const double cosine = glm::dot(ray.direction, camera.forward());
    const double originDepth = glm::dot(ray.origin - camera.eye(), camera.forward());
    const double first = (camera.nearPlane() - originDepth) / cosine;
    const double last = (camera.farPlane() - originDepth) / cosine;
    for (double t = first; t <= last; t += kMarchStep) {
        const glm::dvec3 p = ray.origin + t * ray.direction - scene.offset;
        for (std::size_t i = 0; i < count; ++i)
            if (contains(i, p))
                return i;
    }
    return std::nullopt;
}

std::optional<std::size_t> marchedSphereHit(const RandomScene& scene, double x, double y) {
    return marchedHit(scene, x, y, scene.spheres.size(), [&](std::size_t i, const glm::dvec3& p) {
        const glm::vec4& s = scene.spheres[i];
        return glm::length(p - glm::dvec3(s)) < double(s.w);
    });
}

// Ellipsoids of random orientation and semi-axes 0.2..1.2 at the scene's sphere centres.
std::vector<Ellipsoid> randomEllipsoids(const RandomScene& scene, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> axis(0.2f, 1.2f), component(-1.0f, 1.0f);
    std::vector<Ellipsoid> ellipsoids;
    for (const glm::vec4& s : scene.spheres) {
        const glm::quat q = glm::normalize(
            glm::quat(component(random), component(random), component(random), component(random)));
        ellipsoids.push_back({glm::vec3(s), q, {axis(random), axis(random), axis(random)}, 0});
    }
    return ellipsoids;
}

bool ellipsoidContains(const Ellipsoid& e, const glm::dvec3& p) {
    // The body axes are the rotated x, y, z: project onto each and scale by its semi-axis.
    const glm::dmat3 axes = glm::mat3_cast(glm::dquat(e.orientation));
    const glm::dvec3 d = p - glm::dvec3(e.centre);
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double u = glm::dot(d, axes[k]) / double(e.radii[k]);
        sum += u * u;
    }
    return sum < 1.0;
}

// Arrows from the scene's sphere centres in random directions, 0.5..2.5 long, some capped
// cylinders, some with heads narrower than the shaft.
std::vector<Arrow> randomArrows(const RandomScene& scene, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> component(-1.0f, 1.0f), length(0.5f, 2.5f),
        radius(0.05f, 0.3f), fraction(0.0f, 0.6f);
    std::vector<Arrow> arrows;
    for (const glm::vec4& s : scene.spheres) {
        const glm::vec3 base(s);
        const glm::vec3 axis =
            glm::normalize(glm::vec3(component(random), component(random), component(random)));
        const float len = length(random);
        const float head = arrows.size() % 5 == 0 ? 0.0f : fraction(random) * len;
        arrows.push_back({base, base + len * axis, radius(random), 2.0f * radius(random), head, 0});
    }
    return arrows;
}

bool arrowContains(const Arrow& a, const glm::dvec3& p) {
    const glm::dvec3 base(a.base), axis = glm::dvec3(a.tip) - base;
    const double length = glm::length(axis);
    const double z = glm::dot(p - base, axis / length);
    const double side = glm::length(p - base - z * axis / length);
    const double shaftEnd = length - a.headLength;
    if (z < 0.0 || z > length)
        return false;
    if (z <= shaftEnd)
        return side < a.shaftRadius;
    return side < a.headRadius * (length - z) / a.headLength;
}

} // namespace

TEST(GlyphPickingTest, TheFirstSphereAlongTheRayAgreesWithMarchingIt) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const RandomScene scene(projection, 7);
        int hits = 0, misses = 0;
        for (double y = 2.5; y < 120.0; y += 15.0)
            for (double x = 2.5; x < 160.0; x += 16.0) {
                const auto expected = marchedSphereHit(scene, x, y);
                EXPECT_EQ(indexOf(firstSphereHit(scene.spheres, scene.offset, scene.camera, x, y)),
                          expected)
                    << "pixel " << x << ", " << y;
                ++(expected ? hits : misses);
            }
        // Both outcomes occur, so the comparison says something.
        EXPECT_GT(hits, 20);
        EXPECT_GT(misses, 5);
    }
}

TEST(GlyphPickingTest, TheNearerOfTwoOverlappingSpheresWins) {
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 3.0f, 1.0f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-2.0), glm::dvec3(4.0));
    const auto hit = firstSphereHit(spheres, {}, camera, 100.0, 50.0);
    ASSERT_EQ(indexOf(hit), std::optional<std::size_t>(1));
    // The eye is at z = 10: the ray enters the sphere at z = 4, 6 from the eye.
    EXPECT_NEAR(hit->distance, 6.0, 1e-6);
    // Beside both silhouettes nothing is hit.
    EXPECT_EQ(indexOf(firstSphereHit(spheres, {}, camera, 5.0, 5.0)), std::nullopt);
}

TEST(GlyphPickingTest, HiddenAndNonFiniteSpheresAreNeverHit) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 0.0f, 1.0f},
                                         {0.0f, 0.0f, 3.0f, 0.0f}, // hidden vapour
                                         {nan, 0.0f, 2.0f, 1.0f},
                                         {0.0f, 0.0f, 2.0f, nan}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-2.0), glm::dvec3(4.0));
    EXPECT_EQ(indexOf(firstSphereHit(spheres, {}, camera, 100.0, 50.0)),
              std::optional<std::size_t>(0));
    EXPECT_EQ(spheresCentredIn(spheres, {}, camera, {0.0, 0.0}, {200.0, 100.0}),
              std::vector<std::size_t>{0});
}

TEST(GlyphPickingTest, ASphereEnteredInFrontOfTheNearPlaneIsNotHit) {
    // The eye at z = 10 sits inside the first sphere; the shader shows the one behind it.
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 10.0f, 2.0f}, {0.0f, 0.0f, 0.0f, 1.0f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(1.0));
    EXPECT_EQ(indexOf(firstSphereHit(spheres, {}, camera, 100.0, 50.0)),
              std::optional<std::size_t>(1));
}

TEST(GlyphPickingTest, BoxSelectionTakesTheCentresInsideTheRectangle) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const RandomScene scene(projection, 11);
        const glm::dvec2 low(30.0, 20.0), high(110.0, 70.0);
        std::vector<std::size_t> expected;
        for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
            const glm::dvec3 p = scene.camera.project(glm::dvec3(scene.spheres[i]) + scene.offset);
            if (p.x >= low.x && p.x <= high.x && p.y >= low.y && p.y <= high.y)
                expected.push_back(i);
        }
        EXPECT_GT(expected.size(), 3u);
        EXPECT_LT(expected.size(), scene.spheres.size());
        EXPECT_EQ(spheresCentredIn(scene.spheres, scene.offset, scene.camera, low, high), expected);
    }
}

TEST(GlyphPickingTest, BoxSelectionLeavesOutCentresBehindTheEye) {
    // Mirrored through the eye, the sphere at z = 20 would project onto the view's centre.
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 20.0f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.5f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(1.0));
    EXPECT_EQ(spheresCentredIn(spheres, {}, camera, {90.0, 40.0}, {110.0, 60.0}),
              std::vector<std::size_t>{1});
}

TEST(GlyphPickingTest, AMillionSpheresArePickedInOnePass) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> position(-50.0f, 50.0f);
    std::vector<glm::vec4> spheres;
    spheres.reserve(1'000'000);
    for (int i = 0; i < 999'999; ++i)
        spheres.emplace_back(position(random), position(random), position(random) - 60.0f, 0.5f);
    spheres.emplace_back(0.0f, 0.0f, 0.0f, 0.5f); // the nearest, under the centre pixel
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 150.0, Projection::Perspective,
                                        glm::dvec3(-50.0, -50.0, -110.0), glm::dvec3(50.0));
    EXPECT_EQ(indexOf(firstSphereHit(spheres, {}, camera, 100.0, 50.0)),
              std::optional<std::size_t>(spheres.size() - 1));
}

TEST(GlyphPickingTest, TheFirstEllipsoidAlongTheRayAgreesWithMarchingIt) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const RandomScene scene(projection, 5);
        const std::vector<Ellipsoid> ellipsoids = randomEllipsoids(scene, 9);
        int hits = 0, misses = 0;
        for (double y = 2.5; y < 120.0; y += 15.0)
            for (double x = 2.5; x < 160.0; x += 16.0) {
                const auto expected =
                    marchedHit(scene, x, y, ellipsoids.size(), [&](std::size_t i, auto& p) {
                        return ellipsoidContains(ellipsoids[i], p);
                    });
                EXPECT_EQ(indexOf(firstEllipsoidHit(ellipsoids, scene.offset, scene.camera, x, y)),
                          expected)
                    << "pixel " << x << ", " << y;
                ++(expected ? hits : misses);
            }
        EXPECT_GT(hits, 20);
        EXPECT_GT(misses, 5);
    }
}

TEST(GlyphPickingTest, AnElongatedEllipsoidIsHitAlongItsLongAxisOnly) {
    // Semi-axes 4 along world x (the body z rotated onto x), 0.5 across.
    const glm::quat zToX = glm::angleAxis(glm::radians(90.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    const std::vector<Ellipsoid> ellipsoids{{{0.0f, 0.0f, 0.0f}, zToX, {0.5f, 0.5f, 4.0f}, 0}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Orthographic,
                                        glm::dvec3(-4.0), glm::dvec3(4.0));
    const glm::dvec3 alongX = camera.project({3.0, 0.0, 0.0});
    const glm::dvec3 alongY = camera.project({0.0, 3.0, 0.0});
    EXPECT_EQ(indexOf(firstEllipsoidHit(ellipsoids, {}, camera, alongX.x, alongX.y)),
              std::optional<std::size_t>(0));
    EXPECT_EQ(indexOf(firstEllipsoidHit(ellipsoids, {}, camera, alongY.x, alongY.y)), std::nullopt);
}

TEST(GlyphPickingTest, SphereAndEllipsoidHitsCompareByDistance) {
    // A flat ellipsoid at z = 2 in front of a sphere at the origin, seen from z = 10.
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 0.0f, 1.0f}};
    const std::vector<Ellipsoid> ellipsoids{
        {{0.0f, 0.0f, 2.0f}, glm::quat(1.0f, 0.0f, 0.0f, 0.0f), {2.0f, 2.0f, 0.25f}, 0}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-2.0), glm::dvec3(3.0));
    const auto sphere = firstSphereHit(spheres, {}, camera, 100.0, 50.0);
    const auto ellipsoid = firstEllipsoidHit(ellipsoids, {}, camera, 100.0, 50.0);
    ASSERT_TRUE(sphere && ellipsoid);
    EXPECT_NEAR(sphere->distance, 9.0, 1e-6);
    EXPECT_NEAR(ellipsoid->distance, 7.75, 1e-5);
}

TEST(GlyphPickingTest, TheFirstArrowAlongTheRayAgreesWithMarchingIt) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const RandomScene scene(projection, 13);
        const std::vector<Arrow> arrows = randomArrows(scene, 17);
        int hits = 0, misses = 0, slivers = 0;
        for (double y = 1.5; y < 120.0; y += 6.0)
            for (double x = 1.5; x < 160.0; x += 8.0) {
                const auto expected =
                    marchedHit(scene, x, y, arrows.size(),
                               [&](std::size_t i, auto& p) { return arrowContains(arrows[i], p); });
                const auto hit = firstArrowHit(arrows, scene.offset, scene.camera, x, y);
                if (hit && indexOf(hit) != expected) {
                    // A ray grazing a rim crosses a sliver the march can step over: the hit
                    // must be such a sliver, found by marching its first step finely.
                    const Camera::Ray ray = scene.camera.rayThrough(x, y);
                    bool sliver = false;
                    for (double e = 0.0; e < kMarchStep; e += kMarchStep / 200.0)
                        sliver = sliver ||
                                 arrowContains(arrows[hit->index],
                                               ray.origin + (hit->distance + e) * ray.direction -
                                                   scene.offset);
                    EXPECT_TRUE(sliver) << "pixel " << x << ", " << y;
                    ++slivers;
                } else {
                    EXPECT_EQ(indexOf(hit), expected) << "pixel " << x << ", " << y;
                }
                ++(expected ? hits : misses);
            }
        EXPECT_GT(hits, 20);
        EXPECT_GT(misses, 20);
        EXPECT_LE(slivers, 2);
    }
}

TEST(GlyphPickingTest, AnArrowSeenFromItsTipIsHitOnItsConeAndItsShaftFromTheSide) {
    // Along −z towards the eye at z = 10: the tip at z = 2, the head from z = 1.
    const std::vector<Arrow> arrows{{{0.0f, 0.0f, -2.0f}, {0.0f, 0.0f, 2.0f}, 0.2f, 0.5f, 1.0f, 0}};
    const Camera top = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Orthographic,
                                     glm::dvec3(-3.0), glm::dvec3(3.0));
    const auto tip = firstArrowHit(arrows, {}, top, 100.0, 50.0);
    ASSERT_TRUE(tip.has_value());
    EXPECT_NEAR(tip->distance, 8.0, 1e-5);
    // Halfway out on the head's rim (radius 0.5 at z = 1): the cone at z = 1.5.
    const glm::dvec3 rim = top.project({0.25, 0.0, 0.0});
    const auto cone = firstArrowHit(arrows, {}, top, rim.x, rim.y);
    ASSERT_TRUE(cone.has_value());
    EXPECT_NEAR(cone->distance, 8.5, 1e-4);
    // Lying along x, seen from above: the shaft's top at z = 0.2.
    const std::vector<Arrow> lying{{{-2.0f, 0.0f, 0.0f}, {2.0f, 0.0f, 0.0f}, 0.2f, 0.5f, 1.0f, 0}};
    const auto shaft = firstArrowHit(lying, {}, top, 100.0, 50.0);
    ASSERT_TRUE(shaft.has_value());
    EXPECT_NEAR(shaft->distance, 9.8, 1e-5);
    // Past the tip nothing.
    const glm::dvec3 beyond = top.project({2.2, 0.0, 0.0});
    EXPECT_EQ(indexOf(firstArrowHit(lying, {}, top, beyond.x, beyond.y)), std::nullopt);
}

TEST(GlyphPickingTest, DegenerateArrowsAreNeverHit) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<Arrow> arrows{
        {{0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 3.0f}, 0.5f, 0.5f, 0.0f, 0},  // length 0
        {{0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 4.0f}, 0.0f, -1.0f, 0.5f, 0}, // no radius
        {{0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 4.0f}, nan, 0.5f, 0.5f, 0},
        {{0.0f, 0.0f, 3.0f}, {nan, 0.0f, 4.0f}, 0.5f, 0.5f, 0.5f, 0},
        {{0.0f, 0.0f, -1.0f}, {0.0f, 0.0f, 1.0f}, 0.5f, 0.5f, 0.5f, 0},
    };
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(5.0));
    EXPECT_EQ(indexOf(firstArrowHit(arrows, {}, camera, 100.0, 50.0)),
              std::optional<std::size_t>(4));
}

TEST(GlyphPickingTest, DegenerateEllipsoidsAndOnesAroundTheEyeAreNeverHit) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
    const std::vector<Ellipsoid> ellipsoids{
        {{0.0f, 0.0f, 0.0f}, identity, {1.0f, 1.0f, 1.0f}, 0},
        {{0.0f, 0.0f, 3.0f}, identity, {1.0f, 0.0f, 1.0f}, 0}, // a flat axis draws nothing
        {{0.0f, 0.0f, 3.0f}, identity, {1.0f, nan, 1.0f}, 0},
        {{0.0f, 0.0f, 3.0f}, glm::quat(nan, 0.0f, 0.0f, 0.0f), {1.0f, 1.0f, 1.0f}, 0},
        {{0.0f, 0.0f, 10.0f}, identity, {2.0f, 2.0f, 2.0f}, 0}, // the eye is inside
    };
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(1.0));
    EXPECT_EQ(indexOf(firstEllipsoidHit(ellipsoids, {}, camera, 100.0, 50.0)),
              std::optional<std::size_t>(0));
}
