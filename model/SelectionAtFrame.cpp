#include "model/SelectionAtFrame.h"

#include "model/data/Slices.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace coalesce::model {
namespace {

// The clusters (ascending) holding more than half of one of `groups`' members; `ids` and
// `labels` are the frame's clustered particles, IDs ascending.
std::vector<std::uint32_t> clustersHoldingMostOf(const FlowGroups& flowGroups,
                                                 const std::vector<std::size_t>& groups,
                                                 const std::vector<std::int64_t>& ids,
                                                 const std::vector<std::uint32_t>& labels) {
    std::vector<std::uint32_t> selected, labelsOfGroup;
    for (const std::size_t g : groups) {
        if (g >= flowGroups.groupCount())
            continue;
        const FlowGroup group = flowGroups.group(g);
        labelsOfGroup.clear();
        for (const std::int64_t id : group.members) {
            const auto at = std::lower_bound(ids.begin(), ids.end(), id);
            if (at != ids.end() && *at == id)
                labelsOfGroup.push_back(labels[std::size_t(at - ids.begin())]);
        }
        std::sort(labelsOfGroup.begin(), labelsOfGroup.end());
        for (auto run = labelsOfGroup.begin(); run != labelsOfGroup.end();) {
            const auto next = std::upper_bound(run, labelsOfGroup.end(), *run);
            if (2 * std::size_t(next - run) > group.count())
                selected.push_back(*run);
            run = next;
        }
    }
    std::sort(selected.begin(), selected.end());
    selected.erase(std::unique(selected.begin(), selected.end()), selected.end());
    return selected;
}

} // namespace

std::vector<std::uint32_t> SelectionAtFrame::clustersHoldingAny() const {
    std::vector<std::uint32_t> clusters;
    for (std::size_t k = 0; k < clusterOverlap.size(); ++k)
        if (clusterOverlap[k] > 0.0)
            clusters.push_back(static_cast<std::uint32_t>(k + 1));
    return clusters;
}

std::vector<std::int64_t> selectedMoleculesAt(const Selection& selection,
                                              const ClusterRun* selectionRun,
                                              std::int64_t timestep) {
    if (selection.origin != Selection::Origin::Track || selectionRun == nullptr)
        return selection.particleIds;
    const std::optional<std::size_t> frame = selectionRun->frameOfTimestep(timestep);
    if (!frame)
        return {};
    return selectionRun->clusterMembers(*frame,
                                        selectionRun->clustersOfTracks(*frame, selection.tracks));
}

SelectionAtFrame selectionAtFrame(const Selection& selection, const ClusterRun* selectionRun,
                                  ClusterRunId runId, const ClusterRun& run, std::size_t frame) {
    SelectionAtFrame at;
    if (frame >= run.frameCount())
        return at;
    const std::size_t clusterCount = run.labels().clusterCount(frame);
    at.clusterOverlap.assign(clusterCount, 0.0);
    if (selection.isEmpty())
        return at;
    at.molecules = selectedMoleculesAt(selection, selectionRun, run.timesteps()[frame]);

    const bool ownRun = selection.isOfRun(runId);
    const bool ownFlowGroups = ownRun && selection.origin == Selection::Origin::FlowGroup;
    // Per cluster number: its size and how many of M it holds.
    std::vector<std::uint32_t> sizes(clusterCount + 1, 0), held(clusterCount + 1, 0);
    std::vector<std::int64_t> clusteredIds;
    std::vector<std::uint32_t> clusteredLabels;
    auto molecule = at.molecules.cbegin();
    const auto end = at.molecules.cend();
    // Both ascending by ID: one merge.
    run.labels().forEachClustered(frame, [&](std::int64_t id, std::uint32_t label) {
        ++sizes[label];
        while (molecule != end && *molecule < id)
            ++molecule;
        if (molecule != end && *molecule == id)
            ++held[label];
        if (ownFlowGroups) {
            clusteredIds.push_back(id);
            clusteredLabels.push_back(label);
        }
    });
    if (!at.molecules.empty())
        for (std::size_t k = 1; k <= clusterCount; ++k)
            at.clusterOverlap[k - 1] = double(held[k]) / double(at.molecules.size());

    if (ownRun && selection.origin == Selection::Origin::Track) {
        at.selectedClusters = run.clustersOfTracks(frame, selection.tracks);
    } else if (ownFlowGroups) {
        at.selectedClusters = clustersHoldingMostOf(run.flowGroups(), selection.flowGroups,
                                                    clusteredIds, clusteredLabels);
    } else {
        for (std::size_t k = 1; k <= clusterCount; ++k)
            if (2 * held[k] > sizes[k])
                at.selectedClusters.push_back(static_cast<std::uint32_t>(k));
    }
    return at;
}

std::vector<double> trackOverlap(const Selection& selection, const ClusterRun& run) {
    std::vector<double> overlap(run.tracks().trackCount(), 0.0);
    const std::vector<std::int64_t>& ids = selection.particleIds;
    if (ids.empty())
        return overlap;
    constexpr std::uint32_t kNoTrack = std::numeric_limits<std::uint32_t>::max();
    // A molecule usually stays in one track for many frames: only its changes of track are
    // kept, as (track, molecule index) pairs, and counted once each at the end. Slices of the
    // frames are read on several cores.
    using Visits = std::vector<std::pair<std::uint32_t, std::uint32_t>>;
    const auto visitsOver = [&](std::size_t begin, std::size_t end) {
        Visits visits;
        std::vector<std::uint32_t> lastTrack(ids.size(), kNoTrack);
        for (std::size_t frame = begin; frame < end; ++frame) {
            const std::span<const std::uint32_t> tracks = run.tracks().tracksOfFrame(frame);
            std::size_t m = 0;
            run.labels().forEachClustered(frame, [&](std::int64_t id, std::uint32_t label) {
                while (m < ids.size() && ids[m] < id)
                    ++m;
                if (m == ids.size() || ids[m] != id)
                    return;
                const std::uint32_t track = tracks[label - 1];
                if (lastTrack[m] != track) {
                    lastTrack[m] = track;
                    visits.emplace_back(track, static_cast<std::uint32_t>(m));
                }
            });
        }
        return visits;
    };
    constexpr std::size_t kFramesPerSlice = 32;
    const unsigned slices = static_cast<unsigned>(std::min<std::size_t>(
        usableCores(), (run.frameCount() + kFramesPerSlice - 1) / kFramesPerSlice));
    std::vector<Visits> sliced(std::max(slices, 1u));
    inSlices(run.frameCount(), slices, [&](std::size_t begin, std::size_t end, unsigned slice) {
        sliced[slice] = visitsOver(begin, end);
    });
    Visits visits;
    for (const Visits& slice : sliced)
        visits.insert(visits.end(), slice.begin(), slice.end());
    std::sort(visits.begin(), visits.end());
    visits.erase(std::unique(visits.begin(), visits.end()), visits.end());
    for (const auto& [track, molecule] : visits)
        overlap[track] += 1.0;
    for (double& value : overlap)
        value /= double(ids.size());
    return overlap;
}

} // namespace coalesce::model
