// The evolution diagram widget on screen (xvfb-run): clicks pick lines and bands with the
// right modes, a Shift-drag selects the lines in its rectangle, the wheel zooms about the
// cursor (both axes, time only, tracks only), F fits, a drag on empty space pans, hovering
// describes the item, the time cursor follows the frame and a click on the axis sets it, a
// selected or Alt-dragged line asks to be moved, and the pixels show lines, bands and the
// selection where the geometry says. Set COALESCE_SCREENSHOT_DIR to keep the widget's image.

#include "views/EvolutionDiagram.h"

#include "tests/support/RandomTrackingGraph.h"
#include "tests/support/SmallDiagram.h"
#include "views/DiagramStyle.h"

#include <QApplication>
#include <QDir>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolTip>
#include <QWheelEvent>
#include <cmath>
#include <memory>
#include <numeric>

using namespace coalesce;
using views::DiagramStyle;
using views::EvolutionDiagram;
using PickMode = views::EvolutionDiagram::PickMode;
using Tracks = std::vector<std::uint32_t>;

namespace {

bool dark(QRgb pixel) {
    return qRed(pixel) < 90 && qGreen(pixel) < 90 && qBlue(pixel) < 90;
}

bool white(QRgb pixel) {
    return qRed(pixel) > 240 && qGreen(pixel) > 240 && qBlue(pixel) > 240;
}

bool near(QRgb pixel, const QColor& colour, int tolerance) {
    return std::abs(qRed(pixel) - colour.red()) <= tolerance &&
           std::abs(qGreen(pixel) - colour.green()) <= tolerance &&
           std::abs(qBlue(pixel) - colour.blue()) <= tolerance;
}

} // namespace

class EvolutionDiagramTest : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<EvolutionDiagram> diagram_;

    // The widget pixel of diagram point (x, y).
    QPoint at(double x, double y) const {
        return diagram_->transform().toPixel(QPointF(x, y)).toPoint();
    }
    QImage image() const { return diagram_->grab().toImage(); }
    void wheel(QPoint position, int notches, Qt::KeyboardModifiers modifiers = {}) {
        QWheelEvent event(QPointF(position), QPointF(diagram_->mapToGlobal(position)), QPoint(),
                          QPoint(0, 120 * notches), Qt::NoButton, modifiers, Qt::NoScrollPhase,
                          false);
        QApplication::sendEvent(diagram_.get(), &event);
    }
    // The mouse resting at `position` with no button held.
    void hover(QPoint position) {
        QMouseEvent event(QEvent::MouseMove, QPointF(position),
                          QPointF(diagram_->mapToGlobal(position)), Qt::NoButton, Qt::NoButton,
                          Qt::NoModifier);
        QApplication::sendEvent(diagram_.get(), &event);
    }
    // A left-button drag from `from` to `to` in steps, with `modifiers` held.
    void drag(QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {}) {
        QTest::mousePress(diagram_.get(), Qt::LeftButton, modifiers, from);
        for (int step = 1; step <= 5; ++step)
            QTest::mouseMove(diagram_.get(), from + (to - from) * step / 5);
        QTest::mouseRelease(diagram_.get(), Qt::LeftButton, modifiers, to);
    }

