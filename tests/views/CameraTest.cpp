#include "views/Camera.h"

#include "model/data/Box.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <optional>
#include <vector>

using coalesce::model::Box;
using coalesce::views::Camera;
using coalesce::views::CameraState;
using coalesce::views::Projection;
using coalesce::views::ViewPreset;

namespace {

constexpr double kPi = std::numbers::pi;

std::vector<glm::dvec3> triclinicCorners() {
    const Box box(glm::dvec3(-3.0, 2.0, 5.0),
                  glm::dmat3(glm::dvec3(20.0, 0.0, 0.0), glm::dvec3(6.0, 12.0, 0.0),
                             glm::dvec3(-4.0, 3.0, 30.0)),
                  {true, true, false});
    const auto corners = box.corners();
    return {corners.begin(), corners.end()};
}

// Camera looking down −z at the origin from distance 10 with a 90° vertical field of
// view on a 200 × 100 viewport: 5 pixels per unit on the target plane.
Camera topDownCamera(Projection projection) {
    Camera camera;
    CameraState state;
    state.target = glm::dvec3(0.0);
    state.distance = 10.0;
    state.fovY = kPi / 2.0;
    state.projection = projection;
    camera.setState(state);
    camera.setPreset(ViewPreset::AlongMinusZ);
    camera.setViewport(200, 100);
    camera.setSceneBounds(glm::dvec3(-20.0), glm::dvec3(20.0, 20.0, 8.0));
    return camera;
}

void expectNear(const glm::dvec3& actual, const glm::dvec3& expected, double tolerance) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

void expectInsideView(const Camera& camera, const std::vector<glm::dvec3>& points) {
    for (const auto& p : points) {
        const glm::dvec3 s = camera.project(p);
        EXPECT_GE(s.x, 0.0);
        EXPECT_LE(s.x, camera.viewportWidth());
        EXPECT_GE(s.y, 0.0);
        EXPECT_LE(s.y, camera.viewportHeight());
        EXPECT_GT(s.z, 0.0);
        EXPECT_LT(s.z, 1.0);
    }
}

} // namespace

TEST(CameraTest, FitPutsAllBoxCornersInsideThePerspectiveView) {
    const auto corners = triclinicCorners();
    for (const auto& [width, height] : {std::pair{800, 600}, {300, 900}, {1600, 200}})
        for (const double yaw : {0.0, 0.7, 2.5, -1.9})
            for (const double pitch : {0.0, 0.4, -1.2, kPi / 2.0}) {
                SCOPED_TRACE(testing::Message()
                             << width << "x" << height << " yaw " << yaw << " pitch " << pitch);
                Camera camera;
                camera.setViewport(width, height);
                camera.setSceneBounds(corners[0], corners[7]);
                camera.orbit(yaw - camera.state().yaw, pitch - camera.state().pitch);
                camera.fit(corners);
                expectInsideView(camera, corners);
            }
}

TEST(CameraTest, FitPutsAllBoxCornersInsideTheOrthographicView) {
    const auto corners = triclinicCorners();
    for (const auto& [width, height] : {std::pair{800, 600}, {300, 900}})
        for (const double yaw : {0.3, 2.0}) {
            Camera camera;
            camera.setProjection(Projection::Orthographic);
            camera.setViewport(width, height);
            camera.setSceneBounds(corners[0], corners[7]);
            camera.orbit(yaw, 0.2);
            camera.fit(corners);
            expectInsideView(camera, corners);
        }
}

TEST(CameraTest, FitIsTightOnAtLeastOneSide) {
    // The margin is 5 %: some corner must come close to an edge, or the fit wastes space.
    const auto corners = triclinicCorners();
    Camera camera;
    camera.setViewport(800, 600);
    camera.setSceneBounds(corners[0], corners[7]);
    camera.fit(corners);
    double closest = 1e9;
    for (const auto& p : corners) {
        const glm::dvec3 s = camera.project(p);
        closest = std::min({closest, s.x, 800.0 - s.x, s.y, 600.0 - s.y});
    }
    EXPECT_LT(closest, 0.1 * 600.0);
}

