#pragma once
// Test helper: whether a pixel of a lit glyph shows a given colour. A lit sphere's, ellipsoid's
// or arrow's pixel is its colour scaled by the lighting plus a white highlight:
// p ≈ s·colour + w·(1, 1, 1) with plausible s and w, which only a colour of that hue fits.

#include <QColor>
#include <QString>
#include <algorithm>
#include <glm/glm.hpp>

namespace coalesce::tests {

inline glm::vec3 rgbOf(QRgb pixel) {
    return glm::vec3(qRed(pixel), qGreen(pixel), qBlue(pixel)) / 255.0f;
}

inline bool showsColour(QRgb pixel, const glm::vec3& colour) {
    const glm::dvec3 p = rgbOf(pixel), c = colour, one(1.0);
    // Least squares for s and w: the 2×2 normal equations.
    const double cc = glm::dot(c, c), c1 = glm::dot(c, one), pc = glm::dot(p, c),
                 p1 = glm::dot(p, one);
    const double det = cc * 3.0 - c1 * c1;
    const double s = (pc * 3.0 - c1 * p1) / det, w = (cc * p1 - c1 * pc) / det;
    const glm::dvec3 off = glm::abs(p - s * c - w * one);
    return s > 0.5 && s < 1.3 && w > -0.05 && w < 0.35 && std::max({off.r, off.g, off.b}) < 0.04;
}

// "rgb(r, g, b)", for failure messages.
inline QString describePixel(QRgb pixel) {
    return QStringLiteral("rgb(%1, %2, %3)").arg(qRed(pixel)).arg(qGreen(pixel)).arg(qBlue(pixel));
}

} // namespace coalesce::tests
