#include "views/render/CatmullRom.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views::render {
namespace {

// Knot step between two control points; coincident points get a tiny step so the
// evaluation never divides by zero (the segment then stays at that point).
float knotStep(const glm::vec3& a, const glm::vec3& b) {
    return std::max(std::sqrt(glm::length(b - a)), 1e-6f);
}

glm::vec3 lerpAt(const glm::vec3& a, const glm::vec3& b, float ta, float tb, float t) {
    return ((tb - t) * a + (t - ta) * b) / (tb - ta);
}

// The point at fraction s of the segment p1 → p2.
glm::vec3 evaluate(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                   const glm::vec3& p3, float s) {
    const float t0 = 0.0f, t1 = t0 + knotStep(p0, p1), t2 = t1 + knotStep(p1, p2),
                t3 = t2 + knotStep(p2, p3);
    const float t = t1 + s * (t2 - t1);
    const glm::vec3 a1 = lerpAt(p0, p1, t0, t1, t), a2 = lerpAt(p1, p2, t1, t2, t),
                    a3 = lerpAt(p2, p3, t2, t3, t);
    const glm::vec3 b1 = lerpAt(a1, a2, t0, t2, t), b2 = lerpAt(a2, a3, t1, t3, t);
    return lerpAt(b1, b2, t1, t2, t);
}

} // namespace

std::vector<CurveSample> sampleCentripetalCatmullRom(std::span<const glm::vec3> points,
                                                     int samplesPerSegment) {
    std::vector<CurveSample> samples;
    if (points.empty())
        return samples;
    const std::size_t n = points.size();
    const int perSegment = std::max(samplesPerSegment, 1);
    samples.reserve((n - 1) * std::size_t(perSegment) + 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const glm::vec3& p1 = points[i];
        const glm::vec3& p2 = points[i + 1];
        const glm::vec3 p0 = i > 0 ? points[i - 1] : 2.0f * p1 - p2;
        const glm::vec3 p3 = i + 2 < n ? points[i + 2] : 2.0f * p2 - p1;
        for (int k = 0; k < perSegment; ++k) {
            const float s = float(k) / float(perSegment);
            samples.push_back({k == 0 ? p1 : evaluate(p0, p1, p2, p3, s), i, s});
        }
    }
    samples.push_back({points[n - 1], n > 1 ? n - 2 : 0, n > 1 ? 1.0f : 0.0f});
    return samples;
}

} // namespace coalesce::views::render
