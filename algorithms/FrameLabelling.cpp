#include "algorithms/FrameLabelling.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>

namespace coalesce::algorithms {

namespace {

// Whether a search at `cutoff` finds few candidates per particle: on average at most two
// particles in a cube of the cut-off's edge. The cost of a search on such a (vapour-like) frame
// is walking its mostly empty cells, not testing pairs, so passes with a smaller cut-off are
// fed from the larger search (and drop its farther pairs) rather than walking the cells again.
bool sparseAt(const model::ParticleFrame& frame, double cutoff) {
    const double volume = frame.box.volume();
    const std::array<bool, 3> periodic = frame.box.periodicity();
    // Open boxes do not bound their particles: no density to judge by.
    if (!(volume > 0.0) || !(periodic[0] && periodic[1] && periodic[2]))
        return false;
    return double(frame.size()) / volume * cutoff * cutoff * cutoff <= 2.0;
}

// A pass rides along a larger search when the pairs it keeps are at least this share of the
// pairs it is handed, (its cut-off / the search's)³, on any frame. Dropping a handed pair is one
// comparison; its own search would test about 6 candidates (27 cells of the cut-off's edge
// against a sphere) per pair it keeps and sort the particles into cells again. A sweep of
// cut-offs (1.3 to 1.7: a share of 0.45 and more) thus needs one search per frame; on a dense
// frame labelling 27 geometric runs took 0.33 s that way against 0.54 s with a search per
// cut-off (bench/README.md, coalesce_bench_sweep).
constexpr double kMinShare = 0.25;

} // namespace

std::vector<model::ClusterLabels> labelWithEach(const model::ParticleFrame& frame,
                                                const model::ParticleTypes& types,
                                                std::span<const CriterionUse> uses,
                                                model::ProgressToken& progress,
                                                const std::string& source) {
    std::vector<std::unique_ptr<CriterionPass>> passes;
    for (const CriterionUse& use : uses)
        passes.push_back(use.criterion->begin(frame, types, *use.values, source));
    // Searches by cut-off, largest first: each pass rides along the smallest search so far
    // when that search's frame is sparse or the pass keeps enough of its pairs (kMinShare),
    // else starts a search of its own.
    std::vector<CriterionPass*> byCutoff;
    for (const auto& pass : passes)
        byCutoff.push_back(pass.get());
    std::stable_sort(byCutoff.begin(), byCutoff.end(),
                     [](CriterionPass* a, CriterionPass* b) { return a->cutoff() > b->cutoff(); });
    std::map<double, std::vector<CriterionPass*>, std::greater<>> searches;
    for (CriterionPass* pass : byCutoff) {
        if (!searches.empty()) {
            auto& [cutoff, group] = *std::prev(searches.end()); // the smallest so far
            const double share = std::pow(pass->cutoff() / cutoff, 3.0);
            if (sparseAt(frame, cutoff) || share >= kMinShare) {
                group.push_back(pass);
                continue;
            }
        }
        searches[pass->cutoff()].push_back(pass);
    }
    for (const auto& [cutoff, group] : searches) {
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
