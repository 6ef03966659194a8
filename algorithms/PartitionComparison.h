#pragma once
// How alike two runs cluster one frame (ARCHITECTURE.md §6): over the union of both frames'
// particle IDs, with every vapour particle (label 0, or missing from a frame) its own
// singleton cluster, the adjusted Rand index of Hubert & Arabie and every pair of clusters
// that share particles with their Jaccard overlap. Pure functions on values; thread-safe.

#include "model/data/RunComparison.h"

#include <cstdint>
#include <span>
#include <vector>

namespace coalesce::algorithms {

// One frame of one run: particle IDs strictly ascending, labels[i] the cluster of ids[i]
// (0 = vapour, clusters numbered from 1 in any order, gaps allowed).
struct LabelledFrame {
    std::span<const std::int64_t> ids;
    std::span<const std::uint32_t> labels;
};

// A cluster of A and a cluster of B with molecules in common.
using model::ClusterMatch;

struct PartitionComparison {
    std::uint64_t particles = 0; // the union of both frames' IDs
    std::uint64_t clustersA = 0; // non-vapour clusters of A (singletons of vapour not counted)
    std::uint64_t clustersB = 0;
    std::uint64_t largestA = 0; // particles of A's largest cluster; 0 without clusters
    std::uint64_t largestB = 0;
    // (index − expected) / (max − expected) over pair counts. Where max = expected the two
    // partitions are necessarily identical (both all singletons, both one cluster, or fewer
    // than two particles): the index is then 1. In [−1, 1]; 1 exactly for identical partitions.
    double adjustedRandIndex = 1.0;
    // Every pair of non-vapour clusters sharing particles, ascending by (clusterA, clusterB).
    std::vector<ClusterMatch> matches;
};

// O(N log N) in the union's size N (a sort of the shared pairs). Throws model::Error when a
// frame's ids and labels differ in length or its IDs are not strictly ascending.
PartitionComparison comparePartitions(const LabelledFrame& a, const LabelledFrame& b);

} // namespace coalesce::algorithms
