#pragma once
// A cluster run computed in a test (as the criteria panel would, but synchronously): on a
// trajectory, or on the Workbench's current data set, added to it and made active.

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "model/Workbench.h"

#include <memory>
#include <string_view>

namespace coalesce::tests {

inline std::shared_ptr<const model::ClusterRun> computeRun(const model::Trajectory& trajectory,
                                                           const model::ParticleTypes& types,
                                                           std::string_view spec) {
    model::ProgressToken progress;
    return algorithms::ClusterAnalysis::run(
               trajectory, types, {algorithms::ClusterRunRequest::parse(spec)}, {}, progress)
        .front();
}

// nullptr when no data set is current.
inline std::shared_ptr<const model::ClusterRun> addComputedRun(model::Workbench& workbench,
                                                               std::string_view spec) {
    const model::DataSet* dataSet = workbench.currentDataSet();
    if (dataSet == nullptr)
        return nullptr;
    auto run = computeRun(dataSet->trajectory(), dataSet->types(), spec);
    workbench.setActiveClusterRun(workbench.addClusterRun(dataSet->id(), run));
    return run;
}

} // namespace coalesce::tests
