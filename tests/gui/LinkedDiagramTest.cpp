// The evolution diagram linked with the 3D view and the Clusters table, in the real main window
// headless (xvfb-run, Mesa llvmpipe) on the demo trajectory with two computed runs: a clicked
// line selects exactly its track (one undo step), halos its cluster in 3D and selects its row;
// a selected row turns its track's line red; a selection made in one run shades the other
// run's lines and rows by the share they hold; resting on a line brushes the 3D view and the
// table without a step; undo and redo take a click back and forth, Ctrl+click toggles a line;
// a clicked band selects its flow group and halos its molecules in 3D.
// Set COALESCE_SCREENSHOT_DIR to keep images of the window (linked-diagram-*.png).

#include "model/SelectionAtFrame.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/DiagramLines.h"
#include "tests/support/LinkedViewsHarness.h"
#include "views/DiagramPanel.h"
#include "views/DiagramStyle.h"
#include "views/HighlightColours.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QMouseEvent>
#include <algorithm>
#include <functional>
#include <memory>
#include <vector>

namespace coalesce {
namespace {

constexpr int kJobTimeoutMs = 120000; // indexing, inflating, layouts and the first frame
constexpr std::size_t kFrame = 80;    // late, with many clusters, lines going on to the right

using Scene = views::EvolutionDiagramScene;

} // namespace

class LinkedDiagramTest : public QObject, public tests::LinkedViewsHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> a_, b_;
    model::ClusterRunId aId_ = model::kNoClusterRun, bId_ = model::kNoClusterRun;

    views::DiagramPanel& panel() { return window().diagramPanel(); }
    views::EvolutionDiagram& diagram() { return panel().diagram(); }
    QAction* action(const char* name) { return window().findChild<QAction*>(name); }
    model::Selection tracksOfA(std::vector<std::uint32_t> tracks) {
        return model::Selection::ofTracks(workbench_->currentDataSetId(), aId_, *a_,
                                          std::move(tracks));
    }

    // Until the diagram shows the laid-out scene of `run` (the layout runs as a job).
    bool waitForSceneOf(model::ClusterRunId id, const model::ClusterRun& run) {
        return tests::eventually(
            [&] {
                return window().jobs().isIdle() && panel().run() == id &&
                       !diagram().scene().lines().empty() &&
                       &diagram().scene().tracks() == &run.tracks();
            },
            kJobTimeoutMs);
    }
    const Scene::Line& lineOf(std::uint32_t track) { return tests::lineOf(diagram(), track); }
    // Where the line of `track` is at the shown frame, in the diagram's pixels.
    QPoint pixelOnLine(std::uint32_t track) { return tests::pixelOnLine(diagram(), track, kFrame); }
    QRect pixelsOf(const Scene::Line& line) {
        return diagram().transform().toPixel(diagram().scene().boundingBox(line)).toAlignedRect();
    }
    void clickLine(std::uint32_t track, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        QTest::mouseClick(&diagram(), Qt::LeftButton, modifiers, pixelOnLine(track));
    }
    // The track of the `rank`-th largest cluster of run A at the shown frame, and the cluster.
    std::pair<std::uint32_t, std::uint32_t> trackOfRank(std::size_t rank) {
        const std::uint32_t cluster = bySize(*a_, kFrame).at(rank);
        return {a_->tracks().trackOf(kFrame, cluster), cluster};
    }
    QImage grabDiagram() { return diagram().grab().toImage(); }
    static int countPixels(const QImage& image, const QRect& rect,
                           const std::function<bool(QRgb)>& counted) {
        int n = 0;
        const QRect inside = rect & image.rect();
        for (int y = inside.top(); y <= inside.bottom(); ++y)
            for (int x = inside.left(); x <= inside.right(); ++x)
                n += counted(image.pixel(x, y));
        return n;
    }
    static bool red(QRgb pixel) {
        return tests::nearColour(pixel, views::DiagramStyle::kSelected, 30);
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-linked-diagram-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        b_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.5,name=b");
        bId_ = workbench_->activeClusterRun();
        a_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=a");
        aId_ = workbench_->activeClusterRun();
        QVERIFY(a_ && b_ && aId_ != bId_);
        showFrame(kFrame);
        view().setShowBox(false);
        view().setShowLegend(false);
        // Clusters in their colours, vapour hidden: the clusters' particles lie in view.
        QVERIFY(chooseEntry(child<QComboBox>("colourByCombo"), QStringLiteral("cluster (")));
        QVERIFY(chooseEntry(child<QComboBox>("vapourCombo"), QStringLiteral("Hide")));
        // The table and the diagram side by side under the view (both are tabs of the log):
        // the diagram taken out of the tabs, beside them.
        auto* tableDock = child<QDockWidget>("clusterTableDock");
        auto* diagramDock = child<QDockWidget>("diagramDock");
        tableDock->raise();
        window().addDockWidget(Qt::BottomDockWidgetArea, diagramDock, Qt::Horizontal);
        window().resizeDocks({tableDock}, {360}, Qt::Vertical);
        window().resizeDocks({tableDock, diagramDock}, {380, 820}, Qt::Horizontal);
        QTRY_VERIFY_WITH_TIMEOUT(table()->isVisible() && diagram().isVisible(), kRenderTimeoutMs);
        QVERIFY(waitForSceneOf(aId_, *a_));
        QCOMPARE(diagram().currentFrame(), kFrame);
        QCOMPARE(table()->model()->rowCount(), int(a_->labels().clusterCount(kFrame)));
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void clickingALineSelectsItsTrackHalosItsClusterIn3DAndSelectsItsRow() {
        const QImage before = grabView();
        const int steps = history().count();
        const auto [track, cluster] = trackOfRank(0);
        clickLine(track);

        QCOMPARE(workbench_->selection(), tracksOfA({track}));
        QCOMPARE(workbench_->selection().origin, model::Selection::Origin::Track);
        QCOMPARE(history().count(), steps + 1);
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{track});

        const Indices members = membersShown(*a_, kFrame, cluster);
        QCOMPARE(view().selectedParticles(), members);
        const tests::HaloPixels halo =
            haloPixels(before, grabView(), views::kSelectionHaloColour, members);
        QVERIFY2(haloAroundMarked(halo, 50),
                 qPrintable(QStringLiteral("%1 halo pixels, %2 beside the track's cluster")
                                .arg(halo.total)
                                .arg(halo.besideMarked)));
        QTRY_COMPARE_WITH_TIMEOUT(selectedRows(), Clusters{cluster}, kRenderTimeoutMs);
        keepWindowScreenshot(QStringLiteral("linked-diagram-track.png"));
    }

