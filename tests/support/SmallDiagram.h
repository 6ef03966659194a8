#pragma once
// A hand-made evolution diagram for tests of the scene, the widget and the exports, small
// enough to know every item's place:
// track 0: frames 0–4, 4 particles (half thickness 1); track 1: frames 1–3, 16 (half 2), born
// from the vapour at 1, split at 3; track 2: frames 3–4, 1 (half 0.5), split off track 1.
// ID order puts their centres at 1.5, 5.5 and 9 (height 10).
// Flow groups: 4 molecules 0@1 → 1@2 (band 0, half 1), 1 molecule 1@3 → 2@4 (band 1, half 0.5).

#include "model/DiagramLayout.h"
#include "model/data/ClusterTracks.h"
#include "model/data/FlowGroups.h"
#include "views/EvolutionDiagramScene.h"

#include <memory>
#include <vector>

namespace coalesce::tests {

inline views::EvolutionDiagramScene::Input smallDiagramInput() {
    model::JaggedArray<std::uint32_t> sizes;
    for (const auto& row :
         std::vector<std::vector<std::uint32_t>>{{4, 4, 4, 4, 4}, {16, 16, 16}, {1, 1}})
        sizes.pushBack(std::span(row));
    model::TrackEventList events;
    events.add(1, model::TrackEventKind::Birth, {}, {1});
    events.add(3, model::TrackEventKind::Split, {1}, {1, 2});
    auto tracks = std::make_shared<model::ClusterTracks>(
        std::vector<std::vector<std::uint32_t>>{{0}, {0, 1}, {0, 1}, {0, 1, 2}, {0, 2}},
        std::vector<std::size_t>{0, 1, 3}, std::move(sizes), std::move(events));
    model::FlowGroupList list;
    const std::vector<std::int64_t> ids{1, 2, 3, 4};
    list.add(0, 1, 1, 2, ids);
    list.add(1, 3, 2, 4, std::span(ids).first(1));
    auto groups = std::make_shared<model::FlowGroups>(std::move(list), std::vector<std::size_t>{},
                                                      model::JaggedArray<model::FlowCounts>{});
    model::DiagramLayout layout = model::idOrderLayout(*tracks, {true, true, true});
    return {tracks, groups, {0, 1}, std::move(layout), {}};
}

inline std::shared_ptr<const views::EvolutionDiagramScene> smallDiagram() {
    return std::make_shared<const views::EvolutionDiagramScene>(smallDiagramInput());
}

} // namespace coalesce::tests
