// Renders the ParticleView headless (xvfb-run, Mesa llvmpipe: OpenGL 4.5 core) and checks
// the pixels against the Camera's projection: spheres where they project, background
// elsewhere, true depth in overlaps, colour-map colours, the box outline, cluster ellipsoids
// and velocity arrows. Any GL debug error fails the test. Set COALESCE_SCREENSHOT_DIR to keep
// every grabbed image.

#include "views/ParticleView.h"

#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"
#include "tests/support/HandBuiltClusterRun.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/AxesGizmo.h"
#include "views/ColourMap.h"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSignalSpy>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

using namespace coalesce;
using views::AntiAliasing;
using views::Colouring;
using views::ColourMap;
using views::ParticleView;
using views::Projection;

namespace {

constexpr int kWidth = tests::kViewWidth;
constexpr int kHeight = tests::kViewHeight;
using tests::kBlue;
using tests::kRed;
using tests::redAndBlueTypes;

struct Sphere {
    glm::dvec3 position;
    std::uint32_t type; // 0 red, 1 blue
};

std::shared_ptr<const model::ParticleFrame> frameOf(const std::vector<Sphere>& spheres,
                                                    model::Box box = {}) {
    auto frame = std::make_shared<model::ParticleFrame>();
    frame->box = box;
    frame->typeNames = {"R", "B"};
    for (std::size_t i = 0; i < spheres.size(); ++i) {
        frame->ids.push_back(static_cast<std::int64_t>(i + 1));
        frame->positions.push_back(spheres[i].position);
        frame->typeIndices.push_back(spheres[i].type);
    }
    frame->validate("test frame");
    return frame;
}

// Looking down −z at `target`: screen x = world x, screen y = world y.
views::CameraState topDown(glm::dvec3 target, double distance, Projection projection) {
    views::CameraState state;
    state.target = target;
    state.distance = distance;
    state.yaw = std::numbers::pi / 2.0;
    state.pitch = std::numbers::pi / 2.0;
    state.projection = projection;
    return state;
}

// One channel clearly above the other two (a shaded red, green or blue surface).
bool dominated(QRgb pixel, int channel) {
    const int c[3] = {qRed(pixel), qGreen(pixel), qBlue(pixel)};
    for (int i = 0; i < 3; ++i)
        if (i != channel && c[channel] < c[i] * 3 / 2 + 20)
            return false;
    return true;
}
bool isRed(QRgb pixel) {
    return dominated(pixel, 0);
}
bool isBlue(QRgb pixel) {
    return dominated(pixel, 2);
}
bool near(QRgb pixel, const QColor& colour, int tolerance = 3) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}
// Vapour in a cluster colouring: a shaded neutral grey (Colouring::vapourColour()).
bool isGrey(QRgb pixel) {
    const int c[3] = {qRed(pixel), qGreen(pixel), qBlue(pixel)};
    return *std::max_element(c, c + 3) - *std::min_element(c, c + 3) <= 12 && c[0] > 40;
}

QString describe(QRgb pixel) {
    return QStringLiteral("rgb(%1, %2, %3)").arg(qRed(pixel)).arg(qGreen(pixel)).arg(qBlue(pixel));
}

// Channel indices sorted by value, brightest first.
std::array<int, 3> channelOrder(float r, float g, float b) {
    std::array<int, 3> order{0, 1, 2};
    const float v[3] = {r, g, b};
    std::sort(order.begin(), order.end(), [&](int x, int y) { return v[x] > v[y]; });
    return order;
}

} // namespace

class ParticleViewTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT

