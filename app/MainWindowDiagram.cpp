// MainWindow's "Evolution" dock (ARCHITECTURE.md §7): the diagram panel, the controller that
// lays out the diagrams shown (the active run's, or the compared runs' stacked) in the
// background, and the panel's edits as undo steps.
// The rest of the class is in MainWindow.cpp, MainWindowActions.cpp and MainWindowSession.cpp.
#include "algorithms/EvolutionLayout.h"
#include "app/DiagramLayoutController.h"
#include "app/DiagramSelectionController.h"
#include "app/DockExposure.h"
#include "app/EditHistory.h"
#include "app/MainWindow.h"
#include "model/DiagramFilter.h"
#include "model/data/Error.h"
#include "views/DiagramPanel.h"

#include <QDockWidget>

namespace coalesce::app {
namespace {

// The one filter parameter an edit changed, so that a spin box's steps on it merge into one
// undo step; empty when none or several did.
QString changedFilterKey(const std::string& before, const std::string& after) {
    const auto& declarations = model::DiagramFilter::parameters();
    try {
        const model::ParameterValues a = model::parseParameters(declarations, before, "diagram");
        const model::ParameterValues b = model::parseParameters(declarations, after, "diagram");
        QString changed;
        for (const model::ParameterDescriptor& d : declarations)
            if (model::formatParameterValue(d, a) != model::formatParameterValue(d, b)) {
                if (!changed.isEmpty())
                    return {};
                changed = QString::fromStdString(d.key);
            }
        return changed;
    } catch (const model::Error&) {
        return {};
    }
}

} // namespace

void MainWindow::createDiagramDock() {
    using State = model::DiagramState;
    diagramPanel_ = new views::DiagramPanel(workbench_, this);
    diagramPanel_->setObjectName("diagramPanel");
    diagramLayout_ = new DiagramLayoutController(workbench_, *jobs_, this);
    diagramDock_ = new QDockWidget(tr("Evolution"), this);
    diagramDock_->setObjectName("diagramDock"); // saveState() finds docks by name
    diagramDock_->setWidget(diagramPanel_);
    // Time runs across: a wide tab under the view, with the log. A row of its own would make
    // the window taller than a laptop's screen beside the criteria panel; floated, the dock is
    // as large as the user wants.
    addDockWidget(Qt::BottomDockWidgetArea, diagramDock_);
    tabifyDockWidget(logDock_, diagramDock_);
    logDock_->raise();

    connect(diagramLayout_, &DiagramLayoutController::sceneReady, diagramPanel_,
            &views::DiagramPanel::setScene);
    // A diagram behind another tab costs nothing until it comes forward.
    diagramLayout_->setShown(false);
    connect(new DockExposure(*diagramDock_), &DockExposure::exposedChanged, diagramLayout_,
            &DiagramLayoutController::setShown);
    connect(diagramLayout_, &DiagramLayoutController::failed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });

    views::DiagramPanel& panel = *diagramPanel_;
    connect(&panel, &views::DiagramPanel::filterEdited, this,
            [this](model::ClusterRunId run, const QString& text) {
                const std::string after = text.toStdString();
                const QString key = changedFilterKey(workbench_.diagramState(run).filter, after);
                edits_->setDiagramField(
                    run, tr("Diagram Filter"),
                    key.isEmpty() ? QString()
                                  : QStringLiteral("diagramFilter/%1/%2").arg(run).arg(key),
                    &State::filter, after);
            });
    connect(&panel, &views::DiagramPanel::orderRequested, this,
            [this](model::ClusterRunId run, State::Order order) {
                edits_->setDiagramField(run, tr("Diagram Order"), {}, &State::order, order);
            });
    connect(&panel, &views::DiagramPanel::connectedOnlyRequested, this,
            [this](model::ClusterRunId run, bool on) {
                edits_->setDiagramField(run, tr("Selected and Connected Only"), {},
                                        &State::selectedAndConnectedOnly, on);
            });
    connect(&panel, &views::DiagramPanel::resetMovesRequested, this,
            [this](model::ClusterRunId run) {
                edits_->setDiagramField(run, tr("Reset Moved Lines"), {}, &State::movedTracks, {});
            });
    connect(&panel, &views::DiagramPanel::trackMoveRequested, this,
            [this](model::ClusterRunId run, std::uint32_t track, double centre) {
                std::map<std::uint32_t, double> moved = workbench_.diagramState(run).movedTracks;
                moved[track] = centre;
                edits_->setDiagramField(run, tr("Move Line #%1").arg(track), {},
                                        &State::movedTracks, std::move(moved));
            });
    // Where the diagram looks is no edit, as camera moves are none.
    connect(&panel, &views::DiagramPanel::viewportChanged, this,
            [this](model::ClusterRunId run, const std::optional<model::DiagramViewport>& viewport) {
                State state = workbench_.diagramState(run);
                state.viewport = viewport;
                workbench_.setDiagramState(run, std::move(state));
            });
    connect(&panel, &views::DiagramPanel::frameRequested, &workbench_,
            &model::Workbench::setCurrentFrameIndex);
    connect(&panel, &views::DiagramPanel::alignToFirstRequested, this, [this](bool on) {
        const model::DataSetId dataSet = workbench_.currentDataSetId();
        model::ComparisonSetup setup = workbench_.comparison(dataSet);
        setup.alignToFirst = on;
        edits_->setComparison(dataSet, on ? tr("Align to First Run") : tr("Lay Out Runs Apart"),
                              std::move(setup));
    });
    // A press on a stacked diagram makes its run the one the toolbar and the views act on.
    connect(&panel, &views::DiagramPanel::runActivationRequested, edits_,
            &EditHistory::setActiveClusterRun);
    connect(&panel, &views::DiagramPanel::exported, this, &MainWindow::announce);
    connect(&panel, &views::DiagramPanel::exportFailed, this,
            [this](const QString& message) { report(views::LogPanel::Severity::Error, message); });

    new DiagramSelectionController(workbench_, panel, *diagramLayout_, *edits_, this);
    // The crossing-minimising order for Order::Layout (ID order is the controller's own).
    diagramLayout_->setLayoutFunction(
        [](const model::ClusterTracks& tracks, const model::FlowGroups& groups,
           const std::vector<std::uint32_t>& shownGroups, const std::vector<bool>& shownTracks,
           model::ProgressToken& progress) {
            return algorithms::computeEvolutionLayout(tracks, groups, shownGroups, shownTracks,
                                                      progress);
        });
    // Stacked runs after the first, aligned to it: anchored where their molecules are in it.
    diagramLayout_->setAlignedLayoutFunction(
        [](const model::ClusterRun& run, const std::vector<std::uint32_t>& shownGroups,
           const std::vector<bool>& shownTracks, const model::ClusterRun& reference,
           const model::DiagramLayout& referenceLayout, model::ProgressToken& progress) {
            const std::vector<algorithms::TrackAnchor> anchors =
                algorithms::trackAnchors(algorithms::LabelledTracks::of(reference), referenceLayout,
                                         algorithms::LabelledTracks::of(run), progress);
            return algorithms::computeAlignedEvolutionLayout(
                run.tracks(), run.flowGroups(), shownGroups, shownTracks, anchors, {}, progress);
        });
}

} // namespace coalesce::app
