#include "algorithms/RecondensationDetector.h"

#include <algorithm>

namespace coalesce::algorithms {

std::vector<model::Artefact> detectRecondensations(const model::ClusterTracks& tracks,
                                                   const model::FlowGroups& groups,
                                                   std::size_t window, double minimumFraction) {
    std::vector<model::Artefact> found;
    for (const model::FlowGroup& group : groups.groups()) {
        if (group.travelTime() < 2 || group.travelTime() > window)
            continue;
        const double fraction =
            double(group.count()) / double(tracks.track(group.fromTrack).sizeAt(group.fromFrame));
        if (fraction < minimumFraction)
            continue;
        std::vector<std::uint32_t> ends{std::min(group.fromTrack, group.toTrack),
                                        std::max(group.fromTrack, group.toTrack)};
        ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
        found.push_back(
            {model::ArtefactKind::Recondensation, group.fromFrame, std::move(ends), fraction});
    }
    return found;
}

} // namespace coalesce::algorithms
