#pragma once
// Who a track exchanges molecules with in the evolution diagram (ARCHITECTURE.md §7): per shown
// track, every other shown track that a shown flow group joins it to (either way, at any time),
// with the molecules those groups carry in total. The neighbourhood the layout sweeps
// (TrackOrderSweep) place each track by. Immutable value once built; thread-safe to share.

#include "model/data/FlowGroups.h"
#include "model/data/JaggedArray.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

class TrackExchanges {
public:
    struct Partner {
        std::uint32_t track = 0;
        double molecules = 0.0; // carried between the two tracks by the shown groups, both ways
    };

    // `shownGroups` indices into `groups`; `shownTracks` by track ID (shorter: not shown) for
    // `trackCount` tracks. Groups from a track to itself (excursions), empty groups and groups
    // with an end not shown join nothing.
    TrackExchanges(std::size_t trackCount, const model::FlowGroups& groups,
                   std::span<const std::uint32_t> shownGroups,
                   const std::vector<bool>& shownTracks);

    // The partners of `track`, ascending by ID.
    std::span<const Partner> partners(std::uint32_t track) const { return partners_[track]; }
    std::size_t trackCount() const { return partners_.size(); }

private:
    model::JaggedArray<Partner> partners_;
};

} // namespace coalesce::algorithms
