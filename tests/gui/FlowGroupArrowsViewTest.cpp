// Flow-group arrows in the ParticleView, headless (xvfb-run, Mesa llvmpipe): a group's arrow is
// drawn from its first frame t_e to its last t_v and at no other frame, at the interpolated place
// between its mean positions, in the colour of the share of its source cluster it carries
// (measured from the rendered image); clicking it emits flowGroupPicked, Ctrl+click a toggle;
// a selection of its molecules gives it a halo, resting the mouse on it a tooltip. Any GL debug
// error fails the test. Set COALESCE_SCREENSHOT_DIR to keep every grabbed image.

#include "tests/support/FlowGroupClusterRun.h"
#include "tests/support/LitColour.h"
#include "tests/support/ParticleViewFixture.h"
#include "views/FlowGroupArrows.h"
#include "views/HighlightColours.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <numbers>

using namespace coalesce;
using tests::describePixel;
using tests::kFlowFrom;
using tests::kFlowTo;
using tests::showsColour;
using views::ParticleView;
using PickMode = views::ParticleView::PickMode;

namespace {

// Where the arrow's middle lies at run frame `frame` (within [t_e, t_v]).
glm::dvec3 middleAt(std::size_t frame) {
    const double along = double(frame - kFlowFrom) / double(kFlowTo - kFlowFrom);
    return glm::mix(tests::kSourceCentre, tests::kTargetCentre, along);
}

bool near(QRgb pixel, const QColor& colour, int tolerance) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}

} // namespace

class FlowGroupArrowsViewTest : public QObject, public tests::ParticleViewFixture {
    Q_OBJECT

public:
    FlowGroupArrowsViewTest() : ParticleViewFixture(QStringLiteral("flow-arrows-")) {}

private:
    // The run with `movers` travelling molecules at `frame`, arrows on, seen from above,
    // orthographic; particles of radius 1 (so one molecule's arrow is 3 long).
    void showFlow(std::uint32_t movers, std::size_t frame) {
        view().setParticleTypes(tests::redAndBlueTypes(1.0));
        view().setClusterRun(tests::flowGroupClusterRun(movers));
        view().setShownFlowGroups({0});
        view().setShowFlowGroupArrows(true);
        view().setFrame(tests::flowGroupFrame(frame, movers));
        view().setShowLegend(false);
        view().setShowBox(false);
        view().setCameraState(tests::topDownCamera());
    }

    void showFrame(std::size_t frame, std::uint32_t movers) {
        view().setFrame(tests::flowGroupFrame(frame, movers));
    }

    QPointF screenPoint(const glm::dvec3& world) {
        const glm::dvec3 s = view().camera().project(world);
        const double ratio = view().devicePixelRatioF();
        return QPointF(s.x / ratio, s.y / ratio);
    }

    QRgb pixelAt(const QImage& image, const glm::dvec3& world) {
        const glm::dvec3 s = view().camera().project(world);
        return image.pixel(int(s.x), int(s.y));
    }

    void move(const QPoint& to) {
        QMouseEvent event(QEvent::MouseMove, QPointF(to), view().mapToGlobal(QPointF(to)),
                          Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&view(), &event);
    }

private Q_SLOTS:
    void init() { openView(); }
    void cleanup() { closeView(); }

    void anArrowIsDrawnOnlyFromTeToTvAtTheInterpolatedPlace() {
        showFlow(1, 0);
        const QRgb background = view().backgroundColour().rgb();
        const glm::vec3 colour = views::flowGroupColour(1.0 / 8.0);
        // The places the arrow passes between the clusters, at frames 2, 3 and 4.
        const std::vector<glm::dvec3> places{middleAt(2), middleAt(3), middleAt(4)};
        for (std::size_t f = 0; f < tests::kFlowFrames; ++f) {
            showFrame(f, 1);
            const QImage image = grab(QStringLiteral("frame%1").arg(f));
            const bool travelling = f >= kFlowFrom && f <= kFlowTo;
            QCOMPARE(view().flowGroupArrowCount(), travelling ? 1u : 0u);
            for (const glm::dvec3& place : places) {
                const QRgb pixel = pixelAt(image, place);
                if (travelling && place == middleAt(f))
                    QVERIFY2(showsColour(pixel, colour),
                             qPrintable(
                                 QStringLiteral("frame %1: %2").arg(f).arg(describePixel(pixel))));
                else
                    QVERIFY2(pixel == background,
                             qPrintable(QStringLiteral("frame %1 at x = %2: %3")
                                            .arg(f)
                                            .arg(place.x)
                                            .arg(describePixel(pixel))));
            }
        }
        // Switched off, or no group shown: nothing.
        showFrame(3, 1);
        view().setShowFlowGroupArrows(false);
        QCOMPARE(grab(QStringLiteral("off")).pixel(0, 0), background);
        QCOMPARE(view().flowGroupArrowCount(), 0u);
        view().setShowFlowGroupArrows(true);
        view().setShownFlowGroups({});
        QCOMPARE(pixelAt(grab(QStringLiteral("none-shown")), middleAt(3)), background);
        QCOMPARE(view().flowGroupArrowCount(), 0u);
    }

