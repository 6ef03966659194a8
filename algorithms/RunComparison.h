#pragma once
// Compares cluster runs of one trajectory frame by frame (ARCHITECTURE.md §7): the frames of the
// first run whose timestep every run has, each neighbouring pair through comparePartitions()
// (algorithms/PartitionComparison.h). What the comparison table's job and `coalesce compare`
// compute. Pure function on immutable runs; thread-safe.

#include "model/data/ClusterRun.h"
#include "model/data/ProgressToken.h"
#include "model/data/RunComparison.h"

#include <vector>

namespace coalesce::algorithms {

// Two runs or more (fewer give no frames), top to bottom. One step of `progress` per frame of
// the first run; throws Cancelled when cancelled. O(F · R · N log N) for F frames, R runs and N
// particles a frame.
model::RunComparison compareRuns(const std::vector<const model::ClusterRun*>& runs,
                                 model::ProgressToken& progress);

} // namespace coalesce::algorithms
