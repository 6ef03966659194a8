#include "views/DiagramSpatialIndex.h"

#include <cmath>

namespace coalesce::views {
namespace {

// Finer buckets than this many per diagram height only add levels.
constexpr double kFinestBuckets = double(1 << 22);
// The finest bucket is never thinner than a quarter of a one-particle line.
constexpr double kFinestHeight = 0.25;

std::uint32_t bucketOf(double y, double minY, double height) {
    return std::uint32_t(std::max(0.0, std::floor((y - minY) / height)));
}

} // namespace

DiagramSpatialIndex::Builder::Builder(std::size_t columns, double minY, double maxY)
    : columns_(columns), minY_(minY) {
    const double range = std::max(maxY - minY, kFinestHeight);
    baseHeight_ = std::max(range / kFinestBuckets, kFinestHeight);
    // The top level's single bucket holds the whole range.
    levels_ = std::size_t(std::ceil(std::log2(range / baseHeight_))) + 1;
}

void DiagramSpatialIndex::Builder::add(std::uint32_t item, std::size_t column, double lo,
                                       double hi) {
    // The lowest level whose buckets are at least as tall as the extent: it lies in one or two.
    const double span = std::max(hi - lo, 0.0);
    std::size_t level =
        span <= baseHeight_ ? 0 : std::size_t(std::ceil(std::log2(span / baseHeight_)));
    level = std::min(level, levels_ - 1);
    const double height = std::ldexp(baseHeight_, int(level));
    const auto group = std::uint32_t(level * columns_ + column);
    const std::uint32_t first = bucketOf(lo, minY_, height);
    const std::uint32_t last = bucketOf(hi, minY_, height);
    for (std::uint32_t bucket = first; bucket <= last; ++bucket)
        entries_.push_back({group, bucket, item});
}

DiagramSpatialIndex DiagramSpatialIndex::Builder::build() && {
    DiagramSpatialIndex index;
    index.columns_ = columns_;
    index.minY_ = minY_;
    index.baseHeight_ = baseHeight_;
    index.levels_ = levels_;
    // Counting sort by group, then by bucket within each group.
    const std::size_t groups = levels_ * columns_;
    index.groupStart_.assign(groups + 1, 0);
    for (const Entry& entry : entries_)
        ++index.groupStart_[entry.group + 1];
    for (std::size_t g = 0; g < groups; ++g)
        index.groupStart_[g + 1] += index.groupStart_[g];
    std::vector<Entry> sorted(entries_.size());
    std::vector<std::uint32_t> next(index.groupStart_.begin(), index.groupStart_.end() - 1);
    for (const Entry& entry : entries_)
        sorted[next[entry.group]++] = entry;
    entries_ = {};
    for (std::size_t g = 0; g < groups; ++g)
        std::sort(sorted.begin() + index.groupStart_[g], sorted.begin() + index.groupStart_[g + 1],
                  [](const Entry& a, const Entry& b) { return a.bucket < b.bucket; });
    index.buckets_.resize(sorted.size());
    index.items_.resize(sorted.size());
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        index.buckets_[i] = sorted[i].bucket;
        index.items_[i] = sorted[i].item;
    }
    return index;
}

std::pair<std::uint32_t, std::uint32_t>
DiagramSpatialIndex::bucketRange(std::size_t level, double lo, double hi) const {
    const double height = std::ldexp(baseHeight_, int(level));
    return {bucketOf(lo, minY_, height), bucketOf(hi, minY_, height)};
}

std::span<const std::uint32_t> DiagramSpatialIndex::itemsIn(std::size_t group, std::uint32_t first,
                                                            std::uint32_t last) const {
    const auto begin = buckets_.begin() + groupStart_[group];
    const auto end = buckets_.begin() + groupStart_[group + 1];
    const auto from = std::lower_bound(begin, end, first);
    const auto to = std::upper_bound(from, end, last);
    return std::span(items_).subspan(std::size_t(from - buckets_.begin()), std::size_t(to - from));
}

} // namespace coalesce::views
