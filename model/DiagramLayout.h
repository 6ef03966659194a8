#pragma once
// Where the evolution diagram (ARCHITECTURE.md §7) draws each track: the vertical centre of its
// line in diagram units, one unit being the thickness of a one-particle line (see
// diagramThickness()). Time runs along x in frames, so a layout is only the y of each track.
// Made by algorithms::EvolutionLayout (crossing-minimising) or idOrderLayout() (the baseline);
// the user's drags move single tracks on top of either (DiagramState::movedTracks). Plain value.

#include "model/data/ClusterTracks.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <vector>

namespace coalesce::model {

// A line's thickness in diagram units for a cluster of `size` particles. The square root keeps
// a 4,000-particle droplet and a dimer on one screen (a linear map would make the droplet 2,000
// dimers thick); flow-group bands use the same map for their molecule count, so a band that
// carries a whole cluster is as thick as the cluster's line.
inline double diagramThickness(std::uint32_t size) {
    return std::sqrt(double(size));
}

// Empty space between two lines stacked in the diagram, in diagram units.
inline constexpr double kDiagramLineGap = 1.0;

struct DiagramLayout {
    static constexpr double kNotShown = std::numeric_limits<double>::quiet_NaN();

    std::vector<double> centre; // by track ID; NaN: the track is not shown
    double height = 0.0;        // every shown line lies within [0, height]

    bool shows(std::uint32_t track) const {
        return track < centre.size() && !std::isnan(centre[track]);
    }
    bool operator==(const DiagramLayout& other) const;
};

// The height a track's line needs: its thickest point plus the gap to the next line.
double diagramSlotHeight(const ClusterTrack& track);

// The baseline order: every shown track in a row of its own, by ascending ID from the top
// (y = 0), each row diagramSlotHeight() tall. `shown` by track ID (DiagramFilter::shownTracks).
DiagramLayout idOrderLayout(const ClusterTracks& tracks, const std::vector<bool>& shown);

// `layout` with the lines the user dragged (DiagramState::movedTracks: track ID to centre) at
// the centres they were dropped at, kept within [0, height] so that the diagram's extent stays
// the layout's. Moves of tracks the layout does not show are ignored: a filter may hide a line
// the user once moved, and showing it again puts it back where it was dropped.
DiagramLayout withMovedTracks(DiagramLayout layout, const std::map<std::uint32_t, double>& moved);

} // namespace coalesce::model
