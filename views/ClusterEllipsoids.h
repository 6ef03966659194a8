#pragma once
// The cluster glyphs of the 3D view (ARCHITECTURE.md §7): every cluster of the run's frame that
// has the shown frame's timestep, as its PCA ellipsoid in the colour its particles get from
// the Cluster or Track colouring, or in the colour of its tendency (ClusterTendency.h). Pure
// function of its inputs: no GL.

#include "model/data/ClusterRun.h"
#include "model/data/ParticleFrame.h"
#include "views/ClusterTendency.h"
#include "views/Colouring.h"
#include "views/render/EllipsoidRenderer.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace coalesce::views {

struct ClusterGlyphs {
    std::size_t runFrame = 0; // the run's frame with the shown frame's timestep
    std::vector<render::Ellipsoid> ellipsoids;
    std::vector<std::uint32_t> clusters; // per ellipsoid: its cluster number in runFrame
    // Per ellipsoid: its category of Colouring::categories(), which its members have.
    std::vector<std::uint32_t> categories;
};

// Centres relative to `offset`. No semi-axis is shorter than `minimumSemiAxis` (the members'
// radius): the PCA ellipsoid of two members is a line, of three a disc, and would vanish.
// nullopt unless `colouring` is by cluster or track and the run has the frame's timestep. With
// `tendency`, each ellipsoid takes its cluster's tendency colour.
std::optional<ClusterGlyphs> clusterEllipsoids(const model::ParticleFrame& frame,
                                               const model::ClusterRun& run,
                                               const Colouring& colouring, const glm::dvec3& offset,
                                               double minimumSemiAxis,
                                               const std::optional<TendencyColours>& tendency);

} // namespace coalesce::views
