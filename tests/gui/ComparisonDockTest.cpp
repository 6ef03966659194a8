// The "Comparison" dock in the real main window headless (xvfb-run, Mesa llvmpipe) on the demo
// trajectory with three computed runs: checking two runs compares them frame by frame with the
// clusters, largest clusters and adjusted Rand index algorithms::comparePartitions gives; each
// edit of the set-up is one undo step; the current frame's row follows the Workbench and a
// clicked row sets the frame; a track selected in run A shades exactly the match rows holding
// its molecules, and a clicked match row selects its cluster's track; "Add to Comparison" in the
// criteria panel's run list appends a run; the CSV export equals
// `coalesce compare`'s frames.csv; three compared runs give two ARI columns; a saved session
// brings the set-up back. Set COALESCE_SCREENSHOT_DIR to keep images (comparison-*.png).

#include "app/EditHistory.h"
#include "app/SessionController.h"
#include "model/Workbench.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/FileBytes.h"
#include "tests/support/FramePartitionComparison.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ComparisonFramesModel.h"
#include "views/ComparisonMatchesModel.h"
#include "views/ComparisonPanel.h"
#include "views/ComparisonSetupEditor.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QHeaderView>
#include <QListWidget>
#include <QProcess>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <memory>
#include <set>
#include <vector>

namespace coalesce {
namespace {

constexpr int kJobTimeoutMs = 120000; // indexing, inflating, analyses and comparisons
constexpr std::size_t kFrame = 80;    // late, with many clusters

using Frames = views::ComparisonFramesModel;
using Matches = views::ComparisonMatchesModel;

} // namespace

class ComparisonDockTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    std::shared_ptr<const model::ClusterRun> a_, b_, c_;
    model::ClusterRunId aId_ = model::kNoClusterRun, bId_ = model::kNoClusterRun,
                        cId_ = model::kNoClusterRun;

    views::ComparisonPanel& panel() { return window().comparisonPanel(); }
    const Frames& frames() { return panel().framesModel(); }
    const Matches& matches() { return panel().matchesModel(); }
    QListWidget* runList() { return child<QListWidget>("comparisonRunList"); }
    QUndoStack& history() { return window().edits().stack(); }
    model::DataSetId dataSet() { return workbench_->currentDataSetId(); }
    model::ComparisonSetup setup() { return workbench_->comparison(dataSet()); }

    // Ticks (or unticks) the run's box in the list, as a click on it does.
    void check(model::ClusterRunId run, bool on) {
        const std::vector<model::ClusterRunId> listed = panel().setupEditor().listedRuns();
        const auto row = std::ranges::find(listed, run) - listed.begin();
        QListWidgetItem* item = runList()->item(int(row));
        QVERIFY(item != nullptr);
        item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
    }
    // Until the panel shows the comparison of exactly `runs`.
    bool waitForComparisonOf(const std::vector<model::ClusterRunId>& runs) {
        return tests::eventually(
            [&] {
                const auto& c = frames().comparison();
                return window().jobs().isIdle() && setup().runs == runs && c &&
                       c->runNames.size() == runs.size() && frames().rowCount() > 0;
            },
            kJobTimeoutMs);
    }
    double cell(int row, int column) {
        return frames().index(row, column).data(Frames::ValueRole).toDouble();
    }
    void click(QTableView& table, const QModelIndex& index) {
        table.scrollTo(index);
        QTest::mouseClick(table.viewport(), Qt::LeftButton, Qt::NoModifier,
                          table.visualRect(index).center());
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-comparison-dock-test"));
        QVERIFY(showNewWindow());
        window().resize(1260, 960);
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        a_ = tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=a");
        aId_ = workbench_->activeClusterRun();
        b_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.5,name=b");
        bId_ = workbench_->activeClusterRun();
        c_ = tests::addComputedRun(*workbench_, "distance:cutoff=1.3,name=c");
        cId_ = workbench_->activeClusterRun();
        QVERIFY(a_ && b_ && c_);
        workbench_->setActiveClusterRun(aId_);
        auto* dock = child<QDockWidget>("comparisonDock");
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(runList()->isVisible(), kRenderTimeoutMs);
        window().resizeDocks({dock}, {340}, Qt::Vertical);
        QCOMPARE(runList()->count(), 3);
        QVERIFY(!setup().compares());
    }

