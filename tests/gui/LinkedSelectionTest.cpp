// One selection and one hover brush across the 3D view and the Clusters table, in the real main
// window headless (xvfb-run, Mesa llvmpipe) on the demo trajectory with two computed runs: a
// clicked table row selects its cluster (exactly its particles, one undo step) and halos them in
// the rendered 3D image; a clicked ellipsoid selects its row; a Track selection keeps its
// track's cluster selected in the table and haloed in 3D frame after frame; resting the mouse
// on a row brushes the 3D view with hover halos and changes neither the selection nor the undo
// history; a selection made in one run shades the other run's rows by the share they hold; a
// flow group's molecules are haloed at every frame, its ends' clusters selected.
// Set COALESCE_SCREENSHOT_DIR to keep images of the window (linked-*.png).

#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "model/SelectionAtFrame.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/LinkedViewsHarness.h"
#include "views/ClusterTableModel.h"
#include "views/HighlightColours.h"
#include "views/ParticleView.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QMouseEvent>
#include <QTableView>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

using namespace coalesce;
using tests::HaloPixels;
using tests::ProjectedParticle;

namespace {

constexpr int kJobTimeoutMs = 120000; // indexing, inflating and the first frame
constexpr std::size_t kFrame = 100;   // the last frame: the most clusters

} // namespace

