#pragma once
// Per-cluster geometry of one frame (ClusterProperties) from its particles and cluster labels.
// Pure and stateless: compute() may run on several threads at once.
//
// Unwrapping: a cluster whose members, placed by minimum image relative to its first member,
// span less than the box minus two link lengths along every periodic axis is unwrapped by
// exactly that placement (a connected cluster reaching more than half a box away would span
// nearly the whole box). Any other cluster is unwrapped by a graph walk over its members'
// links, the neighbour pairs closer than `linkCutoff` within the cluster, each member placed
// at its neighbour's position plus their minimum-image separation; this stays right for
// clusters longer than half the box (chains, slabs). Limits: a cluster that percolates through a
// periodic box (connected to its own image) has no unique unwrapping and gets the one the walk
// finds; members not reachable through links shorter than `linkCutoff` (criteria that bond farther,
// e.g. Hill) start a new walk placed by minimum image relative to the centre of mass of the members
// placed so far. ClusterRecord::spanningAxes flags the clusters connected to their own image: the
// walk meets a member again, through links shorter than `linkCutoff`, shifted along an axis.

#include "model/data/ClusterLabels.h"
#include "model/data/ClusterProperties.h"
#include "model/data/ParticleFrame.h"
#include "model/data/ParticleTypes.h"

#include <string>

namespace coalesce::algorithms {

class ClusterPropertiesCalculator {
public:
    // Masses come from `types`, looked up by the frame's type names. `source` names the
    // trajectory in errors. Throws Error when the labels do not belong to the frame, a
    // type is missing from `types` or has no positive finite mass, `linkCutoff` is not
    // positive and finite, or the neighbour search rejects the cut-off or a position.
    static model::ClusterProperties compute(const model::ParticleFrame& frame,
                                            const model::ParticleTypes& types,
                                            const model::ClusterLabels& labels, double linkCutoff,
                                            const std::string& source);
};

} // namespace coalesce::algorithms
