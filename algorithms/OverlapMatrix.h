#pragma once
// The sparse overlap counts between the clusters of two consecutive frames: how many particles
// (joined by particle ID) cluster a of the earlier frame shares with cluster b of the later.
// Immutable value; thread-safe to share.

#include "model/data/ClusterLabels.h"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace coalesce::algorithms {

class OverlapMatrix {
public:
    struct Entry {
        std::uint32_t earlier = 0; // cluster number in the earlier frame (1-based)
        std::uint32_t later = 0;   // cluster number in the later frame (1-based)
        std::uint32_t count = 0;   // shared particles, > 0

        bool operator==(const Entry&) const = default;
    };

    // One frame's particles ascending by ID with their cluster numbers (0 = none): the form
    // two frames with different particle sets or orders are joined in, by one merge, O(N).
    struct SortedLabels {
        std::vector<std::int64_t> ids;
        std::vector<std::uint32_t> labels;
    };

    // Fills `out` (reusing its storage) from a frame given in any order, whose IDs are unique
    // and as many as its labels (checkFrame).
    static void sortById(std::span<const std::int64_t> ids, std::span<const std::uint32_t> labels,
                         SortedLabels& out);

    // Throws model::Error naming the first repeated ID, if any. O(N) for ascending IDs (the
    // usual case), else O(N log N).
    static void requireUniqueIds(std::span<const std::int64_t> ids);
    // Throws model::Error when `ids` and `labels` disagree in length or an ID repeats.
    static void checkFrame(std::span<const std::int64_t> ids, const model::ClusterLabels& labels);

    // Overlaps of two frames holding the same particles in the same order: earlierLabels[i]
    // and later.label(i) label one particle. O(N + K). Throws model::Error when `later` covers
    // another number of particles.
    OverlapMatrix(std::span<const std::uint32_t> earlierLabels, const model::ClusterLabels& later);

    // Overlaps of two frames joined by ID; particles present in only one of them count
    // towards no entry. O(N + K).
    OverlapMatrix(const SortedLabels& earlier, const SortedLabels& later);

    // Sorted by (earlier, later); one entry per pair sharing at least one particle.
    const std::vector<Entry>& entries() const { return entries_; }

private:
    using Pair = std::pair<std::uint32_t, std::uint32_t>; // (earlier, later), both non-zero
    void countPairs(const std::vector<Pair>& pairs, std::uint32_t earlierClusters);

    std::vector<Entry> entries_;
};

} // namespace coalesce::algorithms