class LinkedSelectionTest : public QObject, public tests::LinkedViewsHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> tw_, d_;
    model::ClusterRunId twId_ = model::kNoClusterRun, dId_ = model::kNoClusterRun;

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-linked-selection-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        d_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.1,name=d");
        dId_ = workbench_->activeClusterRun();
        tw_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw");
        twId_ = workbench_->activeClusterRun();
        QVERIFY(tw_ && d_ && twId_ != dId_);
        showFrame(kFrame);
        view().setShowBox(false);
        view().setShowLegend(false);
        // Clusters in their colours, vapour hidden: the clusters' particles lie in view.
        QVERIFY(chooseEntry(child<QComboBox>("colourByCombo"), QStringLiteral("cluster (")));
        QVERIFY(chooseEntry(child<QComboBox>("vapourCombo"), QStringLiteral("Hide")));
        auto* dock = child<QDockWidget>("clusterTableDock");
        dock->raise();
        window().resizeDocks({dock}, {320}, Qt::Vertical);
        QTRY_VERIFY_WITH_TIMEOUT(table()->isVisible(), kRenderTimeoutMs);
        QCOMPARE(table()->model()->rowCount(), int(tw_->labels().clusterCount(kFrame)));
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void clickingARowSelectsExactlyItsClusterAndHalosItsParticlesIn3D() {
        const QImage before = grabView();
        const int steps = history().count();
        const std::uint32_t largest = bySize(*tw_, kFrame).front();
        clickRow(rowOf(largest));

        const model::Selection& selection = workbench_->selection();
        QCOMPARE(selection.origin, model::Selection::Origin::Cluster);
        QCOMPARE(selection.run, twId_);
        QCOMPARE(selection.frame, kFrame);
        QCOMPARE(selection.clusters, Clusters{largest});
        const Indices members = membersShown(*tw_, kFrame, largest);
        QCOMPARE(selection.particleIds, idsOf(members));
        QCOMPARE(history().count(), steps + 1);
        QCOMPARE(selectedRows(), Clusters{largest}); // no echo changed the rows

        QCOMPARE(view().selectedParticles(), members);
        const HaloPixels halo =
            haloPixels(before, grabView(), views::kSelectionHaloColour, members);
        QVERIFY2(haloAroundMarked(halo, 50),
                 qPrintable(QStringLiteral("%1 halo pixels, %2 beside the cluster's particles")
                                .arg(halo.total)
                                .arg(halo.besideMarked)));
        keepWindowScreenshot(QStringLiteral("linked-row-selected.png"));
    }

    void clickingAnEllipsoidSelectsItsRow() {
        workbench_->setSelection({});
        QVERIFY(selectedRows().empty());
        window().findChild<QAction*>("clusterEllipsoidsAction")->trigger();
        QVERIFY(view().showClusterEllipsoids());
        grabView();
        // The largest cluster whose centre shows its own ellipsoid, not one in front.
        const double ratio = view().devicePixelRatioF();
        for (const std::uint32_t cluster : bySize(*tw_, kFrame)) {
            const glm::dvec3 centre =
                view().camera().project(tw_->properties(kFrame).cluster(cluster).centre);
            const QPoint at(int(centre.x / ratio), int(centre.y / ratio));
            const auto ellipsoid = view().clusterEllipsoidAt(at);
            if (!ellipsoid || view().clusterGlyphs().cluster(*ellipsoid) != cluster)
                continue;
            QTest::mouseClick(&view(), Qt::LeftButton, Qt::NoModifier, at);
            QCOMPARE(workbench_->selection().clusters, Clusters{cluster});
            QCOMPARE(selectedRows(), Clusters{cluster});
            QCOMPARE(view().selectedClusterEllipsoids(), Indices{*ellipsoid});
            keepWindowScreenshot(QStringLiteral("linked-ellipsoid-picked.png"));
            return;
        }
        QFAIL("no cluster's centre shows its ellipsoid");
    }

    void aTrackSelectionFollowsItsTrackInTheTableAndIn3D() {
        const std::uint32_t largest = bySize(*tw_, kFrame).front();
        const std::uint32_t track = tw_->tracks().trackOf(kFrame, largest);
        QVERIFY(tw_->tracks().track(track).firstFrame + 3 <= kFrame);
        clickRow(rowOf(largest));
        auto* selectTracks = window().findChild<QAction*>("selectClusterTracksAction");
        QVERIFY(selectTracks && selectTracks->isEnabled());
        QVERIFY(table()->actions().contains(selectTracks)); // in the rows' context menu
        selectTracks->trigger();
        QCOMPARE(workbench_->selection().origin, model::Selection::Origin::Track);
        QCOMPARE(workbench_->selection().tracks, Clusters{track});

        for (const std::size_t frame : {kFrame - 1, kFrame - 3}) {
            showFrame(frame);
            const Clusters clusters = tw_->clustersOfTracks(frame, std::vector{track});
            QCOMPARE(clusters.size(), 1u);
            QTRY_COMPARE_WITH_TIMEOUT(selectedRows(), clusters, kRenderTimeoutMs);
            const Indices members = membersShown(*tw_, frame, clusters.front());
            QCOMPARE(view().selectedParticles(), members);
            QCOMPARE(view().selectedClusterEllipsoids().size(), 1u);
            QCOMPARE(view().clusterGlyphs().cluster(view().selectedClusterEllipsoids().front()),
                     clusters.front());
        }
        // The halo in the rendered image, around the track's cluster of this frame.
        window().findChild<QAction*>("clusterEllipsoidsAction")->trigger();
        const model::Selection followed = workbench_->selection();
        const QImage with = grabView();
        workbench_->setSelection({});
        const QImage without = grabView();
        workbench_->setSelection(followed);
        const Clusters clusters = tw_->clustersOfTracks(kFrame - 3, std::vector{track});
        const HaloPixels halo = haloPixels(without, with, views::kSelectionHaloColour,
                                           membersShown(*tw_, kFrame - 3, clusters.front()));
        QVERIFY2(haloAroundMarked(halo, 50),
                 qPrintable(QStringLiteral("%1 halo pixels, %2 beside the track's cluster")
                                .arg(halo.total)
                                .arg(halo.besideMarked)));
        keepWindowScreenshot(QStringLiteral("linked-track-followed.png"));
        showFrame(kFrame);
    }

    void restingOnARowBrushesThe3DViewAndChangesNeitherSelectionNorHistory() {
        const model::Selection selection = workbench_->selection();
        const int steps = history().count();
        const QImage before = grabView();
        // A row the selection leaves alone.
        const Clusters clusters = bySize(*tw_, kFrame);
        const auto brushed = std::find_if(clusters.begin(), clusters.end(), [&](std::uint32_t k) {
            const Clusters rows = selectedRows();
            return std::find(rows.begin(), rows.end(), k) == rows.end();
        });
        QVERIFY(brushed != clusters.end());
        const QModelIndex row = rowOf(*brushed);
        // Straight to the rows, as ParticleViewPickingTest moves over the view: the pointer of
        // the X server may not agree with where the window thinks it is.
        const QPointF over = table()->visualRect(row).center();
        QMouseEvent move(QEvent::MouseMove, over, table()->viewport()->mapToGlobal(over),
                         Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(table()->viewport(), &move);

        QTRY_COMPARE_WITH_TIMEOUT(workbench_->hover().clusters, Clusters{*brushed}, 5000);
        QCOMPARE(workbench_->hover().origin, model::Selection::Origin::Cluster);
        const Indices members = membersShown(*tw_, kFrame, *brushed);
        QCOMPARE(view().brushedParticles(), members);
        const HaloPixels halo = haloPixels(before, grabView(), views::kHoverColour, members);
        QVERIFY2(haloAroundMarked(halo, 20),
                 qPrintable(QStringLiteral("%1 hover halo pixels, %2 beside the row's cluster")
                                .arg(halo.total)
                                .arg(halo.besideMarked)));
        // The row itself in the hover colour, in the table's own pixels.
        QCOMPARE(row.data(Qt::BackgroundRole).value<QBrush>().color(), views::kHoverColour);
        const QImage rows = table()->viewport()->grab().toImage();
        const QRect cell = table()->visualRect(row);
        QVERIFY(tests::nearColour(rows.pixel(cell.left() + 2, cell.center().y()),
                                  views::kHoverColour, 8));
        keepWindowScreenshot(QStringLiteral("linked-row-hovered.png"));

        QCOMPARE(workbench_->selection(), selection);
        QCOMPARE(history().count(), steps);
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(table()->viewport(), &leave);
        QVERIFY(workbench_->hover().isEmpty());
        QVERIFY(view().brushedParticles().empty());
        QCOMPARE(history().count(), steps);
    }

    void aSelectionMadeInOneRunShadesTheRowsOfAnotherByTheShareTheyHold() {
        // A cluster of the distance run lying mostly inside a larger one of the geometric run:
        // that one holds much of it, though it is mostly other molecules (so not selected).
        workbench_->setActiveClusterRun(dId_);
        QTRY_COMPARE_WITH_TIMEOUT(table()->model()->rowCount(),
                                  int(d_->labels().clusterCount(kFrame)), kRenderTimeoutMs);
        std::uint32_t picked = 0;
        model::SelectionAtFrame expected;
        for (const std::uint32_t cluster : bySize(*d_, kFrame)) {
            const model::Selection candidate = model::Selection::ofClusters(
                workbench_->currentDataSetId(), dId_, *d_, kFrame, {cluster});
            expected = model::selectionAtFrame(candidate, d_.get(), twId_, *tw_, kFrame);
            for (std::uint32_t k = 1; k <= expected.clusterOverlap.size() && picked == 0; ++k)
                if (expected.clusterOverlap[k - 1] > 0.5 &&
                    !std::binary_search(expected.selectedClusters.begin(),
                                        expected.selectedClusters.end(), k))
                    picked = cluster;
            if (picked != 0)
                break;
        }
        QVERIFY(picked != 0);
        clickRow(rowOf(picked));
        const model::Selection selection = workbench_->selection();
        QCOMPARE(selection.run, dId_);
        QCOMPARE(selection.clusters, Clusters{picked});

        workbench_->setActiveClusterRun(twId_);
        QTRY_COMPARE_WITH_TIMEOUT(table()->model()->rowCount(),
                                  int(tw_->labels().clusterCount(kFrame)), kRenderTimeoutMs);
        QCOMPARE(workbench_->selection(), selection); // activating changed nothing else
        QCOMPARE(selectedRows(), expected.selectedClusters);
        // Every row's share is the model's overlap.
        const QAbstractItemModel& rows = *table()->model();
        double largestShare = 0.0;
        QModelIndex strongest, unshaded;
        for (int r = 0; r < rows.rowCount(); ++r) {
            const QModelIndex row = rows.index(r, 0);
            const double share = row.data(views::ClusterTableModel::OverlapRole).toDouble();
            QCOMPARE(share, expected.clusterOverlap[clusterAt(row) - 1]);
            if (!table()->selectionModel()->isRowSelected(r, {}) && share > largestShare) {
                largestShare = share;
                strongest = row;
            }
            if (share == 0.0 && !unshaded.isValid())
                unshaded = row;
        }
        QVERIFY2(largestShare > 0.5, qPrintable(QString::number(largestShare)));
        QVERIFY(unshaded.isValid());
        // In the table's pixels: the shaded row is orange beside an unshaded one.
        const auto orange = [&](const QModelIndex& row) {
            table()->scrollTo(row);
            const QImage image = table()->viewport()->grab().toImage();
            const QRect cell = table()->visualRect(row);
            const QRgb pixel = image.pixel(cell.left() + 2, cell.center().y());
            return qRed(pixel) - qBlue(pixel);
        };
        QVERIFY2(orange(strongest) > orange(unshaded) + 60,
                 qPrintable(
                     QStringLiteral("%1 against %2").arg(orange(strongest)).arg(orange(unshaded))));
        table()->scrollTo(strongest);
        keepWindowScreenshot(QStringLiteral("linked-overlap.png"));

        // In the run it was made in, its row is selected, not shaded.
        workbench_->setActiveClusterRun(dId_);
        QTRY_COMPARE_WITH_TIMEOUT(selectedRows(), Clusters{picked}, kRenderTimeoutMs);
        QCOMPARE(rowOf(picked).data(views::ClusterTableModel::OverlapRole).toDouble(), 0.0);
        workbench_->setActiveClusterRun(twId_);
    }

    void aFlowGroupSelectionHalosItsMoleculesAtEveryFrame() {
        // The largest flow group of the geometric run, as the evolution diagram would select it.
        const model::FlowGroups& groups = tw_->flowGroups();
        QVERIFY(groups.groupCount() > 0);
        std::size_t largest = 0;
        for (std::size_t g = 1; g < groups.groupCount(); ++g)
            if (groups.group(g).count() > groups.group(largest).count())
                largest = g;
        const model::FlowGroup group = groups.group(largest);
        QVERIFY(group.count() >= 2);
        workbench_->setSelection(
            model::Selection::ofFlowGroups(workbench_->currentDataSetId(), twId_, *tw_, {largest}));
        for (const std::size_t frame : {group.fromFrame, group.toFrame, kFrame}) {
            showFrame(frame);
            QCOMPARE(view().selectedParticles(), indicesOf(group.members));
            const model::SelectionAtFrame at =
                model::selectionAtFrame(workbench_->selection(), tw_.get(), twId_, *tw_, frame);
            QTRY_COMPARE_WITH_TIMEOUT(selectedRows(), at.selectedClusters, kRenderTimeoutMs);
        }
        // Where the group leaves its track and where it joins the next, those clusters.
        const auto at = [&](std::size_t frame) {
            return model::selectionAtFrame(workbench_->selection(), tw_.get(), twId_, *tw_, frame)
                .selectedClusters;
        };
        QCOMPARE(at(group.fromFrame),
                 tw_->clustersOfTracks(group.fromFrame, std::vector{group.fromTrack}));
        QCOMPARE(at(group.toFrame),
                 tw_->clustersOfTracks(group.toFrame, std::vector{group.toTrack}));
        showFrame(kFrame);
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<LinkedSelectionTest>(argc, argv);
}

#include "LinkedSelectionTest.moc"
