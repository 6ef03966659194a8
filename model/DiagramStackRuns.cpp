#include "model/DiagramStackRuns.h"

#include "model/Workbench.h"

namespace coalesce::model {

DiagramStackRuns diagramStackRuns(const Workbench& workbench) {
    const ComparisonSetup setup = workbench.comparison(workbench.currentDataSetId());
    if (setup.compares())
        return {setup.runs, setup.alignToFirst};
    const ClusterRunId active = workbench.activeClusterRun();
    if (workbench.clusterRun(active))
        return {{active}, false};
    return {};
}

} // namespace coalesce::model
