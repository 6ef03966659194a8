#pragma once
// A seven-frame ClusterRun with one flow group on its way, built from the model types, for tests
// of the flow-group arrows, and its frames of particles. Timesteps 0, 100, ..., 600.
//   track 0 (C) about (−8, 0, 0): IDs 1..8 at frames 0 and 1, then without the movers (it ends
//               at frame 1 when all 8 move)
//   track 1 (B) about (8, 0, 0): IDs 11..14 at every frame, with the movers from frame 5 on
//   flow group 0 = (C, 1, B, 5): the `movers` molecules IDs 1..movers, in the vapour (absent from
//               the frames) at frames 2 to 4; mean positions (−8, 0, 0) and (8, 0, 0)
// The group carries movers / 8 of C. Particles are of type "R" (index 0) of types {"R", "B"}.

#include "model/data/ClusterRun.h"
#include "model/data/ParticleFrame.h"
#include "tests/support/FrameBuilder.h"
#include "tests/support/HandBuiltClusterRun.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <numeric>
#include <vector>

namespace coalesce::tests {

inline constexpr std::size_t kFlowFrames = 7;
inline constexpr std::size_t kFlowFrom = 1; // t_e
inline constexpr std::size_t kFlowTo = 5;   // t_v
inline const glm::dvec3 kSourceCentre{-8.0, 0.0, 0.0};
inline const glm::dvec3 kTargetCentre{8.0, 0.0, 0.0};

// Which IDs lie where at `frame`: C's, B's, in that order.
struct FlowGroupMembership {
    std::vector<std::int64_t> source, target;
};
inline FlowGroupMembership flowGroupMembership(std::size_t frame, std::uint32_t movers) {
    FlowGroupMembership m;
    const bool moved = frame >= kFlowTo, left = frame > kFlowFrom;
    for (std::int64_t id = 1; id <= 8; ++id)
        if (id > std::int64_t(movers) || !left)
            m.source.push_back(id);
    if (moved)
        for (std::int64_t id = 1; id <= std::int64_t(movers); ++id)
            m.target.push_back(id);
    for (std::int64_t id = 11; id <= 14; ++id)
        m.target.push_back(id);
    return m;
}

inline std::shared_ptr<const model::ClusterRun> flowGroupClusterRun(std::uint32_t movers) {
    model::ClusterLabelSeries labels;
    std::vector<model::ClusterProperties> properties;
    std::vector<std::vector<std::uint32_t>> trackOfCluster;
    std::vector<std::uint32_t> sourceSizes, targetSizes;
    std::vector<model::FrameObservables> frames(kFlowFrames);
    std::vector<std::int64_t> timesteps;
    for (std::size_t f = 0; f < kFlowFrames; ++f) {
        const FlowGroupMembership m = flowGroupMembership(f, movers);
        std::vector<std::int64_t> ids = m.source;
        ids.insert(ids.end(), m.target.begin(), m.target.end());
        std::vector<std::int64_t> sorted = ids;
        std::sort(sorted.begin(), sorted.end());
        const bool hasSource = !m.source.empty();
        std::vector<std::uint32_t> clusterOf;
        for (const std::int64_t id : sorted)
            clusterOf.push_back(std::find(m.source.begin(), m.source.end(), id) != m.source.end()
                                    ? 1u
                                    : (hasSource ? 2u : 1u));
        labels.append(sorted, model::ClusterLabels::fromLabels(clusterOf, hasSource ? 2 : 1));
        std::vector<model::ClusterRecord> records;
        if (hasSource)
            records.push_back(handBuiltRecord(1, std::uint32_t(m.source.size()), kSourceCentre, 1.0,
                                              {1.5, 1.5, 1.5}));
        records.push_back(handBuiltRecord(hasSource ? 2 : 1, std::uint32_t(m.target.size()),
                                          kTargetCentre, 1.0, {1.5, 1.5, 1.5}));
        properties.emplace_back(std::move(records), "flow-group frame");
        trackOfCluster.push_back(hasSource ? std::vector<std::uint32_t>{0, 1}
                                           : std::vector<std::uint32_t>{1});
        if (hasSource)
            sourceSizes.push_back(std::uint32_t(m.source.size()));
        targetSizes.push_back(std::uint32_t(m.target.size()));
        timesteps.push_back(std::int64_t(f) * 100);
        frames[f].timestep = timesteps.back();
    }
    model::TrackEventList events;
    model::JaggedArray<std::uint32_t> sizes;
    sizes.pushBack(sourceSizes);
    sizes.pushBack(targetSizes);
    model::ClusterTracks tracks(std::move(trackOfCluster), {0, 0}, std::move(sizes),
                                std::move(events));
    std::vector<std::int64_t> moverIds(movers);
    std::iota(moverIds.begin(), moverIds.end(), 1);
    model::FlowGroupList groups;
    groups.add(0, kFlowFrom, 1, kFlowTo, moverIds);
    model::JaggedArray<model::FlowCounts> counts;
    counts.pushBack(sourceSizes.size(), {});
    counts.pushBack(targetSizes.size(), {});
    model::FlowGroupPositions positions(
        model::HugePageVector<model::FlowGroupPlace>{{kSourceCentre, kTargetCentre}});
    model::ClusterRunInfo info;
    info.name = "flow";
    info.kind = "distance";
    info.parameters = "cutoff=1.5";
    info.title = "distance d=1.5";
    return std::make_shared<const model::ClusterRun>(
        std::move(info), std::move(timesteps), std::move(labels), std::move(properties),
        std::move(tracks), model::FlowGroups(std::move(groups), {0, 0}, std::move(counts)),
        std::move(positions), model::Observables(2, std::move(frames), {}, {}));
}

// The particles of `frame`, ascending by ID: each cluster's on a small ring about its centre.
inline std::shared_ptr<const model::ParticleFrame> flowGroupFrame(std::size_t frame,
                                                                  std::uint32_t movers) {
    const FlowGroupMembership m = flowGroupMembership(frame, movers);
    std::vector<std::pair<std::int64_t, glm::dvec3>> placed;
    for (const auto& [ids, centre] :
         {std::pair{&m.source, kSourceCentre}, std::pair{&m.target, kTargetCentre}})
        for (std::size_t k = 0; k < ids->size(); ++k) {
            const double angle = 2.0 * std::numbers::pi * double(k) / double(ids->size());
            placed.emplace_back((*ids)[k],
                                centre + glm::dvec3(std::cos(angle), std::sin(angle), 0.0));
        }
    std::sort(placed.begin(), placed.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<glm::dvec3> positions;
    for (const auto& p : placed)
        positions.push_back(p.second);
    auto particles = std::make_shared<model::ParticleFrame>(frameOfParticles(
        model::Box(), positions, 1, std::vector<std::uint32_t>(placed.size(), 0), {"R", "B"}));
    for (std::size_t i = 0; i < placed.size(); ++i)
        particles->ids[i] = placed[i].first;
    particles->timestep = std::int64_t(frame) * 100;
    particles->validate("flow-group frame");
    return particles;
}

} // namespace coalesce::tests
