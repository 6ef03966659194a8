#include "model/data/ClusterRun.h"

#include "model/RunSpec.h"
#include "model/data/Error.h"
#include "model/data/Slices.h"

#include <algorithm>
#include <iterator>

namespace coalesce::model {

std::string ClusterRunInfo::spec() const {
    RunSpec spec(kind, parameters);
    if (molecules)
        spec.set("molecules", "true");
    spec.set("name", name);
    return spec.text();
}

ClusterRun::ClusterRun(ClusterRunInfo info, std::vector<std::int64_t> timesteps,
                       ClusterLabelSeries labels, std::vector<ClusterProperties> properties,
                       ClusterTracks tracks, FlowGroups flowGroups,
                       FlowGroupPositions flowGroupPositions, Observables observables)
    : info_(std::move(info)), timesteps_(std::move(timesteps)), labels_(std::move(labels)),
      properties_(std::move(properties)), tracks_(std::move(tracks)),
      flowGroups_(std::move(flowGroups)), flowGroupPositions_(std::move(flowGroupPositions)),
      observables_(std::move(observables)) {
    const std::size_t n = timesteps_.size();
    const auto mismatch = [&](const std::string& part, std::size_t count) {
        throw Error("run '" + info_.name + "' has " + std::to_string(n) + " frames but " +
                        std::to_string(count) + " frames of " + part,
                    ErrorContext::inFile(info_.trajectoryPath, part));
    };
    if (labels_.frameCount() != n)
        mismatch("labels", labels_.frameCount());
    if (properties_.size() != n)
        mismatch("cluster properties", properties_.size());
    if (tracks_.frameCount() != n)
        mismatch("tracks", tracks_.frameCount());
    if (observables_.frames().size() != n)
        mismatch("observables", observables_.frames().size());
    if (flowGroups_.trackCount() != tracks_.trackCount())
        mismatch("flow groups per track", flowGroups_.trackCount());
    if (flowGroupPositions_.size() != flowGroups_.groupCount())
        throw Error("run '" + info_.name + "' has " + std::to_string(flowGroups_.groupCount()) +
                        " flow groups but positions of " +
                        std::to_string(flowGroupPositions_.size()),
                    ErrorContext::inFile(info_.trajectoryPath, "flow group positions"));
    for (std::size_t f = 0; f < n; ++f)
        if (properties_[f].clusterCount() != labels_.clusterCount(f) ||
            tracks_.tracksOfFrame(f).size() != labels_.clusterCount(f))
            throw Error("run '" + info_.name + "' frame " + std::to_string(f) + " has " +
                            std::to_string(labels_.clusterCount(f)) +
                            " clusters but properties or tracks for another number",
                        ErrorContext::inFile(info_.trajectoryPath, "clusters"));
}

std::optional<std::size_t> ClusterRun::frameOfTimestep(std::int64_t timestep) const {
    // Timesteps increase through a trajectory (the observables require it).
    const auto it = std::lower_bound(timesteps_.begin(), timesteps_.end(), timestep);
    if (it == timesteps_.end() || *it != timestep)
        return std::nullopt;
    return std::size_t(it - timesteps_.begin());
}

std::optional<std::int64_t> ClusterRun::growth(std::size_t frame, std::uint32_t cluster) const {
    const ClusterTrack track = tracks_.track(tracks_.trackOf(frame, cluster));
    if (frame == track.firstFrame)
        return std::nullopt;
    return std::int64_t(track.sizeAt(frame)) - std::int64_t(track.sizeAt(frame - 1));
}

void ClusterRun::throwNoSuch(const char* kind, const std::string& entity) const {
    throw Error("run '" + info_.name + "' has no " + entity,
                ErrorContext::inFile(info_.trajectoryPath, kind, entity), ErrorKind::OutOfRange);
}

std::vector<std::int64_t>
ClusterRun::clusterMembers(std::size_t frame, std::span<const std::uint32_t> clusters) const {
    if (frame >= frameCount())
        throwNoSuch("frame", "frame " + std::to_string(frame));
    for (const std::uint32_t cluster : clusters)
        if (cluster == 0 || cluster > labels_.clusterCount(frame))
            throwNoSuch("cluster", "cluster " + std::to_string(cluster) + " at frame " +
                                       std::to_string(frame));
    return labels_.membersOf(frame, clusters);
}

std::vector<std::uint32_t>
ClusterRun::clustersOfTracks(std::size_t frame,
                             std::span<const std::uint32_t> ascendingTracks) const {
    if (frame >= frameCount())
        throwNoSuch("frame", "frame " + std::to_string(frame));
    std::vector<std::uint32_t> clusters;
    const std::span<const std::uint32_t> tracks = tracks_.tracksOfFrame(frame);
    for (std::size_t k = 0; k < tracks.size(); ++k)
        if (std::binary_search(ascendingTracks.begin(), ascendingTracks.end(), tracks[k]))
            clusters.push_back(static_cast<std::uint32_t>(k + 1));
    return clusters;
}

std::vector<std::int64_t> ClusterRun::trackMembers(std::span<const std::uint32_t> tracks) const {
    std::vector<std::uint32_t> wanted(tracks.begin(), tracks.end());
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    if (wanted.empty())
        return {};
    if (wanted.back() >= tracks_.trackCount())
        throwNoSuch("track", "track " + std::to_string(wanted.back()));
    std::size_t first = frameCount(), last = 0;
    for (const std::uint32_t id : wanted) {
        const ClusterTrack track = tracks_.track(id);
        first = std::min(first, track.firstFrame);
        last = std::max(last, track.lastFrame());
    }
    // Each frame's members are ascending: merging them frame by frame keeps the union sorted
    // without sorting the (much longer) concatenation of every frame's members. Long lives are
    // read in slices of frames on several cores, and the slices' unions merged.
    const auto unionOver = [&](std::size_t begin, std::size_t end) {
        std::vector<std::int64_t> members, merged;
        for (std::size_t frame = begin; frame < end; ++frame) {
            const std::vector<std::uint32_t> clusters = clustersOfTracks(frame, wanted);
            if (clusters.empty())
                continue;
            const std::vector<std::int64_t> atFrame = labels_.membersOf(frame, clusters);
            merged.clear();
            merged.reserve(members.size() + atFrame.size());
            std::set_union(members.begin(), members.end(), atFrame.begin(), atFrame.end(),
                           std::back_inserter(merged));
            members.swap(merged);
        }
        return members;
    };
    constexpr std::size_t kFramesPerSlice = 32;
    const std::size_t frames = last - first + 1;
    const unsigned slices = static_cast<unsigned>(
        std::min<std::size_t>(usableCores(), (frames + kFramesPerSlice - 1) / kFramesPerSlice));
    std::vector<std::vector<std::int64_t>> unions(slices);
    inSlices(frames, slices, [&](std::size_t begin, std::size_t end, unsigned slice) {
        unions[slice] = unionOver(first + begin, first + end);
    });
    std::vector<std::int64_t> members, merged;
    for (const std::vector<std::int64_t>& slice : unions) {
        merged.clear();
        std::set_union(members.begin(), members.end(), slice.begin(), slice.end(),
                       std::back_inserter(merged));
        members.swap(merged);
    }
    return members;
}

std::vector<std::int64_t> ClusterRun::flowGroupMembers(std::span<const std::size_t> groups) const {
    std::vector<std::int64_t> members;
    for (const std::size_t group : groups) {
        if (group >= flowGroups_.groupCount())
            throwNoSuch("flow group", "flow group " + std::to_string(group));
        const std::span<const std::int64_t> add = flowGroups_.group(group).members;
        members.insert(members.end(), add.begin(), add.end());
    }
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    return members;
}

} // namespace coalesce::model
