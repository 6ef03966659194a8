// Drives the criteria panel in the real main window headless (xvfb-run): opens the demo
// trajectory, types parameters into the generated form, runs the geometric criterion as a
// background job and finds the run in the Workbench and the run list; a bad value disables
// Run with a message; an edited copy comes back into the editors, and a loaded spec edited in
// the form gives the edited spec; a queue of runs can be cancelled with the GUI still
// answering; a failing run reaches the log and the error dialog; closing the data set during
// a job drops it.
// Set COALESCE_SCREENSHOT_DIR to keep an image of the panel (cluster-run-panel-*.png).

#include "views/ClusterRunPanel.h"

#include "algorithms/ClusterRunRequest.h"
#include "app/MainWindow.h"
#include "model/Workbench.h"
#include "tests/support/MainWindowHarness.h"
#include "views/Colouring.h"
#include "views/ParameterEditor.h"
#include "views/ParticleView.h"
#include "views/SweepDialog.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <memory>

using namespace coalesce;
using views::LogPanel;

namespace {

constexpr int kJobTimeoutMs = 180000; // indexing, inflating, or clustering 101 frames

} // namespace

class ClusterRunPanelTest : public QObject, public tests::MainWindowHarness {
    Q_OBJECT

private:
    views::ClusterRunPanel* panel() { return child<views::ClusterRunPanel>("clusterRunPanel"); }
    views::ParameterEditor* parameters() {
        return child<views::ParameterEditor>("criterionParameters");
    }
    QPushButton* runButton() { return child<QPushButton>("runButton"); }
    QTreeWidget* runList() { return child<QTreeWidget>("clusterRunList"); }
    QLineEdit* field(const char* key) {
        auto* line = qobject_cast<QLineEdit*>(parameters()->field(QString::fromLatin1(key)));
        if (line == nullptr)
            QTest::qFail(qPrintable(QStringLiteral("no line edit for %1").arg(key)), __FILE__,
                         __LINE__);
        return line;
    }
    std::size_t runCount() const {
        return workbench_->clusterRuns(workbench_->currentDataSetId()).size();
    }

    // Replaces the field's text the way a user does: select all, type.
    void typeInto(QLineEdit* line, const QString& text) {
        line->setFocus();
        line->selectAll();
        QTest::keyClicks(line, text);
    }

    void chooseCriterion(const QString& kind) {
        auto* combo = child<QComboBox>("criterionCombo");
        const int index = combo->findData(kind);
        QVERIFY2(index >= 0, qPrintable(kind));
        combo->setCurrentIndex(index);
    }

    void keepScreenshot(const QString& tag) {
        keepWidgetScreenshot(*child<QWidget>("clusterRunDock"),
                             QStringLiteral("cluster-run-panel-%1.png").arg(tag));
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(startWorkbench("coalesce-cluster-panel-test"));
        QVERIFY(showNewWindow());
    }

    void cleanupTestCase() {
        window_.reset();
        workbench_.reset();
    }

    void withoutADataSetThePanelIsDisabledWithAHint() {
        QVERIFY(child<QLabel>("clusterRunEmptyHint")->isVisible());
        QVERIFY(!runButton()->isEnabled());
        QVERIFY(!child<QPushButton>("addToQueueButton")->isEnabled());
        auto* dock = child<QDockWidget>("clusterRunDock");
        QVERIFY(dock->isVisible());
        QCOMPARE(dock->widget(), panel());
        keepScreenshot("empty");
    }

    void openingTheDemoEnablesThePanel() {
        window_->openFiles({kDemo});
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QCOMPARE(workbench_->dataSets().size(), 1u);
        QVERIFY(child<QLabel>("clusterRunEmptyHint")->isHidden());
        QVERIFY(runButton()->isEnabled());
        QCOMPARE(runList()->topLevelItemCount(), 0);
    }

    void aNegativeCutoffDisablesRunWithAMessage() {
        chooseCriterion("geometric");
        typeInto(field("cutoff"), "-1");
        QVERIFY(!runButton()->isEnabled());
        QVERIFY(!child<QPushButton>("addToQueueButton")->isEnabled());
        QVERIFY(field("cutoff")->property("invalid").toBool());
        auto* message = parameters()->findChild<QLabel*>("parameterMessage");
        QVERIFY(message->isVisible());
        QVERIFY2(message->text().contains("'cutoff'") && message->text().contains("(0, inf)"),
                 qPrintable(message->text()));
        QCOMPARE(runButton()->toolTip(), message->text());
        QVERIFY(child<QLineEdit>("specPreview")->text().isEmpty());
        keepScreenshot("invalid");
    }

