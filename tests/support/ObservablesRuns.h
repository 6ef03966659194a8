#pragma once
// Cluster runs that carry only nucleation observables, for tests of what the observables plots
// show: every frame without clusters (labels, properties and tracks empty), the observables as
// given, on a data set of as many synthetic frames (timestep 100·i, two particles) in a Workbench.

#include "model/Workbench.h"
#include "model/data/ClusterRun.h"
#include "model/data/FrameSource.h"
#include "model/io/FrameCache.h"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace coalesce::tests {

class TwoParticleFrames final : public model::FrameSource {
public:
    explicit TwoParticleFrames(std::size_t frames) : frames_(frames) {}
    std::size_t frameCount() const override { return frames_; }
    std::int64_t timestep(std::size_t index) const override {
        return static_cast<std::int64_t>(index) * 100;
    }
    std::size_t particleCount(std::size_t) const override { return 2; }
    std::shared_ptr<const model::ParticleFrame> readFrame(std::size_t index) const override {
        auto frame = std::make_shared<model::ParticleFrame>();
        frame->timestep = timestep(index);
        frame->typeNames = {"A"};
        for (std::int64_t id : {1, 2}) {
            frame->ids.push_back(id);
            frame->positions.emplace_back(static_cast<double>(id), 0.0, 0.0);
            frame->typeIndices.push_back(0);
        }
        return frame;
    }

private:
    std::size_t frames_;
};

// A data set of `frames` TwoParticleFrames, current.
inline model::DataSetId addTwoParticleDataSet(model::Workbench& workbench, std::size_t frames) {
    auto source = std::make_shared<TwoParticleFrames>(frames);
    model::Trajectory trajectory;
    trajectory.path = "/data/observables.dump";
    trajectory.format = "synthetic";
    trajectory.frames = source;
    trajectory.types.ensure("A");
    auto cache = std::make_shared<model::io::FrameCache>(source, model::io::FrameCache::Options{});
    return workbench.addDataSet(std::move(trajectory), std::move(cache));
}

// A run of observables.frames().size() frames without clusters, at the frames' timesteps.
inline std::shared_ptr<const model::ClusterRun> observablesRun(model::ClusterRunInfo info,
                                                               model::Observables observables) {
    const std::size_t n = observables.frames().size();
    std::vector<std::int64_t> timesteps;
    model::ClusterLabelSeries labels;
    const std::vector<std::int64_t> ids{1, 2};
    for (const model::FrameObservables& f : observables.frames()) {
        timesteps.push_back(f.timestep);
        labels.append(ids, model::ClusterLabels::fromLabels({0, 0}, 0));
    }
    return std::make_shared<const model::ClusterRun>(
        std::move(info), std::move(timesteps), std::move(labels),
        std::vector<model::ClusterProperties>(n),
        model::ClusterTracks(std::vector<std::vector<std::uint32_t>>(n), {}, {}, {}),
        model::FlowGroups({}, {}, {}), model::FlowGroupPositions(), std::move(observables));
}

} // namespace coalesce::tests
