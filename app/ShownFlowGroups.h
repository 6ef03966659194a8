#pragma once
// The flow groups of a run that its evolution diagram shows (ARCHITECTURE.md §7), which the 3D
// view draws as arrows: those the DiagramFilter of the run's DiagramState keeps. A free
// function; thread-safe.

#include "model/DiagramState.h"
#include "model/data/ClusterRun.h"

#include <cstdint>
#include <vector>

namespace coalesce::app {

// Indices into run.flowGroups(), ascending. Throws model::Error when the state's filter text
// does not parse against DiagramFilter::parameters().
std::vector<std::uint32_t> shownFlowGroups(const model::ClusterRun& run,
                                           const model::DiagramState& state);

} // namespace coalesce::app