TEST(CameraTest, OrbitKeepsTheDistanceToTheTarget) {
    Camera camera;
    CameraState state;
    state.target = glm::dvec3(1.0, -2.0, 3.0);
    state.distance = 7.5;
    camera.setState(state);
    for (int step = 0; step < 20; ++step) {
        camera.orbit(0.37, 0.23 * (step % 3 - 1));
        EXPECT_NEAR(glm::length(camera.eye() - state.target), 7.5, 1e-12);
        EXPECT_EQ(camera.state().target, state.target);
    }
}

TEST(CameraTest, OrbitClampsThePitchAtTheZenith) {
    Camera camera;
    camera.orbit(0.0, 10.0);
    EXPECT_DOUBLE_EQ(camera.state().pitch, kPi / 2.0);
    expectNear(camera.forward(), glm::dvec3(0.0, 0.0, -1.0), 1e-12);
    // The screen axes stay defined when looking straight down.
    EXPECT_NEAR(glm::length(camera.right()), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(camera.up()), 1.0, 1e-12);
}

TEST(CameraTest, PerspectiveProjectsAKnownPointByItsDepth) {
    const Camera camera = topDownCamera(Projection::Perspective);
    // On the target plane (depth 10): 5 px per unit from the centre (100, 50), y down.
    expectNear(camera.project({2.0, 1.0, 0.0}), {110.0, 45.0, camera.project({2, 1, 0}).z}, 1e-9);
    // Twice as close to the eye: twice the offset.
    const glm::dvec3 nearer = camera.project({2.0, 1.0, 5.0});
    EXPECT_NEAR(nearer.x, 120.0, 1e-9);
    EXPECT_NEAR(nearer.y, 40.0, 1e-9);
    EXPECT_LT(nearer.z, camera.project({2.0, 1.0, 0.0}).z);
}

TEST(CameraTest, OrthographicProjectionDoesNotDependOnDepth) {
    const Camera camera = topDownCamera(Projection::Orthographic);
    for (const double z : {-15.0, 0.0, 5.0}) {
        const glm::dvec3 s = camera.project({2.0, 1.0, z});
        EXPECT_NEAR(s.x, 110.0, 1e-9);
        EXPECT_NEAR(s.y, 45.0, 1e-9);
        EXPECT_GT(s.z, 0.0);
        EXPECT_LT(s.z, 1.0);
    }
    EXPECT_LT(camera.project({0, 0, 5.0}).z, camera.project({0, 0, -15.0}).z);
}

TEST(CameraTest, SwitchingProjectionKeepsTheScaleAtTheTarget) {
    Camera camera = topDownCamera(Projection::Perspective);
    const glm::dvec3 before = camera.project({3.0, -2.0, 0.0});
    camera.setProjection(Projection::Orthographic);
    expectNear(glm::dvec3(glm::dvec2(camera.project({3.0, -2.0, 0.0})), 0.0),
               glm::dvec3(glm::dvec2(before), 0.0), 1e-9);
}

TEST(CameraTest, PanMovesTheTargetPlaneWithTheCursor) {
    for (const auto projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = topDownCamera(projection);
        camera.orbit(0.4, -0.3);
        const glm::dvec3 point = camera.state().target + 2.0 * camera.right();
        const glm::dvec3 before = camera.project(point);
        camera.pan(12.0, -7.0);
        const glm::dvec3 after = camera.project(point);
        EXPECT_NEAR(after.x - before.x, 12.0, 1e-9);
        EXPECT_NEAR(after.y - before.y, -7.0, 1e-9);
    }
}

TEST(CameraTest, ZoomKeepsThePointUnderTheCursorInPlace) {
    for (const auto projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = topDownCamera(projection);
        const glm::dvec3 point{6.0, -4.0, 0.0}; // on the target plane
        const glm::dvec3 cursor = camera.project(point);
        const double distance = camera.state().distance;
        camera.zoom(0.5, cursor.x, cursor.y);
        EXPECT_DOUBLE_EQ(camera.state().distance, 0.5 * distance);
        const glm::dvec3 after = camera.project(point);
        EXPECT_NEAR(after.x, cursor.x, 1e-9);
        EXPECT_NEAR(after.y, cursor.y, 1e-9);
        // Other points move away from the cursor: the scene got bigger.
        const glm::dvec3 centre = camera.project({0.0, 0.0, 0.0});
        EXPECT_GT(std::abs(centre.x - cursor.x), 30.0 - 1e-9);
    }
}

