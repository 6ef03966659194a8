#pragma once
// What one Selection means at one frame of one cluster run (ARCHITECTURE.md §2): the molecules
// to halo, the clusters that count as selected, and how much of the selection each cluster and
// each track holds. One definition that the 3D view, the Clusters table and the evolution
// diagram all show. Pure functions of immutable inputs; thread-safe.
//
// For run R at its frame f, of timestep t:
//  * The selection's molecules at f, M(f): for a Track selection whose own run S is given, the
//    members of the selected tracks' clusters at S's frame of timestep t (none where no selected
//    track lives, or S has no such frame), so that the halo follows the track through time, in
//    the view of any run; for every other selection (or a Track selection whose run is gone)
//    its particleIds.
//  * Cluster k of R at f is selected when
//      - the selection is of R's tracks: k's track is one of them;
//      - the selection is of R's flow groups: k holds more than half of one selected group's
//        members (at the group's ends, the clusters it leaves and joins);
//      - otherwise (particles, R's own clusters, anything of another run): more than half of
//        k's members are in M(f). A Cluster selection of R so selects exactly its clusters at
//        its own frame and, at other frames, the clusters made mostly of their molecules.
//  * The overlap of cluster k is |k ∩ M(f)| / |M(f)|: the fraction of the selection's molecules
//    at f that k holds (0 when M(f) is empty).
//  * The overlap of track T of R (trackOverlap()) is the fraction of the selection's
//    particleIds that are in T at one frame or more.
// Views shade by overlap where the selection is not of R (!Selection::isOfRun), which is how a
// selection made in one run shows in another; hover brushing marks the clusters holding any of
// M(f) (clustersHoldingAny()).

#include "model/ClusterRunId.h"
#include "model/Selection.h"
#include "model/data/ClusterRun.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace coalesce::model {

struct SelectionAtFrame {
    std::vector<std::int64_t> molecules;         // M(f), ascending
    std::vector<std::uint32_t> selectedClusters; // ascending cluster numbers
    std::vector<double> clusterOverlap;          // [k − 1] for each cluster k of f

    // The clusters (ascending) holding one of M(f) or more.
    std::vector<std::uint32_t> clustersHoldingAny() const;
};

// M at timestep `timestep` (see above); `selectionRun` is the run of selection.run, nullptr
// when there is none (or it is gone).
std::vector<std::int64_t> selectedMoleculesAt(const Selection& selection,
                                              const ClusterRun* selectionRun,
                                              std::int64_t timestep);

// The selection at frame `frame` of `run` (Workbench id `runId`). Every part is empty for a
// frame the run lacks; the overlaps are 0 for the empty selection.
SelectionAtFrame selectionAtFrame(const Selection& selection, const ClusterRun* selectionRun,
                                  ClusterRunId runId, const ClusterRun& run, std::size_t frame);

// Per track of `run` (by ID) the fraction of the selection's particleIds ever in it; all 0 for
// the empty selection. One pass over the clustered particles of every frame of the run, in
// slices of frames on all usable cores (bench/: about 0.1 s for 10^5 particles × 1000 frames
// on one core).
std::vector<double> trackOverlap(const Selection& selection, const ClusterRun& run);

} // namespace coalesce::model
