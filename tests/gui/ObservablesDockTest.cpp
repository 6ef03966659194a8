// The "Observables" dock in the real main window (xvfb-run): the View menu shows it, it plots the
// runs the data set's comparison set-up compares (two criteria computed on the demo), toggling a
// plot is an undo step that undo and redo take back and forth, and a click on a time plot sets the
// current frame. Set COALESCE_SCREENSHOT_DIR to keep the panel's image (the README's picture).

#include "app/EditHistory.h"
#include "tests/support/ComputedClusterRun.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ObservablesPanel.h"
#include "views/plots/QCustomPlotHeader.h"
#include "views/plots/TimeSeriesPlot.h"

#include <QAction>
#include <QDockWidget>
#include <QToolButton>
#include <QUndoStack>

namespace coalesce {

namespace {
constexpr int kJobTimeoutMs = 120000; // indexing, inflating, clustering and the first frame
} // namespace

class ObservablesDockTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    model::ClusterRunId tw_ = model::kNoClusterRun;
    model::ClusterRunId d_ = model::kNoClusterRun;

    views::ObservablesPanel& panel() { return *child<views::ObservablesPanel>("observablesPanel"); }
    QUndoStack& stack() { return window().edits().stack(); }
    QAction* action(const char* name) { return window().findChild<QAction*>(name); }
    std::vector<std::string> shownPlots() {
        return views::ObservablesPanel::shownPlots(
            workbench_->comparison(workbench_->currentDataSetId()));
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-observables-dock-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(waitForCurrentFrame());
        QVERIFY(tests::addComputedRun(*workbench_, "geometric:cutoff=1.5,name=tw"));
        tw_ = workbench_->activeClusterRun();
        QVERIFY(tests::addComputedRun(*workbench_, "distance:cutoff=1.5,name=d"));
        d_ = workbench_->activeClusterRun();
        model::ComparisonSetup setup;
        setup.runs = {tw_, d_};
        workbench_->setComparison(workbench_->currentDataSetId(), setup);
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theDockPlotsTheComparedRuns() {
        auto* dock = child<QDockWidget>("observablesDock");
        QVERIFY(menuEntries("&View").contains(dock->toggleViewAction()));
        QCOMPARE(panel().runs().size(), std::size_t(2));
        QCOMPARE(panel().runs()[0].id, tw_);
        QCOMPARE(panel().runs()[1].id, d_);
        QCustomPlot& largest = panel().plot("largest_cluster")->plot();
        QCOMPARE(largest.graphCount(), 2);
        const auto& frames = workbench_->clusterRun(d_)->observables().frames();
        QCOMPARE(largest.graph(1)->data()->size(), int(frames.size()));
        QCOMPARE(largest.graph(1)->data()->at(70)->value, double(frames[70].largestCluster));
        // Floated, large, at a frame where droplets have grown: the README's picture.
        dock->setFloating(true);
        dock->resize(1280, 800);
        dock->raise();
        workbench_->setCurrentFrameIndex(70);
        QVERIFY(tests::eventually([&] { return largest.height() > 250; }, kJobTimeoutMs));
        keepWidgetScreenshot(panel(), "observables-dock-panel.png");
        dock->setFloating(false);
    }

    void togglingAPlotIsAStepThatUndoAndRedoTakeBackAndForth() {
        const int steps = stack().index();
        QToolButton* sizes = panel().toggle("size_distribution");
        QVERIFY(sizes->isChecked());
        sizes->click();
        QCOMPARE(stack().index(), steps + 1);
        QCOMPARE(action("undoAction")->text(), QStringLiteral("&Undo Show Plots"));
        QVERIFY(!sizes->isChecked());
        QCOMPARE(shownPlots(), (std::vector<std::string>{"clusters_over_time", "largest_cluster",
                                                         "rate_and_critical_size"}));
        // The comparison's runs stay as they are.
        QCOMPARE(workbench_->comparison(workbench_->currentDataSetId()).runs.size(),
                 std::size_t(2));
        action("undoAction")->trigger();
        QVERIFY(sizes->isChecked());
        QCOMPARE(shownPlots(), views::ObservablesPanel::plotKeys());
        action("redoAction")->trigger();
        QVERIFY(!sizes->isChecked());
        action("undoAction")->trigger();
        QVERIFY(sizes->isChecked());
    }

    void clickingATimePlotSetsTheCurrentFrame() {
        workbench_->setCurrentFrameIndex(0);
        auto& plot = static_cast<views::TimeSeriesPlot&>(*panel().plot("clusters_over_time"));
        QCustomPlot& custom = plot.plot();
        const auto& frames = workbench_->clusterRun(tw_)->observables().frames();
        const QPoint at(int(std::lround(custom.xAxis->coordToPixel(frames[40].time))),
                        custom.axisRect()->rect().center().y());
        QTest::mouseClick(&custom, Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(workbench_->currentFrameIndex(), std::size_t(40));
        QCOMPARE(plot.cursorTime(), std::optional<double>(frames[40].time));
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::ObservablesDockTest>(argc, argv);
}

#include "ObservablesDockTest.moc"
