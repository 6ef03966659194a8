#pragma once
// The compaction step of the evolution layout (ARCHITECTURE.md §7): a top-to-bottom order of
// tracks packed into rows, so that tracks whose lives lie apart in time share a row and the
// diagram is as tall as the tracks alive together need instead of one row per track. Pure
// functions; units as model::DiagramLayout (frames along x, diagram units along y).
//
// packIntoRows promises: tracks that share a row leave at least `gapFrames` frames between
// the end of one and the start of the next (gapFrames >= 1); a row is as tall as its thickest
// track's model::diagramSlotHeight and its tracks are centred on it; the height is at most
// that of one row per track (model::idOrderLayout of the same tracks). With reachRows = 0, two
// tracks alive within `gapFrames` of each other keep the order's relative position (the
// earlier one above), so the crossings between lines and direct transfers are the order's.

#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

struct RowPacking {
    std::size_t gapFrames = 2;
    // How many rows a track may move up from the row just below every earlier track near it
    // in time, into a row free over its life: more rows shared, at the price of that track
    // passing the tracks in between.
    std::size_t reachRows = 0;
};

// `order`: track IDs, each at most once, top first; the others are not shown (NaN). Each track
// goes into the highest free row within reach of the row below every track before it in the
// order and near it in time.
model::DiagramLayout packIntoRows(const model::ClusterTracks& tracks,
                                  std::span<const std::uint32_t> order, const RowPacking& packing);

// `ids` in an order that packIntoRows packs into the fewest rows: first fit by first frame,
// then row by row.
std::vector<std::uint32_t> firstFitOrder(const model::ClusterTracks& tracks,
                                         std::span<const std::uint32_t> ids, std::size_t gapFrames);

} // namespace coalesce::algorithms
