#include "app/DiagramSelectionController.h"

#include "model/SelectionAtFrame.h"

#include <algorithm>

namespace coalesce::app {

using Origin = model::Selection::Origin;
using PickMode = views::EvolutionDiagram::PickMode;

DiagramSelectionController::DiagramSelectionController(model::Workbench& workbench,
                                                       views::DiagramPanel& panel,
                                                       DiagramLayoutController& layout,
                                                       EditHistory& edits, QObject* parent)
    : QObject(parent), workbench_(workbench), panel_(panel), layout_(layout), edits_(edits) {
    connect(&panel_, &views::DiagramPanel::diagramsChanged, this, [this] {
        bind();
        showSelection();
        showHover();
    });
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
    bind();
    showSelection();
}

void DiagramSelectionController::bind() {
    for (const QMetaObject::Connection& connection : bound_)
        disconnect(connection);
    bound_.clear();
    views::DiagramStack& stack = panel_.stack();
    for (std::size_t i = 0; i < stack.size(); ++i) {
        const model::ClusterRunId run = stack.runAt(i);
        views::EvolutionDiagram* diagram = &stack.diagramAt(i);
        bound_.push_back(
            connect(diagram, &views::EvolutionDiagram::tracksPicked, this,
                    [this, run](const std::vector<std::uint32_t>& tracks, PickMode mode) {
                        pick(run, Origin::Track, tracks, mode);
                    }));
        bound_.push_back(connect(diagram, &views::EvolutionDiagram::flowGroupPicked, this,
                                 [this, run](std::uint32_t group, PickMode mode) {
                                     pick(run, Origin::FlowGroup, {group}, mode);
                                 }));
        bound_.push_back(
            connect(diagram, &views::EvolutionDiagram::hovered, this,
                    [this, run](std::optional<std::uint32_t> track,
                                std::optional<std::uint32_t> group) { hover(run, track, group); }));
        bound_.push_back(connect(diagram, &views::EvolutionDiagram::hoverCleared, this,
                                 [this] { workbench_.setHover({}); }));
    }
}

void DiagramSelectionController::pick(model::ClusterRunId run, Origin origin,
                                      const std::vector<std::uint32_t>& items, PickMode mode) {
    const auto data = workbench_.clusterRun(run);
    if (!data)
        return;
    // Shift and Ctrl act on a selection of the same kind in this run; any other is replaced.
    const model::Selection& current = workbench_.selection();
    std::vector<std::uint32_t> kept;
    if (current.origin == origin && current.isOfRun(run)) {
        if (origin == Origin::Track)
            kept = current.tracks;
        else
            kept.assign(current.flowGroups.begin(), current.flowGroups.end());
    }
    const std::vector<std::uint32_t> picked = views::EvolutionDiagram::applyPick(kept, items, mode);
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(run);
    if (picked.empty())
        edits_.setSelection({});
    else if (origin == Origin::Track)
        edits_.setSelection(model::Selection::ofTracks(dataSet, run, *data, picked));
    else
        edits_.setSelection(model::Selection::ofFlowGroups(
            dataSet, run, *data, std::vector<std::size_t>(picked.begin(), picked.end())));
}

void DiagramSelectionController::hover(model::ClusterRunId run, std::optional<std::uint32_t> track,
                                       std::optional<std::uint32_t> group) {
    const auto data = workbench_.clusterRun(run);
    if (!data)
        return;
    const model::DataSetId dataSet = workbench_.dataSetOfClusterRun(run);
    if (track)
        workbench_.setHover(model::Selection::ofTracks(dataSet, run, *data, {*track}));
    else if (group)
        workbench_.setHover(model::Selection::ofFlowGroups(dataSet, run, *data, {*group}));
}

std::vector<std::uint32_t>
DiagramSelectionController::tracksOfClusters(model::ClusterRunId run,
                                             const std::vector<std::uint32_t>& clusters) const {
    const auto data = workbench_.clusterRun(run);
    const std::optional<std::size_t> frame = workbench_.shownFrameOfRun(run);
    std::vector<std::uint32_t> tracks;
    if (!data || !frame)
        return tracks;
    for (const std::uint32_t cluster : clusters)
        if (cluster >= 1 && cluster <= data->tracks().tracksOfFrame(*frame).size())
            tracks.push_back(data->tracks().trackOf(*frame, cluster));
    std::ranges::sort(tracks);
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    return tracks;
}

void DiagramSelectionController::showSelection() {
    const model::Selection& selection = workbench_.selection();
    // A removed run's overlap goes, and with it the run it held.
    std::erase_if(overlaps_, [this](const auto& entry) {
        return workbench_.clusterRun(entry.first) != entry.second.run;
    });
    views::DiagramStack& stack = panel_.stack();
    for (std::size_t i = 0; i < stack.size(); ++i) {
        const model::ClusterRunId run = stack.runAt(i);
        const auto data = workbench_.clusterRun(run);
        std::vector<std::uint32_t> tracks;
        std::vector<std::uint32_t> groups;
        std::vector<float> overlap;
        if (data && !selection.isEmpty() &&
            selection.dataSet == workbench_.dataSetOfClusterRun(run)) {
            if (selection.isOfRun(run) && selection.origin == Origin::Track) {
                tracks = selection.tracks;
            } else if (selection.isOfRun(run) && selection.origin == Origin::FlowGroup) {
                groups.assign(selection.flowGroups.begin(), selection.flowGroups.end());
            } else if (selection.isOfRun(run) && selection.origin == Origin::Cluster &&
                       workbench_.shownFrameOfRun(run) == selection.frame) {
                tracks = tracksOfClusters(run, selection.clusters);
            } else {
                // Particles, or another run's entities: how much of them each line held.
                overlap = overlapWith(run, data);
            }
        }
        if (run != model::kNoClusterRun)
            layout_.setSelectedTracks(run, tracks);
        views::EvolutionDiagram& diagram = stack.diagramAt(i);
        diagram.setSelection(std::move(tracks), std::move(groups));
        diagram.setOverlap(std::move(overlap));
    }
}

const std::vector<float>&
DiagramSelectionController::overlapWith(model::ClusterRunId run,
                                        const std::shared_ptr<const model::ClusterRun>& data) {
    const model::Selection& selection = workbench_.selection();
    CachedOverlap& cached = overlaps_[run];
    if (cached.run != data || cached.particles != selection.particleIds) {
        const std::vector<double> shares = model::trackOverlap(selection, *data);
        cached = {data, selection.particleIds, {shares.begin(), shares.end()}};
    }
    return cached.overlap;
}

void DiagramSelectionController::showHover() {
    const model::Selection& hover = workbench_.hover();
    views::DiagramStack& stack = panel_.stack();
    for (std::size_t i = 0; i < stack.size(); ++i) {
        const model::ClusterRunId run = stack.runAt(i);
        const auto data = workbench_.clusterRun(run);
        std::vector<std::uint32_t> tracks;
        std::vector<std::uint32_t> groups;
        if (data && !hover.isEmpty() && hover.dataSet == workbench_.dataSetOfClusterRun(run)) {
            if (hover.isOfRun(run) && hover.origin == Origin::Track) {
                tracks = hover.tracks;
            } else if (hover.isOfRun(run) && hover.origin == Origin::FlowGroup) {
                groups.assign(hover.flowGroups.begin(), hover.flowGroups.end());
            } else if (const auto frame = workbench_.shownFrameOfRun(run)) {
                const model::SelectionAtFrame at = model::selectionAtFrame(
                    hover, workbench_.clusterRun(hover.run).get(), run, *data, *frame);
                tracks = tracksOfClusters(run, at.clustersHoldingAny());
            }
        }
        stack.diagramAt(i).setBrushed(std::move(tracks), std::move(groups));
    }
}

} // namespace coalesce::app
