// Cluster ellipsoids coloured by tendency in the ParticleView, headless (xvfb-run, Mesa
// llvmpipe): at the frame where one cluster kept its size, one grew and one shrank, the pixels
// at their centres show the steady, growing and decaying colours of the view settings (measured
// from the rendered image, lighting allowed for), a user's colour replaces its default, the
// legend shows the three colours, and without the setting the ellipsoids keep their track
// colours. Any GL debug error fails the test. Set COALESCE_SCREENSHOT_DIR to keep the images.

#include "model/data/ClusterRun.h"
#include "tests/support/FrameBuilder.h"
#include "tests/support/HandBuiltClusterRun.h"
#include "tests/support/LitColour.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QTest>
#include <numbers>

using namespace coalesce;
using tests::describePixel;
using tests::showsColour;
using views::Colouring;
using views::ParticleView;

namespace {

const glm::dvec3 kSteadyCentre{-6.0, 0.0, 0.0};
const glm::dvec3 kGrowingCentre{0.0, 0.0, 0.0};
const glm::dvec3 kDecayingCentre{6.0, 0.0, 0.0};

// Two frames (steps 0 and 100) of IDs 1..14; at frame 1 track 0 = {1..4} is steady, track 1
// grows from {5..8} by 13 and 14 (+50 %), track 2 shrinks from {9..12} to {9, 10} (−50 %).
std::shared_ptr<const model::ClusterRun> tendencyRun() {
    const std::vector<std::int64_t> ids{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
    model::ClusterLabelSeries labels;
    labels.append(ids,
                  model::ClusterLabels::fromLabels({1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 0, 0}, 3));
    labels.append(ids,
                  model::ClusterLabels::fromLabels({1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 0, 0, 2, 2}, 3));
    const auto records = [](std::uint32_t growing, std::uint32_t decaying) {
        return std::vector<model::ClusterRecord>{
            tests::handBuiltRecord(1, 4, kSteadyCentre, 1.0, {1.5, 1.5, 1.5}),
            tests::handBuiltRecord(2, growing, kGrowingCentre, 1.0, {1.5, 1.5, 1.5}),
            tests::handBuiltRecord(3, decaying, kDecayingCentre, 1.0, {1.5, 1.5, 1.5})};
    };
    std::vector<model::ClusterProperties> properties;
    properties.emplace_back(records(4, 4), "frame 0");
    properties.emplace_back(records(6, 2), "frame 1");
    model::ClusterTracks tracks({{0, 1, 2}, {0, 1, 2}}, {0, 0, 0}, {{4, 4}, {4, 6}, {4, 2}}, {});
    std::vector<model::FrameObservables> frames(2);
    frames[1].timestep = 100;
    model::ClusterRunInfo info;
    info.name = "tendency";
    info.kind = "distance";
    info.parameters = "cutoff=1.5";
    info.title = "distance d=1.5";
    return std::make_shared<const model::ClusterRun>(
        std::move(info), std::vector<std::int64_t>{0, 100}, std::move(labels),
        std::move(properties), std::move(tracks),
        model::FlowGroups({}, {0, 0, 0}, {{{}, {}}, {{}, {}}, {{}, {}}}),
        model::FlowGroupPositions(), model::Observables(2, std::move(frames), {}, {}));
}

// Frame 1's particles, each cluster's inside its ellipsoid, the vapour (11, 12) far above.
std::shared_ptr<const model::ParticleFrame> frameOne() {
    std::vector<glm::dvec3> positions;
    const auto add = [&](const glm::dvec3& centre, std::initializer_list<double> offsets) {
        for (const double dx : offsets)
            positions.push_back(centre + glm::dvec3(dx, 0.0, 0.0));
    };
    add(kSteadyCentre, {-0.6, -0.2, 0.2, 0.6});                            // 1..4
    add(kGrowingCentre, {-0.6, -0.2, 0.2, 0.6});                           // 5..8
    add(kDecayingCentre, {-0.3, 0.3});                                     // 9, 10
    positions.insert(positions.end(), {{0.0, 8.0, 0.0}, {2.0, 8.0, 0.0}}); // 11, 12
    add(kGrowingCentre, {-0.3, 0.3});                                      // 13, 14
    auto frame = std::make_shared<model::ParticleFrame>(tests::frameOfParticles(
        model::Box(), positions, 1, std::vector<std::uint32_t>(14, 1), {"R", "B"}));
    frame->timestep = 100;
    frame->validate("tendency frame");
    return frame;
}

} // namespace

class TendencyEllipsoidsTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT

public:
    TendencyEllipsoidsTest() : ParticleViewFixture(QStringLiteral("tendency-")) {}

private:
    // The run's frame 1 as track-coloured ellipsoids seen from above, orthographic.
    void showTendencies(bool tendency) {
        const auto run = tendencyRun();
        view().setParticleTypes(tests::redAndBlueTypes(0.3));
        view().setFrame(frameOne());
        view().setClusterRun(run);
        view().setColouring(Colouring::byClusters(Colouring::Source::Track, run->info().title));
        view().setShowClusterEllipsoids(true);
        view().setTendencyColours(tendency);
        view().setShowBox(false);
        view().setCameraState(tests::topDownCamera());
    }

