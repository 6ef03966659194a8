// Renders the ray-cast glyphs headless (xvfb-run, Mesa llvmpipe: an offscreen 4.5 core
// context and a 4× multisampled framebuffer) and checks them two ways: against the golden
// images in tests/data/golden/ with a tolerance that absorbs driver noise, and against
// the math, independent of any golden: every pixel whose view ray (cast here in double
// precision) hits the same glyph as the rays 1.5 px around it shows that glyph's colour, or
// the background where they all miss. So silhouettes, intersections (the nearer glyph wins)
// and joints are where the geometry puts them, to ±1.5 px. Any GL debug error fails.
//
// COALESCE_UPDATE_GOLDEN=1 rewrites the goldens (look at them before committing). A failed
// comparison writes <name>-actual.png and <name>-diff.png into golden-out/ of the working
// directory (the build's tests/ folder under ctest).

#include "views/Camera.h"
#include "views/render/ArrowRenderer.h"
#include "views/render/CatmullRom.h"
#include "views/render/EllipsoidRenderer.h"
#include "views/render/GlDebug.h"
#include "views/render/InstancedGlyphs.h"
#include "views/render/SphereRenderer.h"
#include "views/render/TubeRenderer.h"

#include <QDir>
#include <QGuiApplication>
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

// Q_INIT_RESOURCE must be used outside any namespace; the shaders live in a static library.
static void initShaderResources() {
    Q_INIT_RESOURCE(shaders);
}

using namespace coalesce;
using views::Camera;
using views::Projection;
namespace render = views::render;

namespace {

constexpr int kSize = 256;
constexpr int kSamples = 4;
constexpr double kEdgeMarginPixels = 1.5;
// Golden tolerance: at most this fraction of pixels may differ by more than kLoudDifference
// in some channel, and the mean channel difference may not exceed kMeanDifference (0..255).
constexpr double kMaxLoudFraction = 0.005;
constexpr int kLoudDifference = 8;
constexpr double kMeanDifference = 1.0;

const glm::vec3 kBackground{0.11f, 0.12f, 0.14f};
const glm::vec3 kRed{0.9f, 0.1f, 0.1f};
const glm::vec3 kGreen{0.1f, 0.8f, 0.15f};
const glm::vec3 kBlue{0.1f, 0.2f, 0.9f};

// Which channel a glyph's colour is dominated by; -1 for the background.
enum Channel { Background = -1, RedChannel = 0, GreenChannel = 1, BlueChannel = 2 };

struct Ray {
    glm::dvec3 origin;
    glm::dvec3 direction; // unit
};

// A glyph of the analytic scene: the ray distance of its nearest hit, if any, and its colour.
struct AnalyticGlyph {
    std::function<std::optional<double>(const Ray&)> hit;
    Channel channel;
};

std::optional<double> raySphere(const Ray& ray, const glm::dvec3& centre, double radius) {
    const glm::dvec3 oc = ray.origin - centre;
    const double b = glm::dot(oc, ray.direction);
    const double c = glm::dot(oc, oc) - radius * radius;
    const double h = b * b - c;
    if (h < 0.0)
        return std::nullopt;
    const double t = -b - std::sqrt(h);
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

// An ellipsoid with orthonormal `axes` (columns) and semi-axes `radii`.
std::optional<double> rayEllipsoid(const Ray& ray, const glm::dvec3& centre, const glm::dmat3& axes,
                                   const glm::dvec3& radii) {
    const glm::dmat3 toBody = glm::transpose(axes);
    const glm::dvec3 o = toBody * (ray.origin - centre) / radii;
    const glm::dvec3 d = toBody * ray.direction / radii;
    const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - 1.0;
    const double h = b * b - a * c;
    if (h < 0.0)
        return std::nullopt;
    const double t = (-b - std::sqrt(h)) / a;
    return t > 0.0 ? std::optional<double>(t) : std::nullopt;
}

Channel dominantChannel(QRgb pixel) {
    const int c[3] = {qRed(pixel), qGreen(pixel), qBlue(pixel)};
    for (int channel = 0; channel < 3; ++channel) {
        bool dominates = true;
        for (int i = 0; i < 3; ++i)
            if (i != channel && c[channel] < c[i] * 3 / 2 + 20)
                dominates = false;
        if (dominates)
            return Channel(channel);
    }
    return Background;
}

bool isBackground(QRgb pixel) {
    const glm::ivec3 b = glm::ivec3(glm::round(kBackground * 255.0f));
    return std::abs(qRed(pixel) - b.r) <= 3 && std::abs(qGreen(pixel) - b.g) <= 3 &&
           std::abs(qBlue(pixel) - b.b) <= 3;
}

QString describe(QRgb pixel) {
    return QStringLiteral("rgb(%1, %2, %3)").arg(qRed(pixel)).arg(qGreen(pixel)).arg(qBlue(pixel));
}

struct GoldenDifference {
    double loudFraction = 1.0; // of pixels with a channel off by more than kLoudDifference
    double meanDifference = 255.0;
    QImage diff; // per pixel the largest channel difference, amplified ×8, as grey
};

GoldenDifference compareImages(const QImage& actual, const QImage& golden) {
    GoldenDifference result;
    if (actual.size() != golden.size())
        return result;
    result.diff = QImage(actual.size(), QImage::Format_RGB32);
    std::size_t loud = 0;
    double sum = 0.0;
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x) {
            const QRgb a = actual.pixel(x, y), g = golden.pixel(x, y);
            const int dr = std::abs(qRed(a) - qRed(g)), dg = std::abs(qGreen(a) - qGreen(g)),
                      db = std::abs(qBlue(a) - qBlue(g));
            const int worst = std::max({dr, dg, db});
            loud += worst > kLoudDifference;
            sum += dr + dg + db;
            const int grey = std::min(255, worst * 8);
            result.diff.setPixel(x, y, qRgb(grey, grey, grey));
        }
    const double pixels = double(actual.width()) * actual.height();
    result.loudFraction = double(loud) / pixels;
    result.meanDifference = sum / (3.0 * pixels);
    return result;
}

QString goldenPath(const QString& name) {
    return QStringLiteral(COALESCE_TEST_DATA_DIR "/golden/%1.png").arg(name);
}

} // namespace

