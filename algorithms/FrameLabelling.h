#pragma once
// Labels one frame with several criteria at once: passes whose neighbour cut-offs are equal or
// close (a sweep of cut-offs) are fed from one search at the largest of them, each dropping the
// farther pairs; on a vapour-like (sparse) frame, where the search is most of a criterion's
// cost, every pass is fed from the largest search. Pure computation; thread-safe for different
// frames.

#include "algorithms/ClusterCriterion.h"

#include <span>
#include <vector>

namespace coalesce::algorithms {

struct CriterionUse {
    const ClusterCriterion* criterion = nullptr;
    const model::ParameterValues* values = nullptr;
};

// The labels of `frame` by each use, in the order given; identical to labelling with each
// criterion alone. Throws Error (naming `source`) or Cancelled.
std::vector<model::ClusterLabels> labelWithEach(const model::ParticleFrame& frame,
                                                const model::ParticleTypes& types,
                                                std::span<const CriterionUse> uses,
                                                model::ProgressToken& progress,
                                                const std::string& source);

} // namespace coalesce::algorithms
