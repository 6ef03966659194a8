#pragma once
// Hill's energy criterion: i and j are linked when r_ij < rc σ_ij and
// U_LJ(r_ij) + ½ μ_ij |v_i − v_j|² < 0, μ_ij = m_i m_j / (m_i + m_j); per-type ε, σ mixed by
// Lorentz–Berthelot, optionally shifted to 0 at the cut-off. Stateless, thread-safe.

#include "algorithms/ClusterCriterion.h"

#include <algorithm>

namespace coalesce::algorithms {

class EnergyCriterion : public ClusterCriterion {
public:
    std::string_view kind() const override { return "hill"; }
    std::string_view title() const override { return "Energy (Hill)"; }
    const std::vector<model::ParameterDescriptor>& parameters() const override;
    std::unique_ptr<CriterionPass> begin(const model::ParticleFrame& frame,
                                         const model::ParticleTypes& types,
                                         const model::ParameterValues& values,
                                         const std::string& source) const override;
    // ε, σ and the masses are per atom type; molecule centres have no such potential.
    bool supportsMolecules() const override { return false; }
    // Pairs interact up to rc σ_ij, and σ_ij never exceeds the largest σ.
    double linkRange(const model::ParameterValues& values) const override {
        const std::vector<double>& sigma = values.perType("sigma");
        const double largest = sigma.empty() ? 1.0 : *std::max_element(sigma.begin(), sigma.end());
        return values.real("rc") * largest;
    }
};

} // namespace coalesce::algorithms
