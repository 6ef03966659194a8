#include "model/DiagramFilter.h"

#include <algorithm>

namespace coalesce::model {

const std::vector<ParameterDescriptor>& DiagramFilter::parameters() {
    static const std::vector<ParameterDescriptor> declarations = [] {
        std::vector<ParameterDescriptor> all = {
            {.key = "min_track_size",
             .label = "Minimum track size",
             .type = ParameterType::Int,
             // The demo's distance run has 40,526 tracks, nearly all short-lived dimers and
             // trimers; tracks that never reach 10 particles are vapour noise to a reader.
             .defaultValue = "10",
             .minimum = 1,
             .maximum = 1e9,
             .help = "Show tracks that reach at least this many particles at some frame"},
        };
        const auto& groups = FlowGroupFilter::parameters();
        all.insert(all.end(), groups.begin(), groups.end());
        return all;
    }();
    return declarations;
}

DiagramFilter::DiagramFilter(const ParameterValues& values)
    : minTrackSize_(std::uint32_t(values.integer("min_track_size"))), groupFilter_(values) {}

DiagramFilter::DiagramFilter()
    : DiagramFilter(parseParameters(parameters(), "", "diagram filter")) {}

bool DiagramFilter::showsTrack(const ClusterTrack& track) const {
    return std::ranges::any_of(track.sizes,
                               [this](std::uint32_t size) { return size >= minTrackSize_; });
}

std::vector<bool> DiagramFilter::shownTracks(const ClusterTracks& tracks) const {
    std::vector<bool> shown(tracks.trackCount());
    for (std::uint32_t id = 0; id < tracks.trackCount(); ++id)
        shown[id] = showsTrack(tracks.track(id));
    return shown;
}

std::vector<std::uint32_t> DiagramFilter::shownGroups(const FlowGroups& groups,
                                                      const std::vector<bool>& shown) const {
    std::vector<std::uint32_t> kept;
    for (std::size_t i = 0; i < groups.groupCount(); ++i) {
        const FlowGroup group = groups.group(i);
        if (group.fromTrack < shown.size() && shown[group.fromTrack] &&
            group.toTrack < shown.size() && shown[group.toTrack] && groupFilter_.keeps(group))
            kept.push_back(std::uint32_t(i));
    }
    return kept;
}

} // namespace coalesce::model
