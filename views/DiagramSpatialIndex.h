#pragma once
// Finds the evolution diagram's items (ARCHITECTURE.md §7) near a point or in a rectangle fast
// enough for hit tests and culling with 10^6 items: per frame column, each item's vertical
// extent in that column is kept in a hierarchy of bucket heights (a band reaching across
// thousands of lines lies in one or two tall buckets, a thin line in one or two short ones),
// so a query looks at a few buckets per level. Candidates only: callers test the exact shape.
// Built once (Builder), immutable afterwards and thread-safe to query. Units: diagram units.

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace coalesce::views {

class DiagramSpatialIndex {
public:
    class Builder {
    public:
        // `columns` frame columns; the extents added lie in [minY, maxY].
        Builder(std::size_t columns, double minY, double maxY);
        // Item `item` covers [lo, hi] in column `column` (< columns).
        void add(std::uint32_t item, std::size_t column, double lo, double hi);
        DiagramSpatialIndex build() &&;

    private:
        friend class DiagramSpatialIndex;
        struct Entry {
            std::uint32_t group; // level * columns + column
            std::uint32_t bucket;
            std::uint32_t item;
        };
        std::size_t columns_;
        double minY_;
        double baseHeight_;
        std::size_t levels_;
        std::vector<Entry> entries_;
    };

    DiagramSpatialIndex() = default;

    // Calls visit(item) for every item whose extent in one of the columns [firstColumn,
    // lastColumn] may overlap [lo, hi]; an item is visited once per column it was added in.
    template <typename Visit>
    void query(std::size_t firstColumn, std::size_t lastColumn, double lo, double hi,
               Visit&& visit) const {
        if (columns_ == 0 || lastColumn < firstColumn || hi < lo)
            return;
        lastColumn = std::min(lastColumn, columns_ - 1);
        for (std::size_t level = 0; level < levels_; ++level) {
            const auto [first, last] = bucketRange(level, lo, hi);
            for (std::size_t column = firstColumn; column <= lastColumn; ++column)
                for (const std::uint32_t item : itemsIn(level * columns_ + column, first, last))
                    visit(item);
        }
    }

private:
    // The buckets of `level` that [lo, hi] touches, clamped to the index's extent.
    std::pair<std::uint32_t, std::uint32_t> bucketRange(std::size_t level, double lo,
                                                        double hi) const;
    // The items of one (level, column) group in buckets [first, last].
    std::span<const std::uint32_t> itemsIn(std::size_t group, std::uint32_t first,
                                           std::uint32_t last) const;

    std::size_t columns_ = 0;
    double minY_ = 0.0;
    double baseHeight_ = 1.0;
    std::size_t levels_ = 0;
    std::vector<std::uint32_t> groupStart_; // per (level, column) group, into buckets_/items_
    std::vector<std::uint32_t> buckets_;    // ascending within a group
    std::vector<std::uint32_t> items_;
};

} // namespace coalesce::views
