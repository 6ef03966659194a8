#pragma once
// Follows clusters through a trajectory (ARCHITECTURE.md §6): fed the frames' (IDs, labels) in
// order, it keeps only the previous frame's labels, so it streams over any number of frames.
// Not thread-safe (one tracker per run); the ClusterTracks it produces is immutable.
//
// The track rule: cluster c of frame t continues the track of its predecessor p (the cluster
// of frame t-1 sharing the most particles with c) when p's largest successor is c, i.e. when
// c and p are each other's best match. Ties in overlap are broken deterministically: among
// predecessors by larger cluster size, then lower (older) track ID, so a merge of two equal
// overlaps keeps the larger track; among successors by larger cluster size, then lower cluster
// number. Every cluster that continues no track starts a new one.

#include "algorithms/OverlapMatrix.h"
#include "model/data/ClusterLabels.h"
#include "model/data/ClusterTracks.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

class ClusterTracker {
public:
    // Adds the next frame: `ids[i]` is the stable ID of the particle labelled labels.label(i).
    // Particle sets and order may differ between frames; particles are joined by ID (by
    // position, without sorting, when the IDs equal the previous frame's). Throws model::Error
    // when `ids` and `labels` disagree in length or an ID repeats (the tracker is then
    // unchanged).
    void addFrame(std::span<const std::int64_t> ids, const model::ClusterLabels& labels);

    std::size_t frameCount() const { return trackOfCluster_.size(); }
    // The track of each cluster (number k at [k - 1]) of the frame added last, as finish() will
    // give them: track IDs never change once given. Needs a frame added.
    std::span<const std::uint32_t> tracksOfLastFrame() const { return trackOfCluster_.back(); }

    // The tracks of all frames added so far; the tracker is left empty, ready for a new run.
    model::ClusterTracks finish();

private:
    // A candidate best match: overlap first, then the candidate's size, then the lower tie key.
    struct Match {
        std::uint32_t cluster = 0; // 0 = none yet
        std::uint32_t overlap = 0;
        std::uint32_t size = 0;
        std::uint32_t tieKey = 0;

        bool beatenBy(const Match& other) const;
    };

    OverlapMatrix overlapWithPrevious(std::span<const std::int64_t> ids,
                                      const model::ClusterLabels& labels, bool sameParticles);
    void link(const OverlapMatrix& overlap, const model::ClusterLabels& labels,
              std::vector<std::uint32_t>& tracks);
    void bear(std::size_t frame, std::vector<std::uint32_t>& tracks);

    std::vector<std::vector<std::uint32_t>> trackOfCluster_;
    std::vector<std::vector<std::uint32_t>> clusterSizes_; // per frame; the tracks' sizes
    std::vector<std::size_t> firstFrames_;                 // per track
    model::TrackEventList events_;

    // The previous frame as given, to join the next one by position when its IDs are equal.
    std::vector<std::int64_t> previousIds_;
    std::vector<std::uint32_t> previousLabels_;
    // The previous frame sorted by ID, valid when it was itself joined by ID: a run whose
    // particle order changes every frame sorts each frame once, not twice.
    OverlapMatrix::SortedLabels previousSorted_;
    bool previousSortedValid_ = false;
    OverlapMatrix::SortedLabels currentSorted_;

    // Per-frame scratch, kept to reuse its storage.
    std::vector<Match> bestSuccessor_;
    std::vector<Match> bestPredecessor_;
    std::vector<char> continued_;
    std::vector<std::uint32_t> predecessorStart_; // cluster c + 1: [start[c], start[c + 1])
    std::vector<std::uint32_t> predecessors_;     // earlier clusters, grouped by later cluster
};

} // namespace coalesce::algorithms