    QRgb pixelAt(const QImage& image, const glm::dvec3& world) {
        const glm::dvec3 s = view().camera().project(world);
        return image.pixel(int(s.x), int(s.y));
    }

    // Pixels of the legend's corner (the top right, above the ellipsoids) within 3 of `colour`
    // in every channel.
    static int legendPixelsOf(const QImage& image, const glm::vec3& colour) {
        const glm::ivec3 wanted = glm::ivec3(glm::round(colour * 255.0f));
        int count = 0;
        for (int y = 0; y < image.height() / 3; ++y)
            for (int x = image.width() / 2; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                count += std::abs(qRed(p) - wanted.r) <= 3 && std::abs(qGreen(p) - wanted.g) <= 3 &&
                         std::abs(qBlue(p) - wanted.b) <= 3;
            }
        return count;
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void steadyGrowingAndDecayingClustersShowTheirColours() {
        showTendencies(true);
        view().setShowLegend(false);
        const QImage image = grab();
        QCOMPARE(view().clusterEllipsoidCount(), 3u);
        const model::ViewSettings& s = view().viewSettings();
        for (const auto& [centre, colour, name] :
             {std::tuple{kSteadyCentre, s.steadyColour, "steady"},
              std::tuple{kGrowingCentre, s.growingColour, "growing"},
              std::tuple{kDecayingCentre, s.decayingColour, "decaying"}}) {
            const QRgb pixel = pixelAt(image, centre);
            QVERIFY2(showsColour(pixel, colour),
                     qPrintable(QStringLiteral("%1: %2").arg(name, describePixel(pixel))));
        }
        // Green is not yellow, nor red: the three are told apart, not merely lit.
        QVERIFY(!showsColour(pixelAt(image, kGrowingCentre), s.steadyColour));
        QVERIFY(!showsColour(pixelAt(image, kDecayingCentre), s.steadyColour));
    }

    void aChosenColourReplacesItsDefault() {
        showTendencies(true);
        view().setShowLegend(false);
        model::ViewSettings settings = view().viewSettings();
        settings.growingColour = {0.1f, 0.3f, 0.9f};
        view().setViewSettings(settings);
        const QImage image = grab();
        const QRgb pixel = pixelAt(image, kGrowingCentre);
        QVERIFY2(showsColour(pixel, settings.growingColour), qPrintable(describePixel(pixel)));
        QVERIFY(showsColour(pixelAt(image, kSteadyCentre), settings.steadyColour));
    }

    void theLegendShowsTheTendencyColours() {
        showTendencies(true);
        view().setShowLegend(true);
        const QImage withTendency = grab();
        const model::ViewSettings& s = view().viewSettings();
        for (const glm::vec3& colour : {s.steadyColour, s.growingColour, s.decayingColour})
            QVERIFY2(legendPixelsOf(withTendency, colour) > 10,
                     qPrintable(QString::number(legendPixelsOf(withTendency, colour))));
        view().setTendencyColours(false);
        const QImage byTrack = grab(QStringLiteral("off"));
        QCOMPARE(legendPixelsOf(byTrack, s.growingColour), 0);
    }

    void withoutTendencyTheEllipsoidsKeepTheirTrackColours() {
        showTendencies(false);
        view().setShowLegend(false);
        const QImage image = grab();
        const QRgb pixel = pixelAt(image, kGrowingCentre);
        QVERIFY2(showsColour(pixel, Colouring::categoryColour(2)), // track 1
                 qPrintable(describePixel(pixel)));
        QVERIFY(!showsColour(pixel, view().viewSettings().growingColour));
    }
};

int main(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    TendencyEllipsoidsTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "TendencyEllipsoidsTest.moc"
