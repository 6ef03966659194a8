#include "algorithms/FrameLabelling.h"

#include <map>

namespace coalesce::algorithms {

std::vector<model::ClusterLabels> labelWithEach(const model::ParticleFrame& frame,
                                                const model::ParticleTypes& types,
                                                std::span<const CriterionUse> uses,
                                                model::ProgressToken& progress,
                                                const std::string& source) {
    std::vector<std::unique_ptr<CriterionPass>> passes;
    // Passes by cut-off: equal cut-offs (bit for bit) share a search.
    std::map<double, std::vector<CriterionPass*>> byCutoff;
    for (const CriterionUse& use : uses) {
        passes.push_back(use.criterion->begin(frame, types, *use.values, source));
        byCutoff[passes.back()->cutoff()].push_back(passes.back().get());
    }
    for (const auto& [cutoff, group] : byCutoff) {
        const NeighbourGrid grid(frame.box, frame.positions, cutoff, source);
        const unsigned threads = grid.threadCount();
        for (CriterionPass* pass : group)
            pass->prepare(threads);
        grid.forEachPair(
            [&group](unsigned thread, std::span<const NeighbourPair> batch) {
                for (CriterionPass* pass : group)
                    pass->consume(thread, batch);
            },
            threads);
        progress.throwIfCancelled();
    }
    std::vector<model::ClusterLabels> labels;
    labels.reserve(passes.size());
    for (const auto& pass : passes)
        labels.push_back(pass->finish());
    return labels;
}

model::ClusterLabels ClusterCriterion::label(const model::ParticleFrame& frame,
                                             const model::ParticleTypes& types,
                                             const model::ParameterValues& values,
                                             model::ProgressToken& progress,
                                             const std::string& source) const {
    const CriterionUse use{this, &values};
    return std::move(labelWithEach(frame, types, {&use, 1}, progress, source).front());
}

} // namespace coalesce::algorithms