TEST(CameraTest, ZoomIgnoresNonPositiveFactors) {
    Camera camera = topDownCamera(Projection::Perspective);
    const CameraState before = camera.state();
    camera.zoom(0.0, 10.0, 10.0);
    camera.zoom(-2.0, 10.0, 10.0);
    camera.zoom(std::nan(""), 10.0, 10.0);
    EXPECT_EQ(camera.state(), before);
}

TEST(CameraTest, PresetsLookAlongTheirAxes) {
    const std::pair<ViewPreset, glm::dvec3> cases[] = {
        {ViewPreset::AlongPlusX, {1, 0, 0}}, {ViewPreset::AlongMinusX, {-1, 0, 0}},
        {ViewPreset::AlongPlusY, {0, 1, 0}}, {ViewPreset::AlongMinusY, {0, -1, 0}},
        {ViewPreset::AlongPlusZ, {0, 0, 1}}, {ViewPreset::AlongMinusZ, {0, 0, -1}},
    };
    for (const auto& [preset, axis] : cases) {
        Camera camera;
        camera.setPreset(preset);
        expectNear(camera.forward(), axis, 1e-12);
        // A right-handed, orthonormal screen frame: right × up = towards the viewer.
        expectNear(glm::cross(camera.right(), camera.up()), -axis, 1e-12);
    }
    Camera top;
    top.setPreset(ViewPreset::AlongMinusZ);
    expectNear(top.right(), {1, 0, 0}, 1e-12); // the xy plane as drawn on paper
    expectNear(top.up(), {0, 1, 0}, 1e-12);
}

TEST(CameraTest, NearAndFarPlanesEncloseTheSceneBounds) {
    const auto corners = triclinicCorners();
    for (const auto projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera;
        camera.setProjection(projection);
        camera.setViewport(640, 480);
        glm::dvec3 low = corners[0], high = corners[0];
        for (const auto& c : corners) {
            low = glm::min(low, c);
            high = glm::max(high, c);
        }
        camera.setSceneBounds(low, high);
        camera.fit(corners);
        EXPECT_LT(camera.nearPlane(), camera.farPlane());
        for (const auto& c : corners) {
            const double depth = glm::dot(c - camera.eye(), camera.forward());
            EXPECT_GT(depth, camera.nearPlane());
            EXPECT_LT(depth, camera.farPlane());
        }
    }
}

TEST(CameraTest, EyeInsideTheSceneKeepsAPositiveNearPlane) {
    Camera camera;
    CameraState state;
    state.distance = 1.0;
    camera.setState(state);
    camera.setSceneBounds(glm::dvec3(-100.0), glm::dvec3(100.0));
    EXPECT_GT(camera.nearPlane(), 0.0);
    EXPECT_GE(camera.nearPlane(), 1e-3 * camera.farPlane() * (1.0 - 1e-12));
}

TEST(CameraTest, FittingNothingLeavesTheCameraAlone) {
    Camera camera = topDownCamera(Projection::Perspective);
    const CameraState before = camera.state();
    camera.fit({});
    EXPECT_EQ(camera.state(), before);
}

TEST(CameraTest, SetStateClampsInvalidValues) {
    Camera camera;
    CameraState state;
    state.pitch = 3.0;
    state.distance = -5.0;
    state.fovY = 0.0;
    camera.setState(state);
    EXPECT_DOUBLE_EQ(camera.state().pitch, kPi / 2.0);
    EXPECT_GT(camera.state().distance, 0.0);
    EXPECT_GT(camera.state().fovY, 0.0);
}

// Every point on the ray through a pixel projects back onto that pixel, in both projections.
TEST(CameraTest, TheRayThroughAPixelProjectsBackOntoIt) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera;
        camera.setViewport(640, 480);
        camera.setSceneBounds(glm::dvec3(-5.0), glm::dvec3(5.0));
        CameraState state;
        state.target = {1.0, 2.0, 3.0};
        state.distance = 20.0;
        state.projection = projection;
        camera.setState(state);
        for (const glm::dvec2 pixel :
             {glm::dvec2(320.0, 240.0), glm::dvec2(10.5, 470.25), glm::dvec2(600.0, 33.0)}) {
            const Camera::Ray ray = camera.rayThrough(pixel.x, pixel.y);
            EXPECT_NEAR(glm::length(ray.direction), 1.0, 1e-12);
            for (const double t : {5.0, 20.0, 30.0}) {
                const glm::dvec3 s = camera.project(ray.origin + t * ray.direction);
                EXPECT_NEAR(s.x, pixel.x, 1e-6);
                EXPECT_NEAR(s.y, pixel.y, 1e-6);
            }
        }
    }
}

