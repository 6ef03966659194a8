#pragma once
// The evolution diagram's scene of a RandomTrackingGraph with every track and group shown, in
// ID order: a large scene for tests of hit testing, culling and drawing.

#include "model/DiagramLayout.h"
#include "tests/support/RandomTrackingGraph.h"
#include "views/EvolutionDiagramScene.h"

#include <memory>
#include <numeric>
#include <vector>

namespace coalesce::tests {

inline std::unique_ptr<views::EvolutionDiagramScene>
randomDiagramScene(const TrackingGraphSize& size, std::uint64_t seed) {
    TrackingGraph graph = randomTrackingGraph(size, seed);
    auto tracks = std::make_shared<model::ClusterTracks>(std::move(graph.tracks));
    auto groups = std::make_shared<model::FlowGroups>(std::move(graph.groups));
    std::vector<std::uint32_t> all(groups->groupCount());
    std::iota(all.begin(), all.end(), 0u);
    model::DiagramLayout layout =
        model::idOrderLayout(*tracks, std::vector<bool>(tracks->trackCount(), true));
    return std::make_unique<views::EvolutionDiagramScene>(
        views::EvolutionDiagramScene::Input{tracks, groups, std::move(all), std::move(layout), {}});
}

} // namespace coalesce::tests
