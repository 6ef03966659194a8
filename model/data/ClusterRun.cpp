#include "model/data/ClusterRun.h"

#include "model/RunSpec.h"
#include "model/data/Error.h"

#include <algorithm>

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

} // namespace coalesce::model
