#pragma once
// Runs one or more criterion runs over every frame of a trajectory and builds their
// immutable ClusterRuns: labels, cluster geometry, tracks, flow groups and observables.
// Frames are read and labelled in parallel, in a bounded window so memory stays a few frames
// whatever the trajectory's length; tracking and the observables consume the frames in order.
// Pure computation on model types, safe to call from a worker thread; cancellable.

#include "algorithms/ClusterRunRequest.h"
#include "model/data/ClusterRun.h"
#include "model/data/ParticleTypes.h"
#include "model/data/ProgressToken.h"
#include "model/data/Trajectory.h"

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace coalesce::algorithms {

struct ClusterAnalysisOptions {
    // Parsed against ObservablesCalculator::parameters(); empty means its defaults.
    std::string observables;
    unsigned threads = 0; // 0: one per core
};

// One frame's labels from every run of a labelling pass.
struct FrameLabels {
    std::size_t frame = 0; // index into the trajectory
    std::int64_t timestep = 0;
    std::span<const std::int64_t> ids;            // the frame's particle IDs, in its own order
    std::span<const model::ClusterLabels> labels; // per request, over `ids`
};
// Receives the frames in order, on one thread (the caller's); may throw, which ends the pass.
using FrameLabelsSink = std::function<void(const FrameLabels&)>;

class ClusterAnalysis {
public:
    // `types` is the data set's type table (masses, as the user may have edited them). Throws
    // model::Error (naming the trajectory, frame and field) for a criterion that cannot run on
    // the data, repeated run names or bad observables parameters, and model::Cancelled when
    // `progress` is cancelled. Progress counts frames × runs, then the flow-group pass.
    static std::vector<std::shared_ptr<const model::ClusterRun>>
    run(const model::Trajectory& trajectory, const model::ParticleTypes& types,
        const std::vector<ClusterRunRequest>& requests, const ClusterAnalysisOptions& options,
        model::ProgressToken& progress);

    // Only the labels (what e.g. LAMMPS' compute cluster/atom gives), handed to `sink` frame
    // by frame and not kept: no geometry, tracks, flow groups or observables, memory a few
    // frames whatever the trajectory's length. Same errors as run(); progress counts frames.
    static void label(const model::Trajectory& trajectory, const model::ParticleTypes& types,
                      const std::vector<ClusterRunRequest>& requests, unsigned threads,
                      model::ProgressToken& progress, const FrameLabelsSink& sink);
};

} // namespace coalesce::algorithms
