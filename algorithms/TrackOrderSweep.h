#pragma once
// One pass of the evolution layout (ARCHITECTURE.md §7) through time: a top-to-bottom order of
// the shown tracks in which no two tracks alive together ever swap, as a storyline is drawn.
// Frame by frame (forward from the first frame, or backward from the last), the tracks that
// start there are put into the column of tracks alive then, each at the weighted median of
// its exchange partners (TrackExchanges, weighted by molecules): those placed in this pass
// where they are now, the others where the previous order puts them among the column. So a
// track that exchanges most of its molecules with one other (the track it split from or
// merges into) sits right next to it. Tracks already placed keep their relative order; a
// track keeps its place in the previous order where its neighbours allow, so a pass that moves
// nothing returns the previous order. Holds references to its inputs, which must outlive it;
// run() is const and may run concurrently.
//
// Anchored (the layout of a run aligned to another's order, EvolutionLayout): a track with an
// anchor also asks for the gap after the alive track whose anchor comes last before its own,
// weighted `pull` times the molecules it exchanges (plus a little, so that a track exchanging
// with no one follows its anchor too): with pull > 1 the anchors decide where anchored tracks
// go, and partners only order tracks anchored alike and the tracks without an anchor.

#include "algorithms/TrackExchanges.h"
#include "model/data/ClusterTracks.h"
#include "model/data/ProgressToken.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

class TrackOrderSweep {
public:
    enum class Direction { Forward, Backward };

    static constexpr std::uint32_t kNoAnchor = UINT32_MAX;
    struct Anchors {
        // By track ID: the rank of the track's anchor among all anchors (equal anchors, equal
        // ranks); kNoAnchor for none. Shorter: none beyond.
        std::vector<std::uint32_t> rank;
        double pull = 1.0;
    };

    // `shownTracks` by track ID (shorter: not shown); tracks with no frames take no part.
    // `anchors` null: none (must outlive the sweep otherwise).
    TrackOrderSweep(const model::ClusterTracks& tracks, const std::vector<bool>& shownTracks,
                    const TrackExchanges& exchanges, const Anchors* anchors = nullptr);

    // Every track taking part, top first. `previousOrder` should list each of them once (any
    // missing go after it by ID). Throws model::Cancelled between frames.
    std::vector<std::uint32_t> run(Direction direction,
                                   std::span<const std::uint32_t> previousOrder,
                                   const model::ProgressToken& cancellation) const;

    // The tracks that take part, ascending by ID.
    const std::vector<std::uint32_t>& tracks() const { return members_; }

private:
    struct Life {
        std::size_t first = 0, last = 0; // frames
    };
    const TrackExchanges& exchanges_;
    const Anchors* anchors_;
    std::vector<std::uint32_t> members_;
    std::vector<Life> lives_; // by track ID; meaningful for members only
    std::size_t frames_ = 0;
};

} // namespace coalesce::algorithms
