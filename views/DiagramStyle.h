#pragma once
// The evolution diagram's colours and sizes (ARCHITECTURE.md §7), in one place for the screen,
// the exports and the legend: lines near-black, selected ones red, flow-group bands in a colour
// of the pair of tracks they join (never red, which means "selected"), vapour exchange as thin
// warm and cool ticks, the time cursor blue. Constants and pure functions; thread-safe.

#include <QColor>
#include <cstddef>
#include <cstdint>

namespace coalesce::views {

struct DiagramStyle {
    static inline const QColor kBackground{255, 255, 255};
    static inline const QColor kLine{32, 33, 36};
    static inline const QColor kSelected{211, 47, 47};
    static inline const QColor kHover{255, 160, 0};
    // Molecules leaving a line for the vapour, and joining one from it.
    static inline const QColor kEvaporation{230, 120, 40};
    static inline const QColor kCondensation{40, 120, 200};
    // Merge and split dots, outlined in kLine.
    static inline const QColor kMark{255, 255, 255};
    static inline const QColor kTimeCursor{25, 118, 210};
    static inline const QColor kAxis{95, 99, 104};
    static inline const QColor kGrid{236, 238, 241};
    // Shading of lines whose clusters another run's selection shares.
    static inline const QColor kOverlap{229, 57, 53};

    // Opacity of a flow-group band: overlapping bands stay readable.
    static constexpr double kBandOpacity = 0.55;
    // A pick within this many pixels of an item hits it.
    static constexpr double kPickRadiusPixels = 4.0;

    // The colour of the bands between tracks `a` and `b` (either order: an exchange back and
    // forth is one colour). Hues skip ±35° around red.
    static QColor pairColour(std::uint32_t a, std::uint32_t b) {
        const std::uint64_t low = a < b ? a : b;
        const std::uint64_t high = a < b ? b : a;
        // SplitMix64 of the pair: neighbouring IDs get unrelated hues.
        std::uint64_t z = (low << 32 | high) + 0x9e3779b97f4a7c15ull;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        const int hue = 35 + int(z % 290);
        const int saturation = 150 + int((z >> 20) % 60);
        const int value = 170 + int((z >> 40) % 50);
        return QColor::fromHsv(hue, saturation, value);
    }
};

} // namespace coalesce::views
