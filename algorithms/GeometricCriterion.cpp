#include "algorithms/GeometricCriterion.h"

#include "algorithms/NeighbourGrid.h"
#include "algorithms/UnionFind.h"

#include <array>
#include <atomic>
#include <thread>

namespace coalesce::algorithms {

const std::vector<model::ParameterDescriptor>& GeometricCriterion::parameters() const {
    static const std::vector<model::ParameterDescriptor> declarations{
        cutoffParameter("Neighbour distance",
                        "Molecules closer than this (strictly) are neighbours; liquid neighbours "
                        "are linked."),
        {.key = "neighbours",
         .label = "Liquid neighbour count",
         .type = model::ParameterType::Int,
         .defaultValue = "4",
         .minimum = 1,
         .maximum = 1000,
         .unit = "molecules",
         .help = "A molecule with at least this many neighbours (any phase) is liquid.",
         .symbol = "n≥"},
        minSizeParameter(),
    };
    return declarations;
}

namespace {

// Which pairs link is known only once every count is: each worker keeps its pairs as two
// indices (a fifth of a NeighbourPair), cheaper than searching a second time.
class GeometricPass : public CriterionPass {
public:
    GeometricPass(std::size_t particles, double cutoff, std::uint32_t neighbours,
                  std::size_t minSize)
        : coordination_(particles, 0), cutoff_(cutoff), cutoff2_(cutoff * cutoff),
          neighbours_(neighbours), minSize_(minSize) {}

    double cutoff() const override { return cutoff_; }
    void prepare(unsigned threads) override { pairs_.resize(threads); }
    void consume(unsigned thread, std::span<const NeighbourPair> batch) override {
        for (const NeighbourPair& pair : batch) {
            if (!(pair.r2 < cutoff2_))
                continue;
            std::atomic_ref(coordination_[pair.i]).fetch_add(1, std::memory_order_relaxed);
            std::atomic_ref(coordination_[pair.j]).fetch_add(1, std::memory_order_relaxed);
            pairs_[thread].push_back({pair.i, pair.j});
        }
    }
    model::ClusterLabels finish() override {
        UnionFind components(coordination_.size());
        const auto link = [&](unsigned thread) {
            for (const auto& [i, j] : pairs_[thread])
                if (coordination_[i] >= neighbours_ && coordination_[j] >= neighbours_)
                    components.unite(i, j);
        };
        {
            std::vector<std::jthread> workers;
            for (unsigned t = 1; t < pairs_.size(); ++t)
                workers.emplace_back(link, t);
            link(0);
        }
        std::vector<std::uint32_t> component = components.representatives();
        for (std::size_t i = 0; i < component.size(); ++i)
            if (coordination_[i] < neighbours_)
                component[i] = model::ClusterLabels::kIneligible;
        return model::ClusterLabels(component, minSize_);
    }

private:
    std::vector<std::uint32_t> coordination_;
    std::vector<std::vector<std::array<std::uint32_t, 2>>> pairs_{1}; // per worker
    double cutoff_;
    double cutoff2_;
    std::uint32_t neighbours_;
    std::size_t minSize_;
};

} // namespace

std::unique_ptr<CriterionPass> GeometricCriterion::begin(const model::ParticleFrame& frame,
                                                         const model::ParticleTypes&,
                                                         const model::ParameterValues& values,
                                                         const std::string&) const {
    return std::make_unique<GeometricPass>(frame.size(), values.real("cutoff"),
                                           static_cast<std::uint32_t>(values.integer("neighbours")),
                                           static_cast<std::size_t>(values.integer("min_size")));
}

} // namespace coalesce::algorithms