    void runningGeometricAddsItsRunToTheWorkbenchAndTheList() {
        typeInto(field("cutoff"), "1.5");
        QVERIFY(runButton()->isEnabled());
        const QString spec = child<QLineEdit>("specPreview")->text();
        QVERIFY2(spec.startsWith("geometric:cutoff=1.5,neighbours=4,") &&
                     spec.endsWith(",name=geometric"),
                 qPrintable(spec));
        QTest::mouseClick(runButton(), Qt::LeftButton);
        QVERIFY(!window_->jobs().isIdle());
        QCOMPARE(window_->jobs().jobs().front().label, QStringLiteral("Clustering geometric…"));
        // The name is taken while the run is computed, not only once it is in the Workbench.
        QCOMPARE(child<QLineEdit>("runNameEdit")->placeholderText(), QStringLiteral("geometric-2"));
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QVERIFY2(logged(LogPanel::Severity::Error, {}).isEmpty(),
                 qPrintable(logged(LogPanel::Severity::Error, {}).join('\n')));
        QCOMPARE(runCount(), 1u);

        const model::ClusterRunId id = workbench_->clusterRuns(workbench_->currentDataSetId())[0];
        const auto run = workbench_->clusterRun(id);
        const auto request = algorithms::ClusterRunRequest::parse(spec.toStdString());
        QCOMPARE(run->info().title, request.title());
        QCOMPARE(QString::fromStdString(run->info().title),
                 QString::fromUtf8("geometric d=1.5 n≥4"));
        QCOMPARE(run->info().name, std::string("geometric"));
        const auto last =
            run->frameOfTimestep(workbench_->currentDataSet()->trajectory().frames->timestep(100));
        QVERIFY(last.has_value());
        QVERIFY(run->properties(*last).clusterCount() > 0);
        QCOMPARE(workbench_->activeClusterRun(), id);

        QCOMPARE(runList()->topLevelItemCount(), 1);
        QCOMPARE(runList()->topLevelItem(0)->text(0), QString::fromStdString(run->info().title));
        QCOMPARE(runList()->topLevelItem(0)->text(1), QStringLiteral("geometric"));
        QVERIFY(runList()->topLevelItem(0)->isSelected());
        QCOMPARE(logged(LogPanel::Severity::Info, "Clustering finished").size(), 1);
        keepScreenshot("run");

        // "Colour by Finished Run" is on by default: the view shows the new run's clusters.
        QVERIFY(child<QAction>("colourByFinishedRunAction")->isChecked());
        QCOMPARE(view().colouring().source, views::Colouring::Source::Cluster);
        QCOMPARE(view().colouring().runTitle, run->info().title);
        QCOMPARE(child<QComboBox>("colourByCombo")->currentText(),
                 QString::fromStdString(view().colouring().label()));
        keepWindowScreenshot(QStringLiteral("cluster-run-panel-coloured-by-run.png"));
    }

    void theNextRunIsNamedAfterTheKindMadeUnique() {
        QCOMPARE(child<QLineEdit>("runNameEdit")->placeholderText(), QStringLiteral("geometric-2"));
        QVERIFY(child<QLineEdit>("specPreview")->text().endsWith(",name=geometric-2"));
        typeInto(child<QLineEdit>("runNameEdit"), "geometric");
        QVERIFY(!runButton()->isEnabled());
        QVERIFY(child<QLabel>("runPanelMessage")->isVisible());
        QVERIFY(child<QLabel>("runPanelMessage")->text().contains("'geometric' exists"));
        child<QLineEdit>("runNameEdit")->clear();
        QVERIFY(runButton()->isEnabled());
    }

    void selectingARunMakesItActive() {
        workbench_->setActiveClusterRun(model::kNoClusterRun);
        QVERIFY(runList()->selectedItems().isEmpty());
        QTreeWidgetItem* item = runList()->topLevelItem(0);
        QTest::mouseClick(runList()->viewport(), Qt::LeftButton, {},
                          runList()->visualItemRect(item).center());
        QCOMPARE(workbench_->activeClusterRun(),
                 workbench_->clusterRuns(workbench_->currentDataSetId())[0]);
    }