class GlyphGoldenTest : public QObject {
    Q_OBJECT

private:
    QOpenGLContext context_;
    QOffscreenSurface surface_;
    QOpenGLFunctions_4_5_Core* gl_ = nullptr;
    std::unique_ptr<render::GlDebug> debug_;
    std::unique_ptr<QOpenGLFramebufferObject> target_;
    QStringList errors_;
    Camera camera_;

    // Looks at `target` from `distance` along yaw / pitch (radians), sees [-4, 4]³.
    void placeCamera(glm::dvec3 target, double distance, double yaw, double pitch,
                     Projection projection) {
        camera_ = Camera();
        camera_.setViewport(kSize, kSize);
        camera_.setSceneBounds(glm::dvec3(-4.0), glm::dvec3(4.0));
        views::CameraState state;
        state.target = target;
        state.distance = distance;
        state.yaw = yaw;
        state.pitch = pitch;
        state.projection = projection;
        camera_.setState(state);
    }

    // Straight down −z: image x = world x, image y = −world y.
    void placeTopDown(Projection projection) {
        placeCamera(glm::dvec3(0.0), 10.0, std::numbers::pi / 2.0, std::numbers::pi / 2.0,
                    projection);
    }

    void placeOblique() { placeCamera(glm::dvec3(0.0), 9.0, 1.2, 0.6, Projection::Perspective); }

    // The view ray through the image point (x, y) (pixels from the top left).
    Ray rayThrough(double x, double y) const {
        const glm::dmat4 inverse = glm::inverse(camera_.projectionMatrix() * camera_.viewMatrix());
        const double nx = 2.0 * x / kSize - 1.0, ny = 1.0 - 2.0 * y / kSize;
        const glm::dvec4 nearPoint = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
        const glm::dvec4 farPoint = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
        const glm::dvec3 a = glm::dvec3(nearPoint) / nearPoint.w;
        const glm::dvec3 b = glm::dvec3(farPoint) / farPoint.w;
        return {a, glm::normalize(b - a)};
    }

    static Channel nearestGlyph(const std::vector<AnalyticGlyph>& glyphs, const Ray& ray) {
        double nearest = std::numeric_limits<double>::infinity();
        Channel channel = Background;
        for (const AnalyticGlyph& glyph : glyphs)
            if (const auto t = glyph.hit(ray); t && *t < nearest) {
                nearest = *t;
                channel = glyph.channel;
            }
        return channel;
    }

