// The "Evolution" dock in the real main window (xvfb-run): the active run's diagram appears
// (laid out in the background), its edits — dragging a line, the filter, the order, "connected
// only", resetting moved lines — are undo steps that undo and redo take back and forth, a
// filter edit changes what is drawn, the viewport is kept without a step, a click on the time
// axis sets the current frame and the cursor follows it, and the panel exports SVG and PDF.
// Set COALESCE_SCREENSHOT_DIR to keep the window's image.

#include "app/DiagramLayoutController.h"
#include "app/EditHistory.h"
#include "model/DiagramFilter.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/MainWindowHarness.h"
#include "views/DiagramPanel.h"
#include "views/ParameterEditor.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QSpinBox>
#include <QToolButton>
#include <QUndoStack>
#include <QWheelEvent>

namespace coalesce {

namespace {
constexpr int kJobTimeoutMs = 120000; // indexing, inflating, clustering and the first frame
} // namespace

class DiagramDockTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> run_;
    model::ClusterRunId runId_ = model::kNoClusterRun;

    views::DiagramPanel& panel() { return window().diagramPanel(); }
    views::EvolutionDiagram& diagram() { return panel().diagram(); }
    QUndoStack& stack() { return window().edits().stack(); }
    model::DiagramState state() { return workbench_->diagramState(runId_); }
    QAction* action(const char* name) { return window().findChild<QAction*>(name); }
    // Until the scene drawn is the one the state asks for: the layout runs as a job.
    bool waitForScene(const std::function<bool()>& ready) {
        return tests::eventually([&] { return window().jobs().isIdle() && ready(); },
                                 kJobTimeoutMs);
    }
    QPoint pixelOf(double x, double y) {
        return diagram().transform().toPixel(QPointF(x, y)).toPoint();
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-diagram-dock-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(waitForCurrentFrame());
        run_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw");
        QVERIFY(run_);
        runId_ = workbench_->activeClusterRun();
        // Behind the log's tab the diagram waits; brought forward it is laid out.
        auto* dock = child<QDockWidget>("diagramDock");
        QVERIFY(!dock->isVisible() || diagram().visibleRegion().isEmpty());
        QTest::qWait(100);
        QVERIFY(diagram().scene().lines().empty());
        dock->raise();
        QVERIFY(waitForScene([&] { return !diagram().scene().lines().empty(); }));
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theDockShowsTheActiveRunsFilteredTracks() {
        QVERIFY(
            menuEntries("&View").contains(child<QDockWidget>("diagramDock")->toggleViewAction()));
        const model::DiagramFilter filter;
        const std::vector<bool> shown = filter.shownTracks(run_->tracks());
        QCOMPARE(diagram().scene().lines().size(), std::size_t(std::ranges::count(shown, true)));
        QCOMPARE(diagram().scene().bands().size(),
                 filter.shownGroups(run_->flowGroups(), shown).size());
        QVERIFY(diagram().isVisible() && diagram().width() > 300 && diagram().height() >= 50);
        keepWindowScreenshot("diagram-dock-window.png");
        // Floated, the dock is as large as the user makes it.
        auto* dock = child<QDockWidget>("diagramDock");
        dock->setFloating(true);
        dock->resize(1200, 560);
        QVERIFY(tests::eventually([&] { return diagram().height() > 400; }, kJobTimeoutMs));
        workbench_->setCurrentFrameIndex(62);
        keepWidgetScreenshot(panel(), "diagram-dock-panel.png");
        diagram().setViewport(model::DiagramViewport{55.0, 101.0, 0.0, 120.0});
        keepWidgetScreenshot(panel(), "diagram-dock-panel-zoomed.png");
        diagram().fit();
        workbench_->setCurrentFrameIndex(0);
        dock->setFloating(false);
        dock->raise();
        QVERIFY(tests::eventually([&] { return diagram().isVisible(); }, kJobTimeoutMs));
    }

    void draggingALineIsAStepThatUndoAndRedoTakeBackAndForth() {
        // The longest line: easy to hit, far from the others' ends.
        const auto lines = diagram().scene().lines();
        const auto longest =
            std::ranges::max_element(lines, {}, &views::EvolutionDiagramScene::Line::frames);
        const std::uint32_t track = longest->track;
        const double centre = longest->centre;
        const double x = longest->firstFrame + longest->frames / 2.0;
        const int steps = stack().index();
        const QPoint from = pixelOf(x, centre);
        QTest::mousePress(&diagram(), Qt::LeftButton, Qt::AltModifier, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(&diagram(), from + QPoint(0, -6 * i));
        QTest::mouseRelease(&diagram(), Qt::LeftButton, Qt::AltModifier, from + QPoint(0, -30));
        QCOMPARE(stack().index(), steps + 1);
        QVERIFY(state().movedTracks.contains(track));
        QCOMPARE(action("undoAction")->text(), QStringLiteral("&Undo Move Line #%1").arg(track));
        const auto centreNow = [&] {
            const auto line = diagram().scene().lineOfTrack(track);
            return line ? double(diagram().scene().lines()[*line].centre) : -1.0;
        };
        QVERIFY(waitForScene([&] { return centreNow() < centre - 1.0; }));
        action("undoAction")->trigger();
        QVERIFY(state().movedTracks.empty());
        QVERIFY(waitForScene([&] { return std::abs(centreNow() - centre) < 1e-6; }));
        action("redoAction")->trigger();
        QVERIFY(state().movedTracks.contains(track));
        QVERIFY(waitForScene([&] { return centreNow() < centre - 1.0; }));
        auto* reset = child<QToolButton>("diagramResetMovesButton");
        QVERIFY(reset->isEnabled());
        reset->click();
        QVERIFY(state().movedTracks.empty());
        QCOMPARE(action("undoAction")->text(), QStringLiteral("&Undo Reset Moved Lines"));
        QVERIFY(waitForScene([&] { return std::abs(centreNow() - centre) < 1e-6; }));
    }

    void aFilterSpinDragIsOneStepAndChangesWhatIsDrawn() {
        const std::size_t before = diagram().scene().lines().size();
        const int steps = stack().index();
        auto* size = panel().filterEditor().findChild<QSpinBox*>("min_track_size");
        QVERIFY(size);
        for (int value = 11; value <= 40; value += 6)
            size->setValue(value);
        QCOMPARE(stack().index(), steps + 1);
        QCOMPARE(state().filter.find("min_track_size=35") != std::string::npos, true);
        QVERIFY(waitForScene([&] { return diagram().scene().lines().size() < before; }));
        diagram().repaint();
        QVERIFY(diagram().drawnItems().lines < before);
        action("undoAction")->trigger();
        QCOMPARE(size->value(), 10);
        QVERIFY(state().filter.empty());
        QVERIFY(waitForScene([&] { return diagram().scene().lines().size() == before; }));
        action("redoAction")->trigger();
        QCOMPARE(size->value(), 35);
        action("undoAction")->trigger();
    }

    void orderAndConnectedOnlyAreSteps() {
        auto* order = child<QComboBox>("diagramOrderCombo");
        const int steps = stack().index();
        order->setCurrentIndex(order->findData(int(model::DiagramState::Order::Id)));
        Q_EMIT order->activated(order->currentIndex());
        QCOMPARE(state().order, model::DiagramState::Order::Id);
        auto* connected = child<QCheckBox>("diagramConnectedOnly");
        connected->click();
        QVERIFY(state().selectedAndConnectedOnly);
        QCOMPARE(stack().index(), steps + 2);
        action("undoAction")->trigger();
        action("undoAction")->trigger();
        QCOMPARE(state().order, model::DiagramState::Order::Layout);
        QVERIFY(!state().selectedAndConnectedOnly);
        QVERIFY(!connected->isChecked());
        QCOMPARE(order->currentData().toInt(), int(model::DiagramState::Order::Layout));
    }

    void zoomingIsKeptWithoutAStep() {
        const int steps = stack().index();
        const QPoint centre = diagram().plotRect().center().toPoint();
        QWheelEvent wheel(QPointF(centre), QPointF(diagram().mapToGlobal(centre)), QPoint(),
                          QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&diagram(), &wheel);
        QVERIFY(state().viewport.has_value());
        QCOMPARE(*state().viewport, diagram().viewport());
        QCOMPARE(stack().index(), steps);
        child<QToolButton>("diagramFitButton")->click();
        QVERIFY(!state().viewport.has_value());
        QCOMPARE(stack().index(), steps);
    }

    void theTimeAxisSetsTheFrameAndTheCursorFollowsIt() {
        const QPoint onAxis(pixelOf(40.0, 0.0).x(), int(diagram().axisRect().center().y()));
        QTest::mouseClick(&diagram(), Qt::LeftButton, {}, onAxis);
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(40));
        workbench_->setCurrentFrameIndex(60);
        QCOMPARE(diagram().currentFrame(), std::size_t(60));
        workbench_->setPlaying(true);
        QVERIFY(tests::eventually([&] { return diagram().currentFrame() != 60; }, kJobTimeoutMs));
        workbench_->setPlaying(false);
        QCOMPARE(diagram().currentFrame(), workbench_->currentFrameIndex());
    }

    void thePanelExportsSvgAndPdf() {
        const QString svg = temp_.filePath("diagram.svg"), pdf = temp_.filePath("whole.pdf");
        panel().exportTo(svg, false);
        panel().exportTo(pdf, true);
        QFile svgFile(svg), pdfFile(pdf);
        QVERIFY(svgFile.open(QIODevice::ReadOnly));
        QVERIFY(svgFile.readAll().contains("<path"));
        QVERIFY(pdfFile.open(QIODevice::ReadOnly));
        QVERIFY(pdfFile.read(5) == "%PDF-");
        panel().exportTo(temp_.filePath("diagram.gif"), false);
        QVERIFY(!logged(views::LogPanel::Severity::Error, "diagram.gif").isEmpty());
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::DiagramDockTest>(argc, argv);
}

#include "DiagramDockTest.moc"
