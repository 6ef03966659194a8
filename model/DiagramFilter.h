#pragma once
// What the evolution diagram shows of a run (ARCHITECTURE.md §7): the tracks that ever reach a
// minimum size, and the flow groups between shown tracks that the coupled FlowGroupFilter keeps.
// One parameter table (the flow-group filter's four plus min_track_size) feeds the diagram's
// editor, the session field, `coalesce diagram --filter` and undo. Immutable, thread-safe.

#include "model/FlowGroupFilter.h"
#include "model/Parameters.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"

#include <cstdint>
#include <vector>

namespace coalesce::model {

class DiagramFilter {
public:
    // min_track_size, then FlowGroupFilter's min_count, max_travel, short_time, large_group.
    static const std::vector<ParameterDescriptor>& parameters();

    // `values` as parsed against parameters().
    explicit DiagramFilter(const ParameterValues& values);
    // The defaults.
    DiagramFilter();

    // Whether the track ever has at least min_track_size particles.
    bool showsTrack(const ClusterTrack& track) const;
    // Per track ID, whether it is shown.
    std::vector<bool> shownTracks(const ClusterTracks& tracks) const;
    // Indices into `groups` (ascending) of the groups shown: both ends shown and kept by the
    // flow-group filter. `shown` as shownTracks() gives it.
    std::vector<std::uint32_t> shownGroups(const FlowGroups& groups,
                                           const std::vector<bool>& shown) const;

private:
    std::uint32_t minTrackSize_;
    FlowGroupFilter groupFilter_;
};

} // namespace coalesce::model