    // Every pixel away from edges shows the colour of the glyph its ray hits first.
    void verifyAgainstGeometry(const QImage& image, const std::vector<AnalyticGlyph>& glyphs,
                               int minimumPerChannel = 200) {
        int checked[3] = {0, 0, 0}, wrong = 0;
        QString firstWrong;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double cx = x + 0.5, cy = y + 0.5;
                const Channel expected = nearestGlyph(glyphs, rayThrough(cx, cy));
                // Rings of rays up to the margin: thin slivers (cusps) count as edges too.
                bool interior = true;
                for (int k = 0; k < 24 && interior; ++k) {
                    const double angle = k * std::numbers::pi / 4.0;
                    const double reach = kEdgeMarginPixels * double(k / 8 + 1) / 3.0;
                    interior =
                        nearestGlyph(glyphs, rayThrough(cx + reach * std::cos(angle),
                                                        cy + reach * std::sin(angle))) == expected;
                }
                if (!interior)
                    continue;
                const QRgb pixel = image.pixel(x, y);
                const bool ok = expected == Background ? isBackground(pixel)
                                                       : dominantChannel(pixel) == expected;
                if (expected != Background)
                    ++checked[expected];
                if (!ok && wrong++ == 0)
                    firstWrong = QStringLiteral("pixel (%1, %2) is %3, expected channel %4")
                                     .arg(x)
                                     .arg(y)
                                     .arg(describe(pixel))
                                     .arg(int(expected));
            }
        QVERIFY2(
            wrong == 0,
            qPrintable(QStringLiteral("%1 pixels wrong; first: %2").arg(wrong).arg(firstWrong)));
        for (const AnalyticGlyph& glyph : glyphs)
            QVERIFY2(checked[glyph.channel] >= minimumPerChannel,
                     qPrintable(QStringLiteral("only %1 interior pixels of channel %2")
                                    .arg(checked[glyph.channel])
                                    .arg(int(glyph.channel))));
    }

    QImage render(const std::function<void()>& draw) {
        target_->bind();
        gl_->glViewport(0, 0, kSize, kSize);
        gl_->glClearColor(kBackground.r, kBackground.g, kBackground.b, 1.0f);
        gl_->glClearDepth(1.0);
        gl_->glDepthMask(GL_TRUE);
        gl_->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        draw();
        gl_->glFinish();
        QImage image = target_->toImage().convertToFormat(QImage::Format_RGB32);
        target_->release();
        return image;
    }

    void verifyGolden(const QImage& image, const QString& name) {
        const QString path = goldenPath(name);
        if (qEnvironmentVariableIntValue("COALESCE_UPDATE_GOLDEN") == 1) {
            QVERIFY(QDir().mkpath(QFileInfo(path).absolutePath()));
            QVERIFY2(image.save(path), qPrintable(path));
            qInfo("updated %s", qPrintable(path));
            return;
        }
        const QImage golden = QImage(path).convertToFormat(QImage::Format_RGB32);
        QVERIFY2(!golden.isNull(), qPrintable(QStringLiteral("golden %1 missing").arg(path)));
        const GoldenDifference d = compareImages(image, golden);
        if (d.loudFraction <= kMaxLoudFraction && d.meanDifference <= kMeanDifference)
            return;
        QDir().mkpath(QStringLiteral("golden-out"));
        image.save(QStringLiteral("golden-out/%1-actual.png").arg(name));
        d.diff.save(QStringLiteral("golden-out/%1-diff.png").arg(name));
        QFAIL(qPrintable(QStringLiteral("%1 differs from its golden: %2 % of pixels off by more "
                                        "than %3 (limit %4 %), mean difference %5 (limit %6); "
                                        "see %7/golden-out/")
                             .arg(name)
                             .arg(100.0 * d.loudFraction, 0, 'f', 3)
                             .arg(kLoudDifference)
                             .arg(100.0 * kMaxLoudFraction)
                             .arg(d.meanDifference, 0, 'f', 3)
                             .arg(kMeanDifference)
                             .arg(QDir::currentPath())));
    }

    // Scene (b): an ellipsoid tilted about two axes, pierced by a sphere.
    struct EllipsoidScene {
        glm::dvec3 centre{0.2, -0.1, 0.0};
        glm::dquat orientation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(0.3, 0.5, 1.0)));
        glm::dvec3 radii{2.0, 1.1, 0.6};
        glm::dvec3 sphereCentre{1.2, 0.6, 0.5};
        double sphereRadius = 0.7;
    };

    QImage renderEllipsoidScene(const EllipsoidScene& scene) {
        render::EllipsoidRenderer ellipsoids(*gl_);
        const render::Ellipsoid e{glm::vec3(scene.centre), glm::quat(scene.orientation),
                                  glm::vec3(scene.radii), render::packRgba8(kGreen)};
        ellipsoids.setEllipsoids({&e, 1});
        render::SphereRenderer spheres(*gl_);
        const glm::vec4 sphere(glm::vec3(scene.sphereCentre), float(scene.sphereRadius));
        const std::uint32_t blue = render::packRgba8(kBlue);
        spheres.setSpheres({&sphere, 1});
        spheres.setColours({&blue, 1});
        return render([&] {
            ellipsoids.draw(camera_, glm::dvec3(0.0));
            spheres.draw(camera_, glm::dvec3(0.0));
        });
    }

    std::vector<AnalyticGlyph> ellipsoidSceneGeometry(const EllipsoidScene& scene) {
        const glm::dmat3 axes = glm::mat3_cast(scene.orientation);
        return {{[=](const Ray& r) { return rayEllipsoid(r, scene.centre, axes, scene.radii); },
                 GreenChannel},
                {[=](const Ray& r) { return raySphere(r, scene.sphereCentre, scene.sphereRadius); },
                 BlueChannel}};
    }

