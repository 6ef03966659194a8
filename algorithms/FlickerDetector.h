#pragma once
// Flicker in a run's tracking graph (ARCHITECTURE.md §7): a split whose pieces merge again, or a
// merge whose cluster splits again, within `withinFrames` frames — a cluster the criterion cuts
// in two and joins again (or two it joins for a moment), not a change of the physics. Pure
// function of the tracks; thread-safe.

#include "model/data/Artefacts.h"
#include "model/data/ClusterTracks.h"

#include <cstddef>
#include <vector>

namespace coalesce::algorithms {

// One Flicker per undone event, at its frame f:
// - a split of track s at f into pieces T, when a merge at f' in (f, f + withinFrames] joins
//   two or more of T again (the earliest such merge); tracks {s} ∪ T, score the pieces'
//   molecules at f but the largest piece's;
// - a merge of tracks F into track m at f, when m splits at f' in (f, f + withinFrames] (the
//   earliest split); tracks F ∪ {m} ∪ the split's pieces, score the molecules of F at f - 1
//   but the largest predecessor's.
// A split, merge, split sequence counts twice: each event is undone by the next.
std::vector<model::Artefact> detectFlickers(const model::ClusterTracks& tracks,
                                            std::size_t withinFrames);

} // namespace coalesce::algorithms