namespace {

// Where `world` lands in the pixels of a target of the tile's size rendered with `matrix`.
glm::dvec3 projectIntoTile(const Camera& camera, const glm::dmat4& matrix,
                           const coalesce::views::PixelRect& tile, const glm::dvec3& world) {
    const glm::dvec4 clip = matrix * camera.viewMatrix() * glm::dvec4(world, 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * tile.width, (1.0 - ndc.y) * 0.5 * tile.height,
            (ndc.z + 1.0) * 0.5};
}

} // namespace

TEST(CameraTile, EveryPointLandsInTheTileWhereTheWholeViewportShowsIt) {
    using coalesce::views::PixelRect;
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = topDownCamera(projection);
        const PixelRect tile{120, 30, 50, 40}; // right of centre, above the middle
        const glm::dmat4 matrix = camera.tileProjectionMatrix(tile);
        for (const glm::dvec3 world : {glm::dvec3(5.0, 1.0, 0.0), glm::dvec3(12.0, -3.0, 4.0),
                                       glm::dvec3(-7.0, 2.0, -6.0)}) {
            const glm::dvec3 whole = camera.project(world);
            const glm::dvec3 inTile = projectIntoTile(camera, matrix, tile, world);
            expectNear(inTile + glm::dvec3(tile.x, tile.y, 0.0), whole, 1e-9);
        }
    }
}

TEST(CameraTile, AWholeViewportTileIsThePlainProjection) {
    for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
        Camera camera = topDownCamera(projection);
        const glm::dmat4 whole = camera.projectionMatrix();
        const glm::dmat4 tile = camera.tileProjectionMatrix({0, 0, 200, 100});
        for (int column = 0; column < 4; ++column)
            for (int row = 0; row < 4; ++row)
                EXPECT_NEAR(tile[column][row], whole[column][row], 1e-12);
    }
}

TEST(CameraTile, APerspectiveTileIsTheOffCentreFrustumOfItsPixels) {
    Camera camera = topDownCamera(Projection::Perspective); // 90°: tan = 1, 200 × 100 pixels
    const double n = camera.nearPlane(), f = camera.farPlane();
    // Pixels 150..200 × 0..25 (top right): x from 0.5 to 1 of the half width, y from 0.5 to 1.
    const glm::dmat4 expected = glm::frustum(n, 2.0 * n, 0.5 * n, n, n, f);
    const glm::dmat4 tile = camera.tileProjectionMatrix({150, 0, 50, 25});
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(tile[column][row], expected[column][row], 1e-9) << column << "," << row;
    EXPECT_NE(tile[2][0], 0.0); // the off-centre terms the sphere shaders read
    EXPECT_NE(tile[2][1], 0.0);
}

TEST(CameraTile, SetTileChangesOnlyWhatIsRendered) {
    Camera camera = topDownCamera(Projection::Perspective);
    const glm::dvec3 world(3.0, 4.0, 1.0);
    const glm::dvec3 before = camera.project(world);
    const double pixel = camera.worldPerPixelAtTarget();
    EXPECT_EQ(camera.renderedRect(), (coalesce::views::PixelRect{0, 0, 200, 100}));

    const coalesce::views::PixelRect tile{40, 20, 60, 30};
    camera.setTile(tile);
    EXPECT_EQ(camera.renderedRect(), tile);
    EXPECT_EQ(camera.projectionMatrix(), camera.tileProjectionMatrix(tile));
    expectNear(camera.project(world), before, 1e-12); // still whole-viewport pixels
    EXPECT_EQ(camera.worldPerPixelAtTarget(), pixel);
    EXPECT_EQ(camera.viewportWidth(), 200);

    camera.setTile(std::nullopt);
    EXPECT_EQ(camera.renderedRect(), (coalesce::views::PixelRect{0, 0, 200, 100}));
}
