#include "app/DiagramLayoutController.h"

#include "model/DiagramFilter.h"

#include <algorithm>

namespace coalesce::app {
namespace {

// "Selected and connected only": the selected tracks and those a shown group joins to one.
std::vector<bool> connectedTo(const std::vector<std::uint32_t>& selected,
                              const std::vector<bool>& shown, const model::FlowGroups& groups,
                              const std::vector<std::uint32_t>& shownGroups) {
    std::vector<bool> keep(shown.size(), false);
    const auto isSelected = [&](std::uint32_t track) {
        return std::ranges::binary_search(selected, track);
    };
    for (const std::uint32_t track : selected)
        if (track < keep.size())
            keep[track] = true;
    for (const std::uint32_t index : shownGroups) {
        const model::FlowGroup group = groups.group(index);
        if (isSelected(group.fromTrack))
            keep[group.toTrack] = true;
        if (isSelected(group.toTrack))
            keep[group.fromTrack] = true;
    }
    return keep;
}

} // namespace

DiagramLayoutController::Result DiagramLayoutController::compute(const Request& request,
                                                                 model::ProgressToken& progress) {
    const model::ClusterRun& run = *request.run;
    // Aliasing pointers: the scene keeps the run alive, not copies of its tracks.
    const std::shared_ptr<const model::ClusterTracks> tracks(request.run, &run.tracks());
    const std::shared_ptr<const model::FlowGroups> groups(request.run, &run.flowGroups());
    const model::DiagramState& state = request.state;
    progress.setTotal(4);
    Result result;
    if (request.layout) {
        result.layout = *request.layout;
        result.shownGroups = request.shownGroups;
    } else {
        const model::DiagramFilter filter(model::parseParameters(model::DiagramFilter::parameters(),
                                                                 state.filter, "diagram filter"));
        std::vector<bool> shown = filter.shownTracks(*tracks);
        result.shownGroups = filter.shownGroups(*groups, shown);
        progress.setDone(1);
        progress.throwIfCancelled();
        if (state.selectedAndConnectedOnly && !request.selectedTracks.empty()) {
            shown = connectedTo(request.selectedTracks, shown, *groups, result.shownGroups);
            result.shownGroups = filter.shownGroups(*groups, shown);
        }
        progress.setDone(2);
        progress.throwIfCancelled();
        result.layout =
            state.order == model::DiagramState::Order::Layout && request.layoutFunction
                ? request.layoutFunction(*tracks, *groups, result.shownGroups, shown, progress)
                : model::idOrderLayout(*tracks, shown);
    }
    progress.setDone(3);
    progress.throwIfCancelled();
    result.scene =
        std::make_shared<const views::EvolutionDiagramScene>(views::EvolutionDiagramScene::Input{
            tracks, groups, result.shownGroups,
            model::withMovedTracks(result.layout, state.movedTracks), run.timesteps()});
    progress.setDone(4);
    return result;
}

DiagramLayoutController::DiagramLayoutController(model::Workbench& workbench, JobRunner& jobs,
                                                 QObject* parent)
    : QObject(parent), workbench_(workbench), jobs_(jobs) {
    connect(&workbench_, &model::Workbench::activeClusterRunChanged, this,
            &DiagramLayoutController::refresh);
    connect(&workbench_, &model::Workbench::diagramStateChanged, this,
            [this](model::ClusterRunId run) {
                if (run == workbench_.activeClusterRun())
                    refresh();
            });
    refresh();
}

void DiagramLayoutController::setLayoutFunction(LayoutFunction layout) {
    layoutFunction_ = std::move(layout);
    refresh();
}

void DiagramLayoutController::setSelectedTracks(std::vector<std::uint32_t> tracks) {
    std::ranges::sort(tracks);
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    selectedTracks_ = std::move(tracks);
    refresh();
}

void DiagramLayoutController::setShown(bool shown) {
    shown_ = shown;
    refresh();
}

DiagramLayoutController::LayoutKey
DiagramLayoutController::keyOf(const model::DiagramState& state) const {
    LayoutKey key;
    key.run = workbench_.clusterRun(workbench_.activeClusterRun()).get();
    key.filter = state.filter;
    key.order = state.order;
    key.connectedOnly = state.selectedAndConnectedOnly;
    if (key.connectedOnly)
        key.selectedTracks = selectedTracks_;
    key.hasLayoutFunction = bool(layoutFunction_);
    return key;
}

void DiagramLayoutController::refresh() {
    if (!shown_)
        return;
    const model::ClusterRunId active = workbench_.activeClusterRun();
    const auto run = workbench_.clusterRun(active);
    if (!run) {
        jobs_.cancel(job_);
        const bool hadOne = requestedRun_ != model::kNoClusterRun;
        requestedRun_ = model::kNoClusterRun;
        requestedKey_.reset();
        if (hadOne)
            Q_EMIT sceneReady(model::kNoClusterRun, nullptr);
        return;
    }
    const model::DiagramState state = workbench_.diagramState(active);
    const LayoutKey key = keyOf(state);
    // The viewport, or a state set to what it was, changes nothing drawn.
    if (active == requestedRun_ && requestedKey_ == key && requestedMoves_ == state.movedTracks)
        return;
    Request request{run, state, selectedTracks_, std::nullopt, {}, layoutFunction_};
    if (layoutKey_ == key) {
        request.layout = last_.layout;
        request.shownGroups = last_.shownGroups;
    }
    jobs_.cancel(job_);
    requestedRun_ = active;
    requestedKey_ = key;
    requestedMoves_ = state.movedTracks;
    job_ = jobs_.start<Result>(
        tr("Diagram of %1").arg(QString::fromStdString(run->info().name)), this,
        [request = std::move(request)](model::ProgressToken& progress) {
            return compute(request, progress);
        },
        [this, active, key](Result result) {
            job_ = 0;
            if (active != workbench_.activeClusterRun())
                return;
            layoutKey_ = key;
            last_ = std::move(result);
            Q_EMIT sceneReady(active, last_.scene);
        },
        [this](const QString& message) {
            job_ = 0;
            requestedKey_.reset(); // the same request again should try again
            Q_EMIT failed(message);
        });
}

} // namespace coalesce::app
