#pragma once
// A cluster run computed in a GUI test on the Workbench's current data set (as the criteria
// panel would, but synchronously), added to it and made active.

#include "algorithms/ClusterAnalysis.h"
#include "algorithms/ClusterRunRequest.h"
#include "model/Workbench.h"

#include <memory>
#include <string_view>

namespace coalesce::tests {

// nullptr when no data set is current.
inline std::shared_ptr<const model::ClusterRun> addComputedRun(model::Workbench& workbench,
                                                               std::string_view spec) {
    const model::DataSet* dataSet = workbench.currentDataSet();
    if (dataSet == nullptr)
        return nullptr;
    model::ProgressToken progress;
    auto run =
        algorithms::ClusterAnalysis::run(dataSet->trajectory(), dataSet->types(),
                                         {algorithms::ClusterRunRequest::parse(spec)}, {}, progress)
            .front();
    workbench.setActiveClusterRun(workbench.addClusterRun(dataSet->id(), run));
    return run;
}

} // namespace coalesce::tests
