#pragma once
// The evolution diagram's crossing-minimising layout (ARCHITECTURE.md §7): where each shown
// track's line goes so that flow-group bands cross few lines and bands (weighted by size, as
// DiagramCrossings counts them) and tracks whose lives lie apart in time share rows. Pure and
// deterministic (same input, same layout), single-threaded; runs as a job: cancellable through
// the token (model::Cancelled), reporting progress in steps.
//
// Steps: a first order from the exchange graph's Fiedler vector (SpectralTrackOrder), tracks
// exchanging with no one packed below; weighted-median passes through time, alternately
// backward and forward (TrackOrderSweep); each order packed into rows (DiagramRows) and
// scored, the best kept; then rows shared further while that costs little. Never worse than
// the baseline: when no layout beats model::idOrderLayout's weighted crossings, that layout
// is returned (on a tie the packed one, which is never taller).
//
// Aligned (computeAlignedEvolutionLayout, stacked diagrams of two criteria): another run's
// order is the constraint. The first order is the anchors' (TrackAnchors: where each track's
// molecules are in the reference layout), tracks without an anchor after them, and the sweeps
// pull each anchored track towards its anchor (TrackOrderSweep's anchors), so that a cluster
// both criteria see stays level with its match, and what one criterion splits sits where the
// other keeps it whole; then the rows move, in their order, to the heights of their anchors
// (AnchoredRows), so that matches lie level in the stacked diagrams. Rows are not shared beyond
// the best order's packing (that would move tracks past others, out of the reference's order).
// Never more crossings than the ID order either; the height is what the anchors ask for (about
// the reference's), not bounded by the ID order's.
#include "algorithms/TrackAnchors.h"
#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"
#include "model/data/ProgressToken.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

struct EvolutionLayoutOptions {
    // Median passes after the first order, alternately backward and forward in time.
    std::size_t passes = 4;
    // Tracks sharing a row leave at least this many frames between the end of one and the
    // start of the next, so that two lines in a row do not read as one.
    std::size_t rowGapFrames = 2;
    // Rows are shared beyond what the best order allows (tracks moving up past others into
    // free rows) as long as the weighted crossings grow by at most this fraction.
    double compactionAllowance = 0.05;
    // Aligned only: how strongly an anchored track holds to its anchor, in multiples of the
    // molecules it exchanges (TrackOrderSweep::Anchors::pull): above 1 the anchor decides.
    double anchorPull = 1.5;
};

// `shownGroups`: ascending indices into `groups` (model::DiagramFilter::shownGroups);
// `shownTracks` by track ID (model::DiagramFilter::shownTracks; shorter: not shown). Groups
// with an end not shown are ignored; a track without frames has nothing to draw. The result
// has a centre per track ID, NaN where not shown. Throws model::Error for a group index out of
// range.
model::DiagramLayout computeEvolutionLayout(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::span<const std::uint32_t> shownGroups,
                                            const std::vector<bool>& shownTracks,
                                            model::ProgressToken& progress);
model::DiagramLayout computeEvolutionLayout(const model::ClusterTracks& tracks,
                                            const model::FlowGroups& groups,
                                            std::span<const std::uint32_t> shownGroups,
                                            const std::vector<bool>& shownTracks,
                                            const EvolutionLayoutOptions& options,
                                            model::ProgressToken& progress);

// As computeEvolutionLayout, with `anchors` by track ID (trackAnchors(); shorter, or an anchor
// that does not exist: none) as the constraint.
model::DiagramLayout computeAlignedEvolutionLayout(const model::ClusterTracks& tracks,
                                                   const model::FlowGroups& groups,
                                                   std::span<const std::uint32_t> shownGroups,
                                                   const std::vector<bool>& shownTracks,
                                                   std::span<const TrackAnchor> anchors,
                                                   const EvolutionLayoutOptions& options,
                                                   model::ProgressToken& progress);

} // namespace coalesce::algorithms
