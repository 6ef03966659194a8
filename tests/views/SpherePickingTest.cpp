#include "views/SpherePicking.h"

#include <chrono>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

using coalesce::views::Camera;
using coalesce::views::CameraState;
using coalesce::views::firstSphereHit;
using coalesce::views::Projection;
using coalesce::views::spheresCentredIn;

namespace {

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

// Brute force: walks the ray in small steps between the near and the far plane and returns
// the first sphere that contains a step's point.
std::optional<std::size_t> marchedHit(const RandomScene& scene, double x, double y) {
    const Camera& camera = scene.camera;
    const Camera::Ray ray = camera.rayThrough(x, y);
    const double cosine = glm::dot(ray.direction, camera.forward());
    const double originDepth = glm::dot(ray.origin - camera.eye(), camera.forward());
    const double first = (camera.nearPlane() - originDepth) / cosine;
    const double last = (camera.farPlane() - originDepth) / cosine;
    constexpr double kStep = 2e-3;
    for (double t = first; t <= last; t += kStep) {
        const glm::dvec3 p = ray.origin + t * ray.direction - scene.offset;
        for (std::size_t i = 0; i < scene.spheres.size(); ++i) {
            const glm::vec4& s = scene.spheres[i];
            if (glm::length(p - glm::dvec3(s)) < double(s.w))
                return i;
        }
    }
    return std::nullopt;
}

} // namespace

TEST(SpherePickingTest, TheFirstSphereAlongTheRayAgreesWithMarchingIt) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        const RandomScene scene(projection, 7);
        int hits = 0, misses = 0;
        for (double y = 2.5; y < 120.0; y += 15.0)
            for (double x = 2.5; x < 160.0; x += 16.0) {
                const auto expected = marchedHit(scene, x, y);
                EXPECT_EQ(firstSphereHit(scene.spheres, scene.offset, scene.camera, x, y), expected)
                    << "pixel " << x << ", " << y;
                ++(expected ? hits : misses);
            }
        // Both outcomes occur, so the comparison says something.
        EXPECT_GT(hits, 20);
        EXPECT_GT(misses, 5);
    }
}

TEST(SpherePickingTest, TheNearerOfTwoOverlappingSpheresWins) {
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 3.0f, 1.0f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-2.0), glm::dvec3(4.0));
    EXPECT_EQ(firstSphereHit(spheres, {}, camera, 100.0, 50.0), std::optional<std::size_t>(1));
    // Beside both silhouettes nothing is hit.
    EXPECT_EQ(firstSphereHit(spheres, {}, camera, 5.0, 5.0), std::nullopt);
}

TEST(SpherePickingTest, HiddenAndNonFiniteSpheresAreNeverHit) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 0.0f, 1.0f},
                                         {0.0f, 0.0f, 3.0f, 0.0f}, // hidden vapour
                                         {nan, 0.0f, 2.0f, 1.0f},
                                         {0.0f, 0.0f, 2.0f, nan}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-2.0), glm::dvec3(4.0));
    EXPECT_EQ(firstSphereHit(spheres, {}, camera, 100.0, 50.0), std::optional<std::size_t>(0));
    EXPECT_EQ(spheresCentredIn(spheres, {}, camera, {0.0, 0.0}, {200.0, 100.0}),
              std::vector<std::size_t>{0});
}

TEST(SpherePickingTest, ASphereEnteredInFrontOfTheNearPlaneIsNotHit) {
    // The eye at z = 10 sits inside the first sphere; the shader shows the one behind it.
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 10.0f, 2.0f}, {0.0f, 0.0f, 0.0f, 1.0f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(1.0));
    EXPECT_EQ(firstSphereHit(spheres, {}, camera, 100.0, 50.0), std::optional<std::size_t>(1));
}

TEST(SpherePickingTest, BoxSelectionTakesTheCentresInsideTheRectangle) {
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

TEST(SpherePickingTest, BoxSelectionLeavesOutCentresBehindTheEye) {
    // Mirrored through the eye, the sphere at z = 20 would project onto the view's centre.
    const std::vector<glm::vec4> spheres{{0.0f, 0.0f, 20.0f, 0.5f}, {0.0f, 0.0f, 0.0f, 0.5f}};
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 10.0, Projection::Perspective,
                                        glm::dvec3(-1.0), glm::dvec3(1.0));
    EXPECT_EQ(spheresCentredIn(spheres, {}, camera, {90.0, 40.0}, {110.0, 60.0}),
              std::vector<std::size_t>{1});
}

TEST(SpherePickingTest, AMillionSpheresArePickedInOnePass) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> position(-50.0f, 50.0f);
    std::vector<glm::vec4> spheres;
    spheres.reserve(1'000'000);
    for (int i = 0; i < 999'999; ++i)
        spheres.emplace_back(position(random), position(random), position(random) - 60.0f, 0.5f);
    spheres.emplace_back(0.0f, 0.0f, 0.0f, 0.5f); // the nearest, under the centre pixel
    const Camera camera = topDownCamera({0.0, 0.0, 0.0}, 150.0, Projection::Perspective,
                                        glm::dvec3(-50.0, -50.0, -110.0), glm::dvec3(50.0));
    const auto start = std::chrono::steady_clock::now();
    const auto hit = firstSphereHit(spheres, {}, camera, 100.0, 50.0);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(hit, std::optional<std::size_t>(spheres.size() - 1));
    std::printf("picking 10^6 spheres: %.1f ms\n", ms);
    RecordProperty("milliseconds", std::to_string(ms));
    EXPECT_LT(ms, 1000.0); // one click; 3.5 ms measured in a Release build (idle cores)
}
