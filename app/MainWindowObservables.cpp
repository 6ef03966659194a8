// MainWindow's "Observables" dock (ARCHITECTURE.md §7): the observables plots of the compared or
// active runs, their toggles as undo steps on the comparison set-up, a click on a time plot as the
// current frame. The rest of the class is in MainWindow.cpp and its other MainWindow*.cpp files.
#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "views/ObservablesPanel.h"

#include <QDockWidget>

namespace coalesce::app {

void MainWindow::createObservablesDock() {
    auto* panel = new views::ObservablesPanel(workbench_, this);
    panel->setObjectName("observablesPanel");
    observablesDock_ = new QDockWidget(tr("Observables"), this);
    observablesDock_->setObjectName("observablesDock"); // saveState() finds docks by name
    observablesDock_->setWidget(panel);
    // Time runs across, as in the diagram: a wide tab under the view, beside it.
    addDockWidget(Qt::BottomDockWidgetArea, observablesDock_);
    tabifyDockWidget(logDock_, observablesDock_);
    logDock_->raise();

    // Which plots are shown is part of the data set's comparison set-up; undo puts back that
    // field alone.
    connect(panel, &views::ObservablesPanel::plotsRequested, this,
            [this](model::DataSetId dataSet, const std::vector<std::string>& plots) {
                edits_->change(tr("Show Plots"), {}, workbench_.comparison(dataSet).plots, plots,
                               [this, dataSet](const std::vector<std::string>& shown) {
                                   model::ComparisonSetup setup = workbench_.comparison(dataSet);
                                   setup.plots = shown;
                                   workbench_.setComparison(dataSet, std::move(setup));
                               });
            });
    connect(panel, &views::ObservablesPanel::frameRequested, &workbench_,
            &model::Workbench::setCurrentFrameIndex);
    connect(panel, &views::ObservablesPanel::exported, this, &MainWindow::announce);
    connect(panel, &views::ObservablesPanel::exportFailed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });
}

} // namespace coalesce::app
