#pragma once
// Which runs of one data set the user compares (ARCHITECTURE.md §7): the stacked evolution
// diagrams top to bottom, whether later runs are laid out with the first run's line order as a
// constraint so that matching clusters line up, and which observables plots are shown. Kept by
// the Workbench per data set, saved in sessions, changed through undo steps. Plain value.

#include "model/ClusterRunId.h"

#include <string>
#include <vector>

namespace coalesce::model {

struct ComparisonSetup {
    // Top to bottom in the stacked diagrams; the first is the reference (run A) of the
    // comparison table. Fewer than two: nothing is compared.
    std::vector<ClusterRunId> runs;
    // Lay out every later run with the first run's order as the constraint.
    bool alignToFirst = true;
    // The observables plots shown, by their keys (views/ObservablesPanel names them).
    std::vector<std::string> plots;

    bool compares() const { return runs.size() >= 2; }
    bool operator==(const ComparisonSetup&) const = default;
};

} // namespace coalesce::model