    void checkingTwoRunsComparesThemFrameByFrame() {
        check(aId_, true);
        check(bId_, true);
        QVERIFY(waitForComparisonOf({aId_, bId_}));
        QCOMPARE(frames().rowCount(), int(a_->frameCount()));
        QCOMPARE(frames().columnCount(), 7);
        QCOMPARE(frames().headerData(6, Qt::Horizontal).toString(), QStringLiteral("ARI a–b"));
        bool ariBelowOne = false;
        for (int row = 0; row < frames().rowCount(); ++row) {
            const algorithms::PartitionComparison expected =
                tests::compareFrame(*a_, *b_, std::size_t(row));
            QCOMPARE(cell(row, Frames::FrameColumn), double(row));
            QCOMPARE(cell(row, Frames::TimestepColumn), double(a_->timesteps()[std::size_t(row)]));
            QCOMPARE(cell(row, 2), double(expected.clustersA));
            QCOMPARE(cell(row, 3), double(expected.clustersB));
            QCOMPARE(cell(row, 4), double(expected.largestA));
            QCOMPARE(cell(row, 5), double(expected.largestB));
            QCOMPARE(cell(row, 6), expected.adjustedRandIndex);
            ariBelowOne = ariBelowOne || expected.adjustedRandIndex < 0.999;
        }
        QVERIFY(ariBelowOne); // the criteria differ: the test can tell a wrong column
        workbench_->setCurrentFrameIndex(kFrame);
        QVERIFY(waitForCurrentFrame());
        QCOMPARE(matches().rowCount(), int(tests::compareFrame(*a_, *b_, kFrame).matches.size()));
        keepWindowScreenshot(QStringLiteral("comparison-window.png"));
        keepWidgetScreenshot(panel(), QStringLiteral("comparison-panel.png"));
    }

    void eachEditOfTheSetUpIsOneUndoStep() {
        const model::ComparisonSetup before = setup();
        const int steps = history().count();
        runList()->setCurrentRow(1);
        QTest::mouseClick(child<QWidget>("comparisonRunUp"), Qt::LeftButton);
        QCOMPARE(setup().runs, (std::vector{bId_, aId_}));
        QCOMPARE(history().count(), steps + 1);
        child<QCheckBox>("comparisonAlignToFirst")->click();
        QVERIFY(!setup().alignToFirst);
        QCOMPARE(history().count(), steps + 2);
        history().undo();
        QVERIFY(setup().alignToFirst);
        history().undo();
        QVERIFY(setup() == before);
        history().redo();
        QCOMPARE(setup().runs, (std::vector{bId_, aId_}));
        history().undo();
        QVERIFY(waitForComparisonOf({aId_, bId_}));
    }

