// Deferred shading with image-space normals in the ParticleView (xvfb-run, Mesa llvmpipe):
// sub-pixel spheres take the normal of the surface they form, large ones keep their own,
// depth is written for what is drawn later, and it works with occlusion culling, at reduced
// resolution while moving and in image tiles that join without seams. Any GL debug error fails the
// test. Set COALESCE_SCREENSHOT_DIR to keep every grabbed image.

#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QMouseEvent>
#include <QTest>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

using namespace coalesce;
using views::ParticleView;
using views::Projection;

namespace {

constexpr int kWidth = tests::kViewWidth;
constexpr int kHeight = tests::kViewHeight;

// One light grey type, so that grey levels measure the shading.
model::ParticleTypes greyType(double radius) {
    model::ParticleTypes types;
    types.set(types.ensure("W"), {"W", radius, glm::vec3(0.8f), 1.0});
    return types;
}

std::shared_ptr<const model::ParticleFrame> frameOf(const std::vector<glm::dvec3>& positions,
                                                    model::Box box = {}) {
    auto frame = std::make_shared<model::ParticleFrame>();
    frame->box = box;
    frame->typeNames = {"W"};
    for (std::size_t i = 0; i < positions.size(); ++i) {
        frame->ids.push_back(static_cast<std::int64_t>(i + 1));
        frame->positions.push_back(positions[i]);
        frame->typeIndices.push_back(0);
    }
    frame->validate("test frame");
    return frame;
}

// Looking down −z at `target`, orthographic: screen x = world x, screen y = world y.
views::CameraState topDown(glm::dvec3 target, double distance) {
    views::CameraState state;
    state.target = target;
    state.distance = distance;
    state.yaw = std::numbers::pi / 2.0;
    state.pitch = std::numbers::pi / 2.0;
    state.projection = Projection::Orthographic;
    return state;
}

// Centres of spheres of radius 0.5 at random in a slab `side` wide and `depth` deep below
// the plane z = 0, as densely as in a liquid (45 % of the volume filled), the slab tilted by
// `tilt` about the x axis.
std::vector<glm::dvec3> tiltedSlab(double side, double depth, double tilt) {
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> across(-0.5 * side, 0.5 * side), down(-depth, 0.0);
    const double c = std::cos(tilt), s = std::sin(tilt);
    std::vector<glm::dvec3> positions(std::size_t(0.86 * side * side * depth));
    for (glm::dvec3& p : positions) {
        const glm::dvec3 local(across(random), across(random), down(random));
        p = {local.x, c * local.y - s * local.z, s * local.y + c * local.z};
    }
    return positions;
}

// Mean grey level and mean grey step between neighbouring pixels over a square of `half`
// pixels either side of the view's centre.
struct Texture {
    double mean = 0.0;
    double roughness = 0.0;
};
Texture textureAtCentre(const QImage& image, int half) {
    Texture t;
    int n = 0;
    for (int y = kHeight / 2 - half; y < kHeight / 2 + half; ++y)
        for (int x = kWidth / 2 - half; x < kWidth / 2 + half; ++x) {
            const int g = qGray(image.pixel(x, y));
            t.mean += g;
            t.roughness += std::abs(qGray(image.pixel(x + 1, y)) - g) +
                           std::abs(qGray(image.pixel(x, y + 1)) - g);
            ++n;
        }
    t.mean /= n;
    t.roughness /= 2.0 * n;
    return t;
}

} // namespace

class ImageSpaceNormalsTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT

public:
    ImageSpaceNormalsTest() : tests::ParticleViewFixture(QStringLiteral("normals-")) {}

