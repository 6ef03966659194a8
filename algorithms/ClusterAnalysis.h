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

#include <memory>
#include <vector>

namespace coalesce::algorithms {

struct ClusterAnalysisOptions {
    // Parsed against ObservablesCalculator::parameters(); empty means its defaults.
    std::string observables;
    unsigned threads = 0; // 0: one per core
};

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
};

} // namespace coalesce::algorithms
