// The 3D view's anti-aliasing modes on a yellow sphere (blue channel 0 wherever it is lit and
// away from its highlight) on the background, whose blue is not 0: a pixel with blue strictly
// between shows a mix of sphere and background. None leaves the silhouette binary, FXAA and
// multisampling mix it; FXAA changes nothing away from edges, and exported tiles join as the
// image drawn whole. Any GL debug error fails a test (xvfb-run, Mesa llvmpipe).

#include "model/data/ParticleFrame.h"
#include "tests/support/FrameBuilder.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace coalesce;
using views::AntiAliasing;
using views::ParticleView;

namespace {

const glm::vec3 kYellow{1.0f, 1.0f, 0.0f};

std::shared_ptr<const model::ParticleFrame> frameAt(std::vector<glm::dvec3> positions,
                                                    const model::Box& box = {}) {
    auto frame = std::make_shared<model::ParticleFrame>(tests::frameOfParticles(box, positions, 1));
    frame->validate("test frame");
    return frame;
}

model::ParticleTypes yellowType(double radius) {
    model::ParticleTypes types;
    types.set(types.ensure("A"), {"A", radius, kYellow, 1.0});
    return types;
}

// Per pixel: whether it is exactly the background colour.
std::vector<bool> backgroundMask(const QImage& image, QRgb background) {
    std::vector<bool> mask(std::size_t(image.width()) * image.height());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            mask[std::size_t(y) * image.width() + x] = image.pixel(x, y) == background;
    return mask;
}

// Pixels within `reach` (Chebyshev) of a pixel of the other kind in `mask`: the silhouette.
std::vector<bool> edgeBand(const std::vector<bool>& mask, int width, int height, int reach) {
    std::vector<bool> band(mask.size(), false);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int dy = -reach; dy <= reach && !band[std::size_t(y) * width + x]; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const int u = std::clamp(x + dx, 0, width - 1);
                    const int v = std::clamp(y + dy, 0, height - 1);
                    if (mask[std::size_t(v) * width + u] != mask[std::size_t(y) * width + x]) {
                        band[std::size_t(y) * width + x] = true;
                        break;
                    }
                }
    return band;
}

bool mixed(QRgb pixel, QRgb background) {
    return qBlue(pixel) > 0 && qBlue(pixel) < qBlue(background);
}

} // namespace

class AntiAliasingTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT
public:
    AntiAliasingTest() : ParticleViewFixture(QStringLiteral("AntiAliasing-")) {}

