#pragma once
// Stillinger's distance criterion: molecules closer than `cutoff` (strictly) are linked;
// clusters are the connected components. Stateless, thread-safe.

#include "algorithms/ClusterCriterion.h"

namespace coalesce::algorithms {

class DistanceCriterion : public ClusterCriterion {
public:
    std::string_view kind() const override { return "distance"; }
    std::string_view title() const override { return "Distance (Stillinger)"; }
    const std::vector<model::ParameterDescriptor>& parameters() const override;
    std::unique_ptr<CriterionPass> begin(const model::ParticleFrame& frame,
                                         const model::ParticleTypes& types,
                                         const model::ParameterValues& values,
                                         const std::string& source) const override;
    double linkRange(const model::ParameterValues& values) const override {
        return values.real("cutoff");
    }
};

} // namespace coalesce::algorithms
