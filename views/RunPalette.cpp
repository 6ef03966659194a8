#include "views/RunPalette.h"

#include <array>

namespace coalesce::views {

QColor runColour(std::size_t index) {
    // Okabe & Ito (2008) without its black and yellow: black reads as an axis, yellow vanishes
    // on white.
    static const std::array<QColor, 6> kColours{QColor(0, 114, 178),  QColor(213, 94, 0),
                                                QColor(0, 158, 115),  QColor(204, 121, 167),
                                                QColor(86, 180, 233), QColor(230, 159, 0)};
    return kColours[index % kColours.size()];
}

} // namespace coalesce::views
