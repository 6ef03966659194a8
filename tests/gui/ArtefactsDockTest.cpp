// The "Artefacts" dock in the real main window (xvfb-run) on the demo trajectory: each run's
// artefacts are detected in the background and summed up, side by side for the compared runs
// (the active run alone otherwise) with the counts ArtefactDetector gives; clicking an
// artefact's row selects exactly its tracks (one undo step, undone by Undo) and shows its frame,
// so every view shows it; the dock is in the View menu. Set COALESCE_SCREENSHOT_DIR to keep the
// panel's image (artefacts-dock.png).

#include "algorithms/ArtefactDetector.h"
#include "app/EditHistory.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ArtefactTableModel.h"
#include "views/ArtefactsPanel.h"

#include <QComboBox>
#include <QDockWidget>
#include <QTableView>
#include <QTableWidget>
#include <QUndoStack>

namespace coalesce {

namespace {
constexpr int kJobTimeoutMs = 120000; // indexing, inflating, clustering and the first frame
} // namespace

class ArtefactsDockTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> geometric_, distance_;
    model::ClusterRunId geometricId_ = model::kNoClusterRun, distanceId_ = model::kNoClusterRun;

    views::ArtefactsPanel& panel() { return *child<views::ArtefactsPanel>("artefactsPanel"); }
    QTableView* list() { return child<QTableView>("artefactList"); }
    QTableWidget* summary() { return child<QTableWidget>("artefactSummary"); }
    QUndoStack& stack() { return window().edits().stack(); }
    static model::Artefacts detected(const model::ClusterRun& run) {
        model::ProgressToken progress;
        return algorithms::ArtefactDetector().detect(run, progress);
    }
    QString summaryCell(int row, int column) {
        const QTableWidgetItem* item = summary()->item(row, column);
        return item ? item->text() : QString();
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-artefacts-dock-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(waitForCurrentFrame());
        distance_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.5,name=d");
        distanceId_ = workbench_->activeClusterRun();
        geometric_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw");
        geometricId_ = workbench_->activeClusterRun();
        QVERIFY(geometric_ && distance_);
        child<QDockWidget>("artefactsDock")->raise();
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theActiveRunAloneIsSummedUpWithTheDetectorsCounts() {
        QVERIFY(
            menuEntries("&View").contains(child<QDockWidget>("artefactsDock")->toggleViewAction()));
        QCOMPARE(panel().shownRuns(), std::vector{geometricId_});
        const model::Artefacts expected = detected(*geometric_);
        QCOMPARE(summary()->columnCount(), 1);
        QCOMPARE(summaryCell(views::ArtefactsPanel::FlickersRow, 0),
                 QString::number(expected.count(model::ArtefactKind::Flicker)));
        QCOMPARE(summaryCell(views::ArtefactsPanel::RecondensationsRow, 0),
                 QString::number(expected.count(model::ArtefactKind::Recondensation)));
        QCOMPARE(summaryCell(views::ArtefactsPanel::SpanningFramesRow, 0),
                 QString::number(expected.spanningFrames()));
        QCOMPARE(list()->model()->rowCount(), int(expected.ranked().size()));
    }

    void theComparedRunsStandSideBySide() {
        model::ComparisonSetup compared;
        compared.runs = {distanceId_, geometricId_};
        workbench_->setComparison(workbench_->currentDataSetId(), compared);
        QCOMPARE(panel().shownRuns(), (std::vector{distanceId_, geometricId_}));
        QCOMPARE(summary()->columnCount(), 2);
        QCOMPARE(summary()->horizontalHeaderItem(0)->text(),
                 QString::fromStdString(distance_->info().title));
        const model::Artefacts d = detected(*distance_), tw = detected(*geometric_);
        QCOMPARE(summaryCell(views::ArtefactsPanel::FlickersRow, 0),
                 QString::number(d.count(model::ArtefactKind::Flicker)));
        QCOMPARE(summaryCell(views::ArtefactsPanel::FlickersRow, 1),
                 QString::number(tw.count(model::ArtefactKind::Flicker)));
        QCOMPARE(summaryCell(views::ArtefactsPanel::FlickerRateRow, 0),
                 QString::number(d.flickerRatePerThousand(), 'f', 2));
        // The active run stays the listed one; the other is a choice away.
        QCOMPARE(panel().chosenRun(), geometricId_);
        panel().chooseRun(distanceId_);
        QCOMPARE(list()->model()->rowCount(), int(d.ranked().size()));
        keepWidgetScreenshot(panel(), QStringLiteral("artefacts-dock.png"));
        panel().chooseRun(geometricId_);
        workbench_->setComparison(workbench_->currentDataSetId(), {});
        QCOMPARE(panel().shownRuns(), std::vector{geometricId_});
    }

    void clickingARowSelectsItsTracksAtItsFrameAsOneUndoStep() {
        const auto& rows = dynamic_cast<const views::ArtefactTableModel&>(*list()->model());
        QVERIFY(rows.rowCount() > 1);
        // A row other than the first, whose frame is not the one shown.
        int row = 1;
        while (row < rows.rowCount() && rows.artefact(row).frame == workbench_->currentFrameIndex())
            ++row;
        QVERIFY(row < rows.rowCount());
        const model::Artefact artefact = rows.artefact(row);
        const int steps = stack().count();
        list()->scrollTo(list()->model()->index(row, 0));
        QTest::mouseClick(list()->viewport(), Qt::LeftButton, Qt::NoModifier,
                          list()->visualRect(list()->model()->index(row, 0)).center());

        const model::Selection& selection = workbench_->selection();
        QCOMPARE(selection.origin, model::Selection::Origin::Track);
        QCOMPARE(selection.run, geometricId_);
        QCOMPARE(selection.tracks, artefact.tracks);
        QCOMPARE(selection.particleIds, geometric_->trackMembers(artefact.tracks));
        QCOMPARE(workbench_->currentFrameIndex(), artefact.frame);
        QCOMPARE(stack().count(), steps + 1);

        stack().undo();
        QVERIFY(workbench_->selection().isEmpty());
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::ArtefactsDockTest>(argc, argv);
}

#include "ArtefactsDockTest.moc"
