#include "views/render/TubeRenderer.h"

#include "views/render/CatmullRom.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace coalesce::views::render {
namespace {

// What tube.vert reads per instance: the end spheres and their colours.
struct SegmentRecord {
    glm::vec4 start; // centre, w radius
    glm::vec4 end;
    std::uint32_t startRgba;
    std::uint32_t endRgba;
};

constexpr InstanceAttribute kAttributes[] = {
    {0, 4, GL_FLOAT, false, offsetof(SegmentRecord, start)},
    {1, 4, GL_FLOAT, false, offsetof(SegmentRecord, end)},
    {2, 4, GL_UNSIGNED_BYTE, true, offsetof(SegmentRecord, startRgba)},
    {3, 4, GL_UNSIGNED_BYTE, true, offsetof(SegmentRecord, endRgba)},
};

struct Section {
    glm::vec4 sphere; // centre, w radius
    std::uint32_t rgba;
};

} // namespace

TubeRenderer::TubeRenderer(QOpenGLFunctions_4_5_Core& gl)
    : InstancedGlyphs(gl, QStringLiteral(":/shaders/tube.vert"),
                      QStringLiteral(":/shaders/tube.frag"), kAttributes, sizeof(SegmentRecord)) {}

void TubeRenderer::setTubes(std::span<const TubePolyline> tubes) {
    std::vector<SegmentRecord> records;
    std::vector<glm::vec3> positions;
    std::vector<Section> sections;
    for (const TubePolyline& tube : tubes) {
        positions.clear();
        for (const TubePoint& p : tube)
            positions.push_back(p.position);
        sections.clear();
        for (const CurveSample& s : sampleCentripetalCatmullRom(positions, kSamplesPerSegment)) {
            const TubePoint& a = tube[s.segment];
            const TubePoint& b = tube[std::min(s.segment + 1, tube.size() - 1)];
            const float radius = a.radius + s.fraction * (b.radius - a.radius);
            sections.push_back({glm::vec4(s.position, radius),
                                packRgba8(glm::mix(a.colour, b.colour, s.fraction),
                                          a.gloss + s.fraction * (b.gloss - a.gloss))});
        }
        // A single point is one sphere: a segment from it to itself.
        if (sections.size() == 1)
            sections.push_back(sections.front());
        for (std::size_t k = 0; k + 1 < sections.size(); ++k)
            records.push_back({sections[k].sphere, sections[k + 1].sphere, sections[k].rgba,
                               sections[k + 1].rgba});
    }
    setInstances(std::span<const SegmentRecord>(records));
}

} // namespace coalesce::views::render
