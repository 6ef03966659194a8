#pragma once
// The last step of the aligned evolution layout (ARCHITECTURE.md §7): the rows of a packed
// layout (DiagramRows) moved up or down, in their order, so that each sits as near to its
// tracks' anchors (TrackAnchors: where their molecules are in the reference run's diagram) as
// the rows' heights allow — matching clusters then lie at the same height in both stacked
// diagrams, not only in the same order. Weighted least squares (each row's weight the molecules
// its tracks share with the reference) under "each row below the one before it, at least half
// of both heights apart, the top row inside the diagram": an isotonic regression, solved exactly
// by pooling adjacent violators, O(rows). Rows without anchors keep their packed place as a
// target with almost no weight, so they fill in where their neighbours go. Pure function.

#include "algorithms/TrackAnchors.h"
#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"

#include <span>

namespace coalesce::algorithms {

// `layout`: tracks in rows (equal centres), as packIntoRows makes them; `anchors` by track ID
// (shorter, or not existing: none). The same rows in the same order; the height is the last
// row's bottom.
model::DiagramLayout placeRowsAtAnchors(const model::ClusterTracks& tracks,
                                        const model::DiagramLayout& layout,
                                        std::span<const TrackAnchor> anchors);

} // namespace coalesce::algorithms
