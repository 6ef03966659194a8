#include "algorithms/PartitionComparison.h"

#include "model/data/Error.h"

#include <algorithm>
#include <functional>
#include <string>

namespace coalesce::algorithms {
namespace {

// Pairs among n things: C(n, 2).
double pairs(std::uint64_t n) {
    return n < 2 ? 0.0 : double(n) * double(n - 1) / 2.0;
}

void checkFrame(const LabelledFrame& frame, const char* name) {
    if (frame.ids.size() != frame.labels.size())
        throw model::Error(std::string("partition ") + name + " has " +
                           std::to_string(frame.ids.size()) + " IDs but " +
                           std::to_string(frame.labels.size()) + " labels");
    if (std::adjacent_find(frame.ids.begin(), frame.ids.end(), std::greater_equal<>()) !=
        frame.ids.end())
        throw model::Error(std::string("partition ") + name + "'s IDs are not strictly ascending");
}

// sizes[k] is the number of particles labelled k (k ≥ 1; sizes[0] unused).
std::vector<std::uint64_t> clusterSizes(std::span<const std::uint32_t> labels) {
    const std::uint32_t highest = labels.empty() ? 0 : *std::ranges::max_element(labels);
    std::vector<std::uint64_t> sizes(std::size_t(highest) + 1, 0);
    for (const std::uint32_t label : labels)
        ++sizes[label];
    sizes[0] = 0;
    return sizes;
}

// The clusters' count and largest size, and Σ C(size, 2) (vapour singletons add nothing).
struct SizeSummary {
    std::uint64_t clusters = 0;
    std::uint64_t largest = 0;
    double pairSum = 0.0;
};

SizeSummary summarise(const std::vector<std::uint64_t>& sizes) {
    SizeSummary summary;
    for (const std::uint64_t size : sizes)
        if (size > 0) {
            ++summary.clusters;
            summary.largest = std::max(summary.largest, size);
            summary.pairSum += pairs(size);
        }
    return summary;
}

} // namespace

PartitionComparison comparePartitions(const LabelledFrame& a, const LabelledFrame& b) {
    checkFrame(a, "A");
    checkFrame(b, "B");
    // The particles both runs put in clusters, as (label A, label B) keys: the non-zero cells
    // of the contingency table. Every other cell holds one particle (a vapour singleton on at
    // least one side) and so no pair.
    std::vector<std::uint64_t> cells;
    std::uint64_t particles = 0;
    std::size_t i = 0, j = 0;
    while (i < a.ids.size() || j < b.ids.size()) {
        ++particles;
        if (j == b.ids.size() || (i < a.ids.size() && a.ids[i] < b.ids[j]))
            ++i;
        else if (i == a.ids.size() || b.ids[j] < a.ids[i])
            ++j;
        else {
            if (a.labels[i] != 0 && b.labels[j] != 0)
                cells.push_back(std::uint64_t(a.labels[i]) << 32 | b.labels[j]);
            ++i;
            ++j;
        }
    }
    std::ranges::sort(cells);

    const std::vector<std::uint64_t> sizesA = clusterSizes(a.labels);
    const std::vector<std::uint64_t> sizesB = clusterSizes(b.labels);
    PartitionComparison result;
    double index = 0.0; // Σ C(n_ij, 2)
    for (std::size_t first = 0; first < cells.size();) {
        std::size_t last = first;
        while (last < cells.size() && cells[last] == cells[first])
            ++last;
        ClusterMatch match;
        match.clusterA = std::uint32_t(cells[first] >> 32);
        match.clusterB = std::uint32_t(cells[first]);
        match.shared = last - first;
        match.jaccard = double(match.shared) /
                        double(sizesA[match.clusterA] + sizesB[match.clusterB] - match.shared);
        index += pairs(match.shared);
        result.matches.push_back(match);
        first = last;
    }

    const SizeSummary summaryA = summarise(sizesA);
    const SizeSummary summaryB = summarise(sizesB);
    result.particles = particles;
    result.clustersA = summaryA.clusters;
    result.clustersB = summaryB.clusters;
    result.largestA = summaryA.largest;
    result.largestB = summaryB.largest;
    const double total = pairs(particles);
    // max = expected only when both sums are 0 (all singletons) or both are all pairs (one
    // cluster): then the partitions are the same. Decided on the sums, which are exact
    // integers in double up to 2^53, not on a difference of rounded quotients.
    const bool degenerate =
        total == 0.0 || (summaryA.pairSum == summaryB.pairSum &&
                         (summaryA.pairSum == 0.0 || summaryA.pairSum == total));
    if (!degenerate) {
        const double expected = summaryA.pairSum * summaryB.pairSum / total;
        const double maximum = (summaryA.pairSum + summaryB.pairSum) / 2.0;
        result.adjustedRandIndex = (index - expected) / (maximum - expected);
    }
    return result;
}

} // namespace coalesce::algorithms