private Q_SLOTS:
    void init() {
        // Xvfb's pointer rests at the screen centre: keep it off the widget.
        QCursor::setPos(QGuiApplication::primaryScreen()->geometry().bottomRight());
        diagram_ = std::make_unique<EvolutionDiagram>();
        diagram_->resize(600, 300);
        diagram_->setScene(tests::smallDiagram());
        diagram_->show();
        QVERIFY(QTest::qWaitForWindowExposed(diagram_.get()));
    }

    void cleanup() {
        if (const QByteArray dir = qgetenv("COALESCE_SCREENSHOT_DIR"); !dir.isEmpty())
            diagram_->grab().save(QDir(QString::fromLocal8Bit(dir))
                                      .filePath(QStringLiteral("evolution-diagram-%1.png")
                                                    .arg(QTest::currentTestFunction())));
        diagram_.reset();
    }

    void clickingALineSelectsItsTrack() {
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::tracksPicked);
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, {}, at(2.0, 5.5));
        QCOMPARE(picked.count(), 1);
        QCOMPARE(picked[0][0].value<Tracks>(), Tracks{1});
        QCOMPARE(picked[0][1].value<PickMode>(), PickMode::Replace);
    }

    void shiftClickAddsAndCtrlClickToggles() {
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::tracksPicked);
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, Qt::ShiftModifier, at(3.0, 1.5));
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, Qt::ControlModifier, at(3.7, 9.0));
        QCOMPARE(picked.count(), 2);
        QCOMPARE(picked[0][0].value<Tracks>(), Tracks{0});
        QCOMPARE(picked[0][1].value<PickMode>(), PickMode::Add);
        QCOMPARE(picked[1][0].value<Tracks>(), Tracks{2});
        QCOMPARE(picked[1][1].value<PickMode>(), PickMode::Toggle);
        QCOMPARE(EvolutionDiagram::applyPick({0, 1}, {1, 2}, PickMode::Toggle), (Tracks{0, 2}));
        QCOMPARE(EvolutionDiagram::applyPick({0}, {2}, PickMode::Add), (Tracks{0, 2}));
    }

    void clickingABandSelectsItsFlowGroup() {
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::flowGroupPicked);
        QSignalSpy tracks(diagram_.get(), &EvolutionDiagram::tracksPicked);
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, {}, at(1.5, 3.3));
        QCOMPARE(picked.count(), 1);
        QCOMPARE(picked[0][0].value<std::uint32_t>(), 0u);
        QCOMPARE(tracks.count(), 0);
    }

    void clickingEmptySpaceOrTheAxisSetsTheFrame() {
        QSignalSpy frames(diagram_.get(), &EvolutionDiagram::frameClicked);
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::tracksPicked);
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, {}, at(3.9, 3.0));
        const QPoint onAxis(at(1.0, 0.0).x(), int(diagram_->axisRect().center().y()));
        QTest::mouseClick(diagram_.get(), Qt::LeftButton, {}, onAxis);
        QCOMPARE(frames.count(), 2);
        QCOMPARE(frames[0][0].value<std::size_t>(), std::size_t(4));
        QCOMPARE(frames[1][0].value<std::size_t>(), std::size_t(1));
        QCOMPARE(picked.count(), 0);
    }

    void shiftDragSelectsTheLinesInTheRectangle() {
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::tracksPicked);
        drag(at(0.6, -0.3), at(1.2, 6.0), Qt::ShiftModifier);
        QCOMPARE(picked.count(), 1);
        QCOMPARE(picked[0][0].value<Tracks>(), (Tracks{0, 1}));
        QCOMPARE(picked[0][1].value<PickMode>(), PickMode::Replace);
        drag(at(3.6, 8.0), at(4.4, 10.3), Qt::ShiftModifier | Qt::ControlModifier);
        QCOMPARE(picked.count(), 2);
        QCOMPARE(picked[1][0].value<Tracks>(), Tracks{2});
        QCOMPARE(picked[1][1].value<PickMode>(), PickMode::Add);
    }

    void wheelZoomKeepsThePointUnderTheCursor() {
        QSignalSpy changed(diagram_.get(), &EvolutionDiagram::viewportChanged);
        const QPoint cursor = at(3.2, 7.0);
        const QPointF before = diagram_->transform().toDiagram(QPointF(cursor));
        const double frames = diagram_->transform().frames(), units = diagram_->transform().units();
        wheel(cursor, 2);
        QCOMPARE(changed.count(), 1);
        QVERIFY(!diagram_->isFitted());
        const QPointF after = diagram_->transform().toDiagram(QPointF(cursor));
        QVERIFY(std::abs(after.x() - before.x()) < 1e-9);
        QVERIFY(std::abs(after.y() - before.y()) < 1e-9);
        QVERIFY(std::abs(diagram_->transform().frames() - frames / 1.5625) < 1e-9);
        QVERIFY(std::abs(diagram_->transform().units() - units / 1.5625) < 1e-9);
    }

    void ctrlWheelZoomsTimeOnlyAndShiftWheelTracksOnly() {
        const double frames = diagram_->transform().frames(), units = diagram_->transform().units();
        wheel(at(2.0, 5.0), 1, Qt::ControlModifier);
        QVERIFY(std::abs(diagram_->transform().frames() - frames / 1.25) < 1e-9);
        QVERIFY(std::abs(diagram_->transform().units() - units) < 1e-9);
        wheel(at(2.0, 5.0), 1, Qt::ShiftModifier);
        QVERIFY(std::abs(diagram_->transform().frames() - frames / 1.25) < 1e-9);
        QVERIFY(std::abs(diagram_->transform().units() - units / 1.25) < 1e-9);
    }

    void fKeyFitsTheWholeDiagram() {
        wheel(at(2.0, 5.0), 3);
        QSignalSpy changed(diagram_.get(), &EvolutionDiagram::viewportChanged);
        diagram_->setFocus();
        QTest::keyClick(diagram_.get(), Qt::Key_F);
        QVERIFY(diagram_->isFitted());
        QCOMPARE(changed.count(), 1);
        QVERIFY(!changed[0][0].value<std::optional<model::DiagramViewport>>().has_value());
        QCOMPARE(diagram_->viewport(),
                 views::DiagramTransform::fitting(diagram_->scene().bounds()));
    }

    void aViewportThatIsNoAreaShowsTheWholeDiagram() {
        diagram_->setViewport(model::DiagramViewport{3.0, 3.0, 1.0, 5.0});
        QVERIFY(diagram_->isFitted());
        diagram_->setViewport(model::DiagramViewport{0.0, std::nan(""), 1.0, 5.0});
        QVERIFY(diagram_->isFitted());
        diagram_->setViewport(model::DiagramViewport{0.0, 2.0, 1.0, 5.0});
        QVERIFY(!diagram_->isFitted());
    }

    void draggingEmptySpacePans() {
        const model::DiagramViewport before = diagram_->viewport();
        const double sx = diagram_->transform().scaleX(), sy = diagram_->transform().scaleY();
        drag(at(4.2, 3.0), at(4.2, 3.0) + QPoint(50, 20));
        const model::DiagramViewport after = diagram_->viewport();
        QVERIFY(std::abs(after.firstFrame - (before.firstFrame - 50.0 / sx)) < 1e-9);
        QVERIFY(std::abs(after.top - (before.top - 20.0 / sy)) < 1e-9);
    }

    void hoverDescribesTheTrackAndTheBand() {
        QSignalSpy hovered(diagram_.get(), &EvolutionDiagram::hovered);
        hover(at(2.0, 5.5));
        QCOMPARE(hovered.count(), 1);
        QCOMPARE(hovered[0][0].value<std::optional<std::uint32_t>>(),
                 std::optional<std::uint32_t>(1));
        const QString track = diagram_->toolTipAt(QPointF(at(2.0, 5.5)));
        QVERIFY2(track.contains("Track #1") && track.contains("size 16 at frame 2") &&
                     track.contains("frames 1–3 (3 frames)") &&
                     track.contains("born from the vapour"),
                 qPrintable(track));
        const QString band = diagram_->toolTipAt(QPointF(at(1.5, 3.3)));
        QVERIFY2(band.contains("4 molecules") && band.contains("frame 1 → 2") &&
                     band.contains("#0 → #1") && band.contains("100 % of #0") &&
                     band.contains("25 % of #1"),
                 qPrintable(band));
        QVERIFY(diagram_->toolTipAt(QPointF(at(3.9, 3.0))).isEmpty());
        // Qt's own tooltip path shows the same text.
        QHelpEvent help(QEvent::ToolTip, at(2.0, 5.5), diagram_->mapToGlobal(at(2.0, 5.5)));
        QApplication::sendEvent(diagram_.get(), &help);
        QTRY_VERIFY(QToolTip::isVisible());
        QCOMPARE(QToolTip::text(), track);
        QSignalSpy cleared(diagram_.get(), &EvolutionDiagram::hoverCleared);
        hover(at(3.9, 3.0));
        QCOMPARE(cleared.count(), 1);
    }

    void timeCursorFollowsTheFrame() {
        const QPoint onCursor(at(3.0, 0.0).x(), at(0.0, 10.3).y());
        diagram_->setCurrentFrame(0);
        QVERIFY(!near(image().pixel(onCursor), DiagramStyle::kTimeCursor, 40));
        diagram_->setCurrentFrame(3);
        QVERIFY(near(image().pixel(onCursor), DiagramStyle::kTimeCursor, 40));
    }

    void draggingASelectedLineAsksToMoveIt() {
        diagram_->setSelection({1}, {});
        QSignalSpy moved(diagram_.get(), &EvolutionDiagram::trackMoved);
        QSignalSpy picked(diagram_.get(), &EvolutionDiagram::tracksPicked);
        const double sy = diagram_->transform().scaleY();
        drag(at(2.0, 5.5), at(2.0, 5.5) + QPoint(0, 40));
        QCOMPARE(moved.count(), 1);
        QCOMPARE(moved[0][0].value<std::uint32_t>(), 1u);
        QVERIFY(std::abs(moved[0][1].toDouble() - (5.5 + 40.0 / sy)) < 0.5 / sy);
        QCOMPARE(picked.count(), 0);
    }

    void altDragMovesAnUnselectedLine() {
        QSignalSpy moved(diagram_.get(), &EvolutionDiagram::trackMoved);
        drag(at(3.0, 1.5), at(3.0, 1.5) + QPoint(0, 30), Qt::AltModifier);
        QCOMPARE(moved.count(), 1);
        QCOMPARE(moved[0][0].value<std::uint32_t>(), 0u);
    }

    void aPanRedrawsWhatAFreshViewDraws() {
        // Thousands of items, some rasterised and thinned out: the strips a pan paints must
        // join the shifted part seamlessly.
        auto graph = tests::randomTrackingGraph({.tracks = 5000, .flowGroups = 20000}, 3);
        auto tracks = std::make_shared<model::ClusterTracks>(std::move(graph.tracks));
        auto groups = std::make_shared<model::FlowGroups>(std::move(graph.groups));
        std::vector<std::uint32_t> all(groups->groupCount());
        std::iota(all.begin(), all.end(), 0u);
        auto scene = std::make_shared<const views::EvolutionDiagramScene>(
            views::EvolutionDiagramScene::Input{
                tracks,
                groups,
                std::move(all),
                model::idOrderLayout(*tracks, std::vector<bool>(tracks->trackCount(), true)),
                {}});
        const QPointF centre = scene->bounds().center();
        const auto show = [&](EvolutionDiagram& diagram) {
            diagram.resize(600, 300);
            diagram.setLegendVisible(false);
            diagram.setScene(scene);
            diagram.setViewport(model::DiagramViewport{centre.x() - 20, centre.x() + 20,
                                                       centre.y() - 900, centre.y() + 900});
        };
        show(*diagram_);
        diagram_->grab(); // the static part cached at this view
        const std::size_t redraws = diagram_->fullRedraws();
        drag(at(centre.x(), centre.y()), at(centre.x(), centre.y()) + QPoint(-40, 25));
        const QImage panned = image();
        QCOMPARE(diagram_->fullRedraws(), redraws);
        EvolutionDiagram fresh;
        show(fresh);
        fresh.setViewport(diagram_->viewport());
        const QImage expected = fresh.grab().toImage();
        QCOMPARE(panned.size(), expected.size());
        int differing = 0;
        for (int y = 0; y < panned.height(); ++y)
            for (int x = 0; x < panned.width(); ++x) {
                const QRgb a = panned.pixel(x, y), b = expected.pixel(x, y);
                differing += std::abs(qRed(a) - qRed(b)) > 3 ||
                             std::abs(qGreen(a) - qGreen(b)) > 3 ||
                             std::abs(qBlue(a) - qBlue(b)) > 3;
            }
        QVERIFY2(differing < panned.width() * panned.height() / 500,
                 qPrintable(QStringLiteral("%1 pixels differ").arg(differing)));
        QVERIFY(diagram_->drawnItems().lines > 100);
    }

    void linesSharedWithAnotherRunsSelectionAreShaded() {
        // Two pixels above line 0's top edge (y 0.5): background, then the overlap's shade.
        const QPoint above(at(0.5, 0.5).x(), at(0.5, 0.5).y() - 2);
        QVERIFY(white(image().pixel(above)));
        diagram_->setOverlap({1.0f, 0.0f, 0.0f});
        const QRgb shaded = image().pixel(above);
        QVERIFY(qRed(shaded) > qGreen(shaded) + 40 && qRed(shaded) > qBlue(shaded) + 40);
        const QPoint aboveLine2(at(4.3, 8.5).x(), at(4.3, 8.5).y() - 2);
        QVERIFY(white(image().pixel(aboveLine2)));
    }

    void linesBandsAndSelectionShowWhereTheGeometryIs() {
        QImage drawn = image();
        QVERIFY(dark(drawn.pixel(at(1.2, 6.5))));
        QVERIFY(dark(drawn.pixel(at(0.5, 1.5))));
        QVERIFY(white(drawn.pixel(at(3.9, 3.0))));
        // The band between lines 0 and 1 (its centre is at 3.5 there, its half 1), in its
        // pair's colour seen through its opacity.
        const QRgb band = drawn.pixel(at(1.5, 3.0));
        QVERIFY(!dark(band) && !white(band));
        diagram_->setSelection({1}, {});
        drawn = image();
        QVERIFY(near(drawn.pixel(at(1.2, 6.5)), DiagramStyle::kSelected, 30));
        QVERIFY(dark(drawn.pixel(at(0.5, 1.5))));
    }
};

int main(int argc, char** argv) {
    QApplication application(argc, argv);
    EvolutionDiagramTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "EvolutionDiagramTest.moc"