private:
    // One sphere of radius 3 in the middle, seen from above: about 90 pixels across.
    void showOneSphere() {
        view().setParticleTypes(yellowType(3.0));
        view().setFrame(frameAt({{0.0, 0.0, 0.0}}));
        view().setShowLegend(false);
        view().setShowAxes(false);
        views::CameraState state;
        state.distance = 20.0;
        state.yaw = std::numbers::pi / 2.0;
        state.pitch = std::numbers::pi / 2.0;
        view().setCameraState(state);
    }

    QRgb background() { return view().backgroundColour().rgb(); }

    // The picture in `mode`; `tag` names its screenshot.
    QImage grabIn(AntiAliasing mode, const QString& tag) {
        view().setAntiAliasing(mode);
        return grab(tag);
    }

    int mixedPixels(const QImage& image, const std::vector<bool>& band) {
        int count = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                count += band[std::size_t(y) * image.width() + x] &&
                         mixed(image.pixel(x, y), background());
        return count;
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void multisamplingIsTheDefault() {
        QCOMPARE(view().antiAliasing(), AntiAliasing::Msaa);
        view().makeCurrent(); // binds the widget's framebuffer
        GLint samples = 0;
        QOpenGLContext::currentContext()->functions()->glGetIntegerv(GL_SAMPLES, &samples);
        view().doneCurrent();
        QCOMPARE(samples, 4);
    }

    void noneLeavesTheSilhouetteBinary() {
        showOneSphere();
        const QImage none = grabIn(AntiAliasing::None, "none");
        const std::vector<bool> band =
            edgeBand(backgroundMask(none, background()), none.width(), none.height(), 2);
        int silhouette = 0;
        for (int y = 0; y < none.height(); ++y)
            for (int x = 0; x < none.width(); ++x) {
                if (!band[std::size_t(y) * none.width() + x])
                    continue;
                ++silhouette;
                const QRgb p = none.pixel(x, y);
                QVERIFY2(
                    p == background() || qBlue(p) == 0,
                    qPrintable(QStringLiteral("(%1, %2): blue %3").arg(x).arg(y).arg(qBlue(p))));
            }
        QVERIFY2(silhouette > 500, "no silhouette to look at");
    }

    void fxaaAndMultisamplingMixTheSilhouette() {
        showOneSphere();
        const QImage none = grabIn(AntiAliasing::None, "none");
        const std::vector<bool> mask = backgroundMask(none, background());
        const std::vector<bool> band = edgeBand(mask, none.width(), none.height(), 1);
        // The sphere's outline: sphere pixels beside the background, about 2π · 45.
        int outline = 0;
        for (std::size_t i = 0; i < mask.size(); ++i)
            outline += band[i] && !mask[i];
        QVERIFY2(outline > 200, qPrintable(QString::number(outline)));
        for (const AntiAliasing mode : {AntiAliasing::Fxaa, AntiAliasing::Msaa}) {
            const QImage image = grabIn(mode, mode == AntiAliasing::Fxaa ? "fxaa" : "msaa");
            const int mixedCount = mixedPixels(image, band);
            // Where the outline runs along a row or column exactly, there is nothing to mix.
            QVERIFY2(mixedCount > outline / 2,
                     qPrintable(QStringLiteral("%1 mixed pixels along an outline of %2")
                                    .arg(mixedCount)
                                    .arg(outline)));
        }
    }

    void fxaaChangesNothingAwayFromEdges() {
        showOneSphere();
        const QImage none = grabIn(AntiAliasing::None, "none");
        const QImage fxaa = grabIn(AntiAliasing::Fxaa, "fxaa");
        const std::vector<bool> band =
            edgeBand(backgroundMask(none, background()), none.width(), none.height(), 1);
        int changed = 0;
        for (int y = 0; y < none.height(); ++y)
            for (int x = 0; x < none.width(); ++x) {
                const QRgb a = none.pixel(x, y), b = fxaa.pixel(x, y);
                if (a == b)
                    continue;
                ++changed;
                const QString where = QStringLiteral("(%1, %2)").arg(x).arg(y);
                // A flat 3×3 neighbourhood (the background, most of the inside) has no edge.
                bool flat = true;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        flat = flat && none.pixel(std::clamp(x + dx, 0, none.width() - 1),
                                                  std::clamp(y + dy, 0, none.height() - 1)) == a;
                QVERIFY2(!flat, qPrintable(where));
                // Off the silhouette only the steep shading just inside the rim can pass for a
                // faint edge (measured: 4 of 255 at most).
                if (!band[std::size_t(y) * none.width() + x])
                    QVERIFY2(std::abs(qRed(a) - qRed(b)) <= 6 &&
                                 std::abs(qGreen(a) - qGreen(b)) <= 6 && qBlue(a) == qBlue(b),
                             qPrintable(where));
            }
        QVERIFY(changed > 0);
    }

    void anExportedImageIsAntiAliasedAsTheView() {
        showOneSphere();
        views::ImageRequest request;
        request.width = 240;
        request.height = 180;
        request.transparent = true;
        // Where nothing is drawn alpha is 0: the alpha of a silhouette pixel is its coverage.
        const auto coverageValues = [&](AntiAliasing mode) {
            view().setAntiAliasing(mode);
            const QImage image = view().renderImage(request);
            std::vector<bool> seen(256, false);
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x)
                    seen[image.pixelColor(x, y).alpha()] = true;
            return int(std::count(seen.begin() + 1, seen.end() - 1, true));
        };
        QCOMPARE(coverageValues(AntiAliasing::None), 0);
        QVERIFY(coverageValues(AntiAliasing::Fxaa) > 10);
        QVERIFY(coverageValues(AntiAliasing::Msaa) > 2);
    }

    void fxaaTilesJoinAsTheWholeImage() {
        // Spheres everywhere, some cut by tile borders.
        std::mt19937 random(11);
        std::uniform_real_distribution<double> coordinate(0.0, 10.0);
        std::vector<glm::dvec3> positions;
        for (int i = 0; i < 40; ++i)
            positions.push_back({coordinate(random), coordinate(random), coordinate(random)});
        view().setParticleTypes(yellowType(0.9));
        view().setFrame(
            frameAt(positions, model::Box(glm::dvec3(0.0), glm::dmat3(10.0), {true, true, true})));
        view().setShowLegend(false);
        view().setAntiAliasing(AntiAliasing::Fxaa);
        views::ImageRequest request;
        request.width = 330;
        request.height = 250;
        const QImage whole = view().renderImage(request);
        request.maxTileSide = 64; // 6 × 4 tiles, each drawn with FXAA's reach around it
        const QImage tiled = view().renderImage(request);
        QCOMPARE(tiled.size(), whole.size());
        // Sub-frusta change a colour's last bit at most (ParticleViewTest); FXAA may pass
        // such a difference on, or rarely tip an edge decision.
        int mixedCount = 0;
        for (int y = 0; y < whole.height(); ++y)
            for (int x = 0; x < whole.width(); ++x)
                mixedCount += mixed(whole.pixel(x, y), background());
        const tests::ImageDifference d = tests::differenceOf(whole, tiled, 2);
        QVERIFY2(mixedCount > 500, "too few smoothed edges to compare");
        QVERIFY2(d.loud <= 5, qPrintable(QStringLiteral("%1 pixels differ by more than 2, up to %2")
                                             .arg(d.loud)
                                             .arg(d.largest)));
    }
};

int main(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(ParticleView::defaultSurfaceFormat());
    QApplication app(argc, argv);
    AntiAliasingTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "AntiAliasingTest.moc"