private Q_SLOTS:
    void initTestCase() {
        initShaderResources();
        QSurfaceFormat format;
        format.setRenderableType(QSurfaceFormat::OpenGL);
        format.setVersion(4, 5);
        format.setProfile(QSurfaceFormat::CoreProfile);
        format.setOption(QSurfaceFormat::DebugContext);
        context_.setFormat(format);
        QVERIFY(context_.create());
        QVERIFY(context_.format().version() >= qMakePair(4, 5));
        surface_.setFormat(context_.format());
        surface_.create();
        QVERIFY(context_.makeCurrent(&surface_));
        gl_ = QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(&context_);
        QVERIFY(gl_ != nullptr);
        QStringList infos;
        debug_ = std::make_unique<render::GlDebug>(
            [this](const QString& message) { errors_ << message; },
            [&infos](const QString& message) { infos << message; });
        debug_->start();
        QVERIFY2(infos.isEmpty(), qPrintable(infos.join('\n'))); // errors would go unnoticed

        QOpenGLFramebufferObjectFormat targetFormat;
        targetFormat.setAttachment(QOpenGLFramebufferObject::Depth);
        targetFormat.setSamples(kSamples);
        target_ = std::make_unique<QOpenGLFramebufferObject>(kSize, kSize, targetFormat);
        QVERIFY(target_->isValid());
        QCOMPARE(target_->format().samples(), kSamples);
    }

    void cleanupTestCase() {
        target_.reset();
        debug_.reset();
        context_.doneCurrent();
    }

    void init() { errors_.clear(); }

    void cleanup() { QVERIFY2(errors_.isEmpty(), qPrintable(errors_.join('\n'))); }

    void aDeliberateGlErrorReachesTheErrorHandler() {
        gl_->glEnable(GLenum(0xDEAD)); // not a capability: GL_INVALID_ENUM
        QCOMPARE(errors_.size(), 1);
        QVERIFY2(errors_.front().startsWith(QStringLiteral("GL error")),
                 qPrintable(errors_.front()));
        errors_.clear();
    }

    // (a) Two spheres that cut each other: each pixel shows the nearer surface, so the seam
    // is the projected intersection circle.
    void intersectingSpheresShowTheNearerSurface() {
        const glm::dvec3 redCentre(-0.6, 0.0, 0.0), blueCentre(0.6, 0.2, 0.4);
        const double redRadius = 1.3, blueRadius = 1.1;
        render::SphereRenderer spheres(*gl_);
        const glm::vec4 centres[2] = {glm::vec4(glm::vec3(redCentre), float(redRadius)),
                                      glm::vec4(glm::vec3(blueCentre), float(blueRadius))};
        const std::uint32_t colours[2] = {render::packRgba8(kRed), render::packRgba8(kBlue)};
        spheres.setSpheres(centres);
        spheres.setColours(colours);
        placeOblique();
        const QImage image = render([&] { spheres.draw(camera_, glm::dvec3(0.0)); });
        verifyAgainstGeometry(
            image,
            {{[=](const Ray& r) { return raySphere(r, redCentre, redRadius); }, RedChannel},
             {[=](const Ray& r) { return raySphere(r, blueCentre, blueRadius); }, BlueChannel}});
        verifyGolden(image, QStringLiteral("glyphs-spheres"));
    }

    // (b) An ellipsoid, perspective and orthographic, intersecting a sphere.
    void ellipsoidSilhouetteAndIntersectionFollowTheQuadric_data() {
        QTest::addColumn<Projection>("projection");
        QTest::newRow("perspective") << Projection::Perspective;
        QTest::newRow("orthographic") << Projection::Orthographic;
    }
    void ellipsoidSilhouetteAndIntersectionFollowTheQuadric() {
        QFETCH(Projection, projection);
        const EllipsoidScene scene;
        placeCamera(glm::dvec3(0.0), 9.0, 1.2, 0.6, projection);
        const QImage image = renderEllipsoidScene(scene);
        verifyAgainstGeometry(image, ellipsoidSceneGeometry(scene));
        verifyGolden(image, QStringLiteral("glyphs-ellipsoid-%1")
                                .arg(QString::fromLatin1(QTest::currentDataTag())));
    }

    // A needle reaching from below the scene to behind the eye: its screen bound is the whole
    // view, and what lies in front of the near plane is cut away (the rays here start on it).
    void aGlyphReachingBehindTheEyeIsCutAtTheNearPlane() {
        const glm::dvec3 centre(1.0, 0.5, 5.0), radii(0.5, 0.5, 8.0);
        render::EllipsoidRenderer ellipsoids(*gl_);
        const render::Ellipsoid needle{glm::vec3(centre), glm::quat(1, 0, 0, 0), glm::vec3(radii),
                                       render::packRgba8(kGreen)};
        ellipsoids.setEllipsoids({&needle, 1});
        placeTopDown(Projection::Perspective); // the eye at z = 10, beside the needle's axis
        QVERIFY(camera_.eye().z < centre.z + radii.z);
        const QImage image = render([&] { ellipsoids.draw(camera_, glm::dvec3(0.0)); });
        verifyAgainstGeometry(
            image, {{[=](const Ray& r) { return rayEllipsoid(r, centre, glm::dmat3(1.0), radii); },
                     GreenChannel}});
    }

    // The tolerance must not swallow a real error: the ellipsoid moved by 0.05 (≈ 2 px).
    void aGlyphMovedByTwoPixelsFailsTheGoldenComparison() {
        EllipsoidScene scene;
        scene.centre.x += 0.05;
        placeOblique();
        const QImage moved = renderEllipsoidScene(scene);
        const QImage golden = QImage(goldenPath(QStringLiteral("glyphs-ellipsoid-perspective")))
                                  .convertToFormat(QImage::Format_RGB32);
        QVERIFY(!golden.isNull());
        const GoldenDifference d = compareImages(moved, golden);
        QVERIFY2(d.loudFraction > kMaxLoudFraction || d.meanDifference > kMeanDifference,
                 qPrintable(QStringLiteral("moved glyph passes: %1 % loud, mean %2")
                                .arg(100.0 * d.loudFraction)
                                .arg(d.meanDifference)));
    }

    // Lighting and geometry are shared: an ellipsoid with three equal radii and a tube of one
    // point are the sphere, pixel for pixel up to rounding (the rim's anti-aliasing differs:
    // spheres linearise their coverage, glyphs cast a ray per sample).
    void aRoundEllipsoidAndAOnePointTubeLookLikeTheSphere() {
        const glm::vec3 centre(0.3f, -0.2f, 0.1f);
        const float radius = 1.7f;
        placeOblique();
        render::SphereRenderer spheres(*gl_);
        const glm::vec4 sphere(centre, radius);
        const std::uint32_t colour = render::packRgba8(kGreen);
        spheres.setSpheres({&sphere, 1});
        spheres.setColours({&colour, 1});
        const QImage expected = render([&] { spheres.draw(camera_, glm::dvec3(0.0)); });

        render::EllipsoidRenderer ellipsoids(*gl_);
        const render::Ellipsoid round{centre,
                                      glm::angleAxis(0.9f, glm::normalize(glm::vec3(1, 2, 3))),
                                      glm::vec3(radius), colour};
        ellipsoids.setEllipsoids({&round, 1});
        render::TubeRenderer tubes(*gl_);
        const render::TubePolyline point{{centre, radius, kGreen}};
        tubes.setTubes({&point, 1});
        QCOMPARE(tubes.segmentCount(), 1u);

        const std::pair<QString, QImage> glyphs[] = {
            {QStringLiteral("ellipsoid"),
             render([&] { ellipsoids.draw(camera_, glm::dvec3(0.0)); })},
            {QStringLiteral("tube"), render([&] { tubes.draw(camera_, glm::dvec3(0.0)); })}};
        for (const auto& [name, image] : glyphs) {
            int interior = 0, worst = 0;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x) {
                    // Away from the rim: the rays 1.5 px around hit as well.
                    bool inside = true;
                    for (int k = 0; k < 8 && inside; ++k) {
                        const double angle = k * std::numbers::pi / 4.0;
                        inside =
                            raySphere(rayThrough(x + 0.5 + kEdgeMarginPixels * std::cos(angle),
                                                 y + 0.5 + kEdgeMarginPixels * std::sin(angle)),
                                      glm::dvec3(centre), radius)
                                .has_value();
                    }
                    if (!inside)
                        continue;
                    ++interior;
                    const QRgb a = image.pixel(x, y), b = expected.pixel(x, y);
                    worst =
                        std::max({worst, std::abs(qRed(a) - qRed(b)),
                                  std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
                }
            QVERIFY(interior > 5000);
            QVERIFY2(worst <= 2, qPrintable(QStringLiteral("the %1 differs from the sphere by up "
                                                           "to %2 in a channel")
                                                .arg(name)
                                                .arg(worst)));
            const GoldenDifference d = compareImages(image, expected);
            QVERIFY2(d.loudFraction <= kMaxLoudFraction && d.meanDifference <= kMeanDifference,
                     qPrintable(QStringLiteral("%1: %2 % loud, mean %3")
                                    .arg(name)
                                    .arg(100.0 * d.loudFraction)
                                    .arg(d.meanDifference)));
        }
    }

    // (c) An arrow over a capped cylinder (head length 0), seen from above in orthographic
    // projection: the silhouettes are the rectangle + triangle the parameters describe, and
    // the arrow (nearer) covers the cylinder where they overlap.
    void arrowAndCylinderSilhouettesMatchTheirParameters() {
        const render::Arrow arrow{{-2.0f, -1.0f, 0.5f},   {2.0f, 1.0f, 0.5f}, 0.3f, 0.7f, 1.4f,
                                  render::packRgba8(kRed)};
        const render::Arrow cylinder{
            {-1.5f, 1.5f, -0.5f},    {1.5f, -1.8f, -0.5f}, 0.45f, 0.0f, 0.0f,
            render::packRgba8(kBlue)};
        const render::Arrow arrows[2] = {arrow, cylinder};
        render::ArrowRenderer renderer(*gl_);
        renderer.setArrows(arrows);

        placeTopDown(Projection::Orthographic);
        const QImage top = render([&] { renderer.draw(camera_, glm::dvec3(0.0)); });
        // Looking straight down, a ray at (x, y) hits a glyph lying in a z plane iff (x, y)
        // lies in its outline; the depth order is the planes' order.
        const auto outline = [](const render::Arrow& a) {
            return [a](const Ray& ray) -> std::optional<double> {
                const glm::dvec2 base(a.base), tip(a.tip), p(ray.origin);
                const double length = glm::length(tip - base);
                const glm::dvec2 along = (tip - base) / length;
                const double u = glm::dot(p - base, along);
                const double v = std::abs(glm::dot(p - base, glm::dvec2(-along.y, along.x)));
                const double shaftEnd = length - a.headLength;
                const bool inShaft = u >= 0.0 && u <= shaftEnd && v <= a.shaftRadius;
                const bool inHead = a.headLength > 0.0 && u >= shaftEnd && u <= length &&
                                    v <= a.headRadius * (length - u) / a.headLength;
                if (!inShaft && !inHead)
                    return std::nullopt;
                return ray.origin.z - a.base.z; // the distance down to the glyph's plane
            };
        };
        verifyAgainstGeometry(top,
                              {{outline(arrow), RedChannel}, {outline(cylinder), BlueChannel}});

        placeOblique();
        verifyGolden(render([&] { renderer.draw(camera_, glm::dvec3(0.0)); }),
                     QStringLiteral("glyphs-arrow"));
    }

    // (d) A tube of constant radius along a curved path, seen from above: covered exactly
    // where a pixel lies within the radius of the spline (no gaps at the joints), red at the
    // start, blue at the end; and a tapering, colour-graded tube in perspective for the golden.
    void tubeCoversTheSplineWithinItsRadius() {
        const std::vector<glm::vec3> path{{-2.8f, -1.5f, 0.0f},
                                          {-1.2f, 1.4f, 0.0f},
                                          {0.3f, -0.6f, 0.0f},
                                          {1.6f, 1.6f, 0.0f},
                                          {2.8f, -1.2f, 0.0f}};
        const float radius = 0.3f;
        render::TubePolyline tube;
        for (std::size_t i = 0; i < path.size(); ++i) {
            const float f = float(i) / float(path.size() - 1);
            tube.push_back({path[i], radius, glm::mix(kRed, kBlue, f)});
        }
        render::TubeRenderer renderer(*gl_);
        renderer.setTubes({&tube, 1});
        QCOMPARE(renderer.segmentCount(),
                 (path.size() - 1) * std::size_t(render::TubeRenderer::kSamplesPerSegment));

        placeTopDown(Projection::Orthographic);
        const QImage top = render([&] { renderer.draw(camera_, glm::dvec3(0.0)); });
        // The spline, sampled 20× finer than the renderer samples it.
        std::vector<glm::dvec2> curve;
        for (const render::CurveSample& s : render::sampleCentripetalCatmullRom(
                 path, 20 * render::TubeRenderer::kSamplesPerSegment))
            curve.emplace_back(s.position);
        const auto distanceToCurve = [curve](const glm::dvec2& p) {
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t k = 0; k + 1 < curve.size(); ++k) {
                const glm::dvec2 a = curve[k], ab = curve[k + 1] - a;
                const double s = std::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
                best = std::min(best, glm::length(p - a - s * ab));
            }
            return best;
        };
        // Colour aside (it grades from red to blue), every pixel within the radius is the tube.
        int inside = 0, wrong = 0;
        QString firstWrong;
        const double worldPerPixel = camera_.worldPerPixelAtTarget(); // at every depth: ortho
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const Ray ray = rayThrough(x + 0.5, y + 0.5);
                const double d = distanceToCurve(glm::dvec2(ray.origin));
                const QRgb p = top.pixel(x, y);
                bool ok = true;
                if (d < radius - kEdgeMarginPixels * worldPerPixel) {
                    ++inside;
                    ok = !isBackground(p) && qGreen(p) < std::max(qRed(p), qBlue(p));
                } else if (d > radius + kEdgeMarginPixels * worldPerPixel) {
                    ok = isBackground(p);
                }
                if (!ok && wrong++ == 0)
                    firstWrong = QStringLiteral("pixel (%1, %2) at distance %3 is %4")
                                     .arg(x)
                                     .arg(y)
                                     .arg(d)
                                     .arg(describe(p));
            }
        QVERIFY2(
            wrong == 0,
            qPrintable(QStringLiteral("%1 pixels wrong; first: %2").arg(wrong).arg(firstWrong)));
        QVERIFY(inside > 2000);
        const auto pixelOf = [&](const glm::vec3& world) {
            const glm::dvec3 s = camera_.project(glm::dvec3(world));
            return top.pixel(int(s.x), int(s.y));
        };
        QCOMPARE(dominantChannel(pixelOf(path.front())), RedChannel);
        QCOMPARE(dominantChannel(pixelOf(path.back())), BlueChannel);

        // Tapering from thick to thin, rising out of the plane: joints must stay smooth.
        for (std::size_t i = 0; i < tube.size(); ++i) {
            tube[i].radius = 0.5f - 0.08f * float(i);
            tube[i].position.z = 0.4f * float(i) - 0.8f;
        }
        renderer.setTubes({&tube, 1});
        placeOblique();
        verifyGolden(render([&] { renderer.draw(camera_, glm::dvec3(0.0)); }),
                     QStringLiteral("glyphs-tube"));
    }
};

QTEST_MAIN(GlyphGoldenTest)
#include "GlyphGoldenTest.moc"
