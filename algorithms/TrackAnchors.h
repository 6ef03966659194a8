#pragma once
// Where each track of one run belongs in another run's evolution diagram (ARCHITECTURE.md §7):
// the anchor of track T of run B is the mean centre, in run A's layout, of the A tracks whose
// clusters hold T's molecules, each weighted by the molecules it shares with T summed over the
// frames (a cluster of B at frame f against every A cluster of A's frame of the same timestep,
// joined by particle ID). Exact, and one pass over the clustered particles of both runs, in
// slices of frames on all usable cores. What computeAlignedEvolutionLayout lines B up with.
// Pure function of immutable inputs; thread-safe.

#include "model/DiagramLayout.h"
#include "model/data/ClusterLabelSeries.h"
#include "model/data/ClusterRun.h"
#include "model/data/ClusterTracks.h"
#include "model/data/ProgressToken.h"

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace coalesce::algorithms {

struct TrackAnchor {
    double centre = std::numeric_limits<double>::quiet_NaN(); // A's diagram units; NaN: none
    double molecules = 0.0; // shared with A's shown tracks, summed over frames

    bool exists() const { return molecules > 0.0; }
};

// The parts of a run the anchors read; views into a ClusterRun (or a test's own labels).
struct LabelledTracks {
    const model::ClusterLabelSeries& labels;
    const model::ClusterTracks& tracks;
    std::span<const std::int64_t> timesteps; // per frame of labels and tracks

    static LabelledTracks of(const model::ClusterRun& run) {
        return {run.labels(), run.tracks(), run.timesteps()};
    }
};

// Per track ID of `run` its anchor in `referenceLayout`, the layout of `reference` (tracks it
// does not show anchor nothing). Frames of `run` whose timestep `reference` lacks add nothing.
// Throws model::Cancelled between frames; model::Error when labels and tracks of a run differ
// in frames or clusters.
std::vector<TrackAnchor> trackAnchors(const LabelledTracks& reference,
                                      const model::DiagramLayout& referenceLayout,
                                      const LabelledTracks& run,
                                      const model::ProgressToken& cancellation);

} // namespace coalesce::algorithms
