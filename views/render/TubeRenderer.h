#pragma once
// Draws path-line tubes ray cast with true depth. Each polyline of control points is
// interpolated by a centripetal Catmull-Rom spline (CatmullRom.h) sampled kSamplesPerSegment
// times per segment; radius and colour go linearly from one control point to the next.
// Consecutive samples are joined by "round cones" (the convex hull of the two samples'
// spheres), one instanced quad each: neighbours share a sphere, so the tube is watertight and
// its silhouette smooth. Needs the current 4.5 core context in every call, including the
// destructor; GUI thread.

#include "views/render/InstancedGlyphs.h"

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views::render {

struct TubePoint {
    glm::vec3 position; // relative to the offset later passed to draw()
    float radius = 0.0f;
    glm::vec3 colour{1.0f}; // sRGB in [0, 1]
    float gloss = 1.0f;     // scales the specular highlight
};
using TubePolyline = std::vector<TubePoint>;

// The program, instance buffer and draw are InstancedGlyphs'; this class packs the records.
class TubeRenderer : private InstancedGlyphs {
public:
    // A segment turning by up to 180° becomes chords of at most 18°, each off its arc by
    // under 1.3 % of the curvature radius (1 − cos 9°): no facets where a bend is visible.
    static constexpr int kSamplesPerSegment = 10;

    // Throws model::Error when the shaders do not build.
    explicit TubeRenderer(QOpenGLFunctions_4_5_Core& gl);

    void setTubes(std::span<const TubePolyline> tubes);
    std::size_t segmentCount() const { return count(); }
    using InstancedGlyphs::draw;
};

} // namespace coalesce::views::render
