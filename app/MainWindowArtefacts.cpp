// MainWindow's "Artefacts" dock (ARCHITECTURE.md §7): the panel, each run's artefacts detected
// as a job when the run arrives, and a click on an artefact as an undoable Track selection at
// the artefact's frame. The rest of the class is in MainWindow.cpp and its siblings.
#include "algorithms/ArtefactDetector.h"
#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "model/data/Error.h"
#include "views/ArtefactsPanel.h"

#include <QDockWidget>

namespace coalesce::app {

void MainWindow::createArtefactsDock() {
    artefactsPanel_ = new views::ArtefactsPanel(workbench_, this);
    artefactsPanel_->setObjectName("artefactsPanel");
    artefactsDock_ = new QDockWidget(tr("Artefacts"), this);
    artefactsDock_->setObjectName("artefactsDock"); // saveState() finds docks by name
    artefactsDock_->setWidget(artefactsPanel_);
    addDockWidget(Qt::BottomDockWidgetArea, artefactsDock_);
    tabifyDockWidget(logDock_, artefactsDock_);
    logDock_->raise();

    // Linear in the run's events, groups and clusters, yet ~10^6 of each for a large run: a
    // job, never on the GUI thread. The panel shows "…" until the result comes.
    connect(&workbench_, &model::Workbench::clusterRunAdded, this,
            [this](model::DataSetId, model::ClusterRunId run) {
                const std::shared_ptr<const model::ClusterRun> data = workbench_.clusterRun(run);
                if (!data)
                    return;
                jobs_->start<std::shared_ptr<const model::Artefacts>>(
                    tr("Detecting artefacts of %1").arg(QString::fromStdString(data->info().name)),
                    artefactsPanel_,
                    [data](model::ProgressToken& progress) {
                        return std::make_shared<const model::Artefacts>(
                            algorithms::ArtefactDetector().detect(*data, progress));
                    },
                    [this, run, data](std::shared_ptr<const model::Artefacts> artefacts) {
                        if (workbench_.clusterRun(run) == data) // not replaced meanwhile
                            artefactsPanel_->setArtefacts(run, std::move(artefacts));
                    },
                    [this](const QString& message) {
                        report(views::LogPanel::Severity::Error, message);
                    });
            });
    connect(artefactsPanel_, &views::ArtefactsPanel::artefactChosen, this,
            [this](model::ClusterRunId run, const model::Artefact& artefact) {
                const std::shared_ptr<const model::ClusterRun> data = workbench_.clusterRun(run);
                if (!data)
                    return;
                try {
                    edits_->setSelection(model::Selection::ofTracks(
                        workbench_.dataSetOfClusterRun(run), run, *data, artefact.tracks));
                } catch (const model::Error& error) {
                    report(views::LogPanel::Severity::Error, QString::fromUtf8(error.what()));
                    return;
                }
                workbench_.setCurrentFrameIndex(artefact.frame);
            });
}

} // namespace coalesce::app
