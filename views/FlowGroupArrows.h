#pragma once
// The flow-group glyphs of the 3D view (ARCHITECTURE.md §7): each shown flow group that is on
// its way at the shown frame, as an arrow moving in a straight line from the group's mean
// position at t_e to its mean position at t_v. At run frame f, t_e ≤ f ≤ t_v, its middle lies
// the fraction (f − t_e) / (t_v − t_e) of the way, and it points along the way. Pure function of
// the run: no GL.
//
// Size: a group of N molecules gets one molecule's arrow scaled by N^(1/3), so its volume grows
// as N like a cluster's: one molecule's arrow is 3 molecule radii long, and N molecules' about
// as long as a droplet of them is wide (radius ≈ 1.2 r N^(1/3) at liquid packing), which makes
// an arrow comparable with the cluster ellipsoids around it. Colour: red for a group carrying
// none of its source cluster (the cluster of track e at t_e), blue for one carrying all of it,
// blended between.

#include "model/data/ClusterRun.h"
#include "views/render/ArrowRenderer.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace coalesce::views {

struct FlowGroupArrows {
    std::vector<render::Arrow> arrows;
    std::vector<std::size_t> groups; // per arrow: its group, an index into run.flowGroups()
};

// The share of its source cluster that group `group` carries: its count over the size of track
// e at t_e, in [0, 1].
double carriedFraction(const model::ClusterRun& run, std::size_t group);
// Red at fraction 0, blue at 1 (sRGB in [0, 1]).
glm::vec3 flowGroupColour(double fraction);

// The arrows of the groups `shownGroups` (indices into run.flowGroups()) on their way at run
// frame `runFrame`, centres relative to `offset`; `moleculeRadius` is one molecule's radius
// (the view's largest particle radius). A group whose two means coincide, having no direction,
// gets no arrow, nor one with an index out of range.
FlowGroupArrows flowGroupArrows(const model::ClusterRun& run,
                                std::span<const std::uint32_t> shownGroups, std::size_t runFrame,
                                const glm::dvec3& offset, double moleculeRadius);

} // namespace coalesce::views
