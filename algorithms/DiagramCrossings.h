#pragma once
// How tangled an evolution diagram (ARCHITECTURE.md §7) is: the weighted number of crossings of
// its lines and bands, which EvolutionLayout minimises and `coalesce diagram` prints. Pure;
// a DiagramCrossingCounter keeps only what the run and its shown groups fix (copied, so the
// run need not outlive it) and scores any number of layouts; const use is thread-safe.
//
// The count. For every pair of consecutive frames (f, f + 1) the segments over [f, f + 1] are
//  (a) each track the layout shows (centre not NaN) alive at f and at f + 1: horizontal at its
//      centre, weight its size at f;
//  (b) each shown group whose two ends the layout shows, with t_e <= f and t_v >= f + 1: the
//      straight line from (t_e, centre[e]) to (t_v, centre[v]) over [f, f + 1], its height at x
//      std::lerp(centre[e], centre[v], (x - t_e) / (t_v - t_e)) (exact at both ends), weight
//      its molecule count.
// Two segments cross when their vertical order strictly swaps between f and f + 1 (a0 < b0 and
// a1 > b1, or the reverse); equal heights at either end (a band leaving its own track's line,
// two bands of one track) are no crossing, so horizontal lines never cross each other. The
// count is the sum of w_a * w_b over the crossing pairs of every interval, exact below 2^53.
// O(E log E) per interval for its E segments: two sorts and a weighted inversion count over
// the ranks of the ends (a Fenwick tree).

#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"
#include "model/data/JaggedArray.h"
#include "model/data/ProgressToken.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

class DiagramCrossingCounter {
public:
    // `shownGroups`: indices into `groups`, as model::DiagramFilter::shownGroups gives them.
    // Throws model::Error for an index out of range.
    DiagramCrossingCounter(const model::ClusterTracks& tracks, const model::FlowGroups& groups,
                           std::span<const std::uint32_t> shownGroups);

    // The weighted crossings of `layout` (a centre per track ID; shorter means not shown).
    // Checks `cancellation` between intervals and throws model::Cancelled.
    double count(const model::DiagramLayout& layout,
                 const model::ProgressToken* cancellation = nullptr) const;

private:
    struct TrackSpan {
        std::uint32_t track = 0;
        std::uint32_t size = 0; // at the interval's first frame
    };
    struct Band {
        std::uint32_t fromTrack = 0, toTrack = 0;
        std::uint32_t fromFrame = 0, toFrame = 0;
        std::uint32_t count = 0;
    };
    struct Segment {
        double start = 0.0, end = 0.0; // heights at f and at f + 1
        std::uint32_t weight = 0;
        std::uint32_t endRank = 0; // filled by countInterval
    };
    static std::uint64_t countInterval(std::vector<Segment>& segments,
                                       std::vector<Segment>& scratch);
    static void sortByHeight(std::vector<Segment>& segments, std::vector<Segment>& scratch,
                             double Segment::*height);

    std::vector<Band> bands_;
    model::JaggedArray<TrackSpan> tracksOver_;    // per interval f: the tracks alive at f and f + 1
    model::JaggedArray<std::uint32_t> bandsOver_; // per interval f: indices into bands_
};

// DiagramCrossingCounter(tracks, groups, shownGroups).count(layout).
double weightedCrossings(const model::ClusterTracks& tracks, const model::FlowGroups& groups,
                         std::span<const std::uint32_t> shownGroups,
                         const model::DiagramLayout& layout);

} // namespace coalesce::algorithms
