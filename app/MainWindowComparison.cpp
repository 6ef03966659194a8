// MainWindow's "Comparison" dock (ARCHITECTURE.md §7): the comparison panel, the controller that
// compares the current data set's compared runs in the background, and the panel's edits as undo
// steps. The rest of the class is in MainWindow.cpp, MainWindowActions.cpp, MainWindowDiagram.cpp
// and MainWindowSession.cpp.
#include "app/ComparisonController.h"
#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "views/ClusterRunPanel.h"
#include "views/ComparisonPanel.h"

#include <QDockWidget>
#include <algorithm>

namespace coalesce::app {

void MainWindow::createComparisonDock() {
    comparisonPanel_ = new views::ComparisonPanel(workbench_, this);
    comparisonPanel_->setObjectName("comparisonPanel");
    auto* controller = new ComparisonController(workbench_, *jobs_, this);
    comparisonDock_ = new QDockWidget(tr("Comparison"), this);
    comparisonDock_->setObjectName("comparisonDock"); // saveState() finds docks by name
    comparisonDock_->setWidget(comparisonPanel_);
    // Frames run down the table, runs across: a wide tab under the view, as the diagram.
    addDockWidget(Qt::BottomDockWidgetArea, comparisonDock_);
    tabifyDockWidget(logDock_, comparisonDock_);
    logDock_->raise();

    views::ComparisonPanel& panel = *comparisonPanel_;
    connect(controller, &ComparisonController::comparisonReady, &panel,
            &views::ComparisonPanel::setComparison);
    connect(controller, &ComparisonController::computingChanged, &panel,
            &views::ComparisonPanel::setComputing);
    connect(controller, &ComparisonController::failed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });
    connect(&panel, &views::ComparisonPanel::setupEdited, this,
            [this](model::DataSetId dataSet, const model::ComparisonSetup& setup,
                   const QString& text) { edits_->setComparison(dataSet, text, setup); });
    connect(&panel, &views::ComparisonPanel::selectionRequested, edits_,
            &EditHistory::setSelection);
    connect(&panel, &views::ComparisonPanel::frameRequested, &workbench_,
            &model::Workbench::setCurrentFrameIndex);
    connect(&panel, &views::ComparisonPanel::exported, this, &MainWindow::announce);
    // "Add to Comparison" in the criteria panel's run list: the run joins at the bottom.
    connect(clusterRunPanel_, &views::ClusterRunPanel::comparisonRequested, this,
            [this](model::ClusterRunId run) {
                const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(run);
                model::ComparisonSetup setup = workbench_.comparison(dataSet);
                if (std::ranges::find(setup.runs, run) == setup.runs.end())
                    setup.runs.push_back(run);
                edits_->setComparison(
                    dataSet,
                    tr("Compare Run %1")
                        .arg(QString::fromStdString(workbench_.clusterRun(run)->info().name)),
                    std::move(setup));
                comparisonDock_->show();
                comparisonDock_->raise();
            });
    connect(&panel, &views::ComparisonPanel::failed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });
}

} // namespace coalesce::app
