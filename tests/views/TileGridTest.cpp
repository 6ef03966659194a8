#include "views/render/TileGrid.h"

#include <gtest/gtest.h>
#include <stdexcept>
#include <vector>

using coalesce::views::PixelRect;
using coalesce::views::render::grownWithin;
using coalesce::views::render::tileGrid;

namespace {

// How often each pixel of width × height is covered by the tiles.
std::vector<int> coverage(const std::vector<PixelRect>& tiles, int width, int height) {
    std::vector<int> count(std::size_t(width) * height, 0);
    for (const PixelRect& t : tiles)
        for (int y = t.y; y < t.y + t.height; ++y)
            for (int x = t.x; x < t.x + t.width; ++x)
                if (x >= 0 && y >= 0 && x < width && y < height)
                    ++count[std::size_t(y) * width + x];
    return count;
}

} // namespace

TEST(TileGrid, AnImageThatFitsIsOneTile) {
    EXPECT_EQ(tileGrid(300, 200, 4096), (std::vector<PixelRect>{{0, 0, 300, 200}}));
}

TEST(TileGrid, TilesCoverEveryPixelOnceWithNarrowerOnesAtTheEdges) {
    const std::vector<PixelRect> tiles = tileGrid(330, 250, 64);
    ASSERT_EQ(tiles.size(), 6u * 4u);
    EXPECT_EQ(tiles.front(), (PixelRect{0, 0, 64, 64}));
    EXPECT_EQ(tiles[5], (PixelRect{320, 0, 10, 64})); // end of the first row
    EXPECT_EQ(tiles.back(), (PixelRect{320, 192, 10, 58}));
    for (const int c : coverage(tiles, 330, 250))
        ASSERT_EQ(c, 1);
}

TEST(TileGrid, AnOddTileSideIsRoundedDownSoTilesStartOnEvenPixels) {
    const std::vector<PixelRect> tiles = tileGrid(100, 50, 33);
    for (const PixelRect& t : tiles) {
        EXPECT_EQ(t.x % 2, 0);
        EXPECT_EQ(t.y % 2, 0);
        EXPECT_LE(t.width, 32);
    }
    for (const int c : coverage(tiles, 100, 50))
        ASSERT_EQ(c, 1);
}

TEST(TileGrid, AGrownTileTakesTheMarginWhereTheImageHasIt) {
    EXPECT_EQ(grownWithin({64, 64, 64, 64}, 32, 330, 250), (PixelRect{32, 32, 128, 128}));
    EXPECT_EQ(grownWithin({0, 0, 64, 64}, 32, 330, 250), (PixelRect{0, 0, 96, 96}));
    EXPECT_EQ(grownWithin({320, 192, 10, 58}, 32, 330, 250), (PixelRect{288, 160, 42, 90}));
    EXPECT_EQ(grownWithin({0, 0, 300, 200}, 32, 300, 200), (PixelRect{0, 0, 300, 200}));
    EXPECT_EQ(grownWithin({10, 20, 30, 40}, 0, 300, 200), (PixelRect{10, 20, 30, 40}));
}

TEST(TileGrid, SizesBelowOneAreRefused) {
    EXPECT_THROW(tileGrid(0, 10, 64), std::invalid_argument);
    EXPECT_THROW(tileGrid(10, 10, 1), std::invalid_argument);
}
