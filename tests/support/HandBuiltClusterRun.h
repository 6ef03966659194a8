#pragma once
// A two-frame ClusterRun built directly from the model types, for tests of what views show.
// Ten particles (IDs 1..10); cluster numbers change between the frames, tracks do not:
//   frame 0 (step 0):   cluster 1 = {1,2,3} (track 0), cluster 2 = {4..8} (track 1), 9, 10 vapour
//   frame 1 (step 100): cluster 1 = {1,4..8} (track 1, +1), cluster 2 = {2,3} (track 0, −1),
//                       cluster 3 = {9,10} (track 2, born)
// One flow group: particle 1 leaves track 0 at frame 0 and joins track 1 at frame 1 (the
// per-track exchange counts are all 0; its arrow runs between the two clusters' centres). Masses
// are 1 per particle; centres, Rg and semi-axes are the values set below.

#include "model/data/ClusterRun.h"
#include "model/data/ParticleFrame.h"
#include "tests/support/FrameBuilder.h"

#include <memory>
#include <vector>

namespace coalesce::tests {

inline model::ClusterRecord handBuiltRecord(std::uint32_t cluster, std::uint32_t size,
                                            glm::dvec3 centre, double rg, glm::dvec3 radii) {
    model::ClusterRecord r;
    r.cluster = cluster;
    r.size = size;
    r.mass = size;
    r.centre = centre;
    r.radiusOfGyration = rg;
    r.ellipsoid.radii = radii;
    return r;
}

inline std::shared_ptr<const model::ClusterRun> handBuiltClusterRun() {
    const std::vector<std::int64_t> ids{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    model::ClusterLabelSeries labels;
    labels.append(ids, model::ClusterLabels::fromLabels({1, 1, 1, 2, 2, 2, 2, 2, 0, 0}, 2));
    labels.append(ids, model::ClusterLabels::fromLabels({1, 2, 2, 1, 1, 1, 1, 1, 3, 3}, 3));

    std::vector<model::ClusterProperties> properties;
    properties.emplace_back(
        std::vector<model::ClusterRecord>{
            handBuiltRecord(1, 3, {1.0, 2.0, 3.0}, 0.8, {1.1, 0.9, 0.7}),
            handBuiltRecord(2, 5, {9.5, 4.0, 5.0}, 1.2, {1.6, 1.2, 1.0})},
        "frame 0");
    properties.emplace_back(
        std::vector<model::ClusterRecord>{
            handBuiltRecord(1, 6, {9.5, 4.25, 5.5}, 1.3, {1.75, 1.25, 1.0}),
            handBuiltRecord(2, 2, {10.25, 2.0, 3.0}, 0.5, {0.6, 0.4, 0.3}),
            handBuiltRecord(3, 2, {15.0, 16.0, 17.0}, 0.5, {0.5, 0.2, 0.1})},
        "frame 1");

    model::TrackEventList events;
    events.add(1, model::TrackEventKind::Birth, {}, {2});
    model::ClusterTracks clusterTracks({{0, 1}, {1, 0, 2}}, {0, 0, 1}, {{3, 2}, {5, 6}, {2}},
                                       std::move(events));

    std::vector<model::FrameObservables> frames(2);
    frames[0].timestep = 0;
    frames[1].timestep = 100;
    model::FlowGroupList flowGroups;
    flowGroups.add(0, 0, 1, 1, std::vector<std::int64_t>{1});
    // It goes from the centre of its source cluster to that of its target.
    model::HugePageVector<model::FlowGroupPlace> places;
    places.push_back({{1.0, 2.0, 3.0}, {9.5, 4.25, 5.5}});

    model::ClusterRunInfo info;
    info.name = "hand";
    info.kind = "distance";
    info.parameters = "cutoff=1.5";
    info.title = "distance d=1.5";
    return std::make_shared<const model::ClusterRun>(
        std::move(info), std::vector<std::int64_t>{0, 100}, std::move(labels),
        std::move(properties), std::move(clusterTracks),
        model::FlowGroups(std::move(flowGroups), {0, 0, 1}, {{{}, {}}, {{}, {}}, {{}}}),
        model::FlowGroupPositions(std::move(places)),
        model::Observables(2, std::move(frames), {}, {}));
}

// Particles for the run's frame 0, all of type "B" (index 1) of types {"R", "B"}: cluster 1
// about (1, 2, 3); cluster 2 inside its ellipsoid about (9.5, 4, 5), except ID 4 at (13, 4, 5)
// outside it; vapour 9 and 10 at (5, 8, 5) and (5, 0, 5).
inline std::shared_ptr<const model::ParticleFrame> handBuiltFrameZero() {
    auto frame = std::make_shared<model::ParticleFrame>(
        frameOfParticles(model::Box(),
                         {{0.5, 2, 3},
                          {1.5, 2, 3},
                          {1, 2.5, 3},
                          {13, 4, 5},
                          {9, 4, 5},
                          {10, 4, 5},
                          {9.5, 3, 5},
                          {9.5, 5, 5},
                          {5, 8, 5},
                          {5, 0, 5}},
                         1, std::vector<std::uint32_t>(10, 1), {"R", "B"}));
    frame->validate("hand-built frame 0");
    return frame;
}

} // namespace coalesce::tests
