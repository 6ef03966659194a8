// The diagram's spatial index: a query finds every item whose extent in a queried column
// overlaps the queried range, short and tall extents alike, and nothing in other columns;
// what it adds are only items sharing a bucket of their own size.
#include "views/DiagramSpatialIndex.h"

#include <gtest/gtest.h>
#include <random>
#include <set>

using coalesce::views::DiagramSpatialIndex;

namespace {

struct Extent {
    std::uint32_t item;
    std::size_t column;
    double lo, hi;
};

std::set<std::uint32_t> query(const DiagramSpatialIndex& index, std::size_t first, std::size_t last,
                              double lo, double hi) {
    std::set<std::uint32_t> found;
    index.query(first, last, lo, hi, [&](std::uint32_t item) { found.insert(item); });
    return found;
}

} // namespace

TEST(DiagramSpatialIndexTest, FindsShortAndTallExtentsInTheirColumns) {
    DiagramSpatialIndex::Builder builder(3, 0.0, 1000.0);
    builder.add(1, 0, 10.0, 11.0); // a thin line
    builder.add(2, 0, 5.0, 900.0); // a band across most of the diagram
    builder.add(3, 1, 10.0, 11.0); // the thin line's twin one column over
    builder.add(4, 2, 999.0, 1000.0);
    const DiagramSpatialIndex index = std::move(builder).build();
    EXPECT_EQ(query(index, 0, 0, 10.5, 10.5), (std::set<std::uint32_t>{1, 2}));
    EXPECT_EQ(query(index, 0, 0, 500.0, 501.0), (std::set<std::uint32_t>{2}));
    EXPECT_EQ(query(index, 1, 2, 0.0, 1000.0), (std::set<std::uint32_t>{3, 4}));
    // Far from the thin line; the band's bucket (as tall as the band) may still offer it.
    EXPECT_FALSE(query(index, 0, 0, 950.0, 960.0).contains(1));
    EXPECT_TRUE(query(index, 5, 9, 0.0, 1000.0).empty()); // past the last column
}

TEST(DiagramSpatialIndexTest, MissesNoOverlappingExtentOfManyRandomOnes) {
    std::mt19937 random(4);
    std::uniform_real_distribution<double> y(0.0, 1e5);
    std::exponential_distribution<double> span(1.0 / 50.0);
    std::vector<Extent> extents;
    DiagramSpatialIndex::Builder builder(20, 0.0, 1e5 + 1e4);
    for (std::uint32_t i = 0; i < 20000; ++i) {
        const double lo = y(random);
        const Extent e{i, random() % 20, lo, lo + (i % 50 == 0 ? 2e4 : span(random))};
        builder.add(e.item, e.column, e.lo, e.hi);
        extents.push_back(e);
    }
    const DiagramSpatialIndex index = std::move(builder).build();
    for (int q = 0; q < 200; ++q) {
        const std::size_t first = random() % 20, last = std::min<std::size_t>(19, first + q % 3);
        const double lo = y(random), hi = lo + (q % 2 ? 0.0 : span(random));
        const std::set<std::uint32_t> found = query(index, first, last, lo, hi);
        for (const Extent& e : extents) {
            const bool overlaps = e.column >= first && e.column <= last && e.hi >= lo && e.lo <= hi;
            ASSERT_TRUE(!overlaps || found.contains(e.item)) << "item " << e.item << " query " << q;
        }
    }
}