private:
    QRgb pixelAt(const QImage& image, const glm::dvec3& world, glm::dvec2 shiftPixels = {}) {
        const glm::dvec3 s = view_->camera().project(world);
        const int x = static_cast<int>(std::floor(s.x + shiftPixels.x));
        const int y = static_cast<int>(std::floor(s.y + shiftPixels.y));
        if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) {
            QTest::qFail("pixel outside the image", __FILE__, __LINE__);
            return 0;
        }
        return image.pixel(x, y);
    }

    // The brightest pixel within one pixel of where `world` projects: lines are thin and
    // their anti-aliased fringes mix with the background.
    QRgb brightestNear(const QImage& image, const glm::dvec3& world) {
        const glm::dvec3 s = view_->camera().project(world);
        QRgb best = 0;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = std::clamp(static_cast<int>(s.x) + dx, 0, image.width() - 1);
                const int y = std::clamp(static_cast<int>(s.y) + dy, 0, image.height() - 1);
                const QRgb p = image.pixel(x, y);
                if (qGray(p) > qGray(best))
                    best = p;
            }
        return best;
    }

    // On-screen radius of a sphere at `centre`, from the projection of a point beside it.
    double pixelRadius(const glm::dvec3& centre, double radius) {
        const auto& camera = view_->camera();
        const glm::dvec3 a = camera.project(centre),
                         b = camera.project(centre + radius * camera.right());
        return glm::length(glm::dvec2(b - a));
    }

    // Spheres of radius 1, 4 apart along x, moving at speed 2 along +y, −y and +x (none
    // without `velocities`): each arrow is 3 long (3 radii at the root-mean-square speed), its
    // shaft (radius 0.25) leaves the sphere at 1 and ends at 1.95, where the head (radius
    // 0.55) begins. Orthographic from above, about 19 pixels per unit.
    std::shared_ptr<const model::ParticleFrame> showMovingRow(bool velocities) {
        auto frame = std::make_shared<model::ParticleFrame>(
            *frameOf({{{-4.0, 0.0, 0.0}, 0}, {{0.0, 0.0, 0.0}, 1}, {{4.0, 0.0, 0.0}, 0}}));
        if (velocities)
            frame->velocities = {{0.0, 2.0, 0.0}, {0.0, -2.0, 0.0}, {2.0, 0.0, 0.0}};
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frame);
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 25.0, Projection::Orthographic));
        return frame;
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void contextIsOpenGl45Core() {
        const QSurfaceFormat format = view().context()->format();
        QCOMPARE(format.profile(), QSurfaceFormat::CoreProfile);
        QVERIFY(format.version() >= qMakePair(4, 5));
        QVERIFY(view().glRendererInfo().startsWith(QStringLiteral("OpenGL 4.")));
    }

    void withoutAFrameOnlyTheBackgroundIsDrawn() {
        const QImage image = grab();
        QCOMPARE(image.size(), QSize(kWidth, kHeight));
        for (int y = 0; y < image.height(); y += 7)
            for (int x = 0; x < image.width(); x += 7)
                QVERIFY2(near(image.pixel(x, y), view().backgroundColour()),
                         qPrintable(describe(image.pixel(x, y))));
    }

    void anEmptyFrameWithoutABoxDrawsTheBackground() {
        view().setFrame(frameOf({}));
        const QImage image = grab();
        for (int y = 0; y < image.height(); y += 5)
            for (int x = 0; x < image.width() - 120; x += 5) // left of the legend
                QVERIFY(near(image.pixel(x, y), view().backgroundColour()));
    }

    void spheresAppearWhereTheyProject_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void spheresAppearWhereTheyProject() {
        QFETCH(Projection, projection);
        const std::vector<Sphere> spheres{
            {{-4.0, -2.0, 0.0}, 0}, {{3.0, 2.5, 1.0}, 1}, {{0.5, -3.0, -2.0}, 0}};
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf(spheres));
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 30.0, projection));
        const QImage image = grab();

        for (const Sphere& s : spheres) {
            const bool red = s.type == 0;
            const double r = pixelRadius(s.position, 1.0);
            QVERIFY2(r > 8.0, "spheres too small to test");
            const auto inside = {glm::dvec2(0, 0), glm::dvec2(0.8 * r, 0), glm::dvec2(0, -0.8 * r),
                                 glm::dvec2(-0.55 * r, 0.55 * r)};
            for (const glm::dvec2 shift : inside) {
                const QRgb p = pixelAt(image, s.position, shift);
                QVERIFY2(red ? isRed(p) : isBlue(p), qPrintable(describe(p)));
            }
            // Outside the silhouette, including the corners of its bounding square.
            const auto outside = {glm::dvec2(1.25 * r, 0), glm::dvec2(0, 1.25 * r),
                                  glm::dvec2(0.85 * r, 0.85 * r), glm::dvec2(-0.85 * r, -0.85 * r)};
            for (const glm::dvec2 shift : outside) {
                const QRgb p = pixelAt(image, s.position, shift);
                QVERIFY2(near(p, view().backgroundColour()), qPrintable(describe(p)));
            }
        }
        // Far from every sphere: background.
        QVERIFY(near(pixelAt(image, {0.0, 4.5, 0.0}), view().backgroundColour()));
        QVERIFY(near(pixelAt(image, {-4.0, 3.0, 0.0}), view().backgroundColour()));
    }

    void theNearerSphereWinsWhateverTheDrawingOrder_data() {
        QTest::addColumn<bool>("nearerFirst");
        QTest::newRow("nearer drawn first") << true;
        QTest::newRow("nearer drawn last") << false;
    }
    void theNearerSphereWinsWhateverTheDrawingOrder() {
        QFETCH(bool, nearerFirst);
        const Sphere nearRed{{0.0, 0.0, 3.0}, 0}, farBlue{{1.0, 0.0, -3.0}, 1};
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(nearerFirst ? frameOf({nearRed, farBlue}) : frameOf({farBlue, nearRed}));
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 25.0, Projection::Perspective));
        const QImage image = grab();
        // Where both cover the pixel, red (nearer) wins; beyond red's rim blue shows.
        QVERIFY2(isRed(pixelAt(image, {0.5, 0.0, 3.0})),
                 qPrintable(describe(pixelAt(image, {0.5, 0.0, 3.0}))));
        QVERIFY(isBlue(pixelAt(image, {1.7, 0.0, -3.0})));
    }

    void intersectingSpheresMeetAlongTheirTrueSurfaces() {
        // Red at height 0, blue at 0.5 and 1.2 to the right, radius 1, seen from above
        // (orthographic: vertical rays). Above x = 0.25 red's surface (z = 0.97) is higher
        // than blue's (0.81) although blue's centre is higher; above x = 0.9 blue's is.
        // Impostors with the centre's depth would show blue at both.
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 0}, {{1.2, 0.0, 0.5}, 1}}));
        view().setCameraState(topDown({0.6, 0.0, 0.0}, 12.0, Projection::Orthographic));
        const QImage image = grab();
        const QRgb left = pixelAt(image, {0.25, 0.0, 0.0});
        const QRgb right = pixelAt(image, {0.9, 0.0, 0.0});
        QVERIFY2(isRed(left), qPrintable(describe(left)));
        QVERIFY2(isBlue(right), qPrintable(describe(right)));
        // The seam lies between, where the surfaces cross (x ≈ 0.29 for y = 0).
        const QRgb atSeamRight = pixelAt(image, {0.45, 0.0, 0.0});
        QVERIFY2(isBlue(atSeamRight), qPrintable(describe(atSeamRight)));
    }

    void colourByColumnUsesTheColourMap() {
        auto frame = std::make_shared<model::ParticleFrame>(*frameOf({{{-4.0, 0.0, 0.0}, 0},
                                                                      {{0.0, 0.0, 0.0}, 0},
                                                                      {{4.0, 0.0, 0.0}, 1},
                                                                      {{0.0, 3.5, 0.0}, 1}}));
        const float nan = std::numeric_limits<float>::quiet_NaN();
        frame->columns.push_back({"c_pe", {0.0f, 0.5f, 1.0f, nan}});
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frame);
        QSignalSpy rangeChanged(&view(), &ParticleView::colourRangeChanged);
        view().setColouring(Colouring::byColumn("c_pe", ColourMap::Kind::Viridis));
        QCOMPARE(rangeChanged.count(), 1);
        QCOMPARE(view().colourRange(), std::optional(views::ValueRange{0.0f, 1.0f}));
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 25.0, Projection::Orthographic));
        const QImage image = grab();

        // Shading scales all channels alike (plus white highlights), so each sphere keeps
        // its map colour's channel order: purple, teal, yellow; grey for "no data".
        const ColourMap viridis(ColourMap::Kind::Viridis);
        const float values[3] = {0.0f, 0.5f, 1.0f};
        for (int i = 0; i < 3; ++i) {
            const glm::vec3 expected = viridis.at(values[i]);
            const QRgb p = pixelAt(image, frame->positions[i], {0.0, 0.3 * pixelRadius({}, 1.0)});
            QCOMPARE(channelOrder(qRed(p), qGreen(p), qBlue(p)),
                     channelOrder(expected.r, expected.g, expected.b));
        }
        const QRgb noData = pixelAt(image, frame->positions[3]);
        QVERIFY2(std::abs(qRed(noData) - qGreen(noData)) < 4 &&
                     std::abs(qRed(noData) - qBlue(noData)) < 4,
                 qPrintable(describe(noData)));

        // The same colours given as type colours render the same pixels.
        model::ParticleTypes types;
        const glm::vec3 perType[3] = {viridis.at(0.0f), viridis.at(0.5f), viridis.at(1.0f)};
        auto typed = std::make_shared<model::ParticleFrame>(*frame);
        typed->typeNames = {"t0", "t1", "t2", "t3"};
        typed->typeIndices = {0, 1, 2, 3};
        for (int i = 0; i < 3; ++i)
            types.set(types.ensure(typed->typeNames[i]),
                      {typed->typeNames[i], 1.0, perType[i], 1.0});
        types.set(types.ensure("t3"), {"t3", 1.0, ColourMap::noDataColour(), 1.0});
        view().setColouring(Colouring::byType());
        QCOMPARE(view().colourRange(), std::nullopt);
        view().setParticleTypes(types);
        view().setFrame(typed);
        const QImage byType = grab(QStringLiteral("by-type"));
        for (std::size_t i = 0; i < 4; ++i) {
            const QRgb a = pixelAt(image, frame->positions[i], {0.0, 0.3 * pixelRadius({}, 1.0)});
            const QRgb b = pixelAt(byType, frame->positions[i], {0.0, 0.3 * pixelRadius({}, 1.0)});
            QVERIFY2(near(a, QColor(b), 1),
                     qPrintable(describe(a) + QStringLiteral(" vs ") + describe(b)));
        }
    }

    void legendShowsTheColourBarOrTheTypes() {
        auto frame = std::make_shared<model::ParticleFrame>(
            *frameOf({{{0.0, 0.0, 0.0}, 0}, {{2.0, 0.0, 0.0}, 1}}));
        frame->columns.push_back({"c_ke", {1.0f, 3.0f}});
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frame);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 25.0, Projection::Orthographic));
        // Legend in the top-right corner: a region of the image no sphere reaches.
        const QRect corner(kWidth - 120, 0, 120, 2 * kHeight / 3);
        const auto countMatching = [&](const QImage& image, const glm::vec3& c, int tolerance) {
            int count = 0;
            const QColor colour = QColor::fromRgbF(c.r, c.g, c.b);
            for (int y = corner.top(); y <= corner.bottom(); ++y)
                for (int x = corner.left(); x <= corner.right(); ++x)
                    count += near(image.pixel(x, y), colour, tolerance);
            return count;
        };
        const QImage types = grab(QStringLiteral("types"));
        QVERIFY(countMatching(types, kRed, 4) >= 9);  // a red swatch
        QVERIFY(countMatching(types, kBlue, 4) >= 9); // a blue swatch

        view().setColouring(Colouring::byColumn("c_ke", ColourMap::Kind::Plasma));
        const QImage bar = grab(QStringLiteral("bar"));
        const ColourMap plasma(ColourMap::Kind::Plasma);
        QVERIFY(countMatching(bar, plasma.at(0.0f), 6) >= 5);
        QVERIFY(countMatching(bar, plasma.at(1.0f), 6) >= 5);
        QVERIFY(countMatching(bar, kRed, 4) == 0); // the type swatches are gone

        view().setShowLegend(false);
        const QImage none = grab(QStringLiteral("none"));
        QCOMPARE(countMatching(none, plasma.at(1.0f), 6), 0);
    }

    void boxOutlineIsDrawnAndCanBeHidden() {
        const model::Box box = model::Box::orthogonal(glm::dvec3(0.0), glm::dvec3(10.0, 8.0, 6.0),
                                                      {true, true, false});
        view().setFrame(frameOf({}, box));
        view().setShowLegend(false);
        // Oblique default view, fitted to the box.
        view().fitToData();
        const QImage image = grab();
        const glm::dvec3 alongX{5.0, 0.0, 0.0}, alongY{0.0, 4.0, 0.0}, alongZ{0.0, 0.0, 3.0};
        const QRgb x = pixelAt(image, alongX), y = pixelAt(image, alongY),
                   z = pixelAt(image, alongZ);
        QVERIFY2(isRed(x), qPrintable(describe(x)));            // periodic a: red
        QVERIFY2(dominated(y, 1), qPrintable(describe(y)));     // periodic b: green
        QVERIFY2(!isRed(z) && !isBlue(z) && !dominated(z, 1) && // non-periodic c: grey,
                     !near(z, view().backgroundColour(), 10),   // but visible
                 qPrintable(describe(z)));
        // Inside a face, away from the edges: background.
        QVERIFY(near(pixelAt(image, {5.0, 4.0, 0.0}), view().backgroundColour()));

        view().setShowBox(false);
        const QImage hidden = grab(QStringLiteral("hidden"));
        QVERIFY(near(brightestNear(hidden, alongX), view().backgroundColour()));
    }

    void aTriclinicBoxIsFittedEntirely() {
        const model::Box box(glm::dvec3(-5.0, 0.0, 0.0),
                             glm::dmat3(glm::dvec3(12.0, 0.0, 0.0), glm::dvec3(5.0, 9.0, 0.0),
                                        glm::dvec3(-3.0, 2.0, 7.0)),
                             {true, true, true});
        view().setFrame(frameOf({{box.centre(), 0}}, box));
        const QImage image = grab();
        for (const glm::dvec3& corner : box.corners()) {
            const glm::dvec3 s = view().camera().project(corner);
            QVERIFY(s.x >= 0 && s.x < kWidth && s.y >= 0 && s.y < kHeight);
            // An outline edge leaves the corner: some nearby pixel is not background.
            bool lit = false;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int px = std::clamp(int(s.x) + dx, 0, kWidth - 1);
                    const int py = std::clamp(int(s.y) + dy, 0, kHeight - 1);
                    lit |= !near(image.pixel(px, py), view().backgroundColour(), 12);
                }
            QVERIFY(lit);
        }
    }

    void spheresLargerThanThePointSizeLimitAreDrawnWhole_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void spheresLargerThanThePointSizeLimitAreDrawnWhole() {
        // llvmpipe caps point sprites at 255 px; this sphere is ~330 px across.
        QFETCH(Projection, projection);
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 1}, {{30.0, 0.0, 0.0}, 0}}));
        view().setShowLegend(false);
        const double distance = projection == Projection::Perspective ? 3.0 : 2.9;
        view().setCameraState(topDown({0.0, 0.0, 0.0}, distance, projection));
        const QImage image = grab();
        const double r = pixelRadius({0.0, 0.0, 0.0}, 1.0);
        QVERIFY2(2.0 * r > 300.0, qPrintable(QString::number(2.0 * r)));
        for (const glm::dvec2 shift :
             {glm::dvec2(0, 0), glm::dvec2(-0.9 * r, 0), glm::dvec2(0.9 * r, 0),
              glm::dvec2(0, 0.9 * std::min(r, kHeight / 2.0 - 1))}) {
            const QRgb p = pixelAt(image, {0.0, 0.0, 0.0}, shift);
            QVERIFY2(isBlue(p), qPrintable(describe(p)));
        }
        QVERIFY(near(image.pixel(2, 2), view().backgroundColour())); // corner: outside
    }

    void spheresCutByTheViewBorderStayVisible_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void spheresCutByTheViewBorderStayVisible() {
        // Centres just outside the left and top borders: a point sprite centred there
        // would be clipped away whole; the visible parts must still be drawn.
        QFETCH(Projection, projection);
        view().setParticleTypes(redAndBlueTypes());
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 12.0, projection));
        const double step = view().camera().worldPerPixelAtTarget();
        const glm::dvec3 left{-(kWidth / 2.0 + 8.0) * step, 0.0, 0.0};
        const glm::dvec3 top{0.0, (kHeight / 2.0 + 8.0) * step, 0.0};
        view().setFrame(frameOf({{left, 0}, {top, 1}}));
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 12.0, projection)); // keep, not fit
        const QImage image = grab();
        const double r = pixelRadius(left, 1.0);
        QVERIFY(r > 20.0);
        const QRgb inLeft = image.pixel(static_cast<int>(0.5 * r), kHeight / 2);
        const QRgb inTop = image.pixel(kWidth / 2, static_cast<int>(0.5 * r));
        QVERIFY2(isRed(inLeft), qPrintable(describe(inLeft)));
        QVERIFY2(isBlue(inTop), qPrintable(describe(inTop)));
    }

    void nonFinitePositionsAreLeftOut() {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{nan, 0.0, 0.0}, 1},
                                 {{0.0, 0.0, 0.0}, 0},
                                 {{std::numeric_limits<double>::infinity(), 1.0, 1.0}, 1}}));
        const views::CameraState camera = view().cameraState();
        QVERIFY(std::isfinite(camera.distance) &&
                std::isfinite(glm::dot(camera.target, camera.target)));
        const QImage image = grab();
        QVERIFY(isRed(pixelAt(image, {0.0, 0.0, 0.0})));
    }

    void aSphereAroundTheEyeOrBehindItIsNotDrawn() {
        view().setParticleTypes(redAndBlueTypes(2.0));
        view().setFrame(
            frameOf({{{0.0, 0.0, 10.0}, 1}, {{0.0, 0.0, 30.0}, 1}, {{0.0, 0.0, 0.0}, 0}}));
        view().setShowLegend(false);
        // Eye at z = 10, inside the first blue sphere; the second is behind the eye.
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 10.0, Projection::Perspective));
        const QImage image = grab();
        QVERIFY(isRed(pixelAt(image, {0.0, 0.0, 2.0})));
        QVERIFY(near(image.pixel(5, 5), view().backgroundColour()));
    }

    // Spheres far below a pixel across are splats: without multisampling each shows as one
    // whole pixel, wherever it lies between pixel centres (ray casting alone would drop most
    // of them), with culling and without; multisampled, as a pixel's worth of samples.
    void subPixelSpheresAreOnePixelEach() {
        std::vector<Sphere> grid;
        for (int y = 0; y < 12; ++y)
            for (int x = 0; x < 16; ++x)
                grid.push_back({{x + 0.37 * (y % 3), y + 0.29 * (x % 4), 0.0}, 0});
        view().setParticleTypes(redAndBlueTypes(0.01)); // about 0.15 pixels across
        view().setShowLegend(false);
        view().setShowBox(false);
        view().setShowAxes(false);
        view().resize(240, 180);
        view().setFrame(frameOf(grid));
        view().setCameraState(topDown({7.5, 5.5, 0.0}, 30.0, Projection::Orthographic));
        const auto count = [&](const QImage& image, auto&& counts) {
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    n += counts(image.pixel(x, y));
            return n;
        };
        view().setAntiAliasing(AntiAliasing::None);
        for (const bool culling : {false, true}) {
            view().setOcclusionCulling(culling);
            const QImage image = grab(culling ? QStringLiteral("culled") : QString());
            QCOMPARE(count(image, isRed), int(grid.size()));
        }
        view().setAntiAliasing(AntiAliasing::Msaa);
        const QImage multisampled = grab(QStringLiteral("multisampled"));
        const int touched =
            count(multisampled, [&](QRgb p) { return !near(p, view().backgroundColour(), 1); });
        QVERIFY2(touched >= int(grid.size()) && touched <= 4 * int(grid.size()),
                 qPrintable(QString::number(touched)));
    }

    void aMillionSpheresRender() {
        constexpr std::size_t n = 1000000;
        auto frame = std::make_shared<model::ParticleFrame>();
        frame->box = model::Box::orthogonal(glm::dvec3(0.0), glm::dvec3(100.0), {true, true, true});
        frame->typeNames = {"R", "B"};
        frame->ids.resize(n);
        frame->positions.resize(n);
        frame->typeIndices.resize(n);
        std::mt19937_64 random(7);
        std::uniform_real_distribution<double> coordinate(0.0, 100.0);
        for (std::size_t i = 0; i < n; ++i) {
            frame->ids[i] = static_cast<std::int64_t>(i + 1);
            frame->positions[i] = {coordinate(random), coordinate(random), coordinate(random)};
            frame->typeIndices[i] = i % 2;
        }
        view().setParticleTypes(redAndBlueTypes(0.5));
        view().setFrame(frame);
        view().resize(200, 150);
        const QImage image = grab();
        // Dense enough that the centre of the view is covered by spheres of both colours.
        int red = 0, blue = 0;
        for (int y = 50; y < 100; ++y)
            for (int x = 60; x < 140; ++x) {
                red += isRed(image.pixel(x, y));
                blue += isBlue(image.pixel(x, y));
            }
        QVERIFY(red > 200 && blue > 200);
    }

    // Culling skips hidden grid cells but must never change the image: not for the first
    // view (the nearest cells stand in for those seen before), not while the camera moves
    // (the cells seen last time go first), not for a new frame.
    void occlusionCullingDrawsTheSameImageWithFewerSpheres() {
        constexpr std::size_t n = 60000;
        const auto denseBlock = [&](std::uint64_t seed) {
            auto frame = std::make_shared<model::ParticleFrame>();
            frame->typeNames = {"R", "B"};
            std::mt19937_64 random(seed);
            std::uniform_real_distribution<double> coordinate(0.0, 30.0);
            for (std::size_t i = 0; i < n; ++i) {
                frame->ids.push_back(static_cast<std::int64_t>(i + 1));
                frame->positions.push_back(
                    {coordinate(random), coordinate(random), coordinate(random)});
                frame->typeIndices.push_back(static_cast<std::uint32_t>(i % 2));
            }
            frame->validate("dense block");
            return frame;
        };
        view().setParticleTypes(redAndBlueTypes(0.6));
        view().resize(240, 180);
        view().setFrame(denseBlock(3));
        // The first paint learns the viewport and fits the camera to it; without culling, so
        // that step 0 is a culled frame with no cells seen before.
        view().setOcclusionCulling(false);
        grab();
        views::CameraState state = view().cameraState();
        for (int step = 0; step < 4; ++step) {
            if (step == 2)
                view().setFrame(denseBlock(4));
            state.yaw += 0.2;
            view().setCameraState(state);
            view().setOcclusionCulling(false);
            const QImage off = grab(QStringLiteral("off-%1").arg(step));
            QCOMPARE(view().renderStatistics().spheresDrawn, n);
            view().setOcclusionCulling(true);
            const QImage on = grab(QStringLiteral("on-%1").arg(step));
            const auto culled = view().renderStatistics();
            // 6^3 cells seen obliquely: the 4^3 inner ones are hidden.
            QVERIFY2(culled.cells > 100 && culled.cellsDrawn < culled.cells * 3 / 4 &&
                         culled.spheresDrawn < n * 3 / 4,
                     qPrintable(QStringLiteral("%1 of %2 cells, %3 spheres")
                                    .arg(culled.cellsDrawn)
                                    .arg(culled.cells)
                                    .arg(culled.spheresDrawn)));
            QCOMPARE(on.size(), off.size());
            int differing = 0;
            for (int y = 0; y < on.height(); ++y)
                for (int x = 0; x < on.width(); ++x)
                    differing += on.pixel(x, y) != off.pixel(x, y);
            QVERIFY2(
                differing == 0,
                qPrintable(QStringLiteral("step %1: %2 pixels differ").arg(step).arg(differing)));
        }
    }

    // Object-space ambient occlusion: the floor of a narrow well in a dense block darkens
    // against the block's open top, which keeps its brightness, as does a lone sphere;
    // without it both floors shade alike (the same normal towards the same light).
    void ambientOcclusionDarkensACavityAndNotAnIsolatedSphere() {
        // Touching unit spheres, 12 × 12 × 6, with a 2 × 2 well from the top down to the
        // bottom layer; a lone sphere far off to the side.
        std::vector<Sphere> spheres;
        for (int z = 0; z < 6; ++z)
            for (int y = 0; y < 12; ++y)
                for (int x = 0; x < 12; ++x)
                    if (z == 0 || x < 5 || x > 6 || y < 5 || y > 6)
                        spheres.push_back({{2.0 * x, 2.0 * y, 2.0 * z}, 0});
        const glm::dvec3 lone{46.0, 11.0, 10.0};
        spheres.push_back({lone, 0});
        view().setParticleTypes(redAndBlueTypes(1.0));
        view().setFrame(frameOf(spheres));
        view().setShowLegend(false);
        view().setCameraState(topDown({23.0, 11.0, 5.0}, 60.0, Projection::Orthographic));
        const glm::dvec3 wellFloor{10.0, 10.0, 1.0}, top{2.0, 2.0, 11.0};
        // Mean red over 3 × 3 pixels: the highlight varies fast around the centre pixel.
        const auto brightness = [&](const QImage& image, const glm::dvec3& at) {
            int sum = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    sum += qRed(pixelAt(image, at, {dx, dy}));
            return sum / 9;
        };
        const QImage plain = grab(QStringLiteral("plain"));
        QVERIFY(isRed(pixelAt(plain, wellFloor)) && isRed(pixelAt(plain, top)));
        // The pixel grid falls differently on the two spheres: compare ratios.
        const double plainRatio = double(brightness(plain, wellFloor)) / brightness(plain, top);

        view().setAmbientOcclusion({true, 8, 1.0});
        const QImage occluded = grab(QStringLiteral("occluded"));
        const int floorLevel = brightness(occluded, wellFloor),
                  topLevel = brightness(occluded, top);
        QVERIFY2(double(floorLevel) / topLevel < 0.75 * plainRatio,
                 qPrintable(QStringLiteral("well floor %1, top %2; ratio %3 without")
                                .arg(floorLevel)
                                .arg(topLevel)
                                .arg(plainRatio)));
        QVERIFY2(brightness(occluded, top) >= 0.95 * brightness(plain, top),
                 qPrintable(QStringLiteral("open top %1 with, %2 without")
                                .arg(topLevel)
                                .arg(brightness(plain, top))));
        QVERIFY2(brightness(occluded, lone) >= 0.95 * brightness(plain, lone),
                 qPrintable(QStringLiteral("lone sphere %1 with, %2 without")
                                .arg(brightness(occluded, lone))
                                .arg(brightness(plain, lone))));
        view().setAmbientOcclusion({});
        // Off again: the same picture (also after the overlays' QPainter state).
        QCOMPARE(grab(), plain);
    }

    // While the camera is dragged, frames aim at the budget with fewer pixels and spheres;
    // once the motion stops, a full-quality frame shows exactly the still image.
    void movingDrawsAtAReducedDetailThenRefines() {
        constexpr std::size_t n = 60000;
        std::vector<Sphere> spheres;
        std::mt19937_64 random(11);
        std::uniform_real_distribution<double> coordinate(0.0, 30.0);
        for (std::size_t i = 0; i < n; ++i)
            spheres.push_back({{coordinate(random), coordinate(random), coordinate(random)},
                               std::uint32_t(i % 2)});
        view().setParticleTypes(redAndBlueTypes(0.6));
        view().setFrame(frameOf(spheres));
        view().setShowLegend(false);
        view().setFrameBudget(1.0); // far below what any frame takes here
        grab();
        QVERIFY(!view().moving());
        QCOMPARE(view().lastDetail(), (views::render::DetailController::Detail{}));

        const QPoint centre(kWidth / 2, kHeight / 2);
        QTest::mousePress(&view(), Qt::LeftButton, {}, centre);
        for (int step = 1; step <= 6; ++step) {
            QMouseEvent move(QEvent::MouseMove, QPointF(centre + QPoint(4 * step, 0)),
                             view().mapToGlobal(QPointF(centre + QPoint(4 * step, 0))),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(&view(), &move);
            grab(QStringLiteral("moving-%1").arg(step));
        }
        QTest::mouseRelease(&view(), Qt::LeftButton, {}, centre + QPoint(24, 0));
        QVERIFY(view().moving());
        const auto moving = view().lastDetail();
        QVERIFY2(moving.pixelScale > 1.0 && moving.sphereFraction < 1.0,
                 qPrintable(QStringLiteral("scale %1, fraction %2")
                                .arg(moving.pixelScale)
                                .arg(moving.sphereFraction)));
        QVERIFY(view().renderStatistics().spheresDrawn < n);
        const QImage reduced = view().grabFramebuffer();

        QTRY_VERIFY_WITH_TIMEOUT(!view().moving(), 5000);
        const QImage refined = grab(QStringLiteral("refined"));
        QCOMPARE(view().lastDetail(), (views::render::DetailController::Detail{}));
        QVERIFY(refined != reduced);
        // The same camera without any motion draws the same picture.
        const views::CameraState state = view().cameraState();
        view().setFrameBudget(0.0);
        view().setCameraState(state);
        QCOMPARE(grab(), refined);
    }

    // The gizmo shows the axes as the camera sees them: looking down −z, x points right
    // (red) and y up (green); z points at the eye and shows only as its label.
    void theAxesGizmoPointsAlongTheWorldAxes() {
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 0}}));
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 20.0, Projection::Perspective));
        const QImage image = grab();
        const QRect box = views::AxesGizmo::boundsIn(QRect(QPoint(0, 0), view().size()));
        const QPoint centre = box.center();
        const auto countNear = [&](QPoint at, int channel) {
            int n = 0;
            for (int dy = -3; dy <= 3; ++dy)
                for (int dx = -3; dx <= 3; ++dx)
                    n += dominated(image.pixel(at + QPoint(dx, dy)), channel);
            return n;
        };
        const int reach = int(0.3 * views::AxesGizmo::kSize);
        QVERIFY(countNear(centre + QPoint(reach, 0), 0) > 0);  // x: red, to the right
        QVERIFY(countNear(centre + QPoint(0, -reach), 1) > 0); // y: green, upwards
        QCOMPARE(countNear(centre + QPoint(-reach, 0), 0), 0);
        QCOMPARE(countNear(centre + QPoint(0, reach), 1), 0);
        view().setShowAxes(false);
        const QImage hidden = grab();
        QVERIFY(near(hidden.pixel(centre + QPoint(reach, 0)), view().backgroundColour()));
    }

    // A slab along x shows only the spheres whose centres lie in it; off shows all again.
    void aSlabShowsOnlyWhatLiesInIt() {
        std::vector<Sphere> row;
        for (int i = 0; i <= 10; ++i)
            row.push_back({{2.0 * i, 0.0, 0.0}, 0});
        view().setParticleTypes(redAndBlueTypes(0.5));
        view().setFrame(frameOf(row)); // extent −0.5 … 20.5 with the radii
        view().setShowLegend(false);
        view().setCameraState(topDown({10.0, 0.0, 0.0}, 40.0, Projection::Orthographic));
        const QImage all = grab();
        for (const Sphere& s : row)
            QVERIFY(isRed(pixelAt(all, s.position)));
        view().setSlab({true, 0, 0.4, 0.6}); // x from 7.9 to 12.1
        const QImage slab = grab();
        for (const Sphere& s : row) {
            const bool inside = s.position.x >= 7.9 && s.position.x <= 12.1;
            QVERIFY2(isRed(pixelAt(slab, s.position)) == inside,
                     qPrintable(QStringLiteral("x = %1").arg(s.position.x)));
        }
        view().setSlab({true, 0, 0.9, 0.2}); // turned over: clamped to an empty slab at 0.9
        QCOMPARE(view().slab().to, 0.9);
        view().setSlab({});
        QCOMPARE(grab(), all);
    }

    // Depth cueing fades the far sphere towards the background, hardly the near one.
    void depthCueingFadesWithDistance() {
        const glm::dvec3 nearSphere{0.0, 0.0, 10.0}, farSphere{3.0, 0.0, 0.0};
        view().setParticleTypes(redAndBlueTypes(1.0));
        view().setFrame(frameOf({{nearSphere, 0}, {farSphere, 0}}));
        view().setShowLegend(false);
        view().setCameraState(topDown({1.5, 0.0, 5.0}, 25.0, Projection::Perspective));
        const QImage plain = grab();
        view().setDepthCueing(true);
        const QImage cued = grab(QStringLiteral("cued"));
        const auto towardsBackground = [&](const glm::dvec3& at) {
            const QColor before(pixelAt(plain, at)), after(pixelAt(cued, at)),
                background(view().backgroundColour());
            return double(before.red() - after.red()) / (before.red() - background.red());
        };
        QVERIFY2(towardsBackground(nearSphere) < 0.1,
                 qPrintable(QString::number(towardsBackground(nearSphere))));
        QVERIFY2(towardsBackground(farSphere) > 0.5,
                 qPrintable(QString::number(towardsBackground(farSphere))));
        view().setDepthCueing(false);
        QCOMPARE(grab(), plain);
    }

    // The overlay says what was drawn: all spheres without culling, cells with it.
    void statisticsOverlayShowsWhatTheFrameDrew() {
        view().setParticleTypes(redAndBlueTypes(0.6));
        view().resize(320, 200);
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 0}, {{2.0, 0.0, 0.0}, 1}}));
        view().setShowLegend(false);
        const QImage plain = grab(QStringLiteral("plain"));
        view().setShowStatistics(true);
        const QImage shown = grab(QStringLiteral("shown"));
        int changed = 0;
        for (int y = shown.height() - 40; y < shown.height(); ++y)
            for (int x = 0; x < shown.width() / 2; ++x)
                changed += shown.pixel(x, y) != plain.pixel(x, y);
        QVERIFY2(changed > 100, qPrintable(QString::number(changed)));
        const QString text = view().statisticsText();
        QVERIFY2(text.startsWith(QStringLiteral("spheres 2 of 2")) && text.endsWith(" ms"),
                 qPrintable(text));
        view().setOcclusionCulling(false);
        grab();
        QVERIFY2(view().statisticsText().contains(QStringLiteral("culling off")),
                 qPrintable(view().statisticsText()));
    }

    void interactionMovesTheCameraAndSaysSo() {
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 0}, {{5.0, 5.0, 5.0}, 1}}));
        QSignalSpy changed(&view(), &ParticleView::cameraChanged);
        const views::CameraState start = view().cameraState();

        QWheelEvent wheel(QPointF(kWidth / 2.0, kHeight / 2.0),
                          view().mapToGlobal(QPointF(200, 150)), QPoint(), QPoint(0, 120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view(), &wheel);
        QVERIFY(view().cameraState().distance < start.distance);
        QCOMPARE(changed.count(), 1);

        QTest::mousePress(&view(), Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
        QTest::mouseMove(&view(), QPoint(140, 110));
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::NoModifier, QPoint(140, 110));
        QVERIFY(std::abs(view().cameraState().yaw - start.yaw) > 0.1);
        QCOMPARE(view().cameraState().target, start.target); // orbit, not pan

        const glm::dvec3 targetBefore = view().cameraState().target;
        QTest::mousePress(&view(), Qt::RightButton, Qt::NoModifier, QPoint(100, 100));
        QTest::mouseMove(&view(), QPoint(130, 100));
        QTest::mouseRelease(&view(), Qt::RightButton, Qt::NoModifier, QPoint(130, 100));
        QVERIFY(view().cameraState().target != targetBefore);

        const int before = changed.count();
        QTest::keyClick(&view(), Qt::Key_6); // look along −z
        QCOMPARE(view().cameraState().pitch, std::numbers::pi / 2.0);
        QTest::keyClick(&view(), Qt::Key_O);
        QCOMPARE(view().projection(), Projection::Orthographic);
        QTest::keyClick(&view(), Qt::Key_Left);
        QVERIFY(changed.count() >= before + 3);
        grab();
    }

    void cameraStateRoundTrips() {
        views::CameraState state = topDown({1.0, 2.0, 3.0}, 17.0, Projection::Orthographic);
        state.yaw = 0.3;
        state.pitch = -0.2;
        view().setCameraState(state);
        QCOMPARE(view().cameraState(), state);
        // A later first frame does not override the camera the owner restored.
        view().setFrame(frameOf({{{50.0, 50.0, 50.0}, 0}}));
        QCOMPARE(view().cameraState(), state);
    }

    // The hand-built run's frame 0: cluster 1 = IDs 1-3 at (1, 2, 3), cluster 2 = IDs 4-8 at
    // (9.5, 4, 5) with semi-axes 1.6, 1.2, 1.0 along x, y, z; 9 and 10 are vapour.
    void clusterEllipsoidsReplaceTheirClustersParticles() {
        const auto run = tests::handBuiltClusterRun();
        view().setParticleTypes(redAndBlueTypes(0.3));
        view().setFrame(tests::handBuiltFrameZero());
        view().setClusterRun(run);
        view().setColouring(Colouring::byClusters(Colouring::Source::Cluster, run->info().title));
        view().setCameraState(topDown({7.0, 4.0, 5.0}, 30.0, Projection::Orthographic));

        const glm::dvec3 outsider(13, 4, 5), vapour(5, 8, 5), centre(9.5, 4, 5);
        QImage image = grab(QStringLiteral("particles"));
        QCOMPARE(view().clusterEllipsoidCount(), 0u);
        QVERIFY(!near(pixelAt(image, outsider), view().backgroundColour()));

        view().setShowClusterEllipsoids(true);
        image = grab(QStringLiteral("ellipsoids"));
        QCOMPARE(view().clusterEllipsoidCount(), 2u);
        // The member outside its ellipsoid is gone; the vapour stays, in the vapour grey.
        QVERIFY(near(pixelAt(image, outsider), view().backgroundColour()));
        QVERIFY2(isGrey(pixelAt(image, vapour)), qPrintable(describe(pixelAt(image, vapour))));
        // The ellipsoid reaches 1.6 along x and shows cluster 2's colour.
        const glm::vec3 colour = Colouring::categoryColour(2);
        const QRgb middle = pixelAt(image, centre);
        QCOMPARE(channelOrder(qRed(middle), qGreen(middle), qBlue(middle))[0],
                 channelOrder(colour.r, colour.g, colour.b)[0]);
        QVERIFY(!near(pixelAt(image, centre + glm::dvec3(1.45, 0, 0)), view().backgroundColour()));
        QVERIFY(near(pixelAt(image, centre + glm::dvec3(1.75, 0, 0)), view().backgroundColour()));
        QVERIFY(!near(pixelAt(image, centre + glm::dvec3(0, 1.05, 0)), view().backgroundColour()));
        QVERIFY(near(pixelAt(image, centre + glm::dvec3(0, 1.35, 0)), view().backgroundColour()));

        // Type colouring has no clusters to draw: the particles are back.
        view().setColouring(Colouring::byType());
        image = grab(QStringLiteral("type"));
        QCOMPARE(view().clusterEllipsoidCount(), 0u);
        QVERIFY(!near(pixelAt(image, outsider), view().backgroundColour()));
    }

    void velocityArrowsShowTheirParticlesColourBeyondTheSphere() {
        const auto frame = showMovingRow(true);
        const QImage plain = grab(QStringLiteral("plain"));
        QCOMPARE(view().velocityArrowCount(), 0u); // off by default
        view().setShowVelocityArrows(true);
        const QImage arrows = grab(QStringLiteral("arrows"));
        QCOMPARE(view().velocityArrowCount(), 3u);
        const QColor background = view().backgroundColour();
        for (std::size_t i = 0; i < frame->size(); ++i) {
            const glm::dvec3 centre = frame->positions[i];
            const glm::dvec3 along = glm::normalize(frame->velocities[i]);
            const glm::dvec3 across(-along.y, along.x, 0.0);
            const bool red = frame->typeIndices[i] == 0;
            for (const double d : {1.3, 1.7, 2.1, 2.6}) { // the shaft, then the head
                const glm::dvec3 at = centre + d * along;
                QVERIFY(near(pixelAt(plain, at), background));
                const QRgb p = pixelAt(arrows, at);
                QVERIFY2(red ? isRed(p) : isBlue(p),
                         qPrintable(QStringLiteral("%1 at %2: %3").arg(i).arg(d).arg(describe(p))));
            }
            // 0.4 beside the axis: past the shaft, within the head.
            QVERIFY(near(pixelAt(arrows, centre + 1.5 * along + 0.4 * across), background));
            QVERIFY(!near(pixelAt(arrows, centre + 2.05 * along + 0.4 * across), background));
            // Past the tip, and behind the sphere: nothing.
            QVERIFY(near(pixelAt(arrows, centre + 3.3 * along), background));
            QVERIFY(near(pixelAt(arrows, centre - 1.3 * along), background));
        }
        view().setShowVelocityArrows(false);
        QCOMPARE(grab(), plain);
        QCOMPARE(view().velocityArrowCount(), 0u);
    }

    void aFrameWithoutVelocitiesDrawsNoArrows() {
        showMovingRow(false);
        const QImage plain = grab();
        view().setShowVelocityArrows(true);
        QCOMPARE(grab(QStringLiteral("arrows-on")), plain);
        QCOMPARE(view().velocityArrowCount(), 0u);
        // The next frame with velocities has them.
        showMovingRow(true);
        QVERIFY(grab() != plain);
        QCOMPARE(view().velocityArrowCount(), 3u);
    }

    // Forty spheres in a periodic box, some cut by the image border and by tile borders.
    void showScatteredSpheres(Projection projection) {
        std::mt19937 random(7);
        std::uniform_real_distribution<double> coordinate(0.0, 10.0);
        std::vector<Sphere> spheres;
        for (std::uint32_t i = 0; i < 40; ++i)
            spheres.push_back(
                {{coordinate(random), coordinate(random), coordinate(random)}, i % 2});
        view().setParticleTypes(redAndBlueTypes(0.9));
        view().setFrame(
            frameOf(spheres, model::Box(glm::dvec3(0.0), glm::dmat3(10.0), {true, true, true})));
        view().setShowLegend(false);
        view().setProjection(projection);
        view().fitToData();
        view().setCameraState([&] {
            views::CameraState state = view().cameraState();
            state.distance *= 0.8; // spheres cut by the border
            return state;
        }());
    }

    void aTiledImageEqualsTheUntiledOne_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void aTiledImageEqualsTheUntiledOne() {
        QFETCH(Projection, projection);
        showScatteredSpheres(projection);
        views::ImageRequest request;
        request.width = 330;
        request.height = 250;
        const QImage whole = view().renderImage(request);
        request.maxTileSide = 64; // 6 × 4 tiles, the last ones narrower
        const QImage tiled = view().renderImage(request);
        QCOMPARE(tiled.size(), whole.size());
        QCOMPARE(tiled.format(), QImage::Format_RGBA8888_Premultiplied);

        // Sub-frusta give each pixel the same ray up to float rounding, which may change a
        // colour's last bit (measured: at most 1 of 255 on llvmpipe); 2 is the tolerance. At a
        // silhouette the 4 samples' rays graze the sphere, and rounding may move an edge
        // pixel's colour a little more (measured: 4 of 255), in a few pixels.
        int covered = 0;
        const QRgb background = whole.pixel(0, 0);
        for (int y = 0; y < whole.height(); ++y)
            for (int x = 0; x < whole.width(); ++x)
                covered += whole.pixel(x, y) != background;
        const tests::ImageDifference d = tests::differenceOf(whole, tiled, 2);
        QVERIFY2(covered > whole.width() * whole.height() / 10, "too few spheres to compare");
        QVERIFY2(d.largest <= 8 && d.loud <= whole.width() * whole.height() / 1000,
                 qPrintable(QStringLiteral("%1 pixels differ by more than 2, up to %2")
                                .arg(d.loud)
                                .arg(d.largest)));
    }

    void anImageOfAnotherSizeKeepsTheFraming() {
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{-4.0, -2.0, 0.0}, 0}, {{3.0, 2.5, 1.0}, 1}}));
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 30.0, Projection::Perspective));
        grab(); // the viewport is known
        views::ImageRequest request;
        request.width = 3 * kWidth; // wider than the view: more is seen left and right
        request.height = 2 * kHeight;
        request.maxTileSide = 256;
        const QImage image = view().renderImage(request);
        QCOMPARE(image.size(), QSize(request.width, request.height));
        // The same vertical field of view: each sphere at twice its view position relative
        // to the centre, and twice its radius.
        for (const auto& [centre, red] : {std::pair{glm::dvec3(-4.0, -2.0, 0.0), true},
                                          std::pair{glm::dvec3(3.0, 2.5, 1.0), false}}) {
            const glm::dvec3 s = view().camera().project(centre);
            const glm::dvec2 scaled(request.width / 2.0 + 2.0 * (s.x - kWidth / 2.0),
                                    request.height / 2.0 + 2.0 * (s.y - kHeight / 2.0));
            const double r = 2.0 * pixelRadius(centre, 1.0);
            for (const glm::dvec2 shift : {glm::dvec2(0, 0), glm::dvec2(0.85 * r, 0)}) {
                const QRgb p = image.pixel(int(scaled.x + shift.x), int(scaled.y + shift.y));
                QVERIFY2(red ? isRed(p) : isBlue(p), qPrintable(describe(p)));
            }
            const QRgb outside = image.pixel(int(scaled.x + 1.15 * r), int(scaled.y));
            QVERIFY2(near(outside, view().backgroundColour()), qPrintable(describe(outside)));
        }
    }

    void aTransparentBackgroundHasAlphaZeroWhereNothingIsDrawn_data() {
        QTest::addColumn<bool>("sixteenBits");
        QTest::newRow("8 bits") << false;
        QTest::newRow("16 bits") << true;
    }
    void aTransparentBackgroundHasAlphaZeroWhereNothingIsDrawn() {
        QFETCH(bool, sixteenBits);
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{{0.0, 0.0, 0.0}, 0}}));
        view().setShowLegend(false);
        view().setCameraState(topDown({0.0, 0.0, 0.0}, 10.0, Projection::Perspective));
        views::ImageRequest request;
        request.width = 200;
        request.height = 160;
        request.transparent = true;
        request.sixteenBits = sixteenBits;
        request.maxTileSide = 128;
        const QImage image = view().renderImage(request);
        QCOMPARE(image.format(), sixteenBits ? QImage::Format_RGBA64_Premultiplied
                                             : QImage::Format_RGBA8888_Premultiplied);
        QCOMPARE(image.pixelColor(2, 2).alpha(), 0);
        QCOMPARE(image.pixelColor(request.width - 3, request.height - 3).alpha(), 0);
        const QColor centre = image.pixelColor(request.width / 2, request.height / 2);
        QCOMPARE(centre.alpha(), 255);
        QVERIFY2(isRed(centre.rgb()), qPrintable(describe(centre.rgb())));
        if (sixteenBits)
            QCOMPARE(image.pixelColor(request.width / 2, request.height / 2).rgba64().alpha(),
                     quint16(65535));
    }

    void glErrorsReachTheRenderErrorSignal() {
        QSignalSpy spy(&view(), &ParticleView::renderError);
        view().makeCurrent();
        // Binding a name that glGenBuffers never returned is an error in a core profile.
        view().context()->functions()->glBindBuffer(GL_ARRAY_BUFFER, 987654);
        view().doneCurrent();
        QCOMPARE(spy.count(), 1);
        QVERIFY(spy.front().front().toString().contains(QStringLiteral("error")));
        errors_.clear(); // provoked on purpose
    }
};

int main(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(ParticleView::defaultSurfaceFormat());
    QApplication app(argc, argv);
    ParticleViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ParticleViewTest.moc"
