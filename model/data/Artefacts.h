#pragma once
// The detection artefacts of one cluster run (ARCHITECTURE.md §7), ranked: flicker (a split that
// rejoins, or a merge that splits again, within a few frames), recondensation (a flow group
// carrying nearly all of its source cluster back out of the vapour) and box spanning (a cluster
// connected to its own periodic image). Built by algorithms::detectArtefacts; immutable value,
// thread-safe to share. Frames are the run's 0-based frame indices.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace coalesce::model {

enum class ArtefactKind : std::uint8_t {
    Flicker,        // score: molecules that came apart and back (see Artefact::score)
    Recondensation, // score: the fraction of its source cluster the flow group carries, 0..1
    BoxSpanning,    // score: the spanning cluster's size in particles
};

// "flicker", "recondensation", "box_spanning": artefacts.csv's `kind` column.
std::string_view artefactKindName(ArtefactKind kind);

struct Artefact {
    ArtefactKind kind = ArtefactKind::Flicker;
    // Flicker: the frame of the split (or merge) that is undone; Recondensation: t_e, the frame
    // the cluster was last whole; BoxSpanning: the frame the cluster spans the box.
    std::size_t frame = 0;
    // Ascending, no repeats. Flicker: the split (merged) track and its pieces; Recondensation:
    // the group's source and target tracks; BoxSpanning: the spanning cluster's track.
    std::vector<std::uint32_t> tracks;
    // Per kind (ArtefactKind); higher is a stronger artefact. A flicker's score is the molecules
    // that came apart and back: of a split, every piece's but the largest's (a dimer that falls
    // off and rejoins scores 2, a cluster cut in halves half its size); of a merge, those it
    // brought in that the next split carries off again.
    double score = 0.0;
    bool operator==(const Artefact&) const = default;
};

class Artefacts {
public:
    Artefacts() = default;
    // `found` in any order; ranked here. `clusterFrames` is the number of (frame, cluster) pairs
    // of the run, the base of the flicker rate.
    Artefacts(std::vector<Artefact> found, std::uint64_t clusterFrames);

    // By kind (Flicker, Recondensation, BoxSpanning), within a kind by score, highest first,
    // then by frame and tracks: scores of different kinds do not compare.
    const std::vector<Artefact>& ranked() const { return ranked_; }
    std::size_t count(ArtefactKind kind) const;
    // Frames in which at least one cluster spans the box.
    std::size_t spanningFrames() const { return spanningFrames_; }
    std::uint64_t clusterFrames() const { return clusterFrames_; }
    // Flickers per 1,000 cluster-frames; 0 for a run without clusters.
    double flickerRatePerThousand() const;
    bool operator==(const Artefacts&) const = default;

private:
    std::vector<Artefact> ranked_;
    std::uint64_t clusterFrames_ = 0;
    std::size_t spanningFrames_ = 0;
};

} // namespace coalesce::model
