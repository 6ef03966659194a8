#pragma once
// Extracts the flow groups of a run (ARCHITECTURE.md §6) in a second streaming pass over the
// frames: fed each frame's (IDs, labels) in order, it keeps one small state per molecule, never the
// labels of earlier frames. Not thread-safe (one extractor per run); the result is immutable.
//
// Per molecule it remembers the track it was in at the previous frame and the last track and
// frame it was in before entering the vapour. A direct move between tracks of consecutive frames
// forms a group with t_v = t_e + 1; a molecule condensing after an excursion forms a group from
// its last track, t_v > t_e + 1 (possibly the same track). Molecules first seen in the vapour
// and then condensing form no group; they only count as condensed.

#include "model/data/ClusterLabels.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"
#include "model/data/HugePages.h"

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace coalesce::algorithms {

class FlowGroupExtractor {
public:
    // `tracks` must outlive the extractor; it gives each frame's cluster → track mapping.
    explicit FlowGroupExtractor(const model::ClusterTracks& tracks);

    // Adds the next frame. Throws model::Error (leaving the extractor unchanged) when `ids` and
    // `labels` disagree in length, an ID repeats, the labels' cluster count differs from the
    // tracks' for this frame, or all frames of `tracks` have been added already. A frame with
    // the previous frame's IDs in the same order (a ClusterLabelSeries shares them while the
    // particle set does not change) finds its molecules by position, without a look-up by ID.
    void addFrame(std::span<const std::int64_t> ids, const model::ClusterLabels& labels);

    std::size_t frameCount() const { return frame_; }

    // The flow groups of all frames; throws model::Error unless every frame of the tracks was
    // added. The extractor is left empty, ready for the same tracks again.
    model::FlowGroups finish();

private:
    static constexpr std::uint32_t kNoTrack = UINT32_MAX;
    struct MoleculeState {
        std::uint32_t track = kNoTrack;     // track at the previous frame
        std::uint32_t lastTrack = kNoTrack; // last track before the vapour; kNoTrack if none
        std::size_t lastFrame = 0;          // frame it was last in lastTrack
        std::size_t seenFrame = 0;          // last frame it was present in, plus one
    };
    // One molecule of one flow group. Collected as the frames come and grouped once in
    // finish(): far cheaper than a map of growing member lists for ~10^6 tiny groups.
    struct Membership {
        std::size_t fromFrame = 0;
        std::size_t toFrame = 0;
        std::int64_t id = 0;
        std::uint32_t fromTrack = 0;
        std::uint32_t toTrack = 0;
    };

    void validate(std::span<const std::int64_t> ids, const model::ClusterLabels& labels,
                  bool sameParticles) const;
    void findMolecules(std::span<const std::int64_t> ids);
    void leaveTrack(MoleculeState& state, std::size_t frame);
    void joinTrack(MoleculeState& state, std::int64_t id, std::uint32_t track);
    model::FlowCounts& countsAt(std::uint32_t track, std::size_t frame);
    model::FlowGroupList groupMemberships();

    const model::ClusterTracks& tracks_;
    std::size_t frame_ = 0;
    std::vector<MoleculeState> molecules_;                  // every molecule seen, by slot
    std::unordered_map<std::int64_t, std::uint32_t> slots_; // ID → slot, looked up on changes
    std::vector<std::int64_t> previousIds_;                 // the last frame's IDs ...
    std::vector<std::uint32_t> slotOfParticle_;             // ... and the slot of each
    model::HugePageVector<Membership> memberships_;
    model::JaggedArray<model::FlowCounts> counts_; // per track over its span; laid out at frame 0
};

} // namespace coalesce::algorithms
