#include "algorithms/GeometricCriterion.h"

#include "algorithms/NeighbourGrid.h"
#include "algorithms/UnionFind.h"

#include <array>
#include <atomic>
#include <thread>

namespace coalesce::algorithms {

const std::vector<model::ParameterDescriptor>& GeometricCriterion::parameters() const {
    static const std::vector<model::ParameterDescriptor> declarations{
        {"cutoff", "Neighbour distance", model::ParameterType::Double, "1.5", 0.0,
         std::numeric_limits<double>::infinity(), false, "length",
         "Molecules closer than this (strictly) are neighbours; liquid neighbours are linked.",
         "d="},
        {"neighbours", "Liquid neighbour count", model::ParameterType::Int, "4", 1, 1000, true,
         "molecules", "A molecule with at least this many neighbours (any phase) is liquid.", "n≥"},
        minSizeParameter(),
    };
    return declarations;
}

model::ClusterLabels GeometricCriterion::label(const model::ParticleFrame& frame,
                                               const model::ParticleTypes&,
                                               const model::ParameterValues& values,
                                               model::ProgressToken& progress,
                                               const std::string& source) const {
    const NeighbourGrid grid(frame.box, frame.positions, values.real("cutoff"), source);
    const unsigned threads = grid.threadCount();
    // Which pairs link is known only once every count is: each worker keeps its pairs as
    // two indices (a fifth of a NeighbourPair), cheaper than searching a second time.
    std::vector<std::uint32_t> coordination(frame.size(), 0);
    std::vector<std::vector<std::array<std::uint32_t, 2>>> pairs(threads);
    grid.forEachPair(
        [&](unsigned thread, std::span<const NeighbourPair> batch) {
            for (const NeighbourPair& pair : batch) {
                std::atomic_ref(coordination[pair.i]).fetch_add(1, std::memory_order_relaxed);
                std::atomic_ref(coordination[pair.j]).fetch_add(1, std::memory_order_relaxed);
                pairs[thread].push_back({pair.i, pair.j});
            }
        },
        threads);
    progress.throwIfCancelled();
    const auto minimum = static_cast<std::uint32_t>(values.integer("neighbours"));
    UnionFind components(frame.size());
    const auto link = [&](unsigned thread) {
        for (const auto& [i, j] : pairs[thread])
            if (coordination[i] >= minimum && coordination[j] >= minimum)
                components.unite(i, j);
    };
    {
        std::vector<std::jthread> workers;
        for (unsigned t = 1; t < threads; ++t)
            workers.emplace_back(link, t);
        link(0);
    }
    std::vector<std::uint32_t> component = components.representatives();
    for (std::size_t i = 0; i < component.size(); ++i)
        if (coordination[i] < minimum)
            component[i] = model::ClusterLabels::kIneligible;
    return model::ClusterLabels(component, static_cast<std::size_t>(values.integer("min_size")));
}

} // namespace coalesce::algorithms