    void theColourFollowsTheShareOfItsSourceTheGroupCarries_data() {
        QTest::addColumn<int>("movers");
        QTest::newRow("one of eight") << 1;
        QTest::newRow("half") << 4;
        QTest::newRow("all") << 8;
    }

    void theColourFollowsTheShareOfItsSourceTheGroupCarries() {
        QFETCH(int, movers);
        showFlow(std::uint32_t(movers), 3);
        const QImage image = grab();
        const QRgb pixel = pixelAt(image, middleAt(3));
        QVERIFY2(showsColour(pixel, views::flowGroupColour(movers / 8.0)),
                 qPrintable(describePixel(pixel)));
        // Red for a small share, blue for all of it.
        if (movers == 1)
            QVERIFY(qRed(pixel) > 2 * qBlue(pixel));
        if (movers == 8)
            QVERIFY(qBlue(pixel) > 2 * qRed(pixel));
    }

    void clickingAnArrowPicksItsFlowGroup() {
        showFlow(2, 3);
        grab();
        QSignalSpy groups(&view(), &ParticleView::flowGroupPicked);
        QSignalSpy particles(&view(), &ParticleView::particlesPicked);
        const QPoint on = screenPoint(middleAt(3)).toPoint();
        QCOMPARE(view().flowGroupAt(on), std::optional<std::size_t>(0));
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, on);
        QCOMPARE(groups.size(), 1);
        QCOMPARE(groups.at(0).at(0).value<std::size_t>(), 0u);
        QCOMPARE(groups.at(0).at(1).value<PickMode>(), PickMode::Replace);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::ControlModifier, on);
        QCOMPARE(groups.size(), 2);
        QCOMPARE(groups.at(1).at(1).value<PickMode>(), PickMode::Toggle);
        QCOMPARE(particles.size(), 0);
        // Beside the arrow: the background clears the selection, no group.
        const QPoint beside = screenPoint(middleAt(3) + glm::dvec3(0.0, 3.0, 0.0)).toPoint();
        QCOMPARE(view().flowGroupAt(beside), std::nullopt);
        QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, beside);
        QCOMPARE(groups.size(), 2);
        QCOMPARE(particles.size(), 1);
    }

    void aSelectedArrowGetsAHaloAndTheHoveredOneATooltip() {
        showFlow(2, 3);
        const QImage plain = grab(QStringLiteral("plain"));
        // Just beyond the shaft's side (radius 0.3 · 2^(1/3) ≈ 0.38) across the arrow's middle.
        const glm::dvec3 middle = middleAt(3);
        const double pixelsPerUnit = view().camera().project(middle + glm::dvec3(1.0, 0.0, 0.0)).x -
                                     view().camera().project(middle).x;
        const glm::dvec3 s = view().camera().project(middle);
        const int x = int(s.x);
        const int edge = int(s.y - 0.3 * std::cbrt(2.0) * pixelsPerUnit); // y grows downwards
        view().setSelectedIds({1, 2});
        QCOMPARE(view().selectedFlowGroups(), std::vector<std::size_t>{0});
        const QImage selected = grab(QStringLiteral("selected"));
        QVERIFY2(near(selected.pixel(x, edge - 2), views::kSelectionHaloColour, 40),
                 qPrintable(describePixel(selected.pixel(x, edge - 2))));
        QCOMPARE(selected.pixel(x, int(s.y)), plain.pixel(x, int(s.y))); // its own colour stays
        // One of its two molecules is not more than half.
        view().setSelectedIds({1});
        QVERIFY(view().selectedFlowGroups().empty());

        view().setSelectedIds({});
        move(screenPoint(middle).toPoint());
        QTRY_COMPARE_WITH_TIMEOUT(view().hoveredFlowGroup(), std::optional<std::size_t>(0), 5000);
        QTRY_VERIFY_WITH_TIMEOUT(QToolTip::isVisible(), 5000);
        QVERIFY2(QToolTip::text() ==
                     QStringLiteral("flow group · 2 molecules · track 0 → 1 · frames 1 → 5 · "
                                    "25 % of track 0"),
                 qPrintable(QToolTip::text()));
        const QImage hovered = grab(QStringLiteral("hovered"));
        QVERIFY(near(hovered.pixel(x, edge - 2), views::kHoverColour, 40));
    }
};

int main(int argc, char** argv) {
    // The default format must be set before the application exists (Qt requirement).
    QSurfaceFormat::setDefaultFormat(ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    qRegisterMetaType<std::size_t>("std::size_t");
    FlowGroupArrowsViewTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "FlowGroupArrowsViewTest.moc"
