#pragma once
// ten Wolde–Frenkel geometric criterion: a molecule is liquid when at least `neighbours`
// molecules lie closer than `cutoff`; liquid molecules closer than `cutoff` are linked and
// vapour molecules get no cluster (label 0). Stateless, thread-safe.

#include "algorithms/ClusterCriterion.h"

namespace coalesce::algorithms {

class GeometricCriterion : public ClusterCriterion {
public:
    std::string_view kind() const override { return "geometric"; }
    std::string_view title() const override { return "Geometric (ten Wolde-Frenkel)"; }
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