    void theCurrentFrameRowFollowsTheWorkbenchAndAClickedRowSetsTheFrame() {
        QTableView& table = panel().framesTable();
        for (const std::size_t frame : {std::size_t(5), std::size_t(95), kFrame}) {
            workbench_->setCurrentFrameIndex(frame);
            const QModelIndex row = frames().index(int(frame), 0);
            QVERIFY(row.data(Qt::FontRole).value<QFont>().bold());
            QVERIFY(!frames().index(int(frame) - 1, 0).data(Qt::FontRole).value<QFont>().bold());
            QVERIFY(table.viewport()->rect().intersects(table.visualRect(row)));
        }
        click(table, frames().index(20, 3));
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(20));
        workbench_->setCurrentFrameIndex(kFrame);
        QVERIFY(waitForCurrentFrame());
    }

    void aTrackSelectedInRunAShadesTheMatchRowsHoldingItsMolecules() {
        // The track of A's largest cluster at the frame.
        const auto& clusters = a_->properties(kFrame).clusters();
        const auto largest = std::ranges::max_element(
            clusters, {}, [](const model::ClusterRecord& r) { return r.size; });
        const std::uint32_t cluster = largest->cluster;
        const std::uint32_t track = a_->tracks().trackOf(kFrame, cluster);
        window().edits().setSelection(model::Selection::ofTracks(dataSet(), aId_, *a_, {track}));
        // The B clusters holding some of its molecules are those matched with it.
        std::set<std::uint32_t> partners;
        for (const auto& m : tests::compareFrame(*a_, *b_, kFrame).matches)
            if (m.clusterA == cluster)
                partners.insert(m.clusterB);
        QVERIFY(!partners.empty());
        int shaded = 0, plain = 0;
        for (int row = 0; row < matches().rowCount(); ++row) {
            const model::ClusterMatch& m = matches().matchOfRow(row);
            const double overlap = matches().index(row, 0).data(Matches::OverlapRole).toDouble();
            const bool holds = m.clusterA == cluster || partners.contains(m.clusterB);
            QCOMPARE(overlap > 0.0, holds);
            if (m.clusterA == cluster)
                QCOMPARE(overlap, 1.0); // A's cluster of the track holds all of it
            (holds ? shaded : plain) += 1;
        }
        QVERIFY(shaded > 0 && plain > 0);
        keepWidgetScreenshot(panel(), QStringLiteral("comparison-selection.png"));
    }

    void aClickedMatchRowSelectsItsClustersTrack() {
        window().edits().setSelection({});
        QTableView& table = panel().matchesTable();
        const auto* proxy = static_cast<const QSortFilterProxyModel*>(table.model());
        const QModelIndex first = proxy->index(0, Matches::ClusterAColumn);
        const model::ClusterMatch m = matches().matchOfRow(proxy->mapToSource(first).row());
        const int steps = history().count();
        click(table, first);
        model::Selection selection = workbench_->selection();
        QCOMPARE(selection.origin, model::Selection::Origin::Track);
        QCOMPARE(selection.run, aId_);
        QCOMPARE(selection.tracks, std::vector{a_->tracks().trackOf(kFrame, m.clusterA)});
        QCOMPARE(history().count(), steps + 1);
        click(table, proxy->index(0, Matches::ClusterBColumn));
        selection = workbench_->selection();
        QCOMPARE(selection.run, bId_);
        QCOMPARE(selection.tracks, std::vector{b_->tracks().trackOf(kFrame, m.clusterB)});
        history().undo();
        QCOMPARE(workbench_->selection().run, aId_);
    }

    void theCsvExportEqualsCompareCommandsFramesCsv() {
        const QString session = temp_.filePath("compare.coalesce-session");
        QVERIFY(window().sessions().save(session));
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        const QString exported = temp_.filePath("exported.csv");
        QVERIFY(panel().exportFramesCsv(exported));
        QProcess process;
        process.start(COALESCE_EXECUTABLE,
                      {"compare", session, "--runs", "a,b", "--out", temp_.filePath("compared")});
        QVERIFY(process.waitForFinished(kJobTimeoutMs));
        QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
        const std::string cli =
            tests::readFileBytes(temp_.filePath("compared/frames.csv").toStdString());
        QVERIFY(cli.starts_with("frame,timestep,clusters_a,clusters_b,largest_a,largest_b,ari\n"));
        QCOMPARE(tests::readFileBytes(exported.toStdString()), cli);
    }

    void addToComparisonInTheCriteriaPanelsRunListAppendsTheRun() {
        auto* runs = child<QTreeWidget>("clusterRunList");
        const QList<QTreeWidgetItem*> c = runs->findItems("c", Qt::MatchExactly, 1);
        QCOMPARE(c.size(), 1);
        runs->setCurrentItem(c.front()); // selecting a run there makes it active
        const int steps = history().count();
        child<QAction>("addToComparisonAction")->trigger();
        QCOMPARE(setup().runs, (std::vector{aId_, bId_, cId_}));
        QCOMPARE(history().undoText(), QStringLiteral("Compare Run c"));
        QVERIFY(history().count() > steps);
        history().undo();
        QCOMPARE(setup().runs, (std::vector{aId_, bId_}));
        workbench_->setActiveClusterRun(aId_);
    }

    void threeComparedRunsGiveTwoAriColumns() {
        check(cId_, true);
        QVERIFY(waitForComparisonOf({aId_, bId_, cId_}));
        QCOMPARE(frames().columnCount(), 2 + 3 + 3 + 2);
        QCOMPARE(frames().headerData(8, Qt::Horizontal).toString(), QStringLiteral("ARI a–b"));
        QCOMPARE(frames().headerData(9, Qt::Horizontal).toString(), QStringLiteral("ARI b–c"));
        for (const int row : {0, 50, int(kFrame)}) {
            const auto ab = tests::compareFrame(*a_, *b_, std::size_t(row));
            const auto bc = tests::compareFrame(*b_, *c_, std::size_t(row));
            QCOMPARE(cell(row, 4), double(bc.clustersB));
            QCOMPARE(cell(row, 7), double(bc.largestB));
            QCOMPARE(cell(row, 8), ab.adjustedRandIndex);
            QCOMPARE(cell(row, 9), bc.adjustedRandIndex);
        }
        // The matches of the second pair.
        panel().setShownPair(1);
        QCOMPARE(matches().rowCount(), int(tests::compareFrame(*b_, *c_, kFrame).matches.size()));
        keepWidgetScreenshot(panel(), QStringLiteral("comparison-three-runs.png"));
    }

    void aSavedSessionBringsTheSetUpBack() {
        model::ComparisonSetup saved = setup();
        saved.runs = {cId_, aId_};
        saved.alignToFirst = false;
        saved.plots = {"sizes"};
        workbench_->setComparison(dataSet(), saved);
        const QString session = temp_.filePath("setup.coalesce-session");
        QVERIFY(window().sessions().save(session));
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);

        window_.reset();
        workbench_ = std::make_unique<model::Workbench>();
        QVERIFY(showNewWindow());
        window().openFiles({session});
        // The runs come back one by one, from their results files.
        QVERIFY(tests::eventually(
            [&] {
                return window().jobs().isIdle() && dataSet() != model::kNoDataSet &&
                       workbench_->clusterRuns(dataSet()).size() == 3 && setup().runs.size() == 2;
            },
            kJobTimeoutMs));
        const model::ComparisonSetup restored = setup();
        QCOMPARE(workbench_->clusterRun(restored.runs[0])->info().name, std::string("c"));
        QCOMPARE(workbench_->clusterRun(restored.runs[1])->info().name, std::string("a"));
        QVERIFY(!restored.alignToFirst);
        QCOMPARE(restored.plots, std::vector<std::string>{"sizes"});
        QVERIFY(waitForComparisonOf(restored.runs));
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::ComparisonDockTest>(argc, argv);
}

#include "ComparisonDockTest.moc"