    void editCopyLoadsTheRunBackUnderANewName() {
        chooseCriterion("distance");
        QTest::mouseClick(child<QPushButton>("editCopyButton"), Qt::LeftButton);
        QCOMPARE(child<QComboBox>("criterionCombo")->currentData().toString(),
                 QStringLiteral("geometric"));
        QCOMPARE(field("cutoff")->text(), QStringLiteral("1.5"));
        QCOMPARE(child<QLineEdit>("runNameEdit")->text(), QStringLiteral("geometric-2"));
        QVERIFY(runButton()->isEnabled());
    }

    void aLoadedSpecEditedInTheFormGivesTheEditedSpecBack() {
        chooseCriterion("distance");
        QCOMPARE(panel()->loadSpec(" geometric : cutoff = 1.3 ,, neighbours=5,molecules=true,"
                                   "name=tw "),
                 QString());
        QCOMPARE(child<QComboBox>("criterionCombo")->currentData().toString(),
                 QStringLiteral("geometric"));
        QCOMPARE(panel()->spec(),
                 QStringLiteral("geometric:cutoff=1.3,neighbours=5,min_size=2,molecules=true,"
                                "name=tw"));
        typeInto(field("cutoff"), "1.4");
        const QString edited = panel()->spec();
        QCOMPARE(edited, QStringLiteral("geometric:cutoff=1.4,neighbours=5,min_size=2,"
                                        "molecules=true,name=tw"));
        chooseCriterion("distance");
        QCOMPARE(panel()->loadSpec(edited), QString());
        QCOMPARE(panel()->spec(), edited);
        QCOMPARE(child<QLineEdit>("specPreview")->text(), edited);
        QTest::mouseClick(child<QPushButton>("defaultsButton"), Qt::LeftButton);
    }

    void aMalformedSpecIsNotLoadedAndSaysWhy() {
        const QString before = panel()->spec();
        QVERIFY(panel()->loadSpec(":cutoff=1").contains("names no criterion kind"));
        QVERIFY(panel()->loadSpec("geometric:cutoff=1,cutoff=2").contains("given twice"));
        QVERIFY(panel()->loadSpec("voronoi:cutoff=1").contains("no criterion 'voronoi'"));
        QCOMPARE(panel()->spec(), before);
        const QString unknown = panel()->loadSpec("geometric:cut=1");
        QVERIFY2(unknown.contains("unknown parameter 'cut'"), qPrintable(unknown));
        QTest::mouseClick(child<QPushButton>("defaultsButton"), Qt::LeftButton);
    }

