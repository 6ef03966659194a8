#include "algorithms/DistanceCriterion.h"

#include "algorithms/NeighbourGrid.h"
#include "algorithms/UnionFind.h"

namespace coalesce::algorithms {

const std::vector<model::ParameterDescriptor>& DistanceCriterion::parameters() const {
    static const std::vector<model::ParameterDescriptor> declarations{
        {"cutoff", "Link distance", model::ParameterType::Double, "1.5", 0.0,
         std::numeric_limits<double>::infinity(), false, "length",
         "Molecules closer than this (strictly) belong to the same cluster.", "d="},
        minSizeParameter(),
    };
    return declarations;
}

model::ClusterLabels DistanceCriterion::label(const model::ParticleFrame& frame,
                                              const model::ParticleTypes&,
                                              const model::ParameterValues& values,
                                              model::ProgressToken& progress,
                                              const std::string& source) const {
    UnionFind components(frame.size());
    forEachNeighbourPair(frame, values.real("cutoff"), progress, source,
                         [&](unsigned, std::span<const NeighbourPair> batch) {
                             for (const NeighbourPair& pair : batch)
                                 components.unite(pair.i, pair.j);
                         });
    return model::ClusterLabels(components.representatives(),
                                static_cast<std::size_t>(values.integer("min_size")));
}

} // namespace coalesce::algorithms
