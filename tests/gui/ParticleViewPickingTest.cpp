// Picking and selection in the ParticleView, headless (xvfb-run, Mesa llvmpipe): a click on
// the pixel where a sphere projects picks exactly it, between spheres nothing; Ctrl+drag
// selects the particles whose centres project into the box; a drag still orbits; the
// selection follows particle IDs through frames; selected spheres get a halo around them
// while their own pixels keep their colour, with and without occlusion culling, and hidden
// ones get none; resting the mouse shows a tooltip and the hover halo and signals the hover,
// and what other views brush gets hover halos. Cluster ellipsoids
// are picked, toggled, boxed, hovered and haloed as their clusters, velocity arrows as their
// particles; particles the file shapes as ellipsoids or sizes by a radius column are drawn
// and picked so. Any GL debug error fails the test. Set COALESCE_SCREENSHOT_DIR to keep every
// grabbed image.

#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"
#include "tests/support/FrameBuilder.h"
#include "tests/support/HandBuiltClusterRun.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/HighlightColours.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QDir>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

using namespace coalesce;
using views::ParticleView;
using PickMode = views::ParticleView::PickMode;

namespace {

using tests::redAndBlueTypes;

std::shared_ptr<const model::ParticleFrame> frameOf(std::vector<glm::dvec3> positions,
                                                    std::int64_t firstId = 1) {
    auto frame = std::make_shared<model::ParticleFrame>(
        tests::frameOfParticles(model::Box(), std::move(positions), firstId, {}, {"R", "B"}));
    for (std::size_t i = 0; i < frame->size(); ++i)
        frame->typeIndices[i] = std::uint32_t(i % 2);
    frame->validate("test frame");
    return frame;
}

// Looking down −z at `target`: screen x = world x, screen y = −world y.
views::CameraState topDown(double distance, const glm::dvec3& target = {}) {
    views::CameraState state;
    state.target = target;
    state.distance = distance;
    state.yaw = std::numbers::pi / 2.0;
    state.pitch = std::numbers::pi / 2.0;
    return state;
}

bool near(QRgb pixel, const QColor& colour, int tolerance) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}

using Indices = std::vector<std::size_t>;

} // namespace

class ParticleViewPickingTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT

public:
    ParticleViewPickingTest() : ParticleViewFixture(QStringLiteral("picking-")) {}

