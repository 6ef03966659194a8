#pragma once
// What the evolution diagram marks besides its geometry (ARCHITECTURE.md §7): the selected
// tracks and flow groups (drawn red), and per track how much of it another run's selection
// shares (shaded). By track ID and flow-group index into the run's flowGroups(), so it stays
// valid when a filter or layout change rebuilds the scene. Plain value.

#include <algorithm>
#include <cstdint>
#include <vector>

namespace coalesce::views {

struct DiagramHighlight {
    std::vector<std::uint32_t> selectedTracks; // ascending
    std::vector<std::uint32_t> selectedGroups; // ascending
    std::vector<float> overlap;                // by track ID, 0..1; empty: none

    bool tracksSelected() const { return !selectedTracks.empty(); }
    bool isSelected(std::uint32_t track) const {
        return std::ranges::binary_search(selectedTracks, track);
    }
    bool isGroupSelected(std::uint32_t group) const {
        return std::ranges::binary_search(selectedGroups, group);
    }
    float overlapOf(std::uint32_t track) const {
        return track < overlap.size() ? overlap[track] : 0.0f;
    }
    bool operator==(const DiagramHighlight&) const = default;
};

} // namespace coalesce::views
