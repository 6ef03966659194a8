#pragma once
// Which runs the "Evolution" dock shows (ARCHITECTURE.md §7), one definition for the panel that
// stacks the diagrams and the controller that lays them out: the current data set's compared
// runs top to bottom when it compares two or more (ComparisonSetup), else the active run alone.
// Pure function of the Workbench; GUI thread, as the Workbench.

#include "model/ClusterRunId.h"

#include <vector>

namespace coalesce::model {

class Workbench;

struct DiagramStackRuns {
    std::vector<ClusterRunId> runs; // top to bottom; empty: no run to show
    // Every run after the first is laid out with the first's order as the constraint.
    bool alignedToFirst = false;

    bool stacked() const { return runs.size() >= 2; }
    bool operator==(const DiagramStackRuns&) const = default;
};

DiagramStackRuns diagramStackRuns(const Workbench& workbench);

} // namespace coalesce::model
