// Edit ▸ Undo / Redo in the real main window (xvfb-run): each kind of edit the user makes is
// one step that undo and redo take back and forth exactly, and the actions name the step; views
// showing an undone or redone selection (the Clusters table's rows) make no step of their own.
#include "app/EditHistory.h"

#include "tests/support/HandBuiltClusterRun.h"
#include "tests/support/MainWindowHarness.h"
#include "views/ClusterRunPanel.h"
#include "views/ClusterTableModel.h"

#include <QAction>
#include <QColorDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableView>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <algorithm>
#include <vector>

namespace coalesce {

namespace {
constexpr int kJobTimeoutMs = 120000; // indexing, inflating and the first frame
} // namespace

class EditHistoryTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    QAction* undo() { return action("undoAction"); }
    QAction* redo() { return action("redoAction"); }
    QAction* action(const char* name) {
        auto* found = window().findChild<QAction*>(QString::fromLatin1(name));
        if (found == nullptr)
            QTest::qFail(qPrintable(QStringLiteral("no action %1").arg(name)), __FILE__, __LINE__);
        return found;
    }
    QUndoStack& stack() { return window().edits().stack(); }
    const model::ParticleType& type0() { return workbench_->currentDataSet()->types()[0]; }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-edit-history-test"));
        QVERIFY(showNewWindow());
        window().openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(waitForCurrentFrame());
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void theEditMenuFollowsTheFileMenuWithUndoAndRedo() {
        const QList<QAction*> menus = window().menuBar()->actions();
        QVERIFY(menus.size() > 2);
        QCOMPARE(menus[0]->text(), QStringLiteral("&File"));
        QCOMPARE(menus[1]->text(), QStringLiteral("&Edit"));
        QCOMPARE(menuEntries("&Edit"), (QList<QAction*>{undo(), redo()}));
    }

    void openingAFileLeavesNothingToUndo() {
        QCOMPARE(stack().count(), 0);
        QVERIFY(!undo()->isEnabled());
        QVERIFY(!redo()->isEnabled());
        QCOMPARE(undo()->shortcut(), QKeySequence(QKeySequence::Undo));
        QCOMPARE(redo()->shortcut(), QKeySequence(QKeySequence::Redo));
    }

    void aRadiusSpinBoxDragOfFiveChangesIsOneUndoStep() {
        const model::ParticleType before = type0();
        auto* spin = child<QDoubleSpinBox>("radiusSpinBox0");
        for (int i = 1; i <= 5; ++i)
            spin->setValue(before.radius + 0.1 * i);
        QCOMPARE(stack().count(), 1);
        const model::ParticleType after = type0();
        QVERIFY(undo()->isEnabled());
        QCOMPARE(undo()->text(),
                 QStringLiteral("&Undo Radius of %1").arg(QString::fromStdString(before.name)));
        undo()->trigger();
        QVERIFY(type0() == before);
        QCOMPARE(spin->value(), before.radius);
        QVERIFY(!undo()->isEnabled());
        QVERIFY(redo()->isEnabled());
        redo()->trigger();
        QVERIFY(type0() == after);
        QCOMPARE(stack().count(), 1); // the panel echoing the value pushed nothing
    }

    void aTypeColourChosenIsUndoneAndRedone() {
        const model::ParticleType before = type0();
        QTest::mouseClick(child<QToolButton>("colourButton0"), Qt::LeftButton);
        auto* dialog = window().findChild<QColorDialog*>("typeColourDialog");
        QVERIFY(dialog != nullptr);
        dialog->setCurrentColor(QColor(255, 0, 0));
        dialog->accept();
        QTRY_VERIFY(type0().colour != before.colour);
        const model::ParticleType after = type0();
        QVERIFY(undo()->text().contains("Colour of"));
        undo()->trigger();
        QVERIFY(type0() == before);
        redo()->trigger();
        QVERIFY(type0() == after);
    }

    void aViewSwitchToggledInTheMenuIsOneStepNamedAfterIt() {
        QAction* depthCueing = action("depthCueingAction");
        const model::ViewSettings before = view().viewSettings();
        depthCueing->trigger();
        QVERIFY(view().viewSettings().depthCueing != before.depthCueing);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Depth Cueing"));
        undo()->trigger();
        QVERIFY(view().viewSettings() == before);
        QCOMPARE(depthCueing->isChecked(), before.depthCueing);
        QCOMPARE(redo()->text(), QStringLiteral("&Redo Depth Cueing"));
        redo()->trigger();
        QCOMPARE(depthCueing->isChecked(), !before.depthCueing);
        // Two clicks are two steps, not one that merged back to nothing.
        const int steps = stack().count();
        depthCueing->trigger();
        QCOMPARE(stack().count(), steps + 1);
    }

    void anAntiAliasingModeChosenIsUndone() {
        const model::ViewSettings before = view().viewSettings();
        action(before.antiAliasing == model::AntiAliasing::None ? "antiAliasingMsaaAction"
                                                                : "antiAliasingNoneAction")
            ->trigger();
        QVERIFY(view().antiAliasing() != before.antiAliasing);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Anti-Aliasing"));
        undo()->trigger();
        QVERIFY(view().viewSettings() == before);
    }

    void aPickAndAClearedSelectionAreUndoneAndRedone() {
        const model::Selection before = workbench_->selection();
        Q_EMIT view().particlesPicked({0, 2}, views::ParticleView::PickMode::Replace);
        const model::Selection picked = workbench_->selection();
        QCOMPARE(picked.particleIds.size(), 2u);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Selection"));
        Q_EMIT view().particlesPicked({}, views::ParticleView::PickMode::Replace);
        QVERIFY(workbench_->selection().particleIds.empty());
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Clear Selection"));
        undo()->trigger();
        QVERIFY(workbench_->selection() == picked);
        undo()->trigger();
        QVERIFY(workbench_->selection() == before);
        redo()->trigger();
        QVERIFY(workbench_->selection() == picked);
    }

