#include "app/DiagramSelectionController.h"

#include "model/SelectionAtFrame.h"

#include <algorithm>

namespace coalesce::app {

using Origin = model::Selection::Origin;

DiagramSelectionController::DiagramSelectionController(model::Workbench& workbench,
                                                       views::EvolutionDiagram& diagram,
                                                       DiagramLayoutController& layout,
                                                       EditHistory& edits, QObject* parent)
    : QObject(parent), workbench_(workbench), diagram_(diagram), layout_(layout), edits_(edits) {
    connect(&diagram_, &views::EvolutionDiagram::tracksPicked, this,
            &DiagramSelectionController::selectTracks);
    connect(&diagram_, &views::EvolutionDiagram::flowGroupPicked, this,
            &DiagramSelectionController::selectFlowGroup);
    connect(&diagram_, &views::EvolutionDiagram::hovered, this, &DiagramSelectionController::hover);
    connect(&diagram_, &views::EvolutionDiagram::hoverCleared, this,
            [this] { workbench_.setHover({}); });
    connect(&workbench_, &model::Workbench::selectionChanged, this,
            &DiagramSelectionController::showSelection);
    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &DiagramSelectionController::showSelection);
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this,
            &DiagramSelectionController::showSelection);
    // A Cluster selection's tracks, and the hover's, depend on the frame shown.
    connect(&workbench_, &model::Workbench::shownFrameChanged, this, [this] {
        if (workbench_.selection().origin == Origin::Cluster)
            showSelection();
        showHover();
    });
    connect(&workbench_, &model::Workbench::hoverChanged, this,
            &DiagramSelectionController::showHover);
    showSelection();
}

void DiagramSelectionController::selectTracks(const std::vector<std::uint32_t>& tracks,
                                              views::EvolutionDiagram::PickMode mode) {
    pick(Origin::Track, tracks, mode);
}

void DiagramSelectionController::selectFlowGroup(std::uint32_t group,
                                                 views::EvolutionDiagram::PickMode mode) {
    pick(Origin::FlowGroup, {group}, mode);
}

void DiagramSelectionController::pick(Origin origin, const std::vector<std::uint32_t>& items,
                                      views::EvolutionDiagram::PickMode mode) {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    if (!run)
        return;
    // Shift and Ctrl act on a selection of the same kind in this run; any other is replaced.
    const model::Selection& current = workbench_.selection();
    std::vector<std::uint32_t> kept;
    if (current.origin == origin && current.isOfRun(active)) {
        if (origin == Origin::Track)
            kept = current.tracks;
        else
            kept.assign(current.flowGroups.begin(), current.flowGroups.end());
    }
    const std::vector<std::uint32_t> picked = views::EvolutionDiagram::applyPick(kept, items, mode);
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(active);
    if (picked.empty())
        edits_.setSelection({});
    else if (origin == Origin::Track)
        edits_.setSelection(model::Selection::ofTracks(dataSet, active, *run, picked));
    else
        edits_.setSelection(model::Selection::ofFlowGroups(
            dataSet, active, *run, std::vector<std::size_t>(picked.begin(), picked.end())));
}

void DiagramSelectionController::hover(std::optional<std::uint32_t> track,
                                       std::optional<std::uint32_t> group) {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    if (!run)
        return;
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(active);
    if (track)
        workbench_.setHover(model::Selection::ofTracks(dataSet, active, *run, {*track}));
    else if (group)
        workbench_.setHover(model::Selection::ofFlowGroups(dataSet, active, *run, {*group}));
}

std::vector<std::uint32_t>
DiagramSelectionController::tracksOfClusters(const std::vector<std::uint32_t>& clusters) const {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    const std::optional<std::size_t> frame = workbench_.shownFrameOfRun(active);
    std::vector<std::uint32_t> tracks;
    if (!run || !frame)
        return tracks;
    for (const std::uint32_t cluster : clusters)
        if (cluster >= 1 && cluster <= run->tracks().tracksOfFrame(*frame).size())
            tracks.push_back(run->tracks().trackOf(*frame, cluster));
    std::ranges::sort(tracks);
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    return tracks;
}

void DiagramSelectionController::showSelection() {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    const model::Selection& selection = workbench_.selection();
    std::vector<std::uint32_t> tracks;
    std::vector<std::uint32_t> groups;
    std::vector<float> overlap;
    if (run && !selection.isEmpty() &&
        selection.dataSet == workbench_.dataSetOfClusterRun(active)) {
        if (selection.isOfRun(active) && selection.origin == Origin::Track) {
            tracks = selection.tracks;
        } else if (selection.isOfRun(active) && selection.origin == Origin::FlowGroup) {
            groups.assign(selection.flowGroups.begin(), selection.flowGroups.end());
        } else if (selection.isOfRun(active) && selection.origin == Origin::Cluster &&
                   workbench_.shownFrameOfRun(active) == selection.frame) {
            tracks = tracksOfClusters(selection.clusters);
        } else {
            // Particles, or another run's entities: how much of them each line held.
            const std::vector<double> shares = model::trackOverlap(selection, *run);
            overlap.assign(shares.begin(), shares.end());
        }
    }
    layout_.setSelectedTracks(tracks);
    diagram_.setSelection(std::move(tracks), std::move(groups));
    diagram_.setOverlap(std::move(overlap));
}

void DiagramSelectionController::showHover() {
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    const model::Selection& hover = workbench_.hover();
    std::vector<std::uint32_t> tracks;
    std::vector<std::uint32_t> groups;
    if (run && !hover.isEmpty() && hover.dataSet == workbench_.dataSetOfClusterRun(active)) {
        if (hover.isOfRun(active) && hover.origin == Origin::Track) {
            tracks = hover.tracks;
        } else if (hover.isOfRun(active) && hover.origin == Origin::FlowGroup) {
            groups.assign(hover.flowGroups.begin(), hover.flowGroups.end());
        } else if (const auto frame = workbench_.shownFrameOfRun(active)) {
            const model::SelectionAtFrame at = model::selectionAtFrame(
                hover, workbench_.clusterRun(hover.run).get(), active, *run, *frame);
            tracks = tracksOfClusters(at.clustersHoldingAny());
        }
    }
    diagram_.setBrushed(std::move(tracks), std::move(groups));
}

} // namespace coalesce::app
