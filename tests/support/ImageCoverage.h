#pragma once
// Test helper: how much of a rendered image shows particles rather than the background.

#include <QImage>

namespace coalesce::tests {

// Pixels of the middle third that differ from the background, read near the bottom-left
// corner (where neither particles nor the legend lie).
inline int coveredInTheMiddle(const QImage& image) {
    const QRgb background = image.pixel(1, image.height() - 2);
    int covered = 0;
    for (int y = image.height() / 3; y < 2 * image.height() / 3; ++y)
        for (int x = image.width() / 3; x < 2 * image.width() / 3; ++x)
            covered += image.pixel(x, y) != background;
    return covered;
}

} // namespace coalesce::tests
