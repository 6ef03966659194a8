#include "views/render/EllipsoidRenderer.h"

#include <cstddef>
#include <vector>

namespace coalesce::views::render {
namespace {

// What ellipsoid.vert reads per instance; the quaternion as (x, y, z, w) whatever glm's
// own member order.
struct EllipsoidRecord {
    glm::vec3 centre;
    glm::vec4 orientation;
    glm::vec3 radii;
    std::uint32_t rgba;
};

constexpr InstanceAttribute kAttributes[] = {
    {0, 3, GL_FLOAT, false, offsetof(EllipsoidRecord, centre)},
    {1, 4, GL_FLOAT, false, offsetof(EllipsoidRecord, orientation)},
    {2, 3, GL_FLOAT, false, offsetof(EllipsoidRecord, radii)},
    {3, 4, GL_UNSIGNED_BYTE, true, offsetof(EllipsoidRecord, rgba)},
};

} // namespace

EllipsoidRenderer::EllipsoidRenderer(QOpenGLFunctions_4_5_Core& gl, SurfaceOutput output)
    : InstancedGlyphs(gl, QStringLiteral(":/shaders/ellipsoid.vert"),
                      QStringLiteral(":/shaders/ellipsoid.frag"), kAttributes,
                      sizeof(EllipsoidRecord), output) {}

void EllipsoidRenderer::setEllipsoids(std::span<const Ellipsoid> ellipsoids) {
    std::vector<EllipsoidRecord> records;
    records.reserve(ellipsoids.size());
    for (const Ellipsoid& e : ellipsoids) {
        const glm::quat& q = e.orientation;
        records.push_back({e.centre, glm::vec4(q.x, q.y, q.z, q.w), e.radii, e.rgba});
    }
    setInstances(std::span<const EllipsoidRecord>(records));
}

} // namespace coalesce::views::render
