#include "algorithms/OverlapMatrix.h"

#include "model/data/Error.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace coalesce::algorithms {

namespace {

void checkLengths(std::size_t ids, std::size_t labels) {
    if (ids != labels)
        throw model::Error("cluster labels cover " + std::to_string(labels) +
                               " particles but the frame has " + std::to_string(ids),
                           model::ErrorContext::inFile({}, "id", std::to_string(ids)));
}

[[noreturn]] void throwDuplicate(std::int64_t id) {
    throw model::Error("particle ID " + std::to_string(id) + " appears twice in one frame",
                       model::ErrorContext::inFile({}, "id", std::to_string(id)));
}

bool strictlyAscending(std::span<const std::int64_t> ids) {
    return std::adjacent_find(ids.begin(), ids.end(), std::greater_equal<>()) == ids.end();
}

} // namespace

void OverlapMatrix::requireUniqueIds(std::span<const std::int64_t> ids) {
    if (strictlyAscending(ids))
        return;
    std::vector<std::int64_t> sorted(ids.begin(), ids.end());
    std::sort(sorted.begin(), sorted.end());
    const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeated != sorted.end())
        throwDuplicate(*repeated);
}

void OverlapMatrix::checkFrame(std::span<const std::int64_t> ids,
                               const model::ClusterLabels& labels) {
    checkLengths(ids.size(), labels.particleCount());
    requireUniqueIds(ids);
}

void OverlapMatrix::sortById(std::span<const std::int64_t> ids,
                             std::span<const std::uint32_t> labels, SortedLabels& out) {
    if (strictlyAscending(ids)) {
        out.ids.assign(ids.begin(), ids.end());
        out.labels.assign(labels.begin(), labels.end());
        return;
    }
    std::vector<std::uint32_t> order(ids.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
    out.ids.resize(ids.size());
    out.labels.resize(ids.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        out.ids[i] = ids[order[i]];
        out.labels[i] = labels[order[i]];
    }
}

OverlapMatrix::OverlapMatrix(std::span<const std::uint32_t> earlierLabels,
                             const model::ClusterLabels& later) {
    checkLengths(earlierLabels.size(), later.particleCount());
    const std::vector<std::uint32_t>& laterLabels = later.labels();
    std::vector<Pair> pairs;
    pairs.reserve(laterLabels.size());
    std::uint32_t earlierClusters = 0;
    for (std::size_t i = 0; i < laterLabels.size(); ++i) {
        if (earlierLabels[i] == 0 || laterLabels[i] == 0)
            continue;
        pairs.emplace_back(earlierLabels[i], laterLabels[i]);
        earlierClusters = std::max(earlierClusters, earlierLabels[i]);
    }
    countPairs(pairs, earlierClusters);
}

OverlapMatrix::OverlapMatrix(const SortedLabels& earlier, const SortedLabels& later) {
    std::vector<Pair> pairs;
    pairs.reserve(std::min(earlier.ids.size(), later.ids.size()));
    std::uint32_t earlierClusters = 0;
    for (std::size_t i = 0, j = 0; i < earlier.ids.size() && j < later.ids.size();) {
        if (earlier.ids[i] < later.ids[j]) {
            ++i;
        } else if (later.ids[j] < earlier.ids[i]) {
            ++j;
        } else {
            if (earlier.labels[i] != 0 && later.labels[j] != 0) {
                pairs.emplace_back(earlier.labels[i], later.labels[j]);
                earlierClusters = std::max(earlierClusters, earlier.labels[i]);
            }
            ++i;
            ++j;
        }
    }
    countPairs(pairs, earlierClusters);
}

// Buckets the later clusters by earlier cluster (a counting sort) and counts each bucket's few
// distinct later clusters: O(N + K), cheaper than hashing or sorting all N pairs.
void OverlapMatrix::countPairs(const std::vector<Pair>& pairs, std::uint32_t earlierClusters) {
    std::vector<std::uint32_t> bucketEnd(std::size_t(earlierClusters) + 1, 0);
    for (const Pair& pair : pairs)
        ++bucketEnd[pair.first];
    std::exclusive_scan(bucketEnd.begin(), bucketEnd.end(), bucketEnd.begin(), 0u);
    std::vector<std::uint32_t> laters(pairs.size());
    for (const Pair& pair : pairs)
        laters[bucketEnd[pair.first]++] = pair.second;
    // Each bucketEnd[e] now ends bucket e, which begins where bucket e - 1 ends.
    for (std::uint32_t earlier = 1; earlier <= earlierClusters; ++earlier) {
        const auto begin = laters.begin() + bucketEnd[earlier - 1];
        const auto end = laters.begin() + bucketEnd[earlier];
        std::sort(begin, end);
        for (auto run = begin; run != end;) {
            const auto next = std::find_if(run, end, [&](std::uint32_t l) { return l != *run; });
            entries_.push_back({earlier, *run, std::uint32_t(next - run)});
            run = next;
        }
    }
}

} // namespace coalesce::algorithms