    void aRemovedRunComesBackTheSameAndActiveAsItWas() {
        const auto run = tests::handBuiltClusterRun();
        const model::ClusterRunId id =
            workbench_->addClusterRun(workbench_->currentDataSetId(), run);
        auto* runs = child<QTreeWidget>("clusterRunList");
        QCOMPARE(runs->topLevelItemCount(), 1);
        runs->topLevelItem(0)->setSelected(true);
        QCOMPARE(workbench_->activeClusterRun(), id);
        QVERIFY(undo()->text().contains("Activate Run hand"));

        QTest::mouseClick(child<QPushButton>("removeRunButton"), Qt::LeftButton);
        QVERIFY(workbench_->clusterRun(id) == nullptr);
        QCOMPARE(workbench_->activeClusterRun(), model::kNoClusterRun);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Remove Run hand"));

        undo()->trigger();
        QCOMPARE(workbench_->clusterRun(id), run); // the same immutable run, under its id
        QCOMPARE(workbench_->activeClusterRun(), id);
        QCOMPARE(runs->topLevelItemCount(), 1);
        redo()->trigger();
        QVERIFY(workbench_->clusterRun(id) == nullptr);
        undo()->trigger();
        undo()->trigger(); // the activation before the removal
        QCOMPARE(workbench_->clusterRun(id), run);
        QCOMPARE(workbench_->activeClusterRun(), model::kNoClusterRun);
    }

    void runsAFinishedJobAddedAreTakenAwayAndPutBackTheSame() {
        const model::DataSetId dataSet = workbench_->currentDataSetId();
        const std::vector<model::ClusterRunId> before = workbench_->clusterRuns(dataSet);
        const model::ClusterRunId activeBefore = workbench_->activeClusterRun();
        auto* run = child<QPushButton>("runButton");
        QVERIFY(run->isEnabled());
        QTest::mouseClick(run, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(window().jobs().isIdle(), kJobTimeoutMs);
        const std::vector<model::ClusterRunId> after = workbench_->clusterRuns(dataSet);
        QCOMPARE(after.size(), before.size() + 1);
        const model::ClusterRunId added = after.back();
        const auto data = workbench_->clusterRun(added);
        QCOMPARE(workbench_->activeClusterRun(), added);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Add Run"));

        undo()->trigger();
        QVERIFY(workbench_->clusterRuns(dataSet) == before);
        QCOMPARE(workbench_->activeClusterRun(), activeBefore);
        redo()->trigger();
        QCOMPARE(workbench_->clusterRun(added), data); // the same immutable run
        QCOMPARE(workbench_->activeClusterRun(), added);
    }

    void rowsSelectedInTheClusterTableAreUndoneAndRedoneAndTheRowsFollow() {
        // The run the previous test added is active; its clusters at the last frame.
        workbench_->setCurrentFrameIndex(workbench_->currentDataSet()->frameCount() - 1);
        QVERIFY(waitForCurrentFrame());
        auto* dock = child<QDockWidget>("clusterTableDock");
        dock->raise();
        window().resizeDocks({dock}, {320}, Qt::Vertical);
        auto* table = child<QTableView>("clusterTable");
        QTRY_VERIFY_WITH_TIMEOUT(table->isVisible() && table->model()->rowCount() >= 2,
                                 kJobTimeoutMs);
        const auto clusterOf = [&](int row) {
            return table->model()
                ->index(row, views::ClusterTableModel::ClusterColumn)
                .data()
                .toUInt();
        };
        const auto selectedRows = [&] {
            std::vector<std::uint32_t> clusters;
            for (const QModelIndex& row : table->selectionModel()->selectedRows())
                clusters.push_back(clusterOf(row.row()));
            std::sort(clusters.begin(), clusters.end());
            return clusters;
        };
        const auto click = [&](int row, Qt::KeyboardModifiers modifiers) {
            QTest::mouseClick(table->viewport(), Qt::LeftButton, modifiers,
                              table->visualRect(table->model()->index(row, 0)).center());
        };
        const model::Selection before = workbench_->selection();
        click(0, Qt::NoModifier);
        const model::Selection one = workbench_->selection();
        QCOMPARE(one.origin, model::Selection::Origin::Cluster);
        QCOMPARE(undo()->text(), QStringLiteral("&Undo Selection"));
        click(1, Qt::ControlModifier);
        const model::Selection two = workbench_->selection();
        std::vector<std::uint32_t> both{clusterOf(0), clusterOf(1)};
        std::sort(both.begin(), both.end());
        QCOMPARE(two.clusters, both);
        const int steps = stack().count();

        undo()->trigger();
        QVERIFY(workbench_->selection() == one);
        QCOMPARE(selectedRows(), std::vector<std::uint32_t>{clusterOf(0)});
        undo()->trigger();
        QVERIFY(workbench_->selection() == before);
        redo()->trigger();
        redo()->trigger();
        QVERIFY(workbench_->selection() == two);
        QCOMPARE(selectedRows(), both);
        QCOMPARE(stack().count(), steps); // rows selected to show a step are no steps
    }

    void closingADataSetClearsTheHistory() {
        QVERIFY(stack().count() > 0);
        action("closeDataSetAction")->trigger();
        QCOMPARE(stack().count(), 0);
        QVERIFY(!undo()->isEnabled());
    }
};

} // namespace coalesce

int main(int argc, char** argv) {
    return coalesce::tests::runMainWindowTest<coalesce::EditHistoryTest>(argc, argv);
}

#include "EditHistoryTest.moc"