private:
    // Where `world` projects, in widget (logical) pixels as mouse events give them.
    QPoint widgetPoint(const glm::dvec3& world) {
        const glm::dvec3 s = view_->camera().project(world);
        const double ratio = view_->devicePixelRatioF();
        return QPoint(int(std::floor(s.x / ratio)), int(std::floor(s.y / ratio)));
    }

    // On-screen radius in device pixels of a sphere of `radius` at `centre`.
    double pixelRadius(const glm::dvec3& centre, double radius) {
        const auto& camera = view_->camera();
        return glm::length(
            glm::dvec2(camera.project(centre + radius * camera.right()) - camera.project(centre)));
    }

    void move(const QPoint& to, Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers) {
        QMouseEvent event(QEvent::MouseMove, QPointF(to), view_->mapToGlobal(QPointF(to)),
                          Qt::NoButton, buttons, modifiers);
        QApplication::sendEvent(view_.get(), &event);
    }

    // Three spheres in a row along x, 4 apart, radius 1, seen from above.
    void showRow() {
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf({{-4.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}}));
        view().setShowLegend(false);
        view().setShowBox(false);
        view().setCameraState(topDown(20.0));
        grab();
    }

    // `frame` in red and blue types, without legend or box, seen orthographically from
    // above at `distance`; the grabbed image (saved under `tag`).
    QImage showFromAbove(std::shared_ptr<const model::ParticleFrame> frame, double distance,
                         const QString& tag) {
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(std::move(frame));
        view().setShowLegend(false);
        view().setShowBox(false);
        views::CameraState camera = topDown(distance);
        camera.projection = views::Projection::Orthographic;
        view().setCameraState(camera);
        return grab(tag);
    }

    // showRow's spheres moving at speed 2 along +y, −y and +x, orthographic, with velocity
    // arrows: each 3 long, its shaft (radius 0.25) beyond the sphere from 1 to 1.95.
    void showMovingRowWithArrows() {
        auto frame = std::make_shared<model::ParticleFrame>(
            *frameOf({{-4.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}}));
        frame->velocities = {{0.0, 2.0, 0.0}, {0.0, -2.0, 0.0}, {2.0, 0.0, 0.0}};
        view().setShowVelocityArrows(true);
        showFromAbove(frame, 25.0, QStringLiteral("arrows"));
        QCOMPARE(view().velocityArrowCount(), 3u);
    }

    // Where particle `i`'s arrow is `distance` from its centre along its velocity.
    QPoint onArrow(std::size_t i, double distance) {
        const model::ParticleFrame& frame = *view().frame();
        return widgetPoint(frame.positions[i] + distance * glm::normalize(frame.velocities[i]));
    }

    // The hand-built run's frame 0 as ellipsoids, seen from above: cluster 1 (IDs 1-3) about
    // (1, 2, 3), cluster 2 (IDs 4-8, indices 3-7) about (9.5, 4, 5) with semi-axes 1.6, 1.2, 1
    // along x, y, z; vapour 9 and 10 stay spheres.
    void showClusterEllipsoids() {
        const auto run = tests::handBuiltClusterRun();
        view().setParticleTypes(redAndBlueTypes(0.3));
        view().setFrame(tests::handBuiltFrameZero());
        view().setClusterRun(run);
        view().setColouring(
            views::Colouring::byClusters(views::Colouring::Source::Cluster, run->info().title));
        view().setShowClusterEllipsoids(true);
        view().setShowLegend(false);
        view().setShowBox(false);
        // Orthographic: silhouettes are the semi-axes in the image, whatever the depth.
        views::CameraState camera = topDown(30.0, {7.0, 4.0, 5.0});
        camera.projection = views::Projection::Orthographic;
        view().setCameraState(camera);
        grab();
        QCOMPARE(view().clusterEllipsoidCount(), 2u);
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void clickingASpherePicksItAndBetweenSpheresNothing() {
        showRow();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        for (std::size_t i = 0; i < 3; ++i) {
            const QPoint at = widgetPoint(view().frame()->positions[i]);
            QCOMPARE(view().particleAt(at), std::optional<std::size_t>(i));
            QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, at);
            QCOMPARE(picked.size(), 1);
            QCOMPARE(picked.takeFirst().at(0).value<Indices>(), Indices{i});
        }
        // Halfway between two spheres (2 units from each centre, radius 1): nothing.
        const QPoint between = widgetPoint({2.0, 0.0, 0.0});
        QCOMPARE(view().particleAt(between), std::nullopt);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, between);
        QCOMPARE(picked.size(), 1);
        const QList<QVariant> cleared = picked.takeFirst();
        QVERIFY(cleared.at(0).value<Indices>().empty());
        QCOMPARE(cleared.at(1).value<PickMode>(), PickMode::Replace);
    }

    void pickingFollowsTheSilhouetteToItsEdge() {
        showRow();
        const glm::dvec3 centre = view().frame()->positions[1];
        const double r = pixelRadius(centre, 1.0);
        const glm::dvec3 s = view().camera().project(centre);
        const double ratio = view().devicePixelRatioF();
        // Just inside and just outside the silhouette on the +x side.
        const QPointF inside((s.x + r - 1.5) / ratio, s.y / ratio);
        const QPointF outside((s.x + r + 1.5) / ratio, s.y / ratio);
        QCOMPARE(view().particleAt(inside), std::optional<std::size_t>(1));
        QCOMPARE(view().particleAt(outside), std::nullopt);
    }

    void ctrlClickTogglesOneParticleAndBesideAllChangesNothing() {
        showRow();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier,
                          widgetPoint(view().frame()->positions[2]));
        QCOMPARE(picked.size(), 1);
        QCOMPARE(picked.at(0).at(0).value<Indices>(), Indices{2});
        QCOMPARE(picked.at(0).at(1).value<PickMode>(), PickMode::Toggle);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier,
                          widgetPoint({2.0, 0.0, 0.0}));
        QCOMPARE(picked.size(), 1);
    }

    void ctrlDragSelectsTheParticlesCentredInTheBox() {
        std::vector<glm::dvec3> grid;
        for (int y = -3; y <= 3; ++y)
            for (int x = -5; x <= 5; ++x)
                grid.emplace_back(1.7 * x, 1.7 * y, 0.3 * ((x + y) % 3));
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(frameOf(grid));
        view().setShowLegend(false);
        view().setCameraState(topDown(40.0));
        grab();
        const QPoint from(120, 90), to(270, 200);
        const views::CameraState before = view().cameraState();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        QTest::mousePress(&view(), Qt::LeftButton, Qt::ControlModifier, from);
        move(QPoint(200, 150), Qt::LeftButton, Qt::ControlModifier);
        move(to, Qt::LeftButton, Qt::ControlModifier);
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::ControlModifier, to);
        QCOMPARE(picked.size(), 1);
        Indices expected;
        const double ratio = view().devicePixelRatioF();
        for (std::size_t i = 0; i < grid.size(); ++i) {
            const glm::dvec3 s = view().camera().project(grid[i]);
            if (s.x >= from.x() * ratio && s.x <= to.x() * ratio && s.y >= from.y() * ratio &&
                s.y <= to.y() * ratio)
                expected.push_back(i);
        }
        QVERIFY(expected.size() > 4 && expected.size() < grid.size() / 2);
        QCOMPARE(picked.at(0).at(0).value<Indices>(), expected);
        QCOMPARE(picked.at(0).at(1).value<PickMode>(), PickMode::Replace);
        QVERIFY(view().cameraState() == before); // the box does not orbit
    }

    void aDragOrbitsAndPicksNothing() {
        showRow();
        const views::CameraState before = view().cameraState();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        const QPoint at = widgetPoint(view().frame()->positions[1]);
        QTest::mousePress(&view(), Qt::LeftButton, Qt::NoModifier, at);
        move(at + QPoint(20, 0), Qt::LeftButton, Qt::NoModifier);
        // Back next to where it started: still a drag.
        move(at + QPoint(1, 0), Qt::LeftButton, Qt::NoModifier);
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::NoModifier, at + QPoint(1, 0));
        QVERIFY(!(view().cameraState() == before));
        QCOMPARE(picked.size(), 0);
    }

    void theSelectionFollowsParticleIdsThroughFrames() {
        showRow();
        view().setSelectedIds({2, 3});
        QCOMPARE(view().selectedParticles(), (Indices{1, 2}));
        // The next frame lists the particles in another order and lacks ID 3.
        auto next = std::make_shared<model::ParticleFrame>(*view().frame());
        std::reverse(next->ids.begin(), next->ids.end());
        next->ids[0] = 7; // was ID 3
        view().setFrame(next);
        QCOMPARE(view().selectedParticles(), (Indices{1}));
        QCOMPARE(view().frame()->ids[1], 2);
    }

    void selectedSpheresGetAHaloAndKeepTheirColour_data() {
        QTest::addColumn<bool>("culling");
        QTest::newRow("culling") << true;
        QTest::newRow("no culling") << false;
    }

    void selectedSpheresGetAHaloAndKeepTheirColour() {
        QFETCH(bool, culling);
        view().setOcclusionCulling(culling);
        // A smaller-looking sphere right behind the middle one is hidden by it entirely.
        view().setParticleTypes(redAndBlueTypes());
        view().setFrame(
            frameOf({{-4.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {4.0, 0.0, 0.0}, {0.0, 0.0, -2.0}}));
        view().setShowLegend(false);
        view().setShowBox(false);
        view().setCameraState(topDown(20.0));
        const QImage plain = grab(QStringLiteral("plain"));

        view().setSelectedIds({4}); // the hidden one: nothing of it shows, nor a halo
        QVERIFY(grab(QStringLiteral("hidden")) == plain);

        view().setSelectedIds({2}); // the middle one, on the view axis: a round silhouette
        const QImage selected = grab(QStringLiteral("selected"));
        const QColor halo = views::kSelectionHaloColour;
        const glm::dvec3 centre = view().frame()->positions[1];
        const glm::dvec3 s = view().camera().project(centre);
        const double r = pixelRadius(centre, 1.0);
        int haloPixels = 0, ring = 0;
        for (int y = 0; y < selected.height(); ++y)
            for (int x = 0; x < selected.width(); ++x) {
                const double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - glm::dvec2(s));
                const QRgb before = plain.pixel(x, y), after = selected.pixel(x, y);
                if (d < r - 1.5 || d > r + 4.5) {
                    // The sphere's own pixels, the other spheres and the background.
                    QVERIFY2(before == after,
                             qPrintable(QStringLiteral("changed at %1, %2").arg(x).arg(y)));
                } else if (d > r + 0.75 && d < r + 2.0) {
                    ++ring;
                    haloPixels += near(after, halo, 40);
                }
            }
        QVERIFY(ring > 20);
        QVERIFY2(haloPixels == ring,
                 qPrintable(QStringLiteral("%1 of %2").arg(haloPixels).arg(ring)));
        view().setSelectedIds({});
        QVERIFY(grab(QStringLiteral("cleared")) == plain);
    }

    void clickingAnEllipsoidPicksItsCluster() {
        showClusterEllipsoids();
        QSignalSpy clusters(&view(), &ParticleView::clusterPicked);
        QSignalSpy particles(&view(), &ParticleView::particlesPicked);
        // Inside the silhouette but beside every hidden member.
        const QPoint at = widgetPoint({10.6, 4.4, 5.0});
        QCOMPARE(view().clusterEllipsoidAt(at), std::optional<std::size_t>(1));
        QCOMPARE(view().particleAt(at), std::nullopt);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(clusters.size(), 1);
        QCOMPARE(clusters.at(0).at(0).value<std::size_t>(), 0u); // the run's frame
        QCOMPARE(clusters.at(0).at(1).value<std::uint32_t>(), 2u);
        QCOMPARE(clusters.at(0).at(2).value<Indices>(), (Indices{3, 4, 5, 6, 7}));
        QCOMPARE(clusters.at(0).at(3).value<PickMode>(), PickMode::Replace);
        // Past the ellipsoid's end along x (1.6): the background.
        const QPoint beside = widgetPoint({11.3, 4.0, 5.0});
        QCOMPARE(view().clusterEllipsoidAt(beside), std::nullopt);
        // A vapour sphere is still a particle.
        QCOMPARE(view().particleAt(widgetPoint({5.0, 8.0, 5.0})), std::optional<std::size_t>(8));
        QCOMPARE(particles.size(), 0);
    }

    void ctrlClickTogglesAWholeCluster() {
        showClusterEllipsoids();
        QSignalSpy clusters(&view(), &ParticleView::clusterPicked);
        const QPoint at = widgetPoint({9.5, 4.6, 5.0});
        // Two of five members selected: not the cluster's selection yet, so the rest joins.
        view().setSelectedIds({5, 6});
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, at);
        QCOMPARE(clusters.size(), 1);
        QCOMPARE(clusters.at(0).at(2).value<Indices>(), (Indices{3, 6, 7}));
        QCOMPARE(clusters.at(0).at(3).value<PickMode>(), PickMode::Toggle);
        // Four of five: the cluster counts as selected, and its selected members leave.
        view().setSelectedIds({4, 5, 6, 7});
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, at);
        QCOMPARE(clusters.size(), 2);
        QCOMPARE(clusters.at(1).at(2).value<Indices>(), (Indices{3, 4, 5, 6}));
    }

    void ctrlDragSelectsTheMembersOfTheEllipsoidsCentredInTheBox() {
        showClusterEllipsoids();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        // Around cluster 2's centre and vapour particle 9 (index 8), not cluster 1.
        const QPoint from = widgetPoint({4.0, 9.0, 5.0}), to = widgetPoint({11.0, 3.0, 5.0});
        QTest::mousePress(&view(), Qt::LeftButton, Qt::ControlModifier, from);
        move(to, Qt::LeftButton, Qt::ControlModifier);
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::ControlModifier, to);
        QCOMPARE(picked.size(), 1);
        QCOMPARE(picked.at(0).at(0).value<Indices>(), (Indices{3, 4, 5, 6, 7, 8}));
    }

    void aSelectedEllipsoidGetsAHaloAndTheHoveredOneATooltip() {
        showClusterEllipsoids();
        const QImage plain = grab(QStringLiteral("ellipsoids"));
        const glm::dvec3 centre(9.5, 4.0, 5.0);
        // The first pixel whose centre lies past the end of the long axis (1.6), and the
        // halo (2.5 pixels wide) on the next one.
        const glm::dvec3 s = view().camera().project(centre);
        const double pixelsPerUnit =
            view().camera().project(centre + glm::dvec3(1.0, 0.0, 0.0)).x - s.x;
        const int edge = int(s.x + 1.6 * pixelsPerUnit + 0.5);
        const int y = int(s.y);
        // Its members' IDs alone halo nothing (they are not drawn); the cluster does.
        view().setSelectedIds({4, 5, 6, 7, 8});
        QCOMPARE(grab(), plain);
        view().setSelectedClusters(1, {2}); // cluster 2 of another frame: nothing
        QCOMPARE(grab(), plain);
        view().setSelectedClusters(0, {2});
        QCOMPARE(view().selectedClusterEllipsoids(), Indices{1});
        const QImage selected = grab(QStringLiteral("ellipsoid-selected"));
        QVERIFY(near(selected.pixel(edge + 1, y), views::kSelectionHaloColour, 40));
        QCOMPARE(selected.pixel(edge - 3, y), plain.pixel(edge - 3, y)); // its own colour stays
        QCOMPARE(selected.pixel(edge + 12, y), plain.pixel(edge + 12, y));

        view().setSelectedIds({});
        view().setSelectedClusters(0, {});
        // Brushed from another view: the hover halo.
        view().setBrushedClusters(0, {2});
        QCOMPARE(view().brushedClusterEllipsoids(), Indices{1});
        const QImage brushed = grab(QStringLiteral("ellipsoid-brushed"));
        QVERIFY(near(brushed.pixel(edge + 1, y), views::kHoverColour, 40));
        view().setBrushedClusters(0, {});
        QCOMPARE(grab(), plain);
        const QPoint at = widgetPoint({10.6, 4.4, 5.0});
        move(at, Qt::NoButton, Qt::NoModifier);
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredClusterEllipsoid(), std::optional<std::size_t>(1),
                                  5000);
        QCOMPARE(view().hoveredParticle(), std::nullopt);
        QTRY_VERIFY_WITH_TIMEOUT(QToolTip::isVisible(), 5000);
        QVERIFY2(QToolTip::text() == QStringLiteral("cluster 2 · 5 particles · Rg 1.2 · track 1"),
                 qPrintable(QToolTip::text()));
        const QImage hovered = grab(QStringLiteral("ellipsoid-hovered"));
        QVERIFY(near(hovered.pixel(edge + 1, y), views::kHoverColour, 40));
    }

    // LAMMPS's shape columns (diameters 3, 1, 1): particle 0 long along x, particle 1 turned
    // a quarter about z, so long along y; seen from above, orthographic.
    void particleEllipsoidsAreDrawnAndPickedElongatedAlongTheirOrientation() {
        auto frame = std::make_shared<model::ParticleFrame>(*frameOf({{-4, 0, 0}, {4, 0, 0}}));
        frame->columns = {{"shapex", {3, 3}},         {"shapey", {1, 1}}, {"shapez", {1, 1}},
                          {"quatw", {1, 0.7071068f}}, {"quati", {0, 0}},  {"quatj", {0, 0}},
                          {"quatk", {0, 0.7071068f}}};
        const QImage image = showFromAbove(frame, 20.0, QStringLiteral("particle-ellipsoids"));
        const QRgb background = image.pixel(2, 2);
        const auto pixelAt = [&](const glm::dvec3& world) {
            const glm::dvec3 s = view().camera().project(world);
            return image.pixel(int(s.x), int(s.y));
        };
        const auto isRed = [](QRgb p) { return qRed(p) > qBlue(p) + 40; };
        const auto isBlue = [](QRgb p) { return qBlue(p) > qRed(p) + 40; };
        // Beyond the sphere a type radius of 1 would draw, within the long semi-axis 1.5.
        QVERIFY(isRed(pixelAt({-4 + 1.3, 0, 0})));
        QVERIFY(isRed(pixelAt({-4 - 1.3, 0, 0})));
        QCOMPARE(pixelAt({-4, 0.8, 0}), background); // the short semi-axis is 0.5
        QVERIFY(isBlue(pixelAt({4, 1.3, 0})));
        QVERIFY(isBlue(pixelAt({4, -1.3, 0})));
        QCOMPARE(pixelAt({4 + 0.8, 0, 0}), background);

        // Picking casts the same ellipsoids.
        QCOMPARE(view().particleAt(widgetPoint({-4 + 1.3, 0, 0})), std::optional<std::size_t>(0));
        QCOMPARE(view().particleAt(widgetPoint({4, 1.3, 0})), std::optional<std::size_t>(1));
        QCOMPARE(view().particleAt(widgetPoint({4 + 0.8, 0, 0})), std::nullopt);
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, widgetPoint({4, 1.3, 0}));
        QCOMPARE(picked.size(), 1);
        QCOMPARE(picked.takeFirst().at(0).value<Indices>(), Indices{1});

        // Ctrl+drag around an ellipsoid's centre selects its particle.
        const QPoint from = widgetPoint({2, 2, 0}), to = widgetPoint({6, -2, 0});
        QTest::mousePress(&view(), Qt::LeftButton, Qt::ControlModifier, from);
        move(widgetPoint({4, 0, 0}), Qt::LeftButton, Qt::ControlModifier);
        move(to, Qt::LeftButton, Qt::ControlModifier);
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::ControlModifier, to);
        QCOMPARE(picked.size(), 1);
        QCOMPARE(picked.at(0).at(0).value<Indices>(), Indices{1});

        // Moving ellipsoids get their velocity arrows.
        auto moving = std::make_shared<model::ParticleFrame>(*frame);
        moving->velocities = {{1, 0, 0}, {0, 1, 0}};
        view().setFrame(moving);
        view().setShowVelocityArrows(true);
        grab(QStringLiteral("particle-ellipsoids-moving"));
        QCOMPARE(view().velocityArrowCount(), 2u);
    }

    // A radius column sizes each sphere, picking included, instead of the type radius (1).
    void radiusColumnSizesEachParticle() {
        auto frame = std::make_shared<model::ParticleFrame>(*frameOf({{-4, 0, 0}, {4, 0, 0}}));
        frame->columns = {{"radius", {2.0f, 0.5f}}};
        const QImage image = showFromAbove(frame, 20.0, QStringLiteral("radius-column"));
        const QRgb background = image.pixel(2, 2);
        const glm::dvec3 s = view().camera().project({-4 + 1.7, 0, 0});
        QVERIFY(qRed(image.pixel(int(s.x), int(s.y))) >
                qBlue(image.pixel(int(s.x), int(s.y))) + 40);
        const glm::dvec3 t = view().camera().project({4 + 0.8, 0, 0});
        QCOMPARE(image.pixel(int(t.x), int(t.y)), background);
        QCOMPARE(view().particleAt(widgetPoint({-4 + 1.7, 0, 0})), std::optional<std::size_t>(0));
        QCOMPARE(view().particleAt(widgetPoint({4 + 0.8, 0, 0})), std::nullopt);
        QCOMPARE(view().particleAt(widgetPoint({4 + 0.3, 0, 0})), std::optional<std::size_t>(1));
    }

    void clickingAVelocityArrowPicksItsParticle() {
        showMovingRowWithArrows();
        QSignalSpy picked(&view(), &ParticleView::particlesPicked);
        for (std::size_t i = 0; i < 3; ++i) {
            const QPoint shaft = onArrow(i, 1.5);
            QCOMPARE(view().particleAt(shaft), std::optional<std::size_t>(i));
            QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, shaft);
            QCOMPARE(picked.size(), 1);
            QList<QVariant> signal = picked.takeFirst();
            QCOMPARE(signal.at(0).value<Indices>(), Indices{i});
            QCOMPARE(signal.at(1).value<PickMode>(), PickMode::Replace);
            QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, onArrow(i, 2.3));
            QCOMPARE(picked.size(), 1);
            signal = picked.takeFirst();
            QCOMPARE(signal.at(0).value<Indices>(), Indices{i});
            QCOMPARE(signal.at(1).value<PickMode>(), PickMode::Toggle);
            // Past the tip: nothing.
            QCOMPARE(view().particleAt(onArrow(i, 3.3)), std::nullopt);
        }
        // Without arrows the shaft's pixel is background.
        view().setShowVelocityArrows(false);
        QCOMPARE(view().particleAt(onArrow(1, 1.5)), std::nullopt);
    }

    void restingTheMouseOnAVelocityArrowHoversItsParticle() {
        showMovingRowWithArrows();
        move(onArrow(1, 1.5), Qt::NoButton, Qt::NoModifier);
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredParticle(), std::optional<std::size_t>(1), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(QToolTip::isVisible(), 5000);
        QVERIFY2(QToolTip::text() == QStringLiteral("ID 2 · B · (0, 0, 0)"),
                 qPrintable(QToolTip::text()));
        // The hover halo is the sphere's: beside it, on the side away from the arrow.
        const QImage hovered = grab(QStringLiteral("arrow-hovered"));
        const glm::dvec3 centre = view().frame()->positions[1];
        const glm::dvec2 c(view().camera().project(centre));
        const glm::dvec2 edge(view().camera().project(centre + glm::dvec3(0.0, 1.0, 0.0)));
        const glm::dvec2 halo = edge + 1.2 * glm::normalize(edge - c);
        QVERIFY(near(hovered.pixel(int(halo.x), int(halo.y)), views::kHoverColour, 40));
    }

    void theBrushOfOtherViewsGetsHoverHalosBesideTheSelection() {
        showRow();
        const QImage plain = grab();
        view().setSelectedIds({2});
        view().setBrushedIds({1, 3}); // the outer two
        QCOMPARE(view().brushedParticles(), (Indices{0, 2}));
        const QImage brushed = grab(QStringLiteral("brushed"));
        const auto beside = [&](std::size_t i, double side) {
            const glm::dvec3 centre = view().frame()->positions[i];
            const glm::dvec3 s = view().camera().project(centre);
            return brushed.pixel(int(s.x + side * (pixelRadius(centre, 1.0) + 1.2)), int(s.y));
        };
        QVERIFY(near(beside(0, -1.0), views::kHoverColour, 40));
        QVERIFY(near(beside(2, 1.0), views::kHoverColour, 40));
        QVERIFY(near(beside(1, 1.0), views::kSelectionHaloColour, 40));
        view().setBrushedIds({});
        view().setSelectedIds({});
        QCOMPARE(grab(), plain);
    }

    void restingTheMouseSignalsTheHoverOnceEachChange() {
        showRow();
        QSignalSpy hovers(&view(), &ParticleView::hoverChanged);
        move(widgetPoint(view().frame()->positions[1]), Qt::NoButton, Qt::NoModifier);
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredParticle(), std::optional<std::size_t>(1), 5000);
        QCOMPARE(hovers.size(), 1);
        move(widgetPoint({2.0, 0.0, 0.0}), Qt::NoButton, Qt::NoModifier); // between spheres
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredParticle(), std::nullopt, 5000);
        QCOMPARE(hovers.size(), 2);
    }

    void restingTheMouseShowsTheParticleInATooltip() {
        showRow();
        const QImage plain = grab();
        const glm::dvec3 centre = view().frame()->positions[1];
        const QPoint at = widgetPoint(centre);
        move(at, Qt::NoButton, Qt::NoModifier);
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredParticle(), std::optional<std::size_t>(1), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(QToolTip::isVisible(), 5000);
        QVERIFY2(QToolTip::text() == QStringLiteral("ID 2 · B · (0, 0, 0)"),
                 qPrintable(QToolTip::text()));
        // The hover halo: beside the sphere the image changes, in another colour.
        const QImage hovered = grab(QStringLiteral("hovered"));
        const glm::dvec3 s = view().camera().project(centre);
        const double r = pixelRadius(centre, 1.0);
        const int x = int(s.x + r + 1.2), y = int(s.y);
        QVERIFY(plain.pixel(x, y) != hovered.pixel(x, y));
        QVERIFY(near(hovered.pixel(x, y), views::kHoverColour, 40));
        // Pressing a button ends it.
        QTest::mousePress(&view(), Qt::LeftButton, Qt::NoModifier, at);
        QTRY_VERIFY_WITH_TIMEOUT(!QToolTip::isVisible(), 5000);
        QTest::mouseRelease(&view(), Qt::LeftButton, Qt::NoModifier, at);
    }
};

int main(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    qRegisterMetaType<Indices>();
    qRegisterMetaType<std::size_t>("std::size_t");
    qRegisterMetaType<std::uint32_t>("std::uint32_t");
    ParticleViewPickingTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ParticleViewPickingTest.moc"