    void selectingARowTurnsItsTracksLineRed() {
        workbench_->setSelection({});
        QVERIFY(diagram().highlight().selectedTracks.empty());
        const auto [track, cluster] = trackOfRank(1);
        const QRect line = pixelsOf(lineOf(track));
        const int redBefore = countPixels(grabDiagram(), line, red);

        clickRow(rowOf(cluster));
        QCOMPARE(workbench_->selection().origin, model::Selection::Origin::Cluster);
        QCOMPARE(workbench_->selection().clusters, Clusters{cluster});
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{track});
        const int redAfter = countPixels(grabDiagram(), line, red);
        QVERIFY2(redBefore == 0 && redAfter >= line.width(),
                 qPrintable(QStringLiteral("%1 red pixels before, %2 after on a line %3 wide")
                                .arg(redBefore)
                                .arg(redAfter)
                                .arg(line.width())));
    }

    void aSelectionInOneRunShadesTheOtherRunsLinesAndRowsByTheShareTheyHold() {
        const auto [track, cluster] = trackOfRank(0);
        clickLine(track);
        const model::Selection selection = workbench_->selection();
        QCOMPARE(selection, tracksOfA({track}));

        workbench_->setActiveClusterRun(bId_);
        QVERIFY(waitForSceneOf(bId_, *b_));
        QCOMPARE(workbench_->selection(), selection);
        const views::DiagramHighlight& highlight = diagram().highlight();
        QVERIFY(highlight.selectedTracks.empty());
        const std::vector<double> expected = model::trackOverlap(selection, *b_);
        QCOMPARE(highlight.overlap.size(), expected.size());
        for (std::size_t t = 0; t < expected.size(); ++t)
            QVERIFY(std::abs(highlight.overlap[t] - expected[t]) < 1e-6);
        // The B cluster holding most of the selected cluster's molecules: its track shares.
        const std::vector<std::uint32_t> labels =
            b_->labels().labelsFor(kFrame, idsOf(membersShown(*a_, kFrame, cluster)));
        std::vector<std::size_t> held(b_->labels().clusterCount(kFrame) + 1, 0);
        for (const std::uint32_t k : labels)
            ++held[k];
        const auto most =
            std::uint32_t(std::max_element(held.begin() + 1, held.end()) - held.begin());
        QVERIFY(held[most] > 0);
        const std::uint32_t sharing = b_->tracks().trackOf(kFrame, most);
        QVERIFY(highlight.overlapOf(sharing) > 0.0f);
        QVERIFY(std::ranges::count(highlight.overlap, 0.0f) > 0);

        // In the diagram's pixels: what the overlap turns reddish lies on shaded lines only.
        const QImage shaded = grabDiagram();
        workbench_->setSelection({});
        const QImage plain = grabDiagram();
        workbench_->setSelection(selection);
        QVERIFY(!diagram().highlight().overlap.empty());
        QRegion shadedLines;
        for (const Scene::Line& line : diagram().scene().lines())
            if (diagram().highlight().overlapOf(line.track) > 0.0f)
                shadedLines += pixelsOf(line).adjusted(-2, -4, 2, 4);
        int reddened = 0, onShadedLines = 0;
        for (int y = 0; y < shaded.height(); ++y)
            for (int x = 0; x < shaded.width(); ++x) {
                const QRgb now = shaded.pixel(x, y), was = plain.pixel(x, y);
                if (now == was || qRed(now) - qBlue(now) < 30)
                    continue;
                ++reddened;
                onShadedLines += shadedLines.contains(QPoint(x, y));
            }
        const int onSharing = countPixels(shaded, pixelsOf(lineOf(sharing)).adjusted(-1, -3, 1, 3),
                                          [](QRgb p) { return qRed(p) - qBlue(p) >= 30; });
        QVERIFY2(reddened > 20 && onShadedLines == reddened && onSharing > 0,
                 qPrintable(QStringLiteral("%1 reddened pixels, %2 on shaded lines, %3 on #%4")
                                .arg(reddened)
                                .arg(onShadedLines)
                                .arg(onSharing)
                                .arg(sharing)));

        // B's rows carry the share of the selection each of its clusters holds.
        QTRY_COMPARE_WITH_TIMEOUT(table()->model()->rowCount(),
                                  int(b_->labels().clusterCount(kFrame)), kRenderTimeoutMs);
        const model::SelectionAtFrame at =
            model::selectionAtFrame(selection, a_.get(), bId_, *b_, kFrame);
        bool someShaded = false;
        for (int r = 0; r < table()->model()->rowCount(); ++r) {
            const QModelIndex row = table()->model()->index(r, 0);
            const double share = row.data(views::ClusterTableModel::OverlapRole).toDouble();
            QCOMPARE(share, at.clusterOverlap[clusterAt(row) - 1]);
            someShaded = someShaded || share > 0.0;
        }
        QVERIFY(someShaded);
        keepWindowScreenshot(QStringLiteral("linked-diagram-overlap.png"));

        workbench_->setActiveClusterRun(aId_);
        QVERIFY(waitForSceneOf(aId_, *a_));
        QVERIFY(diagram().highlight().overlap.empty());
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{track});
    }

    void restingOnALineBrushesThe3DViewAndTheTableWithoutAStep() {
        const model::Selection selection = workbench_->selection();
        const int steps = history().count();
        const QImage before = grabView();
        const auto [track, cluster] = trackOfRank(2);
        QVERIFY(!diagram().highlight().isSelected(track));
        const QPointF over = pixelOnLine(track);
        QMouseEvent move(QEvent::MouseMove, over, diagram().mapToGlobal(over), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&diagram(), &move);

        QCOMPARE(workbench_->hover(), tracksOfA({track}));
        const Indices members = membersShown(*a_, kFrame, cluster);
        QCOMPARE(view().brushedParticles(), members);
        const tests::HaloPixels halo = haloPixels(before, grabView(), views::kHoverColour, members);
        QVERIFY2(haloAroundMarked(halo, 20),
                 qPrintable(QStringLiteral("%1 hover halo pixels, %2 beside the line's cluster")
                                .arg(halo.total)
                                .arg(halo.besideMarked)));
        const QModelIndex row = rowOf(cluster);
        QCOMPARE(row.data(Qt::BackgroundRole).value<QBrush>().color(), views::kHoverColour);
        QCOMPARE(workbench_->selection(), selection);
        QCOMPARE(history().count(), steps);

        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(&diagram(), &leave);
        QVERIFY(workbench_->hover().isEmpty());
        QVERIFY(view().brushedParticles().empty());
        QVERIFY(row.data(Qt::BackgroundRole).value<QBrush>().color() != views::kHoverColour);
        QCOMPARE(workbench_->selection(), selection);
        QCOMPARE(history().count(), steps);
    }

    void undoAndRedoTakeALineClickBackAndForthAndCtrlClickTogglesALine() {
        const model::Selection before = workbench_->selection();
        const auto [first, firstCluster] = trackOfRank(3);
        const auto [second, secondCluster] = trackOfRank(4);
        QVERIFY(first != second);
        clickLine(first);
        QCOMPARE(workbench_->selection(), tracksOfA({first}));
        action("undoAction")->trigger();
        QCOMPARE(workbench_->selection(), before);
        QVERIFY(!diagram().highlight().isSelected(first));
        action("redoAction")->trigger();
        QCOMPARE(workbench_->selection(), tracksOfA({first}));
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{first});

        const int steps = history().count();
        clickLine(second, Qt::ControlModifier);
        QCOMPARE(workbench_->selection(),
                 tracksOfA({std::min(first, second), std::max(first, second)}));
        QCOMPARE(diagram().highlight().selectedTracks.size(), 2u);
        QTRY_COMPARE_WITH_TIMEOUT(selectedRows(),
                                  (Clusters{std::min(firstCluster, secondCluster),
                                            std::max(firstCluster, secondCluster)}),
                                  kRenderTimeoutMs);
        clickLine(second, Qt::ControlModifier);
        QCOMPARE(workbench_->selection(), tracksOfA({first}));
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{first});
        QCOMPARE(history().count(), steps + 2);
        action("undoAction")->trigger();
        QCOMPARE(diagram().highlight().selectedTracks.size(), 2u);
        action("redoAction")->trigger();
        QCOMPARE(diagram().highlight().selectedTracks, Clusters{first});
    }

    void clickingABandSelectsItsFlowGroupAndHalosItsMoleculesIn3D() {
        // The widest band whose middle a click there hits (not a line over it).
        const Scene& scene = diagram().scene();
        std::vector<Scene::Band> bands(scene.bands().begin(), scene.bands().end());
        std::ranges::sort(bands, std::greater{}, &Scene::Band::half);
        const views::DiagramTransform transform = diagram().transform();
        const QSizeF tolerance = transform.toDiagram(
            QSizeF(views::DiagramStyle::kPickRadiusPixels, views::DiagramStyle::kPickRadiusPixels));
        std::optional<Scene::Band> band;
        QPoint at;
        for (const Scene::Band& b : bands) {
            const double x = (b.x0 + b.x1) / 2.0;
            const QPointF middle(x, Scene::bandCentreAt(b, x));
            const auto item = scene.hitTest(middle, tolerance);
            at = transform.toPixel(middle).toPoint();
            if (item && item->kind == Scene::ItemKind::Band &&
                scene.bands()[item->index].group == b.group && diagram().plotRect().contains(at)) {
                band = b;
                break;
            }
        }
        QVERIFY(band.has_value());
        const model::FlowGroup group = a_->flowGroups().group(band->group);
        workbench_->setSelection({});
        showFrame(group.fromFrame);
        const QImage before = grabView();

        QTest::mouseClick(&diagram(), Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(workbench_->selection(),
                 model::Selection::ofFlowGroups(workbench_->currentDataSetId(), aId_, *a_,
                                                {band->group}));
        QCOMPARE(workbench_->selection().origin, model::Selection::Origin::FlowGroup);
        QCOMPARE(diagram().highlight().selectedGroups, Clusters{band->group});
        const Indices members = indicesOf(group.members);
        QCOMPARE(members.size(), group.count());
        QCOMPARE(view().selectedParticles(), members);
        const tests::HaloPixels halo =
            haloPixels(before, grabView(), views::kSelectionHaloColour, members);
        QVERIFY2(haloAroundMarked(halo, 20),
                 qPrintable(QStringLiteral("%1 halo pixels, %2 beside the group's %3 molecules")
                                .arg(halo.total)
                                .arg(halo.besideMarked)
                                .arg(group.count())));
        keepWindowScreenshot(QStringLiteral("linked-diagram-flow-group.png"));
        showFrame(kFrame);
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::LinkedDiagramTest>(argc, argv);
}

#include "LinkedDiagramTest.moc"
