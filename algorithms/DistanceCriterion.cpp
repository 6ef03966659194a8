#include "algorithms/DistanceCriterion.h"

#include "algorithms/NeighbourGrid.h"
#include "algorithms/UnionFind.h"

namespace coalesce::algorithms {

const std::vector<model::ParameterDescriptor>& DistanceCriterion::parameters() const {
    static const std::vector<model::ParameterDescriptor> declarations{
        cutoffParameter("Link distance",
                        "Molecules closer than this (strictly) belong to the same cluster."),
        minSizeParameter(),
    };
    return declarations;
}

namespace {

class DistancePass : public CriterionPass {
public:
    DistancePass(std::size_t particles, double cutoff, std::size_t minSize)
        : components_(particles), cutoff_(cutoff), cutoff2_(cutoff * cutoff), minSize_(minSize) {}

    double cutoff() const override { return cutoff_; }
    void consume(unsigned, std::span<const NeighbourPair> batch) override {
        for (const NeighbourPair& pair : batch)
            if (pair.r2 < cutoff2_)
                components_.unite(pair.i, pair.j);
    }
    model::ClusterLabels finish() override {
        return model::ClusterLabels(components_.representatives(), minSize_);
    }

private:
    UnionFind components_;
    double cutoff_;
    double cutoff2_;
    std::size_t minSize_;
};

} // namespace

std::unique_ptr<CriterionPass> DistanceCriterion::begin(const model::ParticleFrame& frame,
                                                        const model::ParticleTypes&,
                                                        const model::ParameterValues& values,
                                                        const std::string&) const {
    return std::make_unique<DistancePass>(frame.size(), values.real("cutoff"),
                                          static_cast<std::size_t>(values.integer("min_size")));
}

} // namespace coalesce::algorithms