private:
    // The spheres of radius 0.5 at an orthographic scale of 1.4 world units per pixel: 0.7
    // pixels across.
    void showTinySpheres(const std::vector<glm::dvec3>& positions) {
        view().setParticleTypes(greyType(0.5));
        view().setFrame(frameOf(positions));
        view().setShowLegend(false);
        view().setShowAxes(false);
        view().setCameraState(topDown(
            {0.0, 0.0, 0.0}, 1.4 * kHeight / (2.0 * std::tan(0.5 * views::CameraState{}.fovY))));
    }

    // A random block of spheres a few pixels across, occluding one another, as in the
    // culling tests.
    void showDenseBlock() {
        std::vector<glm::dvec3> positions;
        std::mt19937_64 random(3);
        std::uniform_real_distribution<double> coordinate(0.0, 30.0);
        for (int i = 0; i < 60000; ++i)
            positions.push_back({coordinate(random), coordinate(random), coordinate(random)});
        view().setParticleTypes(greyType(0.6));
        view().setFrame(frameOf(positions));
        view().setShowLegend(false);
        view().resize(240, 180);
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void isOffByDefault() { QVERIFY(!view().imageSpaceNormals()); }

    // Face-on, the block's front is flat: its glyph normals of sub-pixel spheres change
    // entirely from pixel to pixel, the image-space normals hardly.
    void aDenseBlockOfSubPixelSpheresSeenFaceOnLooksFlat() {
        showTinySpheres(tiltedSlab(120.0, 10.0, 0.0));
        const Texture glyph = textureAtCentre(grab(QStringLiteral("off")), 30);
        view().setImageSpaceNormals(true);
        const Texture image = textureAtCentre(grab(QStringLiteral("on")), 30);
        qInfo("grey step between neighbours: %.2f with glyph normals, %.2f image-space",
              glyph.roughness, image.roughness);
        QVERIFY2(glyph.roughness > 10.0, "the glyph normals should be noise here");
        QVERIFY(image.roughness < 0.25 * glyph.roughness);
    }

    // The plane's brightness is that of a large sphere's surface where its normal is the
    // plane's: both shaded with the same normal by the same light.
    void aTiltedPlaneOfSubPixelSpheresIsShadedByItsTilt_data() {
        QTest::addColumn<double>("tilt");
        QTest::newRow("face-on") << 0.0;
        QTest::newRow("40 degrees") << 40.0;
        QTest::newRow("-60 degrees") << -60.0;
    }
    void aTiltedPlaneOfSubPixelSpheresIsShadedByItsTilt() {
        QFETCH(double, tilt);
        const double radians = tilt * std::numbers::pi / 180.0;
        showTinySpheres(tiltedSlab(140.0, 8.0, radians));
        view().setImageSpaceNormals(true);
        const Texture plane = textureAtCentre(grab(QStringLiteral("plane")), 12);

        // A sphere so large that its normal stays within a degree of the plane's over the
        // square measured, touching the plane's front at the view's centre.
        constexpr double kRadius = 5000.0;
        const glm::dvec3 normal(0.0, -std::sin(radians), std::cos(radians));
        view().setParticleTypes(greyType(kRadius));
        view().setFrame(frameOf({-kRadius * normal}));
        const Texture sphere = textureAtCentre(grab(QStringLiteral("sphere")), 12);
        qInfo("tilt %.0f°: plane grey %.1f (step %.2f), large sphere %.1f", tilt, plane.mean,
              plane.roughness, sphere.mean);
        QVERIFY(std::abs(plane.mean - sphere.mean) < 6.0);
    }

    // Confidence 1: the glyph normals as they are, so the same shading inside the silhouette
    // (whose multisampled rim only the forward path has).
    void aLargeSphereLooksAsWithoutImageSpaceNormals_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void aLargeSphereLooksAsWithoutImageSpaceNormals() {
        QFETCH(Projection, projection);
        view().setParticleTypes(greyType(4.0));
        view().setFrame(frameOf({{0.0, 0.0, 0.0}}));
        view().setShowLegend(false);
        views::CameraState state = topDown({0.0, 0.0, 0.0}, 30.0);
        state.projection = projection;
        view().setCameraState(state);
        const QImage forward = grab(QStringLiteral("off"));
        view().setImageSpaceNormals(true);
        const QImage deferred = grab(QStringLiteral("on"));
        const glm::dvec3 centre = view().camera().project({0.0, 0.0, 0.0});
        const double radius =
            glm::length(glm::dvec2(view().camera().project({4.0, 0.0, 0.0}) - centre));
        QVERIFY(radius > 40.0);
        int inside = 0, largest = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                if (glm::length(glm::dvec2(x + 0.5, y + 0.5) - glm::dvec2(centre)) > radius - 2.0)
                    continue;
                ++inside;
                const QRgb a = forward.pixel(x, y), b = deferred.pixel(x, y);
                largest =
                    std::max({largest, std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b))});
            }
        QVERIFY(inside > 5000);
        QVERIFY2(largest <= 2, qPrintable(QStringLiteral("differ by up to %1").arg(largest)));
    }

    // The lighting pass writes the spheres' depth: box lines drawn after them hide behind a
    // sphere and show beside it.
    void whatIsDrawnLaterHidesBehindTheSpheres() {
        view().setParticleTypes(greyType(3.0));
        // Periodic along x: the lines along x are red.
        view().setFrame(frameOf(
            {{0.0, 0.0, 0.0}}, model::Box(glm::dvec3(-10.0, 0.0, -10.0),
                                          glm::dmat3(20.0, 0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 5.0),
                                          {true, false, false})));
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 40.0));
        view().setImageSpaceNormals(true);
        const QImage image = grab();
        const auto at = [&](const glm::dvec3& world) {
            const glm::dvec3 s = view().camera().project(world);
            return image.pixel(int(s.x), int(s.y));
        };
        const auto reddish = [](QRgb p) { return qRed(p) > qGreen(p) + 40; };
        // The box's lines along x at y = 0 lie at z = −10 and −5, behind the sphere's centre.
        QVERIFY(reddish(at({6.0, 0.0, 0.0})) || reddish(at({6.0, 0.05, 0.0})) ||
                reddish(at({6.0, -0.05, 0.0})));
        for (const double y : {-0.05, 0.0, 0.05})
            QVERIFY2(!reddish(at({0.0, y, 0.0})), "a line behind the sphere shows through it");
    }

    // Culling leaves the G-buffer as it is, so the image too.
    void occlusionCullingDrawsTheSameImage() {
        showDenseBlock();
        view().setImageSpaceNormals(true);
        view().setOcclusionCulling(false);
        grab(); // learns the viewport and fits the camera
        views::CameraState state = view().cameraState();
        for (int step = 0; step < 2; ++step) {
            state.yaw += 0.2;
            view().setCameraState(state);
            view().setOcclusionCulling(false);
            const QImage off = grab(QStringLiteral("off-%1").arg(step));
            view().setOcclusionCulling(true);
            const QImage on = grab(QStringLiteral("on-%1").arg(step));
            QVERIFY(view().renderStatistics().cellsDrawn < view().renderStatistics().cells);
            QCOMPARE(on, off);
        }
    }

    // While moving the G-buffer has the reduced resolution; the refined frame is the still one.
    void movingDrawsAtReducedResolutionThenRefines() {
        showDenseBlock();
        view().setImageSpaceNormals(true);
        view().setFrameBudget(1.0); // far below what any frame takes here
        grab();
        const QPoint centre(120, 90);
        QTest::mousePress(&view(), Qt::LeftButton, {}, centre);
        for (int step = 1; step <= 4; ++step) {
            const QPointF to(centre + QPoint(4 * step, 0));
            QMouseEvent move(QEvent::MouseMove, to, view().mapToGlobal(to), Qt::NoButton,
                             Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&view(), &move);
            grab(QStringLiteral("moving-%1").arg(step));
        }
        QTest::mouseRelease(&view(), Qt::LeftButton, {}, centre + QPoint(16, 0));
        QVERIFY(view().lastDetail().pixelScale > 1.0);
        const QImage reduced = view().grabFramebuffer();
        QVERIFY(reduced.pixel(120, 90) != view().backgroundColour().rgb());

        QTRY_VERIFY_WITH_TIMEOUT(!view().moving(), 5000);
        const QImage refined = grab(QStringLiteral("refined"));
        const views::CameraState state = view().cameraState();
        view().setFrameBudget(0.0);
        view().setCameraState(state);
        QCOMPARE(grab(), refined);
    }

    // The G-buffer's border gives the pixels along a tile's edge their neighbours in the
    // next tile: the tiles join without seams.
    void aTiledImageEqualsTheUntiledOne() {
        showDenseBlock();
        view().setImageSpaceNormals(true);
        grab();
        views::ImageRequest request;
        request.width = 240;
        request.height = 180;
        const QImage whole = view().renderImage(request);
        request.maxTileSide = 64; // 4 × 3 tiles
        const QImage tiled = view().renderImage(request);
        QCOMPARE(tiled.size(), whole.size());
        // Sub-frusta give each pixel the same ray up to float rounding (see ParticleViewTest),
        // which may tip the choice between a central and a one-sided difference in a pixel
        // here and there; a seam would differ along whole tile edges.
        int covered = 0, differing = 0;
        const QRgb background = whole.pixel(0, 0);
        for (int y = 0; y < whole.height(); ++y)
            for (int x = 0; x < whole.width(); ++x) {
                const QRgb a = whole.pixel(x, y), b = tiled.pixel(x, y);
                covered += a != background;
                differing += std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                       std::abs(qBlue(a) - qBlue(b))}) > 2;
            }
        QVERIFY(covered > whole.width() * whole.height() / 4);
        QVERIFY2(differing < covered / 500,
                 qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(differing).arg(covered)));
    }
};

QTEST_MAIN(ImageSpaceNormalsTest)
#include "ImageSpaceNormalsTest.moc"
