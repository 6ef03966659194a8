#include "model/DiagramLayout.h"

#include <algorithm>

namespace coalesce::model {

bool DiagramLayout::operator==(const DiagramLayout& other) const {
    // NaN marks "not shown" and must compare equal to itself here.
    return height == other.height &&
           std::ranges::equal(centre, other.centre, [](double a, double b) {
               return a == b || (std::isnan(a) && std::isnan(b));
           });
}

double diagramSlotHeight(const ClusterTrack& track) {
    const std::uint32_t largest = track.sizes.empty() ? 0 : std::ranges::max(track.sizes);
    return diagramThickness(largest) + kDiagramLineGap;
}

DiagramLayout idOrderLayout(const ClusterTracks& tracks, const std::vector<bool>& shown) {
    DiagramLayout layout;
    layout.centre.assign(tracks.trackCount(), DiagramLayout::kNotShown);
    for (std::uint32_t id = 0; id < tracks.trackCount(); ++id) {
        if (id >= shown.size() || !shown[id])
            continue;
        const double slot = diagramSlotHeight(tracks.track(id));
        layout.centre[id] = layout.height + slot / 2.0;
        layout.height += slot;
    }
    return layout;
}

DiagramLayout withMovedTracks(DiagramLayout layout, const std::map<std::uint32_t, double>& moved) {
    for (const auto& [track, centre] : moved)
        if (layout.shows(track) && std::isfinite(centre))
            layout.centre[track] = std::clamp(centre, 0.0, layout.height);
    return layout;
}

} // namespace coalesce::model
