#include "views/ClusterEllipsoids.h"

namespace coalesce::views {

std::optional<ClusterGlyphs> clusterEllipsoids(const model::ParticleFrame& frame,
                                               const model::ClusterRun& run,
                                               const Colouring& colouring, const glm::dvec3& offset,
                                               double minimumSemiAxis,
                                               const std::optional<TendencyColours>& tendency) {
    if (!colouring.usesClusters())
        return std::nullopt;
    const auto runFrame = run.frameOfTimestep(frame.timestep);
    if (!runFrame)
        return std::nullopt;
    const auto tracks = run.tracks().tracksOfFrame(*runFrame);
    const bool byTrack = colouring.source == Colouring::Source::Track;
    ClusterGlyphs out;
    out.runFrame = *runFrame;
    for (const model::ClusterRecord& record : run.properties(*runFrame).clusters()) {
        // The categories of Colouring::categories(): cluster number, or track ID + 1.
        const std::uint32_t category = !byTrack ? record.cluster
                                       : record.cluster <= tracks.size()
                                           ? tracks[record.cluster - 1] + 1
                                           : 0;
        if (category == 0)
            continue;
        const glm::vec3 colour =
            tendency ? tendencyColour(growthRate(run, *runFrame, record.cluster), *tendency)
                     : Colouring::categoryColour(category);
        out.ellipsoids.push_back(
            {glm::vec3(record.centre - offset), glm::quat(glm::quat_cast(record.ellipsoid.axes)),
             glm::vec3(glm::max(record.ellipsoid.radii, glm::dvec3(minimumSemiAxis))),
             render::packRgba8(colour)});
        out.clusters.push_back(record.cluster);
        out.categories.push_back(category);
    }
    return out;
}

} // namespace coalesce::views
