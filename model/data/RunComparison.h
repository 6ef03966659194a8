#pragma once
// How alike two or more cluster runs of one trajectory cluster each frame (ARCHITECTURE.md §7):
// per frame of the first run whose timestep every run has, each run's cluster count and largest
// cluster, and per neighbouring pair of runs (first–second, second–third, …) the adjusted Rand
// index and the pairs of clusters sharing molecules. Made by algorithms/RunComparison; the
// comparison table and `coalesce compare` show it. Plain value, immutable once made.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace coalesce::model {

// A cluster of one run and a cluster of the next run with molecules in common.
struct ClusterMatch {
    std::uint32_t clusterA = 0;
    std::uint32_t clusterB = 0;
    std::uint64_t shared = 0; // |a ∩ b| > 0
    double jaccard = 0.0;     // |a ∩ b| / |a ∪ b|, in (0, 1]

    bool operator==(const ClusterMatch&) const = default;
};

struct FrameComparison {
    std::size_t frame = 0; // of the first run (= the trajectory's frame index)
    std::int64_t timestep = 0;
    std::vector<std::uint64_t> clusters;   // per run: clusters (vapour not counted)
    std::vector<std::uint64_t> largest;    // per run: particles of its largest cluster, 0 if none
    std::vector<double> adjustedRandIndex; // per neighbouring pair k, k + 1
    std::vector<std::vector<ClusterMatch>> matches; // per pair, ascending (clusterA, clusterB)
};

struct RunComparison {
    std::vector<std::string> runNames;   // as compared, top to bottom
    std::vector<FrameComparison> frames; // ascending frame

    std::size_t pairCount() const { return runNames.size() < 2 ? 0 : runNames.size() - 1; }
    // The row of frame `frame`, or nullptr when the comparison has none.
    const FrameComparison* ofFrame(std::size_t frame) const;
};

} // namespace coalesce::model
