#pragma once
// Flicker in a run's tracking graph (ARCHITECTURE.md §7): a split whose pieces merge again, or a
// merge whose cluster splits the merged molecules off again, within `withinFrames` frames — a
// cluster the criterion cuts in two and joins again (or two it joins for a moment), not a change
// of the physics. Pure function of the tracks and flow groups; thread-safe.

#include "model/data/Artefacts.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"

#include <cstddef>
#include <vector>

namespace coalesce::algorithms {

// One Flicker per undone event, at its frame f:
// - a split of track s at f into pieces T, when a merge at f' in (f, f + withinFrames] joins
//   two or more of T again (the earliest such merge); tracks {s} ∪ T, score the pieces'
//   molecules at f but the largest piece's;
// - a merge of tracks F into track m at f, when a split of m at f' in (f, f + withinFrames]
//   (the earliest such split) carries at least half of the molecules the merge brought in
//   (the direct flow groups from F \ {m} into m at f) off into its other pieces (the groups
//   from m at f' - 1). A droplet that takes in a dimer and sheds another molecule is none.
//   Tracks F ∪ {m} ∪ the split's pieces, score the molecules that came and went.
// Track identity says which pieces rejoin; after a merge the pieces are new tracks, so the
// molecules of the flow groups say whether the same cluster came apart again.
// A split, merge, split sequence counts twice: each event is undone by the next.
std::vector<model::Artefact> detectFlickers(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::size_t withinFrames);

} // namespace coalesce::algorithms
