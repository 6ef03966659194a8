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
        const bool laidOut = state.order == model::DiagramState::Order::Layout;
        if (laidOut && request.reference && request.alignedLayoutFunction)
            result.layout =
                request.alignedLayoutFunction(run, result.shownGroups, shown, *request.reference,
                                              request.referenceLayout, progress);
        else if (laidOut && request.layoutFunction)
            result.layout =
                request.layoutFunction(*tracks, *groups, result.shownGroups, shown, progress);
        else
            result.layout = model::idOrderLayout(*tracks, shown);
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
    connect(&workbench_, &model::Workbench::clusterRunRemoved, this,
            &DiagramLayoutController::refresh);
    connect(&workbench_, &model::Workbench::currentDataSetChanged, this,
            &DiagramLayoutController::refresh);
    connect(&workbench_, &model::Workbench::comparisonChanged, this,
            &DiagramLayoutController::refresh);
    connect(&workbench_, &model::Workbench::diagramStateChanged, this,
            [this](model::ClusterRunId run) {
                if (std::ranges::find(stack_.runs, run) != stack_.runs.end())
                    refresh();
            });
    refresh();
}

void DiagramLayoutController::setLayoutFunction(LayoutFunction layout) {
    layoutFunction_ = std::move(layout);
    refresh();
}

void DiagramLayoutController::setAlignedLayoutFunction(AlignedLayoutFunction layout) {
    alignedLayoutFunction_ = std::move(layout);
    refresh();
}

void DiagramLayoutController::setSelectedTracks(model::ClusterRunId run,
                                                std::vector<std::uint32_t> tracks) {
    std::ranges::sort(tracks);
    tracks.erase(std::unique(tracks.begin(), tracks.end()), tracks.end());
    if (tracks.empty())
        selectedTracks_.erase(run);
    else
        selectedTracks_[run] = std::move(tracks);
    refresh();
}

void DiagramLayoutController::setShown(bool shown) {
    shown_ = shown;
    refresh();
}

std::optional<model::DiagramLayout>
DiagramLayoutController::layoutOf(model::ClusterRunId run) const {
    const auto slot = slots_.find(run);
    if (slot == slots_.end() || !slot->second.last.scene)
        return std::nullopt;
    return slot->second.last.layout;
}

DiagramLayoutController::LayoutKey
DiagramLayoutController::keyOf(model::ClusterRunId run, const model::DiagramState& state) const {
    LayoutKey key;
    key.run = workbench_.clusterRun(run).get();
    key.filter = state.filter;
    key.order = state.order;
    key.connectedOnly = state.selectedAndConnectedOnly;
    if (const auto selected = selectedTracks_.find(run);
        key.connectedOnly && selected != selectedTracks_.end())
        key.selectedTracks = selected->second;
    key.hasLayoutFunction = bool(layoutFunction_);
    return key;
}

void DiagramLayoutController::refresh() {
    if (!shown_)
        return;
    const model::DiagramStackRuns stack = model::diagramStackRuns(workbench_);
    const bool hadRuns = !stack_.runs.empty();
    const bool restacked = stack.runs != stack_.runs;
    stack_ = stack;
    // Runs no longer shown: their jobs stop, their results go.
    for (auto slot = slots_.begin(); slot != slots_.end();) {
        if (std::ranges::find(stack_.runs, slot->first) == stack_.runs.end()) {
            jobs_.cancel(slot->second.job);
            slot = slots_.erase(slot);
        } else {
            ++slot;
        }
    }
    if (stack_.runs.empty()) {
        if (hadRuns)
            Q_EMIT sceneReady(model::kNoClusterRun, nullptr);
        return;
    }
    // A run that moved to another diagram of the dock needs its scene there again.
    if (restacked)
        for (const model::ClusterRunId run : stack_.runs)
            if (const auto slot = slots_.find(run); slot != slots_.end() && isReady(slot->second))
                Q_EMIT sceneReady(run, slot->second.last.scene);
    const bool aligned = stack_.alignedToFirst && stack_.stacked() && alignedLayoutFunction_;
    for (std::size_t i = 0; i < stack_.runs.size(); ++i)
        refreshRun(stack_.runs[i],
                   aligned && i > 0 ? std::optional(stack_.runs.front()) : std::nullopt);
}

void DiagramLayoutController::refreshRun(model::ClusterRunId id,
                                         std::optional<model::ClusterRunId> alignTo) {
    const auto run = workbench_.clusterRun(id);
    if (!run)
        return;
    const model::DiagramState state = workbench_.diagramState(id);
    LayoutKey key = keyOf(id, state);
    Slot& slot = slots_[id];
    Request request;
    request.run = run;
    request.state = state;
    request.selectedTracks = key.selectedTracks;
    request.layoutFunction = layoutFunction_;
    if (alignTo && state.order == model::DiagramState::Order::Layout) {
        // Aligned to the reference's lines as they are placed: once they are.
        const auto reference = slots_.find(*alignTo);
        if (reference == slots_.end() || !isReady(reference->second))
            return;
        key.reference = *alignTo;
        key.referenceSerial = reference->second.serial;
        request.reference = workbench_.clusterRun(*alignTo);
        request.referenceLayout = model::withMovedTracks(
            reference->second.last.layout, workbench_.diagramState(*alignTo).movedTracks);
        request.alignedLayoutFunction = alignedLayoutFunction_;
    }
    // The viewport, or a state set to what it was, changes nothing drawn.
    if (slot.requestedKey == key && slot.requestedMoves == state.movedTracks)
        return;
    if (slot.layoutKey == key) {
        request.layout = slot.last.layout;
        request.shownGroups = slot.last.shownGroups;
    }
    jobs_.cancel(slot.job);
    slot.requestedKey = key;
    slot.requestedMoves = state.movedTracks;
    slot.job = jobs_.start<Result>(
        tr("Diagram of %1").arg(QString::fromStdString(run->info().name)), this,
        [request = std::move(request)](model::ProgressToken& progress) {
            return compute(request, progress);
        },
        [this, id, key](Result result) {
            const auto slot = slots_.find(id);
            if (slot == slots_.end())
                return;
            slot->second.job = 0;
            slot->second.layoutKey = key;
            slot->second.last = std::move(result);
            slot->second.serial = ++serials_;
            Q_EMIT sceneReady(id, slot->second.last.scene);
            // The runs aligned to this one can start now.
            if (stack_.stacked() && stack_.runs.front() == id)
                refresh();
        },
        [this, id](const QString& message) {
            if (const auto slot = slots_.find(id); slot != slots_.end()) {
                slot->second.job = 0;
                slot->second.requestedKey.reset(); // the same request again should try again
            }
            Q_EMIT failed(message);
        });
}

} // namespace coalesce::app
