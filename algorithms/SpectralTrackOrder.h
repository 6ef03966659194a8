#pragma once
// The evolution layout's first order of the tracks (ARCHITECTURE.md §7): one line through the
// exchange graph (TrackExchanges) that keeps tracks exchanging many molecules close, the
// smoothest non-constant eigenvector (Fiedler vector) of the graph's random-walk Laplacian,
// optionally taken among the vectors whose degree-weighted mean is zero in each of a few
// stretches of time. Where tracks are short-lived and the run long, the smoothest shape of the
// graph runs along time and orders tracks by time, as the ID order does (putting exchanging
// neighbours far apart); held to zero mean in each stretch, what is left orders each track
// among those alive with it. Which is better depends on the run. Found by
// multilevel refinement: the graph is coarsened by merging strongly joined tracks, the
// coarsest solved exactly, and each finer level smoothed from the coarser, so the whole costs
// a few dozen passes over the exchanges. It gives the sweeps through time (TrackOrderSweep) the
// global arrangement that sweeps alone find only slowly. Pure function; deterministic.

#include "algorithms/TrackExchanges.h"
#include "model/data/ClusterTracks.h"
#include "model/data/ProgressToken.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

// `ids` (tracks of `tracks` with frames) in one order, top first: each connected group of
// exchanging tracks along its Fiedler vector, held to zero mean in up to `timeBins` equal
// stretches of its span (1: centred only; a stretch holds at least eight tracks), the larger
// groups first, tracks exchanging with none of the others last in the order given. Throws
// model::Cancelled between levels.
std::vector<std::uint32_t> spectralTrackOrder(const model::ClusterTracks& tracks,
                                              const TrackExchanges& exchanges,
                                              std::span<const std::uint32_t> ids,
                                              std::size_t timeBins,
                                              const model::ProgressToken& cancellation);

} // namespace coalesce::algorithms
