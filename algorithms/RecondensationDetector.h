#pragma once
// Recondensation (ARCHITECTURE.md §7; the thesis's Fig. 75 case): a flow group that carries at
// least `minimumFraction` of its source cluster through the vapour and back into a cluster within
// `window` frames — a cluster the criterion lost for a few frames, evaporated and recondensed.
// Pure function of the run's tracks and flow groups; thread-safe.

#include "model/data/Artefacts.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"

#include <cstddef>
#include <vector>

namespace coalesce::algorithms {

// One Recondensation per group with 2 ≤ t_v - t_e ≤ `window` (travel times counted as the
// flow-group filter's short_time counts them; a direct transfer, t_v - t_e = 1, is a merge or a
// split, not an excursion) whose count is at least `minimumFraction` of the source track's size at
// t_e. At frame t_e; tracks the group's source and target; score the carried fraction.
std::vector<model::Artefact> detectRecondensations(const model::ClusterTracks& tracks,
                                                   const model::FlowGroups& groups,
                                                   std::size_t window, double minimumFraction);

} // namespace coalesce::algorithms