    void cancellingAQueueOfRunsLeavesNoRunAndTheGuiAnswers() {
        chooseCriterion("geometric");
        auto* add = child<QPushButton>("addToQueueButton");
        for (const char* cutoff : {"1.3", "1.4", "1.6", "1.7", "1.8", "1.9"}) {
            typeInto(field("cutoff"), cutoff);
            QTest::mouseClick(add, Qt::LeftButton);
        }
        QCOMPARE(panel()->queue().size(), 6);
        QCOMPARE(child<QListWidget>("runQueueList")->count(), 6);
        QVERIFY(runButton()->text().contains('6'));
        QTest::mouseClick(runButton(), Qt::LeftButton);
        QVERIFY(panel()->queue().isEmpty());
        QCOMPARE(window_->jobs().jobs().size(), 1u); // one job for the whole queue

        // The event loop turns while the job runs: a timer fires, the job is still there.
        bool ticked = false;
        QTimer::singleShot(20, this, [&ticked] { ticked = true; });
        QTRY_VERIFY(ticked);
        QVERIFY(!window_->jobs().isIdle());
        QTest::mouseClick(child<QToolButton>("jobCancelButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QCOMPARE(runCount(), 1u);
        QCOMPARE(runList()->topLevelItemCount(), 1);
        QCOMPARE(logged(LogPanel::Severity::Info, "was cancelled").size(), 1);
        QCOMPARE(child<QLineEdit>("runNameEdit")->placeholderText(),
                 QStringLiteral("geometric-2")); // the cancelled runs' names are free again
        QVERIFY(logged(LogPanel::Severity::Error, {}).isEmpty());
    }

    void removingARunTakesItOutOfTheWorkbenchAndTheList() {
        QTreeWidgetItem* item = runList()->topLevelItem(0);
        item->setSelected(true);
        QTest::mouseClick(child<QPushButton>("removeRunButton"), Qt::LeftButton);
        QCOMPARE(runCount(), 0u);
        QCOMPARE(runList()->topLevelItemCount(), 0);
        QCOMPARE(workbench_->activeClusterRun(), model::kNoClusterRun);
    }

    void aRunThatFailsIsReportedInTheLogAndADialog() {
        auto* molecules = qobject_cast<QCheckBox*>(
            child<views::ParameterEditor>("runParameters")->field("molecules"));
        QVERIFY(molecules != nullptr);
        molecules->click(); // the demo has no mol column
        QVERIFY(child<QLineEdit>("specPreview")->text().contains("molecules=true"));
        QTest::mouseClick(runButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        const QStringList errors = logged(LogPanel::Severity::Error, "needs a mol column");
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors[0].contains("traj.dump.gz"), qPrintable(errors[0]));
        auto* dialog = window_->findChild<QMessageBox*>("errorDialog");
        QVERIFY(dialog != nullptr && dialog->isVisible());
        QVERIFY(dialog->text().contains("needs a mol column"));
        dialog->accept();
        QCOMPARE(runCount(), 0u);
        molecules->click();
        QVERIFY(runButton()->isEnabled()); // the name is free again
        QVERIFY(child<QLineEdit>("specPreview")->text().endsWith(",name=geometric"));
    }

    void withColourByFinishedRunOffAFinishedRunLeavesTheColouringAlone() {
        auto* combo = child<QComboBox>("colourByCombo");
        combo->setCurrentIndex(0);
        Q_EMIT combo->activated(0);
        QCOMPARE(view().colouring().source, views::Colouring::Source::Type);
        child<QAction>("colourByFinishedRunAction")->setChecked(false);
        QTest::mouseClick(runButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QCOMPARE(runCount(), 1u);
        QCOMPARE(view().colouring().source, views::Colouring::Source::Type);
        child<QAction>("colourByFinishedRunAction")->setChecked(true);
    }

    void aSweepFromThePanelAddsEveryRunAsOneStepAndComparesThem() {
        chooseCriterion("geometric");
        const model::DataSetId dataSet = workbench_->currentDataSetId();
        const std::size_t before = runCount();
        const qsizetype errorsBefore = logged(LogPanel::Severity::Error, {}).size();
        QTest::mouseClick(child<QPushButton>("sweepButton"), Qt::LeftButton);
        auto* dialog = panel()->findChild<views::SweepDialog*>("sweepDialog");
        QVERIFY(dialog != nullptr && dialog->isVisible());
        const auto choose = [&dialog](const char* combo, const char* key) {
            auto* parameter = dialog->findChild<QComboBox*>(combo);
            parameter->setCurrentIndex(parameter->findData(QString::fromLatin1(key)));
        };
        const auto fieldOf = [&dialog](const char* name) {
            return dialog->findChild<QLineEdit*>(QString::fromLatin1(name));
        };
        QPushButton* ok =
            dialog->findChild<QDialogButtonBox*>("sweepButtons")->button(QDialogButtonBox::Ok);
        choose("sweepParameter1", "cutoff");
        QCOMPARE(fieldOf("sweepFrom1")->text(), field("cutoff")->text()); // the run's value
        typeInto(fieldOf("sweepFrom1"), "1.4");
        typeInto(fieldOf("sweepTo1"), "1.5");
        typeInto(fieldOf("sweepStep1"), "0");
        QVERIFY(!ok->isEnabled());
        auto* message = dialog->findChild<QLabel*>("sweepMessage");
        QVERIFY2(message->text().contains("step above 0"), qPrintable(message->text()));
        typeInto(fieldOf("sweepStep1"), "0.1");
        choose("sweepParameter2", "cutoff");
        QVERIFY(!ok->isEnabled());
        QVERIFY2(message->text().contains("two different"), qPrintable(message->text()));
        choose("sweepParameter2", "neighbours");
        typeInto(fieldOf("sweepFrom2"), "3");
        typeInto(fieldOf("sweepTo2"), "4");
        QVERIFY2(ok->isEnabled(), qPrintable(message->text()));
        const QString preview = dialog->findChild<QLabel*>("sweepPreview")->text();
        QVERIFY2(preview.startsWith("4 runs: geometric-2-cutoff_1.4-neighbours_3"),
                 qPrintable(preview));
        QCOMPARE(dialog->spec(),
                 QStringLiteral("geometric:cutoff=1.4:1.5:0.1,neighbours=3:4:1,min_size=2,"
                                "molecules=false,name=geometric-2"));
        QTest::mouseClick(ok, Qt::LeftButton);
        QCOMPARE(window_->jobs().jobs().size(), 1u); // one job for the whole sweep
        QCOMPARE(window_->jobs().jobs().front().label, QStringLiteral("Clustering 4 runs…"));
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QCOMPARE(logged(LogPanel::Severity::Error, {}).size(), errorsBefore);
        QCOMPARE(runCount(), before + 4);
        const std::vector<model::ClusterRunId> runs = workbench_->clusterRuns(dataSet);
        const std::vector<model::ClusterRunId> swept(runs.end() - 4, runs.end());
        QStringList names;
        for (const model::ClusterRunId id : swept)
            names << QString::fromStdString(workbench_->clusterRun(id)->info().name);
        QCOMPARE(names, (QStringList{"geometric-2-cutoff_1.4-neighbours_3",
                                     "geometric-2-cutoff_1.4-neighbours_4",
                                     "geometric-2-cutoff_1.5-neighbours_3",
                                     "geometric-2-cutoff_1.5-neighbours_4"}));
        QCOMPARE(workbench_->clusterRun(swept[2])->info().spec(),
                 std::string("geometric:cutoff=1.5,neighbours=3,min_size=2,"
                             "name=geometric-2-cutoff_1.5-neighbours_3"));
        QCOMPARE(workbench_->comparison(dataSet).runs, swept);
        QCOMPARE(runList()->topLevelItemCount(), int(before + 4));

        // One undo step takes the sweep and its comparison away; redo brings both back.
        child<QAction>("undoAction")->trigger();
        QCOMPARE(runCount(), before);
        QVERIFY(!workbench_->comparison(dataSet).compares());
        child<QAction>("redoAction")->trigger();
        QCOMPARE(runCount(), before + 4);
        QCOMPARE(workbench_->comparison(dataSet).runs, swept);

        // The same sweep again: its runs take free names and become the comparison.
        QTest::mouseClick(child<QPushButton>("sweepButton"), Qt::LeftButton);
        dialog = panel()->findChild<views::SweepDialog*>("sweepDialog");
        QVERIFY(dialog != nullptr);
        choose("sweepParameter1", "cutoff");
        typeInto(fieldOf("sweepFrom1"), "1.4");
        typeInto(fieldOf("sweepTo1"), "1.5");
        typeInto(fieldOf("sweepStep1"), "0.1");
        QTest::mouseClick(
            dialog->findChild<QDialogButtonBox*>("sweepButtons")->button(QDialogButtonBox::Ok),
            Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        const std::vector<model::ClusterRunId> again = workbench_->comparison(dataSet).runs;
        QCOMPARE(again.size(), 2u);
        QCOMPARE(workbench_->clusterRun(again[0])->info().name,
                 std::string("geometric-2-cutoff_1.4"));
        QCOMPARE(runCount(), before + 6);
        keepScreenshot("sweep");
    }

    void closingTheDataSetDuringAJobDropsItsResult() {
        const qsizetype errorsBefore = logged(LogPanel::Severity::Error, {}).size();
        QTest::mouseClick(runButton(), Qt::LeftButton);
        QVERIFY(!window_->jobs().isIdle());
        child<QAction>("closeDataSetAction")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(window_->jobs().isIdle(), kJobTimeoutMs);
        QVERIFY(workbench_->dataSets().empty());
        QCOMPARE(logged(LogPanel::Severity::Info, "its data set was closed").size(), 1);
        QCOMPARE(logged(LogPanel::Severity::Error, {}).size(), errorsBefore);
        QVERIFY(child<QLabel>("clusterRunEmptyHint")->isVisible());
        QVERIFY(!runButton()->isEnabled());
        QCOMPARE(runList()->topLevelItemCount(), 0);
    }

    void theDockHasAViewMenuToggleAndIsRestoredWithTheLayout() {
        auto* dock = child<QDockWidget>("clusterRunDock");
        bool inViewMenu = false;
        for (const QMenu* menu : window_->menuBar()->findChildren<QMenu*>())
            inViewMenu |=
                menu->title() == "&View" && menu->actions().contains(dock->toggleViewAction());
        QVERIFY(inViewMenu);
        dock->toggleViewAction()->trigger();
        QVERIFY(dock->isHidden());
        QVERIFY(window_->close());
        QVERIFY(showNewWindow());
        QVERIFY(child<QDockWidget>("clusterRunDock")->isHidden());
        child<QDockWidget>("clusterRunDock")->toggleViewAction()->trigger();
        QVERIFY(child<QDockWidget>("clusterRunDock")->isVisible());
    }
};

int main(int argc, char** argv) {
    return tests::runMainWindowTest<ClusterRunPanelTest>(argc, argv);
}

#include "ClusterRunPanelTest.moc"
