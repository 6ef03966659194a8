#include "views/FlowGroupArrows.h"

#include <algorithm>
#include <cmath>

namespace coalesce::views {
namespace {

// One molecule's arrow, in molecule radii.
constexpr double kLength = 3.0;
constexpr double kShaftRadius = 0.3;
constexpr double kHeadRadius = 0.7;
constexpr double kHeadLength = 1.2;

const glm::vec3 kNoneCarried{0.90f, 0.15f, 0.10f}; // red
const glm::vec3 kAllCarried{0.15f, 0.30f, 0.95f};  // blue

} // namespace

double carriedFraction(const model::ClusterRun& run, std::size_t group) {
    const model::FlowGroup g = run.flowGroups().group(group);
    const std::uint32_t source = run.tracks().track(g.fromTrack).sizeAt(g.fromFrame);
    return source == 0 ? 0.0 : std::min(1.0, double(g.count()) / double(source));
}

glm::vec3 flowGroupColour(double fraction) {
    return glm::mix(kNoneCarried, kAllCarried, float(std::clamp(fraction, 0.0, 1.0)));
}

FlowGroupArrows flowGroupArrows(const model::ClusterRun& run,
                                std::span<const std::uint32_t> shownGroups, std::size_t runFrame,
                                const glm::dvec3& offset, double moleculeRadius) {
    FlowGroupArrows out;
    const model::FlowGroups& groups = run.flowGroups();
    const model::FlowGroupPositions& positions = run.flowGroupPositions();
    for (const std::uint32_t index : shownGroups) {
        if (index >= groups.groupCount() || index >= positions.size())
            continue;
        const model::FlowGroup group = groups.group(index);
        if (runFrame < group.fromFrame || runFrame > group.toFrame)
            continue;
        const model::FlowGroupPlace& place = positions[index];
        const glm::dvec3 way = place.arrival - place.departure;
        const double length = glm::length(way);
        if (!(length > 0.0 && std::isfinite(length)))
            continue;
        const double along = double(runFrame - group.fromFrame) / double(group.travelTime());
        const glm::dvec3 middle = place.departure + along * way - offset;
        const glm::dvec3 direction = way / length;
        const double scale = moleculeRadius * std::cbrt(double(group.count()));
        render::Arrow arrow;
        arrow.base = glm::vec3(middle - 0.5 * kLength * scale * direction);
        arrow.tip = glm::vec3(middle + 0.5 * kLength * scale * direction);
        arrow.shaftRadius = float(kShaftRadius * scale);
        arrow.headRadius = float(kHeadRadius * scale);
        arrow.headLength = float(kHeadLength * scale);
        arrow.rgba = render::packRgba8(flowGroupColour(carriedFraction(run, index)));
        out.arrows.push_back(arrow);
        out.groups.push_back(index);
    }
    return out;
}

} // namespace coalesce::views
